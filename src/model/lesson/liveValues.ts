/**
 * The numbers a live formula can show: `\live{name}` in a lesson's formula is replaced by the
 * value of `name` in the linked figure's state, at build time (so the page is true before any
 * script runs) and again whenever the figure changes. Every value is read from the solver's
 * record, frames and Jacobian; nothing here does mathematics of its own beyond indexing, the
 * local transform ʲ⁻¹M_j = T_{j−1}⁻¹ T_j and a central finite difference for the `fd` check.
 * Pure TypeScript (runs at build time in Node).
 */
import {
  type IterationRecord,
  numericalRank,
  inverseConditionNumber,
  forceSemiAxis,
  computeFrames,
  jacobianFromFrames,
  taskPoint,
  type Chain,
} from '../../solver/index.ts';
import { formatNumber } from '../format.ts';

/** What a live number reads: the IK model's state (IKState has all of it). */
export interface FigureState {
  readonly chain: Chain;
  /** Θ, length n. */
  readonly theta: Float64Array;
  /** G (world), or null when the figure has no goal. */
  readonly goal: Float64Array | null;
  /** The solver's record at Θ for G, with the next step (for a figure without a goal, G = E). */
  readonly record: IterationRecord;
  /** T_1 … T_n and the end-effector frame, column-major 4×4 each. */
  readonly frames: Float64Array;
  /** The full 6×n geometric Jacobian (rows v_x v_y v_z ω_x ω_y ω_z) in world coordinates. */
  readonly J6: Float64Array;
  /** λ as set (the slider's). */
  readonly lambda: number;
}

/** The names a formula may use (documented in lessons/README.md). */
export const LIVE_PATTERNS: readonly { re: RegExp; doc: string }[] = [
  { re: /^theta(\d+)$/, doc: 'θ_j in rad' },
  { re: /^deg(\d+)$/, doc: 'θ_j in degrees' },
  { re: /^(x|y|z)$/, doc: 'the end effector E (world)' },
  { re: /^g(x|y|z)$/, doc: 'the goal G (world)' },
  { re: /^err$/, doc: '‖G − E‖' },
  {
    re: /^dx(\d)$/,
    doc: 'component i of the step dX (task coordinates, after the max-step clamp)',
  },
  { re: /^track$/, doc: 'tracking error ‖J dΘ − dX‖ of the next step' },
  { re: /^dtheta$/, doc: '‖dΘ‖ of the next step' },
  { re: /^dtheta(\d+)$/, doc: 'dΘ_j of the next step' },
  { re: /^sigma(\d)$/, doc: 'σ_i of the task Jacobian, descending' },
  { re: /^sigmamin$/, doc: 'σ_min' },
  { re: /^kappa$/, doc: 'κ = σ_max/σ_min' },
  { re: /^manip$/, doc: 'manipulability Π σ_i' },
  { re: /^invkappa$/, doc: '1/κ = σ_min/σ_max' },
  { re: /^force(\d)$/, doc: 'the force ellipse’s semi-axis 1/σ_i along u_i' },
  { re: /^angle(\d)$/, doc: 'planar: the direction of u_i, degrees from x, in (−90, 90]' },
  { re: /^lambda$/, doc: 'λ (as set)' },
  {
    re: /^lambdaused$/,
    doc: 'λ the next step uses (the trust region raises it when ‖dΘ‖ would exceed its limit)',
  },
  { re: /^phi(\d)$/, doc: 'gain φ_i of direction i (1/σ_i for pinv, σ_i/(σ_i²+λ²) for DLS)' },
  { re: /^J(\d)_(\d+)$/, doc: 'entry (r, c) of the task Jacobian' },
  {
    re: /^fd(\d)_(\d+)$/,
    doc: 'entry (r, c) of the central finite-difference Jacobian of the task',
  },
  { re: /^fderr$/, doc: 'max |J − J_fd| over all entries' },
  { re: /^T(\d+)_([1-4])([1-4])$/, doc: 'entry (r, c) of T_j, the world frame of joint j' },
  { re: /^M(\d+)_([1-4])([1-4])$/, doc: 'entry (r, c) of ʲ⁻¹M_j = T_{j−1}⁻¹T_j (T_0 = I)' },
  { re: /^(u|v)(\d+)_(x|y|z)$/, doc: 'u_j = T_j z_j and v_j = u_j × (P_n − P_j), world' },
  { re: /^p(\d+)_(x|y|z)$/, doc: 'P_j, the origin of joint j (world)' },
  {
    re: /^rot$/,
    doc: 'the orientation error: the angle (rad) of the rotation from E’s orientation to the goal’s (0 without an orientation goal)',
  },
  {
    re: /^rank$/,
    doc: 'the numerical rank r of the task Jacobian: the σ_i above the pseudoinverse’s cut-off',
  },
  {
    re: /^nulldim$/,
    doc: 'n − r, the dimension of the null space of J (joint motions that do not move the task)',
  },
  {
    re: /^P(\d+)_(\d+)$/,
    doc: 'entry (r, c) of the null-space projector I − J⁺J = I − Σ_{i≤r} v_i v_iᵀ (n×n)',
  },
  {
    re: /^nullstep$/,
    doc: '‖(I − J⁺J) z‖, the null-space part of the next step (0 without nullspace=)',
  },
  {
    re: /^locked$/,
    doc: 'the joints the next step holds at a limit (their columns of J drop out of its solve)',
  },
];

const XYZ = { x: 0, y: 1, z: 2 } as const;
const FD_H = 1e-6;

/** The entry (r, c), 1-based, of a column-major 4×4 stored at offset o. */
function m4(frames: Float64Array, o: number, r: number, c: number): number {
  return frames[o + 4 * (c - 1) + (r - 1)];
}

/** (T_{j−1}⁻¹ T_j)_{rc} for rigid transforms; T_0 = I. */
function localEntry(frames: Float64Array, j: number, r: number, c: number): number {
  const b = 16 * (j - 1);
  if (j === 1) return m4(frames, b, r, c);
  const a = 16 * (j - 2);
  // T⁻¹ = [Rᵀ, −Rᵀt]: row r of T_{j−1}⁻¹ times column c of T_j
  if (r === 4) return c === 4 ? 1 : 0;
  let s = 0;
  for (let k = 1; k <= 3; k++) s += m4(frames, a, k, r) * m4(frames, b, k, c);
  if (c === 4) for (let k = 1; k <= 3; k++) s -= m4(frames, a, k, r) * m4(frames, a, k, 4);
  return s;
}

/** Central-difference Jacobian of the task position, m×n row-major (m = 2 planar, else 3). */
export function finiteDifferenceJacobian(
  chain: Chain,
  theta: ArrayLike<number>,
): { m: number; J: Float64Array } {
  const n = chain.n,
    m = chain.planar ? 2 : 3;
  const J = new Float64Array(m * n),
    th = Float64Array.from(theta),
    f = new Float64Array(16 * chain.frameCount);
  const a = new Float64Array(3),
    b = new Float64Array(3),
    e = 16 * chain.jointCount + 12;
  for (let j = 0; j < n; j++) {
    const t = th[j];
    th[j] = t + FD_H;
    taskPoint(chain, computeFrames(chain, th, f), a, e);
    th[j] = t - FD_H;
    taskPoint(chain, computeFrames(chain, th, f), b, e);
    th[j] = t;
    for (let r = 0; r < m; r++) J[r * n + j] = (a[r] - b[r]) / (2 * FD_H);
  }
  return { m, J };
}

/** One finite-difference Jacobian per state: a \livematrix{fd} asks for every entry of it. */
const fdCache = new WeakMap<FigureState, { m: number; J: Float64Array }>();
function fdOf(s: FigureState): { m: number; J: Float64Array } {
  let fd = fdCache.get(s);
  if (!fd) fdCache.set(s, (fd = finiteDifferenceJacobian(s.chain, s.theta)));
  return fd;
}

/** The full geometric Jacobian for a state (helper for building states). */
export function fullJacobian(
  chain: Chain,
  frames: Float64Array,
  out = new Float64Array(6 * chain.n),
): Float64Array {
  return jacobianFromFrames(chain, frames, out);
}

/**
 * The value of a live name in a state, or undefined when the name is not known for this chain
 * (a joint index beyond n, a σ index beyond k, …).
 */
export function liveValue(name: string, s: FigureState): number | undefined {
  const { chain, record: rec, frames } = s;
  const n = chain.n,
    k = rec.sigma.length,
    m = rec.m;
  let g: RegExpExecArray | null;
  const joint = (t: string) => {
    const j = Number(t);
    return j >= 1 && j <= n ? j : 0;
  };
  if ((g = /^theta(\d+)$/.exec(name))) {
    const j = joint(g[1]);
    return j ? s.theta[j - 1] : undefined;
  }
  if ((g = /^deg(\d+)$/.exec(name))) {
    const j = joint(g[1]);
    return j ? (s.theta[j - 1] * 180) / Math.PI : undefined;
  }
  if ((g = /^(x|y|z)$/.exec(name))) return frames[16 * s.chain.jointCount + 12 + XYZ[g[1] as 'x']];
  if ((g = /^g(x|y|z)$/.exec(name))) return s.goal ? s.goal[XYZ[g[1] as 'x']] : undefined;
  if (name === 'err') return rec.positionError;
  if ((g = /^dx(\d)$/.exec(name))) {
    const i = Number(g[1]);
    return i >= 1 && i <= m ? rec.dX[i - 1] : undefined;
  }
  if (name === 'track') return rec.trackingError;
  if (name === 'dtheta') return rec.dThetaNorm;
  if ((g = /^dtheta(\d+)$/.exec(name))) {
    const j = joint(g[1]);
    return j ? rec.dTheta[j - 1] : undefined;
  }
  if ((g = /^sigma(\d)$/.exec(name))) {
    const i = Number(g[1]);
    return i >= 1 && i <= k ? rec.sigma[i - 1] : undefined;
  }
  if (name === 'sigmamin') return k ? rec.sigma[k - 1] : undefined;
  if (name === 'kappa') return rec.kappa;
  if (name === 'manip') return rec.manipulability;
  if (name === 'invkappa') return k ? inverseConditionNumber(rec.sigma, k) : undefined;
  if ((g = /^force(\d)$/.exec(name))) {
    const i = Number(g[1]);
    return i >= 1 && i <= k ? forceSemiAxis(rec.sigma[i - 1]) : undefined;
  }
  if ((g = /^angle(\d)$/.exec(name))) {
    const i = Number(g[1]);
    if (!chain.planar || m !== 2 || i < 1 || i > k) return undefined;
    // u_i = (U_1i, U_2i) in the plane's basis e1, e2; u_i and −u_i are one axis
    let a = (Math.atan2(rec.U[k + i - 1], rec.U[i - 1]) * 180) / Math.PI;
    if (a <= -90) a += 180;
    else if (a > 90) a -= 180;
    return a;
  }
  if (name === 'lambda') return s.lambda;
  if (name === 'lambdaused') return rec.lambda;
  if ((g = /^phi(\d)$/.exec(name))) {
    const i = Number(g[1]);
    return i >= 1 && i <= k ? rec.filterFactors[i - 1] : undefined;
  }
  if ((g = /^J(\d)_(\d+)$/.exec(name))) {
    const r = Number(g[1]),
      c = joint(g[2]);
    return r >= 1 && r <= m && c ? rec.J[(r - 1) * n + (c - 1)] : undefined;
  }
  if ((g = /^fd(\d)_(\d+)$/.exec(name))) {
    const r = Number(g[1]),
      c = joint(g[2]);
    const fd = fdOf(s);
    return r >= 1 && r <= fd.m && c ? fd.J[(r - 1) * n + (c - 1)] : undefined;
  }
  if (name === 'fderr') {
    const fd = fdOf(s);
    if (fd.m !== m) return undefined;
    let e = 0;
    for (let i = 0; i < m * n; i++) e = Math.max(e, Math.abs(fd.J[i] - rec.J[i]));
    return e;
  }
  if ((g = /^T(\d+)_([1-4])([1-4])$/.exec(name))) {
    const j = joint(g[1]);
    return j ? m4(frames, 16 * (j - 1), Number(g[2]), Number(g[3])) : undefined;
  }
  if ((g = /^M(\d+)_([1-4])([1-4])$/.exec(name))) {
    const j = joint(g[1]);
    return j ? localEntry(frames, j, Number(g[2]), Number(g[3])) : undefined;
  }
  if ((g = /^(u|v)(\d+)_(x|y|z)$/.exec(name))) {
    const j = joint(g[2]);
    if (!j) return undefined;
    const row = (g[1] === 'v' ? 0 : 3) + XYZ[g[3] as 'x'];
    return s.J6[row * n + (j - 1)];
  }
  if ((g = /^p(\d+)_(x|y|z)$/.exec(name))) {
    const j = joint(g[1]);
    return j ? frames[16 * (j - 1) + 12 + XYZ[g[2] as 'x']] : undefined;
  }
  if (name === 'rot') return rec.orientationError;
  if (name === 'rank') return numericalRank(rec.sigma, k);
  if (name === 'nulldim') return n - numericalRank(rec.sigma, k);
  if ((g = /^P(\d+)_(\d+)$/.exec(name))) {
    const r = joint(g[1]),
      c = joint(g[2]);
    if (!r || !c) return undefined;
    // (I − J⁺J)_rc = δ_rc − Σ_{i≤rank} v_ri v_ci, V n×k row-major
    const rank = numericalRank(rec.sigma, k);
    let p = r === c ? 1 : 0;
    for (let i = 0; i < rank; i++) p -= rec.V[(r - 1) * k + i] * rec.V[(c - 1) * k + i];
    return p;
  }
  if (name === 'nullstep') return rec.nullSpaceStep;
  if (name === 'locked') return rec.lockedJoints;
  return undefined;
}

/** A value as a formula shows it: `digits` decimals, d.dd·10ⁿ outside [10⁻ᵈⁱᵍⁱᵗˢ, 10⁴). */
export function formatLive(v: number, digits = 3): string {
  return formatNumber(v, { digits, style: 'fixed' });
}

/**
 * Quantities whose small values matter (σ, κ, errors, gains, λ) keep their digits as d.dd·10ⁿ;
 * positions, angles and matrix entries are shown with fixed decimals, so that a joint at 0 reads
 * 0.000 and not 4.1·10⁻⁴ from a slider's last step.
 */
const SCIENTIFIC =
  /^(sigma\d|sigmamin|kappa|manip|invkappa|force\d|err|track|dtheta|fderr|phi\d|lambda|lambdaused|rot|nullstep)$/;

/** The text of live number `name`. */
export function formatLiveName(name: string, v: number, digits = 3): string {
  return formatNumber(v, { digits, style: SCIENTIFIC.test(name) ? 'fixed' : 'decimals' });
}

/**
 * The numbers behind the plots, as pure functions (no DOM): the κ atlas of a two-joint arm, σ
 * against θ₂, the filter-factor curves, the error of one step against its size, the Jacobi
 * sweeps of J, and the accuracy table of a graded SVD (the path replays are src/model/goalPath.ts).
 * Every number comes from the solver (src/solver): frames and the geometric Jacobian from
 * kinematics.ts, the task rows from task.ts, σ from svd/, κ and the gains from inverse.ts,
 * steps from IKSolver. The only arithmetic here is indexing, norms and maxima.
 */
import {
  JOINT_REVOLUTE,
  type Chain,
  IKSolver,
  type IKMethod,
  type Safeguard,
  conditionNumber,
  dlsGains,
  pinvGains,
  computeFrames,
  jacobianFromFrames,
  norm2,
  SVDWorkspace,
  rotationTolerance,
  svd,
  svdInto,
  taskJacobian,
  taskPoint,
  taskRows,
  ccdSolve,
} from '../solver/index.ts';
import { solverOptions } from './ikModel.ts';
import { parseNumberOption } from './lesson/numberOption.ts';

/**
 * The unit of the task Jacobian's σᵢ, for labels: a hinge's column is metres of E per radian, a
 * slide's metres per metre (presets are in metres). With both kinds σᵢ mix the two, and no one
 * unit is true: null.
 */
export function sigmaUnit(chain: Chain): 'm/rad' | 'm/m' | null {
  let hinges = 0;
  for (let j = 0; j < chain.n; j++) if (chain.coordinateTypes[j] === JOINT_REVOLUTE) hinges++;
  return hinges === chain.n ? 'm/rad' : hinges === 0 ? 'm/m' : null;
}
/** What a chain with hinges and slides says of σ's units. */
export const MIXED_UNITS = '(mixed units: m/rad for the hinges, m/m for the slides)';
/** The words for σ's units: the unit, or that they are mixed. */
export function sigmaUnitText(chain: Chain): string {
  return sigmaUnit(chain) ?? MIXED_UNITS;
}

/** Reusable buffers for taskJacobianAt. */
export class TaskWorkspace {
  readonly m: number;
  readonly frames: Float64Array;
  readonly J6: Float64Array;
  /** The task Jacobian, m×n row-major. */
  readonly J: Float64Array;
  readonly svd = new SVDWorkspace();
  constructor(readonly chain: Chain) {
    this.m = taskRows(chain);
    this.frames = new Float64Array(16 * chain.frameCount);
    this.J6 = new Float64Array(6 * chain.n);
    this.J = new Float64Array(this.m * chain.n);
  }
}

/**
 * The task Jacobian at Θ (the rows IKSolver uses: v projected on the plane for a planar chain,
 * v_x v_y v_z otherwise) and its SVD, into the workspace. Returns the SVD workspace.
 */
export function taskJacobianAt(ws: TaskWorkspace, theta: ArrayLike<number>): SVDWorkspace {
  const { chain, m, J, J6, frames } = ws;
  computeFrames(chain, theta, frames);
  taskJacobian(chain, jacobianFromFrames(chain, frames, J6), m, J);
  return svdInto(ws.svd, J, m, chain.n);
}

/** Whether a chain is a planar arm of two revolute joints (what atlas and sigma-theta need). */
export function isPlanarTwoLink(chain: Chain): boolean {
  return (
    chain.n === 2 &&
    !chain.coupled &&
    !!chain.planar &&
    chain.types[0] === JOINT_REVOLUTE &&
    chain.types[1] === JOINT_REVOLUTE
  );
}

/** θ wrapped into [−π, π). */
export function wrapAngle(a: number): number {
  if (!Number.isFinite(a)) return 0;
  if (a >= -Math.PI && a < Math.PI) return a;
  return a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI));
}

// ---------------------------------------------------------------------------------------------
// atlas: log₁₀ κ over the θ₁–θ₂ plane
// ---------------------------------------------------------------------------------------------

export interface AtlasGrid {
  readonly size: number;
  /** Cell centres, the same for θ₁ and θ₂: −π + (i + ½)·2π/size. */
  readonly theta: Float64Array;
  /** log₁₀ κ of cell (i, j) at index j·size + i (θ₁ = theta[i], θ₂ = theta[j]); +∞ where σ_min = 0. */
  readonly logKappa: Float64Array;
  /** Smallest and largest finite log₁₀ κ. */
  readonly min: number;
  readonly max: number;
  /** Cells with κ = ∞. */
  readonly infinite: number;
}

/** κ of the task Jacobian on a size×size grid of (θ₁, θ₂) ∈ [−π, π)², by the solver's SVD. */
export function atlasGrid(chain: Chain, size = 160): AtlasGrid {
  if (chain.n !== 2)
    throw new RangeError(`atlasGrid: the chain needs 2 joints (it has ${chain.n})`);
  if (!Number.isInteger(size) || size < 2 || size > 2048)
    throw new RangeError(`atlasGrid: size must be an integer from 2 to 2048 (got ${size})`);
  const theta = Float64Array.from(
    { length: size },
    (_, i) => -Math.PI + ((i + 0.5) * 2 * Math.PI) / size,
  );
  const logKappa = new Float64Array(size * size);
  const ws = new TaskWorkspace(chain),
    th = new Float64Array(2);
  let min = Infinity,
    max = -Infinity,
    infinite = 0;
  for (let j = 0; j < size; j++) {
    th[1] = theta[j];
    for (let i = 0; i < size; i++) {
      th[0] = theta[i];
      const f = taskJacobianAt(ws, th);
      const lk = Math.log10(conditionNumber(f.S, f.k));
      logKappa[j * size + i] = lk;
      if (lk === Infinity) infinite++;
      else {
        if (lk < min) min = lk;
        if (lk > max) max = lk;
      }
    }
  }
  return { size, theta, logKappa, min, max, infinite };
}

// ---------------------------------------------------------------------------------------------
// sigma-theta: σ₁, σ₂, κ against θ₂ at a fixed θ₁
// ---------------------------------------------------------------------------------------------

export interface SigmaThetaCurve {
  /** θ₂ from −π to π inclusive, evenly spaced (0 and ±π included when count is odd). */
  readonly theta2: Float64Array;
  readonly sigma1: Float64Array;
  readonly sigma2: Float64Array;
  /** ∞ where σ₂ = 0. */
  readonly kappa: Float64Array;
}

export function sigmaThetaCurve(chain: Chain, theta1: number, count = 401): SigmaThetaCurve {
  if (chain.n !== 2)
    throw new RangeError(`sigmaThetaCurve: the chain needs 2 joints (it has ${chain.n})`);
  if (!Number.isInteger(count) || count < 2)
    throw new RangeError(`sigmaThetaCurve: count must be an integer ≥ 2 (got ${count})`);
  const theta2 = Float64Array.from({ length: count }, (_, i) =>
    i === count - 1 ? Math.PI : -Math.PI + (i * 2 * Math.PI) / (count - 1),
  );
  const sigma1 = new Float64Array(count),
    sigma2 = new Float64Array(count),
    kappa = new Float64Array(count);
  const ws = new TaskWorkspace(chain),
    th = new Float64Array([Number.isFinite(theta1) ? theta1 : 0, 0]);
  for (let i = 0; i < count; i++) {
    th[1] = theta2[i];
    const f = taskJacobianAt(ws, th);
    sigma1[i] = f.S[0];
    sigma2[i] = f.k > 1 ? f.S[1] : 0;
    kappa[i] = conditionNumber(f.S, f.k);
  }
  return { theta2, sigma1, sigma2, kappa };
}

// ---------------------------------------------------------------------------------------------
// filter-factor: the pseudoinverse's 1/σ and DLS's σ/(σ²+λ²)
// ---------------------------------------------------------------------------------------------

/** φ at each σ, from the solver's pinvGains and dlsGains (one σ at a time, so no cut-off acts). */
export function filterFactorCurve(
  lambda: number,
  sigmas: ArrayLike<number>,
): { pinv: Float64Array; dls: Float64Array } {
  const n = sigmas.length,
    pinv = new Float64Array(n),
    dls = new Float64Array(n);
  const s = new Float64Array(1),
    g = new Float64Array(1);
  for (let i = 0; i < n; i++) {
    s[0] = sigmas[i];
    pinv[i] = pinvGains(g, s, 1)[0];
    dls[i] = dlsGains(g, s, 1, lambda)[0];
  }
  return { pinv, dls };
}

// ---------------------------------------------------------------------------------------------
// step-error: one step of size α·(G − E)
// ---------------------------------------------------------------------------------------------

export interface StepErrorOptions {
  method: IKMethod;
  lambda: number;
  /** The figure's safeguards, except that no step is rejected or limited here (see stepErrorCurve). */
  safeguards: readonly Safeguard[];
}

export interface StepErrorCurve {
  readonly alpha: Float64Array;
  /** ‖f(Θ + dΘ) − (E + dX)‖: the true forward kinematics against the linear prediction. */
  readonly linearization: Float64Array;
  /** ‖J dΘ − dX‖ (the record's trackingError). */
  readonly tracking: Float64Array;
  /** ‖G − f(Θ + dΘ)‖: how far from G the step leaves E. */
  readonly remaining: Float64Array;
  /** ‖G − E‖ in task coordinates. */
  readonly distance: number;
}

/** α = 1/count … 1. */
export function stepAlphas(count = 48): Float64Array {
  return Float64Array.from({ length: count }, (_, i) => (i + 1) / count);
}

/**
 * For each α: dX = α(G − E) (task coordinates), dΘ from the method (a fresh IKSolver with
 * maxStep = α‖G − E‖, no joint-step limit, no step rejection), then the errors above. Null when
 * ‖G − E‖ ≤ minDistance (default 10⁻¹² × the chain's scale): there is no step to take.
 */
export function stepErrorCurve(
  chain: Chain,
  theta: ArrayLike<number>,
  goal: ArrayLike<number>,
  o: StepErrorOptions,
  alphas: ArrayLike<number> = stepAlphas(),
  minDistance = 1e-12 * chain.scale,
): StepErrorCurve | null {
  const m = taskRows(chain);
  const frames = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount));
  const E = taskPoint(chain, frames, new Float64Array(m), 16 * chain.jointCount + 12);
  const G = taskPoint(chain, goal, new Float64Array(m));
  const diff = new Float64Array(m);
  for (let r = 0; r < m; r++) diff[r] = G[r] - E[r];
  const distance = norm2(diff, 0, m);
  if (!(distance > minDistance)) return null;
  const count = alphas.length;
  const linearization = new Float64Array(count),
    tracking = new Float64Array(count),
    remaining = new Float64Array(count);
  // the step as the method takes it, but whole: no joint-step limit, no rejection, no restart
  const safeguards = o.safeguards.filter(
    (s) => s === 'variable-damping' || s === 'error-scaled-damping',
  );
  const solver = new IKSolver(chain, theta, {
    ...solverOptions({ method: o.method, lambda: o.lambda, maxStep: distance, safeguards }),
    restarts: 0,
  });
  solver.setGoal({ position: [goal[0], goal[1], goal[2]] });
  const P = new Float64Array(m);
  for (let a = 0; a < count; a++) {
    const alpha = alphas[a];
    solver.setOptions({ maxStep: alpha * distance });
    solver.setTheta(theta);
    const rec = solver.step();
    computeFrames(chain, rec.theta, frames);
    taskPoint(chain, frames, P, 16 * chain.jointCount + 12);
    for (let r = 0; r < m; r++) diff[r] = P[r] - (E[r] + rec.dX[r]);
    linearization[a] = norm2(diff, 0, m);
    tracking[a] = rec.trackingError;
    for (let r = 0; r < m; r++) diff[r] = G[r] - P[r];
    remaining[a] = norm2(diff, 0, m);
  }
  return { alpha: Float64Array.from(alphas), linearization, tracking, remaining, distance };
}

// ---------------------------------------------------------------------------------------------
// sweeps: the one-sided Jacobi SVD of J, sweep by sweep
// ---------------------------------------------------------------------------------------------

export interface SweepData {
  /** Largest column cosine seen in each sweep. */
  readonly offness: Float64Array;
  /** The stopping tolerance √ℓ·ε (ℓ = the length of the rows Jacobi rotates). */
  readonly tolerance: number;
  readonly sweeps: number;
  readonly converged: boolean;
  readonly preconditioned: boolean;
  readonly sigma: Float64Array;
  readonly m: number;
  readonly n: number;
}

/**
 * The sweeps of the reference kernel (src/solver/svd/reference.ts, the plain sweep as the lesson
 * describes it: de Rijk's sort, then the pairs in row order), not of a faster kernel for k = 3 or
 * k = 6, whose pairs go in another order.
 */
export function sweepData(J: ArrayLike<number>, m: number, n: number): SweepData {
  const r = svd(J, m, n, { kernel: 'reference' });
  const rowLength = r.preconditioned ? r.k : Math.max(m, n);
  return {
    offness: Float64Array.from(r.offness),
    tolerance: rotationTolerance(rowLength),
    sweeps: r.sweeps,
    converged: r.converged,
    preconditioned: r.preconditioned,
    sigma: Float64Array.from(r.S),
    m,
    n,
  };
}

// ---------------------------------------------------------------------------------------------
// Goal paths: lambda-tradeoff and path-compare
// ---------------------------------------------------------------------------------------------

export const DEFAULT_LAMBDAS: readonly number[] = [0, 0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1];

/** λ values from a `lambdas=` option: finite and ≥ 0, sorted, without repeats; the default when none. */
export function parseLambdas(option: string | undefined): number[] {
  if (option === undefined) return [...DEFAULT_LAMBDAS];
  const vs = option
    .split(',')
    .map(parseNumberOption)
    .filter((v) => Number.isFinite(v) && v >= 0);
  const out = [...new Set(vs)].sort((a, b) => a - b);
  return out.length ? out : [...DEFAULT_LAMBDAS];
}

// ---------------------------------------------------------------------------------------------
// svd-accuracy: relative errors against exact decimal σ
// ---------------------------------------------------------------------------------------------

/** A decimal string as D·10^E (D ≥ 0 an integer) with its sign. */
function parseDecimal(s: string): { neg: boolean; D: bigint; E: number } {
  const m = /^\s*([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?\s*$/.exec(s);
  if (!m || (m[2] === '' && (m[3] ?? '') === ''))
    throw new RangeError(`not a decimal number: "${s}"`);
  const frac = m[3] ?? '';
  return {
    neg: m[1] === '-',
    D: BigInt((m[2] + frac).replace(/^0+(?=\d)/, '') || '0'),
    E: Number(m[4] ?? 0) - frac.length,
  };
}

/** A finite double as M·2^P exactly (M ≥ 0 an integer). */
function decomposeDouble(x: number): { neg: boolean; M: bigint; P: number } {
  const dv = new DataView(new ArrayBuffer(8));
  dv.setFloat64(0, x);
  const hi = dv.getUint32(0),
    lo = dv.getUint32(4);
  const neg = hi >>> 31 === 1,
    e = (hi >>> 20) & 0x7ff;
  const f = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  return e === 0 ? { neg, M: f, P: -1074 } : { neg, M: f | (1n << 52n), P: e - 1075 };
}

function ratioToNumber(a: bigint, b: bigint): number {
  if (a === 0n) return 0;
  const shift = 20 - (a.toString().length - b.toString().length);
  const q = shift >= 0 ? (a * 10n ** BigInt(shift)) / b : a / (b * 10n ** BigInt(-shift));
  return Number(q) / 10 ** shift;
}

/**
 * |x − s|/|s| for a double x and an exact decimal s, computed exactly (in BigInt) and rounded
 * once: 0 only when x equals s, so a result within half an ulp of s still shows its error.
 */
export function relativeErrorToDecimal(x: number, exact: string): number {
  if (!Number.isFinite(x)) return Infinity;
  const s = parseDecimal(exact);
  if (s.D === 0n) return x === 0 ? 0 : Infinity;
  const d = decomposeDouble(x);
  // x = ±M·2^P, s = ±D·10^E; bring both to the common denominator 2^max(0,−P)·10^max(0,−E)
  const X = d.M * 2n ** BigInt(Math.max(d.P, 0)) * 10n ** BigInt(Math.max(0, -s.E));
  const S = s.D * 10n ** BigInt(Math.max(s.E, 0)) * 2n ** BigInt(Math.max(0, -d.P));
  const xs = d.neg && d.M !== 0n ? -X : X,
    ss = s.neg ? -S : S;
  const diff = xs - ss;
  return ratioToNumber(diff < 0n ? -diff : diff, S);
}

export interface AccuracyRow {
  /** 1-based. */
  readonly i: number;
  /** The exact σ_i as given (a decimal string). */
  readonly exact: string;
  readonly ours: number;
  readonly oursError: number;
  readonly other: number | null;
  readonly otherError: number | null;
}

/**
 * Our svd()'s σ_i beside the exact ones, and optionally another SVD's σ_i (sorted descending
 * here), each with its relative error.
 */
export function svdAccuracyRows(
  A: readonly (readonly number[])[],
  exact: readonly string[],
  other: ArrayLike<number> | null,
): AccuracyRow[] {
  const m = A.length,
    n = A[0]?.length ?? 0;
  const S = svd(A.flat(), m, n).S;
  const o = other ? Array.from(other).sort((a, b) => b - a) : null;
  return exact.map((e, i) => ({
    i: i + 1,
    exact: e,
    ours: S[i],
    oursError: relativeErrorToDecimal(S[i], e),
    other: o ? (o[i] ?? null) : null,
    otherError: o && o[i] !== undefined ? relativeErrorToDecimal(Math.abs(o[i]), e) : null,
  }));
}

// ------------------------------------------------------------------ convergence

/** The methods the convergence plot compares, each under the lecture's iteration. */
export const CONVERGENCE_METHODS = ['pinv', 'dls', 'dls-error-scaled', 'transpose', 'ccd'] as const;
export type ConvergenceMethod = (typeof CONVERGENCE_METHODS)[number];

export interface ConvergenceCurve {
  readonly method: ConvergenceMethod;
  /** ‖G − E‖ before the first iteration (index 0) and after each one (CCD: each sweep). */
  readonly errors: Float64Array;
  /** Whether it reached ‖G − E‖ < the stopping floor within the iterations. */
  readonly reached: boolean;
}

/** The convergence plot stops a curve below this × the chain's scale (machine precision, near enough). */
export const CONVERGENCE_FLOOR = 1e-13;

/**
 * ‖G − E‖ per iteration from Θ₀ toward G for each method: the pseudoinverse, DLS at a fixed λ,
 * DLS with error-scaled damping (λ² × min(1, ‖dX‖/maxStep)), the Jacobian transpose (Buss's
 * α), and CCD (one sweep per iteration, ccd.ts). The lecture's iteration otherwise: no joint-step
 * limit, no rejection, no restart; the largest ‖dX‖ is `maxStep` (default the chain's scale).
 */
export function convergenceCurves(
  chain: Chain,
  theta0: ArrayLike<number>,
  goal: ArrayLike<number>,
  o: { lambda: number; maxStep?: number; iterations: number },
  methods: readonly ConvergenceMethod[] = CONVERGENCE_METHODS,
): ConvergenceCurve[] {
  const floor = CONVERGENCE_FLOOR * chain.scale;
  return methods.map((method) => {
    const errors = new Float64Array(o.iterations + 1);
    let count = 0;
    if (method === 'ccd') {
      const r = ccdSolve(chain, theta0, goal, {
        tolerance: floor,
        maxSweeps: o.iterations,
        trace: true,
      });
      errors[count++] = r.initialError;
      for (const e of r.trace ?? []) errors[count++] = e;
      return { method, errors: errors.slice(0, count), reached: r.error < floor };
    }
    const m: IKMethod = method === 'dls-error-scaled' ? 'dls' : method;
    const safeguards: Safeguard[] = method === 'dls-error-scaled' ? ['error-scaled-damping'] : [];
    const solver = new IKSolver(chain, theta0, {
      ...solverOptions({ method: m, lambda: o.lambda, maxStep: o.maxStep, safeguards }),
      tolerance: floor,
      maxIterations: o.iterations,
      restarts: 0,
    });
    solver.setGoal({ position: [goal[0], goal[1], goal[2]] });
    // a record's ‖G − E‖ is the one at the start of its iteration: record k holds the error after k iterations
    for (let i = 0; i <= o.iterations; i++) {
      const rec = solver.step();
      errors[count++] = rec.positionError;
      if (rec.status !== 'running') break;
    }
    return { method, errors: errors.slice(0, count), reached: errors[count - 1] < floor };
  });
}

// ------------------------------------------------------------------ normal equations against the SVD

export interface NormalEquationsPoint {
  /** δ of J = [[1, 1], [1, 1 + δ]]: two nearly parallel columns. */
  readonly delta: number;
  /** κ(J) = σ₁/σ₂, from our SVD. */
  readonly kappa: number;
  /** ‖x − x*‖/‖x*‖ for x = J⁺b by the SVD, x = Σ v_i (u_iᵀ b)/σ_i. */
  readonly svd: number;
  /** The same for x = Jᵀ(JJᵀ)⁻¹b, the normal equations, solved by Cholesky. */
  readonly normal: number;
}

/**
 * J⁺b two ways for J = [[1, 1], [1, c]], c = 1 + δ rounded to a double, δ = 10^(−k/2) for
 * k = 1 … 17 (κ(J) from about 6 to 10⁹), and b = (1, 0) and (0, 1) (the larger error of the
 * two). The reference is exact to rounding: c − 1 is exact (Sterbenz), so x* = J⁻¹b =
 * (c, −1)/(c − 1) and (−1, 1)/(c − 1) each take one correctly rounded division. κ(JJᵀ) = κ(J)²:
 * the normal equations lose about twice as many digits as the SVD. A relative error is capped
 * at 1 (no correct digit; a Cholesky that breaks down counts as 1).
 */
export function normalEquationsCurve(): NormalEquationsPoint[] {
  const out: NormalEquationsPoint[] = [];
  for (let k = 1; k <= 17; k++) {
    const c = 1 + 10 ** (-k / 2),
      d = c - 1;
    const J = [1, 1, 1, c];
    const f = svd(J, 2, 2);
    let eSvd = 0,
      eNormal = 0;
    for (const [b, exact] of [
      [
        [1, 0],
        [c / d, -1 / d],
      ],
      [
        [0, 1],
        [-1 / d, 1 / d],
      ],
    ] as const) {
      const rel = (x: number[]) =>
        Math.min(
          1,
          Math.hypot(x[0] - exact[0], x[1] - exact[1]) / Math.hypot(exact[0], exact[1]),
        ) || 0;
      // the SVD: x = Σ_i v_i (u_iᵀ b)/σ_i
      const xs = [0, 0];
      for (let i = 0; i < 2; i++) {
        const t = (f.U[i] * b[0] + f.U[2 + i] * b[1]) / f.S[i];
        xs[0] += t * f.V[i];
        xs[1] += t * f.V[2 + i];
      }
      // the normal equations: (JJᵀ) y = b by Cholesky, then x = Jᵀ y
      const a11 = J[0] * J[0] + J[1] * J[1],
        a21 = J[0] * J[2] + J[1] * J[3],
        a22 = J[2] * J[2] + J[3] * J[3];
      const l11 = Math.sqrt(a11),
        l21 = a21 / l11,
        l22 = Math.sqrt(a22 - l21 * l21);
      const z0 = b[0] / l11,
        z1 = (b[1] - l21 * z0) / l22;
      const y1 = z1 / l22,
        y0 = (z0 - l21 * y1) / l11;
      const xn = [J[0] * y0 + J[2] * y1, J[1] * y0 + J[3] * y1];
      eSvd = Math.max(eSvd, rel(xs));
      eNormal = Math.max(eNormal, Number.isFinite(xn[0]) && Number.isFinite(xn[1]) ? rel(xn) : 1);
    }
    out.push({ delta: d, kappa: f.S[0] / f.S[1], svd: eSvd, normal: eNormal });
  }
  return out;
}

// ------------------------------------------------------------------ Euler angles against slerp

export interface TurnCurves {
  readonly t: Float64Array;
  /** Degrees turned from key A: for slerp along the shortest arc, and for the naive Euler in-between. */
  readonly slerpAngle: Float64Array;
  readonly eulerAngle: Float64Array;
  /** Degrees the body's z-axis tips away from the world's vertical, for each. */
  readonly slerpTilt: Float64Array;
  readonly eulerTilt: Float64Array;
}

/**
 * Key A = no rotation, key B = a half turn about z, written (roll, pitch, yaw) = (180°, 180°, 0°)
 * (R = R_z(yaw) R_y(pitch) R_x(roll), and R_y(π) R_x(π) = R_z(π)). The naive in-between
 * interpolates the three angles, R(t) = R_y(πt) R_x(πt); slerp turns about z, R(t) = R_z(πt).
 * The angle of a rotation is acos((tr R − 1)/2); the tilt is acos(R₃₃), the angle between the
 * body's z-axis R e_z and e_z.
 */
export function eulerSlerpCurves(count = 101): TurnCurves {
  const t = new Float64Array(count),
    sa = new Float64Array(count),
    ea = new Float64Array(count),
    st = new Float64Array(count),
    et = new Float64Array(count);
  const deg = 180 / Math.PI,
    clamp = (x: number) => Math.min(1, Math.max(-1, x));
  for (let i = 0; i < count; i++) {
    const u = i / (count - 1),
      a = Math.PI * u,
      c = Math.cos(a);
    t[i] = u;
    // R_y(a) R_x(a) = [[c, s·s, s·c], [0, c, −s], [−s, c·s, c·c]]: trace c + c + c², R₃₃ = c²
    ea[i] = Math.acos(clamp((2 * c + c * c - 1) / 2)) * deg;
    et[i] = Math.acos(clamp(c * c)) * deg;
    // R_z(a): turned by a, and its z-axis never tips
    sa[i] = a * deg;
    st[i] = 0;
  }
  return { t, slerpAngle: sa, eulerAngle: ea, slerpTilt: st, eulerTilt: et };
}

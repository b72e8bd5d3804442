/**
 * The null space of the task Jacobian: the joint motions that leave the end effector where it is
 * (to first order), and the secondary task that uses them (Liégeois 1977; Siciliano 1990):
 *     dΘ = J⁺dX + (I − J⁺J) z.
 *
 * From the SVD J = Σ_i σ_i u_i v_iᵀ, J⁺J = Σ_{σ_i > cut} v_i v_iᵀ, the orthogonal projector on
 * the row space, so that
 *     I − J⁺J = I − Σ_{σ_i > cut} v_i v_iᵀ,    cut = rcond·σ_max,
 * the same relative cut-off the pseudoinverse uses (inverse.ts): a direction the pseudoinverse
 * counts as singular counts as null here. The number of σ_i above the cut-off is the numerical
 * rank r; I − J⁺J then projects on a space of dimension n − r (the redundancy, 1 for arm7 with a
 * pose goal: the elbow's swivel about the shoulder–wrist line).
 *
 * Only the first r columns of the thin V are needed, so the factors of the iteration's own SVD
 * serve (no second factorization, no full V). The projection is written as modified
 * Gram–Schmidt, z ← z − v_i (v_iᵀ z) for i < r in turn: the same result as z − Σ v_i v_iᵀ z in
 * exact arithmetic, more accurate in floating point, and `out` may be `z`.
 *
 * selfMotion() walks along that null space: the "self-motion" of a redundant arm, which moves
 * the joints while the hand stays put. It is not per-frame code; it allocates its workspaces.
 */
import type { Chain } from '../chain.ts';
import { computeFrames, jacobianFromFrames } from '../kinematics.ts';
import { DEFAULT_RCOND, applyGains, pinvGains } from '../inverse.ts';
import { norm2, quatFromMat4, rotationVectorBetween } from '../linalg.ts';
import { SVDWorkspace, svdInto } from '../svd/index.ts';
import { taskJacobian, taskRows, taskSelection } from '../task.ts';

/**
 * Numerical rank r: the number of σ_i (descending, k of them) with σ_i > rcond·σ_max and σ_i > 0,
 * the σ_i the pseudoinverse inverts.
 */
export function numericalRank(S: ArrayLike<number>, k: number, rcond = DEFAULT_RCOND): number {
  const cut = rcond * S[0];
  let r = 0;
  while (r < k && S[r] > cut && S[r] > 0) r++;
  return r;
}

/**
 * out = (I − J⁺J) z = z − Σ_{i<rank} v_i (v_iᵀ z), with V the n×k right factor of J (row-major,
 * orthonormal columns, as SVDResult.V) and `rank` from numericalRank. `out` may be `z`.
 * Allocation-free, and it takes no double argument (see linalg.norm2Into): IKSolver.step()
 * calls it once a step.
 */
export function projectNullSpace(
  out: Float64Array,
  V: ArrayLike<number>,
  n: number,
  k: number,
  rank: number,
  z: ArrayLike<number>,
): Float64Array {
  if (out !== z) for (let j = 0; j < n; j++) out[j] = z[j];
  for (let i = 0; i < rank; i++) {
    // c = v_iᵀ out;  out ← out − c v_i
    let c = 0;
    for (let j = 0; j < n; j++) c += V[j * k + i] * out[j];
    if (c === 0) continue;
    for (let j = 0; j < n; j++) out[j] -= c * V[j * k + i];
  }
  return out;
}

/**
 * The null-space projector P = I − J⁺J = I − Σ_{i<rank} v_i v_iᵀ (n×n row-major) into `out`
 * (n² entries). P is symmetric and idempotent (P² = P), and J·P = 0.
 */
export function nullSpaceProjector(
  out: Float64Array,
  V: ArrayLike<number>,
  n: number,
  k: number,
  rank: number,
): Float64Array {
  if (out.length < n * n)
    throw new RangeError(
      `nullSpaceProjector: out has ${out.length} entries, an ${n}×${n} projector needs ${n * n}`,
    );
  if (!(Number.isInteger(rank) && rank >= 0 && rank <= k))
    throw new RangeError(
      `nullSpaceProjector: rank must be an integer from 0 to k = ${k} (got ${rank})`,
    );
  for (let a = 0; a < n; a++) {
    for (let b = 0; b < n; b++) {
      let s = a === b ? 1 : 0;
      for (let i = 0; i < rank; i++) s -= V[a * k + i] * V[b * k + i];
      out[a * n + b] = s;
    }
  }
  return out;
}

/**
 * The gradient of the joint-limit objective into `out` (length n):
 *     H(Θ) = ½ Σ_j ((θ_j − mid_j)/(max_j − min_j))²,   ∂H/∂θ_j = (θ_j − mid_j)/(max_j − min_j)²,
 * over the joints with both limits finite (the others contribute 0). The null-space task of
 * nullSpace 'limits' is z = −k ρ ∇H (ρ: jointLimitStepScale): moving along −∇H in the null space takes the joints toward
 * the middle of their ranges without moving the hand (Liégeois 1977). Allocation-free, and no
 * double argument (IKSolver.step() calls it; k is applied there).
 */
export function jointLimitGradient(
  out: Float64Array,
  chain: Chain,
  theta: ArrayLike<number>,
): Float64Array {
  const lo = chain.lower,
    hi = chain.upper;
  for (let j = 0; j < chain.n; j++) {
    const a = lo[j],
      b = hi[j];
    const range = b - a;
    // a joint with a limit missing has range ∞ (or NaN for −∞…−∞): it contributes 0
    out[j] = range > 0 && range < Infinity ? (theta[j] - 0.5 * (a + b)) / (range * range) : 0;
  }
  return out;
}

/**
 * ρ = min_j (max_j − min_j)² over the joints with both limits finite (0 when there are none):
 * 1/ρ is the largest curvature of H (∇²H = diag(1/(max_j − min_j)²)), so that the step
 * z = −k ρ ∇H of nullSpace 'limits' is gradient descent on H with the step k/L, L = 1/ρ: k = 1
 * takes the narrowest joint to the middle of its range in one step, as k = 1 takes Θ to θ_home
 * for 'home', and one gain k means the same for both objectives. (Unscaled, z = −k ∇H contracts
 * joint j by only k/(max_j − min_j)² per iteration, 3 % for arm7 at k = 0.5: the self-motion
 * then never settles, and the hand's second-order drift keeps ‖G − E‖ above the tolerance.)
 */
export function jointLimitStepScale(chain: Chain): number {
  let rho = Infinity;
  for (let j = 0; j < chain.n; j++) {
    const range = chain.upper[j] - chain.lower[j];
    if (range > 0 && range < Infinity && range * range < rho) rho = range * range;
  }
  return rho < Infinity ? rho : 0;
}

/** H(Θ) = ½ Σ_j ((θ_j − mid_j)/(max_j − min_j))² over the joints with both limits finite (see jointLimitGradient). */
export function jointLimitObjective(chain: Chain, theta: ArrayLike<number>): number {
  let h = 0;
  for (let j = 0; j < chain.n; j++) {
    const range = chain.upper[j] - chain.lower[j];
    if (!(range > 0 && range < Infinity)) continue;
    const d = (theta[j] - 0.5 * (chain.lower[j] + chain.upper[j])) / range;
    h += 0.5 * d * d;
  }
  return h;
}

/**
 * Which joints move which: out[k·n + j] = 1 when joint k is a strict ancestor of joint j (moving
 * θ_k moves joint j's frame T_j), else 0. A serial chain's is 1 for k < j. Allocates (set-up).
 */
export function jointAncestry(chain: Chain): Uint8Array {
  const n = chain.n,
    out = new Uint8Array(n * n);
  for (let j = 0; j < n; j++)
    for (let k = chain.parents[j]; k >= 0; k = chain.parents[k]) out[k * n + j] = 1;
  return out;
}

/**
 * ∂(v_j, ω_j)/∂θ_k, the derivative of column j of one effector's 6-row Jacobian by joint k, into
 * out[0 … 5] (v then ω), from that Jacobian itself: J row-major, rows v_x v_y v_z ω_x ω_y ω_z of n
 * columns each, starting at J[o]. Joint k turns (or, prismatic, slides) everything after it, so
 * with u the axes, P the origins and E the effector (the columns of kinematics.ts):
 *     k = j, or k before j:  ∂v_j = ω_k × v_j,   ∂ω_j = ω_k × ω_j
 *     k after j:             ∂v_j = ω_j × v_k,   ∂ω_j = 0
 * (revolute k before j: ∂u_j = u_k × u_j, ∂(E − P_j) = u_k × (E − P_j), and the Jacobi identity;
 * after j: ∂E = u_k × (E − P_k) = v_k; a prismatic joint has ω = 0 and v = u). "Before" is
 * `ancestry` (jointAncestry); a joint that does not move the effector has a zero column, and the
 * products are then 0. Scaling the v rows by a and the ω rows by b scales the result by b: a
 * weighted J gives the weighted derivative × b. Exact (tests: central differences of the
 * Jacobian). Allocation-free.
 */
export function jacobianDerivative(
  out: Float64Array,
  J: ArrayLike<number>,
  o: number,
  n: number,
  ancestry: Uint8Array,
  j: number,
  k: number,
): Float64Array {
  const before = k === j || ancestry[k * n + j] === 1;
  // ∂v_j = ω_a × v_b
  const a = before ? k : j,
    b = before ? j : k;
  crossColumns(out, 0, J, o, n, a, 3, b, 0);
  if (before) crossColumns(out, 3, J, o, n, k, 3, j, 3);
  else out[3] = out[4] = out[5] = 0;
  return out;
}

/** out[at … at+2] = (rows r…r+2 of column a) × (rows q…q+2 of column b) of J (n columns, from o). */
function crossColumns(
  out: Float64Array,
  at: number,
  J: ArrayLike<number>,
  o: number,
  n: number,
  a: number,
  r: number,
  b: number,
  q: number,
): void {
  const a0 = J[o + r * n + a],
    a1 = J[o + (r + 1) * n + a],
    a2 = J[o + (r + 2) * n + a];
  const b0 = J[o + q * n + b],
    b1 = J[o + (q + 1) * n + b],
    b2 = J[o + (q + 2) * n + b];
  out[at] = a1 * b2 - a2 * b1;
  out[at + 1] = a2 * b0 - a0 * b2;
  out[at + 2] = a0 * b1 - a1 * b0;
}

// ---------------------------------------------------------------------------------------------
// Self-motion (allocating; for lessons, the console and tests)
// ---------------------------------------------------------------------------------------------

/** selfMotion: the largest joint-space arc length of one substep when `substeps` is not given. */
export const SELF_MOTION_MAX_SUBSTEP = 0.01;
/** selfMotion: pseudoinverse steps at most per substep that bring E back to its start. */
export const SELF_MOTION_CORRECTIONS = 4;
/** selfMotion: a correction stops once the hand's drift is below this × (1 + the chain's scale). */
export const SELF_MOTION_DRIFT_TOLERANCE = 1e-15;
/**
 * selfMotion: the walk stops when the preferred direction's projection on the null space is
 * shorter than this (relative to the direction's own length): the null space is empty there,
 * or orthogonal to the direction.
 */
export const SELF_MOTION_MIN_PROJECTION = 1e-9;

export interface SelfMotionOptions {
  /**
   * Also hold the hand's orientation (the task's angular rows, task.ts): arm7 then has a 1-D
   * null space, the elbow's swivel. Default false: position only (2 rows planar, 3 spatial).
   */
  orientation?: boolean;
  /**
   * The preferred joint-space direction d (length n): every substep moves along the normalized
   * (I − J⁺J) d. Default: the previous substep's null direction (at the start, `previous`); else the null vector
   * that P = I − J⁺J gives for the joint with the largest P_jj (for a 1-D null space: ± the last
   * right singular vector), signed so that its first entry of |·| > 1e-9 (joint 1, unless joint 1
   * does not take part) is positive. A zero vector counts as none.
   */
  direction?: ArrayLike<number>;
  /**
   * Without `direction`: the null direction a previous walk ended with (SelfMotionResult.direction),
   * which the first substep then continues (the default rule, carried across calls: two walks of
   * ds/2 so chained take the same substeps as one of ds).
   */
  previous?: ArrayLike<number>;
  /** Substeps; default ceil(|ds| / SELF_MOTION_MAX_SUBSTEP). */
  substeps?: number;
  /** Relative cut-off of J⁺ and of the null space. Default DEFAULT_RCOND (the solver's). */
  rcond?: number;
}

export interface SelfMotionResult {
  /** Θ after the motion (the `out` passed in, if one was). */
  theta: Float64Array;
  /** ‖E − E_start‖ at the end (world units): the hand's drift, roundoff when all went well. */
  drift: number;
  /** With `orientation`: the rotation (rad) from the start orientation to the end one; else 0. */
  orientationDrift: number;
  /** The joint-space path length actually travelled, Σ ‖Θ_{s+1} − Θ_s‖ over the substeps (≈ |ds|). */
  length: number;
  /** The unit null direction of the last substep (continue a walk by passing it as `previous`); zeros if none was taken. */
  direction: Float64Array;
  /** Dimension n − r of the null space at the last pose evaluated. */
  nullity: number;
  /** Substeps taken (fewer than asked when the null space ran out). */
  substeps: number;
}

/**
 * Self-motion: move Θ by a joint-space arc length `ds` along the null space of the task
 * Jacobian, keeping the end effector where it is. Each substep of length h = ds/substeps:
 *   1. J(Θ), its SVD and rank r; u = (I − J⁺J) d / ‖(I − J⁺J) d‖ for the preferred direction d;
 *   2. Θ ← Θ + h u (E moves only to second order, O(h²));
 *   3. Θ ← Θ + J⁺ (X_start − X(Θ)), up to SELF_MOTION_CORRECTIONS times: E back to its start
 *      (and, with `orientation`, the orientation back to its start).
 * Negative ds walks the other way. Joint limits are not applied: a self-motion that crosses one
 * shows where the swivel runs out. Θ is checked (length n, finite); the walk stops early if the
 * null space is empty (a non-redundant task) or orthogonal to d.
 */
export function selfMotion(
  chain: Chain,
  theta: ArrayLike<number>,
  ds: number,
  opts: SelfMotionOptions = {},
  out?: Float64Array,
): SelfMotionResult {
  chain.checkTheta(theta);
  if (!Number.isFinite(ds))
    throw new RangeError(`selfMotion: ds must be a finite number (got ${String(ds)})`);
  const n = chain.n,
    orientation = opts.orientation ?? false,
    m = taskRows(chain, orientation);
  const rcond = opts.rcond ?? DEFAULT_RCOND;
  if (!(rcond >= 0 && Number.isFinite(rcond)))
    throw new RangeError(
      `selfMotion: opts.rcond must be a finite number ≥ 0 (got ${String(rcond)})`,
    );
  const substeps = opts.substeps ?? Math.max(1, Math.ceil(Math.abs(ds) / SELF_MOTION_MAX_SUBSTEP));
  if (!(Number.isInteger(substeps) && substeps >= 1 && substeps <= 1e6)) {
    throw new RangeError(
      `selfMotion: opts.substeps must be an integer from 1 to 10⁶ (got ${String(substeps)})`,
    );
  }
  let preferred: Float64Array | null = null;
  if (opts.direction !== undefined) {
    chain.checkTheta(opts.direction, 'selfMotion: opts.direction');
    preferred = Float64Array.from(opts.direction);
    if (!(norm2(preferred, 0, n) > 0)) preferred = null; // zero: no preference (a result's direction after a walk that could not move)
  }
  if (opts.previous !== undefined) chain.checkTheta(opts.previous, 'selfMotion: opts.previous');
  if (out !== undefined && out.length !== n)
    throw new RangeError(`selfMotion: out has ${out.length} entries; the chain has ${n} joints`);
  const th = out ?? new Float64Array(n);
  if (th !== theta) for (let j = 0; j < n; j++) th[j] = theta[j];

  const frames = new Float64Array(16 * chain.frameCount),
    J6 = new Float64Array(6 * n),
    J = new Float64Array(m * n);
  const sel = taskSelection(chain, orientation, new Float64Array(36));
  const ws = new SVDWorkspace();
  const P = new Float64Array(n * n),
    u = new Float64Array(n),
    prev = new Float64Array(n),
    before = new Float64Array(n);
  const dX6 = new Float64Array(6),
    dX = new Float64Array(m),
    step = new Float64Array(n);
  const gains = new Float64Array(Math.min(m, n)),
    quat = new Float64Array(4);
  const eo = 16 * chain.jointCount;

  computeFrames(chain, th, frames);
  const E0 = frames.slice(eo + 12, eo + 15);
  const q0 = Float64Array.from(quatFromMat4(quat, frames, eo));
  /** J(Θ) of the task rows and its SVD at the current frames; returns the rank. */
  const factor = (): number => {
    jacobianFromFrames(chain, frames, J6);
    taskJacobian(chain, J6, m, J);
    svdInto(ws, J, m, n);
    return numericalRank(ws.S, ws.k, rcond);
  };
  /** dX = S·(E_start − E, rotation to the start orientation), from the current frames; returns ‖E_start − E‖. */
  const taskError = (): number => {
    for (let c = 0; c < 3; c++) dX6[c] = E0[c] - frames[eo + 12 + c];
    if (orientation) rotationVectorBetween(dX6, 3, q0, quatFromMat4(quat, frames, eo));
    else dX6[3] = dX6[4] = dX6[5] = 0;
    for (let r = 0; r < m; r++) {
      let s = 0;
      for (let c = 0; c < 6; c++) s += sel[r * 6 + c] * dX6[c];
      dX[r] = s;
    }
    return norm2(dX6, 0, 3);
  };

  const h = ds / substeps,
    driftTol = SELF_MOTION_DRIFT_TOLERANCE * (1 + chain.scale);
  let rank = factor(),
    length = 0,
    taken = 0,
    havePrev = false;
  if (opts.previous !== undefined && !preferred && norm2(opts.previous, 0, n) > 0) {
    prev.set(opts.previous);
    havePrev = true;
  }
  for (let s = 0; s < substeps; s++) {
    if (s > 0) rank = factor();
    // 1. the unit null direction u = (I − J⁺J) d / ‖(I − J⁺J) d‖
    if (preferred || havePrev) {
      const d = preferred ?? prev;
      projectNullSpace(u, ws.V, n, ws.k, rank, d);
      const len = norm2(u, 0, n);
      if (!(len > SELF_MOTION_MIN_PROJECTION * norm2(d, 0, n))) break;
      for (let j = 0; j < n; j++) u[j] /= len;
    } else {
      // the first substep, no preferred direction: the column of P with the largest P_jj
      // (P_jj = ‖P e_j‖², and Σ_j P_jj = n − r, so the largest is ≥ (n − r)/n), normalized
      if (rank >= n) break;
      nullSpaceProjector(P, ws.V, n, ws.k, rank);
      let jb = 0;
      for (let j = 1; j < n; j++) if (P[j * n + j] > P[jb * n + jb]) jb = j;
      for (let j = 0; j < n; j++) u[j] = P[j * n + jb];
      const len = norm2(u, 0, n);
      if (!(len > SELF_MOTION_MIN_PROJECTION)) break;
      let sign = 0;
      for (let j = 0; j < n && sign === 0; j++)
        if (Math.abs(u[j]) > 1e-9 * len) sign = u[j] > 0 ? 1 : -1;
      for (let j = 0; j < n; j++) u[j] *= sign / len;
    }
    prev.set(u);
    havePrev = true;
    // 2. Θ ← Θ + h u
    before.set(th);
    for (let j = 0; j < n; j++) th[j] += h * u[j];
    computeFrames(chain, th, frames);
    // 3. E back to E_start: Θ ← Θ + J⁺ dX, a couple of times (Newton's method, quadratic)
    for (let c = 0; c < SELF_MOTION_CORRECTIONS; c++) {
      const drift = taskError();
      if (drift <= driftTol && (!orientation || norm2(dX6, 3, 3) <= SELF_MOTION_DRIFT_TOLERANCE))
        break;
      factor();
      pinvGains(gains, ws.S, ws.k, rcond);
      applyGains(step, ws, dX, gains);
      for (let j = 0; j < n; j++) th[j] += step[j];
      computeFrames(chain, th, frames);
    }
    for (let j = 0; j < n; j++) step[j] = th[j] - before[j];
    length += norm2(step, 0, n);
    taken++;
  }
  // the end: the drift, and the null space's dimension at the final pose
  const drift = taskError();
  const orientationDrift = orientation ? norm2(dX6, 3, 3) : 0;
  rank = factor();
  return {
    theta: th,
    drift,
    orientationDrift,
    length,
    direction: prev,
    nullity: n - rank,
    substeps: taken,
  };
}

/**
 * Cyclic coordinate descent (CCD): inverse kinematics one joint at a time, with no Jacobian and
 * no inverse (Wang & Chen 1991, "A combined optimization method for solving the inverse
 * kinematics problem of mechanical manipulators", IEEE Trans. Robotics and Automation 7(4);
 * Kenwright 2012, "Inverse kinematics – cyclic coordinate descent (CCD)", Journal of Graphics
 * Tools 16(4)).
 *
 * One sweep visits the joints from the last (nearest the end effector E) to the first. Each
 * visit moves joint j alone, the others held, to the value that brings E closest to the goal G:
 *
 *   revolute j, world axis u_j through P_j:
 *     a = E − P_j,  b = G − P_j,  projected onto the plane ⟂ u_j:
 *     a⊥ = a − (a·u_j) u_j,  b⊥ = b − (b·u_j) u_j
 *     Δ = atan2((a⊥ × b⊥)·u_j, a⊥·b⊥)            ((a⊥ × b⊥)·u_j = (a × b)·u_j)
 *     θ_j ← θ_j + Δ, then into the limits (below)
 *     E ← P_j + Rot(u_j, δ) a,  δ the change actually made
 *   prismatic j, world axis u_j:
 *     θ_j ← clamp(θ_j + (G − E)·u_j, lo_j, hi_j),   E ← E + δ u_j
 *
 * Why each visit is the exact minimizer of ‖G − E‖ over θ_j alone. Turning joint j by φ moves E
 * to P_j + Rot(u_j, φ) a, and
 *   ‖G − E(φ)‖² = ‖b‖² + ‖a‖² − 2 (a·u_j)(b·u_j) − 2 ‖a⊥‖ ‖b⊥‖ cos(φ − Δ),
 * a function of the angular distance |φ − Δ| (mod 2π) alone, strictly increasing in it when
 * a⊥, b⊥ ≠ 0: unimodal on the circle, least at φ = Δ, greatest at Δ + π. On an arc of limits
 * [lo, hi] the least value is therefore at the feasible angle nearest to θ_j + Δ *in angular
 * distance*: θ_j + Δ itself when a 2π-representative of it lies in [lo, hi], else the end of the
 * arc nearer to it around the circle. That is what the wrap below computes (wrap θ_j + Δ into
 * the window [c − π, c + π) about the centre c = (lo + hi)/2, then clamp); a plain clamp of
 * θ_j + Δ can pick the farther end (lo = −1, hi = 1, θ_j + Δ = 3.9: clamp gives 1, at angular
 * distance 2.9; −1 is at 1.38). For a prismatic joint ‖G − E‖² is a convex quadratic in θ_j,
 * so the clamp of its minimizer is the constrained minimizer.
 *
 * Guarantees (θ within the limits at the start; in exact arithmetic):
 *   • no update increases ‖G − E‖ (each minimizes it over a set holding the current θ_j), with
 *     or without limits; so the error is non-increasing per joint and per sweep, and converges;
 *   • out is within the limits after a sweep (a joint given outside its limits is brought in;
 *     that first move may raise the error);
 *   • no Jacobian, no matrix inverse, no singular-value threshold: each update is bounded, O(1),
 *     and a sweep is one forward kinematics plus O(n).
 * Not guaranteed: convergence to G. The limit can be a point where no single joint helps (a
 * joint limit, a fold) short of a reachable goal.
 *
 * Known weaknesses. Convergence is linear at best, and slow when joints are coupled (a long
 * chain, a near-straight arm, a goal close to the base): each joint undoes part of the others'
 * work. The distal joints, visited first, take the largest share of the motion, so the arm
 * "curls" at its tip (and its path to the goal is uneven, not a straight line of E); the
 * solution depends on the sweep order and on where the sweep starts, with no minimum-norm or
 * smoothness criterion.
 *
 * Degenerate visits: when ‖a⊥‖ or ‖b⊥‖ is at most CCD_DEGENERATE_RELATIVE·s (s = chain.scale),
 * E or G lies on the joint's axis and Δ is the angle between rounding noise. The joint is then
 * not turned toward G, only clamped into its limits (which cannot change ‖G − E‖ then: E is on
 * the axis, or G is equidistant from E's whole circle; up to the forgone 2·min(‖a⊥‖, ‖b⊥‖)).
 * arm7's flange roll is such a joint at every pose: its axis passes through the tool point.
 *
 * three.js's CCDIKSolver (examples/jsm/animation/CCDIKSolver.js) agrees with this sweep when E
 * and G lie in each hinge's plane (planar chains, goals in their plane), apart from its skip of
 * turns under 1e-5 rad; for a spatial hinge it turns the bone as a ball joint by the unprojected
 * angle and then projects the quaternion onto the hinge axis keeping its w, which is neither the
 * projected angle nor the 1-D minimizer (tests/solver/ccd.test.ts models and checks this).
 *
 * Allocation: ccdSweep allocates nothing after its first call for a chain of a given size (its
 * module scratch grows once), or nothing at all when given `work` (ccdWorkspaceSize(n)).
 */
import type { Chain } from '../chain.ts';
import { JOINT_PRISMATIC } from '../chain.ts';
import { computeFrames } from '../kinematics.ts';
import { checkGoalPosition } from '../task.ts';
import { defaultTolerance } from './options.ts';

const PI = Math.PI;
const TWO_PI = 2 * Math.PI;

/**
 * A revolute visit is skipped (the joint only clamped) when ‖a⊥‖ or ‖b⊥‖ ≤ this · chain.scale:
 * E or G is on the joint's axis to within rounding. The rounding of E and P_j is about
 * ε·extent ≤ 2·10⁻⁹·s over the supported range (chain.ts, SUPPORTED_EXTENT), typically 10⁻¹⁶·s;
 * a skip forgoes at most 2·10⁻¹⁰·s of ‖G − E‖, well under the default tolerance 10⁻⁷·min(1, s)
 * for s ≤ 1.
 */
export const CCD_DEGENERATE_RELATIVE = 1e-10;
/** ccdSolve's default cap on sweeps. */
export const CCD_DEFAULT_MAX_SWEEPS = 1000;

/** The length of a workspace for ccdSweep on a chain of n joints: the frames T_1 … T_n and the end frame. */
export function ccdWorkspaceSize(n: number): number {
  return 16 * (n + 1);
}

/** ccdSweep's scratch when no `work` is given; grows (allocates) only for a larger chain. */
let scratch = new Float64Array(0);

function checkGoal(chain: Chain, goal: ArrayLike<number>, what: string): void {
  // CCD turns one joint at a time; a coordinate of a coupled chain turns several
  if (chain.coupled)
    throw new RangeError(`CCD turns one joint at a time; "${chain.name}" has mimic joints`);
  if (goal == null || typeof goal.length !== 'number' || goal.length !== 3) {
    throw new RangeError(
      `${what} must be a 3-vector [x, y, z] (got ${goal == null ? String(goal) : `${goal.length} entries`})`,
    );
  }
  checkGoalPosition(chain, goal, what);
}

/**
 * One sweep over the joints n−1 … 0 from the θ in `out`, whose frames are in `frames`
 * (computeFrames of that θ); writes the new θ into `out`. Returns how many joints changed.
 * Allocation-free. (The goal goes in as its array: three doubles as arguments of a call that is
 * not inlined are boxed, a heap number each, which the allocation probe caught.)
 */
function sweep(
  chain: Chain,
  out: Float64Array,
  goal: ArrayLike<number>,
  frames: Float64Array,
): number {
  const gx = goal[0],
    gy = goal[1],
    gz = goal[2];
  const n = chain.n,
    axes = chain.axes,
    types = chain.types,
    lower = chain.lower,
    upper = chain.upper;
  const tiny = CCD_DEGENERATE_RELATIVE * chain.scale;
  const eo = 16 * n;
  let ex = frames[eo + 12],
    ey = frames[eo + 13],
    ez = frames[eo + 14];
  let moved = 0;
  // Visiting j after j+1 … n−1: T_j depends on θ_1 … θ_j only, so the frames of the sweep's start
  // still give P_j and u_j (θ_j's own turn leaves both in place); only E needs updating.
  for (let j = n - 1; j >= 0; j--) {
    const o = 16 * j;
    const lx = axes[3 * j],
      ly = axes[3 * j + 1],
      lz = axes[3 * j + 2];
    // u_j = R_j ℓ_j (the axis in world)
    const ux = frames[o] * lx + frames[o + 4] * ly + frames[o + 8] * lz;
    const uy = frames[o + 1] * lx + frames[o + 5] * ly + frames[o + 9] * lz;
    const uz = frames[o + 2] * lx + frames[o + 6] * ly + frames[o + 10] * lz;
    const q = out[j],
      lo = lower[j],
      hi = upper[j];
    if (types[j] === JOINT_PRISMATIC) {
      // θ_j ← clamp(θ_j + (G − E)·u_j, lo, hi)
      let t = q + ((gx - ex) * ux + (gy - ey) * uy + (gz - ez) * uz);
      t = t < lo ? lo : t > hi ? hi : t;
      const d = t - q;
      if (d !== 0) {
        // E ← E + δ u_j
        ex += d * ux;
        ey += d * uy;
        ez += d * uz;
        out[j] = t;
        moved++;
      }
      continue;
    }
    const px = frames[o + 12],
      py = frames[o + 13],
      pz = frames[o + 14];
    // a = E − P_j, b = G − P_j, and their parts ⟂ u_j
    const ax = ex - px,
      ay = ey - py,
      az = ez - pz;
    const bx = gx - px,
      by = gy - py,
      bz = gz - pz;
    const au = ax * ux + ay * uy + az * uz,
      bu = bx * ux + by * uy + bz * uz;
    const apx = ax - au * ux,
      apy = ay - au * uy,
      apz = az - au * uz;
    const bpx = bx - bu * ux,
      bpy = by - bu * uy,
      bpz = bz - bu * uz;
    const na = Math.sqrt(apx * apx + apy * apy + apz * apz);
    const nb = Math.sqrt(bpx * bpx + bpy * bpy + bpz * bpz);
    let t: number;
    if (na > tiny && nb > tiny) {
      // θ_j ← θ_j + atan2((a⊥ × b⊥)·u_j, a⊥·b⊥)
      const sinD =
        (apy * bpz - apz * bpy) * ux + (apz * bpx - apx * bpz) * uy + (apx * bpy - apy * bpx) * uz;
      const cosD = apx * bpx + apy * bpy + apz * bpz;
      t = q + Math.atan2(sinD, cosD);
      if (!(t >= lo && t <= hi)) {
        // no representative θ_j + Δ + 2πk in [lo, hi] next to θ_j: the feasible angle nearest in
        // angular distance is that of the window [c − π, c + π), c = (lo + hi)/2, clamped
        if (hi - lo < Infinity) {
          const c = 0.5 * (lo + hi);
          let w = t - c + PI;
          w -= TWO_PI * Math.floor(w / TWO_PI);
          t = c + w - PI;
        }
        t = t < lo ? lo : t > hi ? hi : t;
      }
    } else {
      // E or G on the axis: no turn helps; only into the limits (‖G − E‖ unchanged)
      t = q < lo ? lo : q > hi ? hi : q;
    }
    const d = t - q;
    if (d === 0) continue;
    // E ← P_j + (a·u_j) u_j + cos δ a⊥ + sin δ (u_j × a⊥)    (Rodrigues)
    const c = Math.cos(d),
      s = Math.sin(d);
    ex = px + au * ux + c * apx + s * (uy * apz - uz * apy);
    ey = py + au * uy + c * apy + s * (uz * apx - ux * apz);
    ez = pz + au * uz + c * apz + s * (ux * apy - uy * apx);
    out[j] = t;
    moved++;
  }
  return moved;
}

/**
 * One CCD sweep, joints n−1 … 0 (see the header): the new θ into `out`, which is returned.
 * `theta` and `out` may be the same array. `work`, if given, holds at least ccdWorkspaceSize(n)
 * numbers; otherwise a module scratch is used. Allocation-free after the first call for a chain
 * of this size. Throws a RangeError naming the argument for a θ of the wrong length or with a
 * non-finite entry, a goal that is not a finite 3-vector within the supported range, or an `out`
 * or `work` too short.
 */
export function ccdSweep(
  chain: Chain,
  theta: ArrayLike<number>,
  goal: ArrayLike<number>,
  out: Float64Array,
  work?: Float64Array,
): Float64Array {
  chain.checkTheta(theta, 'theta');
  checkGoal(chain, goal, 'goal');
  const n = chain.n,
    size = ccdWorkspaceSize(n);
  if (!(out instanceof Float64Array) || out.length < n) {
    throw new RangeError(
      `out must be a Float64Array of at least ${n} entries (got ${out instanceof Float64Array ? out.length : typeof out})`,
    );
  }
  let frames: Float64Array;
  if (work !== undefined) {
    if (!(work instanceof Float64Array) || work.length < size) {
      throw new RangeError(
        `work must be a Float64Array of at least ccdWorkspaceSize(${n}) = ${size} entries`,
      );
    }
    frames = work;
  } else {
    if (scratch.length < size) scratch = new Float64Array(size);
    frames = scratch;
  }
  if (out !== theta) for (let j = 0; j < n; j++) out[j] = theta[j];
  computeFrames(chain, out, frames);
  sweep(chain, out, goal, frames);
  return out;
}

export interface CCDOptions {
  /** Stop when ‖G − E‖ ≤ tolerance (default: the iteration's, 10⁻⁷·min(1, s)). */
  tolerance?: number;
  /** At most this many sweeps (default CCD_DEFAULT_MAX_SWEEPS). */
  maxSweeps?: number;
  /** Record ‖G − E‖ after each sweep in `trace`. */
  trace?: boolean;
}

export interface CCDResult {
  /** The final joint values. */
  theta: Float64Array;
  /** ‖G − E‖ at `theta` (forward kinematics afresh). */
  error: number;
  /** ‖G − E‖ at θ₀. */
  initialError: number;
  /** Sweeps run. */
  sweeps: number;
  /** error ≤ tolerance. */
  converged: boolean;
  /**
   * Whether it stopped because a sweep changed no joint (a fixed point: every further sweep
   * would do the same), short of the tolerance.
   */
  stuck: boolean;
  /** With options.trace: ‖G − E‖ after each sweep (trace[k − 1] after sweep k). */
  trace?: number[];
}

/**
 * CCD from θ₀ until ‖G − E‖ ≤ tolerance, maxSweeps sweeps, or a sweep that changes nothing.
 * Allocates its result (for tests, lessons and plots; the stepping form is ccdSweep).
 */
export function ccdSolve(
  chain: Chain,
  theta0: ArrayLike<number>,
  goal: ArrayLike<number>,
  options: CCDOptions = {},
): CCDResult {
  chain.checkTheta(theta0, 'theta0');
  checkGoal(chain, goal, 'goal');
  const tolerance = options.tolerance ?? defaultTolerance(chain);
  const maxSweeps = options.maxSweeps ?? CCD_DEFAULT_MAX_SWEEPS;
  if (!(tolerance >= 0) || !Number.isFinite(tolerance)) {
    throw new RangeError(
      `options.tolerance must be a finite number ≥ 0 (got ${String(tolerance)})`,
    );
  }
  if (!Number.isInteger(maxSweeps) || maxSweeps < 0) {
    throw new RangeError(`options.maxSweeps must be a whole number ≥ 0 (got ${String(maxSweeps)})`);
  }
  const n = chain.n,
    eo = 16 * n;
  const theta = Float64Array.from(theta0);
  const frames = new Float64Array(ccdWorkspaceSize(n));
  const gx = goal[0],
    gy = goal[1],
    gz = goal[2];
  const distance = (): number =>
    Math.hypot(gx - frames[eo + 12], gy - frames[eo + 13], gz - frames[eo + 14]);
  computeFrames(chain, theta, frames);
  const initialError = distance();
  let error = initialError,
    sweeps = 0,
    stuck = false;
  const trace: number[] | undefined = options.trace ? [] : undefined;
  while (!(error <= tolerance) && sweeps < maxSweeps) {
    const moved = sweep(chain, theta, goal, frames);
    sweeps++;
    computeFrames(chain, theta, frames);
    error = distance();
    if (trace) trace.push(error);
    if (moved === 0) {
      stuck = true;
      break;
    }
  }
  const converged = error <= tolerance;
  return {
    theta,
    error,
    initialError,
    sweeps,
    converged,
    stuck: stuck && !converged,
    ...(trace ? { trace } : {}),
  };
}

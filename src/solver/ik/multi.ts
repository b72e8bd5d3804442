/**
 * IK with several goals on a tree chain (issue 12, item 3): one goal per effector, solved together,
 * as a solver of its own so that the serial IKSolver (solver.ts) is untouched.
 *
 * The iteration, for goals g = 1..K on effectors e_g with weights w_g (default 1):
 *   1. per goal, dX_g = w_g (G_g − E_g)                     (3 rows)
 *      and, with an orientation goal, w_g · rotvec(q_G ⊗ q_E⁻¹)  (3 more rows; linalg.rotationVectorBetween),
 *      stacked goal by goal: dX = [dX_1; …; dX_K], m = Σ_g (3 or 6) ≤ 6K rows (a planar
 *      chain's task rows instead, task.ts: S·dX₆, 2 or 3 rows, as the serial solver's);
 *   2. the stacked Jacobian likewise: J = [w_1 J_{e_1}; …; w_K J_{e_K}] (m × n; the v rows, and the ω
 *      rows for an orientation goal; zero where a joint does not move the effector: kinematics.ts);
 *   3. per goal, ‖dX_g‖ > maxStep ⇒ dX_g ← dX_g · maxStep/‖dX_g‖ (each goal keeps its direction and
 *      takes a smaller step; a far goal does not shrink the others' steps);
 *   4. J = U Σ Vᵀ (svdInto), dΘ = Σ_i φ_i v_i u_iᵀ dX with
 *        dls:  φ_i = σ_i/(σ_i² + λ²)       (λ default 0.05·s, s = chain.scale; with errorScaledDamping,
 *              the default, λ² · min(1, ‖dX‖/maxStep))
 *        pinv: φ_i = 1/σ_i for σ_i > rcond·σ_max, else 0;
 *   5. the joint limits as active constraints: a joint that dΘ would carry past a limit steps to
 *      the limit and is held, its column removed, and the rest solved again (limitedSolve);
 *      Θ ← Θ + dΘ.
 *
 * DLS's dΘ by the damped normal equations. With λ > 0, step 4's sum is also
 *   dΘ = Jᵀ (J Jᵀ + λ² I)⁻¹ dX  (= (Jᵀ J + λ² I)⁻¹ Jᵀ dX, the n × n form, used when m > n),
 * the lecture's form, and J Jᵀ + λ² I (m × m) is symmetric positive definite with every
 * eigenvalue ≥ λ²: its Cholesky factorisation is stable while κ(J Jᵀ + λ² I) ≤ (σ_max² + λ²)/λ²
 * stays moderate. So the step solves it by Cholesky (m³/6 + m²n/2 multiplications, against the
 * SVD's sweeps), with λ² held at CHOLESKY_MIN_DAMPING · tr(J Jᵀ)/m or more when error-scaled
 * damping fades it near the goals, and by the SVD otherwise (the pseudoinverse; a λ set below that
 * floor). The sums skip the stacked J's structural zeros (a goal's rows are zero on the joints
 * that do not move its effector: 42 % of the humanoid's J Jᵀ flops). This is not the
 * normal equations that lesson 5 warns of (JᵀJ x = Jᵀ dX, κ squared, undamped): the damping bounds
 * the conditioning. The two agree within a small multiple of ε·κ of the system solved, and 10⁻¹⁰
 * relative at least (tests/solver/multi-cholesky.test.ts). σ and κ in the record come from the
 * SVD of the J of the record's pose, computed when first read (a getter), so that a page that
 * reads them once a frame pays for one SVD a frame, not one a step; evaluate() brings the record
 * (errors, statuses, J) to the pose as it is, without a step.
 *
 * Stopping rules, tested on the pose before each step (so a record's errors are those of its Θ_before):
 *   converged       ∀g: ‖G_g − E_g‖ < tolerance (default 10⁻⁷·min(1, s))
 *                   and, for a goal with an orientation, angle(q_G, q_E) < MULTI_ORIENTATION_TOLERANCE (10⁻⁸ rad);
 *   stalled         the total error e = √(Σ_g ‖G_g − E_g‖² + (s·angle_g)²) (unweighted) has not fallen
 *                   below (1 − MULTI_STALL_RELATIVE) · (its best so far) for MULTI_STALL_WINDOW iterations
 *                   in a row (10⁻³ and 60: e_{t} ≥ 0.999 · min_{t' < t} e_{t'} for 60 iterations);
 *   max-iterations  the iteration cap (default MULTI_DEFAULT_MAX_ITERATIONS) was reached first.
 * A goal is 'reached' when its own position (and orientation) error is under the tolerances.
 *
 * Pinned effectors are goals at their current pose: pinGoal(chain, θ, name).
 *
 * Priorities (optional; Nakamura 1987, Siciliano & Slotine 1991). A goal's `priority` (1, the
 * default, is the highest; 2, 3, … lower) puts its rows into level l. With more than one level,
 * step 4 is the recursive task-priority solve instead, level by level:
 *   dΘ_0 = 0,  P_0 = I,
 *   Ĵ_l = J_l P_{l−1},  dΘ_l = dΘ_{l−1} + Ĵ_l^† (dX_l − J_l dΘ_{l−1}),  P_l = P_{l−1} − Ĵ_l⁺ Ĵ_l,
 * where Ĵ^† is DLS (or the pseudoinverse) of Ĵ through our SVD. P_l is kept as an orthonormal
 * basis Q of the row spaces used so far (P = I − Q Qᵀ): Ĵ_l = J_l − (J_l Q) Qᵀ, and the right
 * singular vectors of Ĵ_l with σ_i above the cut-off join Q. A lower level therefore moves the
 * joints only in directions that leave every higher level's effectors still (to first order): a
 * secondary goal is met as well as the null space of the primary allows. The cut-off of a level
 * is max(rcond·σ_max(Ĵ_l), PRIORITY_NULL_CUTOFF·‖J_l‖_F): when the higher levels leave J_l no
 * room, Ĵ_l is rounding noise, and the absolute part keeps noise from being inverted. With
 * priorities, each lower level's part of dΘ is held to options.maxJointStep (default 0.1 rad), a
 * joint the step would carry past a limit steps to the limit and is held there (its column
 * dropped, its motion out of every level's residual, the levels solved again), and solve() ranks
 * its attempts level by level (the primary's error first).
 *
 * step() allocates nothing after warm-up (the first step after setGoals): Float64Array workspaces
 * sized for the chain and for 6 × (number of effectors) rows, the SVD's workspace reused, the record
 * reused in place (gl-matrix style: the caller copies what it keeps).
 */
import type { Quat } from '../types.ts';
import { type Chain, JOINT_PRISMATIC } from '../chain.ts';
import { computeFrames, stackedJacobianFromFrames } from '../kinematics.ts';
import { SVDWorkspace, svdInto } from '../svd/index.ts';
import {
  DEFAULT_RCOND,
  type JacobianBlocks,
  applyGains,
  conditioningInto,
  dampedNormalSolveInto,
  dlsGainsInto,
  errorScaledDampingInto,
} from '../inverse.ts';
import { arenaViews, mat4Copy, norm2Into, quatFromMat4, rotationVectorBetween } from '../linalg.ts';
import {
  booleanOption,
  defaultLambda,
  defaultTolerance,
  nonNegativeOption,
  positiveOption,
  wholeOption,
} from './options.ts';
import { randomPoseFromState } from '../random.ts';
import {
  type OutOfReach,
  checkGoalPosition,
  goalLimit,
  outOfReach,
  taskRows,
  taskSelection,
} from '../task.ts';
import { LIMIT_PASSES, holdPastLimits, reduceToFreeJoints } from './limits.ts';

/** The tolerance on each goal's orientation error (rad), as the serial solver's. */
export const MULTI_ORIENTATION_TOLERANCE = 1e-8;
/**
 * Iterations without progress after which a solve is 'stalled'. 60, not fewer: with 20 the
 * humanoid's position goals converged 2 % less often (slow progress along a joint limit was
 * called a stall); more changed nothing measured on the presets.
 */
export const MULTI_STALL_WINDOW = 60;
/** Progress: the total error falls below (1 − MULTI_STALL_RELATIVE) × its best so far. */
export const MULTI_STALL_RELATIVE = 1e-3;
/** The default iteration cap. */
export const MULTI_DEFAULT_MAX_ITERATIONS = 500;
/**
 * The task-priority solve's absolute cut-off, relative to the level's ‖J_l‖_F: σ_i of Ĵ_l below
 * PRIORITY_NULL_CUTOFF·‖J_l‖_F count as zero (the higher levels took that direction).
 */
export const PRIORITY_NULL_CUTOFF = 1e-9;
/** The highest priority level a goal may have (1 is the highest priority). */
export const MULTI_MAX_PRIORITY = 8;
/**
 * DLS by Cholesky of the smaller system A (J Jᵀ + λ² I, or Jᵀ J + λ² I; p = min(m, n) rows) only
 * when λ² ≥ this × tr(A − λ² I)/p: then κ(A) ≤ about p/this = 10⁸·p, and the solve keeps at least
 * 6 of the 16 digits of dΘ even at the bound (most steps are far from it: λ = 0.05·s gives κ of
 * the order of 10³). Below it, the SVD.
 */
export const CHOLESKY_MIN_DAMPING = 1e-8;
/** The record's σ before any step (no J yet). */
const NO_SIGMA = new Float64Array(0);
/** SVD warm start (Maciejewski–Klein) only after a joint step smaller than this (as solver.ts). */
const WARM_START_MAX_STEP = 0.05;
const WARM = Object.freeze({ warmStart: true });
const COLD = Object.freeze({ warmStart: false });

/** One goal: an effector's target position, and optionally orientation, with a weight on its rows. */
export interface MultiGoal {
  /** The effector's name (chain.effectors.names). */
  effector: string;
  /** The target position G (world). */
  position: ArrayLike<number>;
  /** The target orientation, unit quaternion [x, y, z, w] (normalized if it is not). */
  orientation?: Quat | ArrayLike<number>;
  /** The weight w > 0 on this goal's rows of J and dX (default 1). */
  weight?: number;
  /**
   * The priority level: 1 (the default) is the highest, then 2, 3, … up to MULTI_MAX_PRIORITY.
   * A lower level is solved in the null space of the higher ones (see the header).
   */
  priority?: number;
}

export type MultiMethod = 'dls' | 'pinv';
export type MultiStatus = 'running' | 'converged' | 'unreachable' | 'stalled' | 'max-iterations';
export type GoalStatus = 'reached' | 'not reached';

export interface MultiIKOptions {
  /** 'dls' (default) or 'pinv'. */
  method?: MultiMethod;
  /** DLS damping λ (default 0.05·s). */
  lambda?: number;
  /** Largest ‖dX‖ per step (default s). */
  maxStep?: number;
  /** Position tolerance per goal (default 10⁻⁷·min(1, s)). */
  tolerance?: number;
  /** Orientation tolerance per goal, rad (default MULTI_ORIENTATION_TOLERANCE). */
  orientationTolerance?: number;
  /** Iteration cap (default MULTI_DEFAULT_MAX_ITERATIONS). */
  maxIterations?: number;
  /** The pseudoinverse's relative cut-off (default DEFAULT_RCOND). */
  rcond?: number;
  /**
   * Error-scaled damping (default true), as the serial solver's safeguard: λ² ← λ² · min(1, ‖dX‖/maxStep),
   * so that the damping fades as the goals are approached and the last steps are Gauss–Newton's
   * (plain DLS converges only linearly there, by λ²/(σ_i² + λ²) per step). false: the lecture's fixed λ.
   */
  errorScaledDamping?: boolean;
  /**
   * Safeguard, as the serial solver's: after an attempt that ends short of the goals (stalled or
   * at the iteration cap), solve() starts again from a pseudo-random pose within the limits, up to
   * this many times (default MULTI_DEFAULT_RESTARTS, 24; 0: one attempt), and keeps the best.
   * Deterministic: the poses come from a fixed seed, reset by setGoals. step() never restarts.
   */
  restarts?: number;
  /**
   * solve()'s budget: the iterations of every attempt together, restarts included (default
   * MULTI_SOLVE_BUDGET). When it runs out, solve() ends with the best attempt so far, status
   * 'max-iterations': a caller can rely on it to bound the time of a solve.
   */
  maxTotalIterations?: number;
  /**
   * With priorities only: the largest ‖dΘ_l − dΘ_{l−1}‖ of each level below the first, rad
   * (default MULTI_PRIORITY_MAX_JOINT_STEP). A lower level's step is a null-space motion of the
   * higher levels to first order only; a long one moves their effectors at second order (a pinned
   * foot slid 0.96 m in the first step of a hand reaching 3 m with the step unheld). The part is
   * scaled, keeping its direction; the first level's step is not held, so it corrects that drift.
   */
  maxJointStep?: number;
}

/** The default of options.maxJointStep, rad: the task-priority solve's step is held to it. */
export const MULTI_PRIORITY_MAX_JOINT_STEP = 0.1;

/**
 * solve()'s restarts when the options do not say. 24, three times the serial solver's
 * DEFAULT_RESTARTS: a tree with more goal rows than joints (3 goals on 8 joints) has many local
 * minima of Σ‖G − E‖², and on random trees 8 restarts converged in 92 % of reachable goal sets,
 * 24 in 99 % (200 sets on 20 trees). Restarts cost time only when an attempt falls short.
 */
export const MULTI_DEFAULT_RESTARTS = 24;
/**
 * The default of options.maxTotalIterations. Measured on 200 FK-made goal sets per tree (the
 * tree bench's, mulberry32(777)) with the default restarts and no budget: the solves that
 * converged used at most 237 (humanoid, position goals on hands and feet), 1 732 (humanoid, pose
 * goals), 1 480 and 1 741 (double Y), 1 045 and 1 987 (Y tree) iterations in all. 2 500 keeps every
 * one of them, and bounds far pose goals at two priorities on the humanoid (about 1.2 ms an
 * iteration) to about 3 s, where 25 attempts of up to 500 iterations took 4.7 s here (the issue
 * measured 21 s).
 */
export const MULTI_SOLVE_BUDGET = 2500;
/** The seed of the restart poses. */
const MULTI_RESTART_SEED = 0x5eed;

export type ResolvedMultiIKOptions = Required<MultiIKOptions>;

/** The record of one step; reused in place by the next (copy what you keep). */
export interface MultiRecord {
  /** Iterations taken before this record (0 for the first step). */
  iteration: number;
  status: MultiStatus;
  /** ‖G_g − E_g‖ per goal, at the pose before the step (after evaluate(): the pose as it is). */
  positionErrors: Float64Array;
  /** angle(q_G, q_E) per goal (0 for a goal without an orientation). */
  orientationErrors: Float64Array;
  /** Per goal: 'reached' when under both tolerances. */
  goalStatus: GoalStatus[];
  /** The total error √(Σ_g ‖G_g − E_g‖² + (s·angle_g)²). */
  totalError: number;
  /** σ of the stacked J, descending (k = min(m, n)); a view of the SVD workspace. */
  sigma: Float64Array;
  /** κ = σ_max/σ_min of the stacked J. */
  kappa: number;
  /** The λ used by the step (0 for pinv). */
  lambda: number;
  /** ‖dΘ‖ of the step taken (0 when none was). */
  dThetaNorm: number;
  /**
   * The lecture's tracking error of the step taken, ‖J dΘ − dX‖ (the stacked, weighted J of the
   * pose before the step and the dX it asked for, clamped; 0 when no step was taken).
   */
  trackingError: number;
  /** √(Σ_g ‖G_g − E_g‖²), the goals' position errors together (at the record's pose). */
  positionError: number;
  /** Θ after the step (the solver's own array). */
  theta: Float64Array;
  /** Rows m of the stacked J. */
  rows: number;
  /** Restarts solve() made for these goals (the restarts safeguard); 0 from step(). */
  restarts: number;
  /** solve(): the iterations of every attempt together (≤ options.maxTotalIterations); step(): 0. */
  totalIterations: number;
  /**
   * Per goal: whether it is provably out of reach, ‖G_g − A_g‖ > R_g (goalReachBounds: A_g the
   * first joint of its effector's path, R_g the sum of the lengths after it and of the prismatic
   * travel; Infinity with an unlimited prismatic joint, as the floating root's); on a serial
   * chain, task.ts's outOfReach, the serial solver's test. A solve that stops short (stalled or
   * at the cap) with such a goal ends 'unreachable'.
   */
  beyondReach: boolean[];
  /**
   * Per goal, which test proves it out of reach ('no' when none does): 'beyond-reach' (a tree's
   * goalReachBounds, or a serial chain's greatest reach), 'inside-reach' (nearer the first joint
   * than a serial chain's least reach) or 'off-plane' (off a planar chain's plane; task.ts outOfReach).
   */
  reach: OutOfReach[];
}

function resolveMultiOptions(chain: Chain, o: MultiIKOptions = {}): ResolvedMultiIKOptions {
  const r: ResolvedMultiIKOptions = {
    method: o.method ?? 'dls',
    lambda: o.lambda ?? defaultLambda(chain),
    maxStep: o.maxStep ?? chain.scale,
    tolerance: o.tolerance ?? defaultTolerance(chain),
    orientationTolerance: o.orientationTolerance ?? MULTI_ORIENTATION_TOLERANCE,
    maxIterations: o.maxIterations ?? MULTI_DEFAULT_MAX_ITERATIONS,
    rcond: o.rcond ?? DEFAULT_RCOND,
    errorScaledDamping: o.errorScaledDamping ?? true,
    restarts: o.restarts ?? MULTI_DEFAULT_RESTARTS,
    maxTotalIterations: o.maxTotalIterations ?? MULTI_SOLVE_BUDGET,
    maxJointStep: o.maxJointStep ?? MULTI_PRIORITY_MAX_JOINT_STEP,
  };
  wholeOption('restarts', r.restarts, 0, 1000);
  if (r.method !== 'dls' && r.method !== 'pinv')
    throw new RangeError(`options.method must be 'dls' or 'pinv' (got ${String(r.method)})`);
  nonNegativeOption('lambda', r.lambda);
  nonNegativeOption('rcond', r.rcond);
  for (const key of ['maxStep', 'tolerance', 'orientationTolerance', 'maxJointStep'] as const)
    positiveOption(key, r[key]);
  wholeOption('maxTotalIterations', r.maxTotalIterations, 1, 1e8, '10⁸');
  wholeOption('maxIterations', r.maxIterations, 1, 1e7, '10⁷');
  booleanOption('errorScaledDamping', r.errorScaledDamping);
  return r;
}

/**
 * A goal at an effector's current pose at θ (its position and orientation): a pinned effector.
 * Allocates (set-up, not a hot path).
 */
export function pinGoal(
  chain: Chain,
  theta: ArrayLike<number>,
  effector: string,
  weight = 1,
): MultiGoal {
  chain.checkTheta(theta);
  const e = chain.effectorIndex(effector);
  if (e < 0)
    throw new RangeError(
      `pinGoal: the chain "${chain.name}" has no effector named ${JSON.stringify(String(effector))} (it has: ${chain.effectors.names.join(', ')})`,
    );
  const frames = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount));
  const f = mat4Copy(new Float64Array(16), 0, frames, 16 * (chain.n + e));
  const q = quatFromMat4([0, 0, 0, 1], f) as Quat;
  return { effector, position: [f[12], f[13], f[14]], orientation: q, weight };
}

/** The relative slack of the reach test (rounding in the lengths' sum). */
const REACH_SLACK = 1e-9;

/**
 * For each of the given effectors, a provable bound of where it can be: every pose keeps it
 * within R_e of A_e, where A_e is the origin of the first joint on its path from the base (fixed:
 * the base's frame times that joint's origin) and R_e the sum of the lengths of the origins after
 * it on the path and of the effector's own, plus each prismatic joint's largest travel (Infinity
 * when one has no limit: a floating root's translations). Allocates (set-up).
 */
export function goalReachBounds(
  chain: Chain,
  effectors: ArrayLike<number>,
): { anchors: Float64Array; reach: Float64Array } {
  const K = effectors.length,
    anchors = new Float64Array(3 * K),
    reach = new Float64Array(K);
  const len = (f: Float64Array, o: number) => Math.hypot(f[o + 12], f[o + 13], f[o + 14]);
  const b = chain.base,
    fx = chain.fixed;
  for (let g = 0; g < K; g++) {
    const e = effectors[g];
    // the path from the effector's joint up to a root
    const path: number[] = [];
    for (let j = chain.effectors.parents[e]; j >= 0; j = chain.parents[j]) path.push(j);
    let r = len(chain.effectors.origins, 16 * e);
    for (const j of path) {
      if (chain.types[j] === JOINT_PRISMATIC) {
        const t = Math.max(Math.abs(chain.lower[j]), Math.abs(chain.upper[j]));
        r += Number.isFinite(t) ? t : Infinity;
      }
    }
    // the lengths after the first joint (the first one's origin is the anchor)
    for (let i = 0; i < path.length - 1; i++) r += len(fx, 16 * path[i]);
    reach[g] = r;
    // A = base · origin of the root joint (or the base, for an effector on no joint)
    const root = path.length ? path[path.length - 1] : -1;
    const o = 16 * root,
      x = root >= 0 ? fx[o + 12] : 0,
      y = root >= 0 ? fx[o + 13] : 0,
      z = root >= 0 ? fx[o + 14] : 0;
    anchors[3 * g] = b[0] * x + b[4] * y + b[8] * z + b[12];
    anchors[3 * g + 1] = b[1] * x + b[5] * y + b[9] * z + b[13];
    anchors[3 * g + 2] = b[2] * x + b[6] * y + b[10] * z + b[14];
  }
  return { anchors, reach };
}

/**
 * The solver's record: plain fields, and σ and κ as getters on the prototype that compute the
 * SVD of the last step's J when first read (a class, so that the fields stay in the object's
 * fast layout: accessors defined on an object literal turned it into a dictionary, and every
 * double stored into it then allocated).
 */
class LazyRecord implements MultiRecord {
  iteration = 0;
  status: MultiStatus = 'running';
  positionErrors = new Float64Array(0);
  orientationErrors = new Float64Array(0);
  goalStatus: GoalStatus[] = [];
  totalError = Infinity;
  lambda = 0;
  dThetaNorm = 0;
  trackingError = 0;
  positionError = 0;
  theta: Float64Array;
  rows = 0;
  restarts = 0;
  totalIterations = 0;
  beyondReach: boolean[] = [];
  reach: OutOfReach[] = [];
  constructor(private readonly solver: MultiIKSolver) {
    this.theta = solver.theta;
  }
  get sigma(): Float64Array {
    return this.solver.recordSigma();
  }
  get kappa(): number {
    return this.solver.recordKappa();
  }
}

/** Several goals on a tree chain, solved together by DLS (or the pseudoinverse) on the stacked J. */
export class MultiIKSolver {
  readonly chain: Chain;
  readonly options: ResolvedMultiIKOptions;
  /** Θ, updated in place by step(). */
  readonly theta: Float64Array;
  /** The record of the last step (reused). */
  readonly record: MultiRecord;

  // goals (K ≤ m_max/6)
  private K = 0;
  private readonly goalEffector: Int32Array;
  /** Each goal's task rows (task.ts taskRows: 3 or 6, a planar chain's 2 or 3). */
  private readonly goalRows: Int32Array;
  /** 1 for a goal with an orientation. */
  private readonly goalOriented: Uint8Array;
  /** A planar chain's row selections S (task.ts taskSelection), without and with the orientation row. */
  private readonly selPosition: Float64Array;
  private readonly selPose: Float64Array;
  /** One goal's 6-row error [G − E; rotation vector], before its task rows are taken. */
  private readonly dX6: Float64Array;
  /** A goal position, for outOfReach. */
  private readonly point = new Float64Array(3);
  private readonly goalWeight: Float64Array;
  private readonly goalPos: Float64Array; // 3 per goal
  private readonly goalQuat: Float64Array; // 4 per goal
  /** Each goal's level: its index in `levels`. */
  private readonly goalLevel: Int32Array;
  /** The distinct priority levels in use, ascending (length 1: no task-priority solve). */
  private levels: Int32Array = new Int32Array(0);
  private m = 0;
  // workspaces
  private readonly frames: Float64Array;
  private readonly J6: Float64Array; // 6 rows per effector, n columns (pose rows of every selected effector)
  private readonly Jbuf: Float64Array; // m_max × n, the weighted stacked J
  private readonly dXbuf: Float64Array; // m_max
  private readonly dTheta: Float64Array;
  private readonly gains: Float64Array;
  private readonly quatE: Float64Array;
  private readonly quatG: Float64Array;
  private readonly scalars: Float64Array;
  private selection: Int32Array;
  private readonly ws = new SVDWorkspace();
  // the task-priority solve's workspaces: a level's rows of J (and then Ĵ), its residual, its
  // dΘ, the basis Q of the higher levels' row spaces (n × n, column c at Q[j·n + c]), its gains
  private readonly Jl: Float64Array;
  private readonly rl: Float64Array;
  private readonly dl: Float64Array;
  private readonly Q: Float64Array;
  private readonly gainsL: Float64Array;
  /** The damped normal equations' matrix (then its Cholesky factor L), min(m, n)² ≤ m_max², and y. */
  private readonly Anorm: Float64Array;
  private readonly ynorm: Float64Array;
  /**
   * The block structure of the stacked J (set by setGoals): goal g's rows are zero outside the
   * columns of the joints that move its effector (its ancestors); a group per goal (see
   * JacobianBlocks): (J Jᵀ)_{ik} and (Jᵀ y)_j sum over the shared columns only.
   */
  private blocks: JacobianBlocks = {
    rowGroup: new Int32Array(0),
    start: new Int32Array(1),
    cols: new Int32Array(0),
  };
  /** Each goal's reach bound (goalReachBounds), set by setGoals. */
  private reachBounds: { anchors: Float64Array; reach: Float64Array } = {
    anchors: new Float64Array(0),
    reach: new Float64Array(0),
  };
  /** dampedNormalSolveInto's damping: λ² (then the λ² used) and the floor. */
  private readonly normalUsed = new Float64Array(2);
  /** errorScaledDampingInto's λ, ‖dX‖ and maxStep. */
  private readonly damping = new Float64Array(3);
  /** dlsGainsInto's λ and rcond. */
  private readonly gainParams = new Float64Array(2);
  /** The reduced system of a step with joints held at their limits: J with their columns zeroed, and dX minus their motion. */
  private readonly Jheld: Float64Array;
  private readonly dXheld: Float64Array;
  /** Whether ws holds the SVD of the last step's J (else the record's σ are computed when read). */
  private sigmaFresh = false;
  private sigmaRows = 0;
  /** Joints held at a limit in this step's task-priority solve (1: held), and their steps to it. */
  private readonly locked: Uint8Array;
  private readonly lockStep: Float64Array;
  /** The limit each held joint is held at (exactly: θ + (limit − θ) may round off it). */
  private readonly lockAt: Float64Array;
  /**
   * The levels' SVD workspaces, one per level (a workspace re-sized for every level would allocate
   * at each call), made by setGoals; the stacked J's stays the record's σ.
   */
  private wsLevels: SVDWorkspace[] = [];
  private iteration = 0;
  private best = Infinity;
  private sinceBest = 0;
  /** With priorities: each level's best error so far (progress on any level counts). */
  private readonly bestLevel = new Float64Array(MULTI_MAX_PRIORITY).fill(Infinity);
  private readonly levelError = new Float64Array(MULTI_MAX_PRIORITY);
  /** With priorities: the lower levels' step cap now (halved after a step that made things worse). */
  private stepCap = Infinity;
  private lastTotal = Infinity;
  private lastStep = Infinity;
  private done = false;
  /** The restart poses' generator (mulberry32's state), reset by setGoals. */
  private readonly rng = Uint32Array.of(MULTI_RESTART_SEED);

  constructor(chain: Chain, theta0: ArrayLike<number>, options?: MultiIKOptions) {
    this.chain = chain;
    this.options = resolveMultiOptions(chain, options);
    chain.checkTheta(theta0, 'theta0');
    const n = chain.n,
      M = chain.effectors.count,
      mMax = 6 * M;
    [
      this.theta,
      this.frames,
      this.J6,
      this.Jbuf,
      this.dXbuf,
      this.dTheta,
      this.gains,
      this.goalWeight,
      this.goalPos,
      this.goalQuat,
      this.quatE,
      this.quatG,
      this.scalars,
    ] = arenaViews([
      n,
      16 * chain.frameCount,
      mMax * n,
      mMax * n,
      mMax,
      n,
      Math.min(mMax, n),
      M,
      3 * M,
      4 * M,
      4,
      4,
      5,
    ]);
    this.theta.set(theta0);
    this.chain.clampToLimits(this.theta);
    this.goalEffector = new Int32Array(M);
    this.goalRows = new Int32Array(M);
    this.goalOriented = new Uint8Array(M);
    [this.selPosition, this.selPose, this.dX6] = arenaViews([36, 36, 6]);
    taskSelection(chain, false, this.selPosition);
    taskSelection(chain, true, this.selPose);
    this.goalLevel = new Int32Array(M);
    this.locked = new Uint8Array(n);
    this.lockStep = new Float64Array(n);
    this.lockAt = new Float64Array(n);
    [this.Anorm, this.ynorm, this.Jheld, this.dXheld] = arenaViews([
      mMax * mMax,
      mMax,
      mMax * n,
      mMax,
    ]);
    [this.Jl, this.rl, this.dl, this.Q, this.gainsL] = arenaViews([
      mMax * n,
      mMax,
      n,
      n * n,
      Math.min(mMax, n),
    ]);
    this.selection = new Int32Array(0);
    this.record = new LazyRecord(this);
  }

  /** @internal The record's σ of the last step's J (LazyRecord). */
  recordSigma(): Float64Array {
    return this.sigmaRows === 0 ? NO_SIGMA : this.freshSigma().S;
  }
  /** @internal The record's κ (LazyRecord). */
  recordKappa(): number {
    if (this.sigmaRows === 0) return Infinity;
    this.freshSigma();
    return this.scalars[3];
  }

  /**
   * dΘ by the SVD of J (m rows; this step's, or its reduced system with held joints), into
   * this.dTheta, λ in scalars[2]:
   *   J = U Σ Vᵀ,  dΘ = Σ φ_i v_i u_iᵀ dX,  φ_i = σ_i/(σ_i² + λ²) (dls), 1/σ_i above rcond·σ_max (pinv).
   * `full`: J is the record's (then ws keeps its σ, and κ goes to scalars[3]).
   */
  private svdStep(J: Float64Array, dX: Float64Array, m: number, full: boolean): void {
    const o = this.options,
      sc = this.scalars;
    const ws = svdInto(
      this.ws,
      J,
      m,
      this.chain.n,
      full && this.lastStep < WARM_START_MAX_STEP ? WARM : COLD,
    );
    this.sigmaFresh = full;
    const k = ws.k,
      S = ws.S,
      gains = this.gains;
    // κ = σ_max/σ_min into scalars[3] (and Π σ_i into scalars[4])
    if (full) conditioningInto(sc, 3, S, k);
    // φ_i = σ_i/(σ_i² + λ²), or at λ = 0 (pinv) 1/σ_i above rcond·σ_max
    const d = this.gainParams;
    d[0] = sc[2];
    d[1] = o.rcond;
    dlsGainsInto(gains, S, k, d);
    applyGains(this.dTheta, ws, dX, gains);
  }

  /** The SVD of the last step's stacked J (computed now if the step did not need it). */
  private freshSigma(): SVDWorkspace {
    if (!this.sigmaFresh) {
      svdInto(this.ws, this.Jbuf, this.sigmaRows, this.chain.n, COLD);
      this.sigmaFresh = true;
      conditioningInto(this.scalars, 3, this.ws.S, this.ws.k);
    }
    return this.ws;
  }

  /**
   * dΘ = Jᵀ (J Jᵀ + λ² I)⁻¹ dX (inverse.ts, dampedNormalSolveInto, over the block structure), into
   * this.dTheta (J m × n, dX m; λ in scalars[2]). Error-scaled damping fades λ² with the error; it
   * is held at the floor CHOLESKY_MIN_DAMPING · tr(J Jᵀ)/p (p = min(m, n)) so that the system
   * stays well conditioned, and scalars[2] becomes the λ used (before, the faded λ sent the last
   * steps to the SVD: 2.5× slower on the humanoid). Returns false when the λ set is itself below
   * the floor, or the factorisation refuses: the caller takes the SVD. Allocation-free.
   */
  private choleskySolve(J: Float64Array, dX: Float64Array, m: number): boolean {
    const sc = this.scalars,
      set = this.options.lambda,
      used = this.normalUsed;
    used[0] = sc[2] * sc[2];
    used[1] = CHOLESKY_MIN_DAMPING;
    if (
      !dampedNormalSolveInto(
        this.dTheta,
        J,
        m,
        this.chain.n,
        dX,
        used,
        this.Anorm,
        this.ynorm,
        this.blocks,
      )
    )
      return false;
    // floored above the λ set: the set λ is the SVD's (a λ set that small asks for it)
    if (used[0] > set * set) return false;
    sc[2] = Math.sqrt(used[0]);
    return true;
  }

  /**
   * One level's DLS or pseudoinverse step with the joint limits as active constraints (limits.ts:
   * a joint the step would carry past a limit is held there and the rest solved again, at most
   * LIMIT_PASSES more times), into this.dTheta. Allocation-free.
   */
  private limitedSolve(m: number): Float64Array {
    const n = this.chain.n,
      locked = this.locked,
      lockStep = this.lockStep,
      dTheta = this.dTheta,
      sc = this.scalars,
      lambda = sc[2];
    locked.fill(0);
    let J = this.Jbuf,
      dX = this.dXbuf,
      held = 0;
    for (let pass = 0; pass <= LIMIT_PASSES; pass++) {
      sc[2] = lambda;
      const normal = lambda > 0 && this.choleskySolve(J, dX, m);
      if (!normal) this.svdStep(J, dX, m, pass === 0);
      if (!this.chain.hasLimits) break;
      const more = holdPastLimits(this.chain, this.theta, dTheta, locked, this.lockAt, lockStep);
      if (more === 0) break;
      held += more;
      // the reduced system: J without the held columns, dX without their motion
      reduceToFreeJoints(this.Jbuf, this.dXbuf, m, n, locked, lockStep, this.Jheld, this.dXheld);
      J = this.Jheld;
      dX = this.dXheld;
    }
    if (held > 0) for (let j = 0; j < n; j++) if (locked[j]) dTheta[j] = lockStep[j];
    return dTheta;
  }

  /** The number of goals set. */
  get goalCount(): number {
    return this.K;
  }

  /** The frames T_1 … T_n, E_1 … E_m of the pose last evaluated (by step() or evaluate()): a view of the workspace. */
  get poseFrames(): Float64Array {
    return this.frames;
  }

  /** The stacked, weighted J of the last step (m × n row-major, a view of the workspace). */
  get stackedJacobian(): Float64Array {
    return this.Jbuf.subarray(0, this.m * this.chain.n);
  }

  /** The stacked, weighted dX of the last step or evaluate() (clamped to maxStep when a step was taken; length m, a view of the workspace). */
  get stackedError(): Float64Array {
    return this.dXbuf.subarray(0, this.m);
  }

  /** The effector names of the goals, in the order of the rows. */
  goalEffectors(): string[] {
    return Array.from(this.goalEffector.subarray(0, this.K), (e) => this.chain.effectors.names[e]);
  }

  /**
   * Set the goals (validated; throws a RangeError naming the field) and restart the termination
   * tests. Allocates the record's per-goal arrays (set-up, not the hot path).
   */
  setGoals(goals: readonly MultiGoal[]): this {
    this.rng[0] = MULTI_RESTART_SEED;
    const chain = this.chain,
      names = chain.effectors.names;
    if (!Array.isArray(goals) || goals.length === 0)
      throw new RangeError(
        `goals must be a non-empty array of { effector, position, orientation?, weight?, priority? } (the chain "${chain.name}" has effectors: ${names.join(', ')})`,
      );
    if (goals.length > chain.effectors.count)
      throw new RangeError(
        `goals has ${goals.length} entries; the chain "${chain.name}" has ${chain.effectors.count} effectors (${names.join(', ')})`,
      );
    const seen = new Map<number, number>();
    const K = goals.length;
    const eff = new Int32Array(K),
      rows = new Int32Array(K),
      w = new Float64Array(K),
      pos = new Float64Array(3 * K),
      quat = new Float64Array(4 * K),
      prio = new Int32Array(K);
    goals.forEach((g, i) => {
      if (typeof g !== 'object' || g === null)
        throw new RangeError(
          `goals[${i}] must be an object { effector, position, orientation?, weight?, priority? }`,
        );
      const e = typeof g.effector === 'string' ? chain.effectorIndex(g.effector) : -1;
      if (e < 0)
        throw new RangeError(
          `goals[${i}].effector: the chain "${chain.name}" has no effector named ${JSON.stringify(String(g.effector))} (it has: ${names.join(', ')})`,
        );
      if (seen.has(e))
        throw new RangeError(
          `goals[${i}].effector: "${g.effector}" already has a goal (goals[${seen.get(e)}]); one goal per effector`,
        );
      seen.set(e, i);
      eff[i] = e;
      const p = g.position;
      if (
        p == null ||
        typeof p.length !== 'number' ||
        p.length !== 3 ||
        ![0, 1, 2].every((c) => typeof p[c] === 'number' && Number.isFinite(p[c]))
      ) {
        throw new RangeError(
          `goals[${i}].position must be three finite numbers [x, y, z] (got ${p == null ? String(p) : Array.from(p as ArrayLike<unknown>, String).join(', ')})`,
        );
      }
      // within the supported extent, as the serial solver's goals (±10¹⁵⁰ was accepted here)
      checkGoalPosition(chain, p, `goals[${i}].position`);
      pos[3 * i] = p[0];
      pos[3 * i + 1] = p[1];
      pos[3 * i + 2] = p[2];
      const q = g.orientation;
      if (q !== undefined) {
        if (
          q == null ||
          typeof q.length !== 'number' ||
          q.length !== 4 ||
          ![0, 1, 2, 3].every((c) => typeof q[c] === 'number' && Number.isFinite(q[c]))
        ) {
          throw new RangeError(
            `goals[${i}].orientation must be a quaternion [x, y, z, w] of four finite numbers`,
          );
        }
        const len = Math.hypot(q[0], q[1], q[2], q[3]);
        if (!(len > 1e-12))
          throw new RangeError(
            `goals[${i}].orientation must be a non-zero quaternion [x, y, z, w]`,
          );
        for (let c = 0; c < 4; c++) quat[4 * i + c] = q[c] / len;
        rows[i] = taskRows(chain, true);
      } else {
        quat[4 * i + 3] = 1;
        rows[i] = taskRows(chain, false);
      }
      const wi = g.weight ?? 1;
      if (!(typeof wi === 'number' && Number.isFinite(wi) && wi > 0))
        throw new RangeError(`goals[${i}].weight must be a finite number > 0 (got ${String(wi)})`);
      w[i] = wi;
      const pr = g.priority ?? 1;
      if (!(Number.isInteger(pr) && pr >= 1 && pr <= MULTI_MAX_PRIORITY))
        throw new RangeError(
          `goals[${i}].priority must be a whole number from 1 (the highest) to ${MULTI_MAX_PRIORITY} (got ${String(pr)})`,
        );
      prio[i] = pr;
    });
    this.K = K;
    this.goalEffector.set(eff);
    this.goalRows.set(rows);
    for (let g = 0; g < K; g++) this.goalOriented[g] = goals[g].orientation !== undefined ? 1 : 0;
    this.goalWeight.set(w);
    this.goalPos.set(pos);
    this.goalQuat.set(quat);
    this.levels = Int32Array.from(new Set(prio)).sort();
    for (let g = 0; g < K; g++) this.goalLevel[g] = this.levels.indexOf(prio[g]);
    while (this.wsLevels.length < this.levels.length) this.wsLevels.push(new SVDWorkspace());
    this.selection = eff.slice();
    let m = 0;
    for (let i = 0; i < K; i++) m += rows[i];
    this.m = m;
    this.setBlockStructure(eff, rows);
    // size the SVD workspaces now (the stacked J's and every level's), the preconditioner's
    // buffers too: they are otherwise made the first time a J is ill-conditioned enough, an
    // allocation in some later step
    this.ws.reserve(m, chain.n).reservePrecondition();
    if (this.levels.length > 1) {
      this.levels.forEach((level, li) => {
        let ml = 0;
        for (let g = 0; g < K; g++) if (prio[g] === level) ml += rows[g];
        this.wsLevels[li].reserve(ml, chain.n).reservePrecondition();
      });
    }
    const rec = this.record;
    rec.positionErrors = new Float64Array(K);
    rec.orientationErrors = new Float64Array(K);
    rec.goalStatus = Array.from({ length: K }, (): GoalStatus => 'not reached');
    rec.rows = m;
    rec.status = 'running';
    this.sigmaRows = 0;
    this.sigmaFresh = false;
    rec.lambda = this.options.method === 'pinv' ? 0 : this.options.lambda;
    rec.restarts = 0;
    rec.totalIterations = 0;
    this.reachBounds = goalReachBounds(chain, eff);
    // each goal's reach test: setGoalPosition's, the one home of it
    rec.beyondReach = new Array<boolean>(K).fill(false);
    rec.reach = new Array<OutOfReach>(K).fill('no');
    for (let g = 0; g < K; g++) this.setGoalPosition(g, pos[3 * g], pos[3 * g + 1], pos[3 * g + 2]);
    this.restartTermination();
    return this;
  }

  /**
   * The stacked J's block structure for these goals (JacobianBlocks): each row's goal, and for each
   * pair of goals the columns that both goals' effectors depend on. Allocates (set-up).
   */
  private setBlockStructure(eff: Int32Array, rows: Int32Array): void {
    const n = this.chain.n,
      K = eff.length,
      anc = this.chain.effectors.ancestors;
    const starts: number[] = [0],
      cols: number[] = [];
    for (let g = 0; g < K; g++)
      for (let h = 0; h <= g; h++) {
        for (let j = 0; j < n; j++)
          if (anc[eff[g] * n + j] === 1 && anc[eff[h] * n + j] === 1) cols.push(j);
        starts.push(cols.length);
      }
    const rowGroup = new Int32Array(6 * this.chain.effectors.count);
    for (let g = 0, row = 0; g < K; g++) for (let c = 0; c < rows[g]; c++) rowGroup[row++] = g;
    this.blocks = { rowGroup, start: Int32Array.from(starts), cols: Int32Array.from(cols) };
  }

  /**
   * Move goal g's target position to (x, y, z) (a drag), keeping the goal set; restarts the
   * termination tests. Allocation-free. Throws a RangeError naming goals[g].position when not finite.
   */
  setGoalPosition(g: number, x: number, y: number, z: number): this {
    if (!(Number.isInteger(g) && g >= 0 && g < this.K))
      throw new RangeError(`setGoalPosition: goal ${g} does not exist (there are ${this.K} goals)`);
    if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)))
      throw new RangeError(`goals[${g}].position must be three finite numbers [x, y, z]`);
    const p = this.goalPos,
      lim = goalLimit(this.chain);
    if (!(Math.abs(x) <= lim && Math.abs(y) <= lim && Math.abs(z) <= lim))
      checkGoalPosition(this.chain, [x, y, z], `goals[${g}].position`);
    p[3 * g] = x;
    p[3 * g + 1] = y;
    p[3 * g + 2] = z;
    // record.reach[g], and beyondReach[g] from it: a tree's goal by ‖G_g − A_g‖ > R_g
    // (goalReachBounds, with REACH_SLACK and the tolerance; in squares, and inline: Math.hypot, or
    // a helper method, allocated here, 24 bytes a drag step, the allocation test); a serial
    // chain's one goal by the serial solver's test (task.ts: beyond its greatest reach, inside
    // its least, or off a planar chain's plane)
    let kind: OutOfReach;
    if (this.chain.isTree) {
      const b = this.reachBounds,
        a = b.anchors,
        dx = x - a[3 * g],
        dy = y - a[3 * g + 1],
        dz = z - a[3 * g + 2],
        r = b.reach[g] * (1 + REACH_SLACK) + this.options.tolerance;
      kind = dx * dx + dy * dy + dz * dz > r * r ? 'beyond-reach' : 'no';
    } else {
      const pt = this.point;
      pt[0] = x;
      pt[1] = y;
      pt[2] = z;
      kind = outOfReach(this.chain, pt, this.options.tolerance);
    }
    this.record.reach[g] = kind;
    this.record.beyondReach[g] = kind !== 'no';
    this.restartTermination();
    return this;
  }

  /** The termination tests from the start (after new goals, a goal moved, or a new Θ): status 'running'. */
  private restartTermination(): void {
    this.iteration = 0;
    this.best = Infinity;
    this.bestLevel.fill(Infinity);
    this.sinceBest = 0;
    this.done = false;
    this.stepCap = this.options.maxJointStep;
    this.lastTotal = Infinity;
    this.record.status = 'running';
  }

  /** Θ ← θ (clamped to the limits); restarts the termination tests. σ and κ are empty until the next step or evaluate(). */
  setTheta(theta: ArrayLike<number>): this {
    this.chain.checkTheta(theta);
    this.theta.set(theta);
    this.sigmaRows = 0;
    this.sigmaFresh = false;
    this.chain.clampToLimits(this.theta);
    this.restartTermination();
    return this;
  }

  /**
   * The errors, statuses, dX (weighted, not yet clamped) and the stacked J of the current pose,
   * into the record and the workspaces; the record's σ and κ become this J's (computed when
   * read). The total error goes to scalars[1]. Returns whether every goal is reached.
   * Allocation-free.
   */
  private evaluatePose(): boolean {
    const rec = this.record,
      K = this.K;
    const chain = this.chain,
      o = this.options,
      n = chain.n,
      s = chain.scale;
    const frames = computeFrames(chain, this.theta, this.frames);
    const dX = this.dXbuf,
      sc = this.scalars,
      quatE = this.quatE;
    // dX and the errors, goal by goal
    let row = 0,
      total2 = 0,
      pos2 = 0,
      all = true;
    const d6 = this.dX6,
      planar = chain.planar !== null;
    for (let g = 0; g < K; g++) {
      const eo = 16 * (n + this.goalEffector[g]),
        w = this.goalWeight[g],
        oriented = this.goalOriented[g] === 1;
      // dX_g = G_g − E_g
      d6[0] = this.goalPos[3 * g] - frames[eo + 12];
      d6[1] = this.goalPos[3 * g + 1] - frames[eo + 13];
      d6[2] = this.goalPos[3 * g + 2] - frames[eo + 14];
      norm2Into(sc, 0, d6, 0, 3);
      const pe = sc[0];
      let oe = 0;
      if (oriented) {
        // dX_g,4..6 = rotation vector of q_G ⊗ q_E⁻¹ (world frame)
        quatFromMat4(quatE, frames, eo);
        const qG = this.quatG,
          gq = this.goalQuat;
        qG[0] = gq[4 * g];
        qG[1] = gq[4 * g + 1];
        qG[2] = gq[4 * g + 2];
        qG[3] = gq[4 * g + 3];
        rotationVectorBetween(d6, 3, qG, quatE);
        norm2Into(sc, 0, d6, 3, 3);
        oe = sc[0];
      } else d6[3] = d6[4] = d6[5] = 0;
      rec.positionErrors[g] = pe;
      rec.orientationErrors[g] = oe;
      pos2 += pe * pe;
      const reached = pe < o.tolerance && (!oriented || oe < o.orientationTolerance);
      rec.goalStatus[g] = reached ? 'reached' : 'not reached';
      if (!reached) all = false;
      total2 += pe * pe + s * s * oe * oe;
      // the goal's task rows (task.ts: a planar chain's plane, S·dX₆), × w_g
      const r = this.goalRows[g],
        S = oriented ? this.selPose : this.selPosition;
      for (let c = 0; c < r; c++) {
        let v = d6[c];
        if (planar) {
          v = 0;
          for (let q = 0; q < 6; q++) v += S[c * 6 + q] * d6[q];
        }
        dX[row + c] = w * v;
      }
      row += r;
    }
    const m = row;
    const total = Math.sqrt(total2);
    sc[1] = total;
    rec.totalError = total;
    rec.positionError = Math.sqrt(pos2);
    rec.rows = m;
    // J: the pose rows of the goals' effectors, then each goal's 3 or 6 rows × w_g
    const J6 = this.J6,
      J = this.Jbuf;
    stackedJacobianFromFrames(chain, frames, J6, 'pose', this.selection);
    row = 0;
    for (let g = 0; g < K; g++) {
      const r = this.goalRows[g],
        w = this.goalWeight[g],
        src = 6 * g * n,
        dst = row * n;
      if (planar) {
        // S·J₆ of the goal's effector (task.ts)
        const S = this.goalOriented[g] === 1 ? this.selPose : this.selPosition;
        for (let c = 0; c < r; c++)
          for (let j = 0; j < n; j++) {
            let v = 0;
            for (let q = 0; q < 6; q++) v += S[c * 6 + q] * J6[src + q * n + j];
            J[dst + c * n + j] = w * v;
          }
      } else for (let i = 0; i < r * n; i++) J[dst + i] = w * J6[src + i];
      row += r;
    }
    // the record's σ and κ are of this J (computed when read, unless the SVD below runs)
    this.sigmaFresh = false;
    this.sigmaRows = m;
    return all;
  }

  /**
   * The errors, statuses and stacked J (and, when read, σ and κ) of the pose as it is now,
   * without a step and without touching the stopping rules: what a page shows for the pose it
   * draws (step()'s record holds the pose before its step). Returns the record.
   */
  evaluate(): MultiRecord {
    if (this.K === 0) throw new RangeError('MultiIKSolver.evaluate: no goals; call setGoals first');
    this.evaluatePose();
    return this.record;
  }

  /** One iteration (see the header). Returns the record (reused). Allocation-free after warm-up. */
  step(): MultiRecord {
    const K = this.K;
    if (K === 0) throw new RangeError('MultiIKSolver.step: no goals; call setGoals first');
    const rec = this.record;
    if (this.done) {
      rec.dThetaNorm = 0;
      rec.trackingError = 0;
      return rec;
    }
    const o = this.options,
      n = this.chain.n,
      sc = this.scalars,
      dX = this.dXbuf,
      chain = this.chain;
    // the errors, dX and J of the pose before the step
    const all = this.evaluatePose();
    const m = this.m,
      total = sc[1];
    rec.iteration = this.iteration;
    // stopping rules on the pose before the step
    if (all) return this.finish('converged');
    if (this.progressed()) this.sinceBest = 0;
    else if (++this.sinceBest >= MULTI_STALL_WINDOW) return this.finish('stalled');
    if (this.iteration >= o.maxIterations) return this.finish('max-iterations');

    // per goal, ‖dX_g‖ > maxStep ⇒ dX_g ← dX_g · maxStep/‖dX_g‖ (each goal's own direction and a
    // step no longer than maxStep; clamping the stacked dX as one vector let the farthest goal
    // shrink every other goal's step: one-attempt success on the double Y was 38 %)
    norm2Into(sc, 0, dX, 0, m);
    const dxn = sc[0];
    for (let g = 0, row = 0; g < K; g++) {
      const r = this.goalRows[g];
      norm2Into(sc, 0, dX, row, r);
      if (sc[0] > o.maxStep) {
        const f = o.maxStep / sc[0];
        for (let c = row; c < row + r; c++) dX[c] *= f;
      }
      row += r;
    }

    // λ in scalars[2] (a double local that may also be the constant 0 is boxed by V8, and so is a
    // double argument of a call that is not inlined); error-scaled damping: λ² ← λ² · min(1, ‖dX‖/maxStep)
    if (o.method === 'pinv') sc[2] = 0;
    else if (o.errorScaledDamping) {
      const d = this.damping;
      d[0] = o.lambda;
      d[1] = dxn;
      d[2] = o.maxStep;
      sc[2] = errorScaledDampingInto(d)[0];
    } else sc[2] = o.lambda;
    const levels = this.levels.length > 1;
    if (levels) {
      // the lower levels' cap: halved after a step that raised the total error, else grown back
      // by half up to maxJointStep (an unreachable secondary otherwise circles its best pose at
      // the cap: measured on ytree, the primary then drifts by 10⁻³ m a step)
      this.stepCap =
        total > this.lastTotal
          ? Math.max(this.stepCap * 0.5, 1e-6 * o.maxJointStep)
          : Math.min(o.maxJointStep, this.stepCap * 1.5);
      this.lastTotal = total;
    }
    // one level: DLS by Cholesky (see the header), the joint limits held as active constraints
    const dTheta = levels ? this.prioritySolve() : this.limitedSolve(m);
    rec.lambda = sc[2];
    // the tracking error ‖J dΘ − dX‖ of the step, with the stacked J and the dX it asked for
    {
      const J = this.Jbuf;
      let t2 = 0;
      for (let r = 0; r < m; r++) {
        let v = -dX[r];
        const o = r * n;
        for (let j = 0; j < n; j++) v += J[o + j] * dTheta[j];
        t2 += v * v;
      }
      rec.trackingError = Math.sqrt(t2);
    }
    // Θ ← clamp(Θ + dΘ) (the held joints land on their limits; the clamp catches rounding)
    const theta = this.theta,
      locked = this.locked;
    for (let j = 0; j < n; j++) theta[j] = locked[j] ? this.lockAt[j] : theta[j] + dTheta[j];
    chain.clampToLimits(theta);
    norm2Into(sc, 0, dTheta, 0, n);
    rec.dThetaNorm = sc[0];
    this.lastStep = sc[0];
    this.iteration++;
    rec.status = 'running';
    return rec;
  }

  /**
   * The task-priority solve (see the header), level by level, into this.dTheta:
   *   Ĵ_l = J_l − (J_l Q) Qᵀ,  dΘ ← dΘ + Ĵ_l^† (dX_l − J_l dΘ),  Q ← [Q, v_i of Ĵ_l above the cut-off].
   * J and dX are this step's weighted, clamped stacked ones.
   * Allocation-free. One SVD workspace of its own serves every level, so the record's σ stay the
   * stacked J's.
   */
  private prioritySolve(): Float64Array {
    const n = this.chain.n;
    // A joint that the step would carry past a limit goes to the limit and is held there: its step
    // is limit − θ_j, its column is dropped from every level's Ĵ, its motion is taken out of every
    // level's residual, and the levels are solved again (clamping it afterwards would undo the
    // null-space property and let a lower level move a higher level's effectors). At most n + 1 passes.
    this.locked.fill(0);
    for (let pass = 0; pass <= n; pass++) {
      const dTheta = this.priorityPass();
      if (
        holdPastLimits(this.chain, this.theta, dTheta, this.locked, this.lockAt, this.lockStep) ===
        0
      )
        return dTheta;
    }
    return this.dTheta;
  }

  /** One pass of the task-priority solve: the `locked` joints step to their limits (lockStep), their columns dropped. */
  private priorityPass(): Float64Array {
    const n = this.chain.n,
      K = this.K,
      J = this.Jbuf,
      dX = this.dXbuf,
      Jl = this.Jl,
      rl = this.rl,
      Q = this.Q,
      o = this.options;
    const dTheta = this.dTheta,
      dl = this.dl,
      gains = this.gainsL,
      levels = this.levels,
      locked = this.locked;
    // λ: the options' (the record's λ is the stacked J's, error-scaled by the whole ‖dX‖)
    const pinv = o.method === 'pinv',
      lambda = pinv ? 0 : o.lambda,
      lockStep = this.lockStep;
    // dΘ_0: the held joints' steps to their limits, 0 for the others
    for (let j = 0; j < n; j++) dTheta[j] = locked[j] ? lockStep[j] : 0;
    let q = 0; // columns of Q
    for (let li = 0; li < levels.length && q < n; li++) {
      // gather the level's rows of J into Jl, and rl = dX_l − J_l dΘ
      let ml = 0,
        row = 0,
        fro2 = 0,
        dx2 = 0;
      for (let g = 0; g < K; g++) {
        const r = this.goalRows[g];
        if (this.goalLevel[g] === li) {
          for (let c = 0; c < r; c++) {
            const src = (row + c) * n,
              dst = (ml + c) * n;
            let jd = 0;
            // rl = dX_l − J_l dΘ with every column (a held joint's step too); Ĵ's rows without the held columns
            for (let j = 0; j < n; j++) {
              const a = J[src + j];
              jd += a * dTheta[j];
              if (locked[j]) Jl[dst + j] = 0;
              else {
                Jl[dst + j] = a;
                fro2 += a * a;
              }
            }
            rl[ml + c] = dX[row + c] - jd;
            dx2 += dX[row + c] * dX[row + c];
          }
          ml += r;
        }
        row += r;
      }
      // Ĵ_l = J_l − (J_l Q) Qᵀ, row by row (modified Gram–Schmidt against Q's columns)
      for (let i = 0; i < ml; i++) {
        const a = i * n;
        for (let c = 0; c < q; c++) {
          let coef = 0;
          for (let j = 0; j < n; j++) coef += Jl[a + j] * Q[j * n + c];
          if (coef !== 0) for (let j = 0; j < n; j++) Jl[a + j] -= coef * Q[j * n + c];
        }
      }
      const ws = svdInto(this.wsLevels[li], Jl, ml, n, COLD);
      const k = ws.k;
      // the level's cut-off: max(rcond·σ_max(Ĵ_l), PRIORITY_NULL_CUTOFF·‖J_l‖_F)
      const cut = Math.max(o.rcond * ws.S[0], PRIORITY_NULL_CUTOFF * Math.sqrt(fro2));
      // φ_i = σ_i/(σ_i² + λ_l²) (dls) or 1/σ_i (pinv), 0 at or below the cut-off; with error-scaled
      // damping λ_l² = λ² · min(1, ‖dX_l‖/maxStep), the level's own error (so that a primary met
      // is solved by Gauss–Newton's steps again, whatever the secondary's error)
      const d = this.damping;
      d[0] = lambda;
      d[1] = Math.sqrt(dx2);
      d[2] = o.maxStep;
      if (o.errorScaledDamping) errorScaledDampingInto(d);
      const l2 = d[0] * d[0];
      for (let i = 0; i < k; i++) {
        const si = ws.S[i];
        gains[i] = si > cut ? (pinv || l2 === 0 ? 1 / si : si / (si * si + l2)) : 0;
      }
      applyGains(dl, ws, rl, gains);
      // below the first level: ‖dΘ_l − dΘ_{l−1}‖ > maxJointStep ⇒ that part × maxJointStep/‖·‖
      let f = 1;
      if (li > 0) {
        norm2Into(this.scalars, 0, dl, 0, n);
        const dn = this.scalars[0];
        if (dn > this.stepCap) f = this.stepCap / dn;
      }
      for (let j = 0; j < n; j++) dTheta[j] += f * dl[j];
      // Q ← [Q, v_i (σ_i > cut)], each re-orthogonalised against Q once more
      const V = ws.V;
      for (let i = 0; i < k && q < n; i++) {
        if (!(ws.S[i] > cut)) break;
        for (let j = 0; j < n; j++) Q[j * n + q] = V[j * k + i];
        for (let c = 0; c < q; c++) {
          let coef = 0;
          for (let j = 0; j < n; j++) coef += Q[j * n + q] * Q[j * n + c];
          for (let j = 0; j < n; j++) Q[j * n + q] -= coef * Q[j * n + c];
        }
        let len2 = 0;
        for (let j = 0; j < n; j++) len2 += Q[j * n + q] * Q[j * n + q];
        if (!(len2 > 0.5)) continue; // (not expected: v_i ⟂ Q already, as Ĵ_l's rows are)
        const inv = 1 / Math.sqrt(len2);
        for (let j = 0; j < n; j++) Q[j * n + q] *= inv;
        q++;
      }
    }
    return dTheta;
  }

  /**
   * Progress: the total error fell below (1 − MULTI_STALL_RELATIVE) × its best so far; with
   * priorities, any level's error did (so a primary still converging is not called stalled while
   * an unreachable secondary stays where it is). Allocation-free.
   */
  private progressed(): boolean {
    // the total error is in scalars[1] (a double argument would be boxed when the call is not inlined)
    const total = this.scalars[1];
    let better = false;
    if (total < (1 - MULTI_STALL_RELATIVE) * this.best) {
      this.best = total;
      better = true;
    }
    const L = this.levels.length;
    if (L < 2) return better;
    const e = this.levelSquares(this.levelError);
    for (let l = 0; l < L; l++) {
      if (e[l] < (1 - MULTI_STALL_RELATIVE) ** 2 * this.bestLevel[l]) {
        this.bestLevel[l] = e[l];
        better = true;
      }
    }
    return better;
  }

  /** out[l] = Σ ‖G_g − E_g‖² + (s·angle_g)² over the record's goals of level l. Allocation-free. */
  private levelSquares(out: Float64Array): Float64Array {
    const s = this.chain.scale,
      rec = this.record;
    for (let l = 0; l < this.levels.length; l++) out[l] = 0;
    for (let g = 0; g < this.K; g++) {
      const pe = rec.positionErrors[g],
        oe = rec.orientationErrors[g];
      out[this.goalLevel[g]] += pe * pe + s * s * oe * oe;
    }
    return out;
  }

  /** out[l] = √(levelSquares) (one level: the total error). */
  private levelErrors(out: Float64Array): Float64Array {
    this.levelSquares(out);
    for (let l = 0; l < this.levels.length; l++) out[l] = Math.sqrt(out[l]);
    return out;
  }

  /**
   * Is the record's attempt better than the errors `best`? Level by level: the first level whose errors
   * differ by more than the tolerance decides (a higher level's goals come first).
   */
  private betterThan(best: Float64Array): boolean {
    const errors = this.levelErrors(new Float64Array(best.length));
    for (let l = 0; l < best.length; l++) {
      if (errors[l] < best[l] - this.options.tolerance) return true;
      if (errors[l] > best[l] + this.options.tolerance) return false;
    }
    return false;
  }

  /** Whether some goal of the record is not reached and not provably out of reach. */
  private missedReachable(): boolean {
    const rec = this.record;
    for (let g = 0; g < this.K; g++)
      if (rec.goalStatus[g] !== 'reached' && !rec.beyondReach[g]) return true;
    return false;
  }

  private finish(status: MultiStatus): MultiRecord {
    const rec = this.record;
    // stopped short with a goal provably out of reach: 'unreachable' (the serial solver's rule)
    if (status === 'stalled' || status === 'max-iterations') {
      for (let g = 0; g < this.K; g++) if (rec.beyondReach[g]) status = 'unreachable';
    }
    rec.status = status;
    rec.dThetaNorm = 0;
    rec.trackingError = 0;
    this.done = true;
    return rec;
  }

  /**
   * Step until a status other than 'running'; with the restarts safeguard, start again from a
   * pseudo-random pose after an attempt short of the goals, and end with the best attempt (the
   * lowest total error), solved once more from its end pose so that the record is its own.
   */
  solve(): MultiRecord {
    const budget = this.options.maxTotalIterations;
    let used = 0;
    // one attempt, within what is left of the budget
    const attempt = () => {
      let r = this.step();
      while (r.status === 'running' && used + this.iteration < budget) r = this.step();
      if (r.status === 'running') r = this.finish('max-iterations');
      used += this.iteration;
      return r;
    };
    let rec = attempt();
    let made = 0;
    // no restarts when every goal missed is provably out of reach (the serial solver's rule for
    // its one goal): no pose reaches them; a reachable goal missed is worth another start
    if (
      rec.status !== 'converged' &&
      this.missedReachable() &&
      this.options.restarts > 0 &&
      used < budget
    ) {
      const best = Float64Array.from(this.theta);
      const bestErrors = this.levelErrors(new Float64Array(this.levels.length));
      const pose = new Float64Array(this.chain.n);
      while (
        made < this.options.restarts &&
        rec.status !== 'converged' &&
        this.missedReachable() &&
        used < budget
      ) {
        made++;
        this.setTheta(randomPoseFromState(pose, this.rng, this.chain.lower, this.chain.upper));
        rec = attempt();
        if (this.betterThan(bestErrors)) {
          this.levelErrors(bestErrors);
          best.set(this.theta);
        }
      }
      if (rec.status !== 'converged') {
        this.setTheta(best);
        if (used < budget) rec = attempt();
        else {
          // the budget is spent: the best pose, evaluated, as the answer
          this.evaluate();
          rec = this.finish('max-iterations');
        }
      }
    }
    rec.restarts = made;
    rec.totalIterations = used;
    return rec;
  }
}

/** solveIK's answer for several goals: the final record, copied (the solver's own arrays are reused). */
export interface MultiResult {
  status: MultiStatus;
  /** Θ at the end. */
  theta: Float64Array;
  /** Per goal, in the order given: ‖G − E‖, the orientation angle, and 'reached' or not. */
  positionErrors: Float64Array;
  orientationErrors: Float64Array;
  goalStatus: GoalStatus[];
  totalError: number;
  iterations: number;
  restarts: number;
  /** The iterations of every attempt together (options.maxTotalIterations bounds them). */
  totalIterations: number;
  /** σ and κ of the last step's stacked J. */
  sigma: Float64Array;
  kappa: number;
}

/**
 * Several goals at once, from θ0 (MultiIKSolver.setGoals, then solve(): with the restarts
 * safeguard unless options.restarts is 0). Throws a RangeError naming the field for bad input.
 */
export function solveMultiIK(
  chain: Chain,
  theta0: ArrayLike<number>,
  goals: readonly MultiGoal[],
  options?: MultiIKOptions,
): MultiResult {
  const r = new MultiIKSolver(chain, theta0, options).setGoals(goals).solve();
  return {
    status: r.status,
    theta: Float64Array.from(r.theta),
    positionErrors: Float64Array.from(r.positionErrors),
    orientationErrors: Float64Array.from(r.orientationErrors),
    goalStatus: [...r.goalStatus],
    totalError: r.totalError,
    iterations: r.iteration,
    restarts: r.restarts,
    totalIterations: r.totalIterations,
    sigma: Float64Array.from(r.sigma),
    kappa: r.kappa,
  };
}

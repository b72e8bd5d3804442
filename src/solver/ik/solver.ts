/**
 * The IK iteration of the lecture, for one goal and for several (a tree's effectors): one solver.
 *   1. per goal g (one, on the chain's end, with setGoal; K with setGoals, each on a named
 *      effector e_g with a weight w_g, default 1):
 *        dX_g = w_g (G_g − E_g)  (and, with an orientation goal, w_g·w_o · the rotation vector from
 *        E_g's orientation to the goal's, w_o = options.orientationWeight: the lecture's closing
 *        question), its task rows (task.ts: a planar chain's 2 or 3), stacked goal by goal:
 *        dX = [dX_1; …; dX_K], and J = [w_1 J_{e_1}; …; w_K J_{e_K}] likewise (the geometric
 *        Jacobian of each effector, zero where a joint does not move it: kinematics.ts);
 *   2. per goal, if ‖dX_g‖ is large, a smaller step in the same direction (maxStep), since the
 *      linearization dX = J(Θ) dΘ only holds locally and the tracking error ‖J(Θ)dΘ − dX‖ grows
 *      with the step (per goal: a far goal does not shrink the others' steps; one-attempt
 *      success on the double Y was 38 % with the stacked dX clamped as one vector);
 *   3. invert J (pinv, DLS, SDLS or the transpose; CCD for one goal), Θ ← Θ + dΘ; with
 *      options.nullSpace, plus a secondary task in the null space of J (nullSpace.ts),
 *      dΘ = J⁺dX + (I − J⁺J) z, before the trust region and the joint limits act; the joint
 *      limits as active constraints (limits.ts: a joint the step would carry past a limit is held
 *      there, its column removed, and the rest solved again);
 *   4. stop when every ‖G_g − E_g‖ < tolerance, or at the iteration cap; flag near-singular
 *      iterations by κ = σ_max/σ_min.
 *
 * DLS by the SVD, J = U Σ Vᵀ, dΘ = Σ σ_i/(σ_i² + λ²) v_i u_iᵀ dX, or (options.normalEquations,
 * inside solve() when nothing needs the SVD) by the damped normal equations
 *   dΘ = Jᵀ (J Jᵀ + λ² I)⁻¹ dX  (= (Jᵀ J + λ² I)⁻¹ Jᵀ dX, used when m > n),
 * whose matrix is symmetric positive definite with every eigenvalue ≥ λ²: Cholesky is stable
 * while κ(J Jᵀ + λ² I) ≤ (σ_max² + λ²)/λ² stays moderate, so λ² is held at CHOLESKY_MIN_DAMPING ·
 * tr(J Jᵀ)/p or more there, and the sums skip the stacked J's structural zeros (42 % of the
 * humanoid's J Jᵀ flops). This is not the normal equations lesson 5 warns of (JᵀJ x = Jᵀ dX,
 * κ squared, undamped): the damping bounds the conditioning (tests/solver/multi-cholesky.test.ts).
 *
 * Priorities (setGoals, optional; Nakamura 1987, Siciliano & Slotine 1991). A goal's `priority`
 * (1, the default, is the highest) puts its rows into level l. With more than one level, step 3
 * is the recursive task-priority solve (prioritySolve), level by level:
 *   dΘ_0 = 0,  P_0 = I,
 *   Ĵ_l = J_l P_{l−1},  dΘ_l = dΘ_{l−1} + Ĵ_l^† (dX_l − J_l dΘ_{l−1}),  P_l = P_{l−1} − Ĵ_l⁺ Ĵ_l,
 * with P_l kept as an orthonormal basis Q of the row spaces used so far (P = I − Q Qᵀ). A lower
 * level moves the joints only in directions that leave every higher level's effectors still (to
 * first order). The cut-off of a level is max(rcond·σ_max(Ĵ_l), PRIORITY_NULL_CUTOFF·‖J_l‖_F);
 * each lower level's part of dΘ is held to options.priorityJointStep.
 *
 * The statuses say what was tested, and never more:
 *   converged    every ‖G_g − E_g‖ < tolerance (and rotation error below its tolerance);
 *   unreachable  a goal is provably out of reach (one goal, task.ts: ‖G − P₁‖ beyond the chain's
 *                greatest reach, inside its least, or off a planar chain's plane; a tree's goal:
 *                beyond the sum of the lengths along its effector's path, goalReachBounds) and the
 *                arm has stopped approaching: fully extended toward G (the lecture's test, one
 *                goal), or stallWindow iterations have not lowered the error, or the cap is reached;
 *   stalled      stallWindow iterations have not lowered the total error (or no step could) short
 *                of goals not provably out of reach; `stallCause` names why: a joint held at its
 *                limit, a singularity (κ above nearSingularKappa), or a local minimum;
 *   max-iterations  the cap (or solve()'s budget, maxTotalIterations) was reached first.
 * The total error is e = √(Σ_g ‖G_g − E_g‖² + (s·angle_g)²) (unweighted).
 *
 * Which rows of J the solve uses is task.ts's rule. The safeguards beyond the lecture's iteration
 * (options.ts: trust region, step rejection, restarts, variable and error-scaled damping) are
 * options; LECTURE_ITERATION turns them all off. setGoals' defaults differ where measured
 * (options.ts GoalForm).
 *
 * IKSolver.step() is the stepping form the scene calls once per animation frame; after the
 * first step for a goal it allocates nothing. solveIK() runs it to the end.
 */
import type { Quat, Vec3 } from '../types.ts';
import type { Chain } from '../chain.ts';
import { computeFrames, stackedJacobianFromFrames } from '../kinematics.ts';
import { SVDWorkspace, svdInto } from '../svd/index.ts';
import {
  SDLS_GAMMA_MAX,
  type JacobianBlocks,
  applyGains,
  conditioningInto,
  dampedNormalSolveInto,
  dlsGainsInto,
  errorScaledDampingInto,
  pinvGains,
  sdlsStep,
  transposeGains,
  variableDamping,
} from '../inverse.ts';
import {
  EPS,
  arenaViews,
  fillWith,
  norm2Into,
  quatFromMat4,
  rotationVectorBetween,
} from '../linalg.ts';
import { randomPoseFromState } from '../random.ts';
import {
  type OutOfReach,
  checkGoalPosition,
  goalLimit,
  goalOutOfReach,
  taskRows,
  taskSelection,
} from '../task.ts';
import {
  type GoalForm,
  type IKMethod,
  type IKOptions,
  type ResolvedIKOptions,
  STALL_RELATIVE,
  STALL_WINDOW,
  resolveOptions,
} from './options.ts';
import {
  jacobianDerivative,
  jointAncestry,
  jointLimitGradient,
  jointLimitStepScale,
  projectNullSpace,
} from './nullSpace.ts';
import { ccdSweep, ccdWorkspaceSize } from './ccd.ts';
import { LIMIT_PASSES, holdPastLimits, reduceToFreeJoints } from './limits.ts';
import {
  type GoalSet,
  type MultiGoal,
  REACH_SLACK,
  goalBlocks,
  goalReachBounds,
  parseGoals,
} from './goals.ts';

export { STALL_RELATIVE, STALL_WINDOW };

export type IKStatus = 'converged' | 'unreachable' | 'stalled' | 'max-iterations';
/** A record's status: 'running' until the iteration ends the solve. */
export type MultiStatus = IKStatus | 'running';
/** Per goal: 'reached' when under both tolerances. */
export type GoalStatus = 'reached' | 'not reached';
/** Why a solve stalled: a joint held at its limit, a singularity, or a local minimum of ‖G − E‖. */
export type StallCause = 'joint-limit' | 'singularity' | 'local-minimum';
/**
 * The test that ended a solve: ‖G − E‖ below the tolerance; the arm fully extended toward G;
 * stallWindow iterations without progress; no step accepted (step rejection gave up); the cap.
 */
export type StopTest = 'tolerance' | 'extended' | 'no-progress' | 'no-descent' | 'iteration-cap';

export interface IKGoal {
  position: Vec3 | ArrayLike<number>;
  /** Unit quaternion [x, y, z, w]; normalized if it is not. */
  orientation?: Quat | ArrayLike<number>;
}

/** Iterations before the "fully extended toward G" test may end a solve as unreachable. */
export const UNREACHABLE_MIN_ITERATIONS = 3;
/**
 * The arm counts as fully extended toward G when moving any joint changes ‖G − E‖ only to
 * second order: ‖J_vᵀ ê‖ ≤ UNREACHABLE_COSINE · ‖J_v‖_F, with ê = (G − E)/‖G − E‖.
 */
export const UNREACHABLE_COSINE = 1e-3;
/**
 * Far from G a step moves E by at most maxStep, so ‖G − E‖ falls by at most
 * stallWindow · maxStep in a window: beyond STALL_WINDOW · maxStep / STALL_RELATIVE (2.5·10⁵
 * maxSteps) the relative test alone called a steady approach a stall (a goal 10⁶ along a
 * prismatic joint's travel ended 'stalled', cause 'local-minimum'). So a fall of
 * STALL_STEP_FRACTION · maxStep counts as progress too, as long as it is STALL_ROUNDING_ULPS
 * ulps of the error or more: farther out (a goal 10²⁰ away, where an ulp of ‖G − E‖ is 1.6·10⁴)
 * a fall of that size can be rounding alone. Nearer than 100 maxSteps the relative test is the
 * weaker one, so nothing changes there.
 */
export const STALL_STEP_FRACTION = 1e-2;
export const STALL_ROUNDING_ULPS = 1024;
/** The tolerance on each goal's orientation error (rad): options.orientationTolerance's default. */
export const MULTI_ORIENTATION_TOLERANCE = 1e-8;
/**
 * The task-priority solve's absolute cut-off, relative to the level's ‖J_l‖_F: σ_i of Ĵ_l below
 * PRIORITY_NULL_CUTOFF·‖J_l‖_F count as zero (the higher levels took that direction).
 */
export const PRIORITY_NULL_CUTOFF = 1e-9;
/**
 * DLS by Cholesky of the smaller system A (J Jᵀ + λ² I, or Jᵀ J + λ² I; p = min(m, n) rows) only
 * when λ² ≥ this × tr(A − λ² I)/p: then κ(A) ≤ about p/this = 10⁸·p, and the solve keeps at least
 * 6 of the 16 digits of dΘ even at the bound (most steps are far from it: λ = 0.05·s gives κ of
 * the order of 10³). Below it, the SVD.
 */
export const CHOLESKY_MIN_DAMPING = 1e-8;
const WARM = Object.freeze({ warmStart: true });
const COLD = Object.freeze({ warmStart: false });
/** Warm-start the SVD when the previous ‖dΘ‖ was below this (rad or length). */
const WARM_START_MAX_STEP = 0.05;
/** With `monotone`: steps rejected at most per iteration (the trust region shrinks 4× each time). */
const MAX_REJECTED_STEPS = 8;
/**
 * Slots of `scalars`: the ‖dΘ‖ asked for, ‖dΘ‖ before the cap, the error at trial frames, a norm
 * just formed, a pair to take the norm of (two slots), ‖(I − J⁺J) z‖ of the last solve, κ
 * and the manipulability (conditioningInto, two slots), and λ of the step.
 */
const SC_REQUESTED = 0,
  SC_NORM = 1,
  SC_ERROR = 2,
  SC_TMP = 3,
  SC_PAIR = 4,
  SC_NULL = 6,
  SC_KAPPA = 7,
  SC_LAMBDA = 9;
/** Seed of the restart poses (fixed, so that a solve is reproducible): one goal, several goals. */
const RESTART_SEED = 0x1c5;
const MULTI_RESTART_SEED = 0x5eed;
/** Newton iterations for the trust-region λ, and the relative slack on ‖dΘ‖² it stops at. */
const TRUST_NEWTON_ITERATIONS = 30;
const TRUST_TOLERANCE = 1e-6;

/** One iteration, as the scene and the widgets read it. See IKSolver.step for the timing. */
export interface IterationRecord {
  /** Index of this iteration within the current attempt, 0 for the first evaluation of a goal. */
  iteration: number;
  /** 'running' until the iteration ends the solve. */
  status: MultiStatus;
  /** With status 'stalled': why (see StallCause); else null. */
  stallCause: StallCause | null;
  /** With stallCause 'joint-limit': the joint held (0-based); else −1. */
  limitJoint: number;
  /** Once the solve has ended: the test that ended it; else null. */
  stopTest: StopTest | null;
  /** Restarts made for this goal so far (the restarts safeguard). */
  restarts: number;
  /** Whether this iteration began a new attempt from a restart pose instead of taking a step. */
  restarted: boolean;
  /** Updates of Θ for these goals so far, over every attempt (≤ options.maxTotalIterations). */
  totalIterations: number;
  /** Θ after this iteration's update (equal to the pose evaluated when no step was taken). */
  theta: Float64Array;
  /** End-effector position E at the start of the iteration (several goals: the first goal's). */
  position: Float64Array;
  /** ‖G − E‖ at the start of the iteration (several goals: √(Σ_g ‖G_g − E_g‖²)). */
  positionError: number;
  /** Rotation angle (rad) from E's orientation to the goal's; 0 without an orientation goal (several: √Σ). */
  orientationError: number;
  /** ‖G_g − E_g‖ per goal, at the start of the iteration. */
  positionErrors: Float64Array;
  /** The rotation angle per goal (0 for a goal without an orientation). */
  orientationErrors: Float64Array;
  /** Per goal: 'reached' when under both tolerances. */
  goalStatus: GoalStatus[];
  /** The total error √(Σ_g ‖G_g − E_g‖² + (s·angle_g)²) the stopping tests compare. */
  totalError: number;
  /**
   * Per goal, which test proves it out of reach ('no' when none does): 'beyond-reach' (a tree's
   * goalReachBounds, or a serial chain's greatest reach), 'inside-reach' (nearer the first joint
   * than a serial chain's least reach) or 'off-plane' (off a planar chain's plane; task.ts).
   */
  reach: OutOfReach[];
  /** Per goal: reach[g] !== 'no'. A solve that stops short with such a goal ends 'unreachable'. */
  beyondReach: boolean[];
  /** Task rows m (per goal 2 or 3 for planar chains, 3 or 6 for spatial ones). */
  m: number;
  /** The dX used (after the maxStep clamp), length m. */
  dX: Float64Array;
  /** Whether dX was scaled down to maxStep (for some goal). */
  clamped: boolean;
  /** dΘ applied, length n. */
  dTheta: Float64Array;
  dThetaNorm: number;
  /**
   * ‖dΘ‖ the method asked for before the maxJointStep limit: the joint speed that blows up
   * near a singularity (equal to dThetaNorm when the limit did not act). With options.nullSpace,
   * of the whole step asked for, the null-space term (I − J⁺J) z included.
   */
  dThetaRequestedNorm: number;
  /** Tracking error ‖J(Θ)dΘ − dX‖ of the linearization. */
  trackingError: number;
  /**
   * ‖(I − J⁺J) z‖, the norm of the null-space term of options.nullSpace as formed from this
   * iteration's J, before the trust region and the joint limits act on the step (0 when
   * nullSpace is 'off', and when no step was taken).
   */
  nullSpaceStep: number;
  /**
   * The task Jacobian J(Θ) at the start of the iteration, m×n row-major. With an orientation
   * goal and options.orientationWeight w ≠ 1 (or goal weights), the weighted W J, as are dX,
   * σ, U, V, κ, the filter factors and the tracking error: the system the step solved.
   */
  J: Float64Array;
  /**
   * Singular values of J, descending, length k = min(m, n). (With options.normalEquations in
   * solve(), or leanSteps, those of the last SVD taken: evaluate() gives the pose's.)
   */
  sigma: Float64Array;
  /** Left singular vectors u_i (m×k row-major) and right ones v_i (n×k). */
  U: Float64Array;
  V: Float64Array;
  /** κ = σ_max/σ_min (Infinity at a singularity). */
  kappa: number;
  /** √det(JJᵀ) = Π σ_i. */
  manipulability: number;
  /** λ used (0 for pinv and transpose). */
  lambda: number;
  /** Gains φ_i with dΘ = Σ φ_i v_i u_iᵀ dX: 1/σ_i (pinv), σ_i/(σ_i²+λ²) (DLS), … (0 after a Cholesky step). */
  filterFactors: Float64Array;
  /** κ above nearSingularKappa. */
  nearSingular: boolean;
  /** Joints held at a limit in this iteration. */
  lockedJoints: number;
  /** Sweeps the SVD took. */
  svdSweeps: number;
  /** Steps rejected (error would have risen) before the one taken, with `monotone`. */
  rejectedSteps: number;
}
/** The record of several goals is the same record. */
export type MultiRecord = IterationRecord;

export interface IKResult {
  theta: Float64Array;
  status: IKStatus;
  /** With status 'stalled': why. */
  stallCause: StallCause | null;
  /** Updates applied to Θ, over all attempts. */
  iterations: number;
  /** Restarts made after a stall (0 when the first attempt ended the solve). */
  restarts: number;
  positionError: number;
  orientationError: number;
  /** Per goal (one with setGoal): ‖G_g − E_g‖, the angle, 'reached' or not, at the end. */
  positionErrors: Float64Array;
  orientationErrors: Float64Array;
  goalStatus: GoalStatus[];
  /** √(Σ_g ‖G_g − E_g‖² + (s·angle_g)²) at the end. */
  totalError: number;
  /** The iterations of every attempt together (= iterations; options.maxTotalIterations bounds them). */
  totalIterations: number;
  trace?: IterationRecord[];
}

/** solveIK's answer for several goals: the final record's numbers, copied. */
export interface MultiResult {
  status: IKStatus;
  /** Θ at the end. */
  theta: Float64Array;
  /** Per goal, in the order given: ‖G − E‖, the orientation angle, and 'reached' or not. */
  positionErrors: Float64Array;
  orientationErrors: Float64Array;
  goalStatus: GoalStatus[];
  totalError: number;
  /** The iterations of the last attempt. */
  iterations: number;
  restarts: number;
  /** The iterations of every attempt together (options.maxTotalIterations bounds them). */
  totalIterations: number;
  /** σ and κ of the stacked J at the final pose. */
  sigma: Float64Array;
  kappa: number;
}

function checkVector(v: unknown, len: number, what: string): ArrayLike<number> {
  if (v == null || typeof (v as ArrayLike<number>).length !== 'number')
    throw new RangeError(`${what} must be an array of ${len} numbers`);
  const a = v as ArrayLike<number>;
  if (a.length !== len) throw new RangeError(`${what} must have ${len} entries (got ${a.length})`);
  for (let i = 0; i < len; i++) {
    if (typeof a[i] !== 'number' || !Number.isFinite(a[i]))
      throw new RangeError(`${what}[${i}] is ${String(a[i])}; it must be a finite number`);
  }
  return a;
}

/** A deep copy of a record (for traces and for keeping one past the next step). */
export function cloneRecord(r: IterationRecord): IterationRecord {
  return {
    ...r,
    theta: r.theta.slice(),
    position: r.position.slice(),
    positionErrors: r.positionErrors.slice(),
    orientationErrors: r.orientationErrors.slice(),
    goalStatus: [...r.goalStatus],
    reach: [...r.reach],
    beyondReach: [...r.beyondReach],
    dX: r.dX.slice(),
    dTheta: r.dTheta.slice(),
    J: r.J.slice(),
    sigma: r.sigma.slice(),
    U: r.U.slice(),
    V: r.V.slice(),
    filterFactors: r.filterFactors.slice(),
  };
}

/**
 * The stepping IK solver. Create it once per chain; set a goal (setGoal) or several (setGoals);
 * call step() once per frame, or solve().
 */
export class IKSolver {
  readonly chain: Chain;
  options: ResolvedIKOptions;
  /** The current Θ (updated in place by step()). */
  readonly theta: Float64Array;
  /** The record of the last step (the same object every time; clone it to keep it). */
  record: IterationRecord;
  /**
   * step() as solve() runs it without a trace: a converged pose is not given J and the SVD, and
   * (options.normalEquations) DLS steps by the normal equations, so that the record's σ, U, V, κ
   * are those of the last SVD taken. evaluate() always gives the pose's. For a page that steps
   * many times a frame and then evaluates the pose it draws.
   */
  leanSteps = false;

  /** The options as given (the defaults are resolved for the goal form: options.ts GoalForm). */
  private given: IKOptions;
  private form: GoalForm = 'one';
  // the goals: K of them (one with setGoal), each on an effector, 3 position and 4 quaternion
  // numbers, a weight, its task rows and its priority level (its index in `levels`)
  private K = 0;
  private readonly goalEffector: Int32Array;
  private readonly goalRows: Int32Array;
  private readonly goalOriented: Uint8Array;
  private readonly goalWeight: Float64Array;
  private readonly goalPos: Float64Array;
  private readonly goalQuat: Float64Array;
  private readonly goalLevel: Int32Array;
  /** The distinct priority levels in use (length 1: no task-priority solve). */
  private levels: Int32Array = Int32Array.of(1);
  /** The effectors of the goals, for stackedJacobianFromFrames. */
  private selection: Int32Array;
  /** The stacked J's block structure (setGoals on a tree), for the normal equations; else null. */
  private blocks: JacobianBlocks | null = null;
  /** A tree's goals' reach bounds (goalReachBounds), set by setGoals. */
  private reachBounds: { anchors: Float64Array; reach: Float64Array } | null = null;
  private hasOrientation = false;
  private hasGoal = false;
  private m = 0;
  /** A planar chain's task-row selections S (task.ts), without and with the orientation row. */
  private readonly selPosition: Float64Array;
  private readonly selPose: Float64Array;
  private frames: Float64Array;
  /** The geometric Jacobian's 6 rows per goal (the goals' effectors), then weighted in place. */
  private readonly J6: Float64Array;
  /** The stacked task J when it is not a view of J6 (a planar chain's S·J₆, or several goals). */
  private readonly Jt: Float64Array;
  private readonly Jl: Float64Array;
  /** Per goal the 6-row error [G − E; rotation vector] (weighted once the step forms dX). */
  private readonly dX6: Float64Array;
  private readonly dXl: Float64Array;
  /** Per goal ‖G_g − E_g‖ and s·angle_g, for the total error. */
  private readonly errPairs: Float64Array;
  private readonly ws = new SVDWorkspace();
  private readonly wsLock = new SVDWorkspace();
  private readonly gains: Float64Array;
  private readonly coeff: Float64Array;
  private readonly colNorms: Float64Array;
  private readonly locked: Uint8Array;
  private readonly lockedStep: Float64Array;
  /** The limit each held joint is held at (limits.ts). */
  private readonly lockAt: Float64Array;
  private readonly gainsScratch: Float64Array;
  /** λ before the trust region: fixed, or Chiaverini's variable damping. */
  private lambdaBase = 0;
  /** The trust region ‖dΘ‖ ≤ cap of the current attempt. */
  private cap = 0.5;
  private readonly trial: Float64Array;
  private framesNext: Float64Array;
  private framesValid = false;
  private noDescent = false;
  /** Set by solve() without a trace (and by leanSteps). */
  private lean = false;
  /** Whether the record's σ, U, V and κ are of the record's J (else a later SVD is due). */
  private sigmaFresh = false;
  /** Set by evaluate(): step() stops before the termination tests. */
  private dryRun = false;
  /** ‖dΘ‖ of the previous step (0 when none was taken), for the warm-start choice. */
  private lastStep = Infinity;
  /** errorAt's goal error, 6 rows (goalErrorInto), at the trial frames of step rejection. */
  private readonly trialError: Float64Array;
  /** Scratch of dampedNormalSolve: J'J'ᵀ + λ²I and its Cholesky factor (p×p), and y. */
  private readonly normalM: Float64Array;
  private readonly normalY: Float64Array;
  /** dampedNormalSolveInto's damping: λ² (then the λ² used) and its floor. */
  private readonly normalUsed = new Float64Array(2);
  /** errorScaledDampingInto's λ, ‖dX‖ and maxStep. */
  private readonly damping = new Float64Array(3);
  /** dlsGainsInto's λ and rcond. */
  private readonly gainParams = new Float64Array(2);
  /** Doubles handed back by per-step helpers (see errorAt). */
  private readonly scalars: Float64Array;
  /** Scratch of the norms: the residual J dΘ − dX (m), the DLS components t_i (k), a 3-vector. */
  private readonly resid: Float64Array;
  private readonly tScratch: Float64Array;
  private readonly vec3: Float64Array;
  private readonly quatE: Float64Array;
  private readonly quatG: Float64Array;
  /** The null-space task: z, its projection (I − J⁺J) z, and the step asked for with it. */
  private readonly nsZ: Float64Array;
  private readonly nsStep: Float64Array;
  private readonly nsScratch: Float64Array;
  /** method 'ccd': the sweep's Θ, its workspace, and its target E + dX (world). */
  private readonly ccdTheta: Float64Array;
  private readonly ccdWork: Float64Array;
  private readonly ccdTarget: Float64Array;
  /** The task-priority solve: a level's residual, its dΘ, the basis Q (n × n), its gains. */
  private readonly rl: Float64Array;
  private readonly dl: Float64Array;
  private readonly Q: Float64Array;
  private readonly gainsL: Float64Array;
  /** One SVD workspace per level (made by setGoals), so the record's σ stay the stacked J's. */
  private wsLevels: SVDWorkspace[] = [];
  /** With priorities: each level's best error in this attempt (progress on any level counts). */
  private readonly bestLevel: Float64Array;
  private readonly levelError: Float64Array;
  private readonly bestAttemptLevels: Float64Array;
  /** With priorities: the lower levels' step cap now (halved after a step that made things worse). */
  private stepCap = Infinity;
  private lastTotal = Infinity;
  /** goalOutOfReach's scratch (task.ts), the slack in [4]. */
  private readonly reachScratch = new Float64Array(5);
  /** Whether a serial chain's goals' reach test is due (refreshReach, dueReach). */
  private reachDue = true;
  /** ρ of nullSpace 'limits' (nullSpace.ts jointLimitStepScale): z = −k ρ ∇H. */
  private readonly limitStepScale: number;
  /** nullSpace 'manipulability': which joints move which (jointAncestry), (J⁺)ᵀ, and ∂J₆ column scratch. */
  private readonly ancestry: Uint8Array;
  private readonly nsY: Float64Array;
  private readonly nsD6 = new Float64Array(6);
  private iteration = 0;
  private status: MultiStatus = 'running';
  private stallCause: StallCause | null = null;
  private limitJoint = -1;
  private stopTest: StopTest | null = null;
  private bestError = Infinity;
  private bestIteration = 0;
  /** The largest κ met since the error last improved (a stall near a singularity shows it). */
  private windowMaxKappa = 0;
  /** Restarts: made so far for this goal, the generator's state, and the best attempt's end. */
  private restartsDone = 0;
  private totalIterations = 0;
  private readonly rng = new Uint32Array(1);
  private readonly bestTheta: Float64Array;
  private bestAttemptError = Infinity;
  private bestAttemptCause: StallCause | null = null;
  private bestAttemptJoint = -1;
  /** How the best attempt ended: stalled (its stop test) or at its cap (several goals restart after either). */
  private bestAttemptStatus: IKStatus = 'stalled';
  private bestAttemptTest: StopTest = 'no-progress';
  /** Whether the solve ended at the best attempt's pose instead of its last attempt's. */
  private returnedToBest = false;
  /** The joint causeOfStall found at its limit, or −1. */
  private causeJoint = -1;

  constructor(chain: Chain, theta0?: ArrayLike<number>, options?: IKOptions) {
    this.chain = chain;
    const n = chain.n,
      M = chain.effectors.count,
      mMax = 6 * M,
      kMax = Math.min(mMax, n);
    this.given = { ...options };
    this.options = resolveOptions(chain, options);
    // all Float64 scratch in one arena (see arenaViews)
    [
      this.theta,
      this.frames,
      this.framesNext,
      this.trial,
      this.J6,
      this.Jt,
      this.Jl,
      this.dXl,
      this.colNorms,
      this.lockedStep,
      this.lockAt,
      this.goalPos,
      this.goalQuat,
      this.goalWeight,
      this.selPosition,
      this.selPose,
      this.dX6,
      this.errPairs,
      this.gains,
      this.coeff,
      this.gainsScratch,
      this.trialError,
      this.normalM,
      this.normalY,
      this.scalars,
      this.quatE,
      this.quatG,
      this.bestTheta,
      this.resid,
      this.tScratch,
      this.vec3,
      this.nsZ,
      this.nsStep,
      this.nsScratch,
      this.ccdTheta,
      this.ccdWork,
      this.ccdTarget,
    ] = arenaViews([
      n,
      16 * chain.frameCount,
      16 * chain.frameCount,
      n,
      mMax * n,
      mMax * n,
      mMax * n,
      mMax,
      n,
      n,
      n,
      3 * M,
      4 * M,
      M,
      36,
      36,
      mMax,
      2 * M,
      kMax,
      kMax,
      kMax,
      6,
      kMax * kMax,
      kMax,
      10,
      4,
      4,
      n,
      mMax,
      kMax,
      3,
      n,
      n,
      n,
      n,
      ccdWorkspaceSize(n),
      3,
    ]);
    [this.rl, this.dl, this.Q, this.gainsL] = arenaViews([mMax, n, n * n, kMax]);
    this.bestLevel = new Float64Array(8);
    this.levelError = new Float64Array(8);
    this.bestAttemptLevels = new Float64Array(8);
    taskSelection(chain, false, this.selPosition);
    taskSelection(chain, true, this.selPose);
    this.goalEffector = new Int32Array(M);
    this.goalRows = new Int32Array(M);
    this.goalOriented = new Uint8Array(M);
    this.goalLevel = new Int32Array(M);
    this.selection = new Int32Array(1);
    this.goalQuat[3] = 1;
    this.goalWeight[0] = 1;
    this.limitStepScale = jointLimitStepScale(chain);
    this.ancestry = jointAncestry(chain);
    this.nsY = new Float64Array(mMax * n);
    this.locked = new Uint8Array(n);
    this.record = this.makeRecord(taskRows(chain), 1);
    if (theta0 !== undefined) this.setTheta(theta0);
  }

  /** Set Θ (checked: length n, finite). Resets the iteration count. */
  setTheta(theta: ArrayLike<number>): this {
    this.chain.checkTheta(theta);
    this.theta.set(theta);
    // the frames of the new Θ now, not in step(): a branch of step() taken once per new Θ would
    // be compiled without type feedback, and the deoptimization it then causes can leave step()
    // unoptimized (and allocating) for good
    computeFrames(this.chain, this.theta, this.frames);
    this.framesValid = true;
    this.lastStep = Infinity;
    this.restart();
    return this;
  }

  /**
   * Set the goal of the chain's end effector (checked: finite position, non-zero finite
   * quaternion). Resets the iteration count. (A tree's: effector 0's; setGoals names them.)
   */
  setGoal(goal: IKGoal): this {
    if (goal == null || typeof goal !== 'object')
      throw new RangeError('goal must be an object { position, orientation? }');
    const p = checkVector(goal.position, 3, 'goal.position');
    checkGoalPosition(this.chain, p, 'goal.position');
    let q: ArrayLike<number> | null = null;
    if (goal.orientation !== undefined && goal.orientation !== null) {
      q = checkVector(goal.orientation, 4, 'goal.orientation');
      // ‖q‖, scaled, into scalars (Math.hypot of four boxed the result: an allocation per setGoal)
      norm2Into(this.scalars, SC_TMP, q, 0, 4);
      if (!(this.scalars[SC_TMP] > 1e-12))
        throw new RangeError('goal.orientation must be a non-zero quaternion [x, y, z, w]');
    }
    if (this.form !== 'one') this.setForm('one');
    if (this.options.method === 'ccd') this.checkMethod(this.options, 1, 1);
    this.goalPos[0] = p[0];
    this.goalPos[1] = p[1];
    this.goalPos[2] = p[2];
    const hadOrientation = this.hasOrientation;
    this.hasOrientation = q !== null;
    if (q) {
      const len = this.scalars[SC_TMP];
      for (let i = 0; i < 4; i++) this.goalQuat[i] = q[i] / len;
    }
    const m = taskRows(this.chain, this.hasOrientation);
    if (!this.hasGoal || this.K !== 1 || m !== this.m || hadOrientation !== this.hasOrientation)
      this.configureOneGoal(m);
    this.hasGoal = true;
    this.refreshReach(0);
    this.restart();
    return this;
  }

  /** One goal, on the chain's end (effector 0), with `m` task rows: setGoal's and mirror's task. */
  private configureOneGoal(m: number): void {
    this.K = 1;
    this.goalEffector[0] = 0;
    if (this.selection.length !== 1) this.selection = new Int32Array(1);
    this.selection[0] = 0;
    this.goalRows[0] = m;
    this.goalOriented[0] = this.hasOrientation ? 1 : 0;
    this.goalWeight[0] = 1;
    this.goalLevel[0] = 0;
    this.configureTask();
  }

  /**
   * Set several goals, one per named effector (goals.ts: checked, a RangeError naming the field),
   * and restart the solve. Allocates the record's per-goal arrays (set-up, not the hot path).
   * Refused goals (or a method they cannot take) change nothing.
   */
  setGoals(goals: readonly MultiGoal[]): this {
    const set = parseGoals(this.chain, goals);
    const levels = Int32Array.from(new Set(set.priority)).sort();
    this.checkMethod(resolveOptions(this.chain, this.given, 'several'), levels.length, set.K);
    if (this.form !== 'several') this.setForm('several');
    this.applyGoalSet(set, levels);
    return this;
  }

  private applyGoalSet(set: GoalSet, levels: Int32Array): void {
    const chain = this.chain,
      n = chain.n,
      K = set.K;
    this.K = K;
    this.goalEffector.set(set.effector);
    this.goalRows.set(set.rows);
    this.goalOriented.set(set.oriented);
    this.goalWeight.set(set.weight);
    this.goalPos.set(set.position);
    this.goalQuat.set(set.quat);
    this.levels = levels;
    for (let g = 0; g < K; g++) this.goalLevel[g] = levels.indexOf(set.priority[g]);
    while (this.wsLevels.length < levels.length) this.wsLevels.push(new SVDWorkspace());
    this.selection = set.effector.slice();
    this.hasOrientation = set.oriented.some((o) => o === 1);
    this.blocks = chain.isTree ? goalBlocks(chain, set) : null;
    this.reachBounds = chain.isTree ? goalReachBounds(chain, set.effector) : null;
    this.configureTask();
    // size the SVD workspaces now (the stacked J's and every level's), the preconditioner's
    // buffers too: they are otherwise made the first time a J is ill-conditioned enough, an
    // allocation in some later step
    this.ws.reserve(this.m, n).reservePrecondition();
    this.wsLock.reserve(this.m, n).reservePrecondition();
    if (levels.length > 1) {
      levels.forEach((level, li) => {
        let ml = 0;
        for (let g = 0; g < K; g++) if (set.priority[g] === level) ml += set.rows[g];
        this.wsLevels[li].reserve(ml, n).reservePrecondition();
      });
    }
    this.hasGoal = true;
    // each goal's reach test: a tree's bounds here, a serial chain's (task.ts) now too, so that
    // the record tells it before a step (set-up)
    this.reachDue = false;
    for (let g = 0; g < K; g++) this.refreshReach(g);
    if (this.reachDue) this.dueReach();
    this.restart();
  }

  /** The goal form's defaults over the options given (options.ts GoalForm). */
  private setForm(form: GoalForm): void {
    this.form = form;
    this.options = resolveOptions(this.chain, this.given, form);
    if (form === 'one') {
      this.levels = Int32Array.of(1);
      this.blocks = null;
      this.reachBounds = null;
      this.hasGoal = false;
    }
    this.rng[0] = form === 'one' ? RESTART_SEED : MULTI_RESTART_SEED;
  }

  /**
   * CCD turns a serial chain's end toward one goal; priorities solve by DLS or the pseudoinverse.
   * Throws a RangeError naming options.method.
   */
  private checkMethod(o: ResolvedIKOptions, levels: number, K: number): void {
    if (o.method === 'ccd' && (K > 1 || this.chain.isTree || this.chain.coupled))
      throw new RangeError(
        `options.method 'ccd' turns a serial chain's end toward one goal, one joint at a time; ${K > 1 ? `with ${K} goals` : this.chain.isTree ? 'on a tree' : 'with mimic joints'} use 'dls', 'pinv', 'sdls' or 'transpose'`,
      );
    if (levels > 1 && o.method !== 'dls' && o.method !== 'pinv')
      throw new RangeError(
        `goals at ${levels} priority levels are solved level by level by 'dls' or 'pinv' (options.method is '${o.method}')`,
      );
  }

  /**
   * Move goal g's target position to (x, y, z) (a drag), keeping the goal set; restarts the
   * solve. Allocation-free. Throws a RangeError naming goals[g].position when not finite.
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
    this.refreshReach(g);
    this.restart();
    return this;
  }

  /**
   * record.reach[g], and beyondReach[g] from it: a tree's goal by ‖G_g − A_g‖ > R_g
   * (goalReachBounds, with REACH_SLACK and the tolerance; in squares, and inline: Math.hypot, or
   * a helper method, allocated here, 24 bytes a drag step, the allocation test); a serial
   * chain's goal by task.ts's test (beyond its greatest reach, inside its least, or off a planar
   * chain's plane). Allocation-free.
   */
  private refreshReach(g: number): void {
    const b = this.reachBounds;
    if (b === null) {
      // a serial chain's test, when step() next evaluates (called from here, outOfReach and its
      // doubles were boxed: 18 bytes a setGoal, the allocation test)
      this.reachDue = true;
      return;
    }
    const x = this.goalPos[3 * g],
      y = this.goalPos[3 * g + 1],
      z = this.goalPos[3 * g + 2],
      a = b.anchors,
      dx = x - a[3 * g],
      dy = y - a[3 * g + 1],
      dz = z - a[3 * g + 2],
      r = b.reach[g] * (1 + REACH_SLACK) + this.options.tolerance;
    const kind: OutOfReach = dx * dx + dy * dy + dz * dz > r * r ? 'beyond-reach' : 'no';
    this.record.reach[g] = kind;
    this.record.beyondReach[g] = kind !== 'no';
  }

  /** The serial chain's reach test of every goal (task.ts outOfReach), once it is due. */
  private dueReach(): void {
    const rec = this.record,
      sl = this.reachScratch;
    sl[4] = this.options.tolerance;
    for (let g = 0; g < this.K; g++) {
      const kind = goalOutOfReach(this.chain, this.goalPos, 3 * g, sl);
      rec.reach[g] = kind;
      rec.beyondReach[g] = kind !== 'no';
    }
    this.reachDue = false;
  }

  /** Change options (checked). Resets the iteration count. */
  setOptions(options: IKOptions): this {
    const given = { ...this.given, ...options },
      resolved = resolveOptions(this.chain, given, this.form);
    if (this.hasGoal || resolved.method === 'ccd')
      this.checkMethod(resolved, this.levels.length, Math.max(1, this.K));
    this.given = given;
    this.options = resolved;
    for (let g = 0; g < this.K; g++) this.refreshReach(g);
    this.restart();
    return this;
  }

  /**
   * Take over another solver's Θ, goal, options and the history its termination tests read
   * (iteration count, best error, restarts), so that this solver's next step() is the step the
   * other's next step() would take (to roundoff: this one starts its SVD cold). Both must be
   * of the same chain. For previews: step a mirror, and the original is left alone. One goal
   * or several (the goal set is copied; set-up allocates only when its structure changes).
   */
  mirror(src: IKSolver): this {
    if (src.chain !== this.chain)
      throw new RangeError('IKSolver.mirror: the solvers must share one chain');
    if (this.form !== src.form) this.setForm(src.form);
    this.given = src.given;
    this.options = src.options;
    this.theta.set(src.theta);
    this.framesValid = false;
    this.lastStep = Infinity;
    if (src.form === 'several') {
      if (src.hasGoal) this.mirrorGoalSet(src);
    } else if (src.hasGoal) {
      this.goalPos.set(src.goalPos);
      this.goalQuat.set(src.goalQuat);
      const had = this.hasOrientation;
      this.hasOrientation = src.hasOrientation;
      if (
        !this.hasGoal ||
        this.K !== 1 ||
        this.m !== src.m ||
        had !== src.hasOrientation ||
        this.goalEffector[0] !== 0 ||
        this.goalWeight[0] !== 1
      )
        this.configureOneGoal(src.m);
      this.hasGoal = true;
      this.reachDue = true;
    }
    this.noDescent = src.noDescent;
    this.iteration = src.iteration;
    this.status = src.status;
    this.stallCause = src.stallCause;
    this.limitJoint = src.limitJoint;
    this.stopTest = src.stopTest;
    this.bestAttemptJoint = src.bestAttemptJoint;
    this.bestError = src.bestError;
    this.bestIteration = src.bestIteration;
    this.windowMaxKappa = src.windowMaxKappa;
    this.restartsDone = src.restartsDone;
    this.totalIterations = src.totalIterations;
    this.rng[0] = src.rng[0];
    this.bestTheta.set(src.bestTheta);
    this.bestAttemptError = src.bestAttemptError;
    this.bestAttemptStatus = src.bestAttemptStatus;
    this.bestAttemptTest = src.bestAttemptTest;
    this.returnedToBest = src.returnedToBest;
    this.bestAttemptCause = src.bestAttemptCause;
    this.bestLevel.set(src.bestLevel);
    this.bestAttemptLevels.set(src.bestAttemptLevels);
    this.stepCap = src.stepCap;
    this.lastTotal = src.lastTotal;
    return this;
  }

  /** mirror()'s copy of several goals: the set's structure when it differs, then the targets and their reach. */
  private mirrorGoalSet(src: IKSolver): void {
    const K = src.K;
    let same = this.hasGoal && this.K === K && this.levels === src.levels;
    for (let g = 0; same && g < K; g++)
      same =
        this.goalEffector[g] === src.goalEffector[g] &&
        this.goalRows[g] === src.goalRows[g] &&
        this.goalOriented[g] === src.goalOriented[g] &&
        this.goalWeight[g] === src.goalWeight[g] &&
        this.goalLevel[g] === src.goalLevel[g];
    if (!same) {
      this.K = K;
      this.goalEffector.set(src.goalEffector);
      this.goalRows.set(src.goalRows);
      this.goalOriented.set(src.goalOriented);
      this.goalWeight.set(src.goalWeight);
      this.goalLevel.set(src.goalLevel);
      // the level list, block structure and reach bounds are never written after setGoals: shared
      this.levels = src.levels;
      while (this.wsLevels.length < this.levels.length) this.wsLevels.push(new SVDWorkspace());
      this.selection = src.selection.slice();
      this.blocks = src.blocks;
      this.reachBounds = src.reachBounds;
      this.hasOrientation = src.hasOrientation;
      this.configureTask();
    }
    this.goalPos.set(src.goalPos);
    this.goalQuat.set(src.goalQuat);
    for (let g = 0; g < K; g++) {
      this.record.reach[g] = src.record.reach[g];
      this.record.beyondReach[g] = src.record.beyondReach[g];
    }
    this.reachDue = src.reachDue;
    this.hasGoal = true;
  }

  get goal(): { position: Vec3; orientation?: Quat } {
    const g: { position: Vec3; orientation?: Quat } = {
      position: [this.goalPos[0], this.goalPos[1], this.goalPos[2]],
    };
    if (this.goalOriented[0] === 1)
      g.orientation = [this.goalQuat[0], this.goalQuat[1], this.goalQuat[2], this.goalQuat[3]];
    return g;
  }

  get currentStatus(): MultiStatus {
    return this.status;
  }

  /** Iterations of the current attempt. */
  get iterations(): number {
    return this.iteration;
  }

  /** Updates of Θ for the current goal, over every attempt. */
  get totalUpdates(): number {
    return this.totalIterations;
  }

  /** The number of goals set. */
  get goalCount(): number {
    return this.K;
  }

  /** The effector names of the goals, in the order of the rows. */
  goalEffectors(): string[] {
    return Array.from(this.goalEffector.subarray(0, this.K), (e) => this.chain.effectors.names[e]);
  }

  /** The frames T_1 … T_n, E_1 … E_m of the pose last evaluated (by step() or evaluate()): a view of the workspace. */
  get poseFrames(): Float64Array {
    return this.frames;
  }

  /** The stacked, weighted J of the last step or evaluate() (m × n row-major): the record's J. */
  get stackedJacobian(): Float64Array {
    return this.record.J;
  }

  /**
   * The stacked, weighted dX of the last step (clamped to maxStep; length m); after evaluate(),
   * the pose's, unclamped. A view of the workspace.
   */
  get stackedError(): Float64Array {
    return this.record.dX;
  }

  /** A new goal, Θ or options: a new solve, with its restarts and their generator reset. */
  private restart(): void {
    this.beginAttempt();
    this.status = 'running';
    this.stallCause = null;
    this.limitJoint = -1;
    this.stopTest = null;
    this.restartsDone = 0;
    this.totalIterations = 0;
    this.rng[0] = this.form === 'one' ? RESTART_SEED : MULTI_RESTART_SEED;
    this.bestAttemptError = Infinity;
    this.bestAttemptCause = null;
    this.bestAttemptLevels.fill(Infinity);
    this.returnedToBest = false;
    this.record.status = 'running';
  }

  /** The bookkeeping of one attempt (a solve from one start pose). */
  private beginAttempt(): void {
    this.noDescent = false;
    this.iteration = 0;
    this.bestError = Infinity;
    this.bestIteration = 0;
    this.windowMaxKappa = 0;
    this.bestLevel.fill(Infinity);
    this.stepCap = this.options.priorityJointStep;
    this.lastTotal = Infinity;
  }

  private configureTask(): void {
    let m = 0;
    for (let g = 0; g < this.K; g++) m += this.goalRows[g];
    this.m = m;
    // a new record only for a new m or goal count (the constructor's is for one position goal)
    if (this.record.m !== m || this.record.positionErrors.length !== this.K)
      this.record = this.makeRecord(m, this.K);
    const single = this.K === 1 && !this.chain.planar;
    this.record.J = single
      ? this.J6.subarray(0, m * this.chain.n)
      : this.Jt.subarray(0, m * this.chain.n);
    this.sigmaFresh = false;
  }

  private makeRecord(m: number, K: number): IterationRecord {
    const n = this.chain.n,
      k = Math.min(m, n);
    const [position, dX, dTheta, sigma, U, V, filterFactors, positionErrors, orientationErrors] =
      arenaViews([3, m, n, k, m * k, n * k, k, K, K]);
    // one spatial goal's task rows are the first m rows of the geometric Jacobian: a view, no copy
    const J =
      K === 1 && !this.chain.planar ? this.J6.subarray(0, m * n) : this.Jt.subarray(0, m * n);
    return {
      iteration: 0,
      status: 'running',
      stallCause: null,
      limitJoint: -1,
      stopTest: null,
      restarts: 0,
      restarted: false,
      totalIterations: 0,
      theta: this.theta,
      position,
      positionError: 0,
      orientationError: 0,
      positionErrors,
      orientationErrors,
      goalStatus: new Array<GoalStatus>(K).fill('not reached'),
      totalError: Infinity,
      reach: new Array<OutOfReach>(K).fill('no'),
      beyondReach: new Array<boolean>(K).fill(false),
      m,
      dX,
      clamped: false,
      dTheta,
      dThetaNorm: 0,
      dThetaRequestedNorm: 0,
      trackingError: 0,
      nullSpaceStep: 0,
      J,
      sigma,
      U,
      V,
      kappa: Infinity,
      manipulability: 0,
      lambda: 0,
      filterFactors,
      nearSingular: false,
      lockedJoints: 0,
      svdSweeps: 0,
      rejectedSteps: 0,
    };
  }

  /** The record's step fields for an iteration that takes no step. */
  private noStep(rec: IterationRecord): IterationRecord {
    this.lastStep = 0;
    fillWith(rec.dX, 0);
    fillWith(rec.dTheta, 0);
    rec.dThetaNorm = 0;
    rec.dThetaRequestedNorm = 0;
    rec.trackingError = 0;
    rec.clamped = false;
    rec.nullSpaceStep = 0;
    rec.lambda = 0;
    fillWith(rec.filterFactors, 0);
    return rec;
  }

  /**
   * One iteration: evaluate every E_g, the errors and J(Θ) at the current Θ; stop if converged
   * (or unreachable, stalled, out of iterations); otherwise apply one step Θ ← Θ + dΘ.
   * Errors, J and σ in the record are at the pose the iteration started from; `theta` is the
   * pose after it. Once the solve has ended, step() re-evaluates and returns the same status
   * until the goals, Θ or the options change.
   */
  step(): IterationRecord {
    if (!this.hasGoal) throw new Error('IKSolver.step: set a goal first (setGoal or setGoals)');
    const chain = this.chain,
      n = chain.n,
      m = this.m,
      K = this.K,
      o = this.options;
    const rec = this.record;
    // The frames at Θ: computed now, or kept from setTheta or the previous step's acceptance test.
    // (Written so that every property load runs on every step: a load on a branch that runs
    // only now and then is compiled without type feedback, and its deoptimization can leave
    // step() unoptimized, and allocating, for good.)
    if (!this.framesValid) computeFrames(chain, this.theta, this.frames);
    this.framesValid = true;
    const frames = this.frames;
    const sc = this.scalars;
    // Per goal: dX_{1..3} = G − E, ‖G − E‖ (scaled: linalg.norm2Into, no overflow however far G
    // is), and with an orientation, dX_{4..6} = rotation vector of q_G ⊗ q_E⁻¹ (world frame).
    const allReached = this.evaluateGoals(frames);
    if (this.reachDue) this.dueReach();
    const posErr = rec.positionError;
    // `total`: the error the termination tests and step rejection compare,
    // √(Σ_g ‖G_g − E_g‖² + (s·angle_g)²), which is ‖G − E‖ for one goal without an orientation
    const total = rec.totalError;
    rec.iteration = this.iteration;
    rec.lockedJoints = 0;
    rec.rejectedSteps = 0;
    rec.restarts = this.restartsDone;
    rec.totalIterations = this.totalIterations;
    rec.restarted = false;
    rec.stallCause = this.stallCause;
    rec.limitJoint = this.limitJoint;
    rec.stopTest = this.stopTest;

    // Inside solve() without a trace, a converged pose needs no Jacobian: stop here.
    const lean = (this.lean || this.leanSteps) && !this.dryRun;
    if (lean && this.status === 'running' && allReached) {
      this.status = rec.status = 'converged';
      this.stopTest = rec.stopTest = 'tolerance';
      this.lastStep = 0;
      rec.dThetaNorm = 0;
      rec.dThetaRequestedNorm = 0;
      rec.trackingError = 0;
      rec.clamped = false;
      rec.nullSpaceStep = 0;
      return rec;
    }

    // J(Θ): the 6×n geometric Jacobian of each goal's effector, weighted, then the task rows
    // S·J (task.ts), stacked goal by goal into the record's J.
    const J6 = this.stackedTaskJacobian(frames);
    const J = rec.J;
    // The normal equations (options.normalEquations) when lean and nothing needs the SVD; the
    // task-priority solve takes SVDs of its own levels.
    const monotone = o.monotone && o.method === 'dls';
    const levels = this.levels.length > 1;
    const normal =
      lean &&
      !levels &&
      o.normalEquations &&
      o.method === 'dls' &&
      o.nullSpace === 'off' &&
      !o.variableDamping &&
      !monotone;
    let ws = this.ws;
    if (!(lean && (normal || (levels && !o.variableDamping)))) ws = this.svdOfRecord(J, m);
    else this.sigmaFresh = false;
    const k = ws.k;

    if (this.dryRun) {
      // evaluate(): the record of the current pose, no step and no change of state
      rec.status = this.status;
      rec.stallCause = this.status === 'stalled' ? this.stallCause : null;
      rec.limitJoint = this.status === 'stalled' ? this.limitJoint : -1;
      rec.stopTest = this.status === 'running' ? null : this.stopTest;
      fillWith(rec.dTheta, 0);
      rec.dThetaNorm = 0;
      rec.dThetaRequestedNorm = 0;
      rec.trackingError = 0;
      rec.clamped = false;
      rec.lambda = 0;
      rec.nullSpaceStep = 0;
      // dX: the pose's, unclamped (weighted task rows)
      this.formTaskError(rec.dX);
      return rec;
    }

    // Termination tests, in the lecture's order.
    let status: MultiStatus = this.status;
    if (status === 'running') {
      if (allReached) {
        status = 'converged';
        this.stopTest = 'tolerance';
      } else {
        // progress: the error fell by a factor (1 − stallRelative), or by STALL_STEP_FRACTION ·
        // maxStep; with priorities, any level's error did (so a primary still converging is not
        // called stalled while an unreachable secondary stays where it is)
        const best = this.bestError,
          fall = STALL_STEP_FRACTION * o.maxStep,
          rounding = STALL_ROUNDING_ULPS * EPS * best;
        let better = false;
        if (
          total < best * (1 - o.stallRelative) ||
          total <= best - (fall > rounding ? fall : rounding)
        ) {
          this.bestError = total;
          better = true;
        }
        if (levels && this.levelsProgressed()) better = true;
        if (better) {
          this.bestIteration = this.iteration;
          this.windowMaxKappa = 0;
        }
        if (this.sigmaFresh && rec.kappa > this.windowMaxKappa) this.windowMaxKappa = rec.kappa;
        const noProgress = this.noDescent || this.iteration - this.bestIteration >= o.stallWindow;
        const capped =
          this.iteration >= o.maxIterations || this.totalIterations >= o.maxTotalIterations;
        // The arm has stopped approaching G: no progress, the cap, or (the lecture's test, one
        // goal) it is fully extended toward G. Unreachable if a goal is provably out of reach
        // and none that is not is missed (that one is worth another start), else stalled.
        const extended =
          K === 1 &&
          !chain.isTree &&
          !noProgress &&
          !capped &&
          this.iteration >= UNREACHABLE_MIN_ITERATIONS &&
          this.extendedTowardGoal(J6, frames);
        const test: StopTest = this.noDescent
          ? 'no-descent'
          : noProgress
            ? 'no-progress'
            : capped
              ? 'iteration-cap'
              : 'extended';
        if (noProgress || capped || extended) {
          const missed = this.missedReachable(),
            // the restarts safeguard starts again after an attempt that stalled short of a goal
            // not out of reach (several goals: or that reached its cap; one goal's cap, 100 by
            // default, ends the solve as the lecture's)
            restartable =
              noProgress ||
              (capped && this.form === 'several' && this.iteration >= o.maxIterations);
          const cause: StallCause | null = noProgress ? this.causeOfStall(J6, frames) : null;
          if (
            restartable &&
            missed &&
            this.restartsDone < o.restarts &&
            this.totalIterations < o.maxTotalIterations
          ) {
            // a new attempt from a pseudo-random pose within the limits
            this.keepBestAttempt(cause, test);
            this.restartsDone++;
            randomPoseFromState(this.theta, this.rng, chain.lower, chain.upper);
            this.framesValid = false;
            this.beginAttempt();
            this.lastStep = Infinity;
            rec.restarts = this.restartsDone;
            rec.restarted = true;
            rec.status = 'running';
            return this.noStep(rec);
          }
          if (this.anyBeyondReach() && (!missed || noProgress || capped)) {
            // a goal out of reach, and the chain has stopped approaching (one goal), or the
            // restarts for the goals not out of reach are spent (several); the best attempt's pose
            status = 'unreachable';
            this.stopTest = test;
            if (this.restartsDone > 0) this.returnToBestAttempt();
          } else if (noProgress || capped) {
            status = noProgress ? 'stalled' : 'max-iterations';
            this.stallCause = cause;
            this.limitJoint = noProgress ? this.causeJoint : -1;
            this.stopTest = test;
            // back to the best attempt if it beat this one, with the end it had
            if (this.restartsDone > 0 && this.returnToBestAttempt()) {
              status = this.bestAttemptStatus;
              this.stallCause = this.bestAttemptCause;
              this.limitJoint = this.bestAttemptJoint;
              this.stopTest = this.bestAttemptTest;
            }
            // solve()'s budget is spent (within this attempt, or before a restart that was due):
            // the budget ended the solve
            if (
              missed &&
              (this.totalIterations >= o.maxTotalIterations ||
                (restartable && this.restartsDone < o.restarts))
            ) {
              status = 'max-iterations';
              this.stopTest = 'iteration-cap';
            }
          }
        }
      }
    }
    rec.status = status;
    rec.stallCause = status === 'stalled' ? this.stallCause : null;
    rec.limitJoint = status === 'stalled' ? this.limitJoint : -1;
    rec.stopTest = status === 'running' ? null : this.stopTest;
    this.status = status;
    if (status !== 'running') return this.noStep(rec);

    // dX in task space (W dX: per goal × w_g, the rotation part × w_g·w_o), each goal's part
    // clamped to maxStep along its own direction.
    const dX = rec.dX;
    this.formTaskError(dX);
    // ‖dX‖ (one spatial goal's position task has dX = G − E: ‖G − E‖ is already formed)
    if (K > 1 || chain.planar || this.hasOrientation) norm2Into(sc, SC_TMP, dX, 0, m);
    else sc[SC_TMP] = posErr;
    const dxn = sc[SC_TMP];
    if (K === 1) {
      rec.clamped = dxn > o.maxStep;
      if (rec.clamped) {
        const f = o.maxStep / dxn;
        for (let r = 0; r < m; r++) dX[r] *= f;
      }
    } else {
      rec.clamped = false;
      for (let g = 0, row = 0; g < K; g++) {
        const r = this.goalRows[g];
        norm2Into(sc, SC_TMP, dX, row, r);
        if (sc[SC_TMP] > o.maxStep) {
          const f = o.maxStep / sc[SC_TMP];
          for (let c = row; c < row + r; c++) dX[c] *= f;
          rec.clamped = true;
        }
        row += r;
      }
    }

    // λ for DLS: fixed, or (variable damping) from σ_min:
    //   λ² = (1 − (σ_min/σ₀)²) λ_max²  if σ_min < σ₀, else 0
    let lambda = 0;
    if (o.method === 'dls')
      lambda = o.variableDamping
        ? variableDamping(ws.S[k - 1], o.lambda, o.singularRegion)
        : o.lambda * 1;
    // Error-scaled damping: λ² ← λ² · min(1, ‖dX‖/maxStep).
    if (o.method === 'dls' && o.errorScaledDamping) {
      const d = this.damping;
      d[0] = lambda;
      d[1] = dxn;
      d[2] = o.maxStep;
      lambda = errorScaledDampingInto(d)[0];
    }
    if (levels && o.method === 'pinv') lambda = 0;
    this.lambdaBase = lambda;
    this.cap = o.maxJointStep;

    // Solve; with `monotone` (DLS), retry with a 4× smaller trust region while the error rises.
    const dTheta = rec.dTheta,
      trial = this.trial,
      next = this.framesNext;
    sc[SC_NULL] = 0; // (applyNullSpace writes it when nullSpace is on)
    let checked = false; // whether `next` holds the frames at the trial Θ
    if (levels) {
      // the lower levels' cap: halved after a step that raised the total error, else grown back
      // by half up to priorityJointStep (an unreachable secondary otherwise circles its best
      // pose at the cap: measured on ytree, the primary then drifts by 10⁻³ m a step)
      this.stepCap =
        total > this.lastTotal
          ? Math.max(this.stepCap * 0.5, 1e-6 * o.priorityJointStep)
          : Math.min(o.priorityJointStep, this.stepCap * 1.5);
      this.lastTotal = total;
      sc[SC_LAMBDA] = lambda;
      rec.lockedJoints = this.prioritySolve(J, dX, dTheta);
      rec.lambda = lambda;
      fillWith(rec.filterFactors, 0);
      norm2Into(sc, SC_TMP, dTheta, 0, n);
      rec.dThetaRequestedNorm = sc[SC_TMP];
      rec.nullSpaceStep = 0;
      this.trialPose(dTheta, rec.lockedJoints);
    } else if (normal && this.normalSolve(J, dX, dTheta, rec)) {
      fillWith(rec.filterFactors, 0);
      rec.nullSpaceStep = 0;
      this.trialPose(dTheta, rec.lockedJoints);
    } else {
      if (normal) ws = this.svdOfRecord(J, m);
      for (let attempt = 0; ; attempt++) {
        this.solveTask(ws, J, dX, dTheta, rec.filterFactors);
        if (attempt === 0) {
          rec.dThetaRequestedNorm = this.scalars[SC_REQUESTED];
          rec.nullSpaceStep = this.scalars[SC_NULL];
        }
        // (a CCD sweep keeps every joint within its limits itself: no column to lock, no re-solve)
        if (chain.hasLimits && o.method !== 'ccd') this.limitLoop(J, dX, dTheta, rec);
        this.trialPose(dTheta, rec.lockedJoints);
        if (!monotone) break;
        computeFrames(chain, trial, next);
        checked = true;
        this.errorAt(next);
        if (this.scalars[SC_ERROR] < total) break;
        if (attempt >= MAX_REJECTED_STEPS) {
          // No descent even with a tiny trust region: a stationary point. Stay, and let the
          // next evaluation decide between `unreachable` and `stalled`.
          for (let j = 0; j < n; j++) {
            trial[j] = this.theta[j];
            dTheta[j] = 0;
          }
          computeFrames(chain, trial, next);
          this.noDescent = true;
          break;
        }
        rec.rejectedSteps++;
        norm2Into(sc, SC_TMP, dTheta, 0, n);
        this.cap = sc[SC_TMP] / 4;
      }
    }

    // Θ ← Θ + dΘ (clamped into the limits); tracking error ‖J dΘ − dX‖ with the full J.
    for (let j = 0; j < n; j++) this.theta[j] = trial[j];
    if (checked) {
      // keep the frames at the new Θ for the next step
      this.framesNext = this.frames;
      this.frames = next;
    } else this.framesValid = false;
    norm2Into(sc, SC_TMP, dTheta, 0, n);
    rec.dThetaNorm = sc[SC_TMP];
    this.lastStep = rec.dThetaNorm;
    const resid = this.resid;
    for (let r = 0; r < m; r++) {
      let s = -dX[r];
      for (let j = 0; j < n; j++) s += J[r * n + j] * dTheta[j];
      resid[r] = s;
    }
    norm2Into(sc, SC_TMP, resid, 0, m);
    rec.trackingError = sc[SC_TMP];
    this.iteration++;
    this.totalIterations++;
    return rec;
  }

  /**
   * trial = Θ + dΘ, clamped into the limits, the joints held at a limit by this step (`held` of
   * them, limits.ts) exactly on it (θ + (limit − θ) may round off it).
   */
  private trialPose(dTheta: Float64Array, held: number): void {
    const n = this.chain.n,
      trial = this.trial,
      th = this.theta;
    for (let j = 0; j < n; j++) trial[j] = th[j] + dTheta[j];
    if (held > 0) {
      const locked = this.locked,
        at = this.lockAt;
      for (let j = 0; j < n; j++) if (locked[j]) trial[j] = at[j];
    }
    this.chain.clampToLimits(trial);
  }

  /**
   * The errors of every goal at `frames` into the record (E of the first goal, ‖G_g − E_g‖, the
   * angles, 'reached', the total error), and each goal's 6-row error into dX6. Returns whether
   * every goal is reached. Allocation-free.
   */
  private evaluateGoals(frames: Float64Array): boolean {
    const chain = this.chain,
      K = this.K,
      o = this.options,
      rec = this.record,
      sc = this.scalars,
      d6 = this.dX6,
      pairs = this.errPairs,
      s = chain.scale;
    let all = true;
    const eo0 = 16 * (chain.jointCount + this.goalEffector[0]);
    rec.position[0] = frames[eo0 + 12];
    rec.position[1] = frames[eo0 + 13];
    rec.position[2] = frames[eo0 + 14];
    for (let g = 0; g < K; g++) {
      this.goalErrorInto(frames, g, d6, 6 * g);
      const pe = pairs[2 * g],
        oe = pairs[2 * g + 1],
        oriented = this.goalOriented[g] === 1;
      rec.positionErrors[g] = pe;
      rec.orientationErrors[g] = oe;
      pairs[2 * g + 1] = oe * s;
      const reached = pe < o.tolerance && (!oriented || oe < o.orientationTolerance);
      rec.goalStatus[g] = reached ? 'reached' : 'not reached';
      if (!reached) all = false;
    }
    if (K === 1) {
      rec.positionError = pairs[0];
      rec.orientationError = rec.orientationErrors[0];
      if (this.goalOriented[0] === 1) {
        norm2Into(sc, SC_TMP, pairs, 0, 2);
        rec.totalError = sc[SC_TMP];
      } else rec.totalError = pairs[0];
    } else {
      norm2Into(sc, SC_TMP, rec.positionErrors, 0, K);
      rec.positionError = sc[SC_TMP];
      norm2Into(sc, SC_TMP, rec.orientationErrors, 0, K);
      rec.orientationError = sc[SC_TMP];
      norm2Into(sc, SC_TMP, pairs, 0, 2 * K);
      rec.totalError = sc[SC_TMP];
    }
    return all;
  }

  /**
   * The goals' geometric Jacobians (6 rows each, kinematics.ts) into J6, weighted in place (the
   * position rows × w_g, the angular × w_g·w_o; w_o = options.orientationWeight with an
   * orientation goal, else 1, and × 1 is exact), and their task rows stacked into the record's J
   * (one spatial goal: J is a view of J6's first m rows). Returns J6. Allocation-free.
   */
  private stackedTaskJacobian(frames: Float64Array): Float64Array {
    const chain = this.chain,
      n = chain.n,
      K = this.K,
      ow = this.options.orientationWeight,
      J6 = stackedJacobianFromFrames(chain, frames, this.J6, 'pose', this.selection),
      J = this.record.J,
      planar = chain.planar !== null;
    for (let g = 0, row = 0; g < K; g++) {
      const w = this.goalWeight[g],
        oriented = this.goalOriented[g] === 1,
        wo = oriented ? w * ow : w,
        src = 6 * g * n;
      if (w !== 1) for (let i = src; i < src + 3 * n; i++) J6[i] *= w;
      if (wo !== 1) for (let i = src + 3 * n; i < src + 6 * n; i++) J6[i] *= wo;
      const r = this.goalRows[g],
        dst = row * n;
      if (planar) {
        // S·J₆ of the goal's effector (task.ts)
        const S = oriented ? this.selPose : this.selPosition;
        for (let c = 0; c < r; c++) {
          for (let j = 0; j < n; j++) {
            let s = 0;
            for (let q = 0; q < 6; q++) s += S[c * 6 + q] * J6[src + q * n + j];
            J[dst + c * n + j] = s;
          }
        }
      } else if (K > 1) for (let i = 0; i < r * n; i++) J[dst + i] = J6[src + i];
      row += r;
    }
    return J6;
  }

  /**
   * dX of the task: each goal's 6-row error × its weights (as J6's rows), its task rows (a
   * planar chain's S·dX₆), stacked, into `dX` (length m). Unclamped. Allocation-free.
   */
  private formTaskError(dX: Float64Array): void {
    const K = this.K,
      d6 = this.dX6,
      ow = this.options.orientationWeight,
      planar = this.chain.planar !== null;
    for (let g = 0, row = 0; g < K; g++) {
      const w = this.goalWeight[g],
        oriented = this.goalOriented[g] === 1,
        wo = oriented ? w * ow : w,
        d = 6 * g,
        r = this.goalRows[g];
      if (w !== 1) {
        d6[d] *= w;
        d6[d + 1] *= w;
        d6[d + 2] *= w;
      }
      d6[d + 3] *= wo;
      d6[d + 4] *= wo;
      d6[d + 5] *= wo;
      const S = oriented ? this.selPose : this.selPosition;
      for (let c = 0; c < r; c++) {
        let s = 0;
        if (planar) for (let q = 0; q < 6; q++) s += S[c * 6 + q] * d6[d + q];
        else s = d6[d + c]; // spatial: the task rows are the first r of v_x v_y v_z ω_x ω_y ω_z
        dX[row + c] = s;
      }
      row += r;
    }
  }

  /**
   * The SVD of the record's J (m × n) into the record (σ, U, V, sweeps, κ, the manipulability,
   * the near-singular flag). Warm start (Maciejewski–Klein) only after a small step: after a
   * large one the previous factor is no better a start than I, and applying it costs about one
   * sweep. The record shows the workspace's factors themselves (no copy; the limit loop has its own).
   */
  private svdOfRecord(J: Float64Array, m: number): SVDWorkspace {
    const rec = this.record,
      sc = this.scalars;
    const ws = svdInto(
      this.ws,
      J,
      m,
      this.chain.n,
      this.lastStep < WARM_START_MAX_STEP ? WARM : COLD,
    );
    if (rec.sigma !== ws.S) {
      rec.sigma = ws.S;
      rec.U = ws.U;
      rec.V = ws.V;
    }
    rec.svdSweeps = ws.sweeps;
    // κ = σ_max/σ_min (∞ when σ_min = 0) and √det(JJᵀ) = Π σ_i
    conditioningInto(sc, SC_KAPPA, ws.S, ws.k);
    rec.kappa = sc[SC_KAPPA];
    rec.manipulability = sc[SC_KAPPA + 1];
    rec.nearSingular = rec.kappa > this.options.nearSingularKappa;
    this.sigmaFresh = true;
    return ws;
  }

  /**
   * Why the iteration makes no progress at this pose: a joint at its limit that the descent
   * direction Σ_g J_v,gᵀ(G_g − E_g) would push further out; else a singularity, when κ here or
   * since the error last improved exceeds nearSingularKappa; else a local minimum.
   */
  private causeOfStall(J6: Float64Array, frames: Float64Array): StallCause {
    const chain = this.chain,
      n = chain.n,
      th = this.theta,
      K = this.K;
    this.causeJoint = -1;
    if (!this.sigmaFresh) this.svdOfRecord(this.record.J, this.m);
    if (chain.hasLimits) {
      for (let j = 0; j < n; j++) {
        let g = 0;
        for (let q = 0; q < K; q++) {
          const eo = 16 * (chain.jointCount + this.goalEffector[q]),
            r = 6 * q * n;
          const ex = this.goalPos[3 * q] - frames[eo + 12],
            ey = this.goalPos[3 * q + 1] - frames[eo + 13],
            ez = this.goalPos[3 * q + 2] - frames[eo + 14];
          g += J6[r + j] * ex + J6[r + n + j] * ey + J6[r + 2 * n + j] * ez;
        }
        if ((th[j] <= chain.lower[j] && g < 0) || (th[j] >= chain.upper[j] && g > 0)) {
          this.causeJoint = j;
          return 'joint-limit';
        }
      }
    }
    if (
      this.windowMaxKappa > this.options.nearSingularKappa ||
      this.record.kappa > this.options.nearSingularKappa
    )
      return 'singularity';
    return 'local-minimum';
  }

  /** Whether some goal of the record is not reached and not provably out of reach. */
  private missedReachable(): boolean {
    const rec = this.record;
    for (let g = 0; g < this.K; g++)
      if (rec.goalStatus[g] !== 'reached' && !rec.beyondReach[g]) return true;
    return false;
  }

  /** Whether some goal is provably out of reach (refreshReach). */
  private anyBeyondReach(): boolean {
    const rec = this.record;
    for (let g = 0; g < this.K; g++) if (rec.beyondReach[g]) return true;
    return false;
  }

  /**
   * With priorities: did any level's error fall below (1 − stallRelative) × its best in this
   * attempt? Allocation-free.
   */
  private levelsProgressed(): boolean {
    const e = this.levelSquares(this.levelError),
      f = (1 - this.options.stallRelative) ** 2;
    let better = false;
    for (let l = 0; l < this.levels.length; l++) {
      if (e[l] < f * this.bestLevel[l]) {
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

  /**
   * The record's attempt against the best one kept: −1 when the record's is better, 1 when the
   * best one is, 0 for a tie. The total error decides; with priorities, level by level first (the
   * first level whose errors differ by more than the tolerance: a higher level's goals come
   * first). Allocation-free (the errors come from the record: a double argument is boxed when the
   * call is not inlined).
   */
  private rankAgainstBestAttempt(): number {
    if (this.bestAttemptError === Infinity) return -1;
    if (this.levels.length > 1) {
      const e = this.levelSquares(this.levelError),
        best = this.bestAttemptLevels,
        tol = this.options.tolerance;
      for (let l = 0; l < this.levels.length; l++) {
        const el = Math.sqrt(e[l]);
        if (el < best[l] - tol) return -1;
        if (el > best[l] + tol) return 1;
      }
    }
    const total = this.record.totalError;
    return total < this.bestAttemptError ? -1 : total > this.bestAttemptError ? 1 : 0;
  }

  /** Restarts: remember this attempt's end (its pose, errors, and how it ended) if it is the best so far. */
  private keepBestAttempt(cause: StallCause | null, test: StopTest): void {
    if (this.rankAgainstBestAttempt() >= 0) return;
    const rec = this.record;
    this.bestAttemptError = rec.totalError;
    this.bestAttemptCause = cause;
    this.bestAttemptJoint = cause === 'joint-limit' ? this.causeJoint : -1;
    this.bestAttemptStatus = cause === null ? 'max-iterations' : 'stalled';
    this.bestAttemptTest = test;
    if (this.levels.length > 1) {
      const e = this.levelSquares(this.levelError);
      for (let l = 0; l < this.levels.length; l++) this.bestAttemptLevels[l] = Math.sqrt(e[l]);
    }
    this.bestTheta.set(this.theta);
  }

  /**
   * At the end of the restarts: go back to the best attempt's pose if it beat this one (ranked as
   * keepBestAttempt ranks). Returns whether it did; the record's errors are still this attempt's
   * until the next evaluation (solve() evaluates the pose it ends at).
   */
  private returnToBestAttempt(): boolean {
    // (strictly: a tie stays where it is)
    if (this.rankAgainstBestAttempt() <= 0) return false;
    this.theta.set(this.bestTheta);
    this.framesValid = false;
    this.returnedToBest = true;
    return true;
  }

  /**
   * dΘ from the SVD in `f`, by the chosen method, within the trust region ‖dΘ‖ ≤ cap; the
   * gains go into `gainsOut`, the λ used into the record, and the ‖dΘ‖ the method asked for
   * before the trust region acted into scalars[SC_REQUESTED]. With options.nullSpace, the
   * secondary task's term is added last (applyNullSpace).
   */
  private solveTask(
    f: SVDWorkspace,
    J: Float64Array,
    dX: Float64Array,
    dTheta: Float64Array,
    gainsOut: Float64Array,
  ): void {
    const o = this.options,
      k = f.k,
      n = this.chain.n,
      m = f.m,
      S = f.S,
      U = f.U;
    const gains = this.gains,
      coeff = this.coeff;
    const cap = this.cap;
    const cut = o.rcond * S[0];
    let requested = 0;
    switch (o.method) {
      case 'pinv':
        // dΘ = J⁺ dX = Σ σ_i⁻¹ v_i u_iᵀ dX, with σ_i ≤ rcond·σ_max counted as 0
        pinvGains(gains, S, k, o.rcond);
        applyGains(dTheta, f, dX, gains, coeff);
        this.scaleToCap(dTheta, gains, k);
        requested = this.scalars[SC_NORM];
        this.record.lambda = 0;
        break;
      case 'dls': {
        // c_i = u_iᵀ dX; dΘ = Σ σ_i/(σ_i²+λ²) c_i v_i, so ‖dΘ‖² = Σ (σ_i c_i/(σ_i²+λ²))².
        for (let i = 0; i < k; i++) {
          let c = 0;
          for (let r = 0; r < m; r++) c += U[r * k + i] * dX[r];
          coeff[i] = c;
        }
        let mu = this.lambdaBase * this.lambdaBase; // λ²
        // ‖dΘ(μ)‖ = ‖t‖ with t_i = σ_i c_i/(σ_i² + μ), the pseudoinverse's cut-off at μ = 0 (scaled norm)
        const t = this.tScratch;
        for (let i = 0; i < k; i++)
          t[i] = mu === 0 && !(S[i] > cut) ? 0 : (S[i] * coeff[i]) / (S[i] * S[i] + mu);
        norm2Into(this.scalars, SC_TMP, t, 0, k);
        requested = this.scalars[SC_TMP];
        if (requested > cap) {
          // Trust region: the smallest λ ≥ λ_base with ‖dΘ(λ)‖ = cap. ‖dΘ‖² is convex and
          // decreasing in μ = λ², so Newton's method from the left converges monotonically.
          // It runs on c_i / p and cap / p, p the power of two nearest ‖dΘ(λ_base)‖: no square
          // overflows however long the step asked for, and (p exact) the iterates are those of
          // the unscaled equation, bit for bit.
          const p = 2 ** Math.round(Math.log2(requested));
          const capP = cap / p,
            cap2 = capP * capP;
          for (let it = 0; it < TRUST_NEWTON_ITERATIONS; it++) {
            let g = 0,
              dg = 0;
            for (let i = 0; i < k; i++) {
              const s2 = S[i] * S[i];
              if (mu === 0 && !(S[i] > cut)) continue;
              const den = s2 + mu,
                c = coeff[i] / p;
              const ti = (s2 * c * c) / (den * den);
              g += ti;
              dg -= (2 * ti) / den;
            }
            if (g <= cap2 * (1 + TRUST_TOLERANCE) || dg === 0) break;
            mu += (g - cap2) / -dg;
          }
        }
        const l2 = mu;
        // φ_i = σ_i/(σ_i² + λ²), the pseudoinverse's gains at λ = 0
        const gp = this.gainParams;
        gp[0] = Math.sqrt(l2);
        gp[1] = o.rcond;
        dlsGainsInto(gains, S, k, gp);
        for (let i = 0; i < k; i++) coeff[i] *= gains[i]; // now φ_i c_i
        // dΘ = Σ_i φ_i c_i v_i, row by row of V
        const V = f.V;
        for (let j = 0; j < n; j++) {
          let s = 0;
          for (let i = 0; i < k; i++) s += coeff[i] * V[j * k + i];
          dTheta[j] = s;
        }
        this.record.lambda = Math.sqrt(l2);
        // Newton stops within TRUST_TOLERANCE of the cap; the final scale makes it exact.
        this.scaleToCap(dTheta, gains, k);
        break;
      }
      case 'transpose':
        // dΘ = α Jᵀ dX
        transposeGains(gains, f, dX, coeff);
        applyGains(dTheta, f, dX, gains);
        this.scaleToCap(dTheta, gains, k);
        requested = this.scalars[SC_NORM];
        this.record.lambda = 0;
        break;
      case 'ccd': {
        // one sweep of cyclic coordinate descent toward E + dX (ccd.ts): each joint in turn,
        // from the last, turned to point E at the target; dΘ = Θ_sweep − Θ, no inverse of J.
        // The target: E + s (G − E), s = ‖dX‖/‖G − E‖ over the position rows (the maxStep clamp)
        const rec = this.record,
          pr = this.chain.planar ? 2 : 3,
          E = rec.position,
          G = this.goalPos,
          tgt = this.ccdTarget;
        norm2Into(this.scalars, SC_TMP, dX, 0, pr);
        const s = rec.positionError > 0 ? Math.min(1, this.scalars[SC_TMP] / rec.positionError) : 0;
        for (let c = 0; c < 3; c++) tgt[c] = E[c] + s * (G[c] - E[c]);
        ccdSweep(this.chain, this.theta, tgt, this.ccdTheta, this.ccdWork);
        for (let j = 0; j < n; j++) dTheta[j] = this.ccdTheta[j] - this.theta[j];
        for (let i = 0; i < k; i++) gains[i] = 0;
        this.scaleToCap(dTheta, gains, k);
        requested = this.scalars[SC_NORM];
        this.record.lambda = 0;
        break;
      }
      case 'sdls': {
        const cn = this.colNorms;
        // ρ_j = ‖column j of J‖ (scaled norm, stride n)
        for (let j = 0; j < n; j++) {
          norm2Into(this.scalars, SC_TMP, J, j, m, n);
          cn[j] = this.scalars[SC_TMP];
        }
        sdlsStep(dTheta, gains, f, dX, cn, coeff, SDLS_GAMMA_MAX, o.rcond);
        this.scaleToCap(dTheta, gains, k);
        requested = this.scalars[SC_NORM];
        this.record.lambda = 0;
        break;
      }
    }
    for (let i = 0; i < k; i++) gainsOut[i] = gains[i];
    this.scalars[SC_REQUESTED] = requested;
    // dΘ = J⁺dX + (I − J⁺J) z: the secondary task, within the same trust region
    if (o.nullSpace !== 'off') this.applyNullSpace(f, dTheta, gainsOut);
  }

  /**
   * The secondary task of options.nullSpace, added to the primary step p in `dTheta`:
   *     dΘ = J⁺dX + (I − J⁺J) z,
   * with I − J⁺J = I − Σ_{σ_i > cut} v_i v_iᵀ from the SVD in `f` and the pseudoinverse's own
   * cut-off, cut = rcond·σ_max (nullSpace.ts), and
   *     'home'    z = k (θ_home − θ),
   *     'limits'  z = −k ρ ∇H,  H = ½ Σ_j ((θ_j − mid_j)/(max_j − min_j))²,
   *               ρ = min_j (max_j − min_j)² (jointLimitStepScale: the step relative to H's curvature).
   * Within the trust region the primary step keeps its priority: dΘ = p + α (I − J⁺J) z with
   * the largest α ≤ 1 that keeps ‖dΘ‖ ≤ cap, the root of α² q·q + 2α p·q + p·p = cap²
   * (q = (I − J⁺J) z; p·p ≤ cap², so the larger root is ≥ 0); α = 1 without a trust region,
   * the lecture's sum. The joint limits then act on the sum (limitLoop, clampToLimits).
   * Writes ‖q‖ into scalars[SC_NULL] and the ‖dΘ‖ asked for, ‖p_asked + q‖, into
   * scalars[SC_REQUESTED]; scales `gains` with dΘ if the final guard shortens it.
   * (One method, longer than TurboFan's inlining limit, on purpose: inlined into solveTask, its
   * parts took the inlining budget that pinvGains and dlsGains need, and the rcond they are
   * passed was boxed, an allocation per step: tests/solver/alloc.test.ts.)
   */
  private applyNullSpace(f: SVDWorkspace, dTheta: Float64Array, gains: Float64Array): void {
    const o = this.options,
      n = this.chain.n,
      th = this.theta,
      z = this.nsZ,
      q = this.nsStep,
      sc = this.scalars;
    const S = f.S,
      V = f.V,
      k = f.k;
    // the rank r: the σ_i > rcond·σ_max (and > 0), those J⁺ inverts
    const cut = o.rcond * S[0];
    let rank = 0;
    while (rank < k && S[rank] > cut && S[rank] > 0) rank++;
    // z
    const gain = o.nullSpaceGain;
    if (o.nullSpace === 'home') {
      const home = o.nullSpaceTarget;
      for (let j = 0; j < n; j++) z[j] = gain * (home[j] - th[j]);
    } else if (o.nullSpace === 'limits') {
      jointLimitGradient(z, this.chain, th);
      const g = -gain * this.limitStepScale;
      for (let j = 0; j < n; j++) z[j] *= g;
    } else {
      this.logManipulabilityGradient(z, f, rank);
      for (let j = 0; j < n; j++) z[j] *= gain;
    }
    // q = (I − J⁺J) z, over the rank r
    projectNullSpace(q, V, n, k, rank, z);
    norm2Into(sc, SC_NULL, q, 0, n);
    // the step asked for, before the trust region: DLS's Σ t_i v_i at λ_base (tScratch), or the
    // other methods' p scaled back up by ‖p_asked‖/‖p‖ (their trust region scales p as a whole)
    const sum = this.nsScratch;
    if (o.method === 'dls') {
      const t = this.tScratch;
      for (let j = 0; j < n; j++) {
        let s = 0;
        for (let i = 0; i < k; i++) s += t[i] * V[j * k + i];
        sum[j] = s + q[j];
      }
    } else {
      norm2Into(sc, SC_TMP, dTheta, 0, n);
      const back = sc[SC_TMP] > 0 ? sc[SC_REQUESTED] / sc[SC_TMP] : 1;
      for (let j = 0; j < n; j++) sum[j] = back * dTheta[j] + q[j];
    }
    norm2Into(sc, SC_REQUESTED, sum, 0, n);
    // dΘ = p + α q, α the largest in [0, 1] with ‖dΘ‖ ≤ cap
    const cap = this.cap;
    let pp = 0,
      pq = 0,
      qq = 0;
    for (let j = 0; j < n; j++) {
      pp += dTheta[j] * dTheta[j];
      pq += dTheta[j] * q[j];
      qq += q[j] * q[j];
    }
    let alpha = 1;
    if (!(pp + 2 * pq + qq <= cap * cap)) {
      const room = cap * cap - pp,
        disc = pq * pq + qq * room;
      alpha = qq > 0 && room > 0 && disc > 0 ? (Math.sqrt(disc) - pq) / qq : 0;
      if (alpha > 1) alpha = 1;
      if (!(alpha > 0)) alpha = 0;
    }
    for (let j = 0; j < n; j++) dTheta[j] += alpha * q[j];
    // the root is exact only to rounding: ‖dΘ‖ ≤ cap made exact, as scaleToCap does
    norm2Into(sc, SC_TMP, dTheta, 0, n);
    const norm = sc[SC_TMP];
    if (norm > cap) {
      const s = cap / norm;
      for (let j = 0; j < n; j++) dTheta[j] *= s;
      for (let i = 0; i < k; i++) gains[i] *= s;
    }
  }

  /**
   * ∇ ln w into `z` (length n), w = Π_{i<r} σ_i the manipulability of the iteration's task J
   * (Yoshikawa's √det(J Jᵀ) when J has full row rank; r from the pseudoinverse's cut-off), from
   * the SVD in `f` and the goals' Jacobians in J6 (no frames needed):
   *     ∂ ln w/∂θ_k = Σ_{i<r} u_iᵀ (∂J/∂θ_k) v_i / σ_i = Σ_{a,j} Y_aj ∂J_aj/∂θ_k,
   *     Y = Σ_{i<r} u_i v_iᵀ / σ_i = (J⁺)ᵀ,
   * ∂J/∂θ_k from the goals' weighted 6-row Jacobians in J6 (nullSpace.ts jacobianDerivative: the
   * products carry the angular rows' weight once too often, divided out here), taken to the task
   * rows as stackedTaskJacobian does. ln w rather than w: its gradient does not change when the
   * arm is scaled (w scales by lengthᵐ), so one gain k fits every chain. Allocation-free.
   */
  private logManipulabilityGradient(z: Float64Array, f: SVDWorkspace, rank: number): void {
    const n = this.chain.n,
      m = f.m,
      k = f.k,
      U = f.U,
      V = f.V,
      S = f.S,
      Y = this.nsY,
      d6 = this.nsD6,
      J6 = this.J6,
      ow = this.options.orientationWeight,
      planar = this.chain.planar !== null;
    // Y = Σ_{i<r} u_i v_iᵀ / σ_i
    for (let a = 0; a < m; a++)
      for (let j = 0; j < n; j++) {
        let s = 0;
        for (let i = 0; i < rank; i++) s += (U[a * k + i] * V[j * k + i]) / S[i];
        Y[a * n + j] = s;
      }
    for (let q = 0; q < n; q++) {
      let g = 0;
      for (let goal = 0, row = 0; goal < this.K; goal++) {
        const oriented = this.goalOriented[goal] === 1,
          wo = oriented ? this.goalWeight[goal] * ow : this.goalWeight[goal],
          r = this.goalRows[goal],
          Sel = oriented ? this.selPose : this.selPosition;
        for (let j = 0; j < n; j++) {
          jacobianDerivative(d6, J6, 6 * goal * n, n, this.ancestry, j, q);
          for (let c = 0; c < r; c++) {
            let t = 0;
            if (planar) for (let p = 0; p < 6; p++) t += Sel[c * 6 + p] * d6[p];
            else t = d6[c];
            g += (Y[(row + c) * n + j] * t) / wo;
          }
        }
        row += r;
      }
      z[q] = g;
    }
  }

  /** Scale dΘ (and the gains) so that ‖dΘ‖ ≤ cap, keeping its direction; ‖dΘ‖ before into scalars[SC_NORM]. */
  private scaleToCap(dTheta: Float64Array, gains: Float64Array, k: number): void {
    const n = this.chain.n,
      cap = this.cap;
    norm2Into(this.scalars, SC_TMP, dTheta, 0, n);
    const norm = this.scalars[SC_TMP];
    if (norm > cap) {
      const f = cap / norm;
      for (let j = 0; j < n; j++) dTheta[j] *= f;
      for (let i = 0; i < k; i++) gains[i] *= f;
    }
    this.scalars[SC_NORM] = norm;
  }

  /**
   * The joint limits as active constraints (limits.ts): a joint whose step would cross its limit
   * is moved exactly to the limit and held (its column removed), the motion it still makes is
   * taken out of dX, and the rest is solved again.
   */
  private limitLoop(
    J: Float64Array,
    dX: Float64Array,
    dTheta: Float64Array,
    rec: IterationRecord,
  ): void {
    const chain = this.chain,
      n = chain.n,
      m = this.m,
      locked = this.locked,
      lockedStep = this.lockedStep;
    fillWith(locked, 0);
    let nLocked = 0;
    const Jl = this.Jl,
      dXl = this.dXl;
    for (let pass = 0; pass < LIMIT_PASSES; pass++) {
      const more = holdPastLimits(chain, this.theta, dTheta, locked, this.lockAt, lockedStep);
      if (more === 0) break;
      nLocked += more;
      // dX' = dX − Σ_locked J_j·(limit_j − θ_j), and J' = J with the locked columns zeroed
      reduceToFreeJoints(J, dX, m, n, locked, lockedStep, Jl, dXl);
      // DLS with the λ of this iteration, on the free joints: dΘ' = J'ᵀ (J'J'ᵀ + λ²I)⁻¹ dX'
      // (Cholesky of an m×m matrix; no second SVD). Other methods, or a singular J'J'ᵀ with
      // λ = 0, solve again through the SVD of J'.
      // (With a null-space task, through the SVD: the Cholesky solve has no null-space projector.)
      // (dampedNormalSolveInto, m ≤ 6, with λ = record.lambda, then the trust region; it refuses,
      // leaving dΘ alone, when J'J'ᵀ + λ²I is not safely positive definite.)
      let normal = false;
      if (this.options.method === 'dls' && this.options.nullSpace === 'off') {
        const damping = this.normalUsed;
        damping[0] = rec.lambda * rec.lambda;
        damping[1] = 0;
        normal = dampedNormalSolveInto(
          dTheta,
          Jl,
          m,
          n,
          dXl,
          damping,
          this.normalM,
          this.normalY,
          this.blocks,
        );
        if (normal) {
          norm2Into(this.scalars, SC_TMP, dTheta, 0, n);
          const norm = this.scalars[SC_TMP];
          if (norm > this.cap) {
            const f = this.cap / norm;
            for (let j = 0; j < n; j++) dTheta[j] *= f;
          }
        }
      }
      if (!normal) {
        // J with a few columns zeroed is close to J: start from J's own left factor
        const f = svdInto(this.wsLock.warmStartFrom(this.ws), Jl, m, n, WARM);
        this.solveTask(f, Jl, dXl, dTheta, this.gainsScratch);
      }
      for (let j = 0; j < n; j++) if (locked[j]) dTheta[j] = lockedStep[j];
    }
    rec.lockedJoints = nLocked;
  }

  /**
   * "Fully extended, parallel to G − E, goal still out of reach": no joint can move E along
   * ê = (G − E)/‖G − E‖ to first order (‖J_vᵀê‖ ≤ UNREACHABLE_COSINE·‖J_v‖_F), the arm points
   * toward G ((E − P_1)·ê > 0) and G is farther from the first joint than E.
   */
  private extendedTowardGoal(J6: Float64Array, frames: Float64Array): boolean {
    const n = this.chain.n,
      eo = 16 * this.chain.jointCount;
    const posErr = this.record.positionError;
    const ex = (this.goalPos[0] - frames[eo + 12]) / posErr;
    const ey = (this.goalPos[1] - frames[eo + 13]) / posErr;
    const ez = (this.goalPos[2] - frames[eo + 14]) / posErr;
    let g2 = 0,
      f2 = 0;
    for (let j = 0; j < n; j++) {
      const vx = J6[j],
        vy = J6[n + j],
        vz = J6[2 * n + j];
      const g = vx * ex + vy * ey + vz * ez;
      g2 += g * g;
      f2 += vx * vx + vy * vy + vz * vz;
    }
    if (!(g2 <= UNREACHABLE_COSINE * UNREACHABLE_COSINE * f2)) return false;
    const p1x = frames[12],
      p1y = frames[13],
      p1z = frames[14];
    const ax = frames[eo + 12] - p1x,
      ay = frames[eo + 13] - p1y,
      az = frames[eo + 14] - p1z;
    if (!(ax * ex + ay * ey + az * ez > 0)) return false;
    // ‖G − P₁‖ > ‖E − P₁‖, as scaled norms
    const v = this.vec3,
      sc = this.scalars;
    v[0] = ax;
    v[1] = ay;
    v[2] = az;
    norm2Into(sc, SC_PAIR, v, 0, 3);
    v[0] = this.goalPos[0] - p1x;
    v[1] = this.goalPos[1] - p1y;
    v[2] = this.goalPos[2] - p1z;
    norm2Into(sc, SC_PAIR + 1, v, 0, 3);
    return sc[SC_PAIR + 1] > sc[SC_PAIR];
  }

  /**
   * The total error √(Σ_g ‖G_g − E_g‖² + (s·angle_g)²) at `frames`, into scalars[SC_ERROR],
   * formed as step() forms its `total`, so that a zero step compares equal. (Per-step helpers
   * hand doubles back through `scalars`: a double returned from a call that is not inlined is
   * boxed, one allocation per call.)
   */
  private errorAt(frames: Float64Array): void {
    const K = this.K,
      sc = this.scalars,
      pairs = this.errPairs;
    for (let g = 0; g < K; g++) {
      this.goalErrorInto(frames, g, this.trialError, 0);
      pairs[2 * g + 1] *= this.chain.scale;
    }
    if (K === 1 && this.goalOriented[0] !== 1) sc[SC_ERROR] = pairs[0];
    else norm2Into(sc, SC_ERROR, pairs, 0, 2 * K);
  }

  /**
   * Goal g's error at `frames`: G − E into d6[at..at+2], and the rotation vector of q_G ⊗ q_E⁻¹
   * (world frame) into d6[at+3..at+5] (zeros without an orientation goal); ‖G − E‖ (scaled:
   * linalg.norm2Into, no overflow however far G is) into errPairs[2g] and the angle into
   * errPairs[2g + 1]. Allocation-free.
   */
  private goalErrorInto(frames: Float64Array, g: number, d6: Float64Array, at: number): void {
    const eo = 16 * (this.chain.jointCount + this.goalEffector[g]),
      G = this.goalPos,
      pairs = this.errPairs;
    d6[at] = G[3 * g] - frames[eo + 12];
    d6[at + 1] = G[3 * g + 1] - frames[eo + 13];
    d6[at + 2] = G[3 * g + 2] - frames[eo + 14];
    norm2Into(pairs, 2 * g, d6, at, 3);
    if (this.goalOriented[g] === 1) {
      const qG = this.quatG,
        q = this.goalQuat;
      quatFromMat4(this.quatE, frames, eo);
      qG[0] = q[4 * g];
      qG[1] = q[4 * g + 1];
      qG[2] = q[4 * g + 2];
      qG[3] = q[4 * g + 3];
      rotationVectorBetween(d6, at + 3, qG, this.quatE);
      norm2Into(pairs, 2 * g + 1, d6, at + 3, 3);
    } else {
      d6[at + 3] = d6[at + 4] = d6[at + 5] = 0;
      pairs[2 * g + 1] = 0;
    }
  }

  /**
   * DLS by the damped normal equations (options.normalEquations; inverse.ts
   * dampedNormalSolveInto, over the block structure), the joint limits held as active
   * constraints (limits.ts), into dTheta, λ_base = this step's λ:
   *   dΘ = Jᵀ (J Jᵀ + λ² I)⁻¹ dX.
   * Error-scaled damping fades λ² with the error; it is held at the floor CHOLESKY_MIN_DAMPING ·
   * tr(J Jᵀ)/p (p = min(m, n)) so that the system stays well conditioned, and the record's λ is
   * the λ used (before, the faded λ sent the last steps to the SVD: 2.5× slower on the
   * humanoid). Returns false, for the SVD to solve instead, when λ is 0, the λ set is itself
   * below the floor, the factorisation refuses, or ‖dΘ‖ exceeds the trust region. Allocation-free.
   */
  private normalSolve(
    J: Float64Array,
    dX: Float64Array,
    dTheta: Float64Array,
    rec: IterationRecord,
  ): boolean {
    const sc = this.scalars,
      set = this.options.lambda,
      used = this.normalUsed;
    if (!(this.lambdaBase > 0)) return false;
    used[0] = this.lambdaBase * this.lambdaBase;
    used[1] = CHOLESKY_MIN_DAMPING;
    if (
      !dampedNormalSolveInto(
        dTheta,
        J,
        this.m,
        this.chain.n,
        dX,
        used,
        this.normalM,
        this.normalY,
        this.blocks,
      )
    )
      return false;
    // floored above the λ set: the set λ is the SVD's (a λ set that small asks for it)
    if (used[0] > set * set) return false;
    norm2Into(sc, SC_TMP, dTheta, 0, this.chain.n);
    if (sc[SC_TMP] > this.cap) return false;
    rec.dThetaRequestedNorm = sc[SC_TMP];
    rec.lambda = Math.sqrt(used[0]);
    // the joint limits held (limitLoop re-solves the free joints by Cholesky at this λ)
    if (this.chain.hasLimits) this.limitLoop(J, dX, dTheta, rec);
    return true;
  }

  /**
   * The task-priority solve (see the header), level by level, into dTheta:
   *   Ĵ_l = J_l − (J_l Q) Qᵀ,  dΘ ← dΘ + Ĵ_l^† (dX_l − J_l dΘ),  Q ← [Q, v_i of Ĵ_l above the cut-off].
   * J and dX are this step's weighted, clamped stacked ones. A joint that the step would carry
   * past a limit goes to the limit and is held there: its step is limit − θ_j, its column is
   * dropped from every level's Ĵ, its motion is taken out of every level's residual, and the
   * levels are solved again (clamping it afterwards would undo the null-space property and let a
   * lower level move a higher level's effectors). At most n + 1 passes. Allocation-free. One SVD
   * workspace per level, so the record's σ stay the stacked J's.
   */
  private prioritySolve(J: Float64Array, dX: Float64Array, dTheta: Float64Array): number {
    const n = this.chain.n;
    fillWith(this.locked, 0);
    let held = 0;
    for (let pass = 0; pass <= n; pass++) {
      this.priorityPass(J, dX, dTheta);
      const more = holdPastLimits(
        this.chain,
        this.theta,
        dTheta,
        this.locked,
        this.lockAt,
        this.lockedStep,
      );
      if (more === 0) break;
      held += more;
    }
    return held;
  }

  /** One pass of the task-priority solve: the `locked` joints step to their limits (lockedStep), their columns dropped. */
  private priorityPass(J: Float64Array, dX: Float64Array, dTheta: Float64Array): void {
    const n = this.chain.n,
      K = this.K,
      Jl = this.Jl,
      rl = this.rl,
      Q = this.Q,
      o = this.options;
    const dl = this.dl,
      gains = this.gainsL,
      levels = this.levels,
      locked = this.locked;
    // λ: the options' (the record's λ is the stacked J's, error-scaled by the whole ‖dX‖)
    const pinv = o.method === 'pinv',
      lambda = pinv ? 0 : o.lambda,
      lockStep = this.lockedStep;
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
      // below the first level: ‖dΘ_l − dΘ_{l−1}‖ > priorityJointStep ⇒ that part × cap/‖·‖
      let f = 1;
      if (li > 0) {
        norm2Into(this.scalars, SC_TMP, dl, 0, n);
        const dn = this.scalars[SC_TMP];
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
  }

  /**
   * The record of the current pose (every E_g, the errors, J, its SVD, κ) without taking a step:
   * Θ, the iteration count and the status stay as they are. For displays after setTheta or a
   * reset, in pause mode, and for a page that drew the pose after lean steps.
   */
  evaluate(): IterationRecord {
    this.dryRun = true;
    try {
      return this.step();
    } finally {
      this.dryRun = false;
    }
  }

  /** Run step() until the solve ends (restarts included, with the restarts option). */
  solve(trace = this.options.trace): IKResult {
    const records: IterationRecord[] | undefined = trace ? [] : undefined;
    this.lean = !trace;
    let rec: IterationRecord;
    try {
      do {
        rec = this.step();
        if (records) records.push(cloneRecord(rec));
      } while (rec.status === 'running');
    } finally {
      this.lean = false;
    }
    // the status of the best attempt (returnToBestAttempt may have moved Θ back to it)
    const status = this.status as IKStatus;
    // back at the best attempt: the record's errors are the pose's that solve() ends at
    const back = this.returnedToBest;
    if (back) rec = this.evaluate();
    const result: IKResult = {
      theta: this.theta.slice(),
      status,
      stallCause: status === 'stalled' ? this.stallCause : null,
      iterations: this.totalIterations,
      restarts: this.restartsDone,
      positionError: rec.positionError,
      orientationError: rec.orientationError,
      positionErrors: rec.positionErrors.slice(),
      orientationErrors: rec.orientationErrors.slice(),
      goalStatus: [...rec.goalStatus],
      totalError: rec.totalError,
      totalIterations: this.totalIterations,
    };
    if (records) result.trace = records;
    return result;
  }
}

/**
 * Solve IK from θ0 for a position (and optional orientation) goal. Checks every input before
 * the first iteration (θ0 of length n and finite, a finite goal, valid options).
 *
 * With an array of goals { effector, position, orientation?, weight?, priority? } instead (a
 * tree's effectors, by name), the several goals are solved together (IKSolver.setGoals, with
 * its defaults: options.ts GoalForm), and the result is per goal as well (MultiResult).
 */
// (the serial form last: ReturnType<typeof solveIK> is IKResult)
export function solveIK(
  chain: Chain,
  theta0: ArrayLike<number>,
  goals: readonly MultiGoal[],
  options?: IKOptions,
): MultiResult;
export function solveIK(
  chain: Chain,
  theta0: ArrayLike<number>,
  goal: IKGoal,
  options?: IKOptions,
): IKResult;
export function solveIK(
  chain: Chain,
  theta0: ArrayLike<number>,
  goal: IKGoal | readonly MultiGoal[],
  options?: IKOptions,
): IKResult | MultiResult {
  if (Array.isArray(goal))
    return solveMultiIK(chain, theta0, goal as readonly MultiGoal[], options);
  const solver = new IKSolver(chain, theta0, options);
  solver.setGoal(goal as IKGoal);
  return solver.solve();
}

/**
 * Several goals at once, from θ0 (IKSolver.setGoals, then solve(): with the restarts safeguard
 * unless options.restarts is 0). Throws a RangeError naming the field for bad input.
 */
export function solveMultiIK(
  chain: Chain,
  theta0: ArrayLike<number>,
  goals: readonly MultiGoal[],
  options?: IKOptions,
): MultiResult {
  chain.checkTheta(theta0, 'theta0');
  const solver = new IKSolver(chain, theta0, options).setGoals(goals);
  const r = solver.solve();
  // σ and κ of the final pose (a lean solve does not keep them)
  const rec = solver.evaluate();
  return {
    status: r.status,
    theta: r.theta,
    positionErrors: Float64Array.from(rec.positionErrors),
    orientationErrors: Float64Array.from(rec.orientationErrors),
    goalStatus: [...rec.goalStatus],
    totalError: rec.totalError,
    iterations: solver.iterations,
    restarts: r.restarts,
    totalIterations: r.iterations,
    sigma: Float64Array.from(rec.sigma),
    kappa: rec.kappa,
  };
}

export type { GoalForm, IKMethod, IKOptions, MultiGoal, ResolvedIKOptions };

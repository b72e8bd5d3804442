/**
 * The IK iteration of the lecture:
 *   1. dX_{1..3} = G − E (and, with an orientation goal, dX_{4..6} = the rotation vector from
 *      the end effector's orientation to the goal's: the lecture's closing question);
 *   2. if ‖dX‖ is large, take a smaller step in the same direction (maxStep), since the
 *      linearization dX = J(Θ) dΘ only holds locally and the tracking error ‖J(Θ)dΘ − dX‖ grows
 *      with the step;
 *   3. compute J(Θ) and its SVD, invert (pinv, DLS, SDLS or the transpose), Θ ← Θ + dΘ;
 *      with options.nullSpace, plus a secondary task in the null space of J (nullSpace.ts),
 *      dΘ = J⁺dX + (I − J⁺J) z, before the trust region and the joint limits act; with
 *      options.orientationWeight, the angular rows of J and dX weighted by w;
 *   4. stop when ‖G − E‖ < tolerance, or at the iteration cap; flag near-singular iterations by
 *      κ = σ_max/σ_min.
 *
 * The statuses say what was tested, and never more:
 *   converged    ‖G − E‖ < tolerance (and the rotation error below its tolerance);
 *   unreachable  the goal is provably out of reach (task.ts: ‖G − P₁‖ beyond the chain's greatest
 *                reach, inside its least, or off a planar chain's plane) and the arm has stopped
 *                approaching it: it is fully extended toward G (the lecture's test), or
 *                STALL_WINDOW iterations have not lowered the error, or the cap is reached;
 *   stalled      STALL_WINDOW iterations have not lowered the error (or no step could) short of
 *                a goal that is not provably out of reach; `stallCause` names why: a joint held
 *                at its limit, a singularity (κ above nearSingularKappa), or a local minimum;
 *   max-iterations  the cap was reached first.
 *
 * Which rows of J the solve uses is task.ts's rule. The safeguards beyond the lecture's iteration
 * (options.ts: trust region, step rejection, restarts, variable and error-scaled damping) are
 * options; LECTURE_ITERATION turns them all off.
 *
 * IKSolver.step() is the stepping form the scene calls once per animation frame; after the
 * first step for a goal it allocates nothing. solveIK() runs it to the end.
 */
import { type MultiGoal, type MultiIKOptions, type MultiResult, solveMultiIK } from './multi.ts';
import type { Quat, Vec3 } from '../types.ts';
import type { Chain } from '../chain.ts';
import { computeFrames, jacobianFromFrames } from '../kinematics.ts';
import { SVDWorkspace, svdInto } from '../svd/index.ts';
import {
  SDLS_GAMMA_MAX,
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
  outOfReach,
  taskRows,
  taskSelection,
} from '../task.ts';
import {
  type IKMethod,
  type IKOptions,
  type ResolvedIKOptions,
  resolveOptions,
} from './options.ts';
import { jointLimitGradient, jointLimitStepScale, projectNullSpace } from './nullSpace.ts';
import { ccdSweep, ccdWorkspaceSize } from './ccd.ts';
import { LIMIT_PASSES, holdPastLimits, reduceToFreeJoints } from './limits.ts';

export type IKStatus = 'converged' | 'unreachable' | 'stalled' | 'max-iterations';
/** Why a solve stalled: a joint held at its limit, a singularity, or a local minimum of ‖G − E‖. */
export type StallCause = 'joint-limit' | 'singularity' | 'local-minimum';
/**
 * The test that ended a solve: ‖G − E‖ below the tolerance; the arm fully extended toward G;
 * STALL_WINDOW iterations without progress; no step accepted (step rejection gave up); the cap.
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
 * No progress: for STALL_WINDOW iterations the error has fallen neither by a factor
 * (1 − STALL_RELATIVE) nor by STALL_STEP_FRACTION · maxStep.
 */
export const STALL_WINDOW = 25;
export const STALL_RELATIVE = 1e-4;
/**
 * Far from G a step moves E by at most maxStep, so ‖G − E‖ falls by at most
 * STALL_WINDOW · maxStep in a window: beyond STALL_WINDOW · maxStep / STALL_RELATIVE (2.5·10⁵
 * maxSteps) the relative test alone called a steady approach a stall (a goal 10⁶ along a
 * prismatic joint's travel ended 'stalled', cause 'local-minimum'). So a fall of
 * STALL_STEP_FRACTION · maxStep counts as progress too, as long as it is STALL_ROUNDING_ULPS
 * ulps of the error or more: farther out (a goal 10²⁰ away, where an ulp of ‖G − E‖ is 1.6·10⁴)
 * a fall of that size can be rounding alone. Nearer than 100 maxSteps the relative test is the
 * weaker one, so nothing changes there.
 */
export const STALL_STEP_FRACTION = 1e-2;
export const STALL_ROUNDING_ULPS = 1024;
const WARM = Object.freeze({ warmStart: true });
const COLD = Object.freeze({ warmStart: false });
/** Warm-start the SVD when the previous ‖dΘ‖ was below this (rad or length). */
const WARM_START_MAX_STEP = 0.05;
/** With `monotone`: steps rejected at most per iteration (the trust region shrinks 4× each time). */
const MAX_REJECTED_STEPS = 8;
/**
 * Slots of `scalars`: the ‖dΘ‖ asked for, ‖dΘ‖ before the cap, the error at trial frames, a norm
 * just formed, a pair to take the norm of (two slots), ‖(I − J⁺J) z‖ of the last solve, and κ
 * and the manipulability (conditioningInto, two slots).
 */
const SC_REQUESTED = 0,
  SC_NORM = 1,
  SC_ERROR = 2,
  SC_TMP = 3,
  SC_PAIR = 4,
  SC_NULL = 6,
  SC_KAPPA = 7;
/** Seed of the restart poses (fixed, so that a solve is reproducible). */
const RESTART_SEED = 0x1c5;
/** Newton iterations for the trust-region λ, and the relative slack on ‖dΘ‖² it stops at. */
const TRUST_NEWTON_ITERATIONS = 30;
const TRUST_TOLERANCE = 1e-6;

/** One iteration, as the scene and the widgets read it. See IKSolver.step for the timing. */
export interface IterationRecord {
  /** Index of this iteration within the current attempt, 0 for the first evaluation of a goal. */
  iteration: number;
  /** 'running' until the iteration ends the solve. */
  status: IKStatus | 'running';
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
  /** Θ after this iteration's update (equal to the pose evaluated when no step was taken). */
  theta: Float64Array;
  /** End-effector position E at the start of the iteration. */
  position: Float64Array;
  /** ‖G − E‖ at the start of the iteration. */
  positionError: number;
  /** Rotation angle (rad) from E's orientation to the goal's; 0 without an orientation goal. */
  orientationError: number;
  /** Task rows m (2 or 3 for planar chains, 3 or 6 for spatial ones). */
  m: number;
  /** The dX used (after the maxStep clamp), length m. */
  dX: Float64Array;
  /** Whether dX was scaled down to maxStep. */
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
   * goal and options.orientationWeight w ≠ 1, the weighted W J (angular rows × w), as are dX,
   * σ, U, V, κ, the filter factors and the tracking error: the system the step solved.
   */
  J: Float64Array;
  /** Singular values of J, descending, length k = min(m, n). */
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
  /** Gains φ_i with dΘ = Σ φ_i v_i u_iᵀ dX: 1/σ_i (pinv), σ_i/(σ_i²+λ²) (DLS), … */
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
  trace?: IterationRecord[];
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
 * The stepping IK solver. Create it once per chain; set a goal; call step() once per frame.
 */
export class IKSolver {
  readonly chain: Chain;
  options: ResolvedIKOptions;
  /** The current Θ (updated in place by step()). */
  readonly theta: Float64Array;
  /** The record of the last step (the same object every time; clone it to keep it). */
  record: IterationRecord;

  private readonly goalPos: Float64Array;
  private readonly goalQuat: Float64Array;
  private hasOrientation = false;
  private hasGoal = false;
  private m = 0;
  /** Task-row selection, m×6 row-major (task.ts): J_task = S·J6, dX_task = S·dX6. */
  private readonly sel: Float64Array;
  private frames: Float64Array;
  private readonly J6: Float64Array;
  private readonly Jl: Float64Array;
  private readonly dX6: Float64Array;
  private readonly dXl: Float64Array;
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
  /** Set by solve() without a trace: the final, converged evaluation skips J and the SVD. */
  private lean = false;
  /** Set by evaluate(): step() stops before the termination tests. */
  private dryRun = false;
  /** ‖dΘ‖ of the previous step (0 when none was taken), for the warm-start choice. */
  private lastStep = Infinity;
  private readonly rotScratch: Float64Array;
  /** Scratch of dampedNormalSolve: J'J'ᵀ + λ²I and its Cholesky factor (m×m), and y. */
  private readonly normalM: Float64Array;
  private readonly normalY: Float64Array;
  /** dampedNormalSolveInto's damping: λ² (then the λ² used) and its floor (none). */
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
  /** The null-space task: z, its projection (I − J⁺J) z, and the step asked for with it. */
  private readonly nsZ: Float64Array;
  private readonly nsStep: Float64Array;
  private readonly nsScratch: Float64Array;
  /** method 'ccd': the sweep's Θ, its workspace, and its target E + dX (world). */
  private readonly ccdTheta: Float64Array;
  private readonly ccdWork: Float64Array;
  private readonly ccdTarget: Float64Array;
  /** ρ of nullSpace 'limits' (nullSpace.ts jointLimitStepScale): z = −k ρ ∇H. */
  private readonly limitStepScale: number;
  private iteration = 0;
  private status: IKStatus | 'running' = 'running';
  private stallCause: StallCause | null = null;
  private limitJoint = -1;
  private stopTest: StopTest | null = null;
  /** Whether the goal is provably out of reach (task.ts), found when a termination test first asks. */
  private goalReach: OutOfReach | null = null;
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
  private bestAttemptPos = 0;
  private bestAttemptOri = 0;
  private bestAttemptCause: StallCause | null = null;
  private bestAttemptJoint = -1;
  /** The joint causeOfStall found at its limit, or −1. */
  private causeJoint = -1;

  constructor(chain: Chain, theta0?: ArrayLike<number>, options?: IKOptions) {
    this.chain = chain;
    const n = chain.n;
    this.options = resolveOptions(chain, options);
    // all Float64 scratch in one arena (see arenaViews)
    [
      this.theta,
      this.frames,
      this.framesNext,
      this.trial,
      this.J6,
      this.Jl,
      this.dXl,
      this.colNorms,
      this.lockedStep,
      this.lockAt,
      this.goalPos,
      this.goalQuat,
      this.sel,
      this.dX6,
      this.gains,
      this.coeff,
      this.gainsScratch,
      this.rotScratch,
      this.normalM,
      this.normalY,
      this.scalars,
      this.quatE,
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
      16 * (n + 1),
      16 * (n + 1),
      n,
      6 * n,
      6 * n,
      6,
      n,
      n,
      n,
      3,
      4,
      36,
      6,
      6,
      6,
      6,
      3,
      36,
      6,
      9,
      4,
      n,
      6,
      6,
      3,
      n,
      n,
      n,
      n,
      ccdWorkspaceSize(n),
      3,
    ]);
    this.limitStepScale = jointLimitStepScale(chain);
    if (theta0 !== undefined) this.setTheta(theta0);
    this.locked = new Uint8Array(n);
    this.record = this.makeRecord(taskRows(chain));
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

  /** Set the goal (checked: finite position, non-zero finite quaternion). Resets the iteration count. */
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
    if (!this.hasGoal || m !== this.m || hadOrientation !== this.hasOrientation)
      this.configureTask();
    this.hasGoal = true;
    this.restart();
    return this;
  }

  /** Change options (checked). Resets the iteration count. */
  setOptions(options: IKOptions): this {
    this.options = resolveOptions(this.chain, { ...this.options, ...options });
    this.restart();
    return this;
  }

  /**
   * Take over another solver's Θ, goal, options and the history its termination tests read
   * (iteration count, best error, restarts), so that this solver's next step() is the step the
   * other's next step() would take (to roundoff: this one starts its SVD cold). Both must be
   * of the same chain. For previews: step a mirror, and the original is left alone.
   */
  mirror(src: IKSolver): this {
    if (src.chain !== this.chain)
      throw new RangeError('IKSolver.mirror: the solvers must share one chain');
    this.options = src.options;
    this.theta.set(src.theta);
    this.framesValid = false;
    this.lastStep = Infinity;
    if (src.hasGoal) {
      this.goalPos.set(src.goalPos);
      this.goalQuat.set(src.goalQuat);
      const had = this.hasOrientation;
      this.hasOrientation = src.hasOrientation;
      if (!this.hasGoal || this.m !== src.m || had !== src.hasOrientation) this.configureTask();
      this.hasGoal = true;
    }
    this.noDescent = src.noDescent;
    this.iteration = src.iteration;
    this.status = src.status;
    this.stallCause = src.stallCause;
    this.limitJoint = src.limitJoint;
    this.stopTest = src.stopTest;
    this.bestAttemptJoint = src.bestAttemptJoint;
    this.goalReach = src.goalReach;
    this.bestError = src.bestError;
    this.bestIteration = src.bestIteration;
    this.windowMaxKappa = src.windowMaxKappa;
    this.restartsDone = src.restartsDone;
    this.totalIterations = src.totalIterations;
    this.rng[0] = src.rng[0];
    this.bestTheta.set(src.bestTheta);
    this.bestAttemptError = src.bestAttemptError;
    this.bestAttemptPos = src.bestAttemptPos;
    this.bestAttemptOri = src.bestAttemptOri;
    this.bestAttemptCause = src.bestAttemptCause;
    return this;
  }

  get goal(): { position: Vec3; orientation?: Quat } {
    const g: { position: Vec3; orientation?: Quat } = {
      position: [this.goalPos[0], this.goalPos[1], this.goalPos[2]],
    };
    if (this.hasOrientation)
      g.orientation = [this.goalQuat[0], this.goalQuat[1], this.goalQuat[2], this.goalQuat[3]];
    return g;
  }

  get currentStatus(): IKStatus | 'running' {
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

  /** A new goal, Θ or options: a new solve, with its restarts and their generator reset. */
  private restart(): void {
    this.beginAttempt();
    this.status = 'running';
    this.stallCause = null;
    this.limitJoint = -1;
    this.stopTest = null;
    this.restartsDone = 0;
    this.totalIterations = 0;
    this.rng[0] = RESTART_SEED;
    this.bestAttemptError = Infinity;
    this.bestAttemptCause = null;
    this.goalReach = null;
  }

  /** The bookkeeping of one attempt (a solve from one start pose). */
  private beginAttempt(): void {
    this.noDescent = false;
    this.iteration = 0;
    this.bestError = Infinity;
    this.bestIteration = 0;
    this.windowMaxKappa = 0;
  }

  private configureTask(): void {
    const m = (this.m = taskRows(this.chain, this.hasOrientation));
    taskSelection(this.chain, this.hasOrientation, this.sel);
    // a new record only for a new m (the constructor's is for the position rows, the usual goal)
    if (this.record.m !== m) this.record = this.makeRecord(m);
  }

  private makeRecord(m: number): IterationRecord {
    const n = this.chain.n,
      k = Math.min(m, n);
    const [position, dX, dTheta, Jt, sigma, U, V, filterFactors] = arenaViews([
      3,
      m,
      n,
      m * n,
      k,
      m * k,
      n * k,
      k,
    ]);
    // a spatial chain's task rows are the first m rows of the geometric Jacobian: a view, no copy
    const J = this.chain.planar ? Jt : this.J6.subarray(0, m * n);
    return {
      iteration: 0,
      status: 'running',
      stallCause: null,
      limitJoint: -1,
      stopTest: null,
      restarts: 0,
      restarted: false,
      theta: this.theta,
      position,
      positionError: 0,
      orientationError: 0,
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
   * One iteration: evaluate E, the errors and J(Θ) at the current Θ; stop if converged (or
   * unreachable, stalled, out of iterations); otherwise apply one step Θ ← Θ + dΘ.
   * Errors, J and σ in the record are at the pose the iteration started from; `theta` is the
   * pose after it. Once the solve has ended, step() re-evaluates and returns the same status
   * until the goal, Θ or the options change.
   */
  step(): IterationRecord {
    if (!this.hasGoal) throw new Error('IKSolver.step: set a goal first (setGoal)');
    const chain = this.chain,
      n = chain.n,
      m = this.m,
      o = this.options;
    const rec = this.record;
    // The frames at Θ: computed now, or kept from setTheta or the previous step's acceptance test.
    // (Written so that every property load runs on every step: a load on a branch that runs
    // only now and then is compiled without type feedback, and its deoptimization can leave
    // step() unoptimized, and allocating, for good.)
    if (!this.framesValid) computeFrames(chain, this.theta, this.frames);
    this.framesValid = true;
    const frames = this.frames;
    const eo = 16 * n;
    const E0 = frames[eo + 12],
      E1 = frames[eo + 13],
      E2 = frames[eo + 14];
    rec.position[0] = E0;
    rec.position[1] = E1;
    rec.position[2] = E2;
    const dX6 = this.dX6;
    // dX_{1..3} = G − E
    dX6[0] = this.goalPos[0] - E0;
    dX6[1] = this.goalPos[1] - E1;
    dX6[2] = this.goalPos[2] - E2;
    // ‖G − E‖, scaled (linalg.norm2Into: no overflow however far G is)
    const sc = this.scalars;
    norm2Into(sc, SC_TMP, dX6, 0, 3);
    const posErr = sc[SC_TMP];
    // `total`: the error the termination tests and step rejection compare,
    // √(‖G − E‖² + (s·angle)²), which is ‖G − E‖ without an orientation goal
    let oriErr = 0,
      total = posErr;
    if (this.hasOrientation) {
      // dX_{4..6} = rotation vector of q_G ⊗ q_E⁻¹ (world frame)
      quatFromMat4(this.quatE, frames, eo);
      rotationVectorBetween(dX6, 3, this.goalQuat, this.quatE);
      norm2Into(sc, SC_TMP, dX6, 3, 3);
      oriErr = sc[SC_TMP];
      sc[SC_PAIR] = posErr;
      sc[SC_PAIR + 1] = oriErr * chain.scale;
      norm2Into(sc, SC_TMP, sc, SC_PAIR, 2);
      total = sc[SC_TMP];
    } else {
      dX6[3] = dX6[4] = dX6[5] = 0;
    }
    rec.iteration = this.iteration;
    rec.positionError = posErr;
    rec.orientationError = oriErr;
    rec.lockedJoints = 0;
    rec.rejectedSteps = 0;
    rec.restarts = this.restartsDone;
    rec.restarted = false;
    rec.stallCause = this.stallCause;
    rec.limitJoint = this.limitJoint;
    rec.stopTest = this.stopTest;

    // Inside solve() without a trace, a converged pose needs no Jacobian: stop here.
    if (
      this.lean &&
      this.status === 'running' &&
      posErr < o.tolerance &&
      (!this.hasOrientation || oriErr < o.orientationTolerance)
    ) {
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

    // J(Θ): the 6×n geometric Jacobian, then the task rows S·J (task.ts).
    const J6 = jacobianFromFrames(chain, frames, this.J6);
    // Row weighting (orientationWeight): W J dΘ = W dX with W = diag(1, 1, 1, w, w, w), so the
    // angular rows ω of J6 (and below, the rotation part of dX) are multiplied by w; w = 1
    // without an orientation goal (then the task has no angular rows), and × 1 is exact. The
    // linear rows, which the termination tests read, are left alone.
    let w = 1;
    if (this.hasOrientation) w = o.orientationWeight;
    for (let i = 3 * n; i < 6 * n; i++) J6[i] *= w;
    const J = rec.J,
      S = this.sel;
    if (this.chain.planar) {
      for (let r = 0; r < m; r++) {
        for (let j = 0; j < n; j++) {
          let s = 0;
          for (let c = 0; c < 6; c++) s += S[r * 6 + c] * J6[c * n + j];
          J[r * n + j] = s;
        }
      }
    }
    // (spatial: J is a view of rows 0..m−1 of J6, see makeRecord)
    // Warm start (Maciejewski–Klein) only after a small step: after a large one the previous
    // factor is no better a start than I, and applying it costs about one sweep.
    const ws = svdInto(this.ws, J, m, n, this.lastStep < WARM_START_MAX_STEP ? WARM : COLD);
    const k = ws.k;
    // The record shows the workspace's factors themselves (no copy; the limit loop has its own).
    if (rec.sigma !== ws.S) {
      rec.sigma = ws.S;
      rec.U = ws.U;
      rec.V = ws.V;
    }
    rec.svdSweeps = ws.sweeps;
    // κ = σ_max/σ_min (∞ when σ_min = 0) and √det(JJᵀ) = Π σ_i
    const Sv = ws.S;
    conditioningInto(sc, SC_KAPPA, Sv, k);
    rec.kappa = sc[SC_KAPPA];
    rec.manipulability = sc[SC_KAPPA + 1];
    rec.nearSingular = rec.kappa > o.nearSingularKappa;

    if (this.dryRun) {
      // evaluate(): the record of the current pose, no step and no change of state
      rec.status = this.status;
      fillWith(rec.dX, 0);
      fillWith(rec.dTheta, 0);
      rec.dThetaNorm = 0;
      rec.dThetaRequestedNorm = 0;
      rec.trackingError = 0;
      rec.clamped = false;
      rec.lambda = 0;
      rec.nullSpaceStep = 0;
      return rec;
    }

    // Termination tests, in the lecture's order.
    let status: IKStatus | 'running' = this.status;
    if (status === 'running') {
      if (posErr < o.tolerance && (!this.hasOrientation || oriErr < o.orientationTolerance)) {
        status = 'converged';
        this.stopTest = 'tolerance';
      } else {
        // progress: the error fell by a factor (1 − STALL_RELATIVE), or by STALL_STEP_FRACTION · maxStep
        const best = this.bestError,
          fall = STALL_STEP_FRACTION * o.maxStep,
          rounding = STALL_ROUNDING_ULPS * EPS * best;
        if (
          total < best * (1 - STALL_RELATIVE) ||
          total <= best - (fall > rounding ? fall : rounding)
        ) {
          this.bestError = total;
          this.bestIteration = this.iteration;
          this.windowMaxKappa = 0;
        }
        if (rec.kappa > this.windowMaxKappa) this.windowMaxKappa = rec.kappa;
        const noProgress = this.noDescent || this.iteration - this.bestIteration >= STALL_WINDOW;
        const capped = this.iteration >= o.maxIterations;
        // The arm has stopped approaching G: no progress, the cap, or (the lecture's test) it is
        // fully extended toward G. Unreachable if G is provably out of reach, else stalled.
        const extended =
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
        if ((noProgress || capped || extended) && this.outOfReachNow() !== 'no') {
          status = 'unreachable';
          this.stopTest = test;
        } else if (noProgress) {
          const cause = this.causeOfStall(J6, frames);
          if (this.restartsDone < o.restarts) {
            // the restarts safeguard: a new attempt from a pseudo-random pose within the limits
            this.keepBestAttempt(total, posErr, oriErr, cause);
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
          status = 'stalled';
          this.stallCause = cause;
          this.limitJoint = this.causeJoint;
          this.stopTest = test;
          if (this.returnToBestAttempt(total)) status = 'stalled';
        } else if (capped) {
          status = 'max-iterations';
          this.stopTest = test;
          if (this.returnToBestAttempt(total)) status = 'stalled';
        }
      }
    }
    rec.status = status;
    rec.stallCause = status === 'stalled' ? this.stallCause : null;
    rec.limitJoint = status === 'stalled' ? this.limitJoint : -1;
    rec.stopTest = status === 'running' ? null : this.stopTest;
    this.status = status;
    if (status !== 'running') return this.noStep(rec);

    // dX in task space (W dX: the rotation part × w), clamped to maxStep along the same direction.
    dX6[3] *= w;
    dX6[4] *= w;
    dX6[5] *= w;
    const dX = rec.dX;
    for (let r = 0; r < m; r++) {
      let s = 0;
      if (chain.planar) for (let c = 0; c < 6; c++) s += S[r * 6 + c] * dX6[c];
      else s = dX6[r]; // spatial: the task rows are the first m of v_x v_y v_z ω_x ω_y ω_z
      dX[r] = s;
    }
    // ‖dX‖ (a spatial chain's position task has dX = G − E: ‖G − E‖ is already formed)
    if (chain.planar || this.hasOrientation) norm2Into(sc, SC_TMP, dX, 0, m);
    else sc[SC_TMP] = posErr;
    const dxn = sc[SC_TMP];
    rec.clamped = dxn > o.maxStep;
    if (rec.clamped) {
      const f = o.maxStep / dxn;
      for (let r = 0; r < m; r++) dX[r] *= f;
    }

    // λ for DLS: fixed, or (variable damping) from σ_min:
    //   λ² = (1 − (σ_min/ε)²) λ_max²  if σ_min < ε, else 0
    let lambda = 0;
    if (o.method === 'dls')
      lambda = o.variableDamping
        ? variableDamping(Sv[k - 1], o.lambda, o.singularRegion)
        : o.lambda * 1;
    // Error-scaled damping: λ² ← λ² · min(1, ‖dX‖/maxStep).
    if (o.method === 'dls' && o.errorScaledDamping) {
      const d = this.damping;
      d[0] = lambda;
      d[1] = dxn;
      d[2] = o.maxStep;
      lambda = errorScaledDampingInto(d)[0];
    }
    this.lambdaBase = lambda;
    this.cap = o.maxJointStep;

    // Solve; with `monotone` (DLS), retry with a 4× smaller trust region while the error rises.
    const dTheta = rec.dTheta,
      trial = this.trial,
      next = this.framesNext;
    const monotone = o.monotone && o.method === 'dls';
    sc[SC_NULL] = 0; // (applyNullSpace writes it when nullSpace is on)
    for (let attempt = 0; ; attempt++) {
      this.solveTask(ws, J, dX, dTheta, rec.filterFactors);
      if (attempt === 0) {
        rec.dThetaRequestedNorm = this.scalars[SC_REQUESTED];
        rec.nullSpaceStep = this.scalars[SC_NULL];
      }
      // (a CCD sweep keeps every joint within its limits itself: no column to lock, no re-solve)
      if (chain.hasLimits && o.method !== 'ccd') this.limitLoop(J, dX, dTheta, rec);
      for (let j = 0; j < n; j++) trial[j] = this.theta[j] + dTheta[j];
      chain.clampToLimits(trial);
      if (!monotone) break;
      computeFrames(chain, trial, next);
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

    // Θ ← Θ + dΘ (clamped into the limits); tracking error ‖J dΘ − dX‖ with the full J.
    for (let j = 0; j < n; j++) this.theta[j] = trial[j];
    if (monotone) {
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
   * Why the iteration makes no progress at this pose: a joint at its limit that the descent
   * direction J_vᵀ(G − E) would push further out; else a singularity, when κ here or since the
   * error last improved exceeds nearSingularKappa; else a local minimum.
   */
  private causeOfStall(J6: Float64Array, frames: Float64Array): StallCause {
    const chain = this.chain,
      n = chain.n,
      eo = 16 * n,
      th = this.theta;
    this.causeJoint = -1;
    if (chain.hasLimits) {
      const ex = this.goalPos[0] - frames[eo + 12],
        ey = this.goalPos[1] - frames[eo + 13],
        ez = this.goalPos[2] - frames[eo + 14];
      for (let j = 0; j < n; j++) {
        const g = J6[j] * ex + J6[n + j] * ey + J6[2 * n + j] * ez;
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

  /** Whether the goal is provably out of reach (computed once per goal, when first asked). */
  private outOfReachNow(): OutOfReach {
    return (this.goalReach ??= outOfReach(this.chain, this.goalPos, this.options.tolerance));
  }

  /** Restarts: remember this attempt's end if it is the best so far. */
  private keepBestAttempt(total: number, posErr: number, oriErr: number, cause: StallCause): void {
    if (!(total < this.bestAttemptError)) return;
    this.bestAttemptError = total;
    this.bestAttemptPos = posErr;
    this.bestAttemptOri = oriErr;
    this.bestAttemptCause = cause;
    this.bestAttemptJoint = this.causeJoint;
    this.bestTheta.set(this.theta);
  }

  /**
   * At the end of the restarts: go back to the best attempt's pose if it beat this one (the solve
   * then ends 'stalled', as that attempt did). Returns whether it did.
   */
  private returnToBestAttempt(total: number): boolean {
    if (!(this.bestAttemptError < total)) return false;
    this.theta.set(this.bestTheta);
    this.framesValid = false;
    this.stallCause = this.bestAttemptCause;
    this.limitJoint = this.bestAttemptJoint;
    this.stopTest = 'no-progress';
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
    // z
    const gain = o.nullSpaceGain;
    if (o.nullSpace === 'home') {
      const home = o.nullSpaceTarget;
      for (let j = 0; j < n; j++) z[j] = gain * (home[j] - th[j]);
    } else {
      jointLimitGradient(z, this.chain, th);
      const g = -gain * this.limitStepScale;
      for (let j = 0; j < n; j++) z[j] *= g;
    }
    // q = (I − J⁺J) z, over the rank r: the σ_i > rcond·σ_max (and > 0), those J⁺ inverts
    const cut = o.rcond * S[0];
    let rank = 0;
    while (rank < k && S[rank] > cut && S[rank] > 0) rank++;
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
   * sqrt(‖G − E‖² + (scale · orientation angle)²) for the end frame in `frames`, into
   * scalars[SC_ERROR]. (Per-step helpers hand doubles back through `scalars`: a double
   * returned from a call that is not inlined is boxed, one allocation per call.)
   */
  private errorAt(frames: Float64Array): void {
    const eo = 16 * this.chain.n,
      g = this.goalPos,
      sc = this.scalars,
      d = this.vec3;
    d[0] = g[0] - frames[eo + 12];
    d[1] = g[1] - frames[eo + 13];
    d[2] = g[2] - frames[eo + 14];
    norm2Into(sc, SC_ERROR, d, 0, 3);
    if (this.hasOrientation) {
      // formed as step() forms its `total`, so that a zero step compares equal
      const rv = this.rotScratch;
      quatFromMat4(this.quatE, frames, eo);
      rotationVectorBetween(rv, 0, this.goalQuat, this.quatE);
      norm2Into(sc, SC_PAIR + 1, rv, 0, 3);
      sc[SC_PAIR] = sc[SC_ERROR];
      sc[SC_PAIR + 1] *= this.chain.scale;
      norm2Into(sc, SC_ERROR, sc, SC_PAIR, 2);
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
          null,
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
      eo = 16 * n;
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
   * The record of the current pose (E, the errors, J, its SVD, κ) without taking a step: Θ,
   * the iteration count and the status stay as they are. For displays after setTheta or a
   * reset, in pause mode.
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
    const back =
      rec.positionError !== undefined &&
      this.restartsDone > 0 &&
      this.bestAttemptError <
        Math.hypot(rec.positionError, rec.orientationError * this.chain.scale);
    const result: IKResult = {
      theta: this.theta.slice(),
      status,
      stallCause: status === 'stalled' ? this.stallCause : null,
      iterations: this.totalIterations,
      restarts: this.restartsDone,
      positionError: back ? this.bestAttemptPos : rec.positionError,
      orientationError: back ? this.bestAttemptOri : rec.orientationError,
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
 * tree's effectors, by name), the several goals are solved together: multi.ts's MultiIKSolver,
 * whose options are MultiIKOptions, and the result is per goal as well (MultiResult).
 */
// (the serial form last: ReturnType<typeof solveIK> is IKResult)
export function solveIK(
  chain: Chain,
  theta0: ArrayLike<number>,
  goals: readonly MultiGoal[],
  options?: MultiIKOptions,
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
  options?: IKOptions | MultiIKOptions,
): IKResult | MultiResult {
  if (Array.isArray(goal))
    return solveMultiIK(chain, theta0, goal as readonly MultiGoal[], options as MultiIKOptions);
  const solver = new IKSolver(chain, theta0, options as IKOptions);
  solver.setGoal(goal as IKGoal);
  return solver.solve();
}

export type { IKMethod, IKOptions, ResolvedIKOptions };

/**
 * The IK model of every page: one for the playground, one per lesson figure, and the build's
 * first numbers of the lessons. Pure TypeScript (no DOM, no three.js).
 *
 * It holds the chain, Θ, the goal, the method and its options (λ, the largest ‖dX‖, the
 * tolerance, the safeguards), the mode and the compare arm, and it runs the solver. Data flows
 * one way:
 *
 *   input (drag, key, slider, URL, console) → a setter → step() in the frame loop
 *     → one immutable IKState per change → subscribers (scene, widgets, URL, window.ik)
 *
 * Nothing on screen is computed anywhere else: the state carries the solver's record at the
 * current Θ (E, the errors, J, σ, κ), the step the next iteration would take (the record's dX,
 * dΘ, φᵢ, λ and tracking error), the last step actually taken, and the compare arm's state.
 *
 * The default iteration is the lecture's (LECTURE_ITERATION): with damping off, dΘ = J⁺dX and
 * nothing else, so the blow-up near a singularity shows. The safeguards are named toggles.
 *
 * Two goal forms, the solver's (GoalForm): 'one', the lecture's goal G of a serial chain's end
 * (setGoal, setOrientation: the playground's chains and the lessons); and 'several', one goal per
 * effector (setEffectorGoal, pin, pins first: every tree, and any chain on the character page).
 * A serial chain is a tree with one effector, so both run the same solver, state and widgets;
 * state().effectors lists every effector's goal and how it stands in either form.
 */
import { defaultStart } from './startPose.ts';
import {
  Chain,
  inPlane,
  IKSolver,
  type IKMethod,
  type IKOptions,
  type IKStatus,
  type IterationRecord,
  type Safeguard,
  type StallCause,
  type StopTest,
  SAFEGUARD_INFO,
  cloneRecord,
  safeguardOptions,
  computeFrames,
  jacobianFromFrames,
  type OutOfReach,
  goalLimit,
  outOfReach,
  type Quat,
  type Vec3,
  type GoalForm,
  type GoalStatus,
  type MultiGoal,
  pinGoal,
  taskRows,
} from '../solver/index.ts';
import {
  type CompareSetting,
  LAMBDA_MAX_FACTOR,
  MAX_STEP_RANGE,
  type Mode,
  PAGE_MAX_ITERATIONS,
  SettingError,
  checkBoolean,
  checkCompare,
  checkMethod,
  checkMode,
  checkNumber,
  checkSafeguards,
  checkVector,
  defaultLambda,
  defaultTolerance,
  ghostMethod,
  shown,
} from './options.ts';

/** The step an iteration actually took (a copy: it stays as it was until the next step). */
export interface StepTaken {
  readonly iteration: number;
  readonly dX: Float64Array;
  readonly dTheta: Float64Array;
  readonly dThetaNorm: number;
  /** ‖dΘ‖ the method asked for before the trust region (the joint speed that blows up). */
  readonly dThetaRequestedNorm: number;
  readonly trackingError: number;
  /** λ the step used (0 for pinv and transpose). */
  readonly lambda: number;
  readonly clamped: boolean;
  readonly rejectedSteps: number;
  readonly lockedJoints: number;
}

/** One arm's solver state: Θ, its frames and record, how its solve stands, its last step. */
export interface ArmState {
  readonly method: IKMethod;
  /** λ set for this arm (λ_max with variable damping); 0 for methods without λ. */
  readonly lambda: number;
  readonly theta: Float64Array;
  /** T_1 … T_n and the effectors' frames (a serial chain's end), column-major 4×4 each (computeFrames). */
  readonly frames: Float64Array;
  /** The geometric Jacobian at Θ: 6 rows per effector (6×n for a serial chain), stacked. */
  readonly J6: Float64Array;
  /**
   * The solver's record at Θ: E, ‖G − E‖, J, σ, U, V, κ at this pose, the status its next
   * iteration reports, and the step it would take (dX, dΘ, φᵢ, λ used, tracking error; zero
   * when the solve has ended). With no goal, evaluated with G = E.
   */
  readonly record: IterationRecord;
  readonly status: IKStatus | 'running';
  readonly stallCause: StallCause | null;
  /** The joint held at its limit (stallCause 'joint-limit'), 0-based, else −1. */
  readonly limitJoint: number;
  readonly stopTest: StopTest | null;
  /** Updates of Θ for this goal, over every attempt, and the restarts made. */
  readonly iterations: number;
  readonly restarts: number;
  readonly lastStep: StepTaken | null;
  /**
   * The solver's error, when a step threw (a defect: it should never): the arm then stops, the
   * page keeps its last good pose, and a new goal, pose or setting starts it again. Else null.
   */
  readonly error: string | null;
}

/** One effector's goal and how it stands (a serial chain has one effector, 'end'). */
export interface EffectorState {
  readonly name: string;
  /** E_e, where the effector is now. */
  readonly position: [number, number, number];
  /** G_e, its goal (a figure without a goal: where the effector is). */
  readonly goal: [number, number, number];
  /** The goal's orientation [x, y, z, w] (a pinned goal's, an orientation goal's), or null. */
  readonly orientation: Quat | null;
  /** Whether the goal is pinned: held at the effector's pose where it was pinned ('several' form). */
  readonly pinned: boolean;
  /** ‖G_e − E_e‖, and the orientation angle (rad; 0 without an orientation goal). */
  readonly error: number;
  readonly angle: number;
  readonly status: GoalStatus;
  /** Provably out of reach (the record's beyondReach), and which test proves it ('no' when none). */
  readonly beyondReach: boolean;
  readonly reach: OutOfReach;
}

/** An effector as the pages' console contracts give it (ik.state().effectors): plain arrays. */
export function effectorContract(e: EffectorState): {
  name: string;
  position: number[];
  goal: number[];
  error: number;
  status: GoalStatus;
  pinned: boolean;
} {
  return {
    name: e.name,
    position: [...e.position],
    goal: [...e.goal],
    error: e.error,
    status: e.status,
    pinned: e.pinned,
  };
}

export interface IKState extends ArmState {
  /** λ as set (λ_max with variable damping), whatever the method: the slider's value. */
  readonly lambda: number;
  /** Increases with every published state. */
  readonly version: number;
  readonly chain: Chain;
  /** The chain's key: a preset key (planar2, snake-20, …) or 'custom'. */
  readonly chainKey: string;
  /** The start pose: reset() returns to it. */
  readonly start: Float64Array;
  /** G (world), or null for a figure without a goal. */
  readonly goal: Float64Array | null;
  /** The goal's orientation [x, y, z, w] (spatial chains), or null. */
  readonly orientation: Quat | null;
  /** The largest ‖dX‖ per iteration (task units), and the tolerance on ‖G − E‖. */
  readonly maxStep: number;
  readonly tolerance: number;
  /** The safeguards set on (whether or not they act on this method; see SAFEGUARD_INFO). */
  readonly safeguards: readonly Safeguard[];
  /** Solver options beyond the settings (a lesson figure's null-space objective, its row weight). */
  readonly extras: SolverExtras;
  /** Whether the goal is provably out of reach (task.ts), and why. */
  readonly outOfReach: OutOfReach;
  readonly mode: Mode;
  readonly compare: CompareSetting;
  /** The compare arm (toward the same goal, from the same start), or null. */
  readonly ghost: ArmState | null;
  /** 'one' (the goal G: setGoal) or 'several' (a goal per effector: setEffectorGoal, pin). */
  readonly form: GoalForm;
  /** Every effector's goal and how it stands, in the chain's effector order. */
  readonly effectors: readonly EffectorState[];
  /** The goals in the order of J's row blocks, with their rows (task.ts: 2, 3 or 6). */
  readonly rowBlocks: readonly { readonly name: string; readonly rows: number }[];
  /** Pins first ('several' form): pinned goals at priority 1, the others at 2 (the task-priority solve). */
  readonly pinsFirst: boolean;
  /** A goal with an orientation is reached when its angle is below this too (rad). */
  readonly orientationTolerance: number;
}

export interface IKModelInit {
  chain: Chain;
  chainKey: string;
  /** The start pose (default: defaultStart, DEFAULT_START_ANGLE at every joint, clamped into the limits). */
  theta?: ArrayLike<number>;
  goal?: ArrayLike<number> | null;
  orientation?: ArrayLike<number> | null;
  method?: IKMethod;
  lambda?: number;
  maxStep?: number;
  tolerance?: number;
  safeguards?: readonly Safeguard[];
  compare?: CompareSetting;
  mode?: Mode;
  maxIterations?: number;
  /** Solver options beyond the pages' settings, fixed for the model's life (a lesson figure's null-space objective, its row weight). */
  extras?: SolverExtras;
  /**
   * The goal form (default: 'several' for a tree, 'one' otherwise; a tree is always 'several').
   * In 'several' form every effector's goal starts where the effector is, and `goal` and
   * `orientation` are not taken.
   */
  form?: GoalForm;
}

/**
 * The solver options a lesson figure may add to the pages' settings: a secondary task in the
 * null space (nullSpace, its gain and home pose) and the weight of the angular rows. The
 * model's arms, its previews and every replay of its path use them.
 */
export type SolverExtras = Readonly<
  Pick<IKOptions, 'nullSpace' | 'nullSpaceGain' | 'nullSpaceTarget' | 'orientationWeight'>
>;

type Listener = (state: IKState) => void;
type IterationListener = (main: IterationRecord, ghost: IterationRecord | null) => void;

/** One arm: the solver that moves, its mirror for previews, and its last step. */
class Arm {
  readonly solver: IKSolver;
  private readonly probe: IKSolver;
  private readonly frames: Float64Array;
  private readonly J6: Float64Array;
  /** The last step taken, kept in buffers of its own (no allocation per iteration). */
  private readonly last: {
    iteration: number;
    dX: Float64Array;
    dTheta: Float64Array;
    dThetaNorm: number;
    dThetaRequestedNorm: number;
    trackingError: number;
    lambda: number;
    clamped: boolean;
    rejectedSteps: number;
    lockedJoints: number;
    m: number;
  };
  private hasLast = false;
  /** The message of the error a step threw (the arm has stopped), or null. */
  private failure: string | null = null;

  constructor(
    readonly chain: Chain,
    theta: ArrayLike<number>,
    options: IKOptions,
  ) {
    this.solver = new IKSolver(chain, theta, options);
    this.probe = new IKSolver(chain, theta, options);
    this.frames = new Float64Array(16 * chain.frameCount);
    this.J6 = new Float64Array(6 * chain.effectors.count * chain.n);
    this.last = {
      iteration: 0,
      dX: new Float64Array(6 * chain.effectors.count),
      dTheta: new Float64Array(chain.n),
      dThetaNorm: 0,
      dThetaRequestedNorm: 0,
      trackingError: 0,
      lambda: 0,
      clamped: false,
      rejectedSteps: 0,
      lockedJoints: 0,
      m: 0,
    };
  }

  get method(): IKMethod {
    return this.solver.options.method;
  }
  get running(): boolean {
    return this.failure === null && this.solver.currentStatus === 'running';
  }

  /** A new pose: the last step is gone, and a stopped arm may run again. */
  forgetStep(): void {
    this.hasLast = false;
    this.failure = null;
  }

  /** A new goal or new options: a stopped arm may run again. */
  clearFailure(): void {
    this.failure = null;
  }

  /**
   * One iteration; keeps the step if one was taken. A solver error stops the arm (running is
   * false) with its message, instead of throwing at every frame: the page survives it.
   */
  step(): IterationRecord {
    if (this.failure !== null) return this.solver.record;
    let r: IterationRecord;
    try {
      r = this.solver.step();
    } catch (e) {
      this.failure = e instanceof Error ? e.message : String(e);
      return this.solver.record;
    }
    if (r.status === 'running' && !r.restarted) {
      const l = this.last;
      l.iteration = r.iteration;
      l.m = r.m;
      l.dX.fill(0);
      l.dX.set(r.dX);
      l.dTheta.set(r.dTheta);
      l.dThetaNorm = r.dThetaNorm;
      l.dThetaRequestedNorm = r.dThetaRequestedNorm;
      l.trackingError = r.trackingError;
      l.lambda = r.lambda;
      l.clamped = r.clamped;
      l.rejectedSteps = r.rejectedSteps;
      l.lockedJoints = r.lockedJoints;
      this.hasLast = true;
    } else if (r.restarted) this.hasLast = false;
    return r;
  }

  /** The arm's state now: the mirror takes the next step, so the record is at Θ with that step. */
  state(): ArmState {
    const s = this.solver;
    let rec: IterationRecord;
    try {
      rec = cloneRecord(this.failure === null ? this.probe.mirror(s).step() : s.record);
    } catch (e) {
      this.failure = e instanceof Error ? e.message : String(e);
      rec = cloneRecord(s.record);
    }
    rec.theta = s.theta.slice();
    computeFrames(this.chain, s.theta, this.frames);
    jacobianFromFrames(this.chain, this.frames, this.J6);
    const l = this.last;
    return Object.freeze({
      method: s.options.method,
      lambda: s.options.method === 'dls' ? s.options.lambda : 0,
      theta: s.theta.slice(),
      frames: this.frames.slice(),
      J6: this.J6.slice(),
      record: rec,
      status: rec.status,
      stallCause: rec.stallCause,
      limitJoint: rec.limitJoint,
      stopTest: rec.stopTest,
      iterations: s.totalUpdates,
      restarts: rec.restarts,
      error: this.failure,
      lastStep: this.hasLast
        ? Object.freeze({
            iteration: l.iteration,
            dX: l.dX.slice(0, l.m),
            dTheta: l.dTheta.slice(),
            dThetaNorm: l.dThetaNorm,
            dThetaRequestedNorm: l.dThetaRequestedNorm,
            trackingError: l.trackingError,
            lambda: l.lambda,
            clamped: l.clamped,
            rejectedSteps: l.rejectedSteps,
            lockedJoints: l.lockedJoints,
          })
        : null,
    });
  }
}

/** Goals farther out than this × the chain's reach (limited travel included; at least 1), and poses beyond this (rad), are refused. */
export const MAX_COORDINATE_FACTOR = 1e3;

/** The largest |G_i| the model takes for a chain (checkGoal); the URL reader refuses a goal beyond it up front. */
export function maxGoalCoordinate(chain: Chain): number {
  // the page's own bound, within the solver's supported range of goals (task.ts goalLimit)
  return Math.min(MAX_COORDINATE_FACTOR * Math.max(1, chain.finiteReach), goalLimit(chain));
}

/** Why CCD (and a CCD compare arm) refuses a chain with mimic joints. */
const CCD_MIMIC =
  'CCD turns one joint at a time, and a mimic joint follows another: choose DLS, the pseudoinverse, SDLS or the transpose first';

export class IKModel {
  private chainNow: Chain;
  private key: string;
  private startPose: Float64Array;
  private goalPos: Vec3 | null;
  private goalQuat: Quat | null;
  private methodNow: IKMethod;
  private lambdaNow: number;
  private maxStepNow: number;
  private toleranceNow: number;
  private safeguardsNow: Safeguard[];
  private compareNow: CompareSetting;
  private modeNow: Mode;
  private readonly maxIterations: number | undefined;
  private readonly extras: SolverExtras;
  /** The goal form asked for (a tree is 'several' whatever it says), and the form now. */
  private readonly formAsked: GoalForm | undefined;
  private formNow: GoalForm = 'one';
  /** 'several' form: each effector's goal and whether it is pinned; pins first. */
  private effectorGoals: { position: Vec3; orientation: Quat | null }[] = [];
  private pinned: boolean[] = [];
  private pinsFirstNow = false;
  private main!: Arm;
  private ghost: Arm | null = null;
  private current!: IKState;
  private version = 0;
  private readonly listeners = new Set<Listener>();
  private readonly iterationListeners = new Set<IterationListener>();

  constructor(init: IKModelInit) {
    this.maxIterations = init.maxIterations;
    this.extras = Object.freeze({ ...(init.extras ?? {}) });
    this.formAsked = init.form === undefined ? undefined : checkForm(init.form);
    this.chainNow = checkChain(init.chain);
    this.formNow = this.formFor(this.chainNow);
    this.key = checkChainKey(init.chainKey);
    this.methodNow = checkMethod(init.method ?? 'dls');
    this.lambdaNow = this.checkLambda(init.lambda ?? defaultLambda(init.chain));
    this.maxStepNow = this.checkMaxStep(init.maxStep ?? init.chain.scale);
    this.toleranceNow = this.checkTolerance(init.tolerance ?? defaultTolerance(init.chain));
    this.safeguardsNow = checkSafeguards([...(init.safeguards ?? [])]);
    this.compareNow = checkCompare(init.compare ?? 'off');
    this.modeNow = checkMode(init.mode ?? 'live');
    this.startPose = this.checkTheta(init.theta ?? defaultStart(init.chain), 'theta', true);
    const several = this.formNow === 'several';
    this.checkMethodForm(this.methodNow, 'method');
    const gm = ghostMethod(this.compareNow, this.methodNow);
    if (gm !== null) this.checkMethodForm(gm, 'compare');
    this.goalPos = init.goal == null || several ? null : this.checkGoal(init.goal);
    this.goalQuat =
      init.orientation == null || several ? null : this.checkOrientation(init.orientation);
    this.goalsAtEffectors(this.startPose);
    this.rebuild(this.startPose);
  }

  // ------------------------------------------------------------------ reading

  /** The current state (immutable; a new object after every change). */
  state(): IKState {
    return this.current;
  }

  /** Called with every new state; returns an unsubscribe function. */
  subscribe(cb: Listener): () => void {
    // checked here: a non-function would throw later, inside publish(), on every change
    checkFunction(cb, 'listener');
    this.listeners.add(cb);
    return () => this.listeners.delete(cb);
  }

  /** Called after every iteration step() takes, with the solvers' records (valid during the call only). */
  subscribeIterations(cb: IterationListener): () => void {
    checkFunction(cb, 'listener');
    this.iterationListeners.add(cb);
    return () => this.iterationListeners.delete(cb);
  }

  get chain(): Chain {
    return this.chainNow;
  }
  /** The method the main arm iterates with. */
  get method(): IKMethod {
    return this.main.method;
  }
  get mode(): Mode {
    return this.modeNow;
  }
  get form(): GoalForm {
    return this.formNow;
  }

  /** Whether there is a goal to step toward: G ('one' form), or the effectors' goals ('several'). */
  private get hasGoals(): boolean {
    return this.formNow === 'several' || this.goalPos !== null;
  }

  /** Whether the frame loop should call step(): live mode, a goal, and an arm still iterating. */
  wantsStep(): boolean {
    return (
      this.modeNow === 'live' &&
      this.hasGoals &&
      (this.main.running || (this.ghost?.running ?? false))
    );
  }

  /** Whether the main arm still iterates (the goals not met, no stop test passed). */
  get running(): boolean {
    return this.hasGoals && this.main.running;
  }

  // ------------------------------------------------------------------ setters (each checks, then publishes; on error nothing changes)

  /** A new chain, from `theta` (default defaultStart) toward `goal` (default: none). */
  setChain(
    chain: Chain,
    chainKey: string,
    theta?: ArrayLike<number>,
    goal?: ArrayLike<number> | null,
  ): void {
    checkChain(chain);
    checkChainKey(chainKey);
    const prev = this.chainNow;
    this.chainNow = chain;
    try {
      const form = this.formFor(chain);
      if (form === 'several' && this.methodNow === 'ccd')
        throw new SettingError(
          'chain',
          `${chain.name} has a goal per effector, which CCD (one end toward one goal) does not solve: choose DLS, the pseudoinverse, SDLS or the transpose first`,
        );
      if (chain.coupled && (this.methodNow === 'ccd' || this.compareNow === 'ccd'))
        throw new SettingError('chain', `${chain.name}: ${CCD_MIMIC}`);
      if (form === 'several' && ghostMethod(this.compareNow, this.methodNow) === 'ccd')
        throw new SettingError(
          'chain',
          `${chain.name} has a goal per effector, which the CCD compare arm does not solve: choose another compare method first`,
        );
      const start = this.checkTheta(theta ?? defaultStart(chain), 'theta', true);
      if (form === 'several' && goal != null)
        throw new SettingError(
          'goal',
          'in the several-goal form every effector has a goal, at first where it is: move one with setEffectorGoal(name, [x, y, z])',
        );
      const g = goal == null ? null : this.checkGoal(goal);
      this.key = chainKey;
      this.startPose = start;
      this.goalPos = g;
      this.formNow = form;
      if (chain.planar || form === 'several') this.goalQuat = null;
      if (form === 'one') this.pinsFirstNow = false;
      this.goalsAtEffectors(start);
      this.lambdaNow = defaultLambda(chain);
      this.maxStepNow = chain.scale;
      this.toleranceNow = defaultTolerance(chain);
    } catch (e) {
      this.chainNow = prev;
      throw e;
    }
    this.rebuild(this.startPose);
  }

  setTheta(theta: ArrayLike<number>): void {
    const t = this.checkTheta(theta, 'theta', false);
    this.main.solver.setTheta(t);
    this.ghost?.solver.setTheta(t);
    this.main.forgetStep();
    this.ghost?.forgetStep();
    this.publish();
  }

  /** The pose reset() returns to (checked and clamped into the limits). */
  setStart(theta: ArrayLike<number>): void {
    this.startPose = this.checkTheta(theta, 'theta', true);
    this.publish();
  }

  /** G (world); a planar chain's goal is kept in its plane. ('one' form: a tree's goals are set by setEffectorGoal.) */
  setGoal(goal: ArrayLike<number>): void {
    this.checkOneForm('goal');
    this.goalPos = this.checkGoal(goal);
    this.applyGoal();
    this.publish();
  }

  /** The goal's orientation [x, y, z, w] (spatial chains), or null for a position goal. */
  setOrientation(q: ArrayLike<number> | null): void {
    this.checkOneForm('orientation');
    if (q !== null && this.chainNow.planar)
      throw new SettingError(
        'orientation',
        'a planar chain’s orientation is its angle in the plane; orientation goals are for spatial chains',
      );
    this.goalQuat = q === null ? null : this.checkOrientation(q);
    this.applyGoal();
    this.publish();
  }

  /**
   * Effector `name`'s goal G_e (world; a drag). A pinned goal is unpinned first (a position goal
   * then). In the 'one' form the end effector's name sets G (setGoal).
   */
  setEffectorGoal(name: string, p: ArrayLike<number>): void {
    const e = this.effectorIndex(name);
    if (this.formNow === 'one') {
      this.setGoal(p);
      return;
    }
    const g = this.checkGoal(p, `goals.${name}`);
    if (this.pinned[e]) {
      this.pinned[e] = false;
      this.effectorGoals[e] = { position: g, orientation: null };
      this.applyGoal();
    } else {
      this.effectorGoals[e].position = g;
      // the goals are set in effector order: goal e is effector e's (allocation-free, a drag)
      this.main.solver.setGoalPosition(e, g[0], g[1], g[2]);
      this.ghost?.solver.setGoalPosition(e, g[0], g[1], g[2]);
      this.main.forgetStep();
      this.ghost?.forgetStep();
    }
    this.publish();
  }

  /**
   * Pin effector `name` (its goal becomes its pose now, position and orientation: pinGoal, held
   * while the other goals move) or unpin it (a position goal where its goal was). 'several' form.
   */
  pin(name: string, on: boolean): void {
    const e = this.effectorIndex(name);
    checkBoolean(on, 'on');
    this.checkSeveralForm('pinned');
    const goals = this.effectorGoals.map((g) => ({ ...g })),
      pinned = this.pinned.slice();
    this.tryChange(
      'pinned',
      () => {
        if (on) this.pinAt(this.pinned.map((p, i) => i === e));
        else {
          this.pinned[e] = false;
          this.effectorGoals[e].orientation = null;
        }
        this.applyGoal();
      },
      () => {
        this.effectorGoals = goals;
        this.pinned = pinned;
      },
    );
    this.publish();
  }

  /** Pin the effectors flagged: each goal at its effector's pose now (pinGoal). */
  private pinAt(flags: readonly boolean[]): void {
    const names = this.chainNow.effectors.names;
    flags.forEach((on, e) => {
      if (!on) return;
      const g = pinGoal(this.chainNow, this.main.solver.theta, names[e]);
      this.pinned[e] = true;
      this.effectorGoals[e] = {
        position: [g.position[0], g.position[1], g.position[2]],
        orientation: g.orientation as Quat,
      };
    });
  }

  /** Pins first, a named safeguard ('several' form): pinned goals at priority 1, the others at 2. */
  setPinsFirst(on: boolean): void {
    checkBoolean(on, 'pinsFirst');
    this.checkSeveralForm('pinsFirst');
    const prev = this.pinsFirstNow;
    this.tryChange(
      'pinsFirst',
      () => {
        this.pinsFirstNow = on;
        this.applyGoal();
      },
      () => {
        this.pinsFirstNow = prev;
      },
    );
    this.publish();
  }

  /**
   * 'several' form: Θ (when given), then every goal onto its effector, so that the IK holds the
   * pose until a goal moves; the pinned ones re-pinned at their new pose (keepPins), or unpinned.
   */
  goalsToEffectors(keepPins: boolean, theta?: ArrayLike<number>): void {
    this.checkSeveralForm('goals');
    checkBoolean(keepPins, 'keepPins');
    const t = theta === undefined ? null : this.checkTheta(theta, 'theta', false);
    const pins = keepPins ? this.pinned.slice() : null;
    if (t) {
      this.main.solver.setTheta(t);
      this.ghost?.solver.setTheta(t);
      this.main.forgetStep();
      this.ghost?.forgetStep();
    }
    this.goalsAtEffectors(this.main.solver.theta);
    if (pins) this.pinAt(pins);
    this.applyGoal();
    this.publish();
  }

  /**
   * 'several' form: every effector's goal at once (a loaded pose): a pinned one with its
   * orientation. Checked as a whole first (a SettingError naming goals.<name>); then applied.
   */
  setEffectorGoals(
    goals: readonly {
      position: ArrayLike<number>;
      orientation?: ArrayLike<number> | null;
      pinned?: boolean;
    }[],
  ): void {
    this.checkSeveralForm('goals');
    const names = this.chainNow.effectors.names;
    if (!Array.isArray(goals) || goals.length !== names.length)
      throw new SettingError(
        'goals',
        `expected ${names.length} goals, one per effector in order (${names.join(', ')})`,
      );
    const next = goals.map((g, e) => {
      const field = `goals.${names[e]}`;
      const pinned = g.pinned === undefined ? false : checkBoolean(g.pinned, `${field}.pinned`);
      const orientation =
        g.orientation == null ? null : this.checkOrientation(g.orientation, `${field}.orientation`);
      if (pinned && !orientation)
        throw new SettingError(
          `${field}.orientation`,
          'a pinned goal holds its orientation: give its quaternion x, y, z, w',
        );
      return { position: this.checkGoal(g.position, `${field}.position`), orientation, pinned };
    });
    const goalsBefore = this.effectorGoals,
      pinnedBefore = this.pinned;
    this.tryChange(
      'goals',
      () => {
        this.effectorGoals = next.map((g) => ({
          position: g.position,
          orientation: g.orientation,
        }));
        this.pinned = next.map((g) => g.pinned);
        this.applyGoal();
      },
      () => {
        this.effectorGoals = goalsBefore;
        this.pinned = pinnedBefore;
      },
    );
    this.publish();
  }

  setMethod(method: IKMethod): void {
    const m = checkMethod(method),
      prev = this.methodNow;
    this.checkMethodForm(m, 'method');
    this.tryChange(
      'method',
      () => {
        this.methodNow = m;
        this.reconfigure();
      },
      () => {
        this.methodNow = prev;
      },
    );
  }

  /** λ (λ_max with variable damping), absolute. */
  setLambda(lambda: number): void {
    this.lambdaNow = this.checkLambda(lambda);
    this.reconfigure();
  }

  /** The largest ‖dX‖ per iteration, in task units. */
  setMaxStep(maxStep: number): void {
    this.maxStepNow = this.checkMaxStep(maxStep);
    this.reconfigure();
  }

  setTolerance(tolerance: number): void {
    this.toleranceNow = this.checkTolerance(tolerance);
    this.reconfigure();
  }

  setSafeguards(list: readonly Safeguard[]): void {
    // checked as given (checkSafeguards copies it): spreading first threw a TypeError on null
    // and split a string into letters
    this.safeguardsNow = checkSafeguards(list);
    this.reconfigure();
  }

  setSafeguard(name: Safeguard, on: boolean): void {
    checkSafeguards([name], 'safeguard');
    checkBoolean(on, 'on');
    const set = new Set(this.safeguardsNow);
    if (on) set.add(name);
    else set.delete(name);
    this.setSafeguards([...set]);
  }

  setCompare(compare: CompareSetting): void {
    const c = checkCompare(compare),
      prev = this.compareNow;
    if (c === prev) return;
    const gm = ghostMethod(c, this.methodNow);
    if (gm !== null) this.checkMethodForm(gm, 'compare');
    this.tryChange(
      'compare',
      () => {
        this.compareNow = c;
        this.ensureGhost();
        this.publish();
      },
      () => {
        this.compareNow = prev;
        this.ghost = null;
      },
    );
  }

  setMode(mode: Mode): void {
    this.modeNow = checkMode(mode);
    this.publish();
  }

  /** Both arms back to the start pose (the goal stays). */
  reset(): void {
    this.main.solver.setTheta(this.startPose);
    this.ghost?.solver.setTheta(this.startPose);
    this.main.forgetStep();
    this.ghost?.forgetStep();
    this.publish();
  }

  /**
   * Up to `count` iterations of each arm that still iterates (within `budgetMs` when given);
   * publishes once. Returns the iterations taken by the main arm.
   */
  step(count = 1, budgetMs = Infinity, now: () => number = defaultNow): number {
    // checked, not coerced: NaN took no step and "5" took five, both silently
    if (typeof count !== 'number' || !Number.isSafeInteger(count) || count < 0)
      throw new SettingError(
        'count',
        `expected a whole number of iterations, 0 or more (got ${shown(count)})`,
      );
    if (typeof budgetMs !== 'number' || Number.isNaN(budgetMs) || budgetMs < 0)
      throw new SettingError(
        'budgetMs',
        `expected a number of milliseconds, 0 or more, or Infinity (got ${shown(budgetMs)})`,
      );
    checkFunction(now, 'now');
    if (!this.hasGoals) return 0;
    const t0 = budgetMs < Infinity ? now() : 0;
    let taken = 0,
      any = false;
    for (let i = 0; i < count; i++) {
      const mainRunning = this.main.running,
        ghostRunning = this.ghost?.running ?? false;
      if (i > 0 && !mainRunning && !ghostRunning) break;
      const a = mainRunning || i === 0 ? this.main.step() : null;
      const b = this.ghost && (ghostRunning || i === 0) ? this.ghost.step() : null;
      if (a && a.status === 'running') taken++;
      any = true;
      if (this.iterationListeners.size && (a?.status === 'running' || b?.status === 'running')) {
        for (const cb of this.iterationListeners) cb(a ?? this.main.solver.record, b);
      }
      if (budgetMs < Infinity && now() - t0 >= budgetMs) break;
    }
    if (any) this.publish();
    return taken;
  }

  // ------------------------------------------------------------------ internals

  private checkTheta(theta: ArrayLike<number>, field: string, clamp: boolean): Float64Array {
    const n = this.chainNow.n;
    const t = Float64Array.from(checkVector(theta, [n], field));
    for (let j = 0; j < n; j++)
      if (Math.abs(t[j]) > MAX_COORDINATE_FACTOR)
        throw new SettingError(
          `${field}[${j}]`,
          `expected a joint value within ±${MAX_COORDINATE_FACTOR} (got ${t[j]})`,
        );
    return clamp ? this.chainNow.clampToLimits(t) : t;
  }

  private checkGoal(goal: ArrayLike<number>, field = 'goal'): Vec3 {
    // x, y suffice for a planar chain (its plane is z = 0 in world, then projected); 3 otherwise
    const v = checkVector(goal, this.chainNow.planar ? [2, 3] : [3], field);
    const len = v.length;
    const lim = maxGoalCoordinate(this.chainNow);
    v.forEach((x, i) => {
      if (Math.abs(x) > lim)
        throw new SettingError(`${field}[${i}]`, `expected a coordinate within ±${lim} (got ${x})`);
    });
    // a planar chain's goal in its plane (x, y given: in world z = 0, then projected)
    return inPlane(this.chainNow, len === 2 ? [v[0], v[1], 0] : v);
  }

  private checkOrientation(q: ArrayLike<number>, field = 'orientation'): Quat {
    const v = checkVector(q, [4], field);
    const len = Math.hypot(v[0], v[1], v[2], v[3]);
    if (!(len > 1e-9)) throw new SettingError(field, 'expected a non-zero quaternion x, y, z, w');
    return [v[0] / len, v[1] / len, v[2] / len, v[3] / len];
  }

  private checkLambda(l: number): number {
    return checkNumber(l, 'lambda', 0, LAMBDA_MAX_FACTOR * this.chainNow.scale);
  }

  private checkMaxStep(s: number): number {
    return checkNumber(
      s,
      'maxStep',
      MAX_STEP_RANGE[0] * this.chainNow.scale,
      MAX_STEP_RANGE[1] * this.chainNow.scale * 1.000001,
    );
  }

  private checkTolerance(t: number): number {
    return checkNumber(
      t,
      'tolerance',
      1e-14 * Math.max(1, this.chainNow.scale),
      0.1 * this.chainNow.scale,
    );
  }

  /**
   * A change the solver may refuse (a method a goal set cannot take: CCD on several goals, the
   * transpose or SDLS with pins first): on a refusal the change is undone and the solver put
   * back as it was, and a SettingError naming `field` is thrown. Nothing is lost.
   */
  private tryChange(field: string, change: () => void, undo: () => void): void {
    try {
      change();
    } catch (e) {
      undo();
      this.main.solver.setOptions(this.optionsFor(this.methodNow));
      this.ensureGhost();
      this.applyGoal();
      throw e instanceof SettingError
        ? e
        : new SettingError(field, e instanceof Error ? e.message : String(e));
    }
  }

  /** CCD turns one serial end toward one goal: refused for the several-goal form, naming `field`. */
  private checkMethodForm(method: IKMethod, field: string): void {
    if (method === 'ccd' && this.formNow === 'several')
      throw new SettingError(
        field,
        'CCD turns one end toward one goal; a goal per effector is solved by DLS, the pseudoinverse, SDLS or the transpose',
      );
    if (method === 'ccd' && this.chainNow.coupled)
      throw new SettingError(field, `${this.chainNow.name}: ${CCD_MIMIC}`);
  }

  /** The form a chain takes: a tree's is 'several'; else the one asked for ('one' by default). */
  private formFor(chain: Chain): GoalForm {
    return chain.isTree ? 'several' : (this.formAsked ?? 'one');
  }

  private effectorIndex(name: string): number {
    const e = typeof name === 'string' ? this.chainNow.effectorIndex(name) : -1;
    if (e < 0)
      throw new SettingError(
        'effector',
        `expected an effector of ${this.chainNow.name}: ${this.chainNow.effectors.names.join(', ')} (got ${shown(name)})`,
      );
    return e;
  }

  private checkOneForm(field: string): void {
    if (this.formNow === 'several')
      throw new SettingError(
        field,
        `this model has a goal per effector (${this.chainNow.effectors.names.join(', ')}): move one with setEffectorGoal(name, [x, y, z]), pin one with pin(name, true)`,
      );
  }

  private checkSeveralForm(field: string): void {
    if (this.formNow === 'one')
      throw new SettingError(
        field,
        'pins are for the several-goal form (a goal per effector: a tree, or the character page); this model has the one goal G',
      );
  }

  /** 'several' form: every goal where its effector is at Θ, nothing pinned. */
  private goalsAtEffectors(theta: ArrayLike<number>): void {
    const chain = this.chainNow,
      M = chain.effectors.count;
    if (this.formNow === 'one') {
      this.effectorGoals = [];
      this.pinned = [];
      return;
    }
    const f = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount));
    this.effectorGoals = Array.from({ length: M }, (_, e) => {
      const o = 16 * (chain.jointCount + e);
      return { position: [f[o + 12], f[o + 13], f[o + 14]] as Vec3, orientation: null };
    });
    this.pinned = new Array<boolean>(M).fill(false);
  }

  /** 'several' form: the solver's goal set, in effector order, with the pins-first priorities. */
  goalSet(): MultiGoal[] {
    const names = this.chainNow.effectors.names;
    return this.effectorGoals.map((g, e) => ({
      effector: names[e],
      position: g.position,
      ...(g.orientation ? { orientation: g.orientation } : {}),
      ...(this.pinsFirstNow ? { priority: this.pinned[e] ? 1 : 2 } : {}),
    }));
  }

  /** The solver options of an arm running `method`. */
  private optionsFor(method: IKMethod): IKOptions {
    const o = solverOptions({
      method,
      lambda: this.lambdaNow,
      maxStep: this.maxStepNow,
      tolerance: this.toleranceNow,
      safeguards: this.safeguardsNow,
      maxIterations: this.maxIterations,
      extras: this.extras,
    });
    // several goals: the solver's own cap for the form, unless one was asked for
    if (this.formNow === 'several' && this.maxIterations === undefined) delete o.maxIterations;
    return o;
  }

  private rebuild(theta: Float64Array): void {
    this.main = new Arm(this.chainNow, theta, this.optionsFor(this.methodNow));
    // several goals step as solve() does (DLS by the normal equations, no SVD a step); the
    // state's record is the probe's, which takes the SVD of the pose shown
    this.main.solver.leanSteps = this.formNow === 'several';
    this.ghost = null;
    this.ensureGhost(theta);
    this.applyGoal();
    this.publish();
  }

  /** The compare arm as the setting says: made, reconfigured, or removed. */
  private ensureGhost(theta: ArrayLike<number> = this.main.solver.theta): void {
    const gm = ghostMethod(this.compareNow, this.methodNow);
    if (gm === null) {
      this.ghost = null;
      return;
    }
    if (this.ghost) {
      this.ghost.solver.setOptions(this.optionsFor(gm));
      return;
    }
    this.ghost = new Arm(this.chainNow, theta, this.optionsFor(gm));
    this.ghost.solver.leanSteps = this.formNow === 'several';
    if (this.formNow === 'several') this.ghost.solver.setGoals(this.goalSet());
    else if (this.goalPos) this.ghost.solver.setGoal(this.goalObject());
  }

  private goalObject(): { position: Vec3; orientation?: Quat } {
    return this.goalQuat
      ? { position: this.goalPos!, orientation: this.goalQuat }
      : { position: this.goalPos! };
  }

  /**
   * The goals to the solvers: a new solve. The last step was toward the old goals, so it is
   * forgotten (the panel showed "iterations 0" beside the old goal's last ‖dΘ‖).
   */
  private applyGoal(): void {
    if (this.formNow === 'several') {
      const set = this.goalSet();
      this.main.solver.setGoals(set);
      this.ghost?.solver.setGoals(set);
      this.main.forgetStep();
      this.ghost?.forgetStep();
      return;
    }
    if (!this.goalPos) return;
    const g = this.goalObject();
    this.main.solver.setGoal(g);
    this.ghost?.solver.setGoal(g);
    this.main.forgetStep();
    this.ghost?.forgetStep();
  }

  /** New options for both arms (a new solve), then publish. */
  private reconfigure(): void {
    this.main.solver.setOptions(this.optionsFor(this.methodNow));
    this.main.clearFailure();
    this.ensureGhost();
    this.ghost?.clearFailure();
    this.publish();
  }

  /** The effectors' goals and how they stand, from the main arm's record (its per-goal fields). */
  private effectorStates(arm: ArmState): EffectorState[] {
    const chain = this.chainNow,
      J = chain.jointCount,
      rec = arm.record,
      f = arm.frames;
    return chain.effectors.names.map((name, e) => {
      const o = 16 * (J + e);
      const position: [number, number, number] = [f[o + 12], f[o + 13], f[o + 14]];
      const several = this.formNow === 'several';
      // 'one' form: the end's goal is G (a figure without one: E, as the record is evaluated)
      const g = several ? this.effectorGoals[e].position : (this.goalPos ?? position);
      return Object.freeze({
        name,
        position,
        goal: [g[0], g[1], g[2]] as [number, number, number],
        orientation: several
          ? ((this.effectorGoals[e].orientation?.slice() as Quat | undefined) ?? null)
          : this.goalQuat
            ? ([...this.goalQuat] as Quat)
            : null,
        pinned: several && this.pinned[e],
        error: rec.positionErrors[e],
        angle: rec.orientationErrors[e],
        status: rec.goalStatus[e],
        beyondReach: rec.beyondReach[e] ?? false,
        reach: rec.reach[e] ?? 'no',
      });
    });
  }

  /** The goals in the order of J's row blocks (goal e is effector e's), with their task rows. */
  private rowBlocks(): { name: string; rows: number }[] {
    const names = this.chainNow.effectors.names;
    if (this.formNow === 'one')
      return [{ name: names[0], rows: taskRows(this.chainNow, this.goalQuat !== null) }];
    return this.effectorGoals.map((g, e) => ({
      name: names[e],
      rows: taskRows(this.chainNow, g.orientation !== null),
    }));
  }

  private publish(): void {
    // a figure without a goal is evaluated with G = E: no step, zero error
    if (!this.hasGoals) {
      const f = computeFrames(
        this.chainNow,
        this.main.solver.theta,
        new Float64Array(16 * this.chainNow.frameCount),
      );
      const e = 16 * this.chainNow.jointCount;
      this.main.solver.setGoal({ position: [f[e + 12], f[e + 13], f[e + 14]] });
      this.ghost?.solver.setGoal({ position: [f[e + 12], f[e + 13], f[e + 14]] });
    }
    const arm = this.main.state();
    const ghost = this.ghost ? this.ghost.state() : null;
    this.current = Object.freeze({
      ...arm,
      // λ as set (the slider's), whatever the main arm's method
      lambda: this.lambdaNow,
      version: ++this.version,
      chain: this.chainNow,
      chainKey: this.key,
      start: this.startPose.slice(),
      goal: this.goalPos ? Float64Array.from(this.goalPos) : null,
      orientation: this.goalQuat ? ([...this.goalQuat] as Quat) : null,
      maxStep: this.maxStepNow,
      tolerance: this.toleranceNow,
      safeguards: Object.freeze([...this.safeguardsNow]),
      extras: this.extras,
      outOfReach: this.goalPos ? outOfReach(this.chainNow, this.goalPos, this.toleranceNow) : 'no',
      mode: this.modeNow,
      compare: this.compareNow,
      ghost,
      form: this.formNow,
      effectors: this.effectorStates(arm),
      rowBlocks: this.rowBlocks(),
      pinsFirst: this.pinsFirstNow,
      orientationTolerance: this.main.solver.options.orientationTolerance,
    });
    for (const cb of this.listeners) cb(this.current);
  }
}

/** What a page sets of the solver. */
export interface SolverSettings {
  method: IKMethod;
  lambda?: number;
  maxStep?: number;
  tolerance?: number;
  safeguards: readonly Safeguard[];
  maxIterations?: number;
  extras?: SolverExtras;
}

/**
 * The solver options of the pages' settings: the lecture's iteration plus the safeguards set on.
 * The model's arms and every replay of a path use it, so that what plays is what is replayed.
 */
export function solverOptions(s: SolverSettings): IKOptions {
  return {
    ...safeguardOptions(s.safeguards),
    method: s.method,
    ...(s.lambda !== undefined ? { lambda: s.lambda } : {}),
    ...(s.maxStep !== undefined ? { maxStep: s.maxStep } : {}),
    ...(s.tolerance !== undefined ? { tolerance: s.tolerance } : {}),
    maxIterations: s.maxIterations ?? PAGE_MAX_ITERATIONS,
    ...(s.extras ?? {}),
  };
}

function checkFunction(f: unknown, field: string): void {
  if (typeof f !== 'function')
    throw new SettingError(field, `expected a function (got ${shown(f)})`);
}

/** A chain made by createChain (its frames, limits and scale are computed there, and trusted here). */
function checkChain(chain: unknown): Chain {
  if (!(chain instanceof Chain))
    throw new SettingError('chain', `expected a Chain from createChain (got ${shown(chain)})`);
  return chain;
}

function checkForm(form: unknown): GoalForm {
  if (form !== 'one' && form !== 'several')
    throw new SettingError('form', `expected 'one' or 'several' (got ${shown(form)})`);
  return form;
}

function checkChainKey(key: unknown): string {
  if (typeof key !== 'string' || key.length === 0 || key.length > 80)
    throw new SettingError('chainKey', `expected a preset key or 'custom' (got ${shown(key)})`);
  return key;
}

const defaultNow = (): number =>
  typeof performance !== 'undefined' ? performance.now() : Date.now();

/** The safeguards of a state that act on its method, with their one-line descriptions. */
export function activeSafeguards(state: Pick<IKState, 'safeguards' | 'method'>): Safeguard[] {
  return state.safeguards.filter((s) => SAFEGUARD_INFO[s].methods.includes(state.method));
}

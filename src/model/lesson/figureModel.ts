/**
 * The state of a lesson figure without its pixels: the chain, Θ, the goal G and the solver,
 * built from the figure directive's options. The build uses it for the first numbers of a live
 * formula, the page for everything the widgets read (so formulas and plots work before, and
 * without, the WebGL scene). Pure TypeScript.
 */
import { type Chain, createChain, inPlane } from '../../solver/chain.ts';
import { IKSolver, type IKMethod, type IKStatus, type IterationRecord, cloneRecord } from '../../solver/ik/index.ts';
import { computeFrames, jacobianFromFrames } from '../../solver/kinematics.ts';
import { presets } from '../../solver/presets.ts';
import type { Vec3 } from '../../solver/types.ts';
import type { FigureState } from './liveValues.ts';
import {
  FIGURE_CONTROLS, FIGURE_OVERLAYS, SNAKE_PATTERN, parseNumberOption, parsePath, validateOptions,
} from './schema.ts';
import type { FigureConfig, FigureHandle } from '../../widgets/lesson/types.ts';

export type SolveMode = 'live' | 'step' | 'off';
/** A figure's height in CSS pixels when the lesson does not say. */
export const DEFAULT_FIGURE_HEIGHT = 420;
export type FigureControl = (typeof FIGURE_CONTROLS)[number];
export type FigureOverlay = (typeof FIGURE_OVERLAYS)[number];

export interface FigureOptions extends FigureConfig {
  readonly id: string;
  readonly preset: string;
  readonly chain: Chain;
  readonly theta0: Float64Array;
  /** The start goal (world), or null for a figure without one. */
  readonly goal0: Vec3 | null;
  readonly solve: SolveMode;
  readonly drag: boolean;
  readonly controls: ReadonlySet<FigureControl>;
  readonly overlays: ReadonlySet<FigureOverlay>;
  readonly compare: IKMethod | null;
  readonly height: number;
}

/** An error in a figure's options; `message` names the option. */
export class FigureOptionError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'FigureOptionError';
  }
}

function chainFor(preset: string): { chain: Chain; home: number[] } {
  const snake = SNAKE_PATTERN.exec(preset);
  const p = snake ? presets.snake(Number(snake[1])) : presets[preset as 'planar2']();
  return { chain: createChain(p.spec), home: p.home };
}

/** World point from an option's x,y or x,y,z (the planar arms lie in z = 0). */
function point(chain: Chain, v: number[], what: string): Vec3 {
  if (v.length === 2 && chain.planar) return inPlane(chain, [v[0], v[1], 0]);
  if (v.length === 3) return inPlane(chain, v);
  throw new FigureOptionError(`${what} must have ${chain.planar ? '2 or 3' : '3'} numbers (got ${v.length})`);
}

/** Read and check a figure's options (the same checks the build makes). */
export function readFigureOptions(opts: ReadonlyMap<string, string>): FigureOptions {
  const errs = validateOptions('figure', new Map(opts));
  if (errs.length) throw new FigureOptionError(errs.join('; '));
  const preset = opts.get('preset')!;
  const { chain, home } = chainFor(preset);
  const nums = (k: string) => opts.get(k)!.split(',').map(parseNumberOption);
  const theta0 = Float64Array.from(opts.has('theta') ? nums('theta') : home);
  if (theta0.length !== chain.n) throw new FigureOptionError(`figure option theta: ${preset} has ${chain.n} joints, so theta needs ${chain.n} numbers (got ${theta0.length})`);
  const solve = (opts.get('solve') ?? 'live') as SolveMode;
  let goal0: Vec3 | null = opts.has('goal') ? point(chain, nums('goal'), 'figure option goal') : null;
  const path = opts.has('path') ? parsePath(opts.get('path')!).map((p, i) => point(chain, p, `figure option path, waypoint ${i + 1},`)) : null;
  if (!goal0 && path) goal0 = path[0];
  if (!goal0 && solve !== 'off') {
    const f = computeFrames(chain, theta0, new Float64Array(16 * (chain.n + 1)));
    goal0 = [f[16 * chain.n + 12], f[16 * chain.n + 13], f[16 * chain.n + 14]];
  }
  const list = <T extends string>(k: string) => new Set((opts.get(k) ?? '').split(',').map((x) => x.trim()).filter(Boolean) as T[]);
  const maxStepOpt = opts.get('maxstep');
  return {
    id: opts.get('id')!,
    preset,
    chain,
    theta0,
    goal0,
    solve,
    drag: opts.has('drag') ? opts.get('drag') === 'true' : solve !== 'off',
    controls: list<FigureControl>('controls'),
    overlays: list<FigureOverlay>('overlays'),
    method: (opts.get('method') ?? 'dls') as IKMethod,
    lambda: opts.has('lambda') ? parseNumberOption(opts.get('lambda')!) : 0.05 * chain.scale,
    variable: opts.get('variable') === 'true',
    maxStep: maxStepOpt !== undefined ? parseNumberOption(maxStepOpt) : undefined,
    path,
    compare: (opts.get('compare') ?? null) as IKMethod | null,
    height: opts.has('height') ? parseNumberOption(opts.get('height')!) : DEFAULT_FIGURE_HEIGHT,
  };
}

/**
 * Θ, G and the solver of one figure, with change notification. `state()` is the solver's
 * record evaluated at the current Θ and G (what the next step would do).
 */
export class FigureModel implements FigureHandle {
  readonly id: string;
  readonly chain: Chain;
  readonly config: FigureOptions;
  readonly solver: IKSolver;
  /** A second solver that takes the next step from the current Θ, so that dX, dΘ, ‖J dΘ − dX‖ and φ_i are shown. */
  private readonly preview: IKSolver;
  private readonly frames: Float64Array;
  private readonly J6: Float64Array;
  private goalPos: Float64Array | null;
  private solverGoal: Float64Array | null = null;
  private current!: FigureState;
  private lambdaNow: number;
  private methodNow: IKMethod;
  private readonly listeners = new Set<() => void>();
  /** The record of the last step taken (null before the first, or after a reset). */
  lastStep: IterationRecord | null = null;
  /** How the last solve ended ('running' while it goes on). */
  status: IKStatus | 'running' = 'running';

  constructor(config: FigureOptions) {
    this.config = config;
    this.id = config.id;
    this.chain = config.chain;
    this.lambdaNow = config.lambda;
    this.methodNow = config.method;
    this.frames = new Float64Array(16 * (this.chain.n + 1));
    this.J6 = new Float64Array(6 * this.chain.n);
    this.goalPos = config.goal0 ? Float64Array.from(config.goal0) : null;
    this.solver = new IKSolver(this.chain, config.theta0, this.solverOptions());
    this.preview = new IKSolver(this.chain, config.theta0, this.solverOptions());
    this.refresh();
  }

  /**
   * The solver's options: its defaults (with their safeguards: a limit on ‖dΘ‖ per step and step
   * rejection, so that a dragged goal out of reach is settled and reported) or, with `plain`,
   * the lecture's plain iteration (while a path plays, as the path plots and checks replay it).
   */
  private solverOptions() {
    return {
      method: this.methodNow, lambda: this.lambdaNow, variableDamping: this.config.variable,
      ...(this.config.maxStep !== undefined ? { maxStep: this.config.maxStep } : {}),
      ...(this.plain ? { maxJointStep: Infinity, monotone: false } : {}),
    };
  }

  private plain = false;

  /** Switch between the solver's defaults and the lecture's plain iteration (see solverOptions). */
  setPlain(on: boolean): void {
    if (on === this.plain) return;
    this.plain = on;
    this.solver.setOptions(this.solverOptions());
    this.refreshKeepingStatus();
  }

  /** Re-evaluate after a change, and tell the listeners. */
  private refresh(): void {
    const s = this.solver, n = this.chain.n;
    computeFrames(this.chain, s.theta, this.frames);
    // a figure without a goal is evaluated with G = E: no step, zero error
    this.syncGoal(this.goalPos ?? this.frames.subarray(16 * n + 12, 16 * n + 15));
    jacobianFromFrames(this.chain, this.frames, this.J6);
    // the record at Θ: E, the errors, J, σ, κ (from the pose) and the step the solver would take
    // next (dX, dΘ, the tracking error, the gains), from a copy of the solver
    const p = this.preview;
    p.options = s.options;
    p.setTheta(s.theta);
    const sg = this.solverGoal!;
    p.setGoal({ position: [sg[0], sg[1], sg[2]] });
    const next = cloneRecord(p.step());
    next.theta = Float64Array.from(s.theta);
    next.status = s.currentStatus;
    this.current = {
      chain: this.chain, theta: Float64Array.from(s.theta), goal: this.goalPos ? Float64Array.from(this.goalPos) : null,
      record: next, frames: Float64Array.from(this.frames), J6: Float64Array.from(this.J6), lambda: this.lambdaNow,
    };
    for (const cb of this.listeners) cb();
  }

  /**
   * Hand G to the solver only when it changed: setGoal restarts the iteration count, and the
   * solver needs the history of a solve to tell "unreachable" and "stalled".
   */
  private syncGoal(g: ArrayLike<number>): void {
    const h = this.solverGoal;
    if (h && h[0] === g[0] && h[1] === g[1] && h[2] === g[2]) return;
    this.solverGoal = Float64Array.from([g[0], g[1], g[2]]);
    this.solver.setGoal({ position: [g[0], g[1], g[2]] });
  }

  state(): FigureState {
    return this.current;
  }

  subscribe(cb: () => void): () => void {
    this.listeners.add(cb);
    return () => this.listeners.delete(cb);
  }

  lambda(): number {
    return this.lambdaNow;
  }

  method(): IKMethod {
    return this.methodNow;
  }

  setTheta(theta: ArrayLike<number>): void {
    this.solver.setTheta(theta); // checks length and finiteness
    this.status = 'running';
    this.lastStep = null;
    this.refresh();
  }

  setGoal(goal: ArrayLike<number>): void {
    if (!goal || (goal.length !== 2 && goal.length !== 3) || !Array.from(goal).every(Number.isFinite)) {
      throw new RangeError('goal must be 2 or 3 finite numbers');
    }
    const p = point(this.chain, Array.from(goal), 'goal');
    this.goalPos = Float64Array.from(p);
    this.status = 'running';
    this.refresh();
  }

  setLambda(lambda: number): void {
    if (!(Number.isFinite(lambda) && lambda >= 0)) throw new RangeError('λ must be a finite number ≥ 0');
    this.lambdaNow = lambda;
    this.solver.setOptions(this.solverOptions());
    this.status = 'running';
    this.refresh();
  }

  setMethod(method: IKMethod): void {
    this.methodNow = method;
    this.solver.setOptions(this.solverOptions());
    this.status = 'running';
    this.refresh();
  }

  /**
   * Take up to `count` iterations toward G, within `budgetMs` if given (stops early when the
   * solve ends). Returns the record of the last one taken, or null when there was nothing to do.
   */
  step(count = 1, budgetMs = Infinity): IterationRecord | null {
    if (!this.goalPos) return null;
    const s = this.solver, t0 = budgetMs < Infinity ? performance.now() : 0;
    let rec: IterationRecord | null = null;
    this.syncGoal(this.goalPos);
    // the iterations run on the solver alone; the state (and its preview step) is built once
    for (let i = 0; i < count; i++) {
      rec = s.step();
      if (rec.status !== 'running' || (budgetMs < Infinity && performance.now() - t0 >= budgetMs)) break;
    }
    this.status = rec ? rec.status : this.status;
    if (rec) this.lastStep = cloneRecord(rec);
    this.refreshKeepingStatus();
    return rec;
  }

  private refreshKeepingStatus(): void {
    const st = this.status;
    this.refresh();
    this.status = st;
  }

  /** Back to the start pose and goal. */
  reset(): void {
    this.plain = false;
    this.goalPos = this.config.goal0 ? Float64Array.from(this.config.goal0) : null;
    this.lambdaNow = this.config.lambda;
    this.methodNow = this.config.method;
    this.solver.setOptions(this.solverOptions());
    this.setTheta(this.config.theta0);
  }
}

/** Spacing of a path's samples, as a fraction of the chain's reach (one iteration per sample). */
export const PATH_SPACING = 0.02;

/**
 * A figure's goal path as the samples it is played and replayed at: the waypoints joined by
 * straight segments, a sample every PATH_SPACING × reach, the waypoints included.
 */
export function pathSamples(config: { path: readonly (readonly number[])[] | null }, chain: Chain): Vec3[] {
  const path = config.path;
  if (!path || path.length === 0) return [];
  const h = PATH_SPACING * chain.scale;
  const out: Vec3[] = [[path[0][0], path[0][1], path[0][2]]];
  for (let i = 1; i < path.length; i++) {
    const a = path[i - 1], b = path[i];
    const len = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const steps = Math.max(1, Math.ceil(len / h));
    for (let s = 1; s <= steps; s++) {
      const t = s / steps;
      out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]);
    }
  }
  return out;
}

/**
 * A lesson figure without its pixels: its options (read from the figure directive, with the same
 * checks the build makes) and its IK model. The build uses it for the first numbers of a live
 * formula and for the numbers quoted in the prose; the page for everything the widgets read, so
 * that formulas, plots and exercises work before, and without, the WebGL scene. Pure TypeScript.
 */
import {
  type Chain,
  createChain,
  JOINT_PRISMATIC,
  inPlane,
  DEFAULT_NULL_SPACE_GAIN,
  type IKMethod,
  type NullSpaceObjective,
  type Safeguard,
  computeFrames,
  quatFromMat4,
  parsePresetKey,
  presetByKey,
  selfMotion,
  type Quat,
  type Vec3,
} from '../../solver/index.ts';
import { describeSettings } from '../describe.ts';
import { formatNumber } from '../format.ts';
import { IKModel, type IKState, type SolverExtras } from '../ikModel.ts';
import type { CompareSetting, Mode } from '../options.ts';
import { FIGURE_CONTROLS, FIGURE_OVERLAYS, parsePath, validateOptions } from './schema.ts';
import { BUNDLED_ROBOTS, type BundledRobotName } from '../bundledRobots.ts';
import { parseAngleOption, parseNumberOption } from './numberOption.ts';
import { type FigureInterpolation, keysApart } from './keys.ts';

export type SolveMode = 'live' | 'step' | 'off';
/** A figure's height in CSS pixels when the lesson does not say. */
export const DEFAULT_FIGURE_HEIGHT = 420;
export type FigureControl = (typeof FIGURE_CONTROLS)[number];
export type FigureOverlay = (typeof FIGURE_OVERLAYS)[number];

export interface FigureOptions {
  readonly id: string;
  /** The preset key (planar2, snake-20, …), or the bundled robot's name (panda) for a `robot=` figure. */
  readonly preset: string;
  /** The bundled robot (`robot=`), or null for a preset. */
  readonly robot: BundledRobotName | null;
  readonly chain: Chain;
  /** The start pose Θ₀ (paths are replayed from the pose that reaches their first waypoint, solved from it). */
  readonly theta0: Float64Array;
  /** The start goal (world), or null for a figure without one. */
  readonly goal0: Vec3 | null;
  readonly solve: SolveMode;
  readonly drag: boolean;
  readonly controls: ReadonlySet<FigureControl>;
  readonly overlays: ReadonlySet<FigureOverlay>;
  readonly method: IKMethod;
  readonly lambda: number;
  /** Largest ‖dX‖ per iteration (task units), or undefined for the default (the reach). */
  readonly maxStep: number | undefined;
  /** The safeguards on (none: the lecture's iteration). */
  readonly safeguards: readonly Safeguard[];
  /** Goal waypoints (world, 3 numbers each), or null. */
  readonly path: readonly (readonly number[])[] | null;
  /** A ghost arm driven by this method toward the same goal, or null. */
  readonly compare: IKMethod | null;
  readonly height: number;
  /** The goal's orientation [x, y, z, w] (spatial chains), or null for a position goal. */
  readonly orientation: Quat | null;
  /** The null-space task and the angular rows' weight: what `nullspace`, `nullgain`, `home` and `weight` set. */
  readonly extras: SolverExtras;
  /** Keyframe poses (the first is the start pose), their interpolation and the frames per segment, or null. */
  readonly keys: {
    readonly poses: readonly (readonly number[])[];
    readonly interp: FigureInterpolation;
    readonly frames: number;
  } | null;
  /** How the keys (keys= and those set with Set key) are in-betweened, and the frames per segment. */
  readonly interp: FigureInterpolation;
  readonly frames: number;
}

/** An error in a figure's options; `message` names the option. */
export class FigureOptionError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'FigureOptionError';
  }
}

/** World point from an option's x,y or x,y,z (the planar arms lie in z = 0). */
function point(chain: Chain, v: number[], what: string): Vec3 {
  if (v.length === 2 && chain.planar) return inPlane(chain, [v[0], v[1], 0]);
  if (v.length === 3) return inPlane(chain, v);
  throw new FigureOptionError(
    `${what} must have ${chain.planar ? '2 or 3' : '3'} numbers (got ${v.length})`,
  );
}

/**
 * Joint values from an option's `a,b,…` (`theta`, a key of `keys`): a hinge's in rad or with
 * `deg`; a sliding joint's is a length, so `deg` on it is refused, naming the joint.
 */
export function parseJointValues(chain: Chain, text: string, what: string): number[] {
  return text.split(',').map((t, j) => {
    if (j < chain.n && chain.coordinateTypes[j] === JOINT_PRISMATIC && /(deg|°)\s*$/.test(t))
      throw new FigureOptionError(
        `${what}: joint ${j + 1} of ${chain.name} ("${chain.jointNames[j]}") slides, so its value is a length, not an angle (got "${t.trim()}")`,
      );
    return parseAngleOption(t);
  });
}

/**
 * The chains of the bundled robots a page or the build has read (src/robots/bundled.ts), by name:
 * a `robot=` figure takes its chain from here, since reading the URDF file is the caller's (the
 * page fetches it, the build reads public/).
 */
export type RobotChains = ReadonlyMap<string, Chain>;

/**
 * A robot's home pose when the figure gives no `theta=`: every joint at 0, or at the limit nearer
 * 0 when 0 is outside its range (the Panda's joint 4 runs from −176° to −4°).
 */
function robotHome(chain: Chain): number[] {
  return Array.from({ length: chain.n }, (_, j) =>
    Math.min(chain.upper[j], Math.max(chain.lower[j], 0)),
  );
}

/** Read and check a figure's options (the same checks the build makes). */
export function readFigureOptions(
  opts: ReadonlyMap<string, string>,
  robots: RobotChains = new Map(),
): FigureOptions {
  const errs = validateOptions('figure', new Map(opts));
  if (errs.length) throw new FigureOptionError(errs.join('; '));
  const robot = (opts.get('robot') ?? null) as BundledRobotName | null;
  let preset: string, chain: Chain, home0: readonly number[];
  if (robot !== null) {
    const c = robots.get(robot);
    if (!c)
      throw new FigureOptionError(
        `figure option robot=${robot}: its URDF file (${BUNDLED_ROBOTS[robot].file}) has not been read`,
      );
    [preset, chain, home0] = [robot, c, robotHome(c)];
  } else {
    preset = parsePresetKey(opts.get('preset')!)!;
    const p = presetByKey(preset);
    [chain, home0] = [createChain(p.spec), p.home];
  }
  const nums = (k: string) => opts.get(k)!.split(',').map(parseNumberOption);
  const theta0 = Float64Array.from(
    opts.has('theta') ? parseJointValues(chain, opts.get('theta')!, 'figure option theta') : home0,
  );
  if (theta0.length !== chain.n)
    throw new FigureOptionError(
      `figure option theta: ${preset} has ${chain.n} joints, so theta needs ${chain.n} numbers (got ${theta0.length})`,
    );
  const solve = (opts.get('solve') ?? 'live') as SolveMode;
  let goal0: Vec3 | null = opts.has('goal')
    ? point(chain, nums('goal'), 'figure option goal')
    : null;
  const path = opts.has('path')
    ? parsePath(opts.get('path')!).map((q, i) =>
        point(chain, q, `figure option path, waypoint ${i + 1},`),
      )
    : null;
  if (!goal0 && path) goal0 = path[0];
  if (!goal0 && solve !== 'off') {
    const f = computeFrames(chain, theta0, new Float64Array(16 * chain.frameCount)),
      o = 16 * chain.jointCount;
    goal0 = [f[o + 12], f[o + 13], f[o + 14]];
  }
  let orientation: Quat | null = null;
  const orient = opts.get('orient');
  if (orient !== undefined) {
    if (chain.planar)
      throw new FigureOptionError(
        `figure option orient: ${preset} is planar, and a planar chain's orientation is its angle in the plane; orientation goals are for spatial chains`,
      );
    if (orient === 'start') {
      const f = computeFrames(chain, theta0, new Float64Array(16 * chain.frameCount));
      orientation = quatFromMat4([0, 0, 0, 1], f, 16 * chain.jointCount) as Quat;
    } else {
      const q = nums('orient'),
        len = Math.hypot(...q);
      orientation = [q[0] / len, q[1] / len, q[2] / len, q[3] / len];
    }
  }
  if (opts.has('weight') && !orientation)
    throw new FigureOptionError(
      'figure option weight: it weighs the angular rows, so it needs an orientation goal (orient=…)',
    );
  const nullSpace = (opts.get('nullspace') ?? 'off') as NullSpaceObjective;
  if ((opts.has('home') || opts.has('nullgain')) && nullSpace === 'off')
    throw new FigureOptionError(
      `figure option ${opts.has('home') ? 'home' : 'nullgain'}: it sets the null-space task, so it needs nullspace=home or nullspace=limits`,
    );
  const home = opts.has('home') ? Float64Array.from(nums('home')) : theta0;
  if (home.length !== chain.n)
    throw new FigureOptionError(
      `figure option home: ${preset} has ${chain.n} joints, so home needs ${chain.n} numbers (got ${home.length})`,
    );
  const extras: SolverExtras = {
    ...(nullSpace !== 'off'
      ? {
          nullSpace,
          nullSpaceTarget: Array.from(home),
          ...(opts.has('nullgain')
            ? { nullSpaceGain: parseNumberOption(opts.get('nullgain')!) }
            : {}),
        }
      : {}),
    ...(opts.has('weight') ? { orientationWeight: parseNumberOption(opts.get('weight')!) } : {}),
  };
  const list = <T extends string>(k: string) =>
    new Set(
      (opts.get(k) ?? '')
        .split(',')
        .map((x) => x.trim())
        .filter(Boolean) as T[],
    );
  const controls = list<FigureControl>('controls');
  const interp = (opts.get('interp') ?? 'linear') as FigureInterpolation;
  const frames = opts.has('frames') ? parseNumberOption(opts.get('frames')!) : DEFAULT_KEY_FRAMES;
  let keys: FigureOptions['keys'] = null;
  if (controls.has('setkey') && opts.has('path'))
    throw new FigureOptionError(
      'figure option controls=setkey: Set key records keyframes, and a figure plays either its keys or a path= (a goal path), not both',
    );
  if (opts.has('keys')) {
    if (opts.has('path'))
      throw new FigureOptionError(
        'figure option keys: a figure plays either keys= (in-betweens of poses) or path= (a goal path), not both',
      );
    const poses = opts
      .get('keys')!
      .split(';')
      .map((q, i) => parseJointValues(chain, q, `figure option keys, key ${i + 2}`));
    if (poses[0].length !== chain.n)
      throw new FigureOptionError(
        `figure option keys: ${preset} has ${chain.n} joints, so each key needs ${chain.n} numbers (got ${poses[0].length})`,
      );
    keys = { poses: [Array.from(theta0), ...poses], interp, frames };
  } else if (
    (opts.has('interp') || opts.has('frames') || controls.has('interp')) &&
    !controls.has('setkey')
  )
    throw new FigureOptionError(
      `figure option ${opts.has('interp') ? 'interp' : opts.has('frames') ? 'frames' : 'controls=interp'}: it sets how keys are in-betweened, so it needs keys=… or controls=setkey`,
    );
  const maxStepOpt = opts.get('maxstep');
  return {
    id: opts.get('id')!,
    preset,
    robot,
    chain,
    theta0,
    goal0,
    solve,
    drag: opts.has('drag') ? opts.get('drag') === 'true' : solve !== 'off',
    controls,
    overlays: list<FigureOverlay>('overlays'),
    method: (opts.get('method') ?? 'dls') as IKMethod,
    lambda: opts.has('lambda') ? parseNumberOption(opts.get('lambda')!) : 0.05 * chain.scale,
    maxStep: maxStepOpt !== undefined ? parseNumberOption(maxStepOpt) : undefined,
    safeguards: [...list<Safeguard>('safeguards')],
    path,
    compare: (opts.get('compare') ?? null) as IKMethod | null,
    height: opts.has('height') ? parseNumberOption(opts.get('height')!) : DEFAULT_FIGURE_HEIGHT,
    orientation,
    extras,
    keys,
    interp,
    frames,
  };
}

/** In-betweens per key segment when a figure does not say: one second of film. */
export const DEFAULT_KEY_FRAMES = 24;

const MODE_OF: Record<SolveMode, Mode> = { live: 'live', step: 'step', off: 'pause' };

/** The IK model of a figure, at its start: Θ₀, G₀, its method, λ, largest step and safeguards. */
export function figureModel(o: FigureOptions): IKModel {
  return new IKModel({
    chain: o.chain,
    chainKey: o.robot ? 'custom' : o.preset,
    theta: o.theta0,
    goal: o.goal0,
    method: o.method,
    lambda: o.lambda,
    ...(o.maxStep !== undefined ? { maxStep: o.maxStep } : {}),
    safeguards: o.safeguards,
    compare: (o.compare ?? 'off') as CompareSetting,
    mode: MODE_OF[o.solve],
    orientation: o.orientation,
    extras: o.extras,
  });
}

/**
 * A figure as the widgets see it: the Figure below, or the page's LessonFigure around one. The
 * IK is the model's (its state and setters, as on every page: no pass-throughs); the figure adds
 * its options and the keys set.
 */
export interface FigureHandle {
  readonly id: string;
  readonly chain: Chain;
  readonly config: FigureOptions;
  /** The figure's IK model, with its setters. */
  readonly model: IKModel;
  /** The model's state (always valid; computed without WebGL): a plot's StateSource with subscribe. */
  state(): IKState;
  /** Called after every change of the model and of the keys set; returns an unsubscribe function. */
  subscribe(cb: () => void): () => void;
  /** The keys set with Set key so far (controls=setkey), oldest first. */
  keysSet?(): readonly (readonly number[])[];
  /** A new IK model at the figure's start (figureModel), for a plot that replays the figure. */
  freshModel?(): IKModel;
}

/**
 * A figure's state and its setters, for the widgets (formulas, plots, exercises) and the build.
 * The page's LessonFigure adds the controls and the scene.
 */
export class Figure implements FigureHandle {
  readonly id: string;
  readonly chain: Chain;
  readonly model: IKModel;

  constructor(readonly config: FigureOptions) {
    this.id = config.id;
    this.chain = config.chain;
    this.model = figureModel(config);
  }

  /** The keys set with Set key (controls=setkey), oldest first. */
  private readonly setKeys: number[][] = [];
  private readonly keyListeners = new Set<() => void>();

  /** The model's state (the figure is a plot's StateSource: state() and subscribe()). */
  state(): IKState {
    return this.model.state();
  }
  /** Called after every change of the model, and of the keys set. */
  subscribe(cb: () => void): () => void {
    const off = this.model.subscribe(cb);
    this.keyListeners.add(cb);
    return () => {
      off();
      this.keyListeners.delete(cb);
    };
  }
  /** Set key: append the current Θ to the keys. */
  setKey(): void {
    this.setKeys.push(Array.from(this.model.state().theta));
    for (const cb of [...this.keyListeners]) cb();
  }
  /** Forget the keys set (Reset). */
  clearKeys(): void {
    if (!this.setKeys.length) return;
    this.setKeys.length = 0;
    for (const cb of [...this.keyListeners]) cb();
  }
  keysSet(): readonly (readonly number[])[] {
    return this.setKeys;
  }
  /** Every key the figure plays: its keys= (the start pose first), then the keys set, oldest first. */
  allKeys(): readonly (readonly number[])[] {
    return [...(this.config.keys?.poses ?? []), ...this.setKeys];
  }
  /** A new IK model at the figure's start, its options as the figure's own (figureModel). */
  freshModel(): IKModel {
    return figureModel(this.config);
  }
  /** check=keys-set: which of the keys set count, for tips more than `apart` apart (keys.ts keysApart). */
  keysApart(apart: number): number[] {
    return keysApart(this.chain, this.setKeys, apart);
  }
  /** The self-motion walked so far: joint-space arc length from the start (rad), and its direction. */
  private walk: { at: number; direction: Float64Array | null } = { at: 0, direction: null };

  /** The self-motion slider's value: the joint-space arc length walked from the start, in rad. */
  get selfMotionWalked(): number {
    return this.walk.at;
  }

  /**
   * The self-motion slider (controls=selfmotion): walk Θ along the null space of J to arc length
   * `to` from the start (the solver's selfMotion: the joints move and the hand stays where it is,
   * its orientation too when the goal has one), keeping the walk's direction from one move to the next.
   */
  walkSelfMotion(to: number): void {
    const ds = to - this.walk.at;
    if (!(Math.abs(ds) > 0)) return;
    const r = selfMotion(this.chain, this.model.state().theta, ds, {
      orientation: this.config.orientation !== null,
      ...(this.walk.direction ? { previous: this.walk.direction } : {}),
    });
    this.walk = { at: to, direction: r.direction };
    this.model.setTheta(r.theta);
  }

  /** Back to the start: Θ₀, G₀, the figure's method and λ (and no self-motion walked). */
  reset(): void {
    this.walk = { at: 0, direction: null };
    const c = this.config,
      m = this.model;
    m.setMethod(c.method);
    m.setLambda(c.lambda);
    if (c.goal0) m.setGoal(c.goal0);
    m.reset();
  }
}

/** The line under a figure: its method, λ and safeguards, and the compare arm's method. */
export function figureSettingsText(s: IKState, o: FigureOptions): string {
  const k = o.keys;
  const by =
    o.interp === 'goals'
      ? 'moving the tip’s goal along the straight line between the keys’ tips, with IK (damped least squares) solving every frame'
      : `${o.interp === 'linear' ? 'linear' : 'Catmull–Rom spline'} interpolation of the joint angles`;
  const keys = k
    ? ` Play shows the in-betweens of its ${k.poses.length} keys: ${k.frames} frames from each key to the next, by ${by}, at 24 frames a second.`
    : o.controls.has('setkey')
      ? ` Set key keeps the pose shown as a key; Play shows the in-betweens of the keys set: ${o.frames} frames from each key to the next, by ${by}, at 24 frames a second.`
      : '';
  if (o.solve === 'off')
    return `${k && o.interp === 'goals' ? 'No goal to drag here: the keys are set by their joint angles.' : 'No IK runs here: the pose is set by the joint angles.'}${keys}`;
  const main = describeSettings({ method: s.method, lambda: s.lambda, safeguards: s.safeguards });
  const ghost = s.ghost
    ? ` The dashed (compare) arm: ${describeSettings({ method: s.ghost.method, lambda: s.ghost.method === 'dls' ? s.ghost.lambda : undefined, safeguards: [] }).split(';')[0]}, the same iteration.`
    : '';
  const step =
    o.maxStep !== undefined
      ? ` Steps of at most ‖dX‖ = ${formatNumber(o.maxStep, { digits: 3 })}.`
      : '';
  const x = o.extras;
  const gain = formatNumber(x.nullSpaceGain ?? DEFAULT_NULL_SPACE_GAIN, { digits: 3 });
  const nullSpace =
    x.nullSpace === 'home'
      ? ` Plus a secondary task in the null space, dΘ += (I − J⁺J)·k(Θ_home − Θ) with k = ${gain}.`
      : x.nullSpace === 'limits'
        ? ` Plus a secondary task in the null space, dΘ += (I − J⁺J)·(−kρ∇H) away from the joint limits, with k = ${gain}.`
        : x.nullSpace === 'manipulability'
          ? ` Plus a secondary task in the null space, dΘ += (I − J⁺J)·k∇ln w toward a larger manipulability w = σ₁⋯σₘ, with k = ${gain}.`
          : '';
  const orient = o.orientation
    ? ` The goal has an orientation (${x.orientationWeight !== undefined ? `angular rows weighted by w = ${formatNumber(x.orientationWeight, { digits: 3 })}` : 'rows unweighted'}).`
    : '';
  // "Runs the pseudoinverse", "Runs damped least squares"
  const article = s.method === 'pinv' || s.method === 'transpose' ? 'the ' : '';
  return `Runs ${article}${main}.${step}${orient}${nullSpace}${ghost}${keys}`;
}

export { PATH_SPACING, pathSamples } from '../goalPath.ts';

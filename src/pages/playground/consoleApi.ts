/**
 * window.ik, the playground's console API (documented in the README) and its test contract.
 * Every setter goes through the model, which checks it (a RangeError names the field, and
 * nothing changes); every reader reads the model's state or what a widget last rendered.
 *
 *   ik.state()    the model's state: { version, preset, theta, goal, method, lambdaMax,
 *                 tolerance, safeguards, mode, compare, ghostMethod, record: { status, kappa,
 *                 sigma, lambda, positionError, trackingError, dThetaNorm }, form, effectors:
 *                 [{ name, position, goal, error, status, pinned }], pinsFirst }, where
 *                 record.lambda, .trackingError and .dThetaNorm are of the last step taken
 *                 (lambda: see lambdaShown) and the rest is at the pose shown; a tree (form
 *                 'several') has goal null and a goal per effector;
 *   ik.display()  what the widgets show now, read back from what each last rendered:
 *                 { version, status, statusText, kappa, sigma, lambdaMax, lambdaUsed, method,
 *                 ghostMethod, safeguards, filterLambda, chartLabels }.
 *
 * Every argument is checked before anything is done with it, by the model where the model owns
 * the setting (so that a lesson figure gets the same checks) and here for what only this page has
 * (the preset key, the replay format, the chain JSON text, the on/off switches). A bad one throws a
 * RangeError (SettingError) whose message starts with the argument's name and says what is
 * expected, and the state is as it was. A method given more arguments than it takes throws too:
 * ik.step(10) or ik.setGoal(1, 2, 3) would otherwise do something other than what was meant.
 */
import {
  ChainSpecError,
  IKSolver,
  type IKMethod,
  type Safeguard,
  type Vec3,
} from '../../solver/index.ts';
import { type IKModel, type IKState, effectorContract } from '../../model/ikModel.ts';
import { lambdaShown } from '../../model/describe.ts';
import {
  COMPARE_SETTINGS,
  type CompareSetting,
  SettingError,
  checkBoolean,
  checkMode,
  checkPresetKey,
  checkVector,
  ghostMethod,
  shown,
} from '../../model/options.ts';
import { REPLAY_FORMATS, type ReplayFormat } from './goalPath.ts';

/** What the API needs of the page. */
export interface ApiHost {
  model: IKModel;
  ready: Promise<void>;
  setPreset(key: string): void;
  loadChainJSON(text: string): void;
  chainJSON(): string;
  setOrientationGoal(on: boolean): Promise<void> | void;
  stateURL(): string;
  toScreen(p: Vec3): { x: number; y: number };
  gizmo(): { mode: string | null; axis: string | null; attached: boolean };
  /**
   * Frames of the page's loop so far, and those in which the scene was drawn (it is drawn only
   * when something changed); the solver's time per frame (p95, ms); frames, and frames drawn, in
   * the last second.
   */
  frameStats(): {
    frames: number;
    drawn: number;
    solverMsP95: number;
    fps: number;
    drawnPerSecond: number;
  };
  rendererInfo(): Record<string, number>;
  replay(format: ReplayFormat): string;
  /** Save image's PNG, as a data URL (its painter loads when first asked for). */
  exportPNG(): Promise<string>;
  /** The embed code Embed copies (the iframe's HTML). */
  embedCode(): Promise<string>;
  /** What the widgets last rendered. */
  display(): Record<string, unknown>;
}

export function contractState(s: IKState) {
  const last = s.lastStep;
  return {
    version: s.version,
    preset: s.chainKey,
    theta: Array.from(s.theta),
    goal: s.goal ? Array.from(s.goal) : null,
    method: s.method,
    lambdaMax: s.lambda,
    tolerance: s.tolerance,
    safeguards: [...s.safeguards],
    mode: s.mode,
    compare: s.compare,
    ghostMethod: s.ghost ? s.ghost.method : null,
    record: {
      status: s.status,
      kappa: s.record.kappa,
      sigma: Array.from(s.record.sigma),
      lambda: lambdaShown(s).value,
      positionError: s.record.positionError,
      trackingError: last ? last.trackingError : 0,
      dThetaNorm: last ? last.dThetaNorm : 0,
    },
    form: s.form,
    effectors: s.effectors.map(effectorContract),
    pinsFirst: s.pinsFirst,
  };
}

/**
 * A console method that takes the named parameters and no more: extra arguments are refused by
 * name (`ik.step: takes no arguments (got 1)`), then `fn` gets the ones given.
 */
function method<R>(
  name: string,
  params: readonly string[],
  fn: (...args: unknown[]) => R,
): (...args: unknown[]) => R {
  return (...args: unknown[]): R => {
    if (args.length > params.length) {
      throw new SettingError(
        `ik.${name}`,
        params.length === 0
          ? `takes no arguments (got ${args.length})`
          : `takes ${params.length === 1 ? 'one argument' : `${params.length} arguments`}, ${params.join(', ')} (got ${args.length})`,
      );
    }
    return fn(...args);
  };
}

/** ik.setCompare's argument: true (the automatic pair), false (off), or a setting by name. */
function compareSetting(on: unknown): CompareSetting {
  if (on === true) return 'auto';
  if (on === false) return 'off';
  if (!(COMPARE_SETTINGS as readonly unknown[]).includes(on))
    throw new SettingError(
      'compare',
      `expected true, false or one of ${COMPARE_SETTINGS.join(', ')} (got ${shown(on)})`,
    );
  return on as CompareSetting;
}

function replayFormat(format: unknown): ReplayFormat {
  if (!(REPLAY_FORMATS as readonly unknown[]).includes(format))
    throw new SettingError(
      'format',
      `expected one of ${REPLAY_FORMATS.map((f) => `'${f}'`).join(', ')} (got ${shown(format)})`,
    );
  return format as ReplayFormat;
}

export function installConsoleApi(h: ApiHost): void {
  const m = h.model;
  const diagnostics = () => {
    const s = m.state(),
      last = s.lastStep;
    return {
      iteration: s.iterations,
      status: s.status,
      positionError: s.record.positionError,
      trackingError: last ? last.trackingError : 0,
      dThetaNorm: last ? last.dThetaNorm : 0,
      dThetaRequestedNorm: last ? last.dThetaRequestedNorm : 0,
      kappa: s.record.kappa,
      sigma: Array.from(s.record.sigma),
      lambda: lambdaShown(s).value,
      nearSingular: s.record.nearSingular,
      stallCause: s.stallCause,
      outOfReach: s.outOfReach,
    };
  };
  const api = {
    ready: h.ready,
    get preset() {
      return m.state().chainKey;
    },
    get chain() {
      const c = m.chain;
      return { name: c.name, n: c.n, planar: c.planar !== null };
    },
    get mode() {
      return m.mode;
    },
    /** The IK model itself (subscribe to it, or call its setters). */
    get model() {
      return m;
    },
    /** A solver set up as the page's main arm (a copy: experiments with it leave the page alone). */
    get solver() {
      const s = m.state();
      const c = new IKSolver(s.chain, s.theta);
      if (s.form === 'several') return c.setGoals(m.goalSet());
      return s.goal
        ? c.setGoal(
            s.orientation
              ? { position: [s.goal[0], s.goal[1], s.goal[2]], orientation: s.orientation }
              : { position: [s.goal[0], s.goal[1], s.goal[2]] },
          )
        : c;
    },
    state: method('state', [], () => contractState(m.state())),
    display: method('display', [], () => h.display()),
    theta: method('theta', [], () => Array.from(m.state().theta)),
    goal: method('goal', [], () => {
      const s = m.state();
      return s.goal
        ? {
            position: [s.goal[0], s.goal[1], s.goal[2]] as Vec3,
            ...(s.orientation ? { orientation: s.orientation } : {}),
          }
        : null;
    }),
    endEffector: method('endEffector', [], () => {
      const s = m.state(),
        e = 16 * s.chain.jointCount;
      return [s.frames[e + 12], s.frames[e + 13], s.frames[e + 14]] as Vec3;
    }),
    diagnostics: method('diagnostics', [], diagnostics),
    // the model checks these (type, length, finiteness, range, subnormals) and names the field
    setGoal: method('setGoal', ['goal'], (p) => m.setGoal(p as ArrayLike<number>)),
    // a tree's goals (and a chain's one goal, by its effector's name)
    setEffectorGoal: method('setEffectorGoal', ['name', 'goal'], (name, p) =>
      m.setEffectorGoal(name as string, p as ArrayLike<number>),
    ),
    pin: method('pin', ['name', 'on'], (name, on) => m.pin(name as string, on as boolean)),
    setPinsFirst: method('setPinsFirst', ['on'], (on) => m.setPinsFirst(on as boolean)),
    effectors: method('effectors', [], () => contractState(m.state()).effectors),
    setTheta: method('setTheta', ['theta'], (t) => m.setTheta(t as ArrayLike<number>)),
    setMethod: method('setMethod', ['method'], (x) => m.setMethod(x as IKMethod)),
    setLambda: method('setLambda', ['lambda'], (l) => m.setLambda(l as number)),
    setSafeguards: method('setSafeguards', ['safeguards'], (list) =>
      m.setSafeguards(list as Safeguard[]),
    ),
    setMode: method('setMode', ['mode'], (mode) => m.setMode(checkMode(mode))),
    setCompare: method('setCompare', ['compare'], (on) => m.setCompare(compareSetting(on))),
    // the page's own: the key is checked here, since an unknown one would reach the page's chain menu
    setPreset: method('setPreset', ['preset'], (name) => h.setPreset(checkPresetKey(name))),
    setOrientationGoal: method('setOrientationGoal', ['orientationGoal'], (on) => {
      // the page answers a planar chain with a notice; the console is told, and nothing changes
      if (checkBoolean(on, 'orientationGoal') && m.form === 'several')
        throw new SettingError(
          'orientationGoal',
          `${m.chain.name} has a goal per effector: pin one (ik.pin(name, true)) to hold its orientation`,
        );
      if (on && m.chain.planar)
        throw new SettingError(
          'orientationGoal',
          `orientation goals are for spatial chains, and ${m.chain.name} is planar (its orientation is its angle in the plane)`,
        );
      return h.setOrientationGoal(on as boolean);
    }),
    step: method('step', [], () => {
      m.step(1);
      return diagnostics();
    }),
    solve: method('solve', [], () => {
      // to the end of the solve: the iteration cap (PAGE_MAX_ITERATIONS) ends it at the latest
      for (let k = 0; k < 20 && m.state().status === 'running'; k++) m.step(1000);
      const s = m.state();
      return { status: s.status, iterations: s.iterations, positionError: s.record.positionError };
    }),
    /** Compare mode: whether it is on, and the ghost arm's method, θ and last step. */
    compareState: method('compareState', [], () => {
      const s = m.state(),
        g = s.ghost;
      return {
        on: g !== null,
        method: g ? g.method : ghostMethod(s.compare, s.method),
        theta: g ? Array.from(g.theta) : null,
        dThetaRequestedNorm: g?.lastStep?.dThetaRequestedNorm ?? null,
        positionError: g ? g.record.positionError : null,
        status: g ? g.status : null,
      };
    }),
    toScreen: method('toScreen', ['point'], (p) => {
      const v = checkVector(p, [3], 'point');
      return h.toScreen([v[0], v[1], v[2]]);
    }),
    gizmo: method('gizmo', [], () => h.gizmo()),
    stateURL: method('stateURL', [], () => h.stateURL()),
    frameStats: method('frameStats', [], () => h.frameStats()),
    rendererInfo: method('rendererInfo', [], () => h.rendererInfo()),
    chainJSON: method('chainJSON', [], () => h.chainJSON()),
    loadChainJSON: method('loadChainJSON', ['text'], (text) => {
      if (typeof text !== 'string')
        throw new SettingError(
          'text',
          `expected ChainSpec JSON as a string (got ${shown(text)}; pass JSON.stringify(spec) for an object)`,
        );
      try {
        h.loadChainJSON(text);
      } catch (e) {
        // a RangeError like every other bad argument, still naming the spec's field (joints[1].axis)
        if (e instanceof ChainSpecError) throw new SettingError('text', e.message, { cause: e });
        throw e;
      }
    }),
    replay: method('replay', ['format'], (format = 'json') => h.replay(replayFormat(format))),
    /** The PNG Save image writes (scene and panels, at twice the device's pixels), as a data URL. */
    exportPNG: method('exportPNG', [], () => h.exportPNG()),
    embedCode: method('embedCode', [], () => h.embedCode()),
  };
  (window as unknown as { ik: typeof api }).ik = api;
}

/**
 * window.ik, the playground's console API (documented in the README) and its test contract.
 * Every setter goes through the model, which checks it (a RangeError names the field, and
 * nothing changes); every reader reads the model's state or what a widget last rendered.
 *
 *   ik.state()    the model's state: { version, preset, theta, goal, method, lambdaMax,
 *                 tolerance, safeguards, mode, compare, ghostMethod, record: { status, kappa,
 *                 sigma, lambda, positionError, trackingError, dThetaNorm } }, where record.lambda,
 *                 .trackingError and .dThetaNorm are of the last step taken (lambda: see
 *                 lambdaShown) and the rest is at the pose shown;
 *   ik.display()  what the widgets show now, read back from what each last rendered:
 *                 { version, status, statusText, kappa, sigma, lambdaMax, lambdaUsed, method,
 *                 ghostMethod, safeguards, filterLambda, chartLabels }.
 */
import { IKSolver } from '../../solver/ik/index.ts';
import type { IKModel, IKState } from '../../model/ikModel.ts';
import { lambdaShown } from '../../model/describe.ts';
import { ghostMethod, type CompareSetting, type Mode, checkMode } from '../../model/options.ts';
import type { Vec3 } from '../../solver/types.ts';
import type { ReplayFormat } from './goalPath.ts';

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
  frameStats(): { frames: number; solverMsP95: number; fps: number };
  rendererInfo(): Record<string, number>;
  replay(format: ReplayFormat): string;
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
  };
}

export function installConsoleApi(h: ApiHost): void {
  const m = h.model;
  const diagnostics = () => {
    const s = m.state(), last = s.lastStep;
    return {
      iteration: s.iterations, status: s.status, positionError: s.record.positionError,
      trackingError: last ? last.trackingError : 0, dThetaNorm: last ? last.dThetaNorm : 0,
      dThetaRequestedNorm: last ? last.dThetaRequestedNorm : 0,
      kappa: s.record.kappa, sigma: Array.from(s.record.sigma), lambda: lambdaShown(s).value, nearSingular: s.record.nearSingular,
      stallCause: s.stallCause, outOfReach: s.outOfReach,
    };
  };
  const api = {
    ready: h.ready,
    get preset() { return m.state().chainKey; },
    get chain() { const c = m.chain; return { name: c.name, n: c.n, planar: c.planar !== null }; },
    get mode() { return m.mode; },
    /** The IK model itself (subscribe to it, or call its setters). */
    get model() { return m; },
    /** A solver set up as the page's main arm (a copy: experiments with it leave the page alone). */
    get solver() { const s = m.state(); const c = new IKSolver(s.chain, s.theta); return s.goal ? c.setGoal(s.orientation ? { position: [s.goal[0], s.goal[1], s.goal[2]], orientation: s.orientation } : { position: [s.goal[0], s.goal[1], s.goal[2]] }) : c; },
    state: () => contractState(m.state()),
    display: () => h.display(),
    theta: () => Array.from(m.state().theta),
    goal: () => { const s = m.state(); return s.goal ? { position: [s.goal[0], s.goal[1], s.goal[2]] as Vec3, ...(s.orientation ? { orientation: s.orientation } : {}) } : null; },
    endEffector: () => { const s = m.state(), e = 16 * s.chain.n; return [s.frames[e + 12], s.frames[e + 13], s.frames[e + 14]] as Vec3; },
    diagnostics,
    setGoal: (p: unknown) => m.setGoal(p as ArrayLike<number>),
    setTheta: (t: unknown) => m.setTheta(t as ArrayLike<number>),
    setPreset: (name: unknown) => h.setPreset(String(name)),
    setMode: (mode: unknown) => m.setMode(checkMode(mode) as Mode),
    setMethod: (method: unknown) => m.setMethod(method as never),
    setLambda: (lambda: unknown) => m.setLambda(lambda as number),
    setSafeguards: (list: unknown) => m.setSafeguards(list as never),
    setCompare: (on: unknown) => m.setCompare((on === true ? 'auto' : on === false ? 'off' : on) as CompareSetting),
    setOrientationGoal: (on: unknown) => h.setOrientationGoal(Boolean(on)),
    step: () => { m.step(1); return diagnostics(); },
    solve: () => {
      // to the end of the solve: the iteration cap (PAGE_MAX_ITERATIONS) ends it at the latest
      for (let k = 0; k < 20 && m.state().status === 'running'; k++) m.step(1000);
      const s = m.state();
      return { status: s.status, iterations: s.iterations, positionError: s.record.positionError };
    },
    /** Compare mode: whether it is on, and the ghost arm's method, θ and last step. */
    compareState: () => {
      const s = m.state(), g = s.ghost;
      return {
        on: g !== null, method: g ? g.method : ghostMethod(s.compare, s.method),
        theta: g ? Array.from(g.theta) : null,
        dThetaRequestedNorm: g?.lastStep?.dThetaRequestedNorm ?? null,
        positionError: g ? g.record.positionError : null,
        status: g ? g.status : null,
      };
    },
    toScreen: (p: Vec3) => h.toScreen(p),
    gizmo: () => h.gizmo(),
    stateURL: () => h.stateURL(),
    frameStats: () => h.frameStats(),
    rendererInfo: () => h.rendererInfo(),
    chainJSON: () => h.chainJSON(),
    loadChainJSON: (text: unknown) => h.loadChainJSON(text as string),
    replay: (format: unknown = 'json') => h.replay(format as ReplayFormat),
  };
  (window as unknown as { ik: typeof api }).ik = api;
}

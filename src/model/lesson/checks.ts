/**
 * Scene tasks, checked on a figure's state by the solver (see TASK_CHECKS in schema.ts).
 * Each check returns whether it holds, and a sentence with the numbers, for the student.
 */
import { LECTURE_ITERATION, solveIK } from '../../solver/ik/index.ts';
import { type ReplayMethod, type ReplayRow, replayGoalPath } from '../../solver/replay.ts';
import { pathSamples } from './figureModel.ts';
import { formatLive } from './liveValues.ts';
import { parseNumberOption, type TaskCheck } from './schema.ts';
import type { FigureHandle } from '../../widgets/lesson/types.ts';

export interface CheckResult { met: boolean; detail: string }


/** Where every replay of a figure's path starts: Θ₀ solved to the first waypoint (DLS, defaults). */
export function pathStart(fig: FigureHandle, samples = pathSamples(fig.config, fig.chain)): Float64Array {
  return solveIK(fig.chain, fig.config.theta0, { position: samples[0] }, { method: 'dls' }).theta;
}

/**
 * Replay a figure's goal path for some methods, as every path plot and check does: first solve
 * from Θ₀ to the first waypoint (DLS, default options), then one iteration per path sample
 * (see pathSamples) for each method, all from that same pose. The replay is the lecture's plain
 * iteration: no trust region on ‖dΘ‖ and no step rejection, so that the pseudoinverse's joint
 * speeds near a singularity are what they are.
 */
export function replayFigurePath(fig: FigureHandle, methods: readonly ReplayMethod[]): ReplayRow[] {
  const samples = pathSamples(fig.config, fig.chain);
  if (samples.length === 0) return [];
  const start = pathStart(fig, samples);
  const base = { ...LECTURE_ITERATION, ...(fig.config.maxStep !== undefined ? { maxStep: fig.config.maxStep } : {}) };
  return replayGoalPath(fig.chain, start, samples, methods.map((m) => ({ label: m.label, options: { ...base, ...m.options } })));
}

/** Peak ‖dΘ‖ and ‖J dΘ − dX‖ along a figure's path with DLS at λ (no variable damping). */
export function pathPeaks(fig: FigureHandle, lambda: number): { dtheta: number; track: number } {
  const rows = replayFigurePath(fig, [{ label: 'dls', options: { method: 'dls', lambda, variableDamping: false } }]);
  let dtheta = 0, track = 0;
  for (const r of rows) { dtheta = Math.max(dtheta, r.record.dThetaNorm); track = Math.max(track, r.record.trackingError); }
  return { dtheta, track };
}

const peakCache = new WeakMap<FigureHandle, Map<number, { dtheta: number; track: number }>>();

export function runCheck(check: TaskCheck, opts: ReadonlyMap<string, string>, fig: FigureHandle, status: string): CheckResult {
  const rec = fig.state().record;
  const value = parseNumberOption(opts.get('value') ?? 'NaN');
  // three significant digits, so that 0.00998 does not read as 0.010 beside "needs < 0.010"
  const f = (v: number) => (Number.isFinite(v) && v !== 0 && Math.abs(v) < 1e4 && Math.abs(v) >= 1e-3 ? String(Number(v.toPrecision(3))) : formatLive(v, 3));
  // thresholds as the author wrote them: 1000, not 1000.000
  const t = (v: number) => (Number.isInteger(v) && Math.abs(v) < 1e6 ? String(v) : formatLive(v, 3));
  switch (check) {
    case 'kappa-above':
      return { met: rec.kappa > value, detail: `κ is now ${f(rec.kappa)}; the task asks for κ > ${t(value)}.` };
    case 'sigma-min-below': {
      const s = rec.sigma[rec.sigma.length - 1];
      return { met: s < value, detail: `σ_min is now ${f(s)}; the task asks for σ_min < ${t(value)}.` };
    }
    case 'error-below':
      return { met: rec.positionError < value, detail: `‖G − E‖ is now ${f(rec.positionError)}; the task asks for less than ${t(value)}.` };
    case 'unreachable':
      return { met: status === 'unreachable', detail: status === 'unreachable' ? 'The solver reports: unreachable.' : `The solver reports: ${status === 'running' ? 'still iterating' : status}.` };
    case 'lambda-path': {
      const lambda = fig.lambda();
      let cache = peakCache.get(fig);
      if (!cache) peakCache.set(fig, (cache = new Map()));
      let p = cache.get(lambda);
      if (!p) { p = pathPeaks(fig, lambda); cache.set(lambda, p); }
      const maxd = parseNumberOption(opts.get('maxdtheta')!), maxt = parseNumberOption(opts.get('maxtrack')!);
      return {
        met: p.dtheta < maxd && p.track < maxt,
        detail: `With λ = ${f(lambda)} along the path: peak ‖dΘ‖ = ${f(p.dtheta)} (needs < ${f(maxd)}), largest ‖J dΘ − dX‖ = ${f(p.track)} (needs < ${f(maxt)}).`,
      };
    }
  }
}

/**
 * Scene tasks, checked on a figure's state by the solver (see TASK_CHECKS in schema.ts).
 * Each check returns whether it holds, and a sentence with the numbers, for the student.
 */
import { type PathSetup, pathSetup, tradeoffPoint } from '../goalPath.ts';
import type { FigureOptions } from './figure.ts';
import { formatNumber, formatTick } from '../format.ts';
import { type TaskCheck } from './schema.ts';
import { parseNumberOption } from './numberOption.ts';
import type { IKState } from '../ikModel.ts';
import { keysApart } from './keys.ts';

/** What a check reads of a figure. */
export interface CheckedFigure {
  readonly config: FigureOptions;
  state(): IKState;
  /** The keys set with Set key (controls=setkey), oldest first. */
  keysSet?(): readonly (readonly number[])[];
}

export interface CheckResult {
  met: boolean;
  detail: string;
}

const setupCache = new WeakMap<FigureOptions, PathSetup>();

/** Where every replay of a figure's path starts (pathSetup), once per figure. */
export function figurePathSetup(config: FigureOptions): PathSetup {
  let s = setupCache.get(config);
  if (!s) setupCache.set(config, (s = pathSetup(config.chain, config.theta0, config.path ?? [])));
  return s;
}

/** Peak ‖dΘ‖ and ‖J dΘ − dX‖ along a figure's path with DLS at λ, under the figure's safeguards. */
export function pathPeaks(
  config: FigureOptions,
  lambda: number,
): { dtheta: number; track: number } {
  const p = tradeoffPoint(config.chain, figurePathSetup(config), config, lambda);
  return { dtheta: p.peakDTheta, track: p.maxTracking };
}

/** check=self-motion: how close to its start the hand must stay, × the chain's scale. */
export const SELF_MOTION_HAND_TOLERANCE = 1e-3;

const peakCache = new WeakMap<FigureOptions, Map<number, { dtheta: number; track: number }>>();

export function runCheck(
  check: TaskCheck,
  opts: ReadonlyMap<string, string>,
  fig: CheckedFigure,
  status: string,
): CheckResult {
  const rec = fig.state().record;
  const value = parseNumberOption(opts.get('value') ?? 'NaN');
  // three significant digits, so that 0.00998 does not read as 0.010 beside "needs < 0.010"
  const f = (v: number) => formatNumber(v, { digits: 3 });
  // thresholds as the author wrote them: 1000, not 1000.000
  const t = (v: number) => formatTick(v);
  switch (check) {
    case 'kappa-above':
      return {
        met: rec.kappa > value,
        detail: `κ is now ${f(rec.kappa)}; the task asks for κ > ${t(value)}.`,
      };
    case 'sigma-min-below': {
      const s = rec.sigma[rec.sigma.length - 1];
      return {
        met: s < value,
        detail: `σmin is now ${f(s)}; the task asks for σmin < ${t(value)}.`,
      };
    }
    case 'error-below':
      return {
        met: rec.positionError < value,
        detail: `‖G − E‖ is now ${f(rec.positionError)}; the task asks for less than ${t(value)}.`,
      };
    case 'unreachable':
      return {
        met: status === 'unreachable',
        detail:
          status === 'unreachable'
            ? 'The solver reports: unreachable.'
            : `The solver reports: ${status === 'running' ? 'still iterating' : status}.`,
      };
    case 'self-motion': {
      // the pose moved by more than value from the start, with the hand still on the start goal
      const st = fig.state(),
        n = st.chain.jointCount,
        c = fig.config;
      const moved = Math.hypot(...Array.from(st.theta, (x, j) => x - c.theta0[j]));
      const g = c.goal0;
      const e = st.frames;
      const off = g
        ? Math.hypot(g[0] - e[16 * n + 12], g[1] - e[16 * n + 13], g[2] - e[16 * n + 14])
        : Infinity;
      const still = off < SELF_MOTION_HAND_TOLERANCE * st.chain.scale;
      return {
        met: moved > value && still,
        detail: `The joints have moved ‖Θ − Θ₀‖ = ${f(moved)} rad from the start (the task asks for more than ${t(value)}), and the hand is ${f(off)} from where it started${still ? '' : ': it has to stay put'}.`,
      };
    }
    case 'keys-set': {
      // at least `value` keys set whose tips are more than `apart` apart: posing, not pressing Set key N times
      const keys = fig.keysSet?.() ?? [],
        apart = parseNumberOption(opts.get('apart') ?? 'NaN');
      const counted = keysApart(fig.config.chain, keys, apart).length;
      const unit = (k: number) => `${k} key${k === 1 ? '' : 's'}`;
      return {
        met: counted >= value,
        detail: `${keys.length === 0 ? 'No keys set yet' : `You have set ${unit(keys.length)}, and ${counted === keys.length ? (counted === 1 ? 'it counts' : 'all count') : `${counted} count`}`} (a key counts when its tip is more than ${t(apart)} from every counted key's tip). The task asks for ${value} that count.`,
      };
    }
    case 'lambda-path': {
      const lambda = fig.state().lambda;
      let cache = peakCache.get(fig.config);
      if (!cache) peakCache.set(fig.config, (cache = new Map()));
      let p = cache.get(lambda);
      if (!p) {
        p = pathPeaks(fig.config, lambda);
        cache.set(lambda, p);
      }
      const maxd = parseNumberOption(opts.get('maxdtheta')!),
        maxt = parseNumberOption(opts.get('maxtrack')!);
      return {
        met: p.dtheta < maxd && p.track < maxt,
        detail: `With λ = ${f(lambda)} along the path: peak ‖dΘ‖ = ${f(p.dtheta)} (needs < ${f(maxd)}), largest ‖J dΘ − dX‖ = ${f(p.track)} (needs < ${f(maxt)}).`,
      };
    }
  }
}

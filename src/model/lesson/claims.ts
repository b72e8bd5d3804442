/**
 * Numbers quoted in a lesson's prose, checked against the solver when the lesson is built. A
 * lesson writes the number as it wants it read, and says how the solver gets it:
 *
 *   {{0.217 err figure=full steps=1}}        ‖G − E‖ of figure `full` after one Step
 *   {{1.014 kappa figure=pose theta=0.5,135deg}}
 *   {{1.15 path-peak-dtheta figure=side method=pinv}}
 *
 * The build replaces the braces with the number as written (1.2e-7 reads 1.2·10⁻⁷) and fails,
 * with file:line, when the solver's value does not round to it. So no quoted number can drift
 * from what the figures do. Pure TypeScript: the build runs it in Node.
 *
 * A claim is: the written number, a metric, then options.
 *   figure=ID (required) the figure (defined above the claim) whose start state it begins from;
 *   theta=a,b,…          set Θ first (a number with "deg" is in degrees);
 *   goal=x,y[,z]         set G; lambda=, method=, maxstep=, safeguards= (a list, or none);
 *   steps=N              press Step N times (one iteration each, as the figure does);
 *   run=solve            iterate to the end of the solve;
 *   tol=T or tol=P%      accept |value − written| ≤ T (or P % of it) instead of half a unit of
 *                        the last written digit (for "about" numbers);
 *   scale=S              compare value × S (e.g. scale=1000 for a length written in mm).
 * The metrics: every live name of liveValues.ts (err, kappa, sigma2, dtheta, track, x, theta1,
 * J1_2, …), and
 *   presses until=goal|converged|stopped|kappa>V   Step presses until that holds (at most 1000);
 *   iterations                                      the solve's iterations so far;
 *   path-peak-dtheta, path-peak-index, path-median-dtheta, path-max-track, path-samples,
 *   path-max-miss (where=all|reachable|unreachable)   one replay of the figure's path (method=,
 *                                                   lambda=), as its path plots replay it;
 *   sweeps, sweep-offness (sweep=K)                 the one-sided Jacobi SVD of the task J;
 *   keys-max-offline, keys-path-length,
 *   keys-velocity-jump (interp=)                    the figure's keys, in-betweened by its interp (or
 *                                                   interp=linear|spline|goals): the tip's largest distance
 *                                                   from the straight line between its two keys' tips,
 *                                                   the length of the tip's path, and the largest change
 *                                                   of the joints' velocity from a frame to the next (rad/s);
 *   step-miss (alpha=A)                             the step-error plot at α = A (default 1): one
 *                                                   step dX = α(G − E) from the pose reached, and its
 *                                                   linearization error ‖f(Θ + dΘ) − (E + dX)‖.
 */
import { formatNumber } from '../format.ts';
import { replayMethod, replayPath } from '../goalPath.ts';
import {
  type ReplayMethod,
  type IKMethod,
  IK_METHODS,
  NULL_SPACE_OBJECTIVES,
  type NullSpaceObjective,
  SAFEGUARDS,
  type Safeguard,
  computeFrames,
  outOfReach,
} from '../../solver/index.ts';
import { stepErrorCurve, sweepData } from '../plotData.ts';
import { FIGURE_INTERPOLATIONS, type FigureInterpolation } from './keys.ts';
import { keyStats } from './inbetweens.ts';
import { figurePathSetup } from './checks.ts';
import { Figure, type FigureOptions } from './figure.ts';
import { LIVE_PATTERNS, liveValue } from './liveValues.ts';
import { parseAttributes } from './schema.ts';
import { parseAngleOption, parseNumberOption } from './numberOption.ts';

export class ClaimError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ClaimError';
  }
}

export const CLAIM_METRICS = [
  'presses',
  'iterations',
  'path-peak-dtheta',
  'path-peak-index',
  'path-median-dtheta',
  'path-max-track',
  'path-samples',
  'path-max-miss',
  'path-drift',
  'keys-max-offline',
  'keys-path-length',
  'keys-velocity-jump',
  'sweeps',
  'sweep-offness',
  'step-miss',
] as const;
const CLAIM_OPTIONS = [
  'figure',
  'theta',
  'goal',
  'lambda',
  'method',
  'maxstep',
  'safeguards',
  'steps',
  'run',
  'tol',
  'scale',
  'until',
  'where',
  'sweep',
  'alpha',
  'weight',
  'nullspace',
  'laps',
  'interp',
] as const;
const MAX_PRESSES = 1000;

export interface Claim {
  /** The number as the lesson writes it. */
  readonly written: string;
  readonly value: number;
  readonly metric: string;
  readonly options: ReadonlyMap<string, string>;
}

const WRITTEN = /^[-−]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i;

/** Read `{{…}}`'s content: the written number, the metric, the options. */
export function parseClaim(content: string): Claim {
  const m = /^\s*(\S+)\s+([A-Za-z][\w-]*)(.*)$/.exec(content);
  if (!m)
    throw new ClaimError(
      `a quoted number is {{number metric figure=… options}} (got "{{${content}}}")`,
    );
  const [, written, metric, rest] = m;
  if (!WRITTEN.test(written))
    throw new ClaimError(
      `"${written}" is not a number as a lesson writes one (digits, a point, an optional e-7)`,
    );
  const known =
    CLAIM_METRICS.includes(metric as (typeof CLAIM_METRICS)[number]) ||
    LIVE_PATTERNS.some((p) => p.re.test(metric));
  if (!known)
    throw new ClaimError(
      `unknown metric ${metric}: a live name (lessons/README.md) or one of ${CLAIM_METRICS.join(', ')}`,
    );
  let options: Map<string, string>;
  try {
    options = parseAttributes(rest);
  } catch (e) {
    throw new ClaimError((e as Error).message);
  }
  for (const k of options.keys())
    if (!(CLAIM_OPTIONS as readonly string[]).includes(k))
      throw new ClaimError(`unknown option ${k} (known: ${CLAIM_OPTIONS.join(', ')})`);
  if (!options.has('figure'))
    throw new ClaimError('a quoted number needs figure=… (the figure it is measured on)');
  return { written, value: Number(written.replace('−', '-')), metric, options };
}

/** The number as the page shows it: − for minus, 1.2·10⁻⁷ for 1.2e-7. */
export function claimText(c: Claim): string {
  if (/e/i.test(c.written)) {
    const [m] = c.written.split(/e/i);
    const digits = m.replace(/^[-−]/, '').replace('.', '').replace(/^0+/, '').length || 1;
    return formatNumber(c.value, { digits });
  }
  return c.written.replace('-', '−');
}

/** Half a unit of the last written digit (0.217 → 0.0005; 28 → 0.5; 1.2e-7 → 0.05e-7). */
function writtenSlack(written: string): number {
  const w = written.replace('−', '-');
  const [mant, exp] = w.split(/e/i);
  const decimals = mant.includes('.') ? mant.split('.')[1].length : 0;
  return 0.5 * 10 ** (-decimals + (exp ? Number(exp) : 0));
}

function numbers(s: string, what: string): number[] {
  return s.split(',').map((t) => {
    const v = parseAngleOption(t);
    if (!Number.isFinite(v)) throw new ClaimError(`${what}: "${t}" is not a number`);
    return v;
  });
}

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
}

/** The method of a path metric: method= (default the figure's), λ= (default the figure's). */
function pathMethod(
  c: Claim,
  config: FigureOptions,
  o: { method?: IKMethod; lambda?: number; safeguards: readonly Safeguard[] },
): ReplayMethod {
  const method = o.method ?? config.method;
  return replayMethod(
    { maxStep: config.maxStep, safeguards: o.safeguards, extras: config.extras },
    method,
    method === 'dls' ? (o.lambda ?? config.lambda) : undefined,
  );
}

/** The solver's value of a claim, on the figure `config`, and what was computed, in words. */
export function evaluateClaim(
  c: Claim,
  figureConfig: FigureOptions,
): { value: number; what: string } {
  const o = c.options;
  const what: string[] = [`${c.metric} of figure ${figureConfig.id}`];
  // weight= and nullspace= change the figure's extras (its solver options beyond the settings)
  let config = figureConfig;
  if (o.has('weight')) {
    if (!config.orientation)
      throw new ClaimError(`weight=: figure ${config.id} has no orientation goal`);
    const w = numbers(o.get('weight')!, 'weight')[0];
    if (!(w > 0)) throw new ClaimError(`weight=${o.get('weight')}: a number > 0`);
    config = { ...config, extras: { ...config.extras, orientationWeight: w } };
    what.push(`w = ${w}`);
  }
  if (o.has('nullspace')) {
    const ns = o.get('nullspace')!;
    if (!(NULL_SPACE_OBJECTIVES as readonly string[]).includes(ns))
      throw new ClaimError(`nullspace=${ns}: one of ${NULL_SPACE_OBJECTIVES.join(', ')}`);
    config = {
      ...config,
      extras:
        ns === 'off'
          ? { ...config.extras, nullSpace: 'off' }
          : {
              nullSpaceTarget: Array.from(config.theta0),
              ...config.extras,
              nullSpace: ns as NullSpaceObjective,
            },
    };
    what.push(`null space ${ns}`);
  }
  const fig = new Figure(config),
    m = fig.model;
  const method = o.has('method') ? o.get('method')! : undefined;
  if (method !== undefined && !(IK_METHODS as readonly string[]).includes(method))
    throw new ClaimError(`method=${method}: one of ${IK_METHODS.join(', ')}`);
  let safeguards: Safeguard[] = [...config.safeguards];
  if (o.has('safeguards')) {
    const raw = o.get('safeguards')!;
    safeguards = raw === 'none' ? [] : (raw.split(',').map((x) => x.trim()) as Safeguard[]);
    for (const s of safeguards)
      if (!SAFEGUARDS.includes(s))
        throw new ClaimError(`safeguards: ${s} is not one of ${SAFEGUARDS.join(', ')}, or none`);
  }
  const lambda = o.has('lambda') ? numbers(o.get('lambda')!, 'lambda')[0] : undefined;
  try {
    if (method) {
      m.setMethod(method as IKMethod);
      what.push(`method ${method}`);
    }
    if (lambda !== undefined) {
      m.setLambda(lambda);
      what.push(`λ = ${lambda}`);
    }
    if (o.has('maxstep')) m.setMaxStep(numbers(o.get('maxstep')!, 'maxstep')[0]);
    if (o.has('safeguards')) m.setSafeguards(safeguards);
    if (o.has('theta')) {
      m.setTheta(numbers(o.get('theta')!, 'theta'));
      what.push(`Θ = (${o.get('theta')})`);
    }
    if (o.has('goal')) {
      m.setGoal(numbers(o.get('goal')!, 'goal'));
      what.push(`G = (${o.get('goal')})`);
    }
  } catch (e) {
    if (e instanceof ClaimError) throw e;
    throw new ClaimError((e as Error).message);
  }
  m.setMode('step');
  const steps = o.has('steps') ? numbers(o.get('steps')!, 'steps')[0] : 0;
  if (!Number.isInteger(steps) || steps < 0 || steps > MAX_PRESSES)
    throw new ClaimError(`steps=${o.get('steps')}: a whole number from 0 to ${MAX_PRESSES}`);
  for (let i = 0; i < steps; i++) m.step(1);
  if (steps) what.push(`after ${steps} step${steps === 1 ? '' : 's'}`);
  if (o.get('run') === 'solve') {
    for (let i = 0; i < 100 && m.state().status === 'running'; i++) m.step(100);
    what.push('solved to the end');
  } else if (o.has('run')) throw new ClaimError(`run=${o.get('run')}: only run=solve`);

  const s = m.state();
  let value: number;
  if (c.metric === 'presses') {
    const until = o.get('until') ?? 'goal';
    const k = /^kappa>(.+)$/.exec(until);
    const kv = k ? parseNumberOption(k[1]) : NaN;
    const holds = () => {
      const t = m.state();
      if (until === 'goal') return t.record.positionError < t.tolerance;
      if (until === 'converged') return t.status === 'converged';
      if (until === 'stopped') return t.status !== 'running';
      if (k && Number.isFinite(kv)) return t.record.kappa > kv;
      throw new ClaimError(`until=${until}: goal, converged, stopped or kappa>V`);
    };
    let n = 0;
    while (!holds()) {
      if (++n > MAX_PRESSES)
        throw new ClaimError(`presses until ${until}: not within ${MAX_PRESSES} presses`);
      m.step(1);
    }
    value = n;
    what.push(`Step presses until ${until}`);
  } else if (c.metric === 'iterations') {
    value = s.iterations;
  } else if (c.metric.startsWith('path-')) {
    if (!config.path)
      throw new ClaimError(`${c.metric} needs a figure with a path=… (${config.id} has none)`);
    const setup = figurePathSetup(config);
    // laps=N: the path walked N times over (a closed path, for path-drift)
    const laps = o.has('laps') ? numbers(o.get('laps')!, 'laps')[0] : 1;
    if (!Number.isInteger(laps) || laps < 1 || laps > 100)
      throw new ClaimError(`laps=${o.get('laps')}: a whole number from 1 to 100`);
    const lapped =
      laps === 1
        ? setup
        : { ...setup, samples: Array.from({ length: laps }, () => setup.samples).flat() };
    if (laps > 1) what.push(`${laps} laps`);
    const rows = replayPath(config.chain, lapped, [
      pathMethod(c, config, { method: method as IKMethod | undefined, lambda, safeguards }),
    ]);
    const d = rows.map((r) => r.record.dThetaNorm);
    if (c.metric === 'path-samples') value = setup.samples.length;
    else if (c.metric === 'path-peak-dtheta') value = Math.max(...d);
    else if (c.metric === 'path-peak-index') value = d.indexOf(Math.max(...d));
    else if (c.metric === 'path-median-dtheta') value = median(d);
    else if (c.metric === 'path-max-track')
      value = Math.max(...rows.map((r) => r.record.trackingError));
    else if (c.metric === 'path-drift') {
      // ‖Θ_end − Θ_start‖: how far the pose is from where the path began, after walking it
      const end = rows[rows.length - 1].record.theta;
      value = Math.hypot(...Array.from(end, (t, j) => t - setup.start[j]));
    } else {
      // path-max-miss: ‖sample − E‖ after each iteration's step
      const where = o.get('where') ?? 'all';
      if (!['all', 'reachable', 'unreachable'].includes(where))
        throw new ClaimError(`where=${where}: all, reachable or unreachable`);
      const n = config.chain.n,
        f = new Float64Array(16 * (n + 1));
      let worst = 0;
      for (const r of rows) {
        const far = outOfReach(config.chain, r.goal, 1e-9) !== 'no';
        if ((where === 'reachable' && far) || (where === 'unreachable' && !far)) continue;
        computeFrames(config.chain, r.record.theta, f);
        worst = Math.max(
          worst,
          Math.hypot(
            r.goal[0] - f[16 * n + 12],
            r.goal[1] - f[16 * n + 13],
            r.goal[2] - f[16 * n + 14],
          ),
        );
      }
      value = worst;
      what.push(`(${where} samples)`);
    }
    what.push(
      `along the path, ${method ?? config.method}${(method ?? config.method) === 'dls' ? ` at λ = ${lambda ?? config.lambda}` : ''}`,
    );
  } else if (c.metric.startsWith('keys-')) {
    // the tip over the in-betweens of the figure's keys (by its interp, or interp=): how far it
    // strays from the straight line between the tips of the two keys it lies between, and how far it travels
    const k = config.keys;
    if (!k) throw new ClaimError(`${c.metric} needs a figure with keys=… (${config.id} has none)`);
    const interp = (o.get('interp') ?? k.interp) as FigureInterpolation;
    if (!(FIGURE_INTERPOLATIONS as readonly string[]).includes(interp))
      throw new ClaimError(`interp=${interp}: one of ${FIGURE_INTERPOLATIONS.join(', ')}`);
    const st = keyStats(config.chain, k.poses, interp, k.frames);
    value =
      c.metric === 'keys-max-offline'
        ? st.maxOffline
        : c.metric === 'keys-path-length'
          ? st.pathLength
          : st.velocityJump;
    what.push(`${interp} in-betweens`);
  } else if (c.metric === 'step-miss') {
    // as the step-error plot draws it (src/plots/stepError.ts), at one α
    const alpha = numbers(o.get('alpha') ?? '1', 'alpha')[0];
    if (!(alpha > 0 && alpha <= 1))
      throw new ClaimError(`alpha=${o.get('alpha')}: a number in (0, 1]`);
    const curve = s.goal
      ? stepErrorCurve(
          config.chain,
          s.theta,
          s.goal,
          { method: s.method, lambda: s.lambda, safeguards: s.safeguards },
          [alpha],
          s.tolerance,
        )
      : null;
    if (!curve)
      throw new ClaimError(
        `step-miss: figure ${config.id} has no step to take here (E is at G, or there is no goal)`,
      );
    value = curve.linearization[0];
    what.push(`one step of α = ${alpha}`);
  } else if (c.metric === 'sweeps' || c.metric === 'sweep-offness') {
    const r = sweepData(s.record.J, s.record.m, config.chain.n);
    if (c.metric === 'sweeps') value = r.sweeps;
    else {
      const k = numbers(o.get('sweep') ?? '1', 'sweep')[0];
      if (!(k >= 1 && k <= r.offness.length))
        throw new ClaimError(`sweep=${k}: the SVD took ${r.offness.length} sweeps`);
      value = r.offness[k - 1];
    }
  } else {
    const v = liveValue(c.metric, s);
    if (v === undefined)
      throw new ClaimError(`${c.metric}: no such number for figure ${config.id}`);
    value = v;
  }
  const scale = o.has('scale') ? numbers(o.get('scale')!, 'scale')[0] : 1;
  return { value: value * scale, what: what.join(', ') };
}

/** Whether the solver's value rounds to the written number (or is within tol=). */
export function claimHolds(c: Claim, value: number): boolean {
  const tol = c.options.get('tol');
  let slack = writtenSlack(c.written);
  if (tol !== undefined) {
    const pct = /^(.+)%$/.exec(tol);
    const t = parseNumberOption(pct ? pct[1] : tol);
    if (!(t >= 0)) throw new ClaimError(`tol=${tol}: a number ≥ 0, or a percentage like 5%`);
    slack = pct ? (Math.abs(c.value) * t) / 100 : t;
  }
  return (
    Number.isFinite(value) &&
    Math.abs(value - c.value) <= slack * (1 + 1e-9) + 1e-15 * Math.abs(c.value)
  );
}

/** Check one claim; returns the text to print, or throws a ClaimError that says what the solver gives. */
export function checkClaim(content: string, figure: (id: string) => FigureOptions | null): string {
  const c = parseClaim(content);
  const id = c.options.get('figure')!;
  const config = figure(id);
  if (!config)
    throw new ClaimError(`figure=${id}: there is no ::: figure id=${id} above this number`);
  const r = evaluateClaim(c, config);
  if (!claimHolds(c, r.value)) {
    throw new ClaimError(
      `the lesson says ${c.written}, but the solver gives ${formatNumber(r.value, { digits: 6 })} (${r.what})`,
    );
  }
  return claimText(c);
}

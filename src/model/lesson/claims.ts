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
 *   play-kappa-end, play-kappa-peak, play-max-lag   the figure's path as its Play plays it
 *                                                   (figurePathPlay: orientation goal kept): κ at
 *                                                   the end, its largest, the largest ‖G − E‖;
 *   sweeps, sweep-offness (sweep=K)                 the one-sided Jacobi SVD of the task J;
 *   keys-max-offline, keys-path-length,
 *   keys-velocity-jump (interp=)                    the figure's keys, in-betweened by its interp (or
 *                                                   interp=linear|spline|goals): the tip's largest distance
 *                                                   from the straight line between its two keys' tips,
 *                                                   the length of the tip's path, and the largest change
 *                                                   of the joints' velocity from a frame to the next (rad/s);
 *   step-miss (alpha=A)                             the step-error plot at α = A (default 1): one
 *                                                   step dX = α(G − E) from the pose reached, and its
 *                                                   linearization error ‖f(Θ + dΘ) − (E + dX)‖;
 *   solutions, solutions-in-limits, solution-shown,
 *   solutionK-degJ                                  a puma6 figure's goal solved in closed form
 *                                                   (solutions.ts): how many solutions, how many
 *                                                   within the limits, which one the pose is (1-based,
 *                                                   0 for none), θ_J of solution K in degrees.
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
import { figurePathPlay } from './pathPlay.ts';
import { Figure, type FigureOptions, figureModel, parseJointValues } from './figure.ts';
import { LIVE_PATTERNS, liveValue } from './liveValues.ts';
import { parseAttributes } from './schema.ts';
import { parseAngleOption, parseNumberOption } from './numberOption.ts';
import { SOLUTION_METRIC, solutionMetric } from './solutions.ts';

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
  'play-kappa-end',
  'play-kappa-peak',
  'play-max-lag',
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
  /** The number as the lesson writes it (without a bound's < or >). */
  readonly written: string;
  readonly value: number;
  /** `{{<B …}}` claims the value is below B, `{{>B …}}` above it; a plain claim has none. */
  readonly bound?: '<' | '>';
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
  const [, quoted, metric, rest] = m;
  const bound = quoted[0] === '<' || quoted[0] === '>' ? quoted[0] : undefined;
  const written = bound ? quoted.slice(1) : quoted;
  if (!WRITTEN.test(written))
    throw new ClaimError(
      `"${written}" is not a number as a lesson writes one (digits, a point, an optional e-7)`,
    );
  const known =
    CLAIM_METRICS.includes(metric as (typeof CLAIM_METRICS)[number]) ||
    LIVE_PATTERNS.some((p) => p.re.test(metric)) ||
    SOLUTION_METRIC.test(metric);
  if (!known)
    throw new ClaimError(
      `unknown metric ${metric}: a live name (lessons/README.md), one of ${CLAIM_METRICS.join(', ')}, or solutions, solutions-in-limits, solution-shown, solutionK-degJ`,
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
  if (bound && options.has('tol'))
    throw new ClaimError(
      `a bound {{${bound}${written} …}} has no tolerance: the value must be ${bound === '<' ? 'below' : 'above'} ${written}; leave out tol=`,
    );
  return {
    written,
    value: Number(written.replace('−', '-')),
    ...(bound ? { bound } : {}),
    metric,
    options,
  };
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

/** The written number's mantissa decimals and exponent: 0.217 → (3, 0), 1.2e-7 → (1, −7), 28 → (0, 0). */
function writtenDigits(written: string): { decimals: number; exp: number; whole: boolean } {
  const [mant, exp] = written.replace('−', '-').split(/e/i);
  return {
    decimals: mant.includes('.') ? mant.split('.')[1].length : 0,
    exp: exp ? Number(exp) : 0,
    // a whole number as written: no point, no exponent (5, 28, 1200, 0)
    whole: !mant.includes('.') && exp === undefined,
  };
}

/** Half a unit of the last written digit (0.217 → 0.0005; 28 → 0.5; 1.2e-7 → 0.05e-7). */
function writtenSlack(written: string): number {
  const { decimals, exp } = writtenDigits(written);
  return 0.5 * 10 ** (-decimals + exp);
}

/**
 * One unit of the written number's last significant digit: 0.217 → 0.001, 1.2e-7 → 10⁻⁸, 28 → 1,
 * and 1200 → 100, 3000 → 1000 (a whole number's trailing zeros hold places, they are not digits
 * read), 0 → 1.
 */
function lastDigitUnit(written: string): number {
  const { decimals, exp, whole } = writtenDigits(written);
  let u = 10 ** (-decimals + exp);
  if (whole) {
    const digits = written.replace(/^[-−]/, '');
    const zeros = /0*$/.exec(digits)![0].length;
    if (zeros < digits.length) u = 10 ** zeros;
  }
  return u;
}

/** A quoted number holds its value to this fraction of itself, at most (see quoteProblem). */
export const QUOTE_RELATIVE_SLACK = 0.1;
/** A value within this of the written number (relative, and absolute near 0) is the written number exactly. */
const EXACT_RELATIVE = 1e-9,
  EXACT_ABSOLUTE = 1e-12;

/** The slack a claim allows: tol= (absolute or a percentage), or half a unit of the last written digit. */
function claimSlack(c: Claim): number {
  const tol = c.options.get('tol');
  if (tol === undefined) return writtenSlack(c.written);
  const pct = /^(.+)%$/.exec(tol);
  const t = parseNumberOption(pct ? pct[1] : tol);
  if (!(t >= 0)) throw new ClaimError(`tol=${tol}: a number ≥ 0, or a percentage like 5%`);
  return pct ? (Math.abs(c.value) * t) / 100 : t;
}

/** Whether the value is the written number itself (a count, an angle the figure sets, x = 1). */
function isExact(c: Claim, value: number): boolean {
  return Math.abs(value - c.value) <= EXACT_RELATIVE * Math.abs(c.value) + EXACT_ABSOLUTE;
}

/** A short number for messages: 6 significant digits, no trailing zeros, e-notation when small. */
function short(x: number): string {
  if (x === 0) return '0';
  const a = Math.abs(x);
  const t =
    a < 1e-3 || a >= 1e6
      ? x.toExponential(2).replace(/\.?0+e/, 'e')
      : String(Number(x.toPrecision(6)));
  return t.replace(/^-/, '−');
}

/** The value written with enough digits that half a unit of the last one is within QUOTE_RELATIVE_SLACK of it. */
function digitsFor(value: number, written: string): string {
  const a = Math.abs(value);
  if (a === 0) return '0';
  const enough = (decimals: number, exp: number) =>
    0.5 * 10 ** (exp - decimals) <= QUOTE_RELATIVE_SLACK * a;
  // as a mantissa and an exponent when the author wrote one (1e-5), or when the value is small
  if (writtenDigits(written).exp !== 0 || a < 1e-3) {
    for (let k = 0; k < 15; k++) {
      const t = value.toExponential(k);
      if (enough(k, Number(t.split('e')[1]))) return t.replace('e+', 'e');
    }
  }
  for (let d = 0; d < 15; d++) if (enough(d, 0)) return value.toFixed(d);
  return String(value);
}

/** A number of one digit as an author writes it: (4, −8) → 4e-8, (2, −1) → 0.2, (1, 1) → 10. */
function oneDigit(m: number, e: number): string {
  if (m === 10) [m, e] = [1, e + 1];
  return e < -3 || e > 5 ? `${m}e${e}` : String(Number((m * 10 ** e).toPrecision(2)));
}

/**
 * Bounds just past |value| for `{{<B …}}`: the nearest of one digit (0.186 → 0.2, 3.93e-8 → 4e-8)
 * and the next power of ten (1, 1e-7), which a text is likelier to say.
 */
function boundsFor(value: number, metric: string): string {
  const a = Math.abs(value);
  const e = Math.floor(Math.log10(a));
  const near = oneDigit(Math.floor(a / 10 ** e + 1e-9) + 1, e),
    ten = oneDigit(1, e + 1);
  return near === ten
    ? `{{<${near} ${metric} …}}`
    : `{{<${near} ${metric} …}} or {{<${ten} ${metric} …}}`;
}

/**
 * Why a claim that the value satisfies proves less than it says, or null. The rules (the guide's
 * "Quoted numbers"):
 *   1. the slack t (half a unit of the last written digit, or tol=) is at most a tenth of the
 *      number, |v| / 10 (so a written 0 allows none): "1" for 0.927 and "0" for 0.186 say more
 *      than the check knows. A value that is the written number exactly (to 10⁻⁹) needs no
 *      slack: 5 presses, θ = 90°, x = 1 pass as written;
 *   2. tol= is less than one unit of the last significant digit written: {{1382 … tol=1%}}
 *      (±13.8) cannot tell 1382 from 1381, so write what it tells apart, 1400;
 *   3. a tol= of |v| or more proves only a bound: write the bound, {{<B …}}.
 */
export function quoteProblem(c: Claim, value: number): string | null {
  if (c.bound) return null;
  const t = claimSlack(c),
    v = Math.abs(c.value),
    tol = c.options.get('tol');
  if (tol !== undefined) {
    if (t >= v)
      return `tol=${tol} (±${short(t)}) is as large as ${c.written} itself, so the check proves only that the value is ${c.value - t <= 0 ? `below ${short(c.value + t)}` : `between ${short(c.value - t)} and ${short(c.value + t)}`}: write a bound the solver's ${short(value)} is below, ${boundsFor(value || c.value + t, c.metric)} (the page shows the number; say "below" in the text), or the value with its digits, ${digitsFor(value, c.written)}`;
    const u = lastDigitUnit(c.written);
    if (t >= u) {
      const e = value.toExponential(2).replace('e+', 'e');
      return `tol=${tol} (±${short(t)}) is wider than a unit of the last digit of ${c.written} (${short(u)}): the check cannot tell ${c.written} from its neighbours at that digit. Leave out tol= and write the solver's value as far as you mean it, ${digitsFor(value, c.written)}${e !== digitsFor(value, c.written) ? ` or ${e}` : ''}, or write only the digits a tol= tells apart (the trailing zeros of a whole number are not digits: 1200 with tol=5%)`;
    }
  }
  if (isExact(c, value)) return null;
  if (t > QUOTE_RELATIVE_SLACK * v * (1 + 1e-9)) {
    if (v === 0)
      return `a written ${c.written} accepts anything from ${short(-t)} to ${short(t)}, and the solver gives ${short(value)}, not 0: write its digits, {{${digitsFor(value, c.written)} ${c.metric} …}}${value > 0 ? `, or a bound it is below, ${boundsFor(value, c.metric)} (say "below" in the text)` : ''}`;
    return `the written digits allow ±${short(t)}, more than a tenth of ${c.written}, and the solver gives ${short(value)}, not ${c.written} exactly: write ${digitsFor(value, c.written)}${tol === undefined ? '' : ` (without tol=)`}, which holds it to a tenth of itself`;
  }
  return null;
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
      // numbers() for its message on a non-number; parseJointValues for the units of each joint
      numbers(o.get('theta')!, 'theta');
      m.setTheta(parseJointValues(figureConfig.chain, o.get('theta')!, 'theta'));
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
      const n = config.chain.jointCount,
        f = new Float64Array(16 * config.chain.frameCount);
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
  } else if (c.metric.startsWith('play-')) {
    // the figure's path as its Play plays it (figurePathPlay: its model, orientation goal kept)
    if (!config.path)
      throw new ClaimError(`${c.metric} needs a figure with a path=… (${config.id} has none)`);
    const p = figurePathPlay(config, figureModel);
    value =
      c.metric === 'play-kappa-end'
        ? p.kappa[p.kappa.length - 1]
        : c.metric === 'play-kappa-peak'
          ? Math.max(...p.kappa)
          : Math.max(...p.positionError);
    what.push('along the path, as Play plays it');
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
  } else if (SOLUTION_METRIC.test(c.metric)) {
    // the closed-form solutions of a puma6 figure's goal (solutions.ts)
    const v = solutionMetric(c.metric, s);
    if (typeof v === 'string') throw new ClaimError(v);
    value = v;
  } else {
    const v = liveValue(c.metric, s);
    if (v === undefined)
      throw new ClaimError(`${c.metric}: no such number for figure ${config.id}`);
    value = v;
  }
  const scale = o.has('scale') ? numbers(o.get('scale')!, 'scale')[0] : 1;
  return { value: value * scale, what: what.join(', ') };
}

/** Whether the solver's value rounds to the written number (or is within tol=, or past the bound). */
export function claimHolds(c: Claim, value: number): boolean {
  if (!Number.isFinite(value)) return false;
  if (c.bound === '<') return value < c.value;
  if (c.bound === '>') return value > c.value;
  const slack = claimSlack(c);
  return Math.abs(value - c.value) <= slack * (1 + 1e-9) + 1e-15 * Math.abs(c.value);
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
      c.bound
        ? `the lesson says ${c.bound === '<' ? 'below' : 'above'} ${c.written}, but the solver gives ${formatNumber(r.value, { digits: 6 })} (${r.what})`
        : `the lesson says ${c.written}, but the solver gives ${formatNumber(r.value, { digits: 6 })} (${r.what})`,
    );
  }
  const loose = quoteProblem(c, r.value);
  if (loose) throw new ClaimError(loose);
  return claimText(c);
}

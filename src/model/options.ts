/**
 * The option table of the pages: every setting of the IK model with its default, its range and
 * what it means, in one place. The model's setters, the URL state, the playground's panel and
 * the lesson figures read it; none has a copy of a rule. Pure TypeScript.
 */
import {
  type Chain,
  IK_METHODS,
  type IKMethod,
  SAFEGUARDS,
  type Safeguard,
  defaultLambda as solverDefaultLambda,
  defaultTolerance,
  treeReach,
  ANY_PRESET_KEY_HELP,
  parseAnyPresetKey,
  MIN_NORMAL,
  isSubnormal,
} from '../solver/index.ts';

export type Mode = 'live' | 'step' | 'pause';
export const MODES: readonly Mode[] = ['live', 'step', 'pause'];

/**
 * The compare arm: off, a given method, or 'auto': the pseudoinverse, or DLS when the main arm
 * already uses the pseudoinverse (so that the two arms always differ).
 */
export type CompareSetting = 'off' | 'auto' | IKMethod;
export const COMPARE_SETTINGS: readonly CompareSetting[] = ['off', 'auto', ...IK_METHODS];

/** The method the compare arm runs for a setting and the main arm's method, or null when off. */
export function ghostMethod(compare: CompareSetting, method: IKMethod): IKMethod | null {
  if (compare === 'off') return null;
  if (compare === 'auto') return method === 'pinv' ? 'dls' : 'pinv';
  return compare;
}

export const METHOD_NAMES: Readonly<Record<IKMethod, string>> = Object.freeze({
  dls: 'damped least squares',
  pinv: 'pseudoinverse',
  sdls: 'selectively damped least squares',
  transpose: 'Jacobian transpose',
  ccd: 'cyclic coordinate descent (CCD)',
});
export const METHOD_SHORT: Readonly<Record<IKMethod, string>> = Object.freeze({
  dls: 'DLS',
  pinv: 'pinv',
  sdls: 'SDLS',
  transpose: 'Jᵀ',
  ccd: 'CCD',
});

/** Solver time a page allows per animation frame in live mode (ms), and at most this many iterations. */
export const FRAME_BUDGET_MS = 4;
export const MAX_STEPS_PER_FRAME = 60;

/** Iterations a page allows per goal before it says 'max-iterations'. */
export const PAGE_MAX_ITERATIONS = 10_000;

/** λ (or λ_max with variable damping), absolute: 0 … LAMBDA_MAX_FACTOR × the chain's scale. */
export const LAMBDA_MAX_FACTOR = 10;
/** The λ slider: position 0 is λ = 0, positions 1 … LAMBDA_SLIDER_STEPS are 10^LAMBDA_DECADES[0 … 1] × the chain's scale. */
export const LAMBDA_SLIDER_STEPS = 400;
export const LAMBDA_DECADES: readonly [number, number] = [-4, 0];

export function lambdaFromSlider(position: number, chain: Chain): number {
  if (!(position >= 1)) return 0;
  const t = (Math.min(position, LAMBDA_SLIDER_STEPS) - 1) / (LAMBDA_SLIDER_STEPS - 1);
  return chain.scale * 10 ** (LAMBDA_DECADES[0] + t * (LAMBDA_DECADES[1] - LAMBDA_DECADES[0]));
}

/** The slider position nearest to λ (0 for λ = 0; clamped to the slider's ends). */
export function sliderFromLambda(lambda: number, chain: Chain): number {
  if (!(lambda > 0)) return 0;
  const t =
    (Math.log10(lambda / chain.scale) - LAMBDA_DECADES[0]) /
    (LAMBDA_DECADES[1] - LAMBDA_DECADES[0]);
  return Math.max(1, Math.min(LAMBDA_SLIDER_STEPS, Math.round(1 + t * (LAMBDA_SLIDER_STEPS - 1))));
}

/** The largest ‖dX‖ per iteration as a fraction of the chain's reach: MAX_STEP_RANGE (the solver's default is 1). */
export const MAX_STEP_RANGE: readonly [number, number] = [0.001, 1];
/**
 * The playground's largest ‖dX‖ at first, × the reach: the lecture's "smaller steps in the G − E
 * direction". Small enough that DLS at its default λ = 0.05 × reach stays on the straight pose
 * when the goal is dragged far out (each DLS step is then at most ‖dX‖/(2λ) = 0.2 rad), while the
 * pseudoinverse's steps near the singularity, ‖dX‖/σ_min, still reach radians. A lesson figure
 * takes the solver's default, the whole of G − E, unless it sets maxstep.
 */
export const PLAYGROUND_MAX_STEP = 0.02;
/** The tolerance on ‖G − E‖ as 10^k × min(1, the chain's scale): k in TOLERANCE_EXPONENTS, default −7. */
export const TOLERANCE_EXPONENTS: readonly [number, number] = [-12, -2];
export const DEFAULT_TOLERANCE_EXPONENT = -7;

export function toleranceFor(chain: Chain, exponent: number): number {
  return 10 ** exponent * Math.min(1, chain.scale);
}

export { defaultTolerance, IK_METHODS, SAFEGUARDS, type IKMethod, type Safeguard };

/**
 * A page's default λ (λ_max with variable damping): the solver's, 0.05 × the chain's scale s, and
 * on a tree 0.05 × its longest path from the base to an effector (treeReach: s sums every branch,
 * 4.75 m on the humanoid against its 1.28 m path). The pages step the lecture's DLS with a fixed
 * λ (no error-scaled damping); with 0.05·s the humanoid's four-limb goal set of the character
 * page's test stops at the iteration cap with every error still above 10⁻⁷ (measured: errors
 * below 10⁻⁶, status max-iterations). solve()'s default keeps 0.05·s, since error-scaled damping
 * fades it there: with 0.05 × the path it lost reach on the humanoid's all-effector and pose goal
 * sets (0.85 → 0.82, 0.28 → 0.22 of the test's sets) and let pinned feet slip under a priority-2
 * hand reaching out of reach.
 */
export function defaultLambda(chain: Chain): number {
  return chain.isTree ? 0.05 * treeReach(chain) : solverDefaultLambda(chain);
}

/** An error in a setting; `field` names it (as the URL and the console API spell it). */
export class SettingError extends RangeError {
  constructor(
    readonly field: string,
    message: string,
    options?: ErrorOptions,
  ) {
    super(`${field}: ${message}`, options);
    this.name = 'SettingError';
  }
}

/**
 * The smallest normal double, 2⁻¹⁰²². A subnormal value (0 < |x| < 2⁻¹⁰²²) is refused wherever a
 * setting has a range: it is not a value anyone means (it has lost up to all of its 52 bits of
 * precision), and it is how an overflowed or corrupted computation arrives, so it is named rather
 * than quietly treated as the 0 it rounds to.
 */
export { MIN_NORMAL };

const SUBNORMAL_HELP = `0 or a normal double, of magnitude at least 2^-1022 = ${MIN_NORMAL}`;

export function checkMethod(m: unknown, field = 'method'): IKMethod {
  if (!(IK_METHODS as readonly unknown[]).includes(m))
    throw new SettingError(field, `expected one of ${IK_METHODS.join(', ')} (got ${shown(m)})`);
  return m as IKMethod;
}

export function checkMode(m: unknown, field = 'mode'): Mode {
  if (!(MODES as readonly unknown[]).includes(m))
    throw new SettingError(field, `expected one of ${MODES.join(', ')} (got ${shown(m)})`);
  return m as Mode;
}

export function checkCompare(c: unknown, field = 'compare'): CompareSetting {
  if (!(COMPARE_SETTINGS as readonly unknown[]).includes(c))
    throw new SettingError(
      field,
      `expected one of ${COMPARE_SETTINGS.join(', ')} (got ${shown(c)})`,
    );
  return c as CompareSetting;
}

export function checkSafeguards(list: unknown, field = 'safeguards'): Safeguard[] {
  // an array only: a string would be read letter by letter, a Set or an object not at all
  if (!Array.isArray(list))
    throw new SettingError(
      field,
      `expected an array of names from ${SAFEGUARDS.join(', ')} (got ${shown(list)})`,
    );
  for (const s of list)
    if (!(SAFEGUARDS as readonly unknown[]).includes(s))
      throw new SettingError(field, `${shown(s)} is not one of ${SAFEGUARDS.join(', ')}`);
  return SAFEGUARDS.filter((s) => list.includes(s));
}

/** A chain to switch to: a preset key as parsePresetKey reads it (planar2, snake-20, …), or 'custom'. */
export function checkPresetKey(v: unknown, field = 'preset'): string {
  const key = typeof v === 'string' ? (v === 'custom' ? v : parseAnyPresetKey(v)) : null;
  if (key === null)
    throw new SettingError(field, `expected ${ANY_PRESET_KEY_HELP}, or 'custom' (got ${shown(v)})`);
  return key;
}

/** A finite number in [lo, hi], not subnormal, or a SettingError naming the field. */
export function checkNumber(v: unknown, field: string, lo: number, hi: number): number {
  // typeof first: a string "0.1" or a Number object is refused, not coerced
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new SettingError(field, `expected a finite number (got ${shown(v)})`);
  if (v < lo || v > hi)
    throw new SettingError(field, `expected a number from ${lo} to ${hi} (got ${v})`);
  if (isSubnormal(v))
    throw new SettingError(field, `expected ${SUBNORMAL_HELP} (got ${v}, a subnormal)`);
  return v;
}

/**
 * A vector of finite numbers: an Array or a typed array (not a string, whose characters would
 * read as digits, nor an object with a length), of one of the given lengths, every entry a finite,
 * non-subnormal number. Returns a copy; a SettingError names the field, or the entry (`goal[1]`).
 */
export function checkVector(v: unknown, lengths: readonly number[], field: string): number[] {
  const expected = `${lengths.join(' or ')} numbers in an array or a typed array, each finite`;
  const isArray = Array.isArray(v) || (ArrayBuffer.isView(v) && !(v instanceof DataView));
  if (!isArray)
    throw new SettingError(
      field,
      `expected ${expected} (got ${typeof v === 'string' ? `the string ${shown(v)}` : shown(v)})`,
    );
  const a = v as ArrayLike<unknown>;
  if (!lengths.includes(a.length))
    throw new SettingError(
      field,
      `expected ${expected} (got ${a.length} ${a.length === 1 ? 'entry' : 'entries'})`,
    );
  const out: number[] = [];
  for (let i = 0; i < a.length; i++) {
    const x = a[i];
    if (typeof x !== 'number' || !Number.isFinite(x))
      throw new SettingError(`${field}[${i}]`, `expected a finite number (got ${shown(x)})`);
    if (isSubnormal(x))
      throw new SettingError(
        `${field}[${i}]`,
        `expected ${SUBNORMAL_HELP} (got ${x}, a subnormal)`,
      );
    out.push(x);
  }
  return out;
}

/** true or false, nothing truthy: `'no'` and `0` are mistakes to name, not values to coerce. */
export function checkBoolean(v: unknown, field: string): boolean {
  if (typeof v !== 'boolean')
    throw new SettingError(field, `expected true or false (got ${shown(v)})`);
  return v;
}

/** A value in a message: short, printable, never markup. */
export function shown(v: unknown): string {
  let s: string;
  try {
    s =
      typeof v === 'string'
        ? JSON.stringify(v)
        : typeof v === 'number' || typeof v === 'boolean' || v == null
          ? String(v)
          : (JSON.stringify(v) ?? String(v));
  } catch {
    s = Object.prototype.toString.call(v);
  }
  s = s.replace(/[^\x20-\x7e]/g, '?');
  return s.length > 40 ? `${s.slice(0, 40)}…` : s;
}

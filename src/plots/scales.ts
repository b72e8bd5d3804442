/**
 * Axis scales, ticks and number formats for the lesson plots. Pure TypeScript (no DOM), so
 * the tests can check them; a scale never returns NaN (non-finite and, on a log scale,
 * non-positive values are clamped to the edge of the domain).
 */
import { formatNumber, formatTick } from '../model/format.ts';

export interface Scale {
  (v: number): number;
  readonly domain: readonly [number, number];
  readonly range: readonly [number, number];
  readonly log: boolean;
  /** The domain value at pixel p. */
  invert(p: number): number;
}

export function linearScale(d0: number, d1: number, r0: number, r1: number): Scale {
  const span = d1 - d0 || 1;
  const f = ((v: number) => {
    if (!Number.isFinite(v)) v = v > 0 ? Math.max(d0, d1) : Math.min(d0, d1);
    return r0 + ((v - d0) / span) * (r1 - r0);
  }) as Scale;
  return Object.assign(f, {
    domain: [d0, d1] as const,
    range: [r0, r1] as const,
    log: false,
    invert: (p: number) => d0 + ((p - r0) / (r1 - r0 || 1)) * span,
  });
}

/**
 * The decades a log axis can have: 10ⁿ is a positive finite double for n from
 * ⌈log₁₀ 2⁻¹⁰⁷⁴⌉ = −323 to ⌊log₁₀ 1.8·10³⁰⁸⌋ = 308 (10³⁰⁹ is ∞ and 10⁻³²⁴ is 0).
 */
export const LOG_DECADES: readonly [number, number] = [-323, 308];

/** A log₁₀ scale; v ≤ 0 (and NaN) map to d0, +∞ to d1. An infinite d1 is taken as the largest double. */
export function logScale(d0: number, d1: number, r0: number, r1: number): Scale {
  if (!(d0 > 0) || !(d1 > 0))
    throw new RangeError(`logScale: the domain must be positive (got ${d0}, ${d1})`);
  const l0 = Math.log10(Math.min(d0, Number.MAX_VALUE)),
    l1 = Math.log10(Math.min(d1, Number.MAX_VALUE)),
    span = l1 - l0 || 1;
  const f = ((v: number) => {
    const l = v > 0 ? (v === Infinity ? l1 : Math.log10(v)) : l0;
    return r0 + ((l - l0) / span) * (r1 - r0);
  }) as Scale;
  return Object.assign(f, {
    domain: [d0, d1] as const,
    range: [r0, r1] as const,
    log: true,
    invert: (p: number) => 10 ** (l0 + ((p - r0) / (r1 - r0 || 1)) * span),
  });
}

/** About `count` round ticks (steps 1, 2, 5 × 10ⁿ) inside [d0, d1]. */
export function linearTicks(d0: number, d1: number, count = 5): number[] {
  const lo = Math.min(d0, d1),
    hi = Math.max(d0, d1);
  if (!(hi > lo) || !Number.isFinite(lo) || !Number.isFinite(hi))
    return Number.isFinite(lo) ? [lo] : [];
  const raw = (hi - lo) / Math.max(1, count);
  const p = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) ?? 10 * p;
  const out: number[] = [];
  for (let t = Math.ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
    out.push(Math.abs(t) < step * 1e-9 ? 0 : t);
  return out;
}

/** Decades 10ⁿ inside [d0, d1], thinned to at most `max` ticks. */
export function logTicks(d0: number, d1: number, max = 7): number[] {
  const lo = Math.ceil(Math.log10(Math.min(d0, d1)) - 1e-9),
    hi = Math.floor(Math.log10(Math.max(d0, d1)) + 1e-9);
  if (!Number.isFinite(lo) || !Number.isFinite(hi) || hi < lo) return [];
  const every = Math.max(1, Math.ceil((hi - lo + 1) / max));
  const out: number[] = [];
  for (let e = lo; e <= hi; e++) if ((e - lo) % every === 0) out.push(10 ** e);
  return out;
}

/**
 * A log domain [10^a, 10^b] of whole decades that holds every positive finite value of `vs`
 * (at least `minDecades` wide), or `fallback` when there is none. Zeros and ∞ do not count.
 */
export function logDomain(
  vs: Iterable<number>,
  fallback: [number, number],
  minDecades = 1,
): [number, number] {
  let lo = Infinity,
    hi = -Infinity;
  for (const v of vs)
    if (v > 0 && v < Infinity) {
      lo = Math.min(lo, v);
      hi = Math.max(hi, v);
    }
  if (!(lo <= hi)) return fallback;
  let a = Math.floor(Math.log10(lo) + 1e-12),
    b = Math.ceil(Math.log10(hi) - 1e-12);
  if (b - a < minDecades) {
    const extra = minDecades - (b - a);
    a -= Math.floor(extra / 2);
    b += Math.ceil(extra / 2);
  }
  // whole decades that are finite and positive (a value of 1.5·10³⁰⁸ gave [·, 10³⁰⁹ = ∞])
  a = Math.max(a, LOG_DECADES[0]);
  b = Math.min(b, LOG_DECADES[1]);
  return [10 ** a, 10 ** b];
}

/**
 * The axes' numbers come from the one formatter (src/model/format.ts): decades as 10ⁿ, linear
 * ticks as short as they read back, and scientific labels m.mm × 10ⁿ.
 */
export { formatDecade, formatTick, superscript } from '../model/format.ts';

/** Scientific notation m.mm × 10ⁿ with `digits` significant digits ("0", "∞", "—" for NaN). */
export function formatSci(v: number, digits = 2): string {
  return formatNumber(v, { digits, style: 'scientific', times: ' × ' });
}

/** θ written with π where it is a simple multiple: −π, −π/2, 0, π/2, π. */
export function formatAngleTick(v: number): string {
  const q = v / (Math.PI / 2);
  if (Math.abs(q - Math.round(q)) < 1e-9) {
    const k = Math.round(q);
    const map: Record<number, string> = { [-2]: '−π', [-1]: '−π/2', 0: '0', 1: 'π/2', 2: 'π' };
    if (k in map) return map[k];
  }
  return formatTick(v);
}

/**
 * Numbers as every page writes them: the one formatter. Pure TypeScript.
 *
 *   formatNumber(x, { digits, style })
 *     style 'significant' (default): `digits` significant digits, m.mm·10ⁿ outside [10⁻³, 10⁴);
 *     style 'fixed': `digits` decimals, m.mm·10ⁿ outside [10⁻ᵈⁱᵍⁱᵗˢ, 10⁴), for quantities whose
 *       small values matter (σ, κ, errors, gains, λ);
 *     style 'decimals': `digits` decimals, m.mm·10ⁿ only from 10⁴ on, for positions, angles and
 *       matrix entries, so that a joint at 0 reads 0.000 and not 4.1·10⁻⁴ from a slider's step;
 *     style 'scientific': always m.mm·10ⁿ with `digits` significant digits (an axis's labels);
 *   all write − for the minus sign, ∞ for Infinity, "—" for NaN (never the text NaN), no "−0".
 *
 * The axis ticks of the plots (formatDecade, formatTick) and the live formulas use it too.
 */

export type NumberStyle = 'significant' | 'fixed' | 'decimals' | 'scientific';

export interface FormatOptions {
  /** Significant digits (style 'significant', default 4) or decimals (style 'fixed', default 3). */
  digits?: number;
  style?: NumberStyle;
  /** The separator of the scientific form: '·' gives 1.2·10⁻⁷ (default), ' × ' gives 1.2 × 10⁻⁷. */
  times?: string;
}

const SUPERSCRIPT: Record<string, string> = {
  '-': '⁻',
  '+': '',
  0: '⁰',
  1: '¹',
  2: '²',
  3: '³',
  4: '⁴',
  5: '⁵',
  6: '⁶',
  7: '⁷',
  8: '⁸',
  9: '⁹',
};

/** An integer as superscript digits: −7 → ⁻⁷. */
export function superscript(n: number): string {
  return String(n).replace(/./g, (c) => SUPERSCRIPT[c] ?? c);
}

const minus = (s: string) => s.replace(/-/g, '−');

/** m.mm·10ⁿ with `sig` significant digits (trailing zeros kept: they are digits). */
function scientific(x: number, sig: number, times: string): string {
  const [mant, exp] = x.toExponential(Math.max(0, sig - 1)).split('e');
  const e = Number(exp);
  return e === 0 ? minus(mant) : `${minus(mant)}${times}10${superscript(e)}`;
}

/** The one number formatter (see the module's comment). */
export function formatNumber(x: number, o: FormatOptions = {}): string {
  const style = o.style ?? 'significant';
  const digits = Math.max(
    0,
    Math.min(17, Math.round(o.digits ?? (style === 'significant' ? 4 : 3))),
  );
  const times = o.times ?? '·';
  if (Number.isNaN(x)) return '—';
  if (x === Infinity) return '∞';
  if (x === -Infinity) return '−∞';
  if (x === 0) return style === 'significant' || style === 'scientific' ? '0' : (0).toFixed(digits);
  const a = Math.abs(x);
  if (style === 'scientific') return scientific(x, Math.max(1, digits), times);
  if (style !== 'significant') {
    if (a >= 1e4 || (style === 'fixed' && a < 10 ** -digits))
      return scientific(x, Math.max(2, digits), times);
    const t = x.toFixed(digits);
    return Number(t) === 0 ? (0).toFixed(digits) : minus(t);
  }
  if (a < 1e-3 || a >= 1e4) return scientific(x, Math.max(1, digits), times);
  let t = x.toPrecision(Math.max(1, digits));
  // 1000 to 3 digits is "1.00e+3" in JavaScript: written out, it is 1000
  if (/e/.test(t)) t = String(Number(t));
  return Number(t) === 0 ? '0' : minus(t);
}

/** A number as short as it reads back (float noise removed: 0.30000000000000004 → 0.3), for ticks and thresholds. */
export function formatTick(v: number): string {
  if (!Number.isFinite(v)) return formatNumber(v);
  const r = Number(v.toPrecision(6));
  if (r === 0) return '0';
  if (Math.abs(r) < 1e-3 || Math.abs(r) >= 1e5)
    return formatNumber(r, { digits: 3, times: ' × ' }).replace(/\.?0+ ×/, ' ×');
  return minus(String(r));
}

/** A decade tick: 1, 10, 0.1, else 10ⁿ. */
export function formatDecade(v: number): string {
  const e = Math.round(Math.log10(v));
  if (e === 0) return '1';
  if (e === 1) return '10';
  if (e === -1) return '0.1';
  return `10${superscript(e)}`;
}

/** Subscript digits, for θ₁ … θₙ and σ₁ … σₖ. */
export function subscript(n: number): string {
  return String(n).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[Number(d)]);
}

/**
 * Regression (issue 9, item 6): at 10¹⁵⁵ ‖G − E‖ came out ∞, the strip charts pushed it as it was
 * (Math.max(∞, 10⁻¹⁶) = ∞), and the charts' log axis became [10⁻¹⁶, ∞]: the charts went blank.
 * (The charts were uPlot's then, whose log axis rounds out to whole decades: 1.7·10³⁰⁸ is finite,
 * but its decade 10³⁰⁹ is not.) The solver's norms are scaled now, and the charts take every value
 * through stripValue: NaN and ±∞ are gaps, and finite values are held within [10⁻¹⁶, 10³⁰⁰], so
 * that the axis (stripRange, whole decades too) has finite, positive ends. The lesson plots' log
 * domains (plots/scales.ts) keep to the decades a double has, 10⁻³²³ … 10³⁰⁸.
 */
import { describe, expect, it } from 'vitest';
import {
  STRIP_CEILING,
  STRIP_FLOOR,
  stripRange,
  stripValue,
} from '../../src/widgets/stripChart.ts';
import { LOG_DECADES, logDomain, logScale } from '../../src/plots/scales.ts';

// What the parent commit pushed, [10⁻³, ∞], rounded out to whole decades, was the axis
// [10⁻³, ∞]: blank (and so was [10⁻³, 1.7·10³⁰⁸], whose top decade 10³⁰⁹ is ∞).
describe('regression: charts of huge values (issue 9, item 6)', () => {
  it('stripValue: gaps for NaN and ±∞, the floor and the ceiling for the rest', () => {
    expect(stripValue(NaN)).toBeNull();
    expect(stripValue(Infinity)).toBeNull();
    expect(stripValue(-Infinity)).toBeNull();
    expect(stripValue(0)).toBe(STRIP_FLOOR);
    expect(stripValue(-1)).toBe(STRIP_FLOOR);
    expect(stripValue(1e-20)).toBe(STRIP_FLOOR);
    expect(stripValue(0.5)).toBe(0.5);
    expect(stripValue(1e155)).toBe(1e155);
    expect(stripValue(1.7e308)).toBe(STRIP_CEILING);
    expect([STRIP_FLOOR, STRIP_CEILING]).toEqual([1e-16, 1e300]);
  });

  it('any samples at all give the charts a finite, positive log axis of whole decades', () => {
    const samples = [
      [1e-3, Infinity],
      [1e-3, 1.7e308],
      [0, 1e155],
      [NaN, 1e-300, 5e-324],
      [1e150, 4.4e158, 1e-7],
      [Number.MAX_VALUE, Number.MIN_VALUE],
    ];
    for (const raw of samples) {
      const [lo, hi] = stripRange(raw.map(stripValue));
      expect(lo, raw.join(', ')).toBeGreaterThan(0);
      expect(Number.isFinite(hi), raw.join(', ')).toBe(true);
      expect(hi).toBeGreaterThan(lo);
      // whole decades, which hold every finite sample
      for (const e of [lo, hi]) expect(Math.log10(e)).toBeCloseTo(Math.round(Math.log10(e)), 9);
      for (const v of raw.map(stripValue)) if (v !== null) expect(v >= lo && v <= hi).toBe(true);
    }
  });

  it('the lesson plots’ log domains stay finite and positive, and a log scale never returns NaN', () => {
    expect(LOG_DECADES).toEqual([-323, 308]);
    for (const vs of [
      [1e-3, 1.5e308],
      [5e-324, 1],
      [Number.MAX_VALUE],
      [Number.MIN_VALUE, Number.MAX_VALUE],
    ]) {
      const [d0, d1] = logDomain(vs, [1e-3, 1], 2);
      expect(d0, vs.join(', ')).toBeGreaterThan(0);
      expect(Number.isFinite(d1), vs.join(', ')).toBe(true);
      const y = logScale(d0, d1, 100, 0);
      for (const v of [...vs, 0, Infinity, NaN])
        expect(Number.isNaN(y(v)), `${v} on [${d0}, ${d1}]`).toBe(false);
    }
    // a domain given to ∞ is read as the largest double
    const y = logScale(1e-3, Infinity, 100, 0);
    expect(y(Infinity)).toBe(0);
    expect(y(1e-3)).toBe(100);
  });
});

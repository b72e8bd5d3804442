/** The one number formatter (src/model/format.ts): every page's numbers, ticks and live values. */
import { describe, expect, it } from 'vitest';
import {
  formatDecade,
  formatNumber,
  formatTick,
  subscript,
  superscript,
} from '../../src/model/format.ts';

describe('formatNumber', () => {
  it.each([
    [0.085, {}, '0.08500'],
    [1234.5, {}, '1235'],
    [12345, {}, '1.235·10⁴'],
    [2.5e-12, { digits: 2 }, '2.5·10⁻¹²'],
    [-0.5, {}, '−0.5000'],
    [0, {}, '0'],
    [Infinity, {}, '∞'],
    [-Infinity, {}, '−∞'],
    [NaN, {}, '—'],
  ] as const)('significant: %s %o → %s', (x, o, want) => expect(formatNumber(x, o)).toBe(want));

  it.each([
    [0.217, 3, '0.217'],
    [4.1e-4, 3, '4.10·10⁻⁴'],
    [-0.0001, 3, '−1.00·10⁻⁴'],
    [0, 3, '0.000'],
    [-1e-9, 2, '−1.0·10⁻⁹'],
    [25000, 1, '2.5·10⁴'],
  ] as const)('fixed: %s with %i decimals → %s', (x, d, want) =>
    expect(formatNumber(x, { digits: d, style: 'fixed' })).toBe(want),
  );

  it.each([
    [4.1e-4, 3, '0.000'],
    [-4.1e-4, 3, '0.000'],
    [1.23456, 2, '1.23'],
    [12345, 1, '1.2·10⁴'],
  ] as const)('decimals: %s with %i decimals → %s (a joint at 0 reads 0.000)', (x, d, want) =>
    expect(formatNumber(x, { digits: d, style: 'decimals' })).toBe(want),
  );

  it('scientific, with the × of an axis', () => {
    expect(formatNumber(0.00236376, { digits: 2, style: 'scientific', times: ' × ' })).toBe(
      '2.4 × 10⁻³',
    );
    expect(formatNumber(1.5, { digits: 2, style: 'scientific' })).toBe('1.5');
  });

  it('never writes "NaN", "-" or "−0"', () => {
    for (const x of [NaN, -0, -1e-30, -4e-4]) {
      for (const style of ['significant', 'fixed', 'decimals', 'scientific'] as const) {
        const t = formatNumber(x, { style });
        expect(t).not.toMatch(/NaN|-|^−0(\.0*)?$/);
      }
    }
  });

  it('ticks, decades and sub- and superscripts', () => {
    expect(formatTick(0.30000000000000004)).toBe('0.3');
    expect(formatTick(2e-5)).toBe('2 × 10⁻⁵');
    expect(formatDecade(1e-3)).toBe('10⁻³');
    expect(formatDecade(10)).toBe('10');
    expect(superscript(-12)).toBe('⁻¹²');
    expect(subscript(12)).toBe('₁₂');
  });
});

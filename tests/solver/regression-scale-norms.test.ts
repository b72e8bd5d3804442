/**
 * Regression (issue 9, item 6): the Euclidean norms of the IK iteration (‖G − E‖, ‖dX‖, ‖dΘ‖, the
 * tracking error, the trust region's ‖dΘ(λ)‖) were √(Σ x_i²), which is ∞ once an entry passes
 * √(2¹⁰²⁴) ≈ 1.3·10¹⁵⁴ and 0 (or a few digits) once the entries fall below ≈ 10⁻¹⁶². linalg's
 * norm2Into is Blue's scaled sums of squares (as LAPACK's dnrm2). The golden values are exact:
 * 3-4-5 triangles scaled by powers of two, whose norms are 5 times the same power exactly.
 */
import { describe, expect, it } from 'vitest';
import {
  NORM_BIG,
  NORM_SCALE_BIG,
  NORM_SCALE_SMALL,
  NORM_SMALL,
  hypot3,
  norm2,
  norm2Into,
} from '../../src/solver/linalg.ts';

const naive = (v: number[]) => Math.sqrt(v.reduce((s, x) => s + x * x, 0));

describe('regression: scaled norms (issue 9, item 6)', () => {
  it('the thresholds are LAPACK’s for binary64: 2⁻⁵¹¹, 2⁴⁸⁶, 2⁵³⁷, 2⁻⁵³⁸', () => {
    expect([NORM_SMALL, NORM_BIG, NORM_SCALE_SMALL, NORM_SCALE_BIG]).toEqual([
      2 ** -511,
      2 ** 486,
      2 ** 537,
      2 ** -538,
    ]);
  });

  it('3-4-5 at every power of two from 2⁻¹⁰⁷⁰ to 2¹⁰²⁰: exactly 5·2ᵉ (the naive form is ∞ or 0 at the ends)', () => {
    for (let e = -1070; e <= 1020; e += 5) {
      const p = 2 ** e;
      expect(norm2([3 * p, 4 * p], 0, 2), `2^${e}`).toBe(5 * p);
      expect(hypot3(0, -3 * p, 4 * p), `2^${e}`).toBe(5 * p);
    }
    expect(naive([3 * 2 ** 600, 4 * 2 ** 600])).toBe(Infinity);
    expect(naive([3 * 2 ** -600, 4 * 2 ** -600])).toBe(0);
  });

  it('mixed magnitudes: a big entry with mid and small ones, a small one with mid ones', () => {
    expect(hypot3(1e300, 1, 1e-300)).toBe(1e300);
    expect(hypot3(1e155, 1e155, 0) / (Math.SQRT2 * 1e155)).toBeCloseTo(1, 15);
    expect(hypot3(1e-170, 1, 0)).toBe(1);
    expect(hypot3(3e-170, 4e-170, 0) / 5e-170).toBeCloseTo(1, 15);
    // the largest double: its norm is itself, and 2 of them overflow honestly
    expect(hypot3(Number.MAX_VALUE, 0, 0)).toBe(Number.MAX_VALUE);
    expect(hypot3(Number.MAX_VALUE, Number.MAX_VALUE, 0)).toBe(Infinity);
    // subnormals
    expect(hypot3(5e-324, 0, 0)).toBe(5e-324);
  });

  it('agrees with the naive form, bit for bit, where the squares neither over- nor underflow', () => {
    for (const v of [
      [1, 2, 3],
      [0.3, -0.4, 1e-3],
      [1e100, 2e100, -3e100],
      [1e-100, 0, 7e-101],
      [0.1, 0.2, 0.3],
    ]) {
      expect(hypot3(v[0], v[1], v[2])).toBe(naive(v));
    }
  });

  it('zero, ∞ and NaN: 0, ∞, NaN', () => {
    expect(hypot3(0, 0, 0)).toBe(0);
    expect(hypot3(-0, 0, -0)).toBe(0);
    expect(hypot3(Infinity, 1, 0)).toBe(Infinity);
    expect(hypot3(-Infinity, NaN, 0)).toBeNaN();
    expect(hypot3(1e300, NaN, 0)).toBeNaN();
    expect(hypot3(1e-300, NaN, 0)).toBeNaN();
  });

  it('offset and stride: a column of a row-major matrix; the result goes into out[at]', () => {
    // 3×2 row-major [[3e200, 1], [4e200, 2], [0, 2]]: column 0 has norm 5e200, column 1 has norm 3
    const A = Float64Array.of(3e200, 1, 4e200, 2, 0, 2);
    const out = new Float64Array(3).fill(-1);
    norm2Into(out, 1, A, 0, 3, 2);
    norm2Into(out, 2, A, 1, 3, 2);
    expect(out[0]).toBe(-1);
    expect(out[1] / 5e200).toBeCloseTo(1, 15);
    expect(out[2]).toBe(3);
  });
});

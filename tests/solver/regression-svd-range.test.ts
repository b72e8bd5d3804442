/**
 * Regression: the SVD over the whole double range (issue 9). Before, squared norms under- and
 * overflowed: graded 3×3 matrices with rows scaled 1e-50, 1, 1e50 lost σ₃ by 30 %, svd of
 * diag(1, 1e-200) gave σ₂ = 0, and entries near ±1.8e308 gave σ = ∞ and rank 0.
 *
 * The goal: every σ within 1e-13 relative whenever the exact σ is a normal double. The exact
 * values come with tests/data/range-svd.json (1400-digit arithmetic on the stored doubles, made by
 * tests/data/generate/graded.py); errors are measured against the 30-digit decimals, exactly.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { svd, type SVDOptions } from '../../src/solver/svd/index.ts';
import { relativeErrorToDecimal } from '../../src/model/plotData.ts';
import type { GradedCase } from '../helpers/graded.ts';

const RANGE: (GradedCase & { note: string })[] = JSON.parse(
  readFileSync(new URL('../data/range-svd.json', import.meta.url), 'utf8'),
).cases;

function transposeOf(c: GradedCase): Float64Array {
  const at = new Float64Array(c.m * c.n);
  for (let i = 0; i < c.m; i++) for (let j = 0; j < c.n; j++) at[j * c.m + i] = c.A[i][j];
  return at;
}

describe('regression: singular values across the whole double range', () => {
  it('the set holds normal doubles only, from below 1e-300 to above 1e308', () => {
    const all = RANGE.flatMap((c) => c.singularValues);
    expect(Math.min(...all)).toBeLessThan(1e-299);
    expect(Math.max(...all)).toBeGreaterThan(1.6e308);
    for (const s of all) expect(s).toBeGreaterThanOrEqual(2 ** -1022);
  });

  for (const options of [{}, { kernel: 'reference' }, { precondition: 'always' }] as SVDOptions[]) {
    for (const transpose of [false, true]) {
      it(`every σ of range-svd.json within 1e-13 relative, ${JSON.stringify(options)}${transpose ? ', transposed' : ''}`, () => {
        for (const c of RANGE) {
          const [m, n] = transpose ? [c.n, c.m] : [c.m, c.n];
          const r = svd(transpose ? transposeOf(c) : c.A.flat(), m, n, options);
          for (const sigma of r.S) expect(Number.isFinite(sigma) && sigma > 0, c.note).toBe(true);
          c.singularValues30.forEach((exact, i) => {
            expect(
              relativeErrorToDecimal(r.S[i], exact),
              `seed ${c.seed} (${c.note}) σ_${i + 1} = ${r.S[i]}, exact ${exact}`,
            ).toBeLessThanOrEqual(1e-13);
          });
        }
      });
    }
  }

  it('diag(1, 1e-200): σ₂ = 1e-200 exactly (it was 0)', () => {
    expect(Array.from(svd([1, 0, 0, 1e-200], 2, 2).S)).toEqual([1, 1e-200]);
    expect(Array.from(svd([1e300, 0, 0, 1e-300], 2, 2).S)).toEqual([1e300, 1e-300]);
  });

  it('subnormal entries: σ exact for a diagonal, finite and ordered otherwise', () => {
    expect(Array.from(svd([5e-324, 0, 0, 1e-310], 2, 2).S)).toEqual([1e-310, 5e-324]);
    const r = svd([3e-320, 1e-321, -2e-320, 4e-320], 2, 2);
    expect(r.S[0]).toBeGreaterThan(r.S[1]);
    expect(r.S[1]).toBeGreaterThan(0);
  });

  it('σ₁ beyond the largest double: a RangeError that says so, not ∞', () => {
    const big = [1.7e308, 1.7e308, 1.7e308, -1.7e308];
    expect(() => svd(big, 2, 2)).toThrow(RangeError);
    expect(() => svd(big, 2, 2)).toThrow(/σ_1 exceeds the largest double/);
  });

  it('unknown options are refused by name', () => {
    expect(() => svd([1, 2, 3, 4], 2, 2, { precondition: 'sometimes' as never })).toThrow(
      /options\.precondition/,
    );
    expect(() => svd([1, 2, 3, 4], 2, 2, { kernel: 'fast' as never })).toThrow(/options\.kernel/);
  });
});

/**
 * Regression: orthonormal factors for exactly rank-deficient matrices (issue 9). Before, svd of
 * ones(3×4) returned v₁ = −v₂ (|VᵀV − I| = 1), and so did planar3's 6×3 Jacobian at θ = 0 and
 * arm7's at a singular pose: a noise row of W was shrunk by ε per sweep and normalized into a
 * "singular vector". Now U and V are orthonormal to 1e-12 in every case, A = UΣVᵀ to 1e-13·‖A‖,
 * and a row that collapses to rounding error is set to zero and completed to an orthonormal basis
 * (COLLAPSE_NORM2_RATIO), within a few sweeps instead of ~20.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Matrix } from 'ml-matrix';
import { svd } from '../../src/solver/svd/index.ts';
import { createChain, jacobian, presets } from '../../src/solver/index.ts';
import { frobenius, orthonormalityError, toMatrix } from '../helpers/matrix.ts';

function checkFactors(
  a: ArrayLike<number>,
  m: number,
  n: number,
  label: string,
  maxSweeps: number,
): ReturnType<typeof svd> {
  const r = svd(a, m, n);
  const k = r.k;
  const U = toMatrix(r.U, m, k),
    V = toMatrix(r.V, n, k),
    A = toMatrix(a, m, n);
  expect(orthonormalityError(U), `${label}: UᵀU − I`).toBeLessThanOrEqual(1e-12);
  expect(orthonormalityError(V), `${label}: VᵀV − I`).toBeLessThanOrEqual(1e-12);
  const rec = U.mmul(Matrix.diag(Array.from(r.S))).mmul(V.transpose());
  expect(frobenius(Matrix.sub(rec, A)), `${label}: ‖A − UΣVᵀ‖`).toBeLessThanOrEqual(
    1e-13 * Math.max(frobenius(A), Number.MIN_VALUE),
  );
  expect(r.sweeps, `${label}: sweeps`).toBeLessThanOrEqual(maxSweeps);
  expect(r.converged).toBe(true);
  return r;
}

const ones = (m: number, n: number) => new Float64Array(m * n).fill(1);

describe('regression: orthonormal U and V when σ = 0', () => {
  for (const [m, n] of [
    [3, 4],
    [4, 3],
    [6, 7],
    [5, 5],
    [3, 9],
    [9, 3],
    [2, 2],
  ] as const) {
    it(`ones(${m}×${n}): rank 1, orthonormal factors`, () => {
      const r = checkFactors(ones(m, n), m, n, `ones(${m}×${n})`, 6);
      expect(r.rank).toBe(1);
      expect(r.S[0]).toBeCloseTo(Math.sqrt(m * n), 14);
    });
  }

  it("planar3's 6×3 Jacobian at θ = 0 (three columns in a plane of R⁶): rank 2, 6 sweeps at most", () => {
    const chain = createChain(presets.planar3().spec);
    const r = checkFactors(jacobian(chain, new Float64Array(3)), 6, 3, 'planar3 θ = 0', 6);
    expect(r.rank).toBe(2);
    expect(r.S[2]).toBe(0);
  });

  it("arm7's 6×7 Jacobian at θ = 0 (straight up): rank 3", () => {
    const chain = createChain(presets.arm7().spec);
    const r = checkFactors(jacobian(chain, new Float64Array(7)), 6, 7, 'arm7 θ = 0', 6);
    expect(r.rank).toBe(3);
  });

  it('snake Jacobians at θ = 0, 6×n and n×6, n = 8..24', () => {
    for (let links = 8; links <= 24; links += 4) {
      const chain = createChain(presets.snake(links).spec);
      const J = jacobian(chain, new Float64Array(chain.n));
      checkFactors(J, 6, chain.n, `snake(${links})`, 6);
      const Jt = Float64Array.from(
        { length: J.length },
        (_, i) => J[(i % 6) * chain.n + Math.floor(i / 6)],
      );
      checkFactors(Jt, chain.n, 6, `snake(${links})ᵀ`, 6);
    }
  });

  it('property: integer matrices of low rank, with repeated rows and zero columns (fast-check, seed 20261217)', () => {
    const seed = 20261217;
    console.log(`fast-check seed ${seed}`);
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 6 }),
        fc.integer({ min: 1, max: 12 }),
        fc.integer({ min: 1, max: 3 }),
        fc.array(fc.integer({ min: -3, max: 3 }), { minLength: 72, maxLength: 72 }),
        fc.array(fc.integer({ min: -2, max: 2 }), { minLength: 36, maxLength: 36 }),
        fc.boolean(),
        (m, n, rank, basis, coef, transpose) => {
          // rows = integer combinations of `rank` integer rows; some columns zeroed
          const a = new Float64Array(m * n);
          for (let i = 0; i < m; i++) {
            for (let j = 0; j < n; j++) {
              let s = 0;
              for (let r = 0; r < rank; r++) s += coef[(i * 3 + r) % 36] * basis[(r * 12 + j) % 72];
              a[i * n + j] = j % 4 === 3 ? 0 : s;
            }
          }
          if (!transpose) checkFactors(a, m, n, `${m}×${n} rank ≤ ${rank}`, 12);
          else
            checkFactors(
              Float64Array.from({ length: m * n }, (_, t) => a[(t % m) * n + Math.floor(t / m)]),
              n,
              m,
              `${n}×${m} rank ≤ ${rank}`,
              12,
            );
        },
      ),
      { seed, numRuns: 300 },
    );
  });
});

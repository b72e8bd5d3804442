import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Matrix, SVD } from 'ml-matrix';
import {
  MAX_SWEEPS,
  SVDWorkspace,
  rotationTolerance,
  svd,
  svdInto,
} from '../../src/solver/svd/index.ts';
import { mulberry32, randomMatrix } from '../helpers/random.ts';
import { frobenius, maxAbsDiff, orthonormalityError, toMatrix } from '../helpers/matrix.ts';
import { loadGraded } from '../helpers/graded.ts';

// Exact singular values of the stored doubles (50-digit arithmetic): tests/data/README.md
const graded = loadGraded();

const PRECONDITION = ['never', 'always', 'auto'] as const;

/** Reconstruction, orthonormality and ordering checks shared by every case. */
function checkFactorization(
  a: ArrayLike<number>,
  m: number,
  n: number,
  r: { U: Float64Array; S: Float64Array; V: Float64Array; k: number },
) {
  const k = Math.min(m, n);
  expect(r.k).toBe(k);
  expect(r.U.length).toBe(m * k);
  expect(r.V.length).toBe(n * k);
  for (const x of [...r.U, ...r.S, ...r.V]) expect(Number.isFinite(x)).toBe(true);
  for (let i = 1; i < k; i++) expect(r.S[i]).toBeLessThanOrEqual(r.S[i - 1]);
  for (const s of r.S) expect(s).toBeGreaterThanOrEqual(0);
  const U = toMatrix(r.U, m, k),
    V = toMatrix(r.V, n, k),
    A = toMatrix(a, m, n);
  const rec = U.mmul(Matrix.diag(Array.from(r.S))).mmul(V.transpose());
  const scale = Math.max(frobenius(A), Number.MIN_VALUE);
  expect(frobenius(Matrix.sub(rec, A)) / scale).toBeLessThan(1e-14 * Math.max(m, n));
  expect(orthonormalityError(U)).toBeLessThan(1e-13);
  expect(orthonormalityError(V)).toBeLessThan(1e-13);
}

describe('svd: high relative accuracy on the shared graded set (../shared/data/graded-svd.json)', () => {
  for (const pre of PRECONDITION) {
    it(`every σ within 1e-13 relative of the exact value, precondition=${pre}`, () => {
      let worst = 0;
      for (const c of graded) {
        const a = new Float64Array(c.A.flat());
        const r = svd(a, c.m, c.n, { precondition: pre });
        expect(r.converged).toBe(true);
        c.singularValues30.forEach((text, i) => {
          const exact = Number(text);
          const rel = Math.abs(r.S[i] - exact) / exact;
          worst = Math.max(worst, rel);
          expect(rel, `seed ${c.seed} ${c.m}×${c.n} σ_${i + 1}`).toBeLessThan(1e-13);
        });
        checkFactorization(a, c.m, c.n, r);
      }
      expect(worst).toBeLessThan(1e-13);
    });
  }

  it('ml-matrix (Golub–Kahan) misses the small singular values on the same set, by far more than 1e-13', () => {
    let worst = 0;
    for (const c of graded) {
      const ml = new SVD(new Matrix(c.A), { autoTranspose: true });
      c.singularValues30.forEach((text, i) => {
        const exact = Number(text);
        worst = Math.max(worst, Math.abs(ml.diagonal[i] - exact) / exact);
      });
    }
    // README of the data set: ml-matrix 6.15 worst relative error 2.4e-3.
    expect(worst).toBeGreaterThan(1e-6);
  });

  it('tall graded matrices (the transposes) are as accurate', () => {
    for (const c of graded) {
      const at = new Float64Array(c.n * c.m);
      for (let i = 0; i < c.m; i++) for (let j = 0; j < c.n; j++) at[j * c.m + i] = c.A[i][j];
      const r = svd(at, c.n, c.m);
      c.singularValues30.forEach((text, i) => {
        const exact = Number(text);
        expect(Math.abs(r.S[i] - exact) / exact).toBeLessThan(1e-13);
      });
    }
  });
});

describe('svd: factorization of random matrices, against ml-matrix', () => {
  const shapes: [number, number][] = [
    [1, 1],
    [1, 7],
    [7, 1],
    [2, 2],
    [3, 7],
    [7, 3],
    [6, 6],
    [6, 7],
    [6, 20],
    [20, 6],
    [6, 100],
    [5, 13],
  ];
  for (const pre of PRECONDITION) {
    for (const [m, n] of shapes) {
      it(`${m}×${n}, precondition=${pre}, seed 1`, () => {
        const rand = mulberry32(1 + m * 131 + n);
        for (let t = 0; t < 10; t++) {
          const a = randomMatrix(rand, m, n);
          const r = svd(a, m, n, { precondition: pre });
          checkFactorization(a, m, n, r);
          const ml = new SVD(toMatrix(a, m, n), { autoTranspose: true });
          for (let i = 0; i < r.k; i++) expect(r.S[i]).toBeCloseTo(ml.diagonal[i], 12);
        }
      });
    }
  }

  it('property: reconstruction and orthonormality for any shape up to 8×24 (fast-check, seed 20261213)', () => {
    const seed = 20261213;
    console.log(`fast-check seed ${seed}`);
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 8 }),
        fc.integer({ min: 1, max: 24 }),
        fc.boolean(),
        fc.integer({ min: 0, max: 2 ** 31 - 1 }),
        fc.integer({ min: -30, max: 30 }),
        (m, n, transpose, s, exp) => {
          const [rows, cols] = transpose ? [n, m] : [m, n];
          const a = randomMatrix(mulberry32(s), rows, cols).map((x) => x * 2 ** exp);
          checkFactorization(a, rows, cols, svd(a, rows, cols));
        },
      ),
      { seed, numRuns: 200 },
    );
  });
});

describe('svd: rank-deficient, zero and extreme inputs', () => {
  it('zero matrix: σ = 0, finite orthonormal factors', () => {
    for (const [m, n] of [
      [3, 7],
      [7, 3],
      [4, 4],
      [1, 5],
    ] as const) {
      const r = svd(new Float64Array(m * n), m, n);
      expect(Array.from(r.S)).toEqual(new Array(Math.min(m, n)).fill(0));
      expect(r.rank).toBe(0);
      checkFactorization(new Float64Array(m * n), m, n, r);
    }
  });

  it('rank-deficient (rank 2 of 6×7, rank 1 of 3×3): zero σ exactly where expected, orthonormal completion', () => {
    const rand = mulberry32(7);
    const B = toMatrix(randomMatrix(rand, 6, 2), 6, 2),
      C = toMatrix(randomMatrix(rand, 2, 7), 2, 7);
    const a = Float64Array.from(B.mmul(C).to1DArray());
    const r = svd(a, 6, 7);
    expect(r.rank).toBe(2);
    for (let i = 2; i < 6; i++) expect(r.S[i]).toBeLessThan(1e-15 * r.S[0]);
    checkFactorization(a, 6, 7, r);
    // an exactly repeated row: σ_min is exactly 0 after rotation
    const rep = new Float64Array([1, 2, 3, 1, 2, 3, 2, 4, 6]);
    const r2 = svd(rep, 3, 3);
    expect(r2.rank).toBe(1);
    checkFactorization(rep, 3, 3, r2);
  });

  it('a singular planar 2-link Jacobian (arm straight, θ₂ = 0) has σ_min = 0 and κ = ∞ downstream', () => {
    // J = [[−l1 s1 − l2 s12, −l2 s12], [l1 c1 + l2 c12, l2 c12]] at θ = (0.3, 0): columns parallel
    const l1 = 1,
      l2 = 0.7,
      t = 0.3;
    const J = new Float64Array([
      -(l1 + l2) * Math.sin(t),
      -l2 * Math.sin(t),
      (l1 + l2) * Math.cos(t),
      l2 * Math.cos(t),
    ]);
    const r = svd(J, 2, 2);
    expect(r.S[1]).toBeLessThan(1e-15);
    expect(r.S[0]).toBeCloseTo(Math.hypot(l1 + l2, l2), 14);
  });

  it('huge and tiny scales do not overflow or underflow (exact power-of-two scaling)', () => {
    const rand = mulberry32(3);
    const base = randomMatrix(rand, 3, 5);
    const ref = svd(base, 3, 5).S;
    for (const e of [-1000, -600, 600, 1020]) {
      const a = base.map((x) => x * 2 ** e);
      const r = svd(a, 3, 5);
      for (let i = 0; i < 3; i++) expect(r.S[i] / 2 ** e).toBeCloseTo(ref[i], 13);
    }
  });

  it('non-finite entries throw a RangeError that names the entry, before any work', () => {
    const a = new Float64Array([1, 2, 3, 4, NaN, 6]);
    expect(() => svd(a, 2, 3)).toThrow(RangeError);
    expect(() => svd(a, 2, 3)).toThrow(/a\[4\] \(row 1, column 1\) is NaN/);
    expect(() => svd([1, Infinity], 1, 2)).toThrow(/a\[1\] \(row 0, column 1\) is Infinity/);
    expect(() => svd([1, 2], 2, 2)).toThrow(/needs 4/);
    expect(() => svd([1, 2], 0, 2)).toThrow(/positive integers/);
  });
});

describe('svd: stopping rule and diagnostics', () => {
  it('offness per sweep ends below the rotation tolerance √ℓ·ε, and sweeps ≤ MAX_SWEEPS', () => {
    const rand = mulberry32(11);
    for (let t = 0; t < 20; t++) {
      const a = randomMatrix(rand, 6, 7);
      const r = svd(a, 6, 7, { precondition: 'never' });
      expect(r.sweeps).toBeGreaterThan(1);
      expect(r.sweeps).toBeLessThanOrEqual(MAX_SWEEPS);
      expect(r.offness.length).toBe(r.sweeps);
      expect(r.offness[r.sweeps - 1]).toBeLessThanOrEqual(rotationTolerance(7));
      expect(r.offness[0]).toBeGreaterThan(1e-3);
    }
  });

  it('warm start from the previous factor: same result, fewer sweeps on a slightly changed matrix', () => {
    const rand = mulberry32(5);
    const ws = new SVDWorkspace();
    const a = randomMatrix(rand, 6, 7);
    svdInto(ws, a, 6, 7);
    const cold = ws.sweeps;
    const b = a.map((x) => x + 1e-4 * (rand() - 0.5));
    svdInto(ws, b, 6, 7, { warmStart: true });
    const warmSweeps = ws.sweeps;
    const warmS = Array.from(ws.S);
    const ref = svd(b, 6, 7);
    expect(warmSweeps).toBeLessThan(cold);
    warmS.forEach((s, i) => expect(s).toBeCloseTo(ref.S[i], 13));
    checkFactorization(b, 6, 7, ws);
  });

  it('a workspace reused across shapes gives the same answers as fresh calls', () => {
    const ws = new SVDWorkspace();
    const rand = mulberry32(9);
    for (const [m, n] of [
      [3, 7],
      [6, 7],
      [3, 7],
      [7, 3],
      [6, 100],
    ] as const) {
      const a = randomMatrix(rand, m, n);
      svdInto(ws, a, m, n);
      const ref = svd(a, m, n);
      expect(maxAbsDiff(toMatrix(ws.S, 1, ws.k), toMatrix(ref.S, 1, ref.k))).toBe(0);
    }
  });
});

describe('svd(): the one-shot form', () => {
  it('returns arrays of its own on every call, though the working storage is reused per shape (seed 21)', () => {
    const rand = mulberry32(21);
    const a = randomMatrix(rand, 6, 7),
      b = randomMatrix(rand, 6, 7);
    const ra = svd(a, 6, 7);
    const keep = {
      U: Float64Array.from(ra.U),
      S: Float64Array.from(ra.S),
      V: Float64Array.from(ra.V),
      off: Float64Array.from(ra.offness),
    };
    const rb = svd(b, 6, 7);
    expect(rb.S).not.toEqual(ra.S);
    expect(ra.U).toEqual(keep.U);
    expect(ra.S).toEqual(keep.S);
    expect(ra.V).toEqual(keep.V);
    expect(ra.offness).toEqual(keep.off);
    // the same as a fresh workspace gives, and never a warm start from the previous call
    const ws = new SVDWorkspace();
    svdInto(ws, b, 6, 7);
    expect(Array.from(rb.S)).toEqual(Array.from(ws.S));
    const again = svd(b, 6, 7, { warmStart: true });
    expect(Array.from(again.S)).toEqual(Array.from(ws.S));
    expect(again.sweeps).toBe(ws.sweeps);
  });

  it('many results at once stay intact (results share blocks, never entries)', () => {
    const rand = mulberry32(22);
    const inputs = Array.from({ length: 3000 }, () => randomMatrix(rand, 3, 7));
    const results = inputs.map((a) => svd(a, 3, 7));
    results.forEach((r, i) => {
      if (i % 97 === 0)
        expect(Array.from(r.S)).toEqual(Array.from(svdInto(new SVDWorkspace(), inputs[i], 3, 7).S));
    });
  });
});

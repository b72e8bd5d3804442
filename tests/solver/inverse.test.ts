import { describe, expect, it } from 'vitest';
import { Matrix, inverse, pseudoInverse as mlPseudoInverse } from 'ml-matrix';
import {
  SDLS_GAMMA_MAX,
  applyGains,
  conditionNumber,
  dampedLeastSquares,
  manipulability,
  pseudoInverse,
  sdlsStep,
  svd,
  transposeGains,
  variableDamping,
} from '../../src/solver/index.ts';
import { mulberry32, randomMatrix } from '../helpers/random.ts';
import { maxAbsDiff, toMatrix } from '../helpers/matrix.ts';

describe('pseudoinverse J⁺ = V Σ⁺ Uᵀ', () => {
  it('equals the lecture’s Jᵀ(JJᵀ)⁻¹ for a fat matrix of full row rank (seed 21)', () => {
    const rand = mulberry32(21);
    for (const [m, n] of [
      [2, 3],
      [3, 7],
      [6, 7],
      [6, 20],
    ] as const) {
      const J = randomMatrix(rand, m, n);
      const Jm = toMatrix(J, m, n);
      const lecture = Jm.transpose().mmul(inverse(Jm.mmul(Jm.transpose())));
      expect(maxAbsDiff(toMatrix(pseudoInverse(J, m, n), n, m), lecture)).toBeLessThan(1e-10);
    }
  });

  it('agrees with ml-matrix’s pseudoInverse, tall and wide (seed 22)', () => {
    const rand = mulberry32(22);
    for (const [m, n] of [
      [7, 3],
      [3, 7],
      [5, 5],
    ] as const) {
      const J = randomMatrix(rand, m, n);
      expect(
        maxAbsDiff(toMatrix(pseudoInverse(J, m, n), n, m), mlPseudoInverse(toMatrix(J, m, n))),
      ).toBeLessThan(1e-10);
    }
  });

  it('gives the minimum-norm solution: J J⁺ dX = dX, and J⁺dX ⟂ null(J) (seed 23)', () => {
    const rand = mulberry32(23);
    const m = 3,
      n = 7;
    const J = randomMatrix(rand, m, n),
      dX = randomMatrix(rand, m, 1);
    const P = toMatrix(pseudoInverse(J, m, n), n, m);
    const dTheta = P.mmul(toMatrix(dX, m, 1));
    expect(maxAbsDiff(toMatrix(J, m, n).mmul(dTheta), toMatrix(dX, m, 1))).toBeLessThan(1e-12);
    // every null-space direction (I − J⁺J) w is orthogonal to dΘ
    const nullDir = Matrix.eye(n, n)
      .sub(P.mmul(toMatrix(J, m, n)))
      .mmul(toMatrix(randomMatrix(rand, n, 1), n, 1));
    expect(Math.abs(nullDir.transpose().mmul(dTheta).get(0, 0))).toBeLessThan(1e-12);
  });

  it('uses a relative cut-off: a rank-1 matrix scaled by 1e-200 still gets a rank-1 inverse', () => {
    const J = new Float64Array([1, 2, 2, 4]).map((x) => x * 1e-200);
    const P = pseudoInverse(J, 2, 2);
    for (const x of P) expect(Number.isFinite(x)).toBe(true);
    // J⁺ of the rank-1 matrix a bᵀ is b aᵀ/(‖a‖²‖b‖²): here 1e200 · [1 2; 2 4]/25
    const expected = [1, 2, 2, 4].map((x) => (x * 1e200) / 25);
    P.forEach((x, i) => expect(x / expected[i]).toBeCloseTo(1, 10));
  });

  it('rejects a bad rcond', () => {
    expect(() => pseudoInverse([1, 0, 0, 1], 2, 2, -1)).toThrow(/rcond/);
    expect(() => pseudoInverse([1, 0, 0, 1], 2, 2, NaN)).toThrow(/rcond/);
  });
});

describe('damped least squares dΘ = Σ σ_i/(σ_i²+λ²) v_i u_iᵀ dX', () => {
  it('equals the lecture’s Jᵀ(JJᵀ + λ²I)⁻¹ dX for several λ (seed 31)', () => {
    const rand = mulberry32(31);
    for (const lambda of [0.01, 0.1, 1]) {
      const m = 3,
        n = 7;
      const J = randomMatrix(rand, m, n),
        dX = randomMatrix(rand, m, 1);
      const Jm = toMatrix(J, m, n);
      const lecture = Jm.transpose()
        .mmul(inverse(Jm.mmul(Jm.transpose()).add(Matrix.eye(m, m).mul(lambda * lambda))))
        .mmul(toMatrix(dX, m, 1));
      const { dTheta, filterFactors, sigma } = dampedLeastSquares(J, m, n, dX, lambda);
      expect(maxAbsDiff(toMatrix(dTheta, n, 1), lecture)).toBeLessThan(1e-12);
      sigma.forEach((s, i) =>
        expect(filterFactors[i]).toBeCloseTo(s / (s * s + lambda * lambda), 14),
      );
    }
  });

  it('also minimizes ‖J dΘ − dX‖² + λ²‖dΘ‖²: perturbing dΘ only raises it (seed 32)', () => {
    const rand = mulberry32(32);
    const m = 2,
      n = 3,
      lambda = 0.3;
    const J = randomMatrix(rand, m, n),
      dX = randomMatrix(rand, m, 1);
    const cost = (t: ArrayLike<number>) => {
      const r = toMatrix(J, m, n)
        .mmul(toMatrix(t, n, 1))
        .sub(toMatrix(dX, m, 1));
      return r.norm() ** 2 + lambda ** 2 * toMatrix(t, n, 1).norm() ** 2;
    };
    const { dTheta } = dampedLeastSquares(J, m, n, dX, lambda);
    const best = cost(dTheta);
    for (let t = 0; t < 50; t++) {
      const p = dTheta.map((x) => x + 1e-3 * (rand() - 0.5));
      expect(cost(p)).toBeGreaterThan(best);
    }
  });

  it('stays bounded at an exact singularity (‖dΘ‖ ≤ ‖dX‖/(2λ)) while the pseudoinverse gain there is cut', () => {
    // the lecture's two-link arm fully stretched: θ₂ = 0, rank 1
    const l1 = 1,
      l2 = 0.7,
      t = 0.4;
    const J = new Float64Array([
      -(l1 + l2) * Math.sin(t),
      -l2 * Math.sin(t),
      (l1 + l2) * Math.cos(t),
      l2 * Math.cos(t),
    ]);
    const dX = [Math.cos(t), Math.sin(t)]; // straight out along the arm: the singular direction
    for (const lambda of [0.01, 0.1]) {
      const { dTheta } = dampedLeastSquares(J, 2, 2, dX, lambda);
      expect(Math.hypot(dTheta[0], dTheta[1])).toBeLessThanOrEqual(1 / (2 * lambda) + 1e-12);
    }
    const { dTheta } = dampedLeastSquares(J, 2, 2, dX, 0);
    for (const x of dTheta) expect(Number.isFinite(x)).toBe(true);
  });

  it('rejects λ < 0, NaN and a dX of the wrong length', () => {
    expect(() => dampedLeastSquares([1, 0, 0, 1], 2, 2, [1, 1], -0.1)).toThrow(
      /λ must be a finite number ≥ 0/,
    );
    expect(() => dampedLeastSquares([1, 0, 0, 1], 2, 2, [1, 1], NaN)).toThrow(/λ/);
    expect(() => dampedLeastSquares([1, 0, 0, 1], 2, 2, [1], 0.1)).toThrow(/dX has 1 entries/);
    expect(() => dampedLeastSquares([1, 0, 0, 1], 2, 2, [1, NaN], 0.1)).toThrow(/dX\[1\]/);
  });
});

describe('variable damping (Chiaverini; Maciejewski–Klein)', () => {
  it('λ = 0 outside the singular region, λ_max at σ_min = 0, monotone in between', () => {
    expect(variableDamping(0.2, 0.1, 0.1)).toBe(0);
    expect(variableDamping(0.1, 0.1, 0.1)).toBe(0);
    expect(variableDamping(0, 0.1, 0.1)).toBe(0.1);
    let prev = Infinity;
    for (let s = 0; s <= 0.1; s += 0.01) {
      const l = variableDamping(s, 0.1, 0.1);
      // λ² = (1 − (σ/ε)²) λ_max²
      expect(l * l).toBeCloseTo((1 - (s / 0.1) ** 2) * 0.01, 14);
      expect(l).toBeLessThanOrEqual(prev);
      prev = l;
    }
  });
});

describe('Jacobian transpose and SDLS', () => {
  it('transpose: dΘ = α Jᵀ dX with α = ⟨dX, JJᵀdX⟩/‖JJᵀdX‖² (seed 41)', () => {
    const rand = mulberry32(41);
    const m = 3,
      n = 7;
    const J = randomMatrix(rand, m, n),
      dX = randomMatrix(rand, m, 1);
    const f = svd(J, m, n);
    const gains = new Float64Array(f.k),
      coeff = new Float64Array(f.k);
    transposeGains(gains, f, dX, coeff);
    const dTheta = applyGains(new Float64Array(n), f, dX, gains);
    const Jm = toMatrix(J, m, n),
      x = toMatrix(dX, m, 1);
    const JJtx = Jm.mmul(Jm.transpose()).mmul(x);
    const alpha = x.transpose().mmul(JJtx).get(0, 0) / JJtx.norm() ** 2;
    expect(maxAbsDiff(toMatrix(dTheta, n, 1), Jm.transpose().mmul(x).mul(alpha))).toBeLessThan(
      1e-13,
    );
  });

  it('SDLS: no joint moves more than γ_max = π/4, and small well-conditioned steps equal the pseudoinverse (seed 42)', () => {
    const rand = mulberry32(42);
    const m = 3,
      n = 7;
    for (let t = 0; t < 20; t++) {
      const J = randomMatrix(rand, m, n);
      const f = svd(J, m, n);
      const colNorms = Array.from({ length: n }, (_, j) =>
        Math.hypot(J[j], J[n + j], J[2 * n + j]),
      );
      const big = [10, -10, 10];
      const out = sdlsStep(
        new Float64Array(n),
        new Float64Array(m),
        f,
        big,
        colNorms,
        new Float64Array(m),
      );
      for (const x of out) expect(Math.abs(x)).toBeLessThanOrEqual(SDLS_GAMMA_MAX + 1e-15);
      const small = [1e-6, -2e-6, 1.5e-6];
      const s = sdlsStep(
        new Float64Array(n),
        new Float64Array(m),
        f,
        small,
        colNorms,
        new Float64Array(m),
      );
      const p = toMatrix(pseudoInverse(J, m, n), n, m).mmul(toMatrix(small, m, 1));
      expect(maxAbsDiff(toMatrix(s, n, 1), p)).toBeLessThan(1e-15);
    }
  });
});

describe('condition number and manipulability', () => {
  it('κ = σ_max/σ_min, Infinity at σ_min = 0 (also for J = 0), never NaN', () => {
    expect(conditionNumber([3, 1.5])).toBe(2);
    expect(conditionNumber([3, 0])).toBe(Infinity);
    expect(conditionNumber([0, 0])).toBe(Infinity);
    expect(Number.isNaN(conditionNumber(svd(new Float64Array(6), 2, 3).S))).toBe(false);
  });

  it('manipulability Π σ_i = √det(JJᵀ) (seed 51)', () => {
    const rand = mulberry32(51);
    const J = randomMatrix(rand, 3, 7);
    const Jm = toMatrix(J, 3, 7);
    const det = new Matrix(Jm.mmul(Jm.transpose())).to2DArray();
    const d =
      det[0][0] * (det[1][1] * det[2][2] - det[1][2] * det[2][1]) -
      det[0][1] * (det[1][0] * det[2][2] - det[1][2] * det[2][0]) +
      det[0][2] * (det[1][0] * det[2][1] - det[1][1] * det[2][0]);
    expect(manipulability(svd(J, 3, 7).S)).toBeCloseTo(Math.sqrt(d), 12);
  });
});

/**
 * Every kernel registered by k agrees with the reference kernel (src/solver/svd/reference.ts):
 * - σ within a few ulps: |Δσ_i| ≤ 16 ε σ_i κ(B), where B is the matrix of short-side vectors scaled
 *   to unit length (Demmel & Veselić 1992: one-sided Jacobi determines σ_i to O(ε κ(B)) relative,
 *   whatever the order of the rotations; κ(B) is 1 to 100 here);
 * - the factors within a few ulps over the relative gap of each σ_i (a singular vector is determined
 *   only to ε / gap);
 * - the same sweep count within one. The k = 3 kernel runs the reference's pairs in the reference's
 *   order (its sweeps differed in 1 of 1000 arm7 poses, by one); the k = 6 kernel's round-robin
 *   order does not, and measured on 1000 random poses each (seed 11), arm7's and puma6's Jacobians
 *   took within one sweep of the reference in 998 and 999 cases, two sweeps in the others. The test
 *   asserts within one but for at most ⌈1 %⌉ of each sample, and within two on all of it.
 * Options run as a matrix: kernel × shape × preconditioning × input kind, each with its seed.
 */
import { describe, expect, it } from 'vitest';
import { Matrix, SVD } from 'ml-matrix';
import { EPS } from '../../src/solver/linalg.ts';
import { KERNELS, svd, type SVDOptions, type SVDResult } from '../../src/solver/svd/index.ts';
import { createChain, jacobian, presets } from '../../src/solver/index.ts';
import { loadGraded, loadGradedWide } from '../helpers/graded.ts';
import { mulberry32, randomMatrix, randomTheta } from '../helpers/random.ts';

/** σ agree to SIGMA_ULPS ulps of the larger, relative. */
const SIGMA_ULPS = 16;
/** Factors agree to VECTOR_ULPS ulps over the relative gap of σ_i to its neighbours. */
const VECTOR_ULPS = 64;

/** The relative gap of σ_i: min over j ≠ i of |σ_i − σ_j| / σ_max (∞ when k = 1). */
function relativeGap(S: Float64Array, i: number): number {
  let g = Infinity;
  for (let j = 0; j < S.length; j++) if (j !== i) g = Math.min(g, Math.abs(S[i] - S[j]) / S[0]);
  return g;
}

/** κ of the short-side vectors of A (rows when m ≤ n, else columns), each scaled to unit length (ml-matrix). */
function scaledCondition(a: ArrayLike<number>, m: number, n: number): number {
  const wide = m <= n,
    k = Math.min(m, n),
    L = Math.max(m, n);
  const B = new Matrix(k, L);
  for (let i = 0; i < k; i++) {
    let s = 0;
    for (let j = 0; j < L; j++) {
      const v = wide ? a[i * n + j] : a[j * n + i];
      s += v * v;
    }
    for (let j = 0; j < L; j++) B.set(i, j, (wide ? a[i * n + j] : a[j * n + i]) / Math.sqrt(s));
  }
  const d = new SVD(B, { autoTranspose: true }).diagonal;
  return d[0] / d[k - 1];
}

/** Sweep differences kernel − reference, collected by compare() for the tests that count them. */
let sweepDiffs: number[] = [];

function compare(
  a: ArrayLike<number>,
  m: number,
  n: number,
  options: SVDOptions,
  label: string,
): { kernel: SVDResult; ref: SVDResult } {
  const kernel = svd(a, m, n, options);
  const ref = svd(a, m, n, { ...options, kernel: 'reference' });
  expect(ref.kernel).toBe('reference');
  const k = ref.k;
  const kappa = scaledCondition(a, m, n);
  for (let i = 0; i < k; i++) {
    const scale = Math.max(ref.S[i], kernel.S[i]);
    expect(
      Math.abs(kernel.S[i] - ref.S[i]),
      `${label} σ_${i + 1} (κ(B) = ${kappa.toPrecision(3)})`,
    ).toBeLessThanOrEqual(SIGMA_ULPS * EPS * scale * kappa);
  }
  for (let i = 0; i < k; i++) {
    const gap = relativeGap(ref.S, i);
    if (gap < 1e-6 || ref.S[i] <= 1e-12 * ref.S[0]) continue; // a repeated or zero σ: the vectors are not unique
    const bound = (VECTOR_ULPS * EPS) / Math.min(gap, 1);
    // u_i and v_i up to one common sign
    let dot = 0;
    for (let r = 0; r < m; r++) dot += kernel.U[r * k + i] * ref.U[r * k + i];
    const sign = dot < 0 ? -1 : 1;
    for (let r = 0; r < m; r++)
      expect(
        Math.abs(kernel.U[r * k + i] - sign * ref.U[r * k + i]),
        `${label} u_${i + 1}`,
      ).toBeLessThanOrEqual(bound);
    for (let r = 0; r < n; r++)
      expect(
        Math.abs(kernel.V[r * k + i] - sign * ref.V[r * k + i]),
        `${label} v_${i + 1}`,
      ).toBeLessThanOrEqual(bound);
  }
  sweepDiffs.push(kernel.sweeps - ref.sweeps);
  expect(kernel.converged).toBe(true);
  return { kernel, ref };
}

/**
 * The sweep counts of the comparisons since the last call: k = 3 within one always and equal in
 * 99 %; k = 6 within one except in at most ⌈1 %⌉ of the comparisons, and within two always.
 */
function expectSweepsAgree(kernelName: string): void {
  const d = sweepDiffs;
  sweepDiffs = [];
  expect(d.length).toBeGreaterThan(0);
  const beyondOne = d.filter((x) => Math.abs(x) > 1).length;
  const allowed = Math.ceil(0.01 * d.length);
  if (kernelName === 'k3') {
    expect(beyondOne).toBe(0);
    const differ = d.filter((x) => x !== 0).length;
    expect(
      differ,
      `the k = 3 kernel's sweeps differ from the reference's in ${differ} of ${d.length}`,
    ).toBeLessThanOrEqual(allowed);
  }
  expect(beyondOne, `more than one sweep apart in ${beyondOne} of ${d.length}`).toBeLessThanOrEqual(
    allowed,
  );
  expect(Math.max(...d.map(Math.abs))).toBeLessThanOrEqual(2);
}

const SHAPES: Record<string, [number, number][]> = {
  k3: [
    [3, 3],
    [3, 7],
    [7, 3],
    [3, 20],
    [20, 3],
    [3, 100],
  ],
  k6: [
    [6, 6],
    [6, 7],
    [7, 6],
    [6, 20],
    [20, 6],
    [6, 100],
  ],
};

describe('svd kernels agree with the reference kernel', () => {
  it('the registry holds the k = 3 and k = 6 kernels, and `kernel` reports which ran', () => {
    expect([...KERNELS.keys()].sort()).toEqual([3, 6]);
    expect(svd(randomMatrix(mulberry32(1), 3, 7), 3, 7).kernel).toBe('k3');
    expect(svd(randomMatrix(mulberry32(1), 6, 7), 6, 7).kernel).toBe('k6');
    expect(svd(randomMatrix(mulberry32(1), 4, 7), 4, 7).kernel).toBe('reference');
    expect(svd(randomMatrix(mulberry32(1), 6, 7), 6, 7, { kernel: 'reference' }).kernel).toBe(
      'reference',
    );
  });

  for (const [name, shapes] of Object.entries(SHAPES)) {
    for (const [m, n] of shapes) {
      for (const precondition of ['auto', 'never', 'always'] as const) {
        const seed = 100 + m * 7 + n;
        it(`${name}, ${m}×${n}, precondition=${precondition}, uniform random (seed ${seed})`, () => {
          const rand = mulberry32(seed);
          for (let t = 0; t < 20; t++) {
            const a = randomMatrix(rand, m, n);
            const { kernel } = compare(a, m, n, { precondition }, `trial ${t}`);
            expect(kernel.kernel).toBe(name);
          }
          expectSweepsAgree(name);
        });
      }
    }
  }

  for (const [preset, rows] of [
    ['arm7', 3],
    ['arm7', 6],
    ['puma6', 6],
    ['snake', 6],
    ['snake', 3],
  ] as const) {
    const seed = 11;
    it(`${preset} Jacobians, ${rows} rows, at 1000 random poses (seed ${seed})`, () => {
      const p = presets[preset]();
      const chain = createChain(p.spec);
      const rand = mulberry32(seed);
      for (let t = 0; t < 1000; t++) {
        const J = jacobian(chain, randomTheta(rand, chain.lower, chain.upper)).subarray(
          0,
          rows * chain.n,
        );
        compare(J, rows, chain.n, {}, `pose ${t}`);
      }
      expectSweepsAgree(rows === 3 ? 'k3' : 'k6');
    }, 60_000);
  }

  it('on the shared graded sets, k = 3 and k = 6 shapes (and their transposes)', () => {
    let count = 0;
    for (const c of [...loadGraded(), ...loadGradedWide()]) {
      const k = Math.min(c.m, c.n);
      if (k !== 3 && k !== 6) continue;
      compare(c.A.flat(), c.m, c.n, {}, `seed ${c.seed} ${c.m}×${c.n}`);
      const at = new Float64Array(c.m * c.n);
      for (let i = 0; i < c.m; i++) for (let j = 0; j < c.n; j++) at[j * c.m + i] = c.A[i][j];
      compare(at, c.n, c.m, {}, `seed ${c.seed} ${c.n}×${c.m}`);
      count++;
    }
    expect(count).toBeGreaterThan(20);
    sweepDiffs = [];
  });
});

/**
 * dampedNormalSolveInto (inverse.ts), the one Cholesky DLS of both solvers, against the lecture's
 * formula dΘ = Σ σ_i/(σ_i² + λ²) v_i u_iᵀ dX through ml-matrix's SVD (an independent reference):
 * wide and tall J, dense and with a block structure, the floor, and its refusals.
 * Matrix: shapes × λ (seed 84).
 */
import { describe, expect, it } from 'vitest';
import { Matrix, SVD } from 'ml-matrix';
import { dampedNormalSolveInto, type JacobianBlocks } from '../../src/solver/index.ts';
import { mulberry32, randomMatrix } from '../helpers/random.ts';

function formula(a: Float64Array, m: number, n: number, dX: number[], l2: number): number[] {
  const J = new Matrix(
    Array.from({ length: m }, (_, i) => Array.from(a.subarray(i * n, i * n + n))),
  );
  const svd = new SVD(J, { autoTranspose: true }),
    U = svd.leftSingularVectors,
    V = svd.rightSingularVectors;
  const out = new Array(n).fill(0);
  svd.diagonal.forEach((s, i) => {
    const c = (dX.reduce((acc, x, r) => acc + U.get(r, i) * x, 0) * s) / (s * s + l2);
    for (let j = 0; j < n; j++) out[j] += c * V.get(j, i);
  });
  return out;
}

const rel = (a: ArrayLike<number>, b: number[]) =>
  Math.max(...b.map((x, j) => Math.abs(x - a[j]))) / Math.max(...b.map(Math.abs));

describe('dampedNormalSolveInto equals the DLS formula (seed 84)', () => {
  it.each([
    [3, 7, 0.01],
    [6, 6, 0.1],
    [12, 33, 1e-4],
    [9, 4, 0.05],
    [6, 2, 1e-3],
  ])('%i × %i, λ² = %f: dense, within 1e-10 relative; λ² written back', (m, n, l2) => {
    const rand = mulberry32(84 + m * n);
    const J = randomMatrix(rand, m, n);
    const dX = Array.from({ length: m }, () => rand() - 0.5);
    const out = new Float64Array(n);
    const p = Math.min(m, n);
    const damping = Float64Array.of(l2, 0);
    expect(
      dampedNormalSolveInto(
        out,
        J,
        m,
        n,
        dX,
        damping,
        new Float64Array(p * p),
        new Float64Array(p),
        null,
      ),
    ).toBe(true);
    expect(rel(out, formula(J, m, n, dX, l2))).toBeLessThan(1e-10);
    expect(damping[0]).toBe(l2);
  });

  it('a block structure (two groups sharing two columns) gives the dense answer; its zeros are skipped', () => {
    const rand = mulberry32(85);
    const m = 6,
      n = 8;
    const J = randomMatrix(rand, m, n);
    // group 0 (rows 0–2) on columns 0–4, group 1 (rows 3–5) on columns 0, 1, 5, 6, 7
    const own = [
      [0, 1, 2, 3, 4],
      [0, 1, 5, 6, 7],
    ];
    for (let i = 0; i < m; i++)
      for (let j = 0; j < n; j++) if (!own[i < 3 ? 0 : 1].includes(j)) J[i * n + j] = 0;
    const blocks: JacobianBlocks = {
      rowGroup: Int32Array.of(0, 0, 0, 1, 1, 1),
      // pairs (0,0), (1,0), (1,1)
      start: Int32Array.of(0, 5, 7, 12),
      cols: Int32Array.of(0, 1, 2, 3, 4, 0, 1, 0, 1, 5, 6, 7),
    };
    const dX = Array.from({ length: m }, () => rand() - 0.5);
    const a = new Float64Array(n),
      b = new Float64Array(n);
    const ws = () => [new Float64Array(36), new Float64Array(6)] as const;
    dampedNormalSolveInto(a, J, m, n, dX, Float64Array.of(0.02, 0), ...ws(), blocks);
    dampedNormalSolveInto(b, J, m, n, dX, Float64Array.of(0.02, 0), ...ws(), null);
    expect(rel(a, Array.from(b))).toBeLessThan(1e-14);
    expect(rel(a, formula(J, m, n, dX, 0.02))).toBeLessThan(1e-10);
  });

  it('the floor raises a λ² below floorRelative · tr(JJᵀ)/p, and says so; λ² = 0 and a singular J are refused', () => {
    const rand = mulberry32(86);
    const J = randomMatrix(rand, 3, 5);
    const dX = [0.1, -0.2, 0.05];
    let tr = 0;
    for (const x of J) tr += x * x;
    const damping = Float64Array.of(1e-20, 1e-8);
    const out = new Float64Array(5);
    expect(
      dampedNormalSolveInto(
        out,
        J,
        3,
        5,
        dX,
        damping,
        new Float64Array(9),
        new Float64Array(3),
        null,
      ),
    ).toBe(true);
    expect(damping[0] / ((1e-8 * tr) / 3) - 1).toBeLessThan(1e-12);
    expect(rel(out, formula(J, 3, 5, dX, damping[0]))).toBeLessThan(1e-6);
    // λ² = 0 with no floor: refused (the pseudoinverse is the SVD's), dΘ untouched
    out.fill(7);
    expect(
      dampedNormalSolveInto(
        out,
        J,
        3,
        5,
        dX,
        Float64Array.of(0, 0),
        new Float64Array(9),
        new Float64Array(3),
        null,
      ),
    ).toBe(false);
    expect(Array.from(out)).toEqual([7, 7, 7, 7, 7]);
    // two equal rows and λ² at 10⁻³⁰ of them: a pivot under the floor of rounding, refused
    const S = Float64Array.of(1, 2, 3, 1, 2, 3);
    expect(
      dampedNormalSolveInto(
        new Float64Array(3),
        S,
        2,
        3,
        [1, 1],
        Float64Array.of(1e-30, 0),
        new Float64Array(4),
        new Float64Array(2),
        null,
      ),
    ).toBe(false);
  });
});

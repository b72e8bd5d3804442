/**
 * Regression (issue 20): a warm-started SVD returned NaN. After about 20 warm-started svdInto
 * calls on a rank-deficient 6×5 J, the previous factor Q_prev carried subnormal entries (its last
 * row (−0.707, 0.707, 9.6·10⁻³¹⁶, 1.2·10⁻³¹⁷, −7.2·10⁻³¹⁸)); Q_prevᵀ W then had a row of
 * subnormals, and the reference sweep rescaled it by 2^(−s) with s ≈ −1049: 2^1049 is Infinity,
 * and 0 · Infinity = NaN. σ came out (1.31, 0.55, 0.081, NaN, NaN) where a cold svd() of the same
 * matrix gives (1.749, 1.310, 0.550, 0.081, 6.3·10⁻¹⁸). solveIK then threw "svd: a[0] … is NaN"
 * on the next J. The rescale is now two exact factors.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { SVDWorkspace, createChain, solveIK, svd, svdInto } from '../../src/solver/index.ts';

// the J (6×5, row-major) and Q_prev (5×5) of the failing call, as the solver had them
const A = [
  -0.11013592254716636, -0.11013592254716636, -0.19583055014900166, -0.006458331235006363,
  3.469446951953614e-18, -0.011659661080625074, -0.011659661080625074, 0.03988091322916282,
  -0.00426595194607989, -7.589415207398531e-19, 0, 0, 0, -0.14120938924750248, 0, 0, 0, 0,
  -0.5511529557751407, 0.19940456614581412, 0, 0, 0, 0.8344042301788297, 0.9791527507450083, 1, 1,
  1, 0, -0.03870025463331015,
];
const Q_PREV = [
  0.5746150763913347, 0.5746150763913349, 0.5815110691056785, -0.011934414443621944,
  -0.03657149473325305, 0.019533993513335787, 0.01953399351333579, 0.02009417267231297,
  0.7125000583252752, 0.7008400226199587, 0.010056889724687103, 0.010056889724687103,
  0.010528254225816394, -0.7015705499165185, 0.7123802617218744, 0.41150309360959764,
  0.41150309360959786, -0.813222144678285, -1.1322869362178484e-5, 0.0003888137232823566,
  -0.7071067811865478, 0.7071067811865478, 9.61054e-316, 1.243307e-317, -7.20834e-318,
];

/** The workspace's previous factor (an internal field, set here to replay the failing call). */
function setWarmFactor(ws: SVDWorkspace, q: number[]): void {
  const internal = ws as unknown as { qPrev: Float64Array; warmRowsAreRows: boolean };
  internal.qPrev.set(q);
  internal.warmRowsAreRows = false; // a tall J: the working rows are its columns
  ws.hasWarm = true;
}

describe('regression: a warm-started SVD never returns NaN (issue 20)', () => {
  it('the failing call replayed: σ finite and equal to a cold svd() to 10⁻¹² σ₁', () => {
    const ws = new SVDWorkspace();
    svdInto(ws, A, 6, 5); // the shape
    setWarmFactor(ws, Q_PREV);
    const warm = Array.from(svdInto(ws, A, 6, 5, { warmStart: true }).S);
    const cold = Array.from(svd(A, 6, 5).S);
    expect(warm.every(Number.isFinite)).toBe(true);
    warm.forEach((s, i) => expect(Math.abs(s - cold[i])).toBeLessThan(1e-12 * cold[0]));
    expect(Array.from(ws.U).every(Number.isFinite) && Array.from(ws.V).every(Number.isFinite)).toBe(
      true,
    );
  });

  // the chain: revolute axes z, z, z, (1, 1, 0), x; goal (−0.0016, 0.0357, 0) turned
  // 1.37 rad about z; θ₀ = (1.41, 2.88, −2.66, 0, 0). Links of 0.1 along z and x by turns.
  const spec = {
    joints: [
      [0, 0, 1],
      [0, 0, 1],
      [0, 0, 1],
      [1, 1, 0],
      [1, 0, 0],
    ].map((axis, i) => ({
      axis,
      origin: { xyz: i === 0 ? [0, 0, 0] : i % 2 ? [0, 0, 0.1] : [0.1, 0, 0] },
    })),
    tool: { xyz: [0.1, 0, 0] },
  };
  const goal = {
    position: [-0.0016, 0.0357, 0],
    orientation: [0, 0, Math.sin(1.37 / 2), Math.cos(1.37 / 2)],
  };
  it.each([
    ['transpose', 0],
    ['transpose', undefined],
    ['pinv', 0],
    ['dls', undefined],
  ] as const)('solveIK, method %s, λ %s, restarts on: no throw, Θ finite', (method, lambda) => {
    const chain = createChain(spec);
    const r = solveIK(chain, [1.41, 2.88, -2.66, 0, 0], goal, {
      method,
      ...(lambda === 0 ? { lambda: 0 } : {}),
    });
    expect(Array.from(r.theta).every(Number.isFinite)).toBe(true);
    expect(Number.isFinite(r.positionError)).toBe(true);
  });

  it('property: 30 warm-started calls along a path of rank-deficient 6×5 matrices match cold ones (fast-check, seed 2020)', () => {
    const seed = 2020;
    console.log(`fast-check seed ${seed}`);
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 48, maxLength: 48 }),
        fc.double({ min: 1e-6, max: 0.05, noNaN: true }),
        (r, speed) => {
          const ws = new SVDWorkspace();
          for (let t = 0; t < 30; t++) {
            // rank 4: a 6×4 times 4×5 product, drifting slowly (a joint path)
            const c = Math.cos(speed * t),
              s = Math.sin(speed * t);
            const a = new Float64Array(30);
            for (let i = 0; i < 6; i++)
              for (let j = 0; j < 5; j++) {
                let v = 0;
                for (let q = 0; q < 4; q++)
                  v += (c * r[i * 4 + q] + s * r[(i * 4 + q + 7) % 24]) * r[24 + q * 5 + j];
                a[i * 5 + j] = j === 4 ? 0 : v; // a zero column too, as a joint with no effect
              }
            const warm = Array.from(svdInto(ws, a, 6, 5, { warmStart: t > 0 }).S);
            const cold = Array.from(svd(a, 6, 5).S);
            if (!warm.every(Number.isFinite)) return false;
            if (warm.some((x, i) => Math.abs(x - cold[i]) > 1e-10 * (cold[0] || 1))) return false;
          }
          return true;
        },
      ),
      { seed, numRuns: 60 },
    );
  });
});

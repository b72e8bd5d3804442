import { describe, expect, it } from 'vitest';
import { loadGraded } from '../helpers/graded.ts';
import { Matrix, SVD } from 'ml-matrix';
import { createChain } from '../../src/solver/chain.ts';
import { presets } from '../../src/solver/presets.ts';
import { rotationTolerance } from '../../src/solver/svd/index.ts';
import {
  DEFAULT_LAMBDAS,
  TaskWorkspace,
  atlasGrid,
  filterFactorCurve,
  isPlanarTwoLink,
  parseLambdas,
  relativeErrorToDecimal,
  sigmaThetaCurve,
  stepAlphas,
  stepErrorCurve,
  svdAccuracyRows,
  sweepData,
  taskJacobianAt,
  wrapAngle,
} from '../../src/model/plotData.ts';
import { GRADED_CASE } from '../../src/plots/gradedCase.ts';
import {
  formatAngleTick,
  formatDecade,
  formatSci,
  formatTick,
  linearScale,
  linearTicks,
  logDomain,
  logScale,
  logTicks,
} from '../../src/plots/scales.ts';

// The lecture's arm (presets.planar2): l1 = 1, l2 = 0.7.
const L1 = 1,
  L2 = 0.7;
const planar2 = createChain(presets.planar2().spec);

/**
 * The analytic singular values of the planar two-link Jacobian (golden values):
 *   σ1² + σ2² = ‖J‖_F² = ‖E − P1‖² + ‖E − P2‖² = l1² + 2 l2² + 2 l1 l2 cos θ2,
 *   σ1 σ2 = |det J| = l1 l2 |sin θ2|,
 * so σ_max = √((F + √(F² − 4D²))/2) and σ_min = l1 l2 |sin θ2| / σ_max; neither depends on θ1.
 */
function analyticSigma(theta2: number): [number, number] {
  const F = L1 * L1 + 2 * L2 * L2 + 2 * L1 * L2 * Math.cos(theta2);
  const D = L1 * L2 * Math.abs(Math.sin(theta2));
  const smax = Math.sqrt((F + Math.sqrt(Math.max(0, F * F - 4 * D * D))) / 2);
  return [smax, D / smax];
}

describe('the task Jacobian the plots use', () => {
  it('planar2 is a planar two-link arm; its 2×2 J has the analytic σ', () => {
    expect(isPlanarTwoLink(planar2)).toBe(true);
    expect(isPlanarTwoLink(createChain(presets.planar3().spec))).toBe(false);
    const ws = new TaskWorkspace(planar2);
    for (const [t1, t2] of [
      [0.5, 1],
      [-2, 2.5],
      [3, -0.3],
    ]) {
      const f = taskJacobianAt(ws, [t1, t2]);
      const [s1, s2] = analyticSigma(t2);
      expect(f.m).toBe(2);
      expect(f.S[0]).toBeCloseTo(s1, 13);
      expect(f.S[1]).toBeCloseTo(s2, 13);
      // the lecture's J for the two-link arm: ∂x/∂θ1 = −l1 sin θ1 − l2 sin(θ1+θ2), …
      expect(ws.J[0]).toBeCloseTo(-L1 * Math.sin(t1) - L2 * Math.sin(t1 + t2), 14);
      expect(ws.J[3]).toBeCloseTo(L2 * Math.cos(t1 + t2), 14);
    }
  });

  it('wrapAngle maps into [−π, π) and never returns NaN', () => {
    expect(wrapAngle(Math.PI)).toBeCloseTo(-Math.PI, 15);
    expect(wrapAngle((3 * Math.PI) / 2)).toBeCloseTo(-Math.PI / 2, 14);
    expect(wrapAngle(0.3)).toBe(0.3);
    expect(wrapAngle(NaN)).toBe(0);
  });
});

describe('atlas: log₁₀ κ over the θ1–θ2 plane', () => {
  const g = atlasGrid(planar2, 40);
  it('matches the analytic κ = σ_max/σ_min at every cell centre, and does not depend on θ1', () => {
    expect(g.logKappa.length).toBe(40 * 40);
    expect(g.theta[0]).toBeCloseTo(-Math.PI + Math.PI / 40, 15);
    for (let j = 0; j < 40; j++) {
      const [s1, s2] = analyticSigma(g.theta[j]);
      const want = Math.log10(s1 / s2);
      for (let i = 0; i < 40; i++)
        expect(Math.abs(g.logKappa[j * 40 + i] - want)).toBeLessThan(1e-11);
    }
  });
  it('κ ≥ 1 everywhere; on the 160×160 grid its minimum is within 2% of the analytic minimum over θ2 (κ has a corner near its minimum)', () => {
    const fine = atlasGrid(planar2, 160);
    expect(fine.min).toBeGreaterThanOrEqual(0);
    let best = Infinity;
    for (let t = -Math.PI; t < Math.PI; t += 1e-4) {
      const [a, b] = analyticSigma(t);
      best = Math.min(best, a / b);
    }
    // l1 = 1, l2 = 0.7 is never isotropic (σ1 = σ2 needs sin θ2 − cos θ2 = 1.98/1.4 > √2): κ_min ≈ 1.014
    expect(best).toBeGreaterThan(1);
    expect(10 ** fine.min).toBeGreaterThanOrEqual(best * (1 - 1e-9));
    expect(10 ** fine.min).toBeLessThan(best * 1.02);
    expect(fine.infinite).toBe(0); // no cell centre lies on θ2 = 0 or ±π when the size is even
  });
  it('with an odd size (the plot uses 161) the middle row is θ2 = 0: the straight arm, κ = ∞ or ≥ 10¹⁵, never NaN', () => {
    const odd = atlasGrid(planar2, 161);
    expect(odd.theta[80]).toBe(0);
    for (let i = 0; i < 161; i++) expect(odd.logKappa[80 * 161 + i]).toBeGreaterThan(15);
    for (const v of odd.logKappa) expect(Number.isNaN(v)).toBe(false);
  });
  it('rejects a chain without two joints', () => {
    expect(() => atlasGrid(createChain(presets.planar3().spec), 10)).toThrow(/2 joints/);
  });
});

describe('sigma-theta: σ1, σ2 and κ against θ2', () => {
  const c = sigmaThetaCurve(planar2, 0.5, 401);
  it('runs from −π to π exactly and matches the analytic σ', () => {
    expect(c.theta2[0]).toBe(-Math.PI);
    expect(c.theta2[400]).toBe(Math.PI);
    for (let i = 0; i < 401; i += 7) {
      const [s1, s2] = analyticSigma(c.theta2[i]);
      expect(c.sigma1[i]).toBeCloseTo(s1, 13);
      expect(Math.abs(c.sigma2[i] - s2)).toBeLessThan(1e-13);
    }
  });
  it('σ_min → 0 and κ → ∞ at the straight arm (θ2 = 0) and the folded arm (θ2 = ±π); no NaN', () => {
    expect(c.theta2[200]).toBeCloseTo(0, 15);
    expect(c.sigma2[200]).toBeLessThan(1e-15);
    expect(c.kappa[200]).toBeGreaterThan(1e15);
    expect(c.kappa[0]).toBeGreaterThan(1e14);
    for (const arr of [c.sigma1, c.sigma2, c.kappa])
      for (const v of arr) expect(Number.isNaN(v)).toBe(false);
    // σ_max at θ2 = 0 is l1 + l2 along the arm (golden: ‖E − P1‖² + ‖E − P2‖² = 1.7² + 0.7²)
    expect(c.sigma1[200]).toBeCloseTo(Math.hypot(L1 + L2, L2), 14);
  });
});

describe('filter factors', () => {
  it('pinv 1/σ, DLS σ/(σ²+λ²) with its peak 1/(2λ) at σ = λ; λ = 0 gives the pseudoinverse', () => {
    const s = [1e-3, 0.05, 0.1, 1, 10];
    const f = filterFactorCurve(0.05, s);
    s.forEach((x, i) => {
      expect(f.pinv[i]).toBeCloseTo(1 / x, 10);
      expect(f.dls[i]).toBeCloseTo(x / (x * x + 0.0025), 10);
    });
    expect(f.dls[1]).toBeCloseTo(1 / (2 * 0.05), 12);
    const z = filterFactorCurve(0, s);
    expect(Array.from(z.dls)).toEqual(Array.from(z.pinv));
    expect(filterFactorCurve(0.1, [0]).pinv[0]).toBe(0); // σ = 0: no gain, not ∞
  });
});

describe('step-error: one step of size α(G − E)', () => {
  const theta = [0.5, 1],
    goal = [1.2, 0.6, 0];
  it('pinv at a regular pose: the tracking error is roundoff, the linearization error grows as α²', () => {
    const c = stepErrorCurve(
      planar2,
      theta,
      goal,
      { method: 'pinv', lambda: 0, safeguards: [] },
      [0.05, 0.1, 0.2, 1],
    )!;
    for (const t of c.tracking) expect(t).toBeLessThan(1e-14);
    // second order: halving α quarters the error (to within the third-order term)
    expect(c.linearization[1] / c.linearization[0]).toBeGreaterThan(3.6);
    expect(c.linearization[1] / c.linearization[0]).toBeLessThan(4.4);
    // at α = 1, E + dX = G, so the linearization error is the distance left to G
    expect(c.linearization[3]).toBeCloseTo(c.remaining[3], 15);
  });
  it('DLS with a fixed λ: dΘ is linear in dX, so ‖J dΘ − dX‖ = α·‖J dΘ₁ − dX₁‖', () => {
    const c = stepErrorCurve(
      planar2,
      theta,
      goal,
      { method: 'dls', lambda: 0.2, safeguards: [] },
      stepAlphas(10),
    )!;
    const t1 = c.tracking[9];
    expect(t1).toBeGreaterThan(1e-3);
    for (let i = 0; i < 10; i++)
      expect(Math.abs(c.tracking[i] - c.alpha[i] * t1)).toBeLessThan(1e-14);
    expect(c.alpha[9]).toBe(1);
    // the distance is ‖G − E‖ in the plane (E from forward kinematics at Θ)
    const E = [L1 * Math.cos(0.5) + L2 * Math.cos(1.5), L1 * Math.sin(0.5) + L2 * Math.sin(1.5)];
    expect(c.distance).toBeCloseTo(Math.hypot(1.2 - E[0], 0.6 - E[1]), 14);
  });
  it('G = E: null (there is no step)', () => {
    const E = [L1 * Math.cos(0.5) + L2 * Math.cos(1.5), L1 * Math.sin(0.5) + L2 * Math.sin(1.5), 0];
    expect(
      stepErrorCurve(planar2, theta, E, { method: 'dls', lambda: 0.1, safeguards: [] }),
    ).toBeNull();
  });
});

describe('sweeps: the Jacobi SVD of J sweep by sweep', () => {
  it('planar2 at (0.5, 1): converges, the last sweep is below √ℓ·ε, σ as analytic', () => {
    const ws = new TaskWorkspace(planar2);
    taskJacobianAt(ws, [0.5, 1]);
    const d = sweepData(ws.J, 2, 2);
    expect(d.converged).toBe(true);
    expect(d.sweeps).toBeGreaterThanOrEqual(2);
    expect(d.offness.length).toBe(d.sweeps);
    expect(d.tolerance).toBe(rotationTolerance(2));
    expect(d.offness[0]).toBeGreaterThan(d.tolerance);
    expect(d.offness[d.sweeps - 1]).toBeLessThanOrEqual(d.tolerance);
    const [s1, s2] = analyticSigma(1);
    expect(d.sigma[0]).toBeCloseTo(s1, 14);
    expect(d.sigma[1]).toBeCloseTo(s2, 14);
  });
  it("a wide J is preconditioned and the tolerance uses the rotated rows' length k", () => {
    const snake = createChain(presets.snake(10).spec);
    const ws = new TaskWorkspace(snake);
    taskJacobianAt(ws, presets.snake(10).home);
    const d = sweepData(ws.J, 3, 10);
    expect(d.preconditioned).toBe(true);
    expect(d.tolerance).toBe(rotationTolerance(3));
  });
});

describe('goal paths', () => {
  it('parseLambdas: sorted, no repeats, only finite λ ≥ 0; the default range otherwise', () => {
    expect(parseLambdas('0.1,0,1/100,0.1')).toEqual([0, 0.01, 0.1]);
    expect(parseLambdas(undefined)).toEqual([...DEFAULT_LAMBDAS]);
    expect(parseLambdas('-1,abc')).toEqual([...DEFAULT_LAMBDAS]);
  });
});

describe('svd-accuracy: the graded matrix', () => {
  it('GRADED_CASE is case 22 of the graded set (tests/data, a copy of ../shared/data), bit for bit', () => {
    const c = loadGraded()[GRADED_CASE.index];
    expect(c.seed).toBe(GRADED_CASE.seed);
    expect(c.A).toEqual(GRADED_CASE.A);
    expect(c.singularValues30).toEqual(GRADED_CASE.singularValues30);
  });
  it('relativeErrorToDecimal is exact: 0.1 as a double is 0.1000000000000000055511151231257827…', () => {
    // golden: the binary expansion of the double nearest 0.1 is 0.1000000000000000055511151231257827021181583404541015625
    expect(relativeErrorToDecimal(0.1, '0.1')).toBeCloseTo(5.551115123125783e-17, 30);
    expect(
      relativeErrorToDecimal(0.1, '0.1000000000000000055511151231257827021181583404541015625'),
    ).toBe(0);
    expect(relativeErrorToDecimal(1, '1.5')).toBeCloseTo(1 / 3, 15);
    expect(relativeErrorToDecimal(2e-21, '1e-21')).toBeCloseTo(1, 12);
    expect(relativeErrorToDecimal(-1, '1')).toBe(2);
    expect(relativeErrorToDecimal(5e-324, '5e-324')).toBeGreaterThan(0); // 4.94…e-324 ≠ 5e-324
  });
  it('our Jacobi SVD is a few ε relative on every σ; ml-matrix loses digits on the small ones (../shared/data/README.md)', () => {
    const ml = new SVD(new Matrix(GRADED_CASE.A.map((r) => [...r])), { autoTranspose: true })
      .diagonal;
    const rows = svdAccuracyRows(GRADED_CASE.A, GRADED_CASE.singularValues30, ml);
    expect(rows.length).toBe(4);
    for (const r of rows) expect(r.oursError).toBeLessThan(1e-15);
    expect(rows[3].otherError!).toBeGreaterThan(1e-6);
    expect(svdAccuracyRows(GRADED_CASE.A, GRADED_CASE.singularValues30, null)[0].other).toBeNull();
  });
});

describe('scales and number formats', () => {
  it('log scale: decades evenly spaced; 0, NaN and −∞ clamp to the low end, never NaN', () => {
    const s = logScale(1e-3, 1e3, 0, 600);
    expect(s(1)).toBeCloseTo(300, 12);
    expect(s(0)).toBe(0);
    expect(s(NaN)).toBe(0);
    expect(s(Infinity)).toBe(600);
    expect(s.invert(300)).toBeCloseTo(1, 12);
    expect(() => logScale(0, 1, 0, 1)).toThrow(RangeError);
    const l = linearScale(0, 1, 100, 0);
    expect(l(0.25)).toBe(75);
    expect(l(Infinity)).toBe(0);
  });
  it('ticks: round linear steps, decades thinned', () => {
    expect(linearTicks(0, 1, 5)).toEqual([0, 0.2, 0.4, 0.6000000000000001, 0.8, 1]);
    expect(logTicks(1e-3, 1e3)).toEqual([1e-3, 1e-2, 1e-1, 1, 10, 100, 1000]);
    expect(logTicks(1e-16, 1e4).length).toBeLessThanOrEqual(7);
    expect(logDomain([0, 0.02, 3, Infinity], [1, 10])).toEqual([0.01, 10]);
    expect(logDomain([0, -1], [1, 10])).toEqual([1, 10]);
  });
  it('formats: scientific notation, decades, π multiples; no NaN text', () => {
    expect(formatSci(0.00236376)).toBe('2.4 × 10⁻³');
    expect(formatSci(0)).toBe('0');
    expect(formatSci(NaN)).toBe('—');
    expect(formatSci(Infinity)).toBe('∞');
    expect(formatDecade(1e-3)).toBe('10⁻³');
    expect(formatDecade(1)).toBe('1');
    expect(formatTick(0.30000000000000004)).toBe('0.3');
    expect(formatTick(-0)).toBe('0');
    expect(formatAngleTick(-Math.PI / 2)).toBe('−π/2');
  });
});

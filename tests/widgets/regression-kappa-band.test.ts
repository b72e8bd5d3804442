/**
 * Regression (issue 20): κ had three sets of thresholds. The panel's band said "warn" up to
 * κ = 10⁴ while the solver's status said near-singular above 10³ (nearSingularKappa), so between
 * the two the panel contradicted itself. The band now takes the solver's thresholds: red exactly
 * when record.nearSingular.
 */
import { describe, expect, it } from 'vitest';
import { KAPPA_SINGULAR, KAPPA_WARN, kappaBand } from '../../src/widgets/diagnostics.ts';
import {
  DEFAULT_NEAR_SINGULAR_KAPPA,
  ILL_CONDITIONED_KAPPA,
  IKSolver,
  createChain,
  mulberry32,
  presets,
  randomPose,
} from '../../src/solver/index.ts';

describe('regression: the κ band and the near-singular status agree (issue 20)', () => {
  it('the thresholds are the solver’s', () => {
    expect(KAPPA_SINGULAR).toBe(DEFAULT_NEAR_SINGULAR_KAPPA);
    expect(KAPPA_WARN).toBe(ILL_CONDITIONED_KAPPA);
    expect(kappaBand(99)).toBe('ok');
    expect(kappaBand(100)).toBe('warn');
    expect(kappaBand(1000)).toBe('warn');
    expect(kappaBand(1000.0001)).toBe('singular');
    expect(kappaBand(5000)).toBe('singular');
    expect(kappaBand(Infinity)).toBe('singular');
    expect(kappaBand(NaN)).toBe('singular');
  });

  it('planar2 over 400 poses, mulberry32(20), near the stretched singularity too: red exactly when record.nearSingular', () => {
    const p = presets.planar2();
    const chain = createChain(p.spec);
    const rand = mulberry32(20);
    let red = 0;
    for (let i = 0; i < 400; i++) {
      const th = randomPose(new Float64Array(chain.n), rand, chain.lower, chain.upper);
      // half of them near θ₂ = 0 (κ from about 10² to 10⁶)
      if (i % 2) th[1] = 10 ** (-1 - 5 * rand());
      const s = new IKSolver(chain, th).setGoal({ position: [0.5, 0.5, 0] });
      const rec = s.step();
      expect(kappaBand(rec.kappa) === 'singular', `κ = ${rec.kappa}`).toBe(rec.nearSingular);
      if (rec.nearSingular) red++;
    }
    console.log(`kappa band: ${red} of 400 poses near-singular`);
    expect(red).toBeGreaterThan(50);
  });
});

/**
 * The one σ-bar scale (src/widgets/sigmaBars.ts), shared by the playground's panel and the
 * character page (issue 20: they were a log and a linear one): the length of a bar is
 * (log₁₀ σ + 6)/7, clamped to [0, 1], 0 for σ = 0; golden values from that formula.
 */
import { describe, expect, it } from 'vitest';
import { SIGMA_LOG_MAX, SIGMA_LOG_MIN, sigmaBarFraction } from '../../src/widgets/sigmaBars.ts';

describe('sigmaBarFraction', () => {
  it('maps 10⁻⁶ … 10 to 0 … 1 on a log scale, and clamps outside', () => {
    expect(SIGMA_LOG_MIN).toBe(-6);
    expect(SIGMA_LOG_MAX).toBe(1);
    expect(sigmaBarFraction(1e-6)).toBe(0);
    expect(sigmaBarFraction(10)).toBe(1);
    expect(sigmaBarFraction(1)).toBeCloseTo(6 / 7, 15);
    expect(sigmaBarFraction(1e-3)).toBeCloseTo(3 / 7, 15);
    expect(sigmaBarFraction(1e-9)).toBe(0);
    expect(sigmaBarFraction(1e3)).toBe(1);
    expect(sigmaBarFraction(0)).toBe(0);
    expect(sigmaBarFraction(NaN)).toBe(0);
  });
});

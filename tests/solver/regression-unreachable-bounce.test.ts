/**
 * Regression: for a goal out of reach, DLS with variable damping bounced the two-link arm
 * across its straight (singular) pose forever (θ₂ ≈ +0.45, −0.05, +0.45, …) and ended
 * `stalled` instead of `unreachable`. Monotone step acceptance fixed it: the error never rises.
 */
import { describe, expect, it } from 'vitest';
import { createChain, presets, solveIK } from '../../src/solver/index.ts';

describe('regression: an out-of-reach goal no longer bounces across the singularity', () => {
  it('planar2, goal (2.1, 1.4): the error falls monotonically and the solve ends unreachable', () => {
    const chain = createChain(presets.planar2().spec);
    const res = solveIK(
      chain,
      presets.planar2().home,
      { position: [2.1, 1.4, 0] },
      { trace: true },
    );
    expect(res.status).toBe('unreachable');
    const errors = res.trace!.map((r) => r.positionError);
    for (let i = 1; i < errors.length; i++) expect(errors[i]).toBeLessThanOrEqual(errors[i - 1]);
  });
});

/**
 * Regression: with only the task-space step clamp (maxStep), the pseudoinverse's large joint
 * steps drove arm7 into all of its joint limits at once, and 48 of 300 reachable goals ended
 * `stalled` with every joint at a limit. The joint-space trust region (maxJointStep) fixed it.
 * Goals: forward kinematics of random poses, mulberry32 seed 12345 (the benchmark's goals).
 */
import { describe, expect, it } from 'vitest';
import { createChain, forwardKinematics, presets, solveIK } from '../../src/solver/index.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';

describe('regression: arm7 goals that used to jam against the joint limits (seed 12345)', () => {
  it('the formerly stalled goals 0, 4, 5, 6, 16, 20, 24, 25 converge', () => {
    const chain = createChain(presets.arm7().spec);
    const rand = mulberry32(12345);
    const goals = Array.from(
      { length: 26 },
      () => forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position,
    );
    for (const i of [0, 4, 5, 6, 16, 20, 24, 25]) {
      const res = solveIK(chain, presets.arm7().home, { position: goals[i] }, { restarts: 0 });
      expect(res.status, `goal ${i}`).toBe('converged');
      expect(res.positionError).toBeLessThan(1e-7);
    }
  });
});

/**
 * Regression (review of issue 12): in the task-priority solve a joint that a step would carry
 * past its limit was held where it was, short of the limit, step after step: the humanoid's
 * elbow stopped 1.5·10⁻⁵ rad before straight while its hand reached for a goal out of reach. It
 * now steps to the limit and is held there (its motion taken out of every level's residual).
 */
import { describe, expect, it } from 'vitest';
import { createChain, forwardKinematics, TREE_PRESETS } from '../../src/solver/index.ts';
import { IKSolver, pinGoal } from '../../src/solver/ik/index.ts';

describe('regression: the task-priority solve takes a joint to its limit', () => {
  it('humanoid: feet pinned at priority 1, the left hand at priority 2 reaching 3 m: the elbow ends straight, at its limit 0 exactly; the feet within 1e-6', () => {
    const p = TREE_PRESETS.humanoid(),
      chain = createChain(p.spec);
    const pins = ['left foot', 'right foot'].map((f) => pinGoal(chain, p.home, f));
    const hand = forwardKinematics(chain, p.home).effectors.find(
      (e) => e.name === 'left hand',
    )!.position;
    // step by step, as a page steps (restarts 0: a restart pose is a jump on purpose)
    const s = new IKSolver(chain, p.home, { restarts: 0 }).setGoals([
      ...pins.map((g) => ({ ...g, priority: 1 })),
      { effector: 'left hand', position: [hand[0] + 3, hand[1] + 0.5, hand[2]], priority: 2 },
    ]);
    let r = s.step();
    while (r.status === 'running') r = s.step();
    const elbow = chain.jointNames.indexOf('left elbow');
    expect(chain.upper[elbow]).toBe(0);
    expect(s.theta[elbow]).toBe(0);
    expect(r.positionErrors[0]).toBeLessThan(1e-6);
    expect(r.positionErrors[1]).toBeLessThan(1e-6);
    expect(r.orientationErrors[0]).toBeLessThan(1e-6);
  }, 60_000);
});

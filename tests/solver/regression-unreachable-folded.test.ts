/**
 * Regression: the two-link arm folded back on itself (θ = (0, π)) with the goal G = (1, 0) along
 * the arm ended 'unreachable' after 3 iterations with the pseudoinverse, and the panel said "the
 * arm is fully extended toward G". The goal is 1 from the base, inside the ring 0.3 ≤ r ≤ 1.7
 * (the lecture's l₁ = 1, l₂ = 0.7): reachable. The arm is at a singularity with G − E along it,
 * so J⁺ has no component toward G (J's range is across the arm): the honest status is
 * 'stalled', caused by the singularity.
 */
import { describe, expect, it } from 'vitest';
import {
  IKSolver,
  LECTURE_ITERATION,
  createChain,
  outOfReach,
  presets,
  solveIK,
  twoLinkIK,
} from '../../src/solver/index.ts';

describe('regression: the folded two-link arm is stalled at a singularity, not unreachable', () => {
  const chain = createChain(presets.planar2().spec);
  const goal = { position: [1, 0, 0] };

  it('the goal is reachable: the analytic two-link IK has a solution for it', () => {
    expect(twoLinkIK(1, 0.7, 1, 0)).not.toBeNull();
  });

  it('pinv, the lecture’s iteration: stalled (singularity) after the stall window, never unreachable', () => {
    const solver = new IKSolver(chain, [0, Math.PI], {
      ...LECTURE_ITERATION,
      method: 'pinv',
      maxIterations: 1000,
    });
    solver.setGoal(goal);
    const statuses = new Set<string>();
    let rec;
    do {
      rec = solver.step();
      statuses.add(rec.status);
    } while (rec.status === 'running');
    expect(statuses.has('unreachable')).toBe(false);
    expect(rec.status).toBe('stalled');
    expect(rec.stallCause).toBe('singularity');
    expect(outOfReach(chain, goal.position, solver.options.tolerance)).toBe('no');
    expect(rec.kappa).toBeGreaterThan(1e12); // σ_min at roundoff level: sin(π) in doubles is 1.2e-16
  });

  it('with the safeguards (restarts), the solve reaches the goal', () => {
    const res = solveIK(chain, [0, Math.PI], goal, { method: 'pinv' });
    expect(res.status).toBe('converged');
    expect(res.positionError).toBeLessThan(1e-7);
  });
});

/**
 * Regression (issue 9, item 6): a chain of prismatic joints only, with no tool and no offsets (an
 * x-y-z gantry without limits), has no fixed length, and its scale fell to the floor of 10⁻⁹:
 * maxStep = 10⁻⁹, tolerance 10⁻¹⁶, and the goal (1, 2, 3) ended 'stalled' after 225 iterations at
 * ‖G − E‖ = 3.046 (defaults) or 25 iterations at 3.742 (the lecture's iteration) — measured on
 * the parent commit (455d59d) by a probe of the same solves. Now such a chain has scale 1 (its
 * Jacobian's columns are its unit axes: σ = 1), and the same goal converges: in 4 iterations with
 * the defaults (E lands on G exactly), in 6 with the lecture's DLS.
 */
import { describe, expect, it } from 'vitest';
import {
  LECTURE_ITERATION,
  createChain,
  defaultTolerance,
  resolveOptions,
  solveIK,
} from '../../src/solver/index.ts';
import { UNIT_SCALE } from '../../src/solver/chain.ts';

const gantry = createChain({
  joints: [
    { type: 'prismatic', axis: [1, 0, 0] },
    { type: 'prismatic', axis: [0, 1, 0] },
    { type: 'prismatic', axis: [0, 0, 1] },
  ],
});

describe('regression: a prismatic-only chain with no tool has a usable scale (issue 9, item 6)', () => {
  it('scale 1, not 10⁻⁹: maxStep 1, tolerance 10⁻⁷', () => {
    expect(gantry.linkLength).toBe(0);
    expect(gantry.scale).toBe(UNIT_SCALE);
    expect(UNIT_SCALE).toBe(1);
    expect(resolveOptions(gantry).maxStep).toBe(1);
    expect(defaultTolerance(gantry)).toBe(1e-7);
  });

  it('the goal (1, 2, 3) converges: defaults in 4 iterations, exactly; the lecture’s DLS in 6', () => {
    const robust = solveIK(gantry, [0, 0, 0], { position: [1, 2, 3] });
    expect(robust.status).toBe('converged');
    expect(robust.iterations).toBe(4);
    expect(robust.positionError).toBe(0);
    const lecture = solveIK(gantry, [0, 0, 0], { position: [1, 2, 3] }, LECTURE_ITERATION);
    expect(lecture.status).toBe('converged');
    expect(lecture.iterations).toBe(6);
    expect(lecture.positionError).toBeLessThan(1e-7);
  });

  it('the pseudoinverse with no clamp lands on a goal 10⁶ away in one step (J is constant and orthonormal)', () => {
    const res = solveIK(
      gantry,
      [0, 0, 0],
      { position: [1e6, -2e6, 3e6] },
      { ...LECTURE_ITERATION, method: 'pinv', maxStep: Infinity },
    );
    expect(res.status).toBe('converged');
    expect(res.iterations).toBe(1);
    expect(res.positionError).toBe(0);
  });
});

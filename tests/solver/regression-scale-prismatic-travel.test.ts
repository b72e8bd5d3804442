/**
 * Regression (issue 9, item 6): a prismatic joint's travel set the chain's scale. A planar arm
 * (a turntable, a slide along its link with limits ±L, a wrist; links 1 + 0.5 + 0.5) got
 * s = L + 2, so λ = 0.05·s: at L = 10⁶, λ = 5·10⁴ against σ ≈ 1 of the slide's column, and a goal
 * 0.5 from E ended 'max-iterations' at ‖G − E‖ = 0.4327 (defaults, 100 iterations) or 'stalled' at
 * 0.5000 (the lecture's DLS, 25 iterations) — measured on the parent commit (455d59d) with
 * a probe of the same solves. Now the scale is the geometry's, s = 2, whatever the travel, and both
 * converge in 4 iterations.
 *
 * And far along the travel, where every clamped step shortens ‖G − E‖ by about maxStep, the
 * relative progress test called the steady approach a stall: on the parent commit a goal
 * (0.6, 0.8, 0)·10⁶ ended 'stalled' in 8 of 8 runs (4 methods × the defaults and the lecture's
 * iteration) with unlimited travel, cause 'local-minimum' (25 iterations for the lecture's), and
 * in 6 of 8 with travel ±9.9·10⁶ (causes 'singularity' and 'local-minimum';
 * the same probe). Now it ends 'max-iterations' (it was still approaching), or
 * converges given the iterations.
 */
import { describe, expect, it } from 'vitest';
import {
  IK_METHODS,
  LECTURE_ITERATION,
  createChain,
  defaultLambda,
  defaultTolerance,
  forwardKinematics,
  resolveOptions,
  solveIK,
  type ChainSpec,
} from '../../src/solver/index.ts';

const z: [number, number, number] = [0, 0, 1];
function slideArm(L: number | null): ChainSpec {
  return {
    joints: [
      { axis: z },
      {
        type: 'prismatic',
        axis: [1, 0, 0],
        origin: { xyz: [1, 0, 0] },
        ...(L === null ? {} : { limits: [-L, L] as [number, number] }),
      },
      { axis: z, origin: { xyz: [0.5, 0, 0] } },
    ],
    tool: { xyz: [0.5, 0, 0] },
  };
}
const HOME = [0.3, 0, 0.2];

describe('regression: prismatic travel does not set the scale (issue 9, item 6)', () => {
  for (const L of [1, 1e3, 1e6, 9.9e6]) {
    it(`travel ±${L}: s = 2 (the links), λ = 0.1, tolerance 10⁻⁷; a goal 0.5 from E converges in 4 iterations, DLS and pinv`, () => {
      const chain = createChain(slideArm(L));
      expect(chain.scale).toBe(2);
      expect(chain.reach).toBe(2 + L);
      expect(defaultLambda(chain)).toBe(0.1);
      expect(defaultTolerance(chain)).toBe(1e-7);
      expect(resolveOptions(chain).maxStep).toBe(2);
      const E = forwardKinematics(chain, HOME).position;
      const goal = { position: [E[0] + 0.3, E[1] + 0.4, E[2]] };
      for (const options of [
        {},
        { ...LECTURE_ITERATION, method: 'dls' as const },
        { ...LECTURE_ITERATION, method: 'pinv' as const },
      ]) {
        const res = solveIK(chain, HOME, goal, options);
        expect(res.status).toBe('converged');
        expect(res.iterations).toBe(4);
        expect(res.positionError).toBeLessThan(1e-7);
      }
    });
  }

  it('a goal 10⁶ along the travel is approached, not called stalled: every method, both option sets, limited and unlimited travel', () => {
    for (const L of [9.9e6, null]) {
      const chain = createChain(slideArm(L));
      const goal = { position: [0.6e6, 0.8e6, 0] };
      const E = forwardKinematics(chain, HOME).position;
      const start = Math.hypot(goal.position[0] - E[0], goal.position[1] - E[1]);
      for (const method of IK_METHODS) {
        for (const options of [{ method }, { ...LECTURE_ITERATION, method }]) {
          const res = solveIK(chain, HOME, goal, options);
          // before: 'stalled', cause 'local-minimum', after 25 iterations
          expect(res.status, `${method}, travel ${L}`).toBe('max-iterations');
          // 100 iterations of clamped steps (maxStep = 2) shortened ‖G − E‖ by 10 steps or more
          expect(res.positionError, `${method}, travel ${L}`).toBeLessThan(start - 20);
        }
      }
    }
  });

  it('given the iterations, the lecture’s pinv reaches a goal 10⁶ along the travel, in steps of maxStep = s', () => {
    const chain = createChain(slideArm(9.9e6));
    const res = solveIK(
      chain,
      HOME,
      { position: [0.6e6, 0.8e6, 0] },
      { ...LECTURE_ITERATION, method: 'pinv', maxIterations: 600_000 },
    );
    expect(res.status).toBe('converged');
    // 10⁶ / maxStep = 5·10⁵ clamped steps, and a few to finish
    expect(res.iterations).toBeGreaterThan(499_000);
    expect(res.iterations).toBeLessThan(501_000);
  });
});

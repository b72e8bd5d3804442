/**
 * IKSolver with method 'ccd': each step is one CCD sweep (ccd.ts) toward E + dX. Its step is
 * the sweep's, its λ is 0, the trust region shortens it as a whole, and it converges on
 * reachable goals (FK of random poses) as ccdSolve does.
 */
import { describe, expect, it } from 'vitest';
import {
  IKSolver,
  LECTURE_ITERATION,
  createChain,
  forwardKinematics,
  presets,
} from '../../src/solver/index.ts';
import { ccdSweep } from '../../src/solver/ik/ccd.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';

const SEED = 4242;

describe(`IKSolver method ccd (seed ${SEED})`, () => {
  for (const name of ['planar3', 'arm7', 'lamp'] as const) {
    it(`${name}: a step is one sweep toward G when ‖G − E‖ ≤ maxStep, and the solve converges on reachable goals`, () => {
      const chain = createChain(presets[name]().spec),
        rand = mulberry32(SEED);
      let converged = 0;
      const N = 40;
      for (let t = 0; t < N; t++) {
        const start = randomTheta(rand, chain.lower, chain.upper);
        const goal = forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position;
        const solver = new IKSolver(chain, start, {
          ...LECTURE_ITERATION,
          method: 'ccd',
          maxStep: Infinity,
          maxJointStep: Infinity,
          maxIterations: 2000,
        });
        solver.setGoal({ position: goal });
        const rec = solver.step();
        const sweep = ccdSweep(chain, start, goal, new Float64Array(chain.n));
        for (let j = 0; j < chain.n; j++)
          expect(rec.dTheta[j]).toBeCloseTo(sweep[j] - start[j], 12);
        expect(rec.lambda).toBe(0);
        const r = solver.solve();
        if (r.status === 'converged') converged++;
      }
      console.log(
        `${name}: CCD in IKSolver converged on ${converged}/${N} reachable goals (≤ 2000 sweeps)`,
      );
      // the figures ccd.test.ts measured for ccdSolve: planar3 and arm7 all, the lamp ~70 %
      expect(converged / N).toBeGreaterThanOrEqual(name === 'lamp' ? 0.6 : 0.95);
    });
  }

  it('the trust region shortens a sweep as a whole, and maxStep aims the sweep at E + dX', () => {
    const chain = createChain(presets.planar2().spec);
    const solver = new IKSolver(chain, [0.5, 1], {
      ...LECTURE_ITERATION,
      method: 'ccd',
      maxJointStep: 0.05,
    });
    solver.setGoal({ position: [-1.2, 0.6, 0] });
    const rec = solver.step();
    expect(Math.hypot(...rec.dTheta)).toBeCloseTo(0.05, 12);
    // maxStep 0.1: the sweep's target is E + 0.1·(G − E)/‖G − E‖
    const s2 = new IKSolver(chain, [0.5, 1], { ...LECTURE_ITERATION, method: 'ccd', maxStep: 0.1 });
    s2.setGoal({ position: [-1.2, 0.6, 0] });
    const r2 = s2.step();
    const E = forwardKinematics(chain, [0.5, 1]).position,
      G = [-1.2, 0.6, 0],
      d = Math.hypot(G[0] - E[0], G[1] - E[1]);
    const target = [E[0] + (0.1 * (G[0] - E[0])) / d, E[1] + (0.1 * (G[1] - E[1])) / d, 0];
    const sweep = ccdSweep(chain, [0.5, 1], target, new Float64Array(2));
    expect(r2.dTheta[0]).toBeCloseTo(sweep[0] - 0.5, 12);
    expect(r2.dTheta[1]).toBeCloseTo(sweep[1] - 1, 12);
  });
});

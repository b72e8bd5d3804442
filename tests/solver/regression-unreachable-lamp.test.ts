/**
 * Regression: the lamp from its home pose toward G = (−0.4947, −0.0623, 0.6753) ended
 * 'unreachable' after 8 iterations, though G is 0.80 from the first joint and the lamp reaches
 * 1.14; from θ = 0 the same goal converges. Now 'unreachable' needs a proof (‖G − P₁‖ beyond
 * the reach), and this goal gets none.
 */
import { describe, expect, it } from 'vitest';
import {
  LECTURE_ITERATION,
  createChain,
  distanceFromAnchor,
  presets,
  reachBounds,
  solveIK,
} from '../../src/solver/index.ts';

describe('regression: a reachable lamp goal is never called unreachable', () => {
  const chain = createChain(presets.lamp().spec);
  const goal = { position: [-0.4947, -0.0623, 0.6753] };

  it('the goal is 0.80 from P₁, inside the reach of 1.14', () => {
    expect(distanceFromAnchor(chain, goal.position)).toBeCloseTo(0.8, 2);
    expect(reachBounds(chain).outer).toBeCloseTo(1.14, 10);
  });

  for (const [name, options] of [
    ['the defaults', {}],
    ['the lecture’s DLS', { ...LECTURE_ITERATION }],
    ['the lecture’s pinv', { ...LECTURE_ITERATION, method: 'pinv' as const }],
  ] as const) {
    it(`${name}: from the home pose it converges, and from θ = 0 too`, () => {
      for (const start of [presets.lamp().home, [0, 0, 0, 0]]) {
        const res = solveIK(chain, start, goal, { ...options, maxIterations: 1000 });
        expect(res.status).toBe('converged');
      }
    });
  }
});

/**
 * Regression: 'unreachable' was not said of goals that are out of reach. The pseudoinverse never
 * said it (1,500 of 1,500 out-of-reach solves ended 'stalled' or 'max-iterations'), and on arm7
 * DLS ended 'stalled' beside the closest point of goals 1.9–2.7 from the base (reach 1.45).
 * Now every method says it once the arm stops approaching a goal that is provably out of reach
 * (‖G − P₁‖ beyond the chain's greatest reach), with or without the safeguards.
 * Goals: directions from mulberry32 seed 2612, distances 1.05–2 × the reach.
 */
import { describe, expect, it } from 'vitest';
import {
  IK_METHODS,
  LECTURE_ITERATION,
  createChain,
  distanceFromAnchor,
  presets,
  reachBounds,
  solveIK,
  type Vec3,
} from '../../src/solver/index.ts';
import { mulberry32 } from '../helpers/random.ts';

function farGoals(
  anchor: readonly number[],
  reach: number,
  count: number,
  seed: number,
  planar: boolean,
): Vec3[] {
  const rand = mulberry32(seed);
  return Array.from({ length: count }, () => {
    const u = [rand() - 0.5, rand() - 0.5, planar ? 0 : rand() - 0.5];
    const l = Math.hypot(...u) || 1;
    const d = (1.05 + 0.95 * rand()) * reach;
    return [
      anchor[0] + (u[0] / l) * d,
      anchor[1] + (u[1] / l) * d,
      anchor[2] + (u[2] / l) * d,
    ] as Vec3;
  });
}

describe('regression: goals out of reach end unreachable, for every method (seed 2612)', () => {
  for (const name of ['planar2', 'planar3', 'lamp', 'arm7', 'puma6'] as const) {
    const p = presets[name]();
    const chain = createChain(p.spec);
    const b = reachBounds(chain);
    const goals = farGoals(b.anchor, b.outer, 15, 2612, chain.planar !== null);
    for (const method of IK_METHODS) {
      for (const [label, options] of [
        ['the lecture’s iteration', LECTURE_ITERATION],
        ['the safeguards', {}],
      ] as const) {
        it(`${name}, ${method}, ${label}: 15 goals, 15 × unreachable`, () => {
          for (const g of goals) {
            expect(distanceFromAnchor(chain, g)).toBeGreaterThan(b.outer);
            const res = solveIK(
              chain,
              p.home,
              { position: g },
              { ...options, method, maxIterations: 2000 },
            );
            expect(res.status, `goal ${g.map((x) => x.toFixed(3)).join(', ')}`).toBe('unreachable');
          }
        });
      }
    }
  }

  it('arm7, DLS: goals 1.9–2.7 from the base (reach 1.45) end unreachable, not stalled beside the closest point', () => {
    const chain = createChain(presets.arm7().spec);
    const rand = mulberry32(2613);
    for (let i = 0; i < 40; i++) {
      const u = [rand() - 0.5, rand() - 0.5, rand() - 0.2];
      const l = Math.hypot(...u),
        d = 1.9 + 0.8 * rand();
      const g: Vec3 = [(u[0] / l) * d, (u[1] / l) * d, 0.17 + (u[2] / l) * d];
      for (const options of [{}, LECTURE_ITERATION]) {
        expect(solveIK(chain, presets.arm7().home, { position: g }, options).status).toBe(
          'unreachable',
        );
      }
    }
  });
});

/**
 * IK on the bundled arms (issue 23): the project's solver, solveIK with its default options (the
 * library's ROBUST_DEFAULTS: DLS with every safeguard on, restarts included, as the arm7 and
 * puma6 presets' pose goals are solved in tests/solver/ik.test.ts), reaches at least 95 % of
 * FK-made poses (position and orientation, from random joint vectors within the limits) to 1e-6,
 * from the middle of the joint ranges. Each success is checked from the returned θ alone: its FK
 * recomputed, and every joint within its limits.
 *
 * Measured (December 2026, mulberry32(2323), 200 poses each): Panda (tip panda_hand) 194/200
 * (97 %), iiwa 14 (tip iiwa_link_ee) 200/200; mean attempts per pose 1.18 and 1.02.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { chainFromURDF } from '../../src/robots/index.ts';
import { createChain, forwardKinematics, mulberry32, solveIK } from '../../src/solver/index.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
/** The bar: at least this fraction of the poses reached … */
const REACHED_FRACTION = 0.95;
/** … to this accuracy (metres for the position, radians for the orientation). */
const POSE_TOLERANCE = 1e-6;
const POSES = 200;

const ARMS = [
  ['panda', 'public/robots/panda/panda_arm_hand.urdf', 'panda_hand'],
  ['iiwa14', 'public/robots/iiwa14/iiwa14_no_collision.urdf', 'iiwa_link_ee'],
] as const;

/** The rotation angle between two column-major frames: ‖R − R_g‖_F = 2√2 sin(angle/2). */
function angleBetween(a: Float64Array, b: Float64Array): number {
  let sq = 0;
  for (const k of [0, 1, 2, 4, 5, 6, 8, 9, 10]) sq += (a[k] - b[k]) ** 2;
  return 2 * Math.asin(Math.min(1, Math.sqrt(sq) / (2 * Math.SQRT2)));
}

describe('IK on the bundled arms: ≥ 95 % of FK-made poses to 1e-6 (solveIK defaults)', () => {
  for (const [name, file, tip] of ARMS) {
    it(`${name} (tip ${tip}): ${POSES} poses from random joint vectors within the limits`, () => {
      const chain = createChain(chainFromURDF(readFileSync(ROOT + file, 'utf8'), { tip }));
      expect(chain.n).toBe(7);
      const mid = Array.from(chain.lower, (lo, j) => (lo + chain.upper[j]) / 2);
      const rand = mulberry32(2323);
      let reached = 0,
        attempts = 0,
        mostAttempts = 0;
      for (let g = 0; g < POSES; g++) {
        const target = Array.from(chain.lower, (lo, j) => lo + (chain.upper[j] - lo) * rand());
        const goal = forwardKinematics(chain, target);
        const res = solveIK(chain, mid, { position: goal.position, orientation: goal.orientation });
        attempts += res.restarts + 1;
        mostAttempts = Math.max(mostAttempts, res.restarts + 1);
        if (res.status !== 'converged') continue;
        // the success is true: recomputed from θ alone
        const end = forwardKinematics(chain, res.theta).endFrame;
        const dp = Math.hypot(
          end[12] - goal.endFrame[12],
          end[13] - goal.endFrame[13],
          end[14] - goal.endFrame[14],
        );
        expect(dp, `${name} pose ${g}: position`).toBeLessThan(POSE_TOLERANCE);
        expect(angleBetween(end, goal.endFrame), `${name} pose ${g}: orientation`).toBeLessThan(
          POSE_TOLERANCE,
        );
        for (let j = 0; j < chain.n; j++) {
          expect(res.theta[j]).toBeGreaterThanOrEqual(chain.lower[j]);
          expect(res.theta[j]).toBeLessThanOrEqual(chain.upper[j]);
        }
        reached++;
      }
      console.log(
        `${name}: ${reached}/${POSES} poses reached (${((100 * reached) / POSES).toFixed(1)} %), ` +
          `${(attempts / POSES).toFixed(2)} attempts per pose on average, at most ${mostAttempts}`,
      );
      expect(reached).toBeGreaterThanOrEqual(REACHED_FRACTION * POSES);
    });
  }
});

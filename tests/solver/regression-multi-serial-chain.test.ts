/**
 * Regression (issue 20): the tree solver on a serial chain (a tree with one effector, the tool),
 * as the character page now opens the serial presets. It took every goal's 3 spatial rows, so on
 * a planar chain J had a zero row: κ = ∞ on the page for planar3, whose serial J (task.ts: the
 * plane's 2 rows) has κ ≈ 10. Now its rows are task.ts's, as the serial solver's, and a goal
 * provably out of reach (beyond the reach, or off a planar chain's plane) is said so by the
 * serial solver's own test (task.ts outOfReach).
 * Golden values: the serial IKSolver's record at the same pose (its J and σ are the task rows of
 * the geometric Jacobian, checked against finite differences in kinematics.test.ts).
 */
import { describe, expect, it } from 'vitest';
import {
  IKSolver,
  createChain,
  forwardKinematics,
  presets,
  taskRows,
} from '../../src/solver/index.ts';

describe('regression: the tree solver on a serial chain uses the serial task rows and reach test (issue 20)', () => {
  it.each(['planar2', 'planar3', 'arm7', 'puma6'] as const)(
    '%s: rows, σ and κ of one goal on the tool equal the serial solver’s at the home pose; the FK goal of home + 0.2 rad converges',
    (key) => {
      const p = presets[key]();
      const chain = createChain(p.spec);
      // a reachable goal (in a planar chain's plane): the tool at home + 0.2 rad on every joint
      const goal = forwardKinematics(
        chain,
        p.home.map((t) => t + 0.2),
      ).position;
      const multi = new IKSolver(chain, p.home, { restarts: 0 }).setGoals([
        { effector: 'tool', position: goal },
      ]);
      const rec = multi.evaluate();
      const serial = new IKSolver(chain, p.home).setGoal({ position: goal }).evaluate();
      expect(rec.m).toBe(taskRows(chain));
      expect(rec.m).toBe(serial.m);
      expect(Array.from(rec.sigma)).toHaveLength(serial.sigma.length);
      rec.sigma.forEach((s, i) => expect(s).toBeCloseTo(serial.sigma[i], 12));
      expect(Number.isFinite(rec.kappa)).toBe(true);
      expect(rec.kappa / serial.kappa).toBeCloseTo(1, 10);
      expect(rec.beyondReach).toEqual([false]);
      const end = multi.solve();
      expect(end.status).toBe('converged');
      expect(end.positionErrors[0]).toBeLessThan(1e-7);
    },
  );

  it('planar3: a goal off its plane, and one beyond its reach, end unreachable (the serial test), without restarts', () => {
    const p = presets.planar3();
    const chain = createChain(p.spec);
    const z = forwardKinematics(chain, p.home).position[2];
    for (const goal of [
      [0.5, 0.5, z + 0.2],
      [40, 0, z],
    ]) {
      const multi = new IKSolver(chain, p.home).setGoals([{ effector: 'tool', position: goal }]);
      expect(multi.record.beyondReach).toEqual([true]);
      const end = multi.solve();
      expect(end.status, JSON.stringify(goal)).toBe('unreachable');
      expect(end.restarts).toBe(0);
      const serial = new IKSolver(chain, p.home).setGoal({ position: goal }).solve();
      expect(serial.status).toBe('unreachable');
    }
  });
});

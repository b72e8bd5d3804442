/**
 * Regressions (issue 20) of the tree solver's solve():
 * - it blocked: with the default 24 restarts of up to 500 iterations, far pose goals at two
 *   priorities on the humanoid took 4.7 s here (the issue measured 21 s; the pseudoinverse 6.4 s).
 *   options.maxTotalIterations (default MULTI_SOLVE_BUDGET) bounds every attempt together;
 * - it accepted goals beyond ±10¹⁵⁰, which the serial solver refuses (checkGoalPosition).
 */
import { describe, expect, it } from 'vitest';
import {
  MULTI_SOLVE_BUDGET,
  IKSolver,
  TREE_PRESETS,
  createChain,
  forwardKinematics,
  pinGoal,
  solveIK,
} from '../../src/solver/index.ts';

const p = TREE_PRESETS.humanoid();
const chain = createChain(p.spec);
const q = [0, 0, 0, 1];
const FAR = [
  { ...pinGoal(chain, p.home, 'left foot'), priority: 1 },
  { ...pinGoal(chain, p.home, 'right foot'), priority: 1 },
  { effector: 'left hand', position: [3, 2, 4], orientation: q, priority: 2 },
  { effector: 'right hand', position: [-3, -2, 4], orientation: q, priority: 2 },
];

describe('regression: solve() keeps to its iteration budget (issue 20)', () => {
  it.each(['dls', 'pinv'] as const)(
    'humanoid, feet pinned, hands 5 m away at priority 2, %s: at most MULTI_SOLVE_BUDGET iterations in all, the best attempt kept',
    (method) => {
      const s = new IKSolver(chain, p.home, { method }).setGoals(FAR);
      const r = s.solve();
      console.log(
        `budget ${method}: ${r.status}, ${r.restarts} restarts, ${r.totalIterations} iterations in all`,
      );
      expect(r.totalIterations).toBeLessThanOrEqual(MULTI_SOLVE_BUDGET);
      expect(r.status).toBe('max-iterations');
      expect(r.restarts).toBeLessThan(24);
      // the feet (priority 1) stay where they were pinned in the pose kept
      const fk = forwardKinematics(chain, r.theta).effectors;
      for (const g of FAR.slice(0, 2)) {
        const e = fk.find((x) => x.name === g.effector)!;
        expect(Math.hypot(...[0, 1, 2].map((c) => e.position[c] - g.position[c]))).toBeLessThan(
          1e-3,
        );
      }
    },
    60_000,
  );

  it('a budget of 50: one attempt stops at 50 and no restart starts; solveIK passes the option', () => {
    const r = solveIK(chain, p.home, FAR, { maxTotalIterations: 50 });
    expect(r.totalIterations).toBe(50);
    expect(r.restarts).toBe(0);
    expect(r.status).toBe('max-iterations');
    expect(() => new IKSolver(chain, p.home, { maxTotalIterations: 0 })).toThrow(
      /options\.maxTotalIterations must be a whole number from 1/,
    );
  });

  it('goals beyond the supported extent are refused with the field named, as serial goals are', () => {
    const s = new IKSolver(chain, p.home);
    expect(() => s.setGoals([{ effector: 'left hand', position: [1e150, 0, 0] }])).toThrow(
      /goals\[0\]\.position\[0\] is 1e\+150; goals are supported within/,
    );
    s.setGoals([{ effector: 'left hand', position: [0.3, 0.2, 1] }]);
    expect(() => s.setGoalPosition(0, 0, -1e200, 0)).toThrow(/goals\[0\]\.position\[1\]/);
    // the goal kept is the one before
    expect(s.solve().status).not.toBe('running');
  });
});

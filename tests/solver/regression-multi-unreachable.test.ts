/**
 * Regression (issue 20): the tree solver had no 'unreachable' status (MultiStatus lacked it), so
 * a goal beyond a tree's reach ended 'stalled' after every restart, the restarts spent for
 * nothing. Now a goal is provably out of reach when ‖G − A‖ > R (goalReachBounds: A the first
 * joint of its effector's path, R the lengths along it and the prismatic travel), and a solve
 * that stops short with such a goal ends 'unreachable', without restarting when every goal missed
 * is of that kind. Golden values: the Y tree's lengths, summed here from its spec.
 */
import { describe, expect, it } from 'vitest';
import { IKSolver, TREE_PRESETS, createChain, goalReachBounds } from '../../src/solver/index.ts';

const ytree = TREE_PRESETS.ytree();
const chain = createChain(ytree.spec);

describe('regression: a tree goal beyond reach is said to be unreachable (issue 20)', () => {
  it('goalReachBounds: the Y tree’s left tip, A the trunk base, R the lengths after it', () => {
    const e = chain.effectorIndex('left tip');
    const { anchors, reach } = goalReachBounds(chain, [e]);
    // the trunk base's origin (0, 0, 0.1); after it: trunk middle 0.4, trunk top 0.4, the left
    // branch's three origins and the tip's 0.3 (their lengths, from the spec)
    const len = (xyz: number[]) => Math.hypot(xyz[0], xyz[1], xyz[2]);
    const j = ytree.spec.joints;
    const path = [1, 2, 3, 4, 5].map((i) => len(j[i].origin!.xyz!));
    expect(Array.from(anchors)).toEqual([0, 0, 0.1]);
    expect(reach[0]).toBeCloseTo(path.reduce((a, b) => a + b, 0) + 0.3, 12);
  });

  it('a goal 5 m up: unreachable, no restarts, the tip as near as it gets; 1 m up: not unreachable', () => {
    const s = new IKSolver(chain, ytree.home).setGoals([
      { effector: 'left tip', position: [0, 0, 5] },
    ]);
    expect(s.record.beyondReach).toEqual([true]);
    const r = s.solve();
    expect(r.status).toBe('unreachable');
    expect(r.restarts).toBe(0);
    // a reachable goal: no such status, whatever the attempt ends as
    const near = new IKSolver(chain, ytree.home).setGoals([
      { effector: 'left tip', position: [0.2, 0.3, 1.0] },
    ]);
    expect(near.record.beyondReach).toEqual([false]);
    expect(near.solve().status).not.toBe('unreachable');
    // a drag past the reach says so at once, and back within it again
    near.setGoalPosition(0, 0, 0, 9);
    expect(near.record.beyondReach).toEqual([true]);
    near.setGoalPosition(0, 0.2, 0.3, 1.0);
    expect(near.record.beyondReach).toEqual([false]);
  });

  it('a floating root reaches anywhere: the humanoid’s goals are never provably out of reach', () => {
    const h = TREE_PRESETS.humanoid(),
      hc = createChain(h.spec);
    const { reach } = goalReachBounds(hc, [hc.effectorIndex('left hand')]);
    expect(reach[0]).toBe(Infinity);
  });
});

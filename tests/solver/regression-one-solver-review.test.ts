/**
 * Regression (issue 20, a review of the one solver, IKSolver for one goal and several): each case
 * failed on the first version of the merge.
 *  1. a tree's reach test was overwritten by the serial chain's at setGoals (a goal beyond its
 *     branch ran to the budget instead of ending unreachable);
 *  2. with priorities, the best attempt was picked by level but returned to by total error;
 *  3. solve()'s result could give errors of another pose than its θ;
 *  4. several goals whose attempts all reached their cap ended 'stalled';
 *  6. mirror() after setGoals kept the old goal's effector and weight;
 *  7. a refused setGoals left the solver half switched to several goals;
 *  8. CCD was accepted for a goal on a tree, then threw in step();
 *  9. evaluate() told a stall cause on a status other than 'stalled'.
 */
import { describe, expect, it } from 'vitest';
import {
  IKSolver,
  TREE_PRESETS,
  createChain,
  forwardKinematics,
  mulberry32,
  presetByKey,
  randomPose,
  solveIK,
} from '../../src/solver/index.ts';

const ytree = () => {
  const p = TREE_PRESETS.ytree();
  return { p, chain: createChain(p.spec) };
};

/** ‖G − E‖ of each goal at θ, by forward kinematics. */
function errorsAt(
  chain: ReturnType<typeof createChain>,
  theta: ArrayLike<number>,
  goals: { effector: string; position: ArrayLike<number> }[],
) {
  const fk = forwardKinematics(chain, theta).effectors;
  return goals.map((g) => {
    const e = fk.find((x) => x.name === g.effector)!.position;
    return Math.hypot(e[0] - g.position[0], e[1] - g.position[1], e[2] - g.position[2]);
  });
}

describe('regression: the one solver, reviewed (issue 20)', () => {
  it('1. a tree goal beyond its branch: beyond-reach at setGoals, and solveIK ends unreachable without restarts', () => {
    const { p, chain } = ytree();
    const goals = [{ effector: 'left tip', position: [0, 0, 2.5] }];
    const s = new IKSolver(chain, p.home).setGoals(goals);
    expect(s.record.reach).toEqual(['beyond-reach']);
    const r = solveIK(chain, p.home, goals);
    expect(r.status).toBe('unreachable');
    expect(r.restarts).toBe(0);
  });

  it('2, 3. priorities with restarts (seed 5): the solve ends at the attempt whose primary is best, and its result is that pose’s', () => {
    const { p, chain } = ytree();
    const fk = forwardKinematics(
      chain,
      randomPose(new Float64Array(chain.n), mulberry32(5), chain.lower, chain.upper),
    ).effectors;
    const at = (name: string) => fk.find((e) => e.name === name)!.position;
    const right = at('right tip');
    const goals = [
      { effector: 'left tip', position: at('left tip'), priority: 1 },
      { effector: 'right tip', position: [right[0] + 0.5, right[1] + 0.5, right[2]], priority: 2 },
    ];
    const s = new IKSolver(chain, p.home, { restarts: 6, maxIterations: 25 }).setGoals(goals);
    const attemptPrimary: number[] = [];
    let rec = s.step();
    while (rec.status === 'running') {
      rec = s.step();
      // a restart's record holds the errors of the attempt it ends
      if (rec.restarted || rec.status !== 'running') attemptPrimary.push(rec.positionErrors[0]);
    }
    const end = s.evaluate();
    attemptPrimary.push(end.positionErrors[0]);
    const tol = s.options.tolerance;
    expect(end.positionErrors[0]).toBeLessThanOrEqual(Math.min(...attemptPrimary) + tol);
    // solve() from the start: every error it gives is its θ's
    const r = new IKSolver(chain, p.home, { restarts: 6, maxIterations: 25 })
      .setGoals(goals)
      .solve();
    const e = errorsAt(chain, r.theta, goals);
    e.forEach((x, g) => expect(Math.abs(x - r.positionErrors[g])).toBeLessThan(1e-12));
    expect(Math.abs(Math.hypot(...e) - r.totalError)).toBeLessThan(1e-12);
  });

  it('3. one goal (puma6, short attempts, restarts): the result’s errors are its θ’s', () => {
    const p = presetByKey('puma6'),
      chain = createChain(p.spec);
    const rand = mulberry32(11);
    let checked = 0;
    for (let t = 0; t < 20; t++) {
      const goal = forwardKinematics(
        chain,
        randomPose(new Float64Array(chain.n), rand, chain.lower, chain.upper),
      ).effectors[0];
      // short attempts that stall early (no halving in 3 iterations): restarts, and a return to the best
      const r = solveIK(
        chain,
        p.home,
        { position: goal.position },
        { maxIterations: 15, stallWindow: 3, stallRelative: 0.5 },
      );
      const e = errorsAt(chain, r.theta, [{ effector: 'tool', position: goal.position }])[0];
      expect(Math.abs(e - r.positionError)).toBeLessThan(1e-12);
      expect(Math.abs(e - r.positionErrors[0])).toBeLessThan(1e-12);
      if (r.restarts > 0) checked++;
    }
    expect(checked).toBeGreaterThan(0);
  });

  it('4. double Y (seed 5), attempts of 20 iterations that all reach their cap: max-iterations, not stalled', () => {
    const p = TREE_PRESETS.doubley(),
      chain = createChain(p.spec);
    const fk = forwardKinematics(
      chain,
      randomPose(new Float64Array(chain.n), mulberry32(5), chain.lower, chain.upper),
    ).effectors;
    const goals = fk.map((e) => ({ effector: e.name, position: e.position }));
    const r = new IKSolver(chain, p.home, { restarts: 3, maxIterations: 20 })
      .setGoals(goals)
      .solve();
    expect(r.totalIterations).toBe(80);
    expect(r.status).toBe('max-iterations');
    expect(r.stallCause).toBeNull();
  });

  it('6. mirror() after setGoals (arm7, a goal of weight 0.1): the mirror steps as the source does', () => {
    const p = presetByKey('arm7'),
      chain = createChain(p.spec);
    const goal = {
      position: forwardKinematics(
        chain,
        p.home.map((x) => x + 0.3),
      ).position,
    };
    const m = new IKSolver(chain, p.home).setGoals([
      { effector: 'tool', position: goal.position, weight: 0.1 },
    ]);
    const src = new IKSolver(chain, p.home).setGoal(goal);
    m.mirror(src);
    const a = src.step(),
      b = m.step();
    expect(Array.from(b.dTheta)).toEqual(Array.from(a.dTheta));
    expect(b.lambda).toBe(a.lambda);
  });

  it('7. a refused setGoals (two levels with sdls) leaves the one goal’s options', () => {
    const { p, chain } = ytree();
    const s = new IKSolver(chain, p.home, { method: 'sdls' }).setGoal({ position: [0.3, 0, 1.5] });
    expect(() =>
      s.setGoals([
        { effector: 'left tip', position: [0, 0, 1.5], priority: 1 },
        { effector: 'right tip', position: [0, 0, 1.5], priority: 2 },
      ]),
    ).toThrow(/priority levels are solved level by level/);
    expect(s.options.maxIterations).toBe(100);
    expect(s.options.restarts).toBe(8);
    expect(s.goalCount).toBe(1);
  });

  it('8. CCD on a tree is refused naming options.method, one goal or several', () => {
    const { p, chain } = ytree();
    expect(() =>
      new IKSolver(chain, p.home, { method: 'ccd' }).setGoals([
        { effector: 'right tip', position: [0, 0, 1.5] },
      ]),
    ).toThrow(/options\.method 'ccd'.*on a tree/);
    expect(() =>
      new IKSolver(chain, p.home, { method: 'ccd' }).setGoal({ position: [0, 0, 1.5] }),
    ).toThrow(/options\.method 'ccd'/);
  });

  it('9. evaluate() after an unreachable solve with restarts: no stall cause', () => {
    const { p, chain } = ytree();
    const s = new IKSolver(chain, p.home, { restarts: 3 }).setGoals([
      { effector: 'left tip', position: [0, 0, 2.5] },
      {
        effector: 'right tip',
        position: forwardKinematics(
          chain,
          p.home.map((x) => x + 0.4),
        ).effectors[1].position,
      },
    ]);
    const r = s.solve();
    expect(r.status).toBe('unreachable');
    const e = s.evaluate();
    expect(e.status).toBe('unreachable');
    expect(e.stallCause).toBeNull();
  });
});

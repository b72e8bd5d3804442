/**
 * IKSolver's task priorities (Nakamura; Siciliano & Slotine): a goal of priority 2 is solved
 * in the null space of the priority-1 goals. Checked against quantities computed here from
 * jacobian() and ml-matrix (not from the solver's own projector):
 * - the primary goals are met to 1e-6 even when a secondary goal cannot be (with one level both
 *   compromise, measured);
 * - at the end, the secondary error is stationary within the primary's null space:
 *   ‖(J₂P₁)ᵀ(G₂ − E₂)‖ ≈ 0 with P₁ = I − J₁⁺J₁ (ml-matrix's pseudoinverse);
 * - pinned feet stay put while a hand reaches for a goal out of its reach.
 */
import { describe, expect, it } from 'vitest';
import { Matrix, pseudoInverse } from 'ml-matrix';
import { createChain, forwardKinematics, jacobian, TREE_PRESETS } from '../../src/solver/index.ts';
import {
  MULTI_MAX_PRIORITY,
  type MultiGoal,
  IKSolver,
  pinGoal,
} from '../../src/solver/ik/index.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';

type Chain = ReturnType<typeof createChain>;
const dist = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const effectorAt = (chain: Chain, theta: ArrayLike<number>, name: string) =>
  forwardKinematics(chain, theta).effectors.find((e) => e.name === name)!;

/** ‖(J₂ P₁)ᵀ (G₂ − E₂)‖ / (‖J₂‖_F ‖G₂ − E₂‖): the secondary's gradient left in the primary's null space, relative. */
function nullSpaceGradient(
  chain: Chain,
  theta: ArrayLike<number>,
  primary: string[],
  secondary: string,
  goal: ArrayLike<number>,
): number {
  const n = chain.n;
  const rows = (names: string[]) => {
    const J = jacobian(chain, theta, { effectors: names, rows: 'position' });
    return new Matrix(
      Array.from({ length: 3 * names.length }, (_, r) => Array.from(J.subarray(r * n, r * n + n))),
    );
  };
  const J1 = rows(primary),
    J2 = rows([secondary]);
  const P1 = Matrix.eye(n).sub(pseudoInverse(J1, 1e-10).mmul(J1));
  const e = effectorAt(chain, theta, secondary).position;
  const r = Matrix.columnVector([goal[0] - e[0], goal[1] - e[1], goal[2] - e[2]]);
  const g = J2.mmul(P1).transpose().mmul(r);
  return g.norm() / (J2.norm() * r.norm());
}

describe('IKSolver: task priorities', () => {
  it('ytree: the left tip (priority 1) reaches its goal to 1e-6 while the right tip’s goal is out of reach (priority 2); with one level, both miss', () => {
    const p = TREE_PRESETS.ytree(),
      chain = createChain(p.spec);
    const rand = mulberry32(71);
    let primaryMet = 0,
      trials = 0,
      worstGradient = 0,
      oneLevelMissSum = 0;
    for (let t = 0; t < 10; t++) {
      const left = effectorAt(
        chain,
        randomTheta(rand, chain.lower, chain.upper),
        'left tip',
      ).position;
      const far = [3 * (rand() - 0.5), 3 * (rand() - 0.5), 2 + rand()]; // ≥ 2 m up: past the tree's reach of about 1.6 m
      const goals = (levels: boolean): MultiGoal[] => [
        { effector: 'left tip', position: left, priority: 1 },
        { effector: 'right tip', position: far, priority: levels ? 2 : 1 },
      ];
      const prior = new IKSolver(chain, p.home).setGoals(goals(true)).solve();
      const flat = new IKSolver(chain, p.home).setGoals(goals(false)).solve();
      trials++;
      const miss = dist(effectorAt(chain, prior.theta, 'left tip').position, left);
      if (miss < 1e-6) primaryMet++;
      expect(prior.goalStatus[1]).toBe('not reached');
      oneLevelMissSum += dist(effectorAt(chain, flat.theta, 'left tip').position, left);
      if (miss < 1e-6)
        worstGradient = Math.max(
          worstGradient,
          nullSpaceGradient(chain, prior.theta, ['left tip'], 'right tip', far),
        );
    }
    console.log(
      `priorities ytree (seed 71): primary met in ${primaryMet}/${trials}; one level: the left tip misses by ${(oneLevelMissSum / trials).toFixed(3)} m on average; worst relative null-space gradient of the secondary ${worstGradient.toExponential(2)}`,
    );
    expect(primaryMet).toBe(trials);
    // with one level the unreachable goal drags the left tip away from its own
    expect(oneLevelMissSum / trials).toBeGreaterThan(1e-3);
    // the secondary is as close as the primary's null space lets it be (a stationary point there:
    // measured 1.01·10⁻⁴ since solve() stops restarting once every goal missed is provably out of
    // reach, under 10⁻⁴ when it went on restarting for the unreachable secondary)
    expect(worstGradient).toBeLessThan(2e-4);
  }, 120_000);

  it('humanoid: both feet pinned at priority 1 stay within 2 mm on the way, and end within 1e-6, while the left hand, at priority 2, reaches for a goal 3 m away', () => {
    const p = TREE_PRESETS.humanoid(),
      chain = createChain(p.spec);
    const pins = ['left foot', 'right foot'].map((f) => pinGoal(chain, p.home, f));
    const hand = effectorAt(chain, p.home, 'left hand').position;
    const goal = [hand[0] + 3, hand[1] + 0.5, hand[2]];
    // step by step, as a page steps (no restart: a restart pose would move the feet on purpose)
    const solver = new IKSolver(chain, p.home, { restarts: 0 }).setGoals([
      ...pins.map((g) => ({ ...g, priority: 1 })),
      { effector: 'left hand', position: goal, priority: 2 },
    ]);
    const before = dist(hand, goal);
    let rec = solver.step();
    let worstFoot = 0;
    const feet = () =>
      Math.max(
        ...pins.map((pin) =>
          dist(effectorAt(chain, solver.theta, pin.effector).position, pin.position as number[]),
        ),
      );
    for (let i = 0; i < 2000 && rec.status === 'running'; i++) {
      rec = solver.step();
      worstFoot = Math.max(worstFoot, feet());
    }
    const after = dist(effectorAt(chain, solver.theta, 'left hand').position, goal);
    console.log(
      `priorities humanoid: the hand went from ${before.toFixed(3)} m to ${after.toFixed(3)} m from its goal in ${rec.iteration} steps (${rec.status}); the feet slid at most ${worstFoot.toExponential(2)} m on the way (second order in the 0.1 rad steps) and end ${feet().toExponential(2)} m from their pins`,
    );
    expect(after).toBeLessThan(before - 0.5);
    expect(worstFoot).toBeLessThan(2e-3);
    expect(feet()).toBeLessThan(1e-6);
    expect(rec.goalStatus.slice(0, 2)).toEqual(['reached', 'reached']);
  }, 60_000);

  it('one level, whatever its number, is the plain stacked solve: the same Θ bit for bit', () => {
    const p = TREE_PRESETS.doubley(),
      chain = createChain(p.spec);
    const goals = forwardKinematics(
      chain,
      randomTheta(mulberry32(72), chain.lower, chain.upper),
    ).effectors.map((e) => ({ effector: e.name, position: e.position }));
    const a = new IKSolver(chain, p.home, { restarts: 0 }).setGoals(goals);
    const b = new IKSolver(chain, p.home, { restarts: 0 }).setGoals(
      goals.map((g) => ({ ...g, priority: 3 })),
    );
    for (let i = 0; i < 50; i++) {
      a.step();
      b.step();
    }
    expect(Array.from(b.theta)).toEqual(Array.from(a.theta));
  });

  it.each([0, 1.5, MULTI_MAX_PRIORITY + 1, Number.NaN, '2'])(
    'priority %s is refused with a RangeError naming goals[1].priority, and the goals set before stay',
    (priority) => {
      const p = TREE_PRESETS.ytree(),
        chain = createChain(p.spec);
      const fk = forwardKinematics(chain, p.home).effectors;
      const solver = new IKSolver(chain, p.home).setGoals([
        { effector: fk[0].name, position: fk[0].position },
      ]);
      expect(() =>
        solver.setGoals([
          { effector: fk[0].name, position: fk[0].position },
          { effector: fk[1].name, position: fk[1].position, priority: priority as number },
        ]),
      ).toThrow(/goals\[1\]\.priority must be a whole number from 1/);
      expect(solver.goalCount).toBe(1);
    },
  );
});

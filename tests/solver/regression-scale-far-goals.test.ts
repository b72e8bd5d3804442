/**
 * Regression (issue 9, item 6): far goals.
 * - ‖G − E‖ was formed as √(Σ (G_i − E_i)²): at 10¹⁵⁵ the squares overflow and the record said
 *   ∞ (arm7 and planar3 from home, goal 10¹⁵⁵·(0.6, 0.8, 0): positionError = Infinity on the
 *   parent commit, 455d59d, by a probe of the same goals), and the strip charts went blank. The
 *   solver's norms are now scaled (linalg.norm2Into), and goals are supported within ±10¹⁵⁰
 *   (task.ts MAX_GOAL_COORDINATE): beyond it they are refused with a RangeError naming the
 *   coordinate, and the solver keeps its previous goal.
 * - ‖dΘ‖ asked for was formed the same way: arm7 near its stretched singularity
 *   (θ = (0, 0.3, 0, 2·10⁻⁹, 0, 0, 0), κ = 2.7·10⁹), the pseudoinverse unclamped toward a goal 10¹⁵⁰
 *   away asked for ‖dΘ‖ = ∞ there; it is 4.39·10¹⁵⁸, exactly 10⁵⁰ times its value at 10¹⁰⁰ (the
 *   unclamped step is linear in G − E).
 * - Every goal beyond the reach, from 10³ to 10¹⁵⁰ away, ends 'unreachable', for every preset
 *   and method, with the defaults and with the lecture's iteration (goals 10¹² and farther were
 *   reported 'stalled'; on the parent commit the presets already said 'unreachable', and the
 *   stalls were on chains with long prismatic travel: regression-scale-prismatic-travel.test.ts).
 */
import { describe, expect, it } from 'vitest';
import {
  IKSolver,
  IK_METHODS,
  LECTURE_ITERATION,
  PRESET_NAMES,
  createChain,
  presets,
  solveIK,
} from '../../src/solver/index.ts';
import { MAX_GOAL_COORDINATE } from '../../src/solver/task.ts';

const DISTANCES = [1e3, 1e6, 1e12, 1e20, 1e100, 1e150];

describe('regression: far goals (issue 9, item 6)', () => {
  for (const name of PRESET_NAMES) {
    it(`${name}: goals 10³ … 10¹⁵⁰ away end 'unreachable' for every method; ‖G − E‖ is finite and right`, () => {
      const p = presets[name]();
      const chain = createChain(p.spec);
      for (const d of DISTANCES) {
        const dir = chain.planar ? [0.6, 0.8, 0] : [0.48, 0.6, 0.64];
        const g = [d * dir[0], d * dir[1], d * dir[2]];
        for (const method of IK_METHODS) {
          for (const options of [{ method }, { ...LECTURE_ITERATION, method }]) {
            const res = solveIK(chain, p.home, { position: g }, options);
            expect(res.status, `${method}, ${d}`).toBe('unreachable');
            // ‖E‖ ≤ the chain's extent, so ‖G − E‖ = ‖G‖ = d within it (and an ulp of d)
            expect(Number.isFinite(res.positionError)).toBe(true);
            expect(Math.abs(res.positionError - d)).toBeLessThanOrEqual(chain.extent + 1e-15 * d);
          }
        }
      }
    });
  }

  it('arm7 at 10¹⁵⁰: the record’s ‖G − E‖ is 10¹⁵⁰ to an ulp or so (it was ∞ from 10¹⁵⁵ on)', () => {
    const solver = new IKSolver(createChain(presets.arm7().spec), presets.arm7().home).setGoal({
      position: [0.6e150, 0.8e150, 0],
    });
    const rec = solver.step();
    expect(rec.positionError / 1e150).toBeCloseTo(1, 14);
    expect(Number.isFinite(rec.trackingError)).toBe(true);
    expect(Number.isFinite(rec.dThetaRequestedNorm)).toBe(true);
  });

  it('the unclamped pseudoinverse near a singularity asks for ‖dΘ‖ = 4.39·10¹⁵⁸ at 10¹⁵⁰, not ∞ (10⁵⁰ × its value at 10¹⁰⁰)', () => {
    const chain = createChain(presets.arm7().spec);
    const asked = (d: number) => {
      const s = new IKSolver(chain, [0, 0.3, 0, 2e-9, 0, 0, 0], {
        method: 'pinv',
        maxStep: Infinity,
        maxJointStep: Infinity,
        monotone: false,
        restarts: 0,
      });
      return s.setGoal({ position: [0.6 * d, 0.8 * d, 0] }).step().dThetaRequestedNorm;
    };
    const a100 = asked(1e100),
      a150 = asked(1e150);
    // 4.394415835737954·10¹⁰⁸ on the parent commit too (the same step, measured there): the squares still fit
    expect(a100 / 4.394415835737954e108).toBeCloseTo(1, 12);
    expect(Number.isFinite(a150)).toBe(true);
    expect(a150 / (a100 * 1e50)).toBeCloseTo(1, 13);
  });

  it(`goals beyond ±${MAX_GOAL_COORDINATE} are refused, naming the coordinate; the solver keeps its goal`, () => {
    expect(MAX_GOAL_COORDINATE).toBe(1e150);
    const solver = new IKSolver(createChain(presets.arm7().spec), presets.arm7().home).setGoal({
      position: [0.3, 0.2, 0.5],
    });
    for (const [g, i] of [
      [[1e155, 0, 0], 0],
      [[0, -2e150, 0], 1],
      [[0, 0, 1.7976931348623157e308], 2],
    ] as const) {
      expect(() => solver.setGoal({ position: g })).toThrow(RangeError);
      expect(() => solver.setGoal({ position: g })).toThrow(
        new RegExp(`^goal\\.position\\[${i}\\] is .*; goals are supported within ±1e150$`),
      );
    }
    expect(solver.goal.position).toEqual([0.3, 0.2, 0.5]);
    // at the bound itself: accepted, and unreachable
    expect(
      solveIK(solver.chain, presets.arm7().home, { position: [1e150, -1e150, 1e150] }).status,
    ).toBe('unreachable');
  });
});

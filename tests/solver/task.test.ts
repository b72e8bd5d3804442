/**
 * The task space (task.ts): the rows a solve uses, the task coordinates of a point, and the reach
 * bounds behind 'unreachable'. Golden values: the lecture's two-link arm (l₁ = 1, l₂ = 0.7: the
 * ring 0.3 ≤ r ≤ 1.7), and for every preset the bounds against forward kinematics of random poses.
 */
import { describe, expect, it } from 'vitest';
import {
  IKSolver,
  createChain,
  forwardKinematics,
  jacobian,
  outOfReach,
  presets,
  reachBounds,
  taskJacobian,
  taskPoint,
  taskRows,
} from '../../src/solver/index.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';

describe('task space', () => {
  const planar2 = createChain(presets.planar2().spec);
  const arm7 = createChain(presets.arm7().spec);

  it('rows: planar 2 (3 with orientation), spatial 3 (6)', () => {
    expect([
      taskRows(planar2),
      taskRows(planar2, true),
      taskRows(arm7),
      taskRows(arm7, true),
    ]).toEqual([2, 3, 3, 6]);
  });

  it('taskJacobian is the Jacobian IKSolver uses (planar3 with an orientation goal, arm7)', () => {
    for (const [chain, orientation] of [
      [createChain(presets.planar3().spec), true],
      [arm7, false],
    ] as const) {
      const theta = Float64Array.from({ length: chain.n }, (_, j) => 0.3 + 0.2 * j);
      const solver = new IKSolver(chain, theta);
      solver.setGoal({
        position: [0.5, 0.5, 0.3],
        ...(orientation ? { orientation: [0, 0, 0, 1] } : {}),
      });
      const rec = solver.evaluate();
      const m = taskRows(chain, orientation);
      expect(rec.m).toBe(m);
      const J = taskJacobian(chain, jacobian(chain, theta), m, new Float64Array(m * chain.n));
      for (let i = 0; i < m * chain.n; i++) expect(J[i]).toBeCloseTo(rec.J[i], 14);
    }
  });

  it('taskPoint: a planar chain’s in-plane coordinates, a spatial chain’s x, y, z', () => {
    expect(Array.from(taskPoint(planar2, [1.2, 0.6, 0], new Float64Array(2)))).toEqual([1.2, 0.6]);
    expect(Array.from(taskPoint(arm7, [1, 2, 3], new Float64Array(3)))).toEqual([1, 2, 3]);
  });

  it('the lecture’s arm: R = l₁ + l₂ = 1.7, r = l₁ − l₂ = 0.3, P₁ at the origin', () => {
    const b = reachBounds(planar2);
    expect(b.outer).toBeCloseTo(1.7, 14);
    expect(b.inner).toBeCloseTo(0.3, 14);
    expect(Array.from(b.anchor)).toEqual([0, 0, 0]);
    expect(outOfReach(planar2, [1.71, 0, 0], 1e-7)).toBe('beyond-reach');
    expect(outOfReach(planar2, [1.69, 0, 0], 1e-7)).toBe('no');
    expect(outOfReach(planar2, [0.29, 0, 0], 1e-7)).toBe('inside-reach');
    expect(outOfReach(planar2, [0.31, 0, 0], 1e-7)).toBe('no');
    expect(outOfReach(planar2, [1, 0, 0.01], 1e-7)).toBe('off-plane');
  });

  it.each(['planar2', 'planar3', 'lamp', 'arm7', 'puma6'] as const)(
    '%s: r ≤ ‖E − P₁‖ ≤ R at 500 random poses (seed 61), and no reached point is out of reach',
    (name) => {
      const chain = createChain(presets[name]().spec);
      const b = reachBounds(chain),
        rand = mulberry32(61);
      for (let t = 0; t < 500; t++) {
        const E = forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position;
        const d = Math.hypot(E[0] - b.anchor[0], E[1] - b.anchor[1], E[2] - b.anchor[2]);
        expect(d).toBeLessThanOrEqual(b.outer + 1e-12);
        expect(d).toBeGreaterThanOrEqual(b.inner - 1e-12);
        expect(outOfReach(chain, E, 1e-9)).toBe('no');
      }
    },
  );

  it('a prismatic joint without limits has no outer bound; one with limits adds its travel', () => {
    const free = createChain({
      joints: [
        { type: 'prismatic', axis: [1, 0, 0] },
        { axis: [0, 0, 1], origin: { xyz: [0.5, 0, 0] } },
      ],
      tool: { xyz: [0.2, 0, 0] },
    });
    expect(reachBounds(free).outer).toBe(Infinity);
    expect(outOfReach(free, [1e6, 0, 0], 1e-7)).toBe('no');
    const held = createChain({
      joints: [
        { type: 'prismatic', axis: [1, 0, 0], limits: [-0.3, 0.4] },
        { axis: [0, 0, 1], origin: { xyz: [0.5, 0, 0] } },
      ],
      tool: { xyz: [0.2, 0, 0] },
    });
    expect(reachBounds(held).outer).toBeCloseTo(1.1, 14);
    expect(reachBounds(held).inner).toBe(0);
  });
});

import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  type Chain,
  type IKMethod,
  IKSolver,
  IK_METHODS,
  createChain,
  forwardKinematics,
  fromPlanarLengths,
  presets,
  solveIK,
  jacobian,
} from '../../src/solver/index.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';

type PresetFn = () => ReturnType<typeof presets.arm7>;
const PRESETS: [string, PresetFn][] = [
  ['planar2', presets.planar2],
  ['planar3', presets.planar3],
  ['lamp', presets.lamp],
  ['arm7', presets.arm7],
  ['puma6', presets.puma6],
  ['snake10', () => presets.snake(10)],
];

function withinLimits(chain: Chain, theta: ArrayLike<number>): boolean {
  for (let j = 0; j < chain.n; j++)
    if (theta[j] < chain.lower[j] - 1e-12 || theta[j] > chain.upper[j] + 1e-12) return false;
  return true;
}

describe('solveIK with default options: reachable goals converge to 1e-7', () => {
  for (const [name, make] of PRESETS) {
    it(`${name}: 40 goals from forward kinematics of random poses (seed 101), limits respected`, () => {
      const { spec, home } = make();
      const chain = createChain(spec);
      const rand = mulberry32(101);
      for (let g = 0; g < 40; g++) {
        const target = randomTheta(rand, chain.lower, chain.upper);
        const goal = forwardKinematics(chain, target).position;
        const res = solveIK(chain, home, { position: goal });
        expect(res.status, `${name} goal ${g}`).toBe('converged');
        expect(res.positionError).toBeLessThan(1e-7);
        // the error is true: recompute it from the returned θ
        const E = forwardKinematics(chain, res.theta).position;
        expect(Math.hypot(E[0] - goal[0], E[1] - goal[1], E[2] - goal[2])).toBeLessThan(1e-7);
        expect(withinLimits(chain, res.theta)).toBe(true);
      }
    });
  }

  for (const name of ['arm7', 'puma6'] as const) {
    it(`${name}: position and orientation goals converge (orientation in the angular rows, seed 102)`, () => {
      const { spec, home } = presets[name]();
      const chain = createChain(spec);
      const rand = mulberry32(102);
      let converged = 0;
      for (let g = 0; g < 20; g++) {
        const fk = forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper));
        const res = solveIK(
          chain,
          home,
          { position: fk.position, orientation: fk.orientation },
          { maxIterations: 300 },
        );
        if (res.status === 'converged') {
          converged++;
          expect(res.positionError).toBeLessThan(1e-7);
          expect(res.orientationError).toBeLessThan(1e-7);
        }
      }
      // A full-pose goal near the joint limits can leave a local method at a limit-bound local
      // minimum even after restarts (measured: arm7 20/20, puma6 17/20 on this seed).
      expect(converged).toBeGreaterThanOrEqual(name === 'arm7' ? 19 : 17);
    });
  }

  it('planar3: an orientation goal is the rotation about the plane normal (3×3 task Jacobian)', () => {
    const chain = createChain(presets.planar3().spec);
    const fk = forwardKinematics(chain, [0.3, 0.9, -0.4]);
    const solver = new IKSolver(chain, presets.planar3().home);
    solver.setGoal({ position: fk.position, orientation: fk.orientation });
    const res = solver.solve();
    expect(solver.record.m).toBe(3);
    expect(res.status).toBe('converged');
    expect(res.orientationError).toBeLessThan(1e-7);
  });
});

describe('the lecture’s termination tests', () => {
  it('planar2: a goal out of reach ends `unreachable` with the arm stretched toward it', () => {
    const chain = createChain(presets.planar2().spec); // l1 = 1, l2 = 0.7: reach 1.7
    const goal: [number, number, number] = [2.1, 1.4, 0];
    const res = solveIK(chain, presets.planar2().home, { position: goal });
    expect(res.status).toBe('unreachable');
    const E = forwardKinematics(chain, res.theta).position;
    // fully extended: |E − P_1| = l1 + l2, and E lies on the ray from the base to G
    expect(Math.hypot(E[0], E[1])).toBeCloseTo(1.7, 5);
    const angle = Math.atan2(E[1], E[0]) - Math.atan2(goal[1], goal[0]);
    expect(Math.abs(angle)).toBeLessThan(1e-3);
    expect(res.positionError).toBeCloseTo(Math.hypot(2.1, 1.4) - 1.7, 5);
  });

  it('arm7: a goal 3 m away ends `unreachable`, the arm pointing at it', () => {
    const chain = createChain(presets.arm7().spec);
    const goal: [number, number, number] = [2, 1, 2];
    const res = solveIK(chain, presets.arm7().home, { position: goal });
    expect(res.status).toBe('unreachable');
    // from the shoulder (joint 2; joint 1 turns about the vertical below it), E points at G
    const f = forwardKinematics(chain, res.theta);
    const P2 = [f.frames[1][12], f.frames[1][13], f.frames[1][14]];
    const a = f.position.map((x, i) => x - P2[i]),
      b = goal.map((x, i) => x - P2[i]);
    const cos = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(...a) * Math.hypot(...b));
    expect(cos).toBeGreaterThan(0.999);
  });

  it('a goal blocked by joint limits ends `stalled`, not `unreachable`', () => {
    const spec = fromPlanarLengths([1, 0.7]);
    spec.joints[0].limits = [-0.1, 0.1];
    spec.joints[1].limits = [0.5, 1.0];
    const chain = createChain(spec);
    const res = solveIK(chain, [0, 0.7], { position: [-1, 0.2, 0] });
    expect(res.status).toBe('stalled');
    expect(res.stallCause).toBe('joint-limit');
    expect(withinLimits(chain, res.theta)).toBe(true);
  });

  it('max-iterations stops after exactly maxIterations updates', () => {
    const chain = createChain(presets.arm7().spec);
    const goal = forwardKinematics(chain, [1, -1, 1, -1, 1, -1, 1]).position;
    const res = solveIK(chain, presets.arm7().home, { position: goal }, { maxIterations: 2 });
    expect(res.status).toBe('max-iterations');
    expect(res.iterations).toBe(2);
  });

  it('flags near-singular iterations by κ: the two-link arm almost straight', () => {
    const chain = createChain(presets.planar2().spec);
    const solver = new IKSolver(chain, [0.3, 1e-5]);
    solver.setGoal({ position: [0, 1, 0] });
    const rec = solver.step();
    expect(rec.kappa).toBeGreaterThan(1e3);
    expect(rec.nearSingular).toBe(true);
  });
});

describe('IKSolver.step records exactly what it did', () => {
  it('dX, dΘ, the tracking error and the filter factors are consistent (arm7, seed 103)', () => {
    const chain = createChain(presets.arm7().spec);
    const rand = mulberry32(103);
    const solver = new IKSolver(chain, presets.arm7().home, {
      variableDamping: false,
      errorScaledDamping: false,
      lambda: 0.05,
    });
    for (let g = 0; g < 10; g++) {
      solver.setTheta(presets.arm7().home);
      solver.setGoal({
        position: forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position,
      });
      const before = Float64Array.from(solver.theta);
      const J6 = jacobian(chain, before);
      const rec = solver.step();
      const n = chain.n,
        m = rec.m;
      expect(m).toBe(3);
      // J is the linear part of the geometric Jacobian at the pose the iteration started from
      for (let i = 0; i < m * n; i++) expect(rec.J[i]).toBeCloseTo(J6[i], 14);
      // tracking error ‖J dΘ − dX‖
      let te = 0;
      for (let r = 0; r < m; r++) {
        let s = -rec.dX[r];
        for (let j = 0; j < n; j++) s += rec.J[r * n + j] * rec.dTheta[j];
        te += s * s;
      }
      expect(rec.trackingError).toBeCloseTo(Math.sqrt(te), 14);
      expect(rec.dThetaNorm).toBeCloseTo(Math.hypot(...rec.dTheta), 14);
      // dX is G − E, scaled to maxStep when longer
      const dxn = Math.hypot(...rec.dX);
      if (rec.clamped) expect(dxn).toBeCloseTo(solver.options.maxStep, 12);
      else expect(dxn).toBeCloseTo(rec.positionError, 12);
      // DLS filter factors σ/(σ²+λ²) with the λ used: at least the fixed 0.05, raised by the
      // trust region only when ‖dΘ‖ would exceed maxJointStep
      expect(rec.lambda).toBeGreaterThanOrEqual(0.05);
      if (rec.lambda > 0.05) expect(rec.dThetaNorm).toBeCloseTo(solver.options.maxJointStep, 5);
      rec.sigma.forEach((s, i) => {
        const phi = s / (s * s + rec.lambda ** 2);
        expect(Math.abs(rec.filterFactors[i] - phi) / phi).toBeLessThan(1e-5);
      });
      expect(rec.kappa).toBeCloseTo(rec.sigma[0] / rec.sigma[rec.sigma.length - 1], 10);
      // Θ moved by dΘ (within the limits)
      for (let j = 0; j < n; j++) {
        const expected = Math.min(
          Math.max(before[j] + rec.dTheta[j], chain.lower[j]),
          chain.upper[j],
        );
        expect(rec.theta[j]).toBeCloseTo(expected, 14);
      }
    }
  });

  it('step mode: each step() is one iteration', () => {
    const chain = createChain(presets.planar3().spec);
    const solver = new IKSolver(chain, presets.planar3().home);
    solver.setGoal({ position: [0.5, 1.2, 0] });
    for (let i = 0; i < 4; i++) {
      const rec = solver.step();
      expect(rec.iteration).toBe(i);
      expect(solver.iterations).toBe(i + 1);
    }
    solver.setGoal({ position: [0.4, 1.2, 0] });
    expect(solver.step().iteration).toBe(0);
  });

  for (const method of IK_METHODS) {
    it(`method ${method}: converges on planar3 and arm7 goals (seed 104)`, () => {
      const rand = mulberry32(104);
      for (const make of [presets.planar3, presets.arm7]) {
        const { spec, home } = make();
        const chain = createChain(spec);
        for (let g = 0; g < 5; g++) {
          const goal = forwardKinematics(
            chain,
            randomTheta(rand, chain.lower, chain.upper),
          ).position;
          const res = solveIK(
            chain,
            home,
            { position: goal },
            {
              method,
              maxIterations: method === 'transpose' || method === 'ccd' ? 5000 : 200,
              tolerance: 1e-6,
            },
          );
          expect(res.status, `${spec.name} ${method} goal ${g}`).toBe('converged');
        }
      }
    });
  }
});

describe('bad input throws before any iteration; the result never holds NaN', () => {
  const chain = createChain(presets.arm7().spec);
  const home = presets.arm7().home;
  const goal = { position: [0.3, 0.2, 0.6] as [number, number, number] };
  const cases: [string, () => unknown, RegExp][] = [
    [
      'θ of the wrong length',
      () => solveIK(chain, [0, 0, 0], goal),
      /θ has 3 entries; the chain "arm7" has 7 joints/,
    ],
    [
      'NaN in θ',
      () => solveIK(chain, [0, 0, NaN, 0, 0, 0, 0], goal),
      /θ\[2\] \(joint "upper-arm roll"\) is NaN/,
    ],
    [
      'Infinity in the goal',
      () => solveIK(chain, home, { position: [0, Infinity, 0] }),
      /goal\.position\[1\] is Infinity/,
    ],
    [
      'a goal without position',
      () => solveIK(chain, home, {} as never),
      /goal\.position must be an array of 3 numbers/,
    ],
    [
      'a zero quaternion',
      () => solveIK(chain, home, { position: [0, 0, 1], orientation: [0, 0, 0, 0] }),
      /goal\.orientation must be a non-zero quaternion/,
    ],
    [
      'λ < 0',
      () => solveIK(chain, home, goal, { lambda: -0.1 }),
      /options\.lambda must be a finite number ≥ 0/,
    ],
    ['λ = NaN', () => solveIK(chain, home, goal, { lambda: NaN }), /options\.lambda/],
    [
      'an unknown method',
      () => solveIK(chain, home, goal, { method: 'newton' as IKMethod }),
      /options\.method must be one of dls, pinv, sdls, transpose/,
    ],
    [
      'maxIterations 0',
      () => solveIK(chain, home, goal, { maxIterations: 0 }),
      /options\.maxIterations/,
    ],
    [
      'tolerance 0',
      () => solveIK(chain, home, goal, { tolerance: 0 }),
      /options\.tolerance must be > 0/,
    ],
  ];
  for (const [what, f, message] of cases) {
    it(`${what}: RangeError naming the field`, () => {
      expect(f).toThrow(RangeError);
      expect(f).toThrow(message);
    });
  }

  it('a solver keeps its previous good goal and θ when handed bad ones', () => {
    const solver = new IKSolver(chain, home);
    solver.setGoal(goal);
    expect(() => solver.setGoal({ position: [NaN, 0, 0] })).toThrow(RangeError);
    expect(() => solver.setTheta([1, 2])).toThrow(RangeError);
    expect(solver.goal.position).toEqual(goal.position);
    expect(Array.from(solver.theta)).toEqual(home);
  });

  it('λ = 0 exactly at a singularity stays finite thanks to the cut-off (pinv and DLS)', () => {
    const c2 = createChain(presets.planar2().spec);
    for (const method of ['pinv', 'dls'] as const) {
      // θ = 0: the arm lies straight along x; the goal straight out along it and beyond.
      const res = solveIK(
        c2,
        [0, 0],
        { position: [3, 0, 0] },
        { method, lambda: 0, variableDamping: false, trace: true },
      );
      for (const r of res.trace!) {
        for (const x of [...r.theta, ...r.dTheta, ...r.sigma, r.trackingError, r.positionError])
          expect(Number.isNaN(x)).toBe(false);
        for (const x of r.theta) expect(Number.isFinite(x)).toBe(true);
      }
    }
  });

  it('property: every method, any goal (even 1e6 away), any start: no NaN anywhere (fast-check, seed 4242)', () => {
    const seed = 4242;
    console.log(`fast-check seed ${seed}`);
    const c3 = createChain(presets.planar3().spec);
    const finite = fc.double({ min: -1e6, max: 1e6, noNaN: true });
    fc.assert(
      fc.property(
        fc.constantFrom(...IK_METHODS),
        fc.tuple(finite, finite, finite),
        fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 3, maxLength: 3 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (method, position, theta0, lambda, variableDamping) => {
          const res = solveIK(
            c3,
            theta0,
            { position },
            { method, lambda, variableDamping, maxIterations: 30 },
          );
          for (const x of res.theta) expect(Number.isFinite(x)).toBe(true);
          expect(Number.isNaN(res.positionError)).toBe(false);
        },
      ),
      { seed, numRuns: 150 },
    );
  });
});

describe('IKSolver.evaluate', () => {
  it('records the current pose without a step: Θ, iteration and status unchanged', () => {
    const chain = createChain(presets.arm7().spec);
    const solver = new IKSolver(chain, presets.arm7().home);
    solver.setGoal({ position: [0.3, 0.2, 0.6] });
    const before = Array.from(solver.theta);
    const rec = solver.evaluate();
    expect(Array.from(solver.theta)).toEqual(before);
    expect(solver.iterations).toBe(0);
    expect(rec.dThetaNorm).toBe(0);
    expect(rec.positionError).toBeCloseTo(
      Math.hypot(
        ...forwardKinematics(chain, before).position.map((x, i) => x - [0.3, 0.2, 0.6][i]),
      ),
      14,
    );
    // J and σ are the current pose's
    expect(rec.sigma[0]).toBeGreaterThan(0);
    const next = solver.step();
    expect(next.iteration).toBe(0);
    expect(next.dThetaNorm).toBeGreaterThan(0);
  });
});

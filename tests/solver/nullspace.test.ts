/**
 * The null space of the task Jacobian (src/solver/ik/nullSpace.ts) and the nullSpace option:
 *   dΘ = J⁺dX + (I − J⁺J) z,  I − J⁺J = I − Σ_{σ_i > rcond·σ_max} v_i v_iᵀ.
 * (a) the projector is symmetric, idempotent, annihilated by J, and equal to I − pinv(J)·J from
 *     ml-matrix; the solver's step is the primary step plus exactly (I − J⁺J) z, for every method;
 * (b) nullSpace 'home' still converges, and ends nearer θ_home than 'off';
 * (c) nullSpace 'limits' ends farther from the joint limits than 'off';
 * (d) selfMotion keeps E (and with `orientation` the hand's orientation) where it was;
 * (e) bad options throw a RangeError naming the option.
 * Random poses come from mulberry32 with the seed in the test's name.
 */
import { describe, expect, it } from 'vitest';
import { Matrix, pseudoInverse as mlPseudoInverse } from 'ml-matrix';
import {
  type Chain,
  type IKOptions,
  IKSolver,
  IK_METHODS,
  LECTURE_ITERATION,
  createChain,
  forwardKinematics,
  jacobian,
  jointLimitGradient,
  jointLimitObjective,
  jointLimitStepScale,
  numericalRank,
  nullSpaceProjector,
  presets,
  projectNullSpace,
  resolveOptions,
  selfMotion,
  solveIK,
  svd,
  taskJacobian,
  taskRows,
} from '../../src/solver/index.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';
import { maxAbsDiff, toMatrix } from '../helpers/matrix.ts';

const dist = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.hypot(...Array.from(a, (x, i) => x - b[i]));
const mean = (a: number[]) => a.reduce((x, y) => x + y, 0) / a.length;

/** The task Jacobian (task.ts rows) at θ, m×n. */
function taskJ(
  chain: Chain,
  theta: ArrayLike<number>,
  orientation: boolean,
): { J: Float64Array; m: number } {
  const m = taskRows(chain, orientation);
  return { J: taskJacobian(chain, jacobian(chain, theta), m, new Float64Array(m * chain.n)), m };
}

/** The smallest distance of any limited joint from its nearer limit, as a fraction of its range. */
function limitMargin(chain: Chain, theta: ArrayLike<number>): number {
  let best = Infinity;
  for (let j = 0; j < chain.n; j++) {
    const range = chain.upper[j] - chain.lower[j];
    if (!(range < Infinity)) continue;
    best = Math.min(best, (theta[j] - chain.lower[j]) / range, (chain.upper[j] - theta[j]) / range);
  }
  return best;
}

describe('(a) the null-space projector I − J⁺J', () => {
  const CASES: [string, boolean, number][] = [
    ['planar3', false, 1],
    ['arm7', false, 4],
    ['arm7', true, 1],
  ];
  it.each(CASES)(
    '%s (orientation rows: %s; null space of dimension %i): symmetric, idempotent, J·P = 0 to 1e-12, and I − pinv(J)·J from ml-matrix, on 50 random poses (seed 41)',
    (name, orientation, nullity) => {
      const chain = createChain(presets[name as 'arm7']().spec),
        n = chain.n;
      const rand = mulberry32(41);
      let worstIdem = 0,
        worstJP = 0,
        worstRef = 0,
        worstSym = 0,
        worstApply = 0;
      for (let t = 0; t < 50; t++) {
        const theta = randomTheta(rand, chain.lower, chain.upper);
        const { J, m } = taskJ(chain, theta, orientation);
        const f = svd(J, m, n);
        const rank = numericalRank(f.S, f.k);
        expect(n - rank).toBe(nullity);
        const P = toMatrix(nullSpaceProjector(new Float64Array(n * n), f.V, n, f.k, rank), n, n);
        const Jm = toMatrix(J, m, n);
        worstIdem = Math.max(worstIdem, maxAbsDiff(P.mmul(P), P));
        worstSym = Math.max(worstSym, maxAbsDiff(P, P.transpose()));
        worstJP = Math.max(worstJP, maxAbsDiff(Jm.mmul(P), Matrix.zeros(m, n)));
        // the independent reference: I − J⁺J with ml-matrix's pseudoinverse
        const ref = Matrix.eye(n, n).sub(mlPseudoInverse(Jm).mmul(Jm));
        worstRef = Math.max(worstRef, maxAbsDiff(P, ref));
        // projectNullSpace(z) = P z, also in place
        const z = Float64Array.from({ length: n }, () => rand() * 2 - 1);
        const Pz = P.mmul(Matrix.columnVector(Array.from(z)));
        const out = projectNullSpace(new Float64Array(n), f.V, n, f.k, rank, z);
        projectNullSpace(z, f.V, n, f.k, rank, z);
        for (let j = 0; j < n; j++)
          worstApply = Math.max(
            worstApply,
            Math.abs(out[j] - Pz.get(j, 0)),
            Math.abs(z[j] - out[j]),
          );
      }
      console.log(
        `${name}${orientation ? ' pose' : ''}: max |P² − P| ${worstIdem.toExponential(1)}, |J·P| ${worstJP.toExponential(1)}, |P − Pᵀ| ${worstSym.toExponential(1)}, |P − (I − pinv(J)J)|(ml-matrix) ${worstRef.toExponential(1)}, |project − P z| ${worstApply.toExponential(1)}`,
      );
      expect(worstIdem).toBeLessThan(1e-12);
      expect(worstJP).toBeLessThan(1e-12);
      expect(worstSym).toBeLessThan(1e-12);
      expect(worstRef).toBeLessThan(1e-10);
      expect(worstApply).toBeLessThan(1e-12);
    },
  );

  it('rank-deficient J: a direction below the cut-off counts as null (planar3 stretched out, seed-free)', () => {
    const chain = createChain(presets.planar3().spec),
      n = 3;
    const { J, m } = taskJ(chain, [0.3, 0, 0], false);
    const f = svd(J, m, n);
    const rank = numericalRank(f.S, f.k);
    expect(rank).toBe(1);
    const P = toMatrix(nullSpaceProjector(new Float64Array(n * n), f.V, n, f.k, rank), n, n);
    expect(maxAbsDiff(P.mmul(P), P)).toBeLessThan(1e-12);
    expect(P.trace()).toBeCloseTo(2, 12);
  });

  it.each(IK_METHODS)(
    "%s: the step with nullSpace 'home' is the step without it plus exactly (I − J⁺J) z (planar3, the lecture’s iteration, 20 poses, seed 43)",
    (method) => {
      const p = presets.planar3(),
        chain = createChain(p.spec),
        n = chain.n;
      const rand = mulberry32(43);
      const home = [0.1, -0.4, 1.2],
        k = 0.3;
      for (let t = 0; t < 20; t++) {
        const theta = randomTheta(rand, chain.lower, chain.upper);
        const goal = {
          position: forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position,
        };
        const base = { ...LECTURE_ITERATION, method };
        const off = new IKSolver(chain, theta, base).setGoal(goal).step();
        const dOff = off.dTheta.slice();
        const on = new IKSolver(chain, theta, {
          ...base,
          nullSpace: 'home',
          nullSpaceTarget: home,
          nullSpaceGain: k,
        })
          .setGoal(goal)
          .step();
        // the reference (I − pinv(J)J) z with ml-matrix, J the iteration's own task J
        const Jm = toMatrix(on.J, on.m, n);
        const P = Matrix.eye(n, n).sub(mlPseudoInverse(Jm).mmul(Jm));
        const Pz = P.mmul(Matrix.columnVector(home.map((h, j) => k * (h - theta[j]))));
        for (let j = 0; j < n; j++) expect(on.dTheta[j] - dOff[j]).toBeCloseTo(Pz.get(j, 0), 10);
        expect(on.nullSpaceStep).toBeCloseTo(Pz.norm('frobenius'), 10);
        expect(off.nullSpaceStep).toBe(0);
      }
    },
  );

  it("'limits': z = −k ρ ∇H, ρ = min_j (max_j − min_j)², ∇H the gradient of H (arm7, central differences, 20 poses, seed 47)", () => {
    const chain = createChain(presets.arm7().spec),
      n = chain.n;
    const rand = mulberry32(47);
    const ranges = Array.from({ length: n }, (_, j) => chain.upper[j] - chain.lower[j]);
    expect(jointLimitStepScale(chain)).toBeCloseTo(Math.min(...ranges) ** 2, 12);
    expect(jointLimitStepScale(createChain(presets.planar3().spec))).toBe(0); // no limits: no objective
    for (let t = 0; t < 20; t++) {
      const theta = randomTheta(rand, chain.lower, chain.upper);
      const g = jointLimitGradient(new Float64Array(n), chain, theta);
      for (let j = 0; j < n; j++) {
        const h = 1e-6,
          a = theta.slice(),
          b = theta.slice();
        a[j] += h;
        b[j] -= h;
        expect(g[j]).toBeCloseTo(
          (jointLimitObjective(chain, a) - jointLimitObjective(chain, b)) / (2 * h),
          8,
        );
      }
    }
  });
});

/** Solve every goal with `off` and with `on`; the fractions and means the tests compare. */
function compare(
  name: 'planar3' | 'arm7',
  seed: number,
  count: number,
  extra: IKOptions,
  on: IKOptions,
) {
  const p = presets[name](),
    chain = createChain(p.spec);
  const rand = mulberry32(seed);
  const rows: { off: ReturnType<typeof solveIK>; on: ReturnType<typeof solveIK> }[] = [];
  for (let t = 0; t < count; t++) {
    const goal = {
      position: forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position,
    };
    rows.push({
      off: solveIK(chain, p.home, goal, extra),
      on: solveIK(chain, p.home, goal, { ...extra, ...on, nullSpaceTarget: p.home }),
    });
  }
  return { chain, home: p.home, rows };
}

describe("(b) nullSpace 'home': converges as off does, and ends nearer θ_home", () => {
  const CASES: [string, 'planar3' | 'arm7', IKOptions, number][] = [
    ['planar3, defaults', 'planar3', {}, 0.95],
    ['arm7, defaults', 'arm7', {}, 0.9],
    ['arm7, the lecture’s DLS', 'arm7', LECTURE_ITERATION, 0.9],
  ];
  it.each(CASES)(
    '%s: 100 goals from forward kinematics of random poses (seed 11), start and θ_home = the preset’s home',
    (label, name, extra, closerAtLeast) => {
      const { chain, home, rows } = compare(name, 11, 100, extra, { nullSpace: 'home' });
      const conv = (k: 'on' | 'off') => rows.filter((r) => r[k].status === 'converged').length;
      const both = rows.filter((r) => r.on.status === 'converged' && r.off.status === 'converged');
      const closer =
        both.filter((r) => dist(r.on.theta, home) < dist(r.off.theta, home)).length / both.length;
      const it = (k: 'on' | 'off') => mean(rows.map((r) => r[k].iterations));
      const d = (k: 'on' | 'off') => mean(both.map((r) => dist(r[k].theta, home)));
      console.log(
        `${label}: converged off ${conv('off')}/100, home ${conv('on')}/100; mean iterations off ${it('off').toFixed(1)}, home ${it('on').toFixed(1)}; ` +
          `‖θ − θ_home‖ smaller with 'home' in ${(100 * closer).toFixed(0)} % of the ${both.length} goals both solved (mean ${d('off').toFixed(3)} → ${d('on').toFixed(3)})`,
      );
      expect(conv('on')).toBeGreaterThanOrEqual(conv('off') - 5);
      for (const r of rows) {
        if (r.on.status !== 'converged') continue;
        expect(r.on.positionError).toBeLessThan(resolveOptions(chain).tolerance);
        const E = forwardKinematics(chain, r.on.theta).position,
          G = forwardKinematics(chain, r.off.theta).position;
        expect(dist(E, G)).toBeLessThan(1e-6); // the same goal, reached
      }
      expect(closer).toBeGreaterThanOrEqual(closerAtLeast);
      expect(d('on')).toBeLessThan(d('off'));
    },
  );

  it("'off' (and orientationWeight 1) is today’s iteration, bit for bit (arm7, 20 goals, seed 13)", () => {
    const p = presets.arm7(),
      chain = createChain(p.spec);
    const rand = mulberry32(13);
    for (let t = 0; t < 20; t++) {
      const fk = forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper));
      const goal =
        t % 2 ? { position: fk.position, orientation: fk.orientation } : { position: fk.position };
      const a = solveIK(chain, p.home, goal),
        b = solveIK(chain, p.home, goal, {
          nullSpace: 'off',
          nullSpaceGain: 3,
          orientationWeight: 1,
        });
      expect(Array.from(b.theta)).toEqual(Array.from(a.theta));
      expect(b.iterations).toBe(a.iterations);
    }
  });
});

describe("(c) nullSpace 'limits': ends farther from the joint limits", () => {
  it.each([
    ['defaults', {}],
    ['the lecture’s DLS', LECTURE_ITERATION],
  ] as [string, IKOptions][])(
    'arm7, %s: 100 goals from forward kinematics of random poses (seed 17)',
    (label, extra) => {
      const { chain, rows } = compare('arm7', 17, 100, extra, { nullSpace: 'limits' });
      const conv = (k: 'on' | 'off') => rows.filter((r) => r[k].status === 'converged').length;
      const both = rows.filter((r) => r.on.status === 'converged' && r.off.status === 'converged');
      const H = (k: 'on' | 'off') => mean(both.map((r) => jointLimitObjective(chain, r[k].theta)));
      const margin = (k: 'on' | 'off') => mean(both.map((r) => limitMargin(chain, r[k].theta)));
      const lower =
        both.filter(
          (r) => jointLimitObjective(chain, r.on.theta) < jointLimitObjective(chain, r.off.theta),
        ).length / both.length;
      console.log(
        `arm7, ${label}: converged off ${conv('off')}/100, limits ${conv('on')}/100; over the ${both.length} both solved: mean H ${H('off').toFixed(4)} → ${H('on').toFixed(4)}, ` +
          `H lower in ${(100 * lower).toFixed(0)} %; mean smallest margin to a limit (fraction of the range) ${margin('off').toFixed(3)} → ${margin('on').toFixed(3)}`,
      );
      expect(conv('on')).toBeGreaterThanOrEqual(conv('off') - 5);
      expect(H('on')).toBeLessThan(H('off'));
      expect(margin('on')).toBeGreaterThan(margin('off'));
      expect(lower).toBeGreaterThan(0.75);
    },
  );

  // (An iteration whose limit loop locks a joint may exceed maxJointStep, with nullSpace 'off' as
  // much as on: the locked joints' moves to their limits come on top of the free joints' capped
  // step. So the trust region is checked on the iterations that lock none.)
  it.each(IK_METHODS)(
    '%s with nullSpace on: ‖dΘ‖ ≤ maxJointStep when no joint is locked, and Θ within the limits, at every iteration (arm7, 15 goals, seed 19)',
    (method) => {
      const p = presets.arm7(),
        chain = createChain(p.spec);
      const rand = mulberry32(19);
      for (let t = 0; t < 15; t++) {
        const goal = {
          position: forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position,
        };
        for (const nullSpace of ['home', 'limits', 'manipulability'] as const) {
          const res = solveIK(chain, p.home, goal, {
            method,
            nullSpace,
            nullSpaceGain: 1,
            maxJointStep: 0.3,
            trace: true,
            maxIterations: 200,
          });
          let moved = 0;
          for (const r of res.trace!) {
            if (r.lockedJoints === 0) expect(r.dThetaNorm).toBeLessThanOrEqual(0.3 * (1 + 1e-12));
            for (let j = 0; j < chain.n; j++) {
              expect(r.theta[j]).toBeGreaterThanOrEqual(chain.lower[j]);
              expect(r.theta[j]).toBeLessThanOrEqual(chain.upper[j]);
            }
            moved = Math.max(moved, r.nullSpaceStep);
          }
          expect(moved).toBeGreaterThan(0);
        }
      }
    },
  );
});

describe('(d) selfMotion: Θ moves through the null space and E stays put', () => {
  const CASES: [string, 'planar3' | 'arm7', boolean, boolean][] = [
    ['planar3 (1-D null space)', 'planar3', false, false],
    ['arm7 with the orientation held (1-D: the elbow swivel)', 'arm7', true, false],
    ['arm7, position only (4-D), a random preferred direction', 'arm7', false, true],
  ];
  it.each(CASES)(
    '%s: 20 random poses (seed 23), ds = 0.3 and −0.5; drift < 1e-9 × reach',
    (label, name, orientation, withDirection) => {
      const chain = createChain(presets[name]().spec),
        n = chain.n;
      const rand = mulberry32(23);
      let worst = 0,
        worstOri = 0,
        worstLength = 0,
        leastMove = Infinity;
      for (let t = 0; t < 20; t++) {
        const theta = randomTheta(rand, chain.lower, chain.upper);
        const direction = withDirection
          ? Array.from({ length: n }, () => rand() * 2 - 1)
          : undefined;
        for (const ds of [0.3, -0.5]) {
          const r = selfMotion(chain, theta, ds, { orientation, direction });
          expect(r.substeps).toBe(Math.ceil(Math.abs(ds) / 0.01));
          // E (and the orientation) where they were, recomputed from the returned Θ
          const a = forwardKinematics(chain, theta),
            b = forwardKinematics(chain, r.theta);
          const drift = dist(a.position, b.position);
          worst = Math.max(worst, drift / chain.reach, r.drift / chain.reach);
          if (orientation) {
            const dot = Math.abs(a.orientation.reduce((s, x, i) => s + x * b.orientation[i], 0));
            worstOri = Math.max(worstOri, 2 * Math.acos(Math.min(1, dot)), r.orientationDrift);
          }
          // Θ moved by about |ds|: the path length is |ds|, and the chord a good part of it
          worstLength = Math.max(worstLength, Math.abs(r.length - Math.abs(ds)) / Math.abs(ds));
          leastMove = Math.min(leastMove, dist(r.theta, theta) / Math.abs(ds));
          expect(r.nullity).toBe(n - taskRows(chain, orientation));
        }
      }
      console.log(
        `${label}: worst drift ${worst.toExponential(1)} × reach, orientation ${worstOri.toExponential(1)} rad; path length within ${(100 * worstLength).toFixed(2)} % of |ds|; ‖ΔΘ‖ ≥ ${leastMove.toFixed(3)} |ds|`,
      );
      expect(worst).toBeLessThan(1e-9);
      expect(worstOri).toBeLessThan(1e-8); // (acos near 1 resolves only ~1e-8 rad; r.orientationDrift is the rotation vector's norm)
      expect(worstLength).toBeLessThan(0.01);
      expect(leastMove).toBeGreaterThan(0.5);
    },
  );

  it('the default direction: positive along joint 1 at the start, continued across calls (arm7 swivel, seed 29)', () => {
    const chain = createChain(presets.arm7().spec);
    const rand = mulberry32(29);
    const theta = randomTheta(rand, chain.lower, chain.upper);
    const first = selfMotion(chain, theta, 0.01, { orientation: true });
    expect(first.theta[0] - theta[0]).toBeGreaterThan(0);
    // two walks of 0.2 chained through `previous` take the substeps of one walk of 0.4
    const whole = selfMotion(chain, theta, 0.4, { orientation: true });
    const half = selfMotion(chain, theta, 0.2, { orientation: true });
    const rest = selfMotion(chain, half.theta, 0.2, {
      orientation: true,
      previous: half.direction,
    });
    expect(dist(rest.theta, whole.theta)).toBeLessThan(1e-12);
    // and back: −ds retraces the path
    const back = selfMotion(chain, whole.theta, -0.4, {
      orientation: true,
      previous: whole.direction,
    });
    expect(dist(back.theta, theta)).toBeLessThan(1e-3);
  });

  it('no redundancy, no motion: puma6 with its orientation held, planar2 (rank n)', () => {
    for (const [name, orientation] of [
      ['puma6', true],
      ['planar2', false],
    ] as const) {
      const p = presets[name](),
        chain = createChain(p.spec);
      const r = selfMotion(chain, p.home, 0.5, { orientation });
      expect(r.nullity).toBe(0);
      expect(r.substeps).toBe(0);
      expect(Array.from(r.theta)).toEqual(p.home);
    }
  });

  it('bad arguments throw RangeErrors; a zero direction counts as none', () => {
    const chain = createChain(presets.arm7().spec),
      home = presets.arm7().home;
    expect(() => selfMotion(chain, home, NaN)).toThrow(RangeError);
    expect(() => selfMotion(chain, [0, 1], 0.1)).toThrow(RangeError);
    expect(() => selfMotion(chain, home, 0.1, { direction: [1, 2] })).toThrow(/opts\.direction/);
    // a zero direction (what a walk that could not move returns) counts as none
    expect(
      Array.from(selfMotion(chain, home, 0.1, { direction: new Array(7).fill(0) }).theta),
    ).toEqual(Array.from(selfMotion(chain, home, 0.1).theta));
    expect(() => selfMotion(chain, home, 0.1, { substeps: 0 })).toThrow(/opts\.substeps/);
    expect(() => selfMotion(chain, home, 0.1, {}, new Float64Array(3))).toThrow(/out/);
  });
});

describe('(e) bad options throw a RangeError naming the option', () => {
  const chain = createChain(presets.arm7().spec),
    home = presets.arm7().home;
  const BAD: [string, IKOptions][] = [
    ['nullSpace', { nullSpace: 'elbow-up' as never }],
    ['nullSpaceGain', { nullSpaceGain: -0.1 }],
    ['nullSpaceGain', { nullSpaceGain: NaN }],
    ['nullSpaceGain', { nullSpaceGain: Infinity }],
    ['nullSpaceTarget', { nullSpaceTarget: [0, 0, 0] }],
    ['nullSpaceTarget', { nullSpaceTarget: [0, 0, 0, 0, 0, 0, NaN] }],
    ['nullSpaceTarget', { nullSpaceTarget: 'home' as never }],
  ];
  it.each(BAD)('options.%s: %j', (name, o) => {
    const re = new RegExp(`options\\.${name}`);
    expect(() => resolveOptions(chain, o)).toThrow(RangeError);
    expect(() => resolveOptions(chain, o)).toThrow(re);
    expect(() => new IKSolver(chain, home, o)).toThrow(re);
    expect(() => new IKSolver(chain, home).setOptions(o)).toThrow(re);
  });

  it('the defaults: off, k = 0.5, θ_home = 0 (a copy of the target given)', () => {
    const r = resolveOptions(chain);
    expect(r.nullSpace).toBe('off');
    expect(r.nullSpaceGain).toBe(0.5);
    expect(Array.from(r.nullSpaceTarget)).toEqual(new Array(7).fill(0));
    const target = [...home];
    const given = resolveOptions(chain, { nullSpace: 'home', nullSpaceTarget: target });
    target[0] = 9;
    expect(given.nullSpaceTarget[0]).toBe(home[0]);
    expect(resolveOptions(chain, { nullSpaceGain: 0 }).nullSpaceGain).toBe(0);
  });
});

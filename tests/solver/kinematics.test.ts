import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { type Chain, ChainSpecError, createChain } from '../../src/solver/chain.ts';
import { forwardKinematics, jacobian } from '../../src/solver/kinematics.ts';
import { presets } from '../../src/solver/presets.ts';
import type { ChainSpec, JointSpec, Vec3 } from '../../src/solver/types.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';
import { maxAbsDiff } from '../helpers/matrix.ts';
import {
  apply,
  column,
  cross,
  finiteDifferenceJacobian,
  fromColumnMajor,
  position,
  referenceFK,
  rotation,
  vdiff,
} from '../helpers/referenceFK.ts';

/** Max deviation of the analytic Jacobian from finite differences, over all columns, in chain-scale units. */
function finiteDifferenceError(chain: Chain, theta: number[]): { linear: number; angular: number } {
  const J = jacobian(chain, theta);
  const fd = finiteDifferenceJacobian(chain, theta);
  let linear = 0,
    angular = 0;
  fd.forEach((col, j) => {
    const a = column(J, chain.n, j);
    linear = Math.max(linear, vdiff(a.slice(0, 3), col.slice(0, 3)));
    angular = Math.max(angular, vdiff(a.slice(3), col.slice(3)));
  });
  return { linear: linear / Math.max(chain.scale, 1), angular };
}

// ---------------------------------------------------------------------------------------------
// The chains under test
// ---------------------------------------------------------------------------------------------

/** Prismatic joints, rpy origins, a rotated base and tool, an unnormalized axis and one without limits. */
const PRISMATIC: ChainSpec = {
  name: 'prismatic-mix',
  base: { xyz: [0.2, -0.1, 0.4], rpy: [0.3, -0.2, 0.9] },
  joints: [
    { type: 'prismatic', axis: [0, 0, 1], limits: [-0.3, 0.5] },
    { axis: [0, 1, 0], origin: { xyz: [0.1, 0, 0.3], rpy: [0.4, 0, -0.6] } },
    {
      type: 'prismatic',
      axis: [1, 2, -0.5],
      origin: { xyz: [0.5, 0, 0], rpy: [0, 0.7, 0] },
      limits: [-0.2, 0.2],
    },
    { axis: [1, 0, 1], origin: { xyz: [0, 0.2, 0.1], rpy: [-1.1, 0.3, 2.0] } },
    { type: 'prismatic', axis: [0, -1, 0], origin: { rpy: [0.5, 0.5, 0.5] } },
    { axis: [0, 0, 1], origin: { xyz: [0.15, 0, 0] } },
  ],
  tool: { xyz: [0.05, 0.02, 0.1], rpy: [0.1, 0.2, 0.3] },
};

const CHAINS: [string, ChainSpec][] = [
  ['planar2', presets.planar2().spec],
  ['planar3', presets.planar3().spec],
  ['lamp', presets.lamp().spec],
  ['arm7', presets.arm7().spec],
  ['puma6', presets.puma6().spec],
  ['snake(10)', presets.snake(10).spec],
  ['prismatic-mix', PRISMATIC],
];

// ---------------------------------------------------------------------------------------------

describe('forwardKinematics vs the independent ml-matrix product', () => {
  it.each(CHAINS)(
    '%s: every frame T_j and the end frame, at random poses (seed 31)',
    (_name, spec) => {
      const chain = createChain(spec);
      const rand = mulberry32(31);
      for (let t = 0; t < 25; t++) {
        const theta = randomTheta(rand, chain.lower, chain.upper);
        const fk = forwardKinematics(chain, theta);
        const ref = referenceFK(chain, theta);
        const tol = 1e-13 * Math.max(chain.scale, 1);
        expect(fk.frames.length).toBe(chain.n);
        fk.frames.forEach((f, j) =>
          expect(maxAbsDiff(fromColumnMajor(f), ref.frames[j])).toBeLessThan(tol),
        );
        expect(maxAbsDiff(fromColumnMajor(fk.endFrame), ref.end)).toBeLessThan(tol);
        expect(vdiff(fk.position, position(ref.end))).toBeLessThan(tol);
      }
    },
  );

  it.each(CHAINS)(
    '%s: the orientation quaternion is unit, w ≥ 0, and rotates vectors as the end frame does (seed 32)',
    (_name, spec) => {
      const chain = createChain(spec);
      const rand = mulberry32(32);
      for (let t = 0; t < 10; t++) {
        const fk = forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper));
        const [x, y, z, w] = fk.orientation;
        expect(Math.hypot(x, y, z, w)).toBeCloseTo(1, 14);
        expect(w).toBeGreaterThanOrEqual(0);
        const v = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
        // q v q* = v + 2w (u × v) + 2 u × (u × v), u = (x, y, z)
        const u = [x, y, z],
          uv = cross(u, v),
          uuv = cross(u, uv);
        const qv = v.map((vi, i) => vi + 2 * w * uv[i] + 2 * uuv[i]);
        expect(vdiff(qv, apply(rotation(fromColumnMajor(fk.endFrame)), v))).toBeLessThan(1e-14);
      }
    },
  );

  it('the returned arrays are fresh copies: changing them does not affect the next call', () => {
    const chain = createChain(presets.arm7().spec);
    const a = forwardKinematics(chain, presets.arm7().home);
    const keep = Array.from(a.endFrame);
    a.endFrame.fill(0);
    a.frames[0].fill(0);
    expect(Array.from(forwardKinematics(chain, presets.arm7().home).endFrame)).toEqual(keep);
  });
});

describe('jacobian: the lecture’s columns, from the independent frames', () => {
  it.each(CHAINS)(
    '%s: revolute top = u_j × (P_n − P_j), bottom = u_j; prismatic top = u_j, bottom = 0 (seed 41)',
    (_name, spec) => {
      const chain = createChain(spec);
      const rand = mulberry32(41);
      for (let t = 0; t < 20; t++) {
        const theta = randomTheta(rand, chain.lower, chain.upper);
        const J = jacobian(chain, theta);
        const ref = referenceFK(chain, theta);
        const Pn = position(ref.end);
        chain.spec.joints.forEach((joint, j) => {
          // u_j = T_j z_j: the joint axis carried to world by T_j's rotation
          const u = apply(rotation(ref.frames[j]), joint.axis);
          const Pj = position(ref.frames[j]);
          const expected =
            joint.type === 'prismatic'
              ? [...u, 0, 0, 0]
              : [
                  ...cross(
                    u,
                    Pn.map((p, k) => p - Pj[k]),
                  ),
                  ...u,
                ];
          expect(vdiff(column(J, chain.n, j), expected)).toBeLessThan(
            1e-13 * Math.max(chain.scale, 1),
          );
        });
      }
    },
  );

  it.each(CHAINS)(
    '%s: the frames T_j carry the local axis to u_j (for hinges about local z, T_j’s z-column is u_j; seed 42)',
    (_name, spec) => {
      const chain = createChain(spec);
      const theta = randomTheta(mulberry32(42), chain.lower, chain.upper);
      const { frames } = forwardKinematics(chain, theta);
      const J = jacobian(chain, theta);
      chain.spec.joints.forEach((joint, j) => {
        const f = frames[j],
          a = joint.axis;
        const Ta = [0, 1, 2].map((r) => f[r] * a[0] + f[4 + r] * a[1] + f[8 + r] * a[2]);
        const col = column(J, chain.n, j);
        expect(vdiff(Ta, joint.type === 'prismatic' ? col.slice(0, 3) : col.slice(3))).toBeLessThan(
          1e-15,
        );
        if (a[0] === 0 && a[1] === 0 && a[2] === 1) expect(vdiff([f[8], f[9], f[10]], Ta)).toBe(0);
      });
    },
  );

  it('planar2 matches the lecture’s 2×2 block: ∂x/∂θ1 = −l1 s1 − l2 s12, ∂x/∂θ2 = −l2 s12, ∂y/∂θ1 = l1 c1 + l2 c12, ∂y/∂θ2 = l2 c12 (seed 43)', () => {
    const chain = createChain(presets.planar2().spec);
    const rand = mulberry32(43);
    for (let t = 0; t < 50; t++) {
      const [t1, t2] = [(rand() * 2 - 1) * Math.PI, (rand() * 2 - 1) * Math.PI];
      const J = jacobian(chain, [t1, t2]);
      const [l1, l2] = [1, 0.7];
      const expected = [
        -l1 * Math.sin(t1) - l2 * Math.sin(t1 + t2),
        -l2 * Math.sin(t1 + t2),
        l1 * Math.cos(t1) + l2 * Math.cos(t1 + t2),
        l2 * Math.cos(t1 + t2),
        0,
        0,
        0,
        0,
        0,
        0,
        1,
        1,
      ];
      expect(vdiff(J, expected)).toBeLessThan(1e-15);
    }
  });
});

describe('jacobian vs central finite differences, h = 1e-6', () => {
  it.each(CHAINS)(
    '%s: linear rows to 1e-8 · scale, angular rows to 1e-8, random poses (seed 51)',
    (_name, spec) => {
      const chain = createChain(spec);
      const rand = mulberry32(51);
      for (let t = 0; t < 10; t++) {
        const { linear, angular } = finiteDifferenceError(
          chain,
          randomTheta(rand, chain.lower, chain.upper),
        );
        expect(linear).toBeLessThan(1e-8);
        expect(angular).toBeLessThan(1e-8);
      }
    },
  );

  it('property: random chains of 1–8 joints (random axes, origins, types), at random θ (fast-check, seed 42)', () => {
    const seed = 42;
    console.log(`fast-check seed ${seed}`);
    const num = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true });
    const vec = (lo: number, hi: number) =>
      fc.tuple(num(lo, hi), num(lo, hi), num(lo, hi)) as fc.Arbitrary<Vec3>;
    const pose = fc.record({ xyz: vec(-1, 1), rpy: vec(-Math.PI, Math.PI) });
    const joint: fc.Arbitrary<JointSpec> = fc.record({
      type: fc.constantFrom('revolute' as const, 'prismatic' as const),
      axis: vec(-1, 1).filter((a) => Math.hypot(a[0], a[1], a[2]) > 1e-3),
      origin: pose,
    });
    const chainSpec = fc.record({
      base: pose,
      joints: fc.array(joint, { minLength: 1, maxLength: 8 }),
      tool: pose,
    });
    fc.assert(
      fc.property(
        chainSpec,
        fc.array(num(-Math.PI, Math.PI), { minLength: 8, maxLength: 8 }),
        (spec, q) => {
          // a spec outside the supported range (chain.ts: fixed lengths summing to 0 < s < 10⁻⁶, as
          // fast-check's exponent-spread doubles make half the time) is refused at load; fc.pre
          // draws another, so that the 200 runs are 200 chains within the range
          let chain: Chain | null = null;
          try {
            chain = createChain(spec);
          } catch (e) {
            if (!(e instanceof ChainSpecError)) throw e;
          }
          fc.pre(chain !== null);
          const { linear, angular } = finiteDifferenceError(chain, q.slice(0, chain.n));
          return linear < 1e-8 && angular < 1e-8;
        },
      ),
      { seed, numRuns: 200 },
    );
  });
});

describe('bad θ and output buffers', () => {
  const chain = createChain(presets.puma6().spec);
  it.each([
    ['forwardKinematics', (th: number[]) => forwardKinematics(chain, th)],
    ['jacobian', (th: number[]) => jacobian(chain, th)],
  ])('%s: wrong length and NaN throw a RangeError naming the count or the index', (_name, f) => {
    expect(() => f([0, 0, 0])).toThrow(RangeError);
    expect(() => f([0, 0, 0])).toThrow(/has 3 entries; the chain "puma6" has 6 joints/);
    expect(() => f([0, 0, 0, 0, 0, 0, 0])).toThrow(/has 7 entries/);
    expect(() => f([0, 0, 0, 0, NaN, 0])).toThrow(RangeError);
    expect(() => f([0, 0, 0, 0, NaN, 0])).toThrow(/θ\[4\] \(joint "q5"\) is NaN/);
    expect(() => f([Infinity, 0, 0, 0, 0, 0])).toThrow(/θ\[0\] /);
  });

  it('jacobian writes into a given buffer (6×n row-major) and refuses one that is too short', () => {
    const theta = presets.puma6().home;
    const out = new Float64Array(40).fill(9);
    expect(jacobian(chain, theta, out)).toBe(out);
    expect(vdiff(out.subarray(0, 36), jacobian(chain, theta))).toBe(0);
    expect(Array.from(out.subarray(36))).toEqual([9, 9, 9, 9]);
    expect(() => jacobian(chain, theta, new Float64Array(35))).toThrow(RangeError);
    expect(() => jacobian(chain, theta, new Float64Array(35))).toThrow(/36 are needed/);
  });
});

/**
 * Regression (issue 9, item 6): the supported range. Any finite spec used to load: links of
 * 10²⁰⁰ gave NaN bounding spheres in the scene (tests/widgets/regression-scale-bounding-spheres),
 * limits of ±10⁹ made the scale 10⁹, and a chain of length 10⁻⁹ far from the origin could never
 * meet its tolerance. Now (chain.ts):
 *   - every length in a spec (base.xyz, origin.xyz, tool.xyz, a prismatic joint's limits) is
 *     within ±10⁷ (SUPPORTED_EXTENT);
 *   - the length scale s (the sum of the fixed link lengths) is 0 or at least 10⁻⁶ (MIN_SCALE);
 *   - the extent ‖base.xyz‖ + ‖joints[0].origin.xyz‖ + s + prismatic travel is at most
 *     10⁷·min(1, s);
 *   - a prismatic joint's value is within ±10⁷·min(1, s);
 * and a spec outside it is refused with a ChainSpecError naming the field.
 * Inside it, the iteration's error floor is about an ulp of the extent X (measured below: the
 * pseudoinverse from near the goal, tolerance 10⁻³⁰⁰, 60 iterations; at most 2 ε·X), the default
 * tolerance 10⁻⁷·min(1, s) is at least 45 ε·X, and reachable goals converge at the corners.
 */
import { describe, expect, it } from 'vitest';
import {
  ChainSpecError,
  EPS,
  IKSolver,
  LECTURE_ITERATION,
  createChain,
  defaultTolerance,
  forwardKinematics,
  presets,
  solveIK,
  type ChainSpec,
  type Vec3,
} from '../../src/solver/index.ts';
import { MIN_SCALE, SUPPORTED_EXTENT } from '../../src/solver/chain.ts';

const z: Vec3 = [0, 0, 1];
/** arm7 with its lengths × f, its base at (X, 0, 0). */
function arm7(f: number, X: number): ChainSpec {
  const a = presets.arm7().spec;
  return {
    ...a,
    base: { xyz: [X, 0, 0] },
    joints: a.joints.map((j) => ({
      ...j,
      origin: { xyz: j.origin!.xyz!.map((v) => v * f) as Vec3 },
    })),
    tool: { xyz: a.tool!.xyz!.map((v) => v * f) as Vec3 },
  };
}
/** snake(n) with its lengths × f, its base at X along (1, 1, 1)/√3. */
function snake(n: number, f: number, X: number): ChainSpec {
  const s = presets.snake(n).spec,
    c = X / Math.sqrt(3);
  return {
    ...s,
    base: { xyz: [c, c, c] },
    joints: s.joints.map((j) => ({
      ...j,
      origin: { xyz: (j.origin?.xyz ?? [0, 0, 0]).map((v) => v * f) as Vec3 },
    })),
    tool: { xyz: (s.tool?.xyz ?? [0, 0, 0]).map((v) => v * f) as Vec3 },
  };
}

function refusal(spec: unknown): ChainSpecError {
  try {
    createChain(spec);
  } catch (e) {
    if (e instanceof ChainSpecError) return e;
    throw e;
  }
  throw new Error('the spec loaded');
}

describe('regression: the supported range of lengths (issue 9, item 6)', () => {
  it('the constants: 10⁻⁶ and 10⁷', () => {
    expect(MIN_SCALE).toBe(1e-6);
    expect(SUPPORTED_EXTENT).toBe(1e7);
  });

  it('links of 10²⁰⁰, limits of ±10⁹, a base 2·10⁷ out: refused, naming the field', () => {
    const big = refusal({
      joints: [{ axis: z }, { axis: [0, 1, 0], origin: { xyz: [0, 0, 1e200] } }],
      tool: { xyz: [1e200, 0, 0] },
    });
    expect(big.path).toBe('joints[1].origin.xyz[2]');
    expect(big.message).toBe(
      'joints[1].origin.xyz[2] must be within ±1e7 length units, the supported range (got 1e+200)',
    );
    const travel = refusal({
      joints: [
        { axis: z },
        { type: 'prismatic', axis: [1, 0, 0], origin: { xyz: [1, 0, 0] }, limits: [-1e9, 1e9] },
      ],
    });
    expect(travel.path).toBe('joints[1].limits[0]');
    expect(
      refusal({ base: { xyz: [2e7, 0, 0] }, joints: [{ axis: z }], tool: { xyz: [1, 0, 0] } }).path,
    ).toBe('base.xyz[0]');
    // a revolute joint's limits are angles: not lengths
    expect(
      createChain({ joints: [{ axis: z, limits: [-1e9, 1e9] }], tool: { xyz: [1, 0, 0] } }).n,
    ).toBe(1);
  });

  it('a scale below 10⁻⁶ is refused; no fixed lengths at all is scale 1', () => {
    const e = refusal({
      joints: [{ axis: z }, { axis: z, origin: { xyz: [1e-9, 0, 0] } }],
      tool: { xyz: [1e-9, 0, 0] },
    });
    expect(e.message).toMatch(
      /^the chain's length scale s = .* is 2e-9; the supported range is s ≥ 1e-6 \(or s = 0: no fixed lengths at all\)$/,
    );
    expect(
      createChain({ joints: [{ axis: z }, { axis: z, origin: { xyz: [1e-6, 0, 0] } }] }).scale,
    ).toBe(1e-6);
    expect(createChain({ joints: [{ axis: z }] }).scale).toBe(1);
  });

  it('the extent: at most 10⁷·min(1, s) from the world origin, and the message names the largest part', () => {
    // s = 1e-3: the chain may extend 10⁴
    expect(createChain(arm7(1e-3 / 1.096, 9.999e3)).extent).toBeLessThanOrEqual(1e4);
    const e = refusal(arm7(1e-3 / 1.096, 1.001e4));
    expect(e.message).toMatch(
      /^base\.xyz put the chain out of the supported range: its extent .* is 10010, and a chain of scale s = 0\.001 may extend at most 1e7·min\(1, s\) = 10000 from the world origin$/,
    );
    // travel counts: s = 2, limits ±(10⁷ − 2) load, ±10⁷ do not
    const slide = (L: number) => ({
      joints: [
        { axis: z },
        { type: 'prismatic', axis: [1, 0, 0], origin: { xyz: [1, 0, 0] }, limits: [-L, L] },
      ],
      tool: { xyz: [1, 0, 0] },
    });
    expect(createChain(slide(1e7 - 2)).reach).toBe(1e7);
    expect(refusal(slide(1e7)).message).toMatch(
      /^joints\[1\]\.limits put the chain out of the supported range/,
    );
    // links alone
    expect(
      refusal({
        joints: [{ axis: z }, { axis: z, origin: { xyz: [6e6, 0, 0] } }],
        tool: { xyz: [6e6, 0, 0] },
      }).message,
    ).toMatch(
      /^the link lengths \(joints\[j\]\.origin\.xyz, tool\.xyz\) put the chain out of the supported range/,
    );
  });

  it('a prismatic joint’s value must be within ±10⁷·min(1, s): a RangeError naming the joint', () => {
    const chain = createChain({ joints: [{ type: 'prismatic', axis: [1, 0, 0] }] });
    expect(() => forwardKinematics(chain, [1e7])).not.toThrow();
    expect(() => forwardKinematics(chain, [1.0001e7])).toThrow(
      /^θ\[0\] \(joint "j1"\) is 10001000; a prismatic joint's value must lie within ±1e7/,
    );
    expect(() => new IKSolver(chain, [-2e7])).toThrow(RangeError);
  });

  it('the error floor is about an ulp of the extent (≤ 2 ε·X), the default tolerance ≥ 45 ε·X; goals converge at the corners', () => {
    const corners: [string, ChainSpec, number[]][] = [
      ['arm7, s = 1e-6, at the origin', arm7(1e-6 / 1.096, 0), presets.arm7().home],
      ['arm7, s = 1e-6, extent 10', arm7(1e-6 / 1.096, 9.99), presets.arm7().home],
      ['arm7, s = 1e-3, extent 10⁴', arm7(1e-3 / 1.096, 9.99e3), presets.arm7().home],
      ['snake-20, s = 2, extent 10⁷', snake(20, 1, 9.99e6), presets.snake(20).home],
      ['snake-100, s = 2, extent 10⁶', snake(100, 1, 1e6), presets.snake(100).home],
      [
        'slide arm, θ_slide = 9.9·10⁶',
        {
          joints: [
            { axis: z },
            { type: 'prismatic', axis: [1, 0, 0], origin: { xyz: [1, 0, 0] } },
            { axis: z, origin: { xyz: [0.5, 0, 0] } },
          ],
          tool: { xyz: [0.5, 0, 0] },
        },
        [0.3, 9.9e6, 0.2],
      ],
    ];
    for (const [label, spec, th] of corners) {
      const chain = createChain(spec);
      const goal = forwardKinematics(chain, th).position;
      const X = Math.max(chain.extent, Math.hypot(...goal));
      expect(X, label).toBeLessThanOrEqual(SUPPORTED_EXTENT * Math.min(1, chain.scale) * 1.0001);
      // the floor: the pseudoinverse from a start 1 % of s away in E, tolerance far below rounding
      const near = th.map(
        (t, j) => t + (chain.types[j] ? 0.01 * chain.scale : (0.01 * chain.scale) / X),
      );
      const probe = new IKSolver(chain, near, {
        method: 'pinv',
        tolerance: 1e-300,
        maxIterations: 60,
        restarts: 0,
        monotone: false,
      }).setGoal({ position: goal });
      let floor = Infinity;
      for (let i = 0; i < 60; i++) {
        const r = probe.step();
        floor = Math.min(floor, r.positionError);
        if (r.status !== 'running') break;
      }
      expect(floor, label).toBeLessThanOrEqual(2 * EPS * X);
      // the tolerance is at least 45 roundings ε·X (by the range's bound X ≤ 10⁷·min(1, s))
      expect(defaultTolerance(chain) / (EPS * X), label).toBeGreaterThanOrEqual(45 * 0.999);
      // and a goal 0.3·s away in E converges, with the defaults and with the lecture's DLS
      const start = th.map(
        (t, j) => t + (chain.types[j] ? 0.3 * chain.scale : (0.3 * chain.scale) / X),
      );
      for (const options of [{}, LECTURE_ITERATION]) {
        const res = solveIK(chain, start, { position: goal }, { ...options, maxIterations: 2000 });
        expect(
          res.status,
          `${label}, ${options === LECTURE_ITERATION ? 'lecture' : 'defaults'}`,
        ).toBe('converged');
      }
    }
  });
});

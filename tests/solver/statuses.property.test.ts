/**
 * Statuses that never lie, as properties over random chains (fast-check; seeds in the names):
 * - 'unreachable' is never said of a goal that a pose within the limits reaches (the goals are
 *   forward kinematics of random poses within the limits), for any method and option set;
 *   about 2 % of such goals on random 5-joint chains used to get it;
 * - every goal beyond the chain's greatest reach from P₁ ends 'unreachable', for any method;
 * - 'stalled' always names a cause, and 'joint-limit' only when a joint is at a limit.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  ChainSpecError,
  IK_METHODS,
  LECTURE_ITERATION,
  createChain,
  distanceFromAnchor,
  forwardKinematics,
  reachBounds,
  solveIK,
  type Chain,
  type ChainSpec,
  type JointSpec,
  type Vec3,
} from '../../src/solver/index.ts';

/** The chain, or null for a spec outside the supported range (chain.ts: fixed lengths summing to 0 < s < 10⁻⁶). */
function supportedChain(spec: ChainSpec): Chain | null {
  try {
    return createChain(spec);
  } catch (e) {
    if (e instanceof ChainSpecError) return null;
    throw e;
  }
}

const num = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true });
const vec = (lo: number, hi: number) =>
  fc.tuple(num(lo, hi), num(lo, hi), num(lo, hi)) as fc.Arbitrary<Vec3>;
/** A random spatial chain of 5 revolute joints (random axes and offsets, some with limits). */
const chainSpec: fc.Arbitrary<ChainSpec> = fc.record({
  joints: fc.array(
    fc
      .record({
        axis: vec(-1, 1).filter((a) => Math.hypot(a[0], a[1], a[2]) > 0.1),
        origin: fc.record({ xyz: vec(-0.6, 0.6) }),
        limits: fc.option(fc.tuple(num(-2.5, -0.3), num(0.3, 2.5)), { nil: undefined }),
      })
      .map((j) => (j.limits ? j : { axis: j.axis, origin: j.origin }) as JointSpec),
    { minLength: 5, maxLength: 5 },
  ),
  tool: fc.record({ xyz: vec(-0.5, 0.5) }),
});
const unit = fc.tuple(num(0, 1), num(0, 1), num(0, 1), num(0, 1), num(0, 1));
const METHOD_AND_OPTIONS = IK_METHODS.flatMap((method) => [
  { method, label: `${method}, lecture`, options: { ...LECTURE_ITERATION, method } },
  { method, label: `${method}, safeguards`, options: { method } },
]);

describe('statuses over random 5-joint chains', () => {
  it('property: a goal some pose within the limits reaches is never called unreachable (fast-check, seed 5151)', () => {
    const seed = 5151;
    console.log(`fast-check seed ${seed}`);
    fc.assert(
      fc.property(
        chainSpec,
        unit,
        unit,
        fc.integer({ min: 0, max: METHOD_AND_OPTIONS.length - 1 }),
        (spec, a, b, which) => {
          const chain = supportedChain(spec);
          if (!chain || !(chain.linkLength > 0.05)) return true;
          const pick = (t: number[]) =>
            t.map((x, j) => {
              const lo = Number.isFinite(chain.lower[j]) ? chain.lower[j] : -Math.PI,
                hi = Number.isFinite(chain.upper[j]) ? chain.upper[j] : Math.PI;
              return lo + x * (hi - lo);
            });
          const goal = forwardKinematics(chain, pick(a)).position;
          const { options } = METHOD_AND_OPTIONS[which];
          const res = solveIK(
            chain,
            pick(b),
            { position: goal },
            { ...options, maxIterations: 500 },
          );
          if (res.status === 'unreachable')
            throw new Error(
              `'unreachable' for a reached goal ${goal.join(', ')} (${METHOD_AND_OPTIONS[which].label})`,
            );
          if (res.status === 'stalled' && res.stallCause === null)
            throw new Error('stalled with no cause');
          return true;
        },
      ),
      { seed, numRuns: 600 },
    );
  });

  it('property: a goal beyond the greatest reach from P₁ ends unreachable for every method (fast-check, seed 5152)', () => {
    const seed = 5152;
    console.log(`fast-check seed ${seed}`);
    fc.assert(
      fc.property(
        chainSpec,
        vec(-1, 1).filter((u) => Math.hypot(...u) > 0.1),
        num(1.01, 3),
        fc.integer({ min: 0, max: METHOD_AND_OPTIONS.length - 1 }),
        (spec, u, f, which) => {
          const chain = supportedChain(spec);
          if (!chain || !(chain.linkLength > 0.05)) return true;
          const b = reachBounds(chain),
            l = Math.hypot(...u),
            d = f * b.outer;
          const goal = [
            b.anchor[0] + (u[0] / l) * d,
            b.anchor[1] + (u[1] / l) * d,
            b.anchor[2] + (u[2] / l) * d,
          ];
          expect(distanceFromAnchor(chain, goal)).toBeGreaterThan(b.outer);
          const { options, label } = METHOD_AND_OPTIONS[which];
          const res = solveIK(
            chain,
            new Array(chain.n).fill(0.1),
            { position: goal },
            { ...options, maxIterations: 2000 },
          );
          if (res.status !== 'unreachable')
            throw new Error(`${res.status} (${label}) for a goal ${f.toFixed(3)} × the reach away`);
          return true;
        },
      ),
      { seed, numRuns: 300 },
    );
  });

  it('stalled names its cause: a joint held at its limit', () => {
    // the lecture's arm with its shoulder held to ±0.1 rad and the elbow to [0.5, 1]: G behind it
    const chain = createChain({
      joints: [
        { axis: [0, 0, 1], origin: { xyz: [0, 0, 0] }, limits: [-0.1, 0.1] },
        { axis: [0, 0, 1], origin: { xyz: [1, 0, 0] }, limits: [0.5, 1] },
      ],
      tool: { xyz: [0.7, 0, 0] },
    });
    for (const options of [LECTURE_ITERATION, { restarts: 0 }]) {
      const res = solveIK(chain, [0, 0.7], { position: [-1, 0.2, 0] }, options);
      expect(res.status).toBe('stalled');
      expect(res.stallCause).toBe('joint-limit');
    }
  });
});

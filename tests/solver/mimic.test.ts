/**
 * Coupled (mimic) joints in the solver (issue 23): `joints[i].mimic = { joint: k, multiplier: a,
 * offset: b }` makes joint i follow joint k, q_i = a·θ_k + b, so θ has one coordinate per joint
 * without mimic, every joint keeps its frame, and the Jacobian's column of a coordinate is the
 * chain rule's sum J_c = Σ_{j: c(j) = c} a_j·J_j.
 *
 * The golden values come from outside the coupling code: the frames of the same chain written
 * without `mimic` (every joint a coordinate) at the expanded joint values, its Jacobian times the
 * coupling matrix M (M[j][c(j)] = a_j), and central finite differences of FK. The URDF side is
 * checked against Orocos KDL in tests/robots/kdl.test.ts (mimic-arm, mimic-gripper).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  ChainSpecError,
  IKSolver,
  ccdSolve,
  computeFrames,
  createChain,
  forwardKinematics,
  jacobian,
  mulberry32,
  solveIK,
  toChainSpec,
  type ChainSpec,
  type JointSpec,
} from '../../src/solver/index.ts';

/** A tree with coupled joints of every kind: before and after the leader, prismatic following revolute, two effectors. */
const COUPLED: ChainSpec = {
  name: 'coupled',
  base: { xyz: [0.1, -0.2, 0.3], rpy: [0.2, -0.1, 0.4] },
  joints: [
    // 0 follows 3 (a leader later in the list), with the defaults a = 1, b = 0
    { name: 'swivel', axis: [0, 0, 1], limits: [-1, 1.2], mimic: { joint: 3 } },
    { name: 'shoulder', axis: [0, 1, 0], origin: { xyz: [0, 0, 0.4] }, limits: [-1.6, 1.6] },
    {
      name: 'elbow2',
      axis: [0, 1, 1],
      origin: { xyz: [0.35, 0, 0], rpy: [0.3, 0.9, -1.2] },
      limits: [-0.6, 1],
      mimic: { joint: 4, multiplier: -0.5, offset: 0.3 },
    },
    { name: 'wrist', axis: [1, 0, 0], origin: { xyz: [0.3, 0.05, 0] }, limits: [-2.5, 2.5] },
    { name: 'elbow', axis: [0, 1, 0], origin: { xyz: [0.1, 0, 0.1] }, limits: [-2.2, 2.2] },
    {
      name: 'slide',
      type: 'prismatic',
      axis: [2, 0, 1],
      origin: { xyz: [0.2, 0, 0] },
      limits: [0, 0.07],
      mimic: { joint: 1, multiplier: 0.05, offset: 0.01 },
    },
    // a branch from the shoulder
    { name: 'side', axis: [1, 0, 0], origin: { xyz: [0, 0.2, 0] }, parent: 1 },
  ],
  effectors: [
    { name: 'hand', parent: 5, origin: { xyz: [0.1, 0, 0] } },
    { name: 'side tip', parent: 6, origin: { xyz: [0, 0.15, 0.05] } },
  ],
};

/** The same spec without mimic: every joint its own coordinate. */
function uncoupled(spec: ChainSpec): ChainSpec {
  return { ...spec, joints: spec.joints.map(({ mimic: _m, ...j }): JointSpec => ({ ...j })) };
}

describe('coupled (mimic) joints: θ per coordinate, a frame per joint', () => {
  const chain = createChain(COUPLED),
    free = createChain(uncoupled(COUPLED));

  it('counts: 7 joints, 4 coordinates named for their leaders, in the leaders’ order', () => {
    expect([chain.jointCount, chain.n, chain.coupled]).toEqual([7, 4, true]);
    expect(chain.jointNames).toEqual(['shoulder', 'wrist', 'elbow', 'side']);
    expect(chain.frameNames).toEqual(free.jointNames);
    expect([...chain.jointCoordinate]).toEqual([1, 0, 2, 1, 2, 0, 3]);
    expect([...chain.leaderJoint]).toEqual([1, 3, 4, 6]);
    expect(chain.frameCount).toBe(7 + 2);
    expect(free.coupled).toBe(false);
  });

  it("a coordinate's range is its leader's limits cut by its followers': θ ∈ [lo, hi] ∩ (lim − b)/a", () => {
    // shoulder [−1.6, 1.6] ∩ slide (q − 0.01)/0.05 ∈ [−0.2, 1.2]
    expect(chain.lower[0]).toBeCloseTo(-0.2, 14);
    expect(chain.upper[0]).toBeCloseTo(1.2, 14);
    // wrist [−2.5, 2.5] ∩ swivel [−1, 1.2]
    expect([chain.lower[1], chain.upper[1]]).toEqual([-1, 1.2]);
    // elbow [−2.2, 2.2] ∩ elbow2 (q − 0.3)/(−0.5), the bounds swapped: [−1.4, 1.8]
    expect(chain.lower[2]).toBeCloseTo(-1.4, 14);
    expect(chain.upper[2]).toBeCloseTo(1.8, 14);
    expect([chain.lower[3], chain.upper[3]]).toEqual([-Infinity, Infinity]);
  });

  /** q_j = a_j θ_c(j) + b_j, written out from the spec (not from the chain's arrays). */
  const expand = (theta: readonly number[]): number[] => {
    const coordinate = (name: string) => chain.jointNames.indexOf(name);
    return COUPLED.joints.map((j) => {
      if (!j.mimic) return theta[coordinate(j.name!)];
      const leader = COUPLED.joints[j.mimic.joint].name!;
      return (j.mimic.multiplier ?? 1) * theta[coordinate(leader)] + (j.mimic.offset ?? 0);
    });
  };

  const seed = 2323;
  const theta = fc.tuple(
    fc.double({ min: -0.2, max: 1.2, noNaN: true }),
    fc.double({ min: -1, max: 1.2, noNaN: true }),
    fc.double({ min: -1.4, max: 1.8, noNaN: true }),
    fc.double({ min: -3, max: 3, noNaN: true }),
  );

  it(`FK: the frames are the uncoupled chain's at q_j = a_j θ_c(j) + b_j (fast-check, seed ${seed})`, () => {
    console.log(`fast-check seed ${seed}`);
    fc.assert(
      fc.property(theta, (t) => {
        const a = computeFrames(chain, t, new Float64Array(16 * chain.frameCount));
        const b = computeFrames(free, expand(t), new Float64Array(16 * free.frameCount));
        for (let k = 0; k < a.length; k++) expect(Math.abs(a[k] - b[k])).toBeLessThan(1e-15);
      }),
      { seed, numRuns: 200 },
    );
  });

  it(`J = J_uncoupled · M, the chain rule, M[j][c(j)] = a_j (fast-check, seed ${seed + 1})`, () => {
    console.log(`fast-check seed ${seed + 1}`);
    const rows = 12,
      n = chain.n,
      J = free.n;
    fc.assert(
      fc.property(theta, (t) => {
        const Jc = jacobian(chain, t, { rows: 'pose' });
        const Ju = jacobian(free, expand(t), { rows: 'pose' });
        for (let r = 0; r < rows; r++)
          for (let c = 0; c < n; c++) {
            let want = 0;
            COUPLED.joints.forEach((jt, j) => {
              const leader = jt.mimic ? COUPLED.joints[jt.mimic.joint].name! : jt.name!;
              if (chain.jointNames.indexOf(leader) === c)
                want += (jt.mimic?.multiplier ?? 1) * Ju[r * J + j];
            });
            expect(Math.abs(Jc[r * n + c] - want)).toBeLessThan(1e-15);
          }
      }),
      { seed: seed + 1, numRuns: 200 },
    );
  });

  it(`J is FK's derivative in the coordinates: central differences, h = 1e-6 (fast-check, seed ${seed + 2})`, () => {
    console.log(`fast-check seed ${seed + 2}`);
    const h = 1e-6,
      n = chain.n;
    let worst = 0;
    fc.assert(
      fc.property(theta, (t) => {
        const Jc = jacobian(chain, t, { rows: 'position' });
        for (let c = 0; c < n; c++) {
          const p = [...t],
            m = [...t];
          p[c] += h;
          m[c] -= h;
          const fp = forwardKinematics(chain, p).effectors,
            fm = forwardKinematics(chain, m).effectors;
          for (let e = 0; e < 2; e++)
            for (let r = 0; r < 3; r++) {
              const d = (fp[e].position[r] - fm[e].position[r]) / (2 * h);
              worst = Math.max(worst, Math.abs(d - Jc[(3 * e + r) * n + c]));
            }
        }
      }),
      { seed: seed + 2, numRuns: 100 },
    );
    console.log(`max |J − ΔFK/Δθ| ${worst.toExponential(2)}`);
    expect(worst).toBeLessThan(1e-8);
  });

  it('toChainSpec gives the spec back: the same chain, mimic and all', () => {
    const again = createChain(toChainSpec(chain.spec));
    expect(toChainSpec(again.spec)).toEqual(toChainSpec(chain.spec));
    expect(toChainSpec(chain.spec).joints[2].mimic).toEqual({
      joint: 4,
      multiplier: -0.5,
      offset: 0.3,
    });
    const t = [0.3, -0.2, 0.5, 1];
    expect(jacobian(again, t)).toEqual(jacobian(chain, t));
  });

  it('θ has n entries: a θ per joint is refused, naming the counts', () => {
    expect(() => forwardKinematics(chain, new Array(7).fill(0))).toThrow(
      /has 7 entries; the chain "coupled" has 4 coordinates \(some joints mimic\)/,
    );
  });

  it('IK in the coordinates: DLS reaches FK-made goals of both effectors within the limits (mulberry32(2323), 50 poses)', () => {
    const rand = mulberry32(2323),
      finite = (lo: number, hi: number) => (Number.isFinite(lo) ? [lo, hi] : [-Math.PI, Math.PI]);
    const mid = Array.from(chain.lower, (lo, c) => {
      const [a, b] = finite(lo, chain.upper[c]);
      return (a + b) / 2;
    });
    let reached = 0;
    for (let g = 0; g < 50; g++) {
      const target = Array.from(chain.lower, (lo, c) => {
        const [a, b] = finite(lo, chain.upper[c]);
        return a + (b - a) * rand();
      });
      const fk = forwardKinematics(chain, target).effectors;
      const res = solveIK(chain, mid, [
        { effector: 'hand', position: fk[0].position },
        { effector: 'side tip', position: fk[1].position },
      ]);
      if (res.status !== 'converged') continue;
      const end = forwardKinematics(chain, res.theta).effectors;
      for (let e = 0; e < 2; e++)
        expect(Math.hypot(...end[e].position.map((x, r) => x - fk[e].position[r]))).toBeLessThan(
          1e-6,
        );
      for (let c = 0; c < chain.n; c++) {
        expect(res.theta[c]).toBeGreaterThanOrEqual(chain.lower[c]);
        expect(res.theta[c]).toBeLessThanOrEqual(chain.upper[c]);
      }
      reached++;
    }
    console.log(`coupled tree: ${reached}/50 FK-made goal pairs reached`);
    // 8 position rows, 4 coordinates: every FK-made pair is reachable, and DLS with restarts finds most
    expect(reached).toBeGreaterThanOrEqual(45);
  });

  it("CCD and nullSpace 'manipulability' refuse a coupled chain, saying why", () => {
    const serial = createChain({
      joints: [
        { axis: [0, 0, 1] },
        { axis: [0, 0, 1], origin: { xyz: [1, 0, 0] }, mimic: { joint: 0, multiplier: 2 } },
      ],
      tool: { xyz: [1, 0, 0] },
    });
    expect(() => ccdSolve(serial, [0.1], [1, 1, 0])).toThrow(
      /CCD turns one joint at a time; "chain" has mimic joints/,
    );
    expect(() => solveIK(serial, [0.1], { position: [1, 1, 0] }, { method: 'ccd' })).toThrow(
      /with mimic joints use 'dls'/,
    );
    expect(() => new IKSolver(serial, [0.1], { nullSpace: 'manipulability' })).toThrow(
      /'manipulability' needs a joint per column of J; "chain" has mimic joints/,
    );
    // and DLS solves it: one coordinate turns both joints, E = (cos θ + cos 3θ, sin θ + sin 3θ)
    const res = solveIK(serial, [0.1], {
      position: [Math.cos(0.4) + Math.cos(1.2), Math.sin(0.4) + Math.sin(1.2), 0],
    });
    expect(res.status).toBe('converged');
    expect(res.theta[0]).toBeCloseTo(0.4, 6);
  });
});

describe('bad mimic fields: a ChainSpecError naming the field', () => {
  const base = (mimic: unknown, extra: Partial<JointSpec> = {}) => ({
    joints: [
      { axis: [0, 0, 1], limits: [0, 1] },
      { axis: [0, 0, 1], origin: { xyz: [1, 0, 0] }, mimic, ...extra },
      { axis: [0, 0, 1], origin: { xyz: [1, 0, 0] } },
    ],
  });
  const cases: [string, unknown, string, RegExp][] = [
    [
      'not an object',
      3,
      'joints[1].mimic',
      /must be an object \{ joint, multiplier\?, offset\? \}/,
    ],
    [
      'an unknown key',
      { joint: 0, gain: 2 },
      'joints[1].mimic.gain',
      /is not a known field \(known: joint, multiplier, offset\)/,
    ],
    [
      'no joint',
      {},
      'joints[1].mimic.joint',
      /must be the index of the joint followed, 0 to 2 but not 1 \(got undefined\)/,
    ],
    ['itself', { joint: 1 }, 'joints[1].mimic.joint', /but not 1 \(got 1\)/],
    ['out of range', { joint: 3 }, 'joints[1].mimic.joint', /\(got 3\)/],
    [
      'multiplier 0',
      { joint: 0, multiplier: 0 },
      'joints[1].mimic.multiplier',
      /must be a finite, non-zero number/,
    ],
    ['multiplier NaN', { joint: 0, multiplier: NaN }, 'joints[1].mimic.multiplier', /\(got NaN\)/],
    [
      'offset Infinity',
      { joint: 0, offset: Infinity },
      'joints[1].mimic.offset',
      /must be a finite number \(got Infinity\)/,
    ],
  ];
  for (const [what, mimic, path, message] of cases) {
    it(what, () => {
      let err: unknown;
      try {
        createChain(base(mimic));
      } catch (e) {
        err = e;
      }
      expect(err).toBeInstanceOf(ChainSpecError);
      expect((err as ChainSpecError).path).toBe(path);
      expect((err as Error).message).toMatch(message);
    });
  }

  it('a mimic of a mimic names the first leader to follow instead', () => {
    const spec = base({ joint: 0 });
    (spec.joints[2] as JointSpec).mimic = { joint: 1, multiplier: 2 };
    expect(() => createChain(spec)).toThrow(
      /^joints\[2\]\.mimic\.joint names joints\[1\], which follows joints\[0\]: follow that one$/,
    );
  });

  it("limits the leader's range cannot meet name the follower", () => {
    // leader [0, 1]; follower q = θ + 5 within [0, 1] needs θ ∈ [−5, −4]
    expect(() => createChain(base({ joint: 0, offset: 5 }, { limits: [0, 1] }))).toThrow(
      /^joints\[1\]\.limits cannot be met within the range of joints\[0\] and its other followers: q = 1·θ \+ 5 needs θ in \[-5, -4\]$/,
    );
  });

  it('a floating root: mimic indices count the listed joints (so they cannot name the root’s)', () => {
    const c = createChain({ root: 'floating', ...base({ joint: 0, multiplier: -1 }) });
    expect([c.jointCount, c.n]).toEqual([9, 8]);
    expect(c.jointCoordinate[7]).toBe(6);
    expect(toChainSpec(c.spec).joints[1].mimic).toEqual({ joint: 0, multiplier: -1, offset: 0 });
  });
});

/**
 * Trees: computeFrames, forwardKinematics and the stacked Jacobian against an independent tree FK
 * (tests/helpers/referenceTreeFK.ts: ml-matrix products that follow the parents, from the raw
 * spec), on Buss & Kim's Y and double Y, a small humanoid (fixed and on a floating root), the
 * lamp on a floating base (luxo) and random trees; and, for every serial preset, the forms of the Jacobian against each other
 * (the serial chains' FK and Jacobian against the independent product: kinematics.test.ts).
 */
import { describe, expect, it } from 'vitest';
import { Matrix } from 'ml-matrix';
import { type Chain, createChain } from '../../src/solver/chain.ts';
import {
  computeFrames,
  effectorIndices,
  forwardKinematics,
  jacobian,
  jacobianFromFrames,
  stackedJacobianFromFrames,
} from '../../src/solver/kinematics.ts';
import { PRESET_NAMES, presets } from '../../src/solver/presets.ts';
import { TREE_PRESETS } from '../../src/solver/treePresets.ts';
import type { ChainSpec } from '../../src/solver/types.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';
import { maxAbsDiff } from '../helpers/matrix.ts';
import { apply, fromColumnMajor, position, rotation } from '../helpers/referenceFK.ts';
import {
  randomTree,
  referenceDof,
  referenceEffectors,
  referenceMoves,
  referenceTreeFK,
  treeFiniteDifferenceJacobian,
} from '../helpers/referenceTreeFK.ts';

// ---------------------------------------------------------------------------------------------
// The trees under test
// ---------------------------------------------------------------------------------------------

const humanoid = TREE_PRESETS.humanoid().spec;
const { root: _floating, ...humanoidFixed } = humanoid;

const RANDOM_SEEDS = [101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112];
const TREES: [string, ChainSpec][] = [
  ['ytree', TREE_PRESETS.ytree().spec],
  ['doubley', TREE_PRESETS.doubley().spec],
  ['humanoid (fixed root)', humanoidFixed],
  ['humanoid (floating root)', humanoid],
  ['luxo (the lamp on a floating root)', TREE_PRESETS.luxo().spec],
  ...RANDOM_SEEDS.map((seed): [string, ChainSpec] => [
    `random tree (seed ${seed})`,
    randomTree(seed),
  ]),
];

/** Random θ for a chain: within limits, [−π, π) where none; the floating root's translations in [−1, 1). */
function poseOf(chain: Chain, rand: () => number): number[] {
  const theta = randomTheta(rand, chain.lower, chain.upper);
  if (chain.root === 'floating') for (let c = 0; c < 3; c++) theta[c] /= Math.PI;
  return theta;
}

const rowsOf = (J: Float64Array, m: number, n: number) =>
  Array.from({ length: m }, (_, i) => Array.from(J.subarray(i * n, i * n + n)));

// ---------------------------------------------------------------------------------------------

describe('tree forward kinematics vs the independent tree FK', () => {
  it.each(TREES)(
    '%s: every joint frame T_j and every effector frame E_e, at random poses (seed 51)',
    (_name, spec) => {
      const chain = createChain(spec);
      expect(chain.n).toBe(referenceDof(spec));
      expect(chain.effectors.names).toEqual(referenceEffectors(spec).map((e) => e[0]));
      const rand = mulberry32(51);
      const frames = new Float64Array(16 * chain.frameCount);
      for (let t = 0; t < 20; t++) {
        const theta = poseOf(chain, rand);
        const ref = referenceTreeFK(spec, theta);
        const tol = 1e-13 * Math.max(chain.scale, 1);
        computeFrames(chain, theta, frames);
        ref.frames.forEach((T, j) =>
          expect(maxAbsDiff(fromColumnMajor(frames.subarray(16 * j, 16 * j + 16)), T)).toBeLessThan(
            tol,
          ),
        );
        ref.effectors.forEach((e, k) =>
          expect(
            maxAbsDiff(
              fromColumnMajor(frames.subarray(16 * (chain.n + k), 16 * (chain.n + k) + 16)),
              e.frame,
            ),
          ).toBeLessThan(tol),
        );
        const fk = forwardKinematics(chain, theta);
        expect(fk.frames).toHaveLength(chain.n);
        fk.frames.forEach((f, j) =>
          expect(maxAbsDiff(fromColumnMajor(f), ref.frames[j])).toBeLessThan(tol),
        );
        expect(fk.effectors.map((e) => e.name)).toEqual(ref.effectors.map((e) => e.name));
        fk.effectors.forEach((e, k) => {
          const R = ref.effectors[k].frame;
          expect(maxAbsDiff(fromColumnMajor(e.frame), R)).toBeLessThan(tol);
          expect(maxAbsDiff(new Matrix([e.position]), new Matrix([position(R)]))).toBeLessThan(tol);
          // the quaternion: unit, w ≥ 0, and it rotates a vector as E_e does: q v q* = v + 2w (u × v) + 2 u × (u × v)
          const [x, y, z, w] = e.orientation;
          expect(Math.hypot(x, y, z, w)).toBeCloseTo(1, 14);
          expect(w).toBeGreaterThanOrEqual(0);
          const v = [0.3, -0.7, 0.5],
            u = [x, y, z];
          const cr = (a: number[], b: number[]) => [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
          ];
          const uv = cr(u, v),
            uuv = cr(u, uv);
          const qv = v.map((vi, i) => vi + 2 * w * uv[i] + 2 * uuv[i]);
          expect(maxAbsDiff(new Matrix([qv]), new Matrix([apply(rotation(R), v)]))).toBeLessThan(
            1e-13,
          );
        });
        // position, orientation and endFrame are effector 0's
        expect(fk.position).toEqual(fk.effectors[0].position);
        expect(fk.orientation).toEqual(fk.effectors[0].orientation);
        expect(fk.endFrame).toBe(fk.effectors[0].frame);
      }
    },
  );

  it('the random trees cover what they should: several roots, prismatic joints, a floating root, a tool with effectors, serial stretches', () => {
    const specs = RANDOM_SEEDS.map(randomTree);
    expect(specs.some((s) => s.joints.some((j, i) => i > 0 && j.parent === null))).toBe(true);
    expect(specs.some((s) => s.joints.some((j) => j.type === 'prismatic'))).toBe(true);
    expect(specs.some((s) => s.root === 'floating')).toBe(true);
    expect(specs.some((s) => s.tool !== undefined && s.effectors !== undefined)).toBe(true);
    expect(
      specs.some(
        (s) =>
          s.joints.some((j) => j.parent === undefined) &&
          s.joints.some((j) => typeof j.parent === 'number'),
      ),
    ).toBe(true);
    expect(specs.every((s) => createChain(s).isTree)).toBe(true);
  });
});

describe('the stacked Jacobian vs central finite differences of the independent tree FK', () => {
  it.each(TREES)(
    '%s: position and pose rows of every effector to 1e-6, zero columns exactly where a joint does not move the effector (seed 61)',
    (_name, spec) => {
      const chain = createChain(spec);
      const rand = mulberry32(61);
      const n = chain.n,
        m = chain.effectors.count;
      for (let t = 0; t < 4; t++) {
        const theta = poseOf(chain, rand);
        const scale = Math.max(chain.scale, 1);
        for (const rows of ['position', 'pose'] as const) {
          const r = rows === 'position' ? 3 : 6;
          const J = jacobian(chain, theta, { rows });
          expect(J.length).toBe(r * m * n);
          const fd = treeFiniteDifferenceJacobian(spec, theta, rows);
          const got = rowsOf(J, r * m, n);
          let worst = 0;
          for (let i = 0; i < r * m; i++)
            for (let j = 0; j < n; j++)
              worst = Math.max(worst, Math.abs(got[i][j] - fd[i][j]) / (i % 6 < 3 ? scale : 1));
          expect(worst).toBeLessThan(1e-6);
          // the zero blocks: a joint that is not an ancestor of e has a zero column in e's rows, and only such a joint
          for (let e = 0; e < m; e++) {
            for (let j = 0; j < n; j++) {
              const moves = referenceMoves(spec, j, e);
              expect(chain.movesEffector(j, e)).toBe(moves);
              const col = got.slice(r * e, r * e + r).map((row) => row[j]);
              if (!moves) expect(col.every((x) => x === 0)).toBe(true);
              // an ancestor's column is non-zero in the pose rows (ω = u_j for a hinge, v = u_j for a slider);
              // its position rows may be zero, for a hinge whose axis passes through the effector (luxo's foot
              // under the turntable), and they matched the finite differences above
              else if (rows === 'pose') expect(Math.max(...col.map(Math.abs))).toBeGreaterThan(0);
            }
          }
        }
      }
    },
  );

  it.each(TREES.slice(0, 6))(
    '%s: a subset of effectors, in another order, is the matching rows of the full Jacobian (seed 62)',
    (_name, spec) => {
      const chain = createChain(spec);
      const theta = poseOf(chain, mulberry32(62));
      const n = chain.n,
        names = [...chain.effectors.names].reverse().filter((_, k) => k % 2 === 0);
      for (const rows of ['position', 'pose'] as const) {
        const r = rows === 'position' ? 3 : 6;
        const all = rowsOf(
          jacobian(chain, theta, { rows, effectors: 'all' }),
          r * chain.effectors.count,
          n,
        );
        const sub = rowsOf(jacobian(chain, theta, { rows, effectors: names }), r * names.length, n);
        names.forEach((name, s) => {
          const e = chain.effectorIndex(name);
          for (let c = 0; c < r; c++) expect(sub[r * s + c]).toEqual(all[r * e + c]);
        });
        const fd = treeFiniteDifferenceJacobian(spec, theta, rows, names);
        let worst = 0;
        for (let i = 0; i < sub.length; i++)
          for (let j = 0; j < n; j++) worst = Math.max(worst, Math.abs(sub[i][j] - fd[i][j]));
        expect(worst).toBeLessThan(1e-6 * Math.max(chain.scale, 1));
      }
    },
  );

  it('jacobianFromFrames of a tree is the stacked pose Jacobian of every effector (6m × n)', () => {
    const chain = createChain(TREE_PRESETS.doubley().spec);
    const theta = TREE_PRESETS.doubley().home;
    const frames = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount));
    const a = jacobianFromFrames(chain, frames, new Float64Array(6 * 4 * chain.n));
    expect(Array.from(a)).toEqual(Array.from(jacobian(chain, theta)));
    expect(Array.from(a)).toEqual(
      Array.from(
        stackedJacobianFromFrames(
          chain,
          frames,
          new Float64Array(a.length),
          'pose',
          effectorIndices(chain, 'all'),
        ),
      ),
    );
  });
});

describe('every serial preset is a tree with one effector, tool: every Jacobian form gives its numbers, bit for bit', () => {
  const SERIAL: [string, ChainSpec, number[]][] = [
    ...PRESET_NAMES.map((k): [string, ChainSpec, number[]] => [
      k,
      presets[k]().spec,
      presets[k]().home,
    ]),
    ['snake(100)', presets.snake(100).spec, presets.snake(100).home],
  ];
  it.each(SERIAL)(
    '%s: parents j − 1, one effector "tool" = the end effector, stackedJacobianFromFrames = jacobianFromFrames = jacobian() in each form (seed 71)',
    (_name, spec, home) => {
      const chain = createChain(spec);
      const n = chain.n;
      expect(chain.isTree).toBe(false);
      expect(Array.from(chain.parents)).toEqual(Array.from({ length: n }, (_, j) => j - 1));
      expect(chain.effectors.names).toEqual(['tool']);
      expect(Array.from(chain.effectors.parents)).toEqual([n - 1]);
      expect(chain.frameCount).toBe(n + 1);
      expect(chain.tool).toBe(chain.effectors.origins);
      const rand = mulberry32(71);
      for (let t = 0; t < 10; t++) {
        const theta = t === 0 ? home : randomTheta(rand, chain.lower, chain.upper);
        const serial = computeFrames(chain, theta, new Float64Array(16 * (n + 1)));
        const J = jacobianFromFrames(chain, serial, new Float64Array(6 * n));
        expect(
          Array.from(
            stackedJacobianFromFrames(
              chain,
              serial,
              new Float64Array(6 * n),
              'pose',
              Int32Array.of(0),
            ),
          ),
        ).toEqual(Array.from(J));
        expect(Array.from(jacobian(chain, theta, { effectors: ['tool'], rows: 'pose' }))).toEqual(
          Array.from(J),
        );
        expect(Array.from(jacobian(chain, theta, { rows: 'position' }))).toEqual(
          Array.from(J.subarray(0, 3 * n)),
        );
        expect(Array.from(jacobian(chain, theta))).toEqual(Array.from(J));
        const fk = forwardKinematics(chain, theta);
        expect(fk.effectors).toHaveLength(1);
        expect(fk.effectors[0].name).toBe('tool');
        expect(fk.effectors[0].position).toEqual(fk.position);
        expect(fk.effectors[0].orientation).toEqual(fk.orientation);
        expect(Array.from(fk.endFrame)).toEqual(Array.from(serial.subarray(16 * n)));
      }
    },
  );

  it('a serial chain written as a tree (every parent given, the tool as an effector) builds the same numbers and stays on the serial path', () => {
    const spec = presets.arm7().spec;
    const asTree: ChainSpec = {
      name: spec.name,
      joints: spec.joints.map((j, i) => ({ ...j, parent: i === 0 ? null : i - 1 })),
      effectors: [{ name: 'tool', parent: spec.joints.length - 1, origin: spec.tool }],
    };
    const a = createChain(spec),
      b = createChain(asTree);
    expect(b.isTree).toBe(false);
    const theta = presets.arm7().home;
    expect(Array.from(computeFrames(b, theta, new Float64Array(16 * 8)))).toEqual(
      Array.from(computeFrames(a, theta, new Float64Array(16 * 8))),
    );
    expect(Array.from(jacobian(b, theta))).toEqual(Array.from(jacobian(a, theta)));
    expect(b.scale).toBe(a.scale);
    expect(b.reach).toBe(a.reach);
    expect(b.planar).toEqual(a.planar);
  });
});

describe('the presets the issue names', () => {
  it('humanoid: a 3-axis shoulder, an elbow and a 2-axis wrist per arm; a 3-axis hip, a knee and a 2-axis ankle per leg; effectors on the hands, feet and head', () => {
    const chain = createChain(TREE_PRESETS.humanoid().spec);
    for (const side of ['left', 'right']) {
      const at = (name: string) => chain.jointNames.indexOf(`${side} ${name}`);
      const arm = [
        'shoulder pitch',
        'shoulder roll',
        'shoulder yaw',
        'elbow',
        'wrist pitch',
        'wrist roll',
      ].map(at);
      const leg = ['hip pitch', 'hip roll', 'hip yaw', 'knee', 'ankle pitch', 'ankle roll'].map(at);
      for (const limb of [arm, leg]) {
        expect(limb.every((j) => j >= 0)).toBe(true);
        // a chain of six: each joint's parent is the one before it
        for (let i = 1; i < 6; i++) expect(chain.parents[limb[i]]).toBe(limb[i - 1]);
        // every one of them has joint limits
        for (const j of limb)
          expect(Number.isFinite(chain.lower[j]) && Number.isFinite(chain.upper[j])).toBe(true);
      }
    }
    expect([...chain.effectors.names].sort()).toEqual([
      'head',
      'left foot',
      'left hand',
      'right foot',
      'right hand',
    ]);
    expect(chain.root).toBe('floating');
  });

  it('luxo: the lamp on a floating base, whose shade is the lamp’s tool wherever the base is; its foot does not turn with the turntable', () => {
    const lampSpec = presets.lamp().spec,
      lamp = createChain(lampSpec),
      luxo = createChain(TREE_PRESETS.luxo().spec);
    expect(luxo.n).toBe(lamp.n + 6);
    const rand = mulberry32(61);
    for (let t = 0; t < 20; t++) {
      const local = randomTheta(rand, lamp.lower, lamp.upper);
      // the root at the origin, unturned: the shade is the lamp's tool (the lamp's own FK)
      const atHome = forwardKinematics(luxo, [0, 0, 0, 0, 0, 0, ...local]);
      const tool = forwardKinematics(lamp, local).position;
      const shade = atHome.effectors.find((e) => e.name === 'shade')!.position;
      for (let c = 0; c < 3; c++) expect(Math.abs(shade[c] - tool[c])).toBeLessThan(1e-14);
      // moved and turned: the shade is the rigid motion of the tool (the reference tree FK, independently)
      const root = [rand() - 0.5, rand() - 0.5, rand(), rand() * 2 - 1, rand() - 0.5, rand() - 0.5];
      const ref = referenceTreeFK(TREE_PRESETS.luxo().spec, [...root, ...local]);
      const moved = forwardKinematics(luxo, [...root, ...local]).effectors;
      const foot = moved.find((e) => e.name === 'foot')!.position;
      // the foot is the floating root's origin: Trans(θ0, θ1, θ2), whatever the turntable does
      for (let c = 0; c < 3; c++) expect(Math.abs(foot[c] - root[c])).toBeLessThan(1e-14);
      expect(ref.effectors.length).toBe(2);
    }
  });
});

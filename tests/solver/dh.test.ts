import { describe, expect, it } from 'vitest';
import { Matrix } from 'ml-matrix';
import { createChain } from '../../src/solver/chain.ts';
import { type DHRow, fromDH, fromPlanarLengths } from '../../src/solver/dh.ts';
import { forwardKinematics } from '../../src/solver/kinematics.ts';
import { PUMA560_DH, presets } from '../../src/solver/presets.ts';
import type { Pose } from '../../src/solver/types.ts';
import { mulberry32 } from '../helpers/random.ts';
import { maxAbsDiff } from '../helpers/matrix.ts';

const pi = Math.PI;

// ---------------------------------------------------------------------------------------------
// Textbook homogeneous transforms, ml-matrix, 4×4 row-major
// ---------------------------------------------------------------------------------------------
const Rx = (t: number) =>
  new Matrix([
    [1, 0, 0, 0],
    [0, Math.cos(t), -Math.sin(t), 0],
    [0, Math.sin(t), Math.cos(t), 0],
    [0, 0, 0, 1],
  ]);
const Ry = (t: number) =>
  new Matrix([
    [Math.cos(t), 0, Math.sin(t), 0],
    [0, 1, 0, 0],
    [-Math.sin(t), 0, Math.cos(t), 0],
    [0, 0, 0, 1],
  ]);
const Rz = (t: number) =>
  new Matrix([
    [Math.cos(t), -Math.sin(t), 0, 0],
    [Math.sin(t), Math.cos(t), 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ]);
const T = (x: number, y: number, z: number) =>
  new Matrix([
    [1, 0, 0, x],
    [0, 1, 0, y],
    [0, 0, 1, z],
    [0, 0, 0, 1],
  ]);
const Tx = (a: number) => T(a, 0, 0);
const Tz = (d: number) => T(0, 0, d);
const prod = (...ms: Matrix[]) => ms.reduce((acc, m) => acc.mmul(m), Matrix.eye(4, 4));
/** URDF pose: Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll). */
const poseMatrix = (p: Pose = {}) => {
  const [x, y, z] = p.xyz ?? [0, 0, 0],
    [r, pt, yw] = p.rpy ?? [0, 0, 0];
  return prod(T(x, y, z), Rz(yw), Ry(pt), Rx(r));
};

/** The solver's column-major 4×4 as an ml-matrix. */
const fromColumnMajor = (m: ArrayLike<number>) =>
  new Matrix([0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m[4 * c + r])));

/** FK of the chain built by fromDH, as an ml-matrix. */
function fkOf(
  rows: readonly DHRow[],
  convention: 'standard' | 'modified',
  q: number[],
  options: { base?: Pose; tool?: Pose } = {},
): Matrix {
  return fromColumnMajor(
    forwardKinematics(createChain(fromDH(rows, convention, options)), q).endFrame,
  );
}

/** Entries of the top 3×4 of M within tol of the published matrix. */
function expectPublished(M: Matrix, published: number[][], tol: number) {
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 4; c++) {
      expect(
        Math.abs(M.get(r, c) - published[r][c]),
        `entry (${r}, ${c}): ${M.get(r, c)} vs ${published[r][c]}`,
      ).toBeLessThanOrEqual(tol);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Puma 560, standard DH
// ---------------------------------------------------------------------------------------------

// Corke, Robotics Toolbox for MATLAB, models/mdl_puma560.m (standard DH, metres, no base/tool):
//   L(1) d=0 a=0 alpha=pi/2;  L(2) d=0 a=0.4318 alpha=0;  L(3) d=0.15005 a=0.0203 alpha=-pi/2;
//   L(4) d=0.4318 a=0 alpha=pi/2;  L(5) d=0 a=0 alpha=-pi/2;  L(6) d=0 a=0 alpha=0
const PUMA_MATLAB = {
  a: [0, 0.4318, 0.0203, 0, 0, 0],
  d: [0, 0, 0.15005, 0.4318, 0, 0],
  alpha: [pi / 2, 0, -pi / 2, pi / 2, -pi / 2, 0],
};
const pumaRows = (d1 = 0): DHRow[] =>
  PUMA_MATLAB.a.map((a, i) => ({
    a,
    d: i === 0 ? d1 : PUMA_MATLAB.d[i],
    alpha: PUMA_MATLAB.alpha[i],
    theta: 0,
  }));
const qz6 = [0, 0, 0, 0, 0, 0];
const qn = [0, pi / 4, pi, 0, pi / 4, 0];

// Robotics Toolbox for MATLAB wiki, "Arm robot examples": p560.fkine(qz), printed to 4 digits.
// The entries are exact sums of the table: x = a2 + a3 = 0.4521, y = −d3 = −0.15005, z = d4 = 0.4318.
const PUMA_FKINE_QZ = [
  [1, 0, 0, 0.4521],
  [0, 1, 0, -0.15005],
  [0, 0, 1, 0.4318],
];

// petercorke/RVC3-python README ("Simple scripting": T = puma.fkine(puma.qn)), the Python
// model models.DH.Puma560 with the pedestal in d1 = 0.67183, printed to 4 significant digits.
// (Later versions of Puma560.py round the pedestal to 0.672, which gives z = 0.6577, not 0.6575.)
const PUMA_PY_FKINE_QN = [
  [0, 0, 1, 0.5963],
  [0, 1, 0, -0.1501],
  [-1, 0, 0, 0.6575],
];

describe('fromDH, standard convention: Puma 560 against published values', () => {
  it('PUMA560_DH (presets.ts) is the mdl_puma560.m table', () => {
    expect(PUMA560_DH.map((r) => r.a)).toEqual(PUMA_MATLAB.a);
    expect(PUMA560_DH.map((r) => r.d)).toEqual(PUMA_MATLAB.d);
    expect(PUMA560_DH.map((r) => r.alpha)).toEqual(PUMA_MATLAB.alpha);
    expect(PUMA560_DH.map((r) => r.theta)).toEqual([0, 0, 0, 0, 0, 0]);
  });

  it('fkine(qz) = the MATLAB toolbox value (exact to rounding: 1e-12)', () => {
    expectPublished(fkOf(pumaRows(), 'standard', qz6), PUMA_FKINE_QZ, 1e-12);
  });

  it('presets.puma6() at qz gives the MATLAB value too', () => {
    const M = fromColumnMajor(forwardKinematics(createChain(presets.puma6().spec), qz6).endFrame);
    expectPublished(M, PUMA_FKINE_QZ, 1e-12);
  });

  it('with the pedestal d1 = 0.67183, fkine(qn) = the RVC3-python README value to its 4 significant digits', () => {
    expectPublished(fkOf(pumaRows(0.67183), 'standard', qn), PUMA_PY_FKINE_QN, 5e-5);
  });
});

// ---------------------------------------------------------------------------------------------
// Franka Emika Panda, modified DH
// ---------------------------------------------------------------------------------------------

// Franka Emika docs, "Robot and interface specifications" / control_parameters (modified DH, Craig):
//   a = [0, 0, 0, 0.0825, −0.0825, 0, 0.088], d = [0.333, 0, 0.316, 0, 0.384, 0, 0],
//   alpha = [0, −π/2, π/2, π/2, −π/2, π/2, π/2], flange: d = 0.107 along z after joint 7.
const PANDA = {
  a: [0, 0, 0, 0.0825, -0.0825, 0, 0.088],
  d: [0.333, 0, 0.316, 0, 0.384, 0, 0],
  alpha: [0, -pi / 2, pi / 2, pi / 2, -pi / 2, pi / 2, pi / 2],
};
const pandaRows = (d7 = 0): DHRow[] =>
  PANDA.a.map((a, i) => ({ a, d: i === 6 ? d7 : PANDA.d[i], alpha: PANDA.alpha[i], theta: 0 }));
const FLANGE: Pose = { xyz: [0, 0, 0.107] };
// robotics-toolbox-python models/DH/Panda.py: tool = transl(0, 0, 0.103) @ trotz(−π/4), after the
// flange. In our Pose format (a single Trans · RPY), flange then tool is Trans(0, 0, 0.21) · Rz(−π/4).
const RTB_TOOL: Pose = { xyz: [0, 0, 0.103], rpy: [0, 0, -pi / 4] };
const FLANGE_AND_TOOL: Pose = { xyz: [0, 0, 0.107 + 0.103], rpy: [0, 0, -pi / 4] };
const q17 = [1, 2, 3, 4, 5, 6, 7];

// robotics-toolbox-python tests/test_DHRobot.py::test_fkine_all, t7 (the flange frame, no tool),
// q = [1, 2, 3, 4, 5, 6, 7], asserted there to 4 decimals.
const PANDA_FLANGE_Q17 = [
  [-0.5236, 0.6902, 0.4994, 0.08575],
  [0.8287, 0.5487, 0.1106, 0.3132],
  [-0.1977, 0.4718, -0.8593, 0.5321],
];
// robotics-toolbox-python tests/test_DHRobot.py::test_fkine_panda, with the toolbox's tool, same q, 4 decimals.
const PANDA_TOOL_Q17 = [
  [-0.8583, 0.1178, 0.4994, 0.1372],
  [0.198, 0.9739, 0.1106, 0.3246],
  [-0.4734, 0.1938, -0.8593, 0.4436],
];
// robotics-toolbox-python README (DH Panda, fkine(qz) with the tool), 6 significant digits; the
// same matrix is printed to 4 digits in petercorke/RVC3-python README (models.ETS.Panda, qz).
const PANDA_TOOL_QZ = [
  [0.707107, 0.707107, 0, 0.088],
  [0.707107, -0.707107, 0, 0],
  [0, 0, -1, 0.823],
];

describe('fromDH, modified convention: Franka Panda against published values', () => {
  it('flange frame at q = [1..7] (Franka table, flange as the tool) = test_fkine_all to 4 decimals', () => {
    expectPublished(fkOf(pandaRows(), 'modified', q17, { tool: FLANGE }), PANDA_FLANGE_Q17, 5e-5);
  });

  it('the same with the flange in d7, as robotics-toolbox-python’s Panda.py has it', () => {
    expectPublished(fkOf(pandaRows(0.107), 'modified', q17), PANDA_FLANGE_Q17, 5e-5);
  });

  it('with the toolbox tool transl(0,0,0.103)·trotz(−π/4) after the flange, q = [1..7] = test_fkine_panda to 4 decimals', () => {
    expectPublished(
      fkOf(pandaRows(), 'modified', q17, { tool: FLANGE_AND_TOOL }),
      PANDA_TOOL_Q17,
      5e-5,
    );
    expectPublished(
      fkOf(pandaRows(0.107), 'modified', q17, { tool: RTB_TOOL }),
      PANDA_TOOL_Q17,
      5e-5,
    );
  });

  it('fkine(qz) with the toolbox tool = the README value to 6 significant digits', () => {
    expectPublished(
      fkOf(pandaRows(), 'modified', new Array(7).fill(0), { tool: FLANGE_AND_TOOL }),
      PANDA_TOOL_QZ,
      5e-7,
    );
    expectPublished(
      fkOf(pandaRows(0.107), 'modified', new Array(7).fill(0), { tool: RTB_TOOL }),
      PANDA_TOOL_QZ,
      5e-7,
    );
  });
});

// ---------------------------------------------------------------------------------------------
// Independent check: random tables against the textbook link products
// ---------------------------------------------------------------------------------------------

/** Standard: Rz(θ) Tz(d) Tx(a) Rx(α); modified: Rx(α) Tx(a) Rz(θ) Tz(d); q adds to θ (revolute) or d (prismatic). */
function textbookFK(
  rows: DHRow[],
  convention: 'standard' | 'modified',
  q: number[],
  base: Pose,
  tool: Pose,
): Matrix {
  const links = rows.map((r, i) => {
    const prismatic = r.type === 'prismatic';
    const theta = prismatic ? r.theta : r.theta + q[i];
    const d = prismatic ? r.d + q[i] : r.d;
    return convention === 'standard'
      ? prod(Rz(theta), Tz(d), Tx(r.a), Rx(r.alpha))
      : prod(Rx(r.alpha), Tx(r.a), Rz(theta), Tz(d));
  });
  return prod(poseMatrix(base), ...links, poseMatrix(tool));
}

describe('fromDH: random tables equal the product of the textbook DH matrices (to 1e-12)', () => {
  // Angles are either uniform or one of the values real tables use (0, ±π/2, π), which put the
  // merged link rotations exactly at gimbal lock of the RPY origin.
  const special = [0, pi / 2, -pi / 2, pi];
  function randomAngle(rand: () => number) {
    return rand() < 0.5 ? special[Math.floor(rand() * special.length)] : (rand() * 2 - 1) * pi;
  }
  function randomPose(rand: () => number): Pose {
    return {
      xyz: [rand() - 0.5, rand() - 0.5, rand() - 0.5],
      rpy: [randomAngle(rand), (rand() * 2 - 1) * 1.5, randomAngle(rand)],
    };
  }

  for (const convention of ['standard', 'modified'] as const) {
    for (const seed of [1, 2, 3]) {
      it(`${convention}, revolute and prismatic rows mixed, seed ${seed}`, () => {
        const rand = mulberry32(seed * 1000 + (convention === 'standard' ? 1 : 2));
        let prismatic = 0;
        for (let t = 0; t < 40; t++) {
          const n = 1 + Math.floor(rand() * 8);
          const rows: DHRow[] = Array.from({ length: n }, () => ({
            a: rand() * 2 - 1,
            d: rand() * 2 - 1,
            alpha: randomAngle(rand),
            theta: randomAngle(rand),
            type: rand() < 0.3 ? 'prismatic' : 'revolute',
          }));
          prismatic += rows.filter((r) => r.type === 'prismatic').length;
          const base = randomPose(rand),
            tool = randomPose(rand);
          const spec = fromDH(rows, convention, { base, tool });
          expect(spec.joints.map((j) => j.type)).toEqual(rows.map((r) => r.type));
          const chain = createChain(spec);
          for (let k = 0; k < 3; k++) {
            const q = rows.map((r) =>
              r.type === 'prismatic' ? rand() * 2 - 1 : (rand() * 2 - 1) * pi,
            );
            const got = fromColumnMajor(forwardKinematics(chain, q).endFrame);
            expect(maxAbsDiff(got, textbookFK(rows, convention, q, base, tool))).toBeLessThan(
              1e-12,
            );
          }
        }
        expect(prismatic).toBeGreaterThan(10); // the mix really has prismatic rows
      });
    }
  }

  it('names, types and limits carry over to the joints', () => {
    const spec = fromDH(
      [
        { a: 0, alpha: 0, d: 0, theta: 0, name: 'base', limits: [-1, 1] },
        { a: 1, alpha: 0, d: 0, theta: 0, type: 'prismatic', limits: [0, 0.5] },
      ],
      'standard',
    );
    expect(spec.joints.map((j) => [j.name, j.type, j.limits])).toEqual([
      ['base', 'revolute', [-1, 1]],
      ['q2', 'prismatic', [0, 0.5]],
    ]);
    expect(spec.joints.every((j) => j.axis.join() === '0,0,1')).toBe(true);
  });

  it('bad tables throw a RangeError naming the row and field', () => {
    const good = { a: 0, alpha: 0, d: 0, theta: 0 };
    expect(() => fromDH([good, { ...good, alpha: NaN }], 'standard')).toThrow(RangeError);
    expect(() => fromDH([good, { ...good, alpha: NaN }], 'standard')).toThrow(
      /rows\[1\]\.alpha must be a finite number/,
    );
    expect(() => fromDH([good, good, { ...good, d: Infinity }], 'modified')).toThrow(
      /rows\[2\]\.d /,
    );
    expect(() => fromDH([{ a: 0, alpha: 0, d: 0 } as DHRow], 'standard')).toThrow(
      /rows\[0\]\.theta /,
    );
    expect(() => fromDH([{ ...good, type: 'slider' as 'prismatic' }], 'standard')).toThrow(
      /rows\[0\]\.type/,
    );
    expect(() => fromDH([], 'standard')).toThrow(/non-empty/);
    expect(() => fromDH([good], 'craig' as 'modified')).toThrow(
      /convention must be 'standard' or 'modified'/,
    );
  });
});

// ---------------------------------------------------------------------------------------------
// fromPlanarLengths: the lecture's construction
// ---------------------------------------------------------------------------------------------

describe('fromPlanarLengths', () => {
  it('two links: FK is the lecture’s x = l1 cos θ1 + l2 cos(θ1+θ2), y = l1 sin θ1 + l2 sin(θ1+θ2) (seed 21)', () => {
    const l1 = 1,
      l2 = 0.7;
    const chain = createChain(fromPlanarLengths([l1, l2]));
    const rand = mulberry32(21);
    for (let t = 0; t < 200; t++) {
      const t1 = (rand() * 2 - 1) * pi,
        t2 = (rand() * 2 - 1) * pi;
      const fk = forwardKinematics(chain, [t1, t2]);
      expect(fk.position[0]).toBeCloseTo(l1 * Math.cos(t1) + l2 * Math.cos(t1 + t2), 14);
      expect(fk.position[1]).toBeCloseTo(l1 * Math.sin(t1) + l2 * Math.sin(t1 + t2), 14);
      expect(Math.abs(fk.position[2])).toBeLessThan(1e-15);
    }
  });

  it('n links: x = Σ l_i cos(θ1+…+θi), y = Σ l_i sin(θ1+…+θi), end frame rotated by Σθ about z (seed 22)', () => {
    const rand = mulberry32(22);
    for (const lengths of [[1, 0.8, 0.5], [0.3, 0, 1.2, 0.4], [2]]) {
      const chain = createChain(fromPlanarLengths(lengths));
      for (let t = 0; t < 100; t++) {
        const theta = lengths.map(() => (rand() * 2 - 1) * pi);
        let x = 0,
          y = 0,
          phi = 0;
        lengths.forEach((l, i) => {
          phi += theta[i];
          x += l * Math.cos(phi);
          y += l * Math.sin(phi);
        });
        const fk = forwardKinematics(chain, theta);
        expect(fk.position[0]).toBeCloseTo(x, 14);
        expect(fk.position[1]).toBeCloseTo(y, 14);
        const E = fk.endFrame; // column-major: x-axis of the end frame is (E[0], E[1], E[2])
        expect(
          maxAbsDiff(
            new Matrix([[E[0], E[1], E[2]]]),
            new Matrix([[Math.cos(phi), Math.sin(phi), 0]]),
          ),
        ).toBeLessThan(1e-14);
      }
    }
  });

  it('names θ1…, hinge axis z, and the given base', () => {
    const spec = fromPlanarLengths([1, 2], { name: 'arm', base: { xyz: [0, 0, 1] } });
    expect(spec.name).toBe('arm');
    expect(spec.joints.map((j) => j.name)).toEqual(['θ1', 'θ2']);
    expect(spec.joints.map((j) => j.axis)).toEqual([
      [0, 0, 1],
      [0, 0, 1],
    ]);
    expect(forwardKinematics(createChain(spec), [0, 0]).position).toEqual([3, 0, 1]);
  });

  it('bad lengths throw a RangeError naming the index', () => {
    expect(() => fromPlanarLengths([1, NaN])).toThrow(RangeError);
    expect(() => fromPlanarLengths([1, NaN])).toThrow(
      /lengths\[1\] must be a finite length ≥ 0 \(got NaN\)/,
    );
    expect(() => fromPlanarLengths([-0.5])).toThrow(/lengths\[0\] .*got -0\.5/);
    expect(() => fromPlanarLengths([1, 2, Infinity])).toThrow(/lengths\[2\] /);
    expect(() => fromPlanarLengths([1, '2' as unknown as number])).toThrow(/lengths\[1\] /);
    expect(() => fromPlanarLengths([])).toThrow(RangeError);
    expect(() => fromPlanarLengths('12' as unknown as number[])).toThrow(RangeError);
  });
});

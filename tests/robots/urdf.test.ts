/**
 * chainFromURDF: the URDF semantics (joint order and names, continuous, fixed folding, the
 * roll-pitch-yaw convention, axes) checked against textbook transforms built here with ml-matrix,
 * and every refused input in a test of its own, its error naming the element and its line.
 * (The comparison with Orocos KDL on whole robots is tests/robots/kdl.test.ts.)
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Matrix } from 'ml-matrix';
import {
  chainFromURDF,
  defaultTip,
  defaultTips,
  parseURDF,
  URDFError,
  usableTips,
} from '../../src/robots/index.ts';
import { createChain } from '../../src/solver/chain.ts';
import { forwardKinematics } from '../../src/solver/kinematics.ts';
import { mulberry32 } from '../helpers/random.ts';

/** The bundled robots (public/robots), as the pages fetch them. */
const ROBOTS = new URL('../../public/robots', import.meta.url).pathname;

// ---------------------------------------------------------------------------------------------
// Textbook homogeneous transforms, 4×4 row-major (ml-matrix)
// ---------------------------------------------------------------------------------------------
const c = Math.cos,
  s = Math.sin;
const Rx = (t: number) =>
  new Matrix([
    [1, 0, 0, 0],
    [0, c(t), -s(t), 0],
    [0, s(t), c(t), 0],
    [0, 0, 0, 1],
  ]);
const Ry = (t: number) =>
  new Matrix([
    [c(t), 0, s(t), 0],
    [0, 1, 0, 0],
    [-s(t), 0, c(t), 0],
    [0, 0, 0, 1],
  ]);
const Rz = (t: number) =>
  new Matrix([
    [c(t), -s(t), 0, 0],
    [s(t), c(t), 0, 0],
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
/** URDF's origin: Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll) (the fixed axes x, then y, then z). */
const origin = (xyz: number[], rpy: number[]) =>
  T(xyz[0], xyz[1], xyz[2]).mmul(Rz(rpy[2])).mmul(Ry(rpy[1])).mmul(Rx(rpy[0]));
/** Rotation by t about unit axis a (Rodrigues), 4×4. */
const rot = (a: number[], t: number) => {
  const K = new Matrix([
    [0, -a[2], a[1], 0],
    [a[2], 0, -a[0], 0],
    [-a[1], a[0], 0, 0],
    [0, 0, 0, 0],
  ]);
  return Matrix.eye(4)
    .add(K.clone().mul(s(t)))
    .add(K.mmul(K).mul(1 - c(t)));
};
/** The project's column-major frame as a row-major ml-matrix. */
const asMatrix = (f: Float64Array) =>
  new Matrix(
    Array.from({ length: 4 }, (_, r) => Array.from({ length: 4 }, (_, k) => f[4 * k + r])),
  );
const maxDiff = (a: Matrix, b: Matrix) => Math.max(...a.sub(b).abs().to1DArray());

/** A robot from links and joints written briefly: joint = [name, type, parent, child, inner XML]. */
function robot(
  joints: [string, string, string, string, string][],
  extraLinks: string[] = [],
): string {
  const links = new Set<string>(extraLinks);
  for (const j of joints) links.add(j[2]).add(j[3]);
  return [
    '<?xml version="1.0"?>',
    '<robot name="test">',
    ...[...links].map((l) => `  <link name="${l}"/>`),
    ...joints.map(
      ([n, t, p, ch, inner]) =>
        `  <joint name="${n}" type="${t}">\n    <parent link="${p}"/>\n    <child link="${ch}"/>\n    ${inner}\n  </joint>`,
    ),
    '</robot>',
  ].join('\n');
}
const LIM = '<limit lower="-2" upper="2.5" effort="1" velocity="1"/>';

/** The error thrown by f, which must be a URDFError. */
function urdfError(f: () => unknown): URDFError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(URDFError);
    return e as URDFError;
  }
  throw new Error('expected a URDFError, nothing was thrown');
}
/** The line (from 1) of the first line of `text` that contains `needle`. */
const lineOf = (text: string, needle: string) =>
  text.split('\n').findIndex((l) => l.includes(needle)) + 1;

describe('chainFromURDF: semantics', () => {
  const text = robot([
    ['mount', 'fixed', 'world', 'base', '<origin xyz="0.1 0 0.2" rpy="0 0 0.5"/>'],
    [
      'shoulder',
      'revolute',
      'base',
      'upper',
      `<origin xyz="0 0 0.3" rpy="0.2 -0.4 1.1"/><axis xyz="0 0 2"/>${LIM}`,
    ],
    [
      'bracket',
      'fixed',
      'upper',
      'bracket_link',
      '<origin xyz="0.05 0.02 0" rpy="1.5707963267948966 0 0"/>',
    ],
    ['elbow', 'continuous', 'bracket_link', 'fore', '<origin xyz="0.4 0 0"/><axis xyz="1 1 0"/>'],
    [
      'slide',
      'prismatic',
      'fore',
      'carriage',
      `<origin rpy="0 0.3 0"/><axis xyz="0 0 1"/><limit lower="0" upper="0.2"/>`,
    ],
    ['wrist', 'revolute', 'carriage', 'hand', `<origin xyz="0 0 0.1"/>${LIM}`],
    ['flange', 'fixed', 'hand', 'tcp', '<origin xyz="0 0 0.07" rpy="3.141592653589793 0 0"/>'],
  ]);

  it('the movable joints from the root to the tip, in order, named as in the URDF, with their types and limits', () => {
    const spec = chainFromURDF(text, { tip: 'tcp' });
    expect(spec.name).toBe('test');
    expect(spec.joints.map((j) => j.name)).toEqual(['shoulder', 'elbow', 'slide', 'wrist']);
    expect(spec.joints.map((j) => j.type)).toEqual([
      'revolute',
      'revolute',
      'prismatic',
      'revolute',
    ]);
    // continuous: a revolute joint without limits
    expect(spec.joints.map((j) => j.limits)).toEqual([[-2, 2.5], undefined, [0, 0.2], [-2, 2.5]]);
    // a serial chain: no parents given (each joint's is the one before it)
    expect(spec.joints.every((j) => j.parent === undefined)).toBe(true);
  });

  it('axes normalised; a missing axis is (1, 0, 0)', () => {
    const spec = chainFromURDF(text, { tip: 'tcp' });
    expect(spec.joints[0].axis).toEqual([0, 0, 1]);
    expect(spec.joints[1].axis[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(spec.joints[1].axis[1]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(spec.joints[3].axis).toEqual([1, 0, 0]);
  });

  it('FK equals the URDF product of textbook transforms (fixed joints folded, rpy = Rz·Ry·Rx) to 1e-14 at random poses', () => {
    const chain = createChain(chainFromURDF(text, { tip: 'tcp' }));
    const rand = mulberry32(2301);
    const u = [Math.SQRT1_2, Math.SQRT1_2, 0];
    for (let k = 0; k < 20; k++) {
      const q = [4 * rand() - 2, 6 * rand() - 3, 0.2 * rand(), 4 * rand() - 2];
      // T_tcp = mount · shoulder(q0) · bracket · elbow(q1) · slide(q2) · wrist(q3) · flange
      const expected = origin([0.1, 0, 0.2], [0, 0, 0.5])
        .mmul(origin([0, 0, 0.3], [0.2, -0.4, 1.1]))
        .mmul(Rz(q[0]))
        .mmul(origin([0.05, 0.02, 0], [Math.PI / 2, 0, 0]))
        .mmul(origin([0.4, 0, 0], [0, 0, 0]))
        .mmul(rot(u, q[1]))
        .mmul(origin([0, 0, 0], [0, 0.3, 0]))
        .mmul(T(0, 0, q[2]))
        .mmul(origin([0, 0, 0.1], [0, 0, 0]))
        .mmul(Rx(q[3]))
        .mmul(origin([0, 0, 0.07], [Math.PI, 0, 0]));
      expect(maxDiff(asMatrix(forwardKinematics(chain, q).endFrame), expected)).toBeLessThan(1e-14);
    }
  });

  it('a joint whose origin has no fixed joint before it keeps the file’s numbers exactly', () => {
    const spec = chainFromURDF(text, { tip: 'tcp' });
    expect(spec.joints[2].origin).toEqual({ xyz: [0, 0, 0], rpy: [0, 0.3, 0] });
    expect(spec.joints[3].origin).toEqual({ xyz: [0, 0, 0.1], rpy: [0, 0, 0] });
  });

  it('the default tip is the leaf with the most movable joints; tip chooses another; root starts lower', () => {
    const branched = robot([
      ['a', 'revolute', 'base', 'l1', LIM],
      ['b', 'revolute', 'l1', 'l2', LIM],
      ['c', 'revolute', 'l2', 'l3', LIM],
      ['d', 'fixed', 'l1', 'camera', ''],
    ]);
    expect(chainFromURDF(branched).joints.map((j) => j.name)).toEqual(['a', 'b', 'c']);
    const cam = chainFromURDF(branched, { tip: 'camera' });
    expect(cam.joints.map((j) => j.name)).toEqual(['a']);
    expect(chainFromURDF(branched, { root: 'l1', tip: 'l3' }).joints.map((j) => j.name)).toEqual([
      'b',
      'c',
    ]);
  });

  it('tips: a tree with one effector per tip (named as the link), shared joints once, parents before children', () => {
    const tree = robot([
      ['hip', 'revolute', 'pelvis', 'thigh', `<origin xyz="0 0 1"/>${LIM}`],
      ['split', 'fixed', 'thigh', 'fork', '<origin xyz="0 0 0.5"/>'],
      ['left', 'revolute', 'fork', 'left_shin', `<origin xyz="0 0.2 0"/><axis xyz="0 1 0"/>${LIM}`],
      ['left_foot_joint', 'fixed', 'left_shin', 'left_foot', '<origin xyz="0 0 -0.4"/>'],
      ['right', 'continuous', 'fork', 'right_shin', '<origin xyz="0 -0.2 0"/><axis xyz="0 1 0"/>'],
    ]);
    const spec = chainFromURDF(tree, { tips: ['left_foot', 'right_shin'] });
    expect(spec.joints.map((j) => [j.name, j.parent])).toEqual([
      ['hip', null],
      ['left', 0],
      ['right', 0],
    ]);
    expect(spec.tool).toBeUndefined();
    expect(spec.effectors).toEqual([
      { name: 'left_foot', parent: 1, origin: { xyz: [0, 0, -0.4], rpy: [0, 0, 0] } },
      { name: 'right_shin', parent: 2, origin: { xyz: [0, 0, 0], rpy: [0, 0, 0] } },
    ]);
    // the fixed split folded into both branches' origins
    expect(spec.joints[1].origin!.xyz).toEqual([0, 0.2, 0.5]);
    const chain = createChain(spec);
    expect(chain.effectors.names).toEqual(['left_foot', 'right_shin']);
  });

  it('a mimic joint off the path (a second finger) is read and left out', () => {
    const gripper = robot([
      ['arm', 'revolute', 'base', 'hand', LIM],
      ['finger1', 'prismatic', 'hand', 'f1', '<axis xyz="0 1 0"/><limit lower="0" upper="0.04"/>'],
      [
        'finger2',
        'prismatic',
        'hand',
        'f2',
        '<axis xyz="0 -1 0"/><limit lower="0" upper="0.04"/><mimic joint="finger1" multiplier="1" offset="0"/>',
      ],
    ]);
    expect(chainFromURDF(gripper, { tip: 'f1' }).joints.map((j) => j.name)).toEqual([
      'arm',
      'finger1',
    ]);
    expect(parseURDF(gripper).joints[2].mimic).toMatchObject({
      joint: 'finger1',
      multiplier: 1,
      offset: 0,
    });
  });

  it('the default tip is the hand where short fingers part, not a finger; usableTips lists the links a chain can end on', () => {
    const t = robot([
      ['arm', 'revolute', 'base', 'hand', LIM],
      ['cam', 'fixed', 'base', 'camera', ''],
      // first in the file and as deep as f1 (a mimic joint is a coordinate too: its leader is off the path)
      [
        'finger2',
        'prismatic',
        'hand',
        'f2',
        '<limit lower="0" upper="0.04"/><mimic joint="finger1"/>',
      ],
      ['finger1', 'prismatic', 'hand', 'f1', '<limit lower="0" upper="0.04"/>'],
    ]);
    const r = parseURDF(t);
    expect(defaultTip(r, r.root)).toBe('hand');
    expect(usableTips(r)).toEqual(['hand', 'f2', 'f1']);
    // the bundled Panda: its hand (7 joints), not its left finger (8, the deepest usable leaf)
    const panda = parseURDF(readFileSync(`${ROBOTS}/panda/panda_arm_hand.urdf`, 'utf8'));
    expect(defaultTip(panda, panda.root)).toBe('panda_hand');
    expect(
      chainFromURDF(readFileSync(`${ROBOTS}/panda/panda_arm_hand.urdf`, 'utf8')).joints,
    ).toHaveLength(7);
    // with no usable leaf the default is the deepest leaf all the same, and its error says why
    const only = robot([
      ['free', 'floating', 'base', 'body', ''],
      ['a', 'revolute', 'body', 'l1', LIM],
    ]);
    expect(urdfError(() => chainFromURDF(only)).message).toMatch(/<joint name="free"> is floating/);
  });

  it('the default tip counts coordinates (a mimic of a joint on the path adds none), and limbs that part at the body are not fingers', () => {
    const t = robot([
      ['waist', 'revolute', 'base', 'body', LIM],
      // first in the file and the deepest, four joints but three coordinates: m3 follows m2
      ['m1', 'revolute', 'body', 'a1', LIM],
      ['m2', 'revolute', 'a1', 'a2', LIM],
      ['m3', 'revolute', 'a2', 'a3', `${LIM}<mimic joint="m2"/>`],
      ['n1', 'revolute', 'body', 'b1', LIM],
      ['n2', 'revolute', 'b1', 'b2', LIM],
      ['n3', 'revolute', 'b2', 'b3', LIM],
    ]);
    const r = parseURDF(t);
    // body has two branches of three joints: limbs, so the leaf b3 (waist, n1, n2, n3: four coordinates)
    expect(defaultTip(r, r.root)).toBe('b3');
    expect(chainFromURDF(t).joints.map((j) => j.name)).toEqual(['waist', 'n1', 'n2', 'n3']);
    // the a3 branch is a chain like any other: four joints, three coordinates
    const a3 = createChain(chainFromURDF(t, { tip: 'a3' }));
    expect([a3.jointCount, a3.n]).toEqual([4, 3]);
    // a flange with fixed frames only (the iiwa's link 7: two tool frames) is not a hand either
    const iiwa = parseURDF(readFileSync(`${ROBOTS}/iiwa14/iiwa14_no_collision.urdf`, 'utf8'));
    expect(defaultTip(iiwa, iiwa.root)).toBe('iiwa_link_ee_kuka');
  });

  it('defaultTips: the usable leaves in document order (not a fixed-only leaf; one behind a mimic joint is one)', () => {
    const t = robot([
      ['hipL', 'revolute', 'pelvis', 'thighL', LIM],
      ['kneeL', 'revolute', 'thighL', 'footL', LIM],
      // a leaf on fixed joints only: no movable joint between it and the root
      ['imu', 'fixed', 'pelvis', 'imu_link', ''],
      ['hipR', 'revolute', 'pelvis', 'thighR', LIM],
      ['kneeR', 'revolute', 'thighR', 'footR', LIM],
      ['toe', 'fixed', 'footR', 'toeR', ''],
      ['mim', 'revolute', 'thighR', 'tail', `${LIM}<mimic joint="hipR"/>`],
    ]);
    const r = parseURDF(t);
    expect(defaultTips(r)).toEqual(['footL', 'toeR', 'tail']);
    // below another root, its leaves only
    expect(defaultTips(r, 'thighL')).toEqual(['footL']);
    // the tree they give: one effector per tip, named as the link, 5 joints, 4 coordinates (mim follows hipR)
    const spec = chainFromURDF(t, { tips: defaultTips(r) });
    expect(spec.effectors?.map((e) => e.name)).toEqual(['footL', 'toeR', 'tail']);
    expect(spec.joints.map((j) => j.name)).toEqual(['hipL', 'kneeL', 'hipR', 'kneeR', 'mim']);
    expect(spec.joints[4].mimic).toEqual({ joint: 2, multiplier: 1, offset: 0 });
    // no usable leaf: defaultTip's choice, whose error names what is wrong
    const only = robot([
      ['free', 'floating', 'base', 'body', ''],
      ['a', 'revolute', 'body', 'l1', LIM],
    ]);
    const ro = parseURDF(only);
    expect(defaultTips(ro)).toEqual(['l1']);
    expect(urdfError(() => chainFromURDF(only, { tips: defaultTips(ro) })).message).toMatch(
      /<joint name="free"> is floating/,
    );
  });

  it('XML details: comments, entities, single quotes, CDATA, a DOCTYPE and elements URDF does not use pass', () => {
    const t = `<?xml version="1.0"?>
<!DOCTYPE robot [ <!ELEMENT robot ANY> ]>
<!-- a <comment> with > in it -->
<robot name='a &amp; b'>
  <link name="l0"><visual><geometry><mesh filename="x.dae"/></geometry></visual></link>
  <link name="l1"><![CDATA[ <not a tag> ]]></link>
  <transmission name="t"><joint name="j"/></transmission>
  <joint name="j" type="continuous"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/></joint>
</robot>`;
    const spec = chainFromURDF(t);
    expect(spec.name).toBe('a & b');
    expect(spec.joints.map((j) => j.name)).toEqual(['j']);
  });
});

describe('chainFromURDF: bad input is refused, naming the element and its line', () => {
  it('not XML', () => {
    const t = '<robot name="r">\n  <link name="a">\n</robot>';
    const e = urdfError(() => chainFromURDF(t));
    expect(e.message).toMatch(/not well-formed XML/);
    expect(e.message).toMatch(/<\/robot> does not match <link> \(opened on line 2\)/);
    expect(e.line).toBe(3);
  });

  it('plain text, not XML at all', () => {
    const e = urdfError(() => chainFromURDF('hello robot'));
    expect(e.message).toMatch(
      /^line 1: the file is not well-formed XML: text "hello robot" outside the root element/,
    );
  });

  it('no <robot>', () => {
    const e = urdfError(() =>
      chainFromURDF('<?xml version="1.0"?>\n<sdf version="1.6"><model name="m"/></sdf>'),
    );
    expect(e.element).toBe('<sdf>');
    expect(e.line).toBe(2);
    expect(e.message).toMatch(/a URDF file’s is <robot>/);
  });

  it('a tip that is not a link', () => {
    const t = robot([['a', 'revolute', 'base', 'l1', LIM]]);
    const e = urdfError(() => chainFromURDF(t, { tip: 'hand' }));
    expect(e.element).toBe('<robot name="test">');
    expect(e.line).toBe(2);
    expect(e.message).toMatch(/has no <link name="hand"> to be the tip/);
  });

  it('a root that is not a link, and a tip not below the root', () => {
    const t = robot([
      ['a', 'revolute', 'base', 'l1', LIM],
      ['b', 'revolute', 'base', 'l2', LIM],
    ]);
    expect(urdfError(() => chainFromURDF(t, { root: 'nowhere' })).message).toMatch(
      /has no <link name="nowhere"> to be the root/,
    );
    const e = urdfError(() => chainFromURDF(t, { root: 'l1', tip: 'l2' }));
    expect(e.element).toBe('<link name="l2">');
    expect(e.line).toBe(lineOf(t, '<link name="l2"/>'));
    expect(e.message).toMatch(/is not below the root link "l1"/);
  });

  it('a link with two parents', () => {
    const t = robot([
      ['a', 'revolute', 'base', 'l1', LIM],
      ['b', 'revolute', 'l1', 'l2', LIM],
      ['c', 'revolute', 'base', 'l2', LIM],
    ]);
    const e = urdfError(() => chainFromURDF(t));
    expect(e.element).toBe('<joint name="c">');
    expect(e.line).toBe(lineOf(t, '<joint name="c"'));
    expect(e.message).toMatch(/already the child of <joint name="b"> on line \d+/);
  });

  it('a loop (every link with one parent, so no root reaches it)', () => {
    const t = robot([
      ['a', 'revolute', 'base', 'l1', LIM],
      ['b', 'revolute', 'l2', 'l3', LIM],
      ['c', 'revolute', 'l3', 'l2', LIM],
    ]);
    const e = urdfError(() => chainFromURDF(t));
    expect(e.element).toMatch(/^<joint name="[bc]">$/);
    expect(e.line).toBe(lineOf(t, e.element.slice(0, -1)));
    expect(e.message).toMatch(/closes a loop of links/);
  });

  it('a floating joint on the path', () => {
    const t = robot([
      ['free', 'floating', 'world', 'body', ''],
      ['a', 'revolute', 'body', 'l1', LIM],
    ]);
    const e = urdfError(() => chainFromURDF(t, { tip: 'l1' }));
    expect(e.element).toBe('<joint name="free">');
    expect(e.line).toBe(lineOf(t, '<joint name="free"'));
    expect(e.message).toMatch(/is floating .* lies on the path to "l1"/);
  });

  it('a planar joint on the path', () => {
    const t = robot([
      ['a', 'revolute', 'base', 'l1', LIM],
      ['slider', 'planar', 'l1', 'puck', '<axis xyz="0 0 1"/>'],
    ]);
    const e = urdfError(() => chainFromURDF(t, { tip: 'puck' }));
    expect(e.element).toBe('<joint name="slider">');
    expect(e.line).toBe(lineOf(t, '<joint name="slider"'));
    expect(e.message).toMatch(/is planar/);
    // off the path it is no obstacle
    expect(chainFromURDF(t, { tip: 'l1' }).joints.map((j) => j.name)).toEqual(['a']);
  });

  it('a loop of mimic joints', () => {
    const t = robot([
      ['a', 'revolute', 'base', 'l1', `${LIM}<mimic joint="c"/>`],
      ['b', 'revolute', 'l1', 'l2', `${LIM}<mimic joint="a" multiplier="-2" offset="0.1"/>`],
      ['c', 'revolute', 'l2', 'l3', `${LIM}<mimic joint="b"/>`],
    ]);
    const e = urdfError(() => chainFromURDF(t, { tip: 'l3' }));
    // followed from a, the first on the path: a → c → b, whose mimic leads back to a
    expect(e.element).toBe('<joint name="b">: <mimic>');
    expect(e.line).toBe(lineOf(t, '<mimic joint="a"'));
    expect(e.message).toMatch(/closes a loop of mimic joints \(a → c → b → a\)/);
  });

  it('a mimic of a fixed joint', () => {
    const t = robot([
      ['bolt', 'fixed', 'base', 'l0', ''],
      ['a', 'revolute', 'l0', 'l1', `${LIM}<mimic joint="bolt"/>`],
    ]);
    const e = urdfError(() => chainFromURDF(t, { tip: 'l1' }));
    expect(e.element).toBe('<joint name="a">: <mimic>');
    expect(e.line).toBe(lineOf(t, '<mimic'));
    expect(e.message).toMatch(/follows "bolt", a fixed joint, which has no value to follow/);
  });

  it("a mimic joint whose limits its leader's cannot meet", () => {
    // b's limits [2, 3] against q_b = θ_a with θ_a in [0, 1]; b below a, or beside it on the base
    const pair = (bParent: string) =>
      robot([
        ['a', 'revolute', 'base', 'l1', '<limit lower="0" upper="1"/>'],
        ['b', 'revolute', bParent, 'l2', '<limit lower="2" upper="3"/><mimic joint="a"/>'],
      ]);
    const t = pair('l1');
    const e = urdfError(() => chainFromURDF(t, { tip: 'l2' }));
    expect(e.element).toBe('<joint name="b">');
    expect(e.line).toBe(lineOf(t, '<joint name="b"'));
    expect(e.message).toMatch(
      /joints\[1\]\.limits cannot be met within the range of joints\[0\] and its other followers/,
    );
    // the leader off the path: its follower stands for it, and the same limits are refused there
    const f = urdfError(() => chainFromURDF(pair('base'), { tip: 'l2' }));
    expect(f.element).toBe('<joint name="b">');
    expect(f.message).toMatch(
      /cannot meet while it follows "a" within that joint's limits \[0, 1\]/,
    );
  });

  it('a non-finite number (nan in an origin)', () => {
    const t = robot([['a', 'revolute', 'base', 'l1', `<origin xyz="0 nan 1"/>${LIM}`]]);
    const e = urdfError(() => chainFromURDF(t));
    expect(e.element).toBe('<joint name="a">: <origin>');
    expect(e.line).toBe(lineOf(t, '<origin'));
    expect(e.message).toMatch(/xyz="0 nan 1" must be 3 finite numbers \("nan" is not\)/);
  });

  it('a number that overflows to infinity (a limit of 1e999)', () => {
    const t = robot([['a', 'prismatic', 'base', 'l1', '<limit lower="0" upper="1e999"/>']]);
    const e = urdfError(() => chainFromURDF(t));
    expect(e.element).toBe('<joint name="a">: <limit>');
    expect(e.message).toMatch(/upper="1e999" must be a finite number/);
  });

  it('an axis of the wrong length, and a zero axis', () => {
    const t = robot([['a', 'revolute', 'base', 'l1', `<axis xyz="0 1"/>${LIM}`]]);
    expect(urdfError(() => chainFromURDF(t)).message).toMatch(
      /<joint name="a">: <axis> xyz="0 1" must be 3 finite numbers/,
    );
    const z = robot([['a', 'revolute', 'base', 'l1', `<axis xyz="0 0 0"/>${LIM}`]]);
    const e = urdfError(() => chainFromURDF(z));
    expect(e.line).toBe(lineOf(z, '<axis'));
    expect(e.message).toMatch(/is the zero vector/);
  });

  it('an unknown joint type, and a revolute joint without <limit>', () => {
    const t = robot([['a', 'hinge', 'base', 'l1', '']]);
    expect(urdfError(() => chainFromURDF(t)).message).toMatch(/<joint name="a"> has type "hinge"/);
    const u = robot([['a', 'revolute', 'base', 'l1', '']]);
    expect(urdfError(() => chainFromURDF(u)).message).toMatch(/is revolute and has no <limit/);
  });

  it('a joint naming a link that does not exist', () => {
    const t =
      '<robot name="r">\n<link name="a"/>\n<joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint>\n</robot>';
    const e = urdfError(() => chainFromURDF(t));
    expect(e.line).toBe(3);
    expect(e.message).toMatch(/<joint name="j"> has <child link="b"\/>, which is no <link>/);
  });

  it('a path with no movable joint', () => {
    const t = robot([
      ['a', 'revolute', 'base', 'l1', LIM],
      ['cam', 'fixed', 'base', 'camera', ''],
    ]);
    const e = urdfError(() => chainFromURDF(t, { tip: 'camera' }));
    expect(e.element).toBe('<link name="camera">');
    expect(e.message).toMatch(/has no movable joint between it and the root link "base"/);
  });

  it('a chain the solver refuses names the URDF joint', () => {
    const t = robot([['a', 'prismatic', 'base', 'l1', '<limit lower="0" upper="1e9"/>']]);
    const e = urdfError(() => chainFromURDF(t));
    expect(e.element).toBe('<joint name="a">');
    expect(e.message).toMatch(/gives a chain the solver refuses: joints\[0\]\.limits\[1\]/);
  });
});

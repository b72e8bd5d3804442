/**
 * The visual model of a URDF (src/robots/visuals.ts): each <visual> read as written, every bad
 * one refused naming its element and line, each link placed on the chain frame it rides on (the
 * placement checked against the textbook product of the URDF's transforms built here with
 * ml-matrix, at random θ), and mesh paths resolved against an address or the files at hand.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Matrix } from 'ml-matrix';
import {
  chainFromURDF,
  linkAttachments,
  meshFormat,
  parseURDF,
  readVisuals,
  resolveMesh,
  URDFError,
} from '../../src/robots/index.ts';
import { createChain } from '../../src/solver/chain.ts';
import { computeFrames } from '../../src/solver/kinematics.ts';
import { mulberry32 } from '../helpers/random.ts';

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
const Tr = (v: number[]) =>
  new Matrix([
    [1, 0, 0, v[0]],
    [0, 1, 0, v[1]],
    [0, 0, 1, v[2]],
    [0, 0, 0, 1],
  ]);
/** URDF's origin: Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll). */
const origin = (xyz: number[], rpy: number[]) =>
  Tr(xyz).mmul(Rz(rpy[2])).mmul(Ry(rpy[1])).mmul(Rx(rpy[0]));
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
const asMatrix = (f: Float64Array, o = 0) =>
  new Matrix(
    Array.from({ length: 4 }, (_, r) => Array.from({ length: 4 }, (_, k) => f[o + 4 * k + r])),
  );
const maxDiff = (a: Matrix, b: Matrix) => Math.max(...a.sub(b).abs().to1DArray());

function urdfError(f: () => unknown): URDFError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(URDFError);
    return e as URDFError;
  }
  throw new Error('expected a URDFError, nothing was thrown');
}
const lineOf = (text: string, needle: string) =>
  text.split('\n').findIndex((l) => l.includes(needle)) + 1;

/** A robot with one link `a` holding the given visual XML. */
const oneLink = (visual: string) =>
  `<robot name="v">\n  <link name="a">\n    <visual>\n${visual}\n    </visual>\n  </link>\n</robot>`;

describe('readVisuals', () => {
  it('reads origins, the four geometries, scales and colours (inline and named)', () => {
    const text = `<robot name="v">
  <material name="orange"><color rgba="1 0.5 0 1"/></material>
  <link name="a">
    <visual>
      <origin xyz="0.1 0.2 0.3" rpy="0.5 0 -1"/>
      <geometry><mesh filename="package://pkg/meshes/a.STL" scale="0.001 0.001 0.002"/></geometry>
      <material name="orange"/>
    </visual>
    <visual><geometry><box size="1 2 3"/></geometry><material name="m"><color rgba="0 0 1 0.5"/></material></visual>
  </link>
  <link name="b"/>
  <link name="c">
    <visual><geometry><cylinder radius="0.05" length="0.4"/></geometry></visual>
    <visual><origin xyz="0 0 1"/><geometry><sphere radius="0.1"/></geometry></visual>
  </link>
</robot>`;
    const v = readVisuals(text);
    expect(v.map((x) => [x.link, x.geometry.kind, x.line])).toEqual([
      ['a', 'mesh', lineOf(text, '<visual>')],
      ['a', 'box', lineOf(text, 'box')],
      ['c', 'cylinder', lineOf(text, 'cylinder')],
      ['c', 'sphere', lineOf(text, 'sphere')],
    ]);
    expect(v[0].origin).toEqual({ xyz: [0.1, 0.2, 0.3], rpy: [0.5, 0, -1] });
    expect(v[0].geometry).toEqual({
      kind: 'mesh',
      filename: 'package://pkg/meshes/a.STL',
      scale: [0.001, 0.001, 0.002],
    });
    expect(v[0].color).toEqual([1, 0.5, 0, 1]);
    expect(v[1].geometry).toEqual({ kind: 'box', size: [1, 2, 3] });
    expect(v[1].color).toEqual([0, 0, 1, 0.5]);
    expect(v[2].geometry).toEqual({ kind: 'cylinder', radius: 0.05, length: 0.4 });
    expect(v[2].color).toBeNull();
    expect(v[3].origin).toEqual({ xyz: [0, 0, 1], rpy: [0, 0, 0] });
    expect(v[3].geometry).toEqual({ kind: 'sphere', radius: 0.1 });
  });

  it('reads the bundled Panda’s eleven mesh visuals', () => {
    const v = readVisuals(readFileSync('public/robots/panda/panda_arm_hand.urdf', 'utf8'));
    expect(v.map((x) => x.link)).toEqual([
      ...[0, 1, 2, 3, 4, 5, 6, 7].map((k) => `panda_link${k}`),
      'panda_hand',
      'panda_leftfinger',
      'panda_rightfinger',
    ]);
    for (const x of v)
      expect(meshFormat((x.geometry as { filename: string }).filename)).toBe('gltf');
  });

  const bad: [string, string, string, RegExp][] = [
    ['no geometry', '<origin xyz="0 0 0"/>', '<visual>', /<visual> has no <geometry>/],
    [
      'an empty geometry',
      '<geometry><capsule/></geometry>',
      '<geometry>',
      /none of <mesh>.*<capsule>/,
    ],
    [
      'two shapes',
      '<geometry><box size="1 1 1"/><sphere radius="1"/></geometry>',
      '<geometry>',
      /2 shapes \(<box>, <sphere>\)/,
    ],
    ['a mesh without a file', '<geometry><mesh/></geometry>', '<mesh', /<mesh> has no filename/],
    [
      'a scale of two numbers',
      '<geometry><mesh filename="a.stl" scale="1 1"/></geometry>',
      '<mesh',
      /scale="1 1" must be 3 finite numbers/,
    ],
    [
      'a box of negative size',
      '<geometry><box size="1 -1 1"/></geometry>',
      '<box',
      /size="1 -1 1" must be 3 positive numbers/,
    ],
    [
      'a cylinder without length',
      '<geometry><cylinder radius="1"/></geometry>',
      '<cylinder',
      /has no length/,
    ],
    [
      'a sphere of radius NaN',
      '<geometry><sphere radius="NaN"/></geometry>',
      '<sphere',
      /radius="NaN"/,
    ],
    [
      'an origin that is not numbers',
      '<origin xyz="0 zero 0"/><geometry><sphere radius="1"/></geometry>',
      '<origin',
      /<origin> xyz="0 zero 0" must be 3 finite numbers/,
    ],
    [
      'a colour out of range',
      '<geometry><sphere radius="1"/></geometry><material name="m"><color rgba="2 0 0 1"/></material>',
      '<color',
      /rgba="2 0 0 1" must be four numbers from 0 to 1/,
    ],
    [
      'two origins',
      '<origin/><origin/><geometry><sphere radius="1"/></geometry>',
      '<origin/><origin/>',
      /a second <origin>/,
    ],
  ];
  for (const [what, xml, needle, message] of bad)
    it(`refuses ${what}, naming the link, the element and the line`, () => {
      const text = oneLink(`      ${xml}`);
      const e = urdfError(() => readVisuals(text));
      expect(e.message).toMatch(message);
      expect(e.element).toMatch(/^<link name="a">: </);
      // the line of the element at fault (the <visual> on line 3, its content on line 4)
      expect(e.line).toBe(lineOf(text, needle));
    });

  it('refuses text that is not XML, and a root that is not <robot>, with the line', () => {
    expect(urdfError(() => readVisuals('<robot>\n<link>')).message).toMatch(/not well-formed XML/);
    const e = urdfError(() => readVisuals('\n<sdf/>'));
    expect([e.line, e.element]).toEqual([2, '<sdf>']);
  });
});

describe('linkAttachments', () => {
  // a chain of two movable joints with a fixed link after the tip, a fixed bracket between them,
  // and a branch off the path (a finger on a prismatic joint, drawn at θ = 0) and a side link
  const J = {
    j1: { xyz: [0, 0, 0.3], rpy: [0.2, -0.1, 0.4], axis: [0, 0, 1] },
    bracket: { xyz: [0.1, 0, 0.05], rpy: [0, 0.3, 0] },
    j2: { xyz: [0, 0.2, 0.1], rpy: [-0.5, 0, 0.2], axis: [0, 0.6, 0.8] },
    tool: { xyz: [0, 0, 0.15], rpy: [0, 0, 1.1] },
    finger: { xyz: [0.02, 0, 0.05], rpy: [0, 0, 0.3], axis: [1, 0, 0] },
    side: { xyz: [0, -0.1, 0], rpy: [0.7, 0, 0] },
  };
  const o = (k: keyof typeof J) =>
    `<origin xyz="${J[k].xyz.join(' ')}" rpy="${J[k].rpy.join(' ')}"/>`;
  const text = `<robot name="t">
  <link name="base"/><link name="l1"/><link name="l1b"/><link name="l2"/><link name="tip"/>
  <link name="finger"/><link name="side"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/>${o('j1')}<axis xyz="0 0 1"/></joint>
  <joint name="bracket" type="fixed"><parent link="l1"/><child link="l1b"/>${o('bracket')}</joint>
  <joint name="j2" type="revolute"><parent link="l1b"/><child link="l2"/>${o('j2')}<axis xyz="0 0.6 0.8"/><limit lower="-3" upper="3"/></joint>
  <joint name="tool" type="fixed"><parent link="l2"/><child link="tip"/>${o('tool')}</joint>
  <joint name="finger" type="prismatic"><parent link="tip"/><child link="finger"/>${o('finger')}<axis xyz="1 0 0"/><limit lower="0" upper="0.04"/></joint>
  <joint name="side" type="fixed"><parent link="base"/><child link="side"/>${o('side')}</joint>
</robot>`;
  const O = (k: keyof typeof J) => origin(J[k].xyz, J[k].rpy);

  it('places every link as the textbook product of the URDF transforms, at random θ', () => {
    const robot = parseURDF(text);
    const chain = createChain(chainFromURDF(text, { tip: 'tip' }));
    expect(chain.jointNames).toEqual(['j1', 'j2']);
    const at = linkAttachments(robot, chain.jointNames);
    expect(at.map((a) => [a.link, a.frame])).toEqual([
      ['base', -1],
      ['l1', 0],
      ['l1b', 0],
      ['l2', 1],
      ['tip', 1],
      ['finger', 1],
      ['side', -1],
    ]);
    const rand = mulberry32(23);
    const frames = new Float64Array(16 * chain.frameCount);
    for (let trial = 0; trial < 20; trial++) {
      const th = [6 * rand() - 3, 6 * rand() - 3];
      computeFrames(chain, th, frames);
      // the textbook world frames of the links (the finger's joint at θ = 0)
      const l1 = O('j1').mmul(rot(J.j1.axis, th[0]));
      const l2 = l1.mmul(O('bracket')).mmul(O('j2')).mmul(rot(J.j2.axis, th[1]));
      const want: Record<string, Matrix> = {
        base: Matrix.eye(4),
        l1,
        l1b: l1.mmul(O('bracket')),
        l2,
        tip: l2.mmul(O('tool')),
        finger: l2.mmul(O('tool')).mmul(O('finger')),
        side: O('side'),
      };
      for (const a of at) {
        const T = a.frame < 0 ? Matrix.eye(4) : asMatrix(frames, 16 * a.frame);
        expect(maxDiff(T.mmul(asMatrix(a.offset)), want[a.link]), a.link).toBeLessThan(1e-12);
      }
    }
  });

  it('leaves out the links that are not below the root', () => {
    const robot = parseURDF(text);
    const chain = createChain(chainFromURDF(text, { root: 'l1b', tip: 'tip' }));
    expect(linkAttachments(robot, chain.jointNames, 'l1b').map((a) => a.link)).toEqual([
      'l1b',
      'l2',
      'tip',
      'finger',
    ]);
  });
});

describe('resolveMesh', () => {
  const address = 'https://example.org/robots/arm/urdf/arm.urdf';
  it('resolves a relative path and an absolute URL against the URDF’s address', () => {
    expect(resolveMesh('../meshes/a.stl', { address })).toEqual({
      kind: 'url',
      urls: ['https://example.org/robots/arm/meshes/a.stl'],
    });
    expect(resolveMesh('https://cdn.example.org/b.glb', { address })).toEqual({
      kind: 'url',
      urls: ['https://cdn.example.org/b.glb'],
    });
  });
  it('turns package:// into the candidates beside and above the URDF, longest tail first', () => {
    expect(resolveMesh('package://arm_description/meshes/visual/a.dae', { address })).toEqual({
      kind: 'url',
      urls: [
        'https://example.org/robots/arm/urdf/meshes/visual/a.dae',
        'https://example.org/robots/arm/meshes/visual/a.dae',
        'https://example.org/robots/arm/urdf/visual/a.dae',
        'https://example.org/robots/arm/visual/a.dae',
        'https://example.org/robots/arm/urdf/a.dae',
        'https://example.org/robots/arm/a.dae',
      ],
    });
  });
  it('says a file: address is on another computer', () => {
    const r = resolveMesh('file:///home/me/a.stl', { address });
    expect(r.kind).toBe('missing');
    expect((r as { reason: string }).reason).toMatch(/file:\/\/\/home\/me\/a\.stl.*folder/);
  });
  const files = [
    'arm/urdf/arm.urdf',
    'arm/meshes/visual/a.stl',
    'arm/meshes/collision/a.stl',
    'arm/meshes/b.dae',
  ];
  const dropped = { path: 'arm/urdf/arm.urdf', files };
  it('matches a package path’s tail against the files at hand (the longest match)', () => {
    expect(resolveMesh('package://arm/meshes/visual/a.stl', dropped)).toEqual({
      kind: 'file',
      path: 'arm/meshes/visual/a.stl',
    });
    expect(resolveMesh('package://other_name/meshes/b.dae', dropped)).toEqual({
      kind: 'file',
      path: 'arm/meshes/b.dae',
    });
    expect(resolveMesh('/opt/ros/share/arm/meshes/visual/a.stl', dropped)).toEqual({
      kind: 'file',
      path: 'arm/meshes/visual/a.stl',
    });
  });
  it('resolves a relative path against the URDF’s folder among the files, and names a missing one', () => {
    expect(resolveMesh('../meshes/b.dae', dropped)).toEqual({
      kind: 'file',
      path: 'arm/meshes/b.dae',
    });
    // files chosen without their folders: a relative path matched by its tail
    expect(
      resolveMesh('../meshes/b.dae', { path: 'arm.urdf', files: ['arm.urdf', 'b.dae'] }),
    ).toEqual({
      kind: 'file',
      path: 'b.dae',
    });
    expect(resolveMesh('../meshes/c.stl', dropped)).toEqual({
      kind: 'missing',
      reason: 'no file arm/meshes/c.stl among the files opened with the URDF',
    });
    expect(
      resolveMesh('package://arm/meshes/visual/z.stl', { path: 'arm.urdf', files: ['arm.urdf'] }),
    ).toEqual({
      kind: 'missing',
      reason: 'no file z.stl among the files opened with the URDF',
    });
  });
  it('knows the formats by extension, in any case', () => {
    expect(['a.STL', 'b.dae', 'c.glb', 'd.gltf', 'e.obj', 'f.ply', 'g'].map(meshFormat)).toEqual([
      'stl',
      'dae',
      'glb',
      'gltf',
      'obj',
      null,
      null,
    ]);
  });
});

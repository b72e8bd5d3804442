/**
 * exportAnimationGLB (issue 12, item 6): a keyframed chain animation as .glb, read back with
 * three's GLTFLoader in Node and played with an AnimationMixer. The strong check: at every frame
 * every joint's and effector's world frame in the loaded file is the solver's computeFrames at
 * that frame's θ (and the independent ml-matrix referenceTreeFK), and every link of the skinned
 * mesh ends at its child joint.
 *
 * Tolerance: the keyframes and vertices are float32 in glTF (the static node transforms are JSON
 * doubles). A float32 quaternion is off by up to ~6e-8 rad, so over a path of ~10 joints and ~2 m
 * of links a position is off by ~1e-6 m: positions are checked to 1e-5 m, rotation matrix entries
 * to 1e-5.
 */
import {
  AnimationMixer,
  LoopOnce,
  Matrix4,
  type Object3D,
  QuaternionKeyframeTrack,
  SkinnedMesh,
  Vector3,
  VectorKeyframeTrack,
} from 'three';
import type { GLTF } from 'three/addons/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, it } from 'vitest';
import { type Chain, createChain, JOINT_PRISMATIC } from '../../src/solver/chain.ts';
import { computeFrames } from '../../src/solver/kinematics.ts';
import { TREE_PRESETS } from '../../src/solver/treePresets.ts';
import type { ChainSpec } from '../../src/solver/types.ts';
import {
  BASE_BONE_NAME,
  buildChainAnimation,
  DEFAULT_CLIP_NAME,
  exportAnimationGLB,
} from '../../src/scene/gltf/exportGLB.ts';
import { glbJSON, type GLTFJson, installGLTFNodeGlobals, parseGLB } from '../helpers/gltfNode.ts';
import { referenceTreeFK } from '../helpers/referenceTreeFK.ts';

const POS_TOL = 1e-5,
  ROT_TOL = 1e-5;

beforeAll(() => {
  installGLTFNodeGlobals();
});

/** F frames lerped from `home` to home + δ (δ_j = 0 for the held joints), at uneven times. */
function sample(
  chain: Chain,
  home: readonly number[],
  delta: (j: number) => number,
  F: number,
): { times: number[]; thetas: Float64Array } {
  const n = chain.n;
  const times = Array.from({ length: F }, (_, f) => 0.1 * f + 0.01 * f * f);
  const thetas = new Float64Array(F * n);
  for (let f = 0; f < F; f++) {
    const s = F === 1 ? 0 : f / (F - 1);
    // an ease (not linear in s): the frames are not all on one line through θ space
    const w = s * s * (3 - 2 * s);
    for (let j = 0; j < n; j++) thetas[f * n + j] = home[j] + w * delta(j);
  }
  return { times, thetas };
}

/** The joints whose value is not the same in every frame. */
function varying(chain: Chain, thetas: ArrayLike<number>, F: number): number[] {
  const out: number[] = [];
  for (let j = 0; j < chain.n; j++)
    for (let f = 1; f < F; f++)
      if (thetas[f * chain.n + j] !== thetas[j]) {
        out.push(j);
        break;
      }
  return out;
}

interface Loaded {
  gltf: GLTF;
  json: GLTFJson;
  byNode: Map<number, Object3D>;
  glb: ArrayBuffer;
}

async function exportAndLoad(
  chain: Chain,
  times: ArrayLike<number>,
  thetas: ArrayLike<number>,
  options?: Parameters<typeof exportAnimationGLB>[3],
): Promise<Loaded> {
  const glb = await exportAnimationGLB(chain, times, thetas, options);
  expect(glb).toBeInstanceOf(ArrayBuffer);
  const json = glbJSON(glb);
  const gltf = await parseGLB(glb);
  const byNode = new Map<number, Object3D>();
  gltf.scene.traverse((o) => {
    const a = gltf.parser.associations.get(o);
    if (a?.nodes !== undefined) byNode.set(a.nodes, o);
  });
  return { gltf, json, byNode, glb };
}

/**
 * The glTF node of each joint and effector, from the JSON (the raw names): joint j among the
 * children of its parent's node (base for a root), effector e among its joint's; each node used
 * once (a joint and an effector may share a name).
 */
function treeNodes(
  json: GLTFJson,
  chain: Chain,
  baseNode: number,
): { joints: number[]; effectors: number[] } {
  const used = new Set<number>();
  const child = (parent: number, name: string, what: string): number => {
    const hit = (json.nodes[parent].children ?? []).find(
      (c) => !used.has(c) && json.nodes[c].name === name,
    );
    expect(
      hit,
      `${what} "${name}" under node ${parent} ("${json.nodes[parent].name}")`,
    ).toBeDefined();
    used.add(hit!);
    return hit!;
  };
  const joints: number[] = [];
  for (let j = 0; j < chain.n; j++)
    joints.push(
      child(
        chain.parents[j] < 0 ? baseNode : joints[chain.parents[j]],
        chain.jointNames[j],
        'joint',
      ),
    );
  const effectors = chain.effectors.names.map((name, e) =>
    child(joints[chain.effectors.parents[e]], name, 'effector'),
  );
  return { joints, effectors };
}

/** The skinned primitives of the loaded file (one per material: the links, the joint cubes). */
function skinnedMeshes(gltf: GLTF): SkinnedMesh[] {
  const out: SkinnedMesh[] = [];
  gltf.scene.traverse((o) => {
    if ((o as SkinnedMesh).isSkinnedMesh) out.push(o as SkinnedMesh);
  });
  return out;
}

/** Pose the loaded scene at frame f with a fresh mixer (LoopOnce, clamped: the last key is not wrapped to the first). */
function poseAt(gltf: GLTF, t: number): void {
  const mixer = new AnimationMixer(gltf.scene);
  const action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  mixer.setTime(t);
  gltf.scene.updateMatrixWorld(true);
}

/**
 * The full check of one export: the JSON's structure (one animation, one channel per varying
 * joint, F keys each at the times, node names), and at every frame the world frames of the bones
 * against computeFrames (chain frame: the top node's inverse applied), and the mesh's links.
 */
async function checkExport(
  chain: Chain,
  spec: ChainSpec,
  times: number[],
  thetas: Float64Array,
  yUp = true,
) {
  const F = times.length,
    n = chain.n,
    m = chain.effectors.count;
  const loaded = await exportAndLoad(chain, times, thetas, yUp ? undefined : { yUp: false });
  const { gltf, json, byNode } = loaded;
  expect(json.asset.version).toBe('2.0');

  // one animation, a channel per varying joint, on the right node and path, F keys at the times
  const moving = varying(chain, thetas, F);
  expect(moving.length).toBeGreaterThan(0);
  expect(moving.length).toBeLessThan(n); // some joints are held
  expect(json.animations).toHaveLength(1);
  const anim = json.animations![0];
  expect(anim.name).toBe(DEFAULT_CLIP_NAME);
  expect(anim.channels).toHaveLength(moving.length);
  const top = json.nodes.findIndex((nd) => nd.name === chain.name && nd.children !== undefined);
  const baseNode = json.nodes[top].children!.find((c) => json.nodes[c].name === BASE_BONE_NAME)!;
  expect(baseNode).toBeDefined();
  // (treeNodes also checks the tree: each joint's node under its parent's, each effector's under its joint's)
  const { joints: jointNodes, effectors: effNodes } = treeNodes(json, chain, baseNode);
  const channelJoints = anim.channels.map((c) => jointNodes.indexOf(c.target.node));
  expect(channelJoints.sort((a, b) => a - b)).toEqual(moving);
  for (const c of anim.channels) {
    const j = jointNodes.indexOf(c.target.node);
    const prismatic = chain.types[j] === JOINT_PRISMATIC;
    expect(c.target.path).toBe(prismatic ? 'translation' : 'rotation');
    const s = anim.samplers[c.sampler];
    expect(json.accessors[s.input].count).toBe(F);
    expect(json.accessors[s.output].count).toBe(F);
    expect(json.accessors[s.output].type).toBe(prismatic ? 'VEC3' : 'VEC4');
    expect(s.interpolation ?? 'LINEAR').toBe('LINEAR');
  }
  // one skin over base, joints and effectors, on a mesh node at the scene's root (glTF ignores a skinned mesh's own transform)
  const meshNode = json.nodes.findIndex((nd) => nd.skin !== undefined);
  expect((json.scenes as { nodes: number[] }[])[0].nodes).toEqual([top, meshNode]);
  expect(json.skins).toHaveLength(1);
  expect(new Set(json.skins![0].joints)).toEqual(new Set([baseNode, ...jointNodes, ...effNodes]));

  // the loaded clip: the times, float32
  expect(gltf.animations).toHaveLength(1);
  const clip = gltf.animations[0];
  expect(clip.tracks).toHaveLength(moving.length);
  for (const track of clip.tracks) {
    expect(track instanceof QuaternionKeyframeTrack || track instanceof VectorKeyframeTrack).toBe(
      true,
    );
    expect(Array.from(track.times)).toEqual(times.map(Math.fround));
  }

  // every frame: world frames = top · computeFrames, and = top · referenceTreeFK
  const topObj = byNode.get(top)!;
  const meshes = skinnedMeshes(gltf);
  expect(meshes.map((s) => (s.material as { name: string }).name)).toEqual(['links', 'joints']);
  const links = meshes[0];
  const frames = new Float64Array(16 * chain.frameCount);
  const T = new Matrix4(),
    W = new Matrix4(),
    got = new Vector3(),
    want = new Vector3();
  let worst = 0,
    worstRot = 0;
  for (let f = 0; f < F; f++) {
    const theta = thetas.subarray(f * n, (f + 1) * n);
    poseAt(gltf, times[f]);
    computeFrames(chain, theta, frames);
    const ref = referenceTreeFK(spec, theta);
    const topWorld = topObj.matrixWorld;
    if (yUp) {
      // the top node turns z up to y up: (x, y, z) ↦ (x, z, −y)
      const e = topWorld.elements;
      const expected = [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1];
      for (let i = 0; i < 16; i++) expect(e[i]).toBeCloseTo(expected[i], 12);
    } else {
      expect(topWorld.equals(new Matrix4())).toBe(true);
    }
    const nodes = [...jointNodes, ...effNodes];
    for (let k = 0; k < n + m; k++) {
      const obj = byNode.get(nodes[k])!;
      W.multiplyMatrices(topWorld, T.fromArray(frames, 16 * k));
      got.setFromMatrixPosition(obj.matrixWorld);
      want.setFromMatrixPosition(W);
      const d = got.distanceTo(want);
      worst = Math.max(worst, d);
      expect(
        d,
        `frame ${f}, ${k < n ? `joint "${chain.jointNames[k]}"` : `effector "${chain.effectors.names[k - n]}"`}`,
      ).toBeLessThan(POS_TOL);
      for (const c of [0, 1, 2, 4, 5, 6, 8, 9, 10])
        worstRot = Math.max(worstRot, Math.abs(obj.matrixWorld.elements[c] - W.elements[c]));
      // the independent reference agrees with the solver
      const R = k < n ? ref.frames[k] : ref.effectors[k - n].frame;
      for (let c = 0; c < 3; c++)
        expect(Math.abs(R.get(c, 3) - frames[16 * k + 12 + c])).toBeLessThan(1e-12);
    }
    // the links: every link from a bone to a child at a distance ends at that child: its far face's
    // corners are the vertices of the parent bone nearest the child, and their centroid is the child
    checkLinks(
      chain,
      links,
      frames,
      topWorld,
      f,
      byNode.get(baseNode)!,
      jointNodes.map((i) => byNode.get(i)!),
    );
  }
  expect(worstRot).toBeLessThan(ROT_TOL);
  return { worst, worstRot, glb: loaded.glb, json };
}

/** The skinned mesh at the current pose: each link's far end at its child joint or effector. */
function checkLinks(
  chain: Chain,
  mesh: SkinnedMesh,
  frames: Float64Array,
  topWorld: Matrix4,
  f: number,
  base: Object3D,
  joints: Object3D[],
): void {
  const n = chain.n,
    eff = chain.effectors;
  const pos = mesh.geometry.getAttribute('position'),
    skin = mesh.geometry.getAttribute('skinIndex'),
    weight = mesh.geometry.getAttribute('skinWeight');
  const bones = mesh.skeleton.bones;
  // the skinned vertices in world, grouped by bone
  const byBone = new Map<Object3D, Vector3[]>();
  const index = mesh.geometry.getIndex()!;
  const usedVerts = new Set<number>();
  for (let k = 0; k < index.count; k++) usedVerts.add(index.getX(k));
  for (const i of usedVerts) {
    expect(weight.getX(i)).toBe(1);
    const v = new Vector3().fromBufferAttribute(pos, i);
    mesh.applyBoneTransform(i, v);
    v.applyMatrix4(mesh.matrixWorld);
    const b = bones[skin.getX(i)];
    (byBone.get(b) ?? byBone.set(b, []).get(b)!).push(v);
  }
  const world = (k: number) =>
    new Vector3(frames[16 * k + 12], frames[16 * k + 13], frames[16 * k + 14]).applyMatrix4(
      topWorld,
    );
  const links: [Object3D, Vector3, Vector3][] = [];
  const boneOf = (j: number) => (j < 0 ? base : joints[j]);
  for (const b of [base, ...joints]) expect(bones).toContain(b);
  // a link ends at the child's origin, fixed in the parent's frame: T_parent · origin_j.xyz (for a
  // revolute joint P_j itself; a prismatic joint's P_j slides on from there)
  const T = new Matrix4();
  for (let j = 0; j < n; j++) {
    const p = chain.parents[j];
    const parentFrame = p < 0 ? T.fromArray(chain.base) : T.fromArray(frames, 16 * p);
    const from = new Vector3().setFromMatrixPosition(parentFrame).applyMatrix4(topWorld);
    const to = new Vector3(
      chain.fixed[16 * j + 12],
      chain.fixed[16 * j + 13],
      chain.fixed[16 * j + 14],
    )
      .applyMatrix4(parentFrame)
      .applyMatrix4(topWorld);
    if (chain.types[j] !== JOINT_PRISMATIC) expect(to.distanceTo(world(j))).toBeLessThan(1e-12);
    links.push([boneOf(p), from, to]);
  }
  for (let e = 0; e < eff.count; e++)
    links.push([boneOf(eff.parents[e]), world(eff.parents[e]), world(n + e)]);
  let checked = 0;
  for (const [bone, from, to] of links) {
    if (from.distanceTo(to) < 1e-9) continue;
    const verts = byBone.get(bone)!;
    expect(verts, `bone "${bone.name}"`).toBeDefined();
    const dist = verts.map((v) => v.distanceTo(to));
    const min = Math.min(...dist);
    const near = verts.filter((_, i) => dist[i] < min + 1e-5);
    // 4 corners, each in 3 faces (flat normals)
    expect(near.length, `frame ${f}: the link of "${bone.name}" ending at ${to.toArray()}`).toBe(
      12,
    );
    const c = near.reduce((a, v) => a.add(v), new Vector3()).divideScalar(near.length);
    expect(c.distanceTo(to)).toBeLessThan(POS_TOL);
    checked++;
  }
  expect(checked).toBeGreaterThan(0);
}

describe('exportAnimationGLB', () => {
  it('luxo (floating root): the loaded animation puts every joint and effector where computeFrames does', async () => {
    const preset = TREE_PRESETS.luxo();
    const chain = createChain(preset.spec);
    // hop: x forward, z up and a yaw; root y, pitch and roll held, the turntable held
    const delta = [0.4, 0, 0.25, 0.6, 0, 0, 0, -0.3, 0.5, 0.35];
    expect(delta).toHaveLength(chain.n);
    const { times, thetas } = sample(chain, preset.home, (j) => delta[j], 10);
    const { worst, worstRot } = await checkExport(chain, preset.spec, times, thetas);
    console.log(
      `luxo: worst position error ${worst.toExponential(2)} m, rotation entry ${worstRot.toExponential(2)}`,
    );
  });

  it('humanoid (floating root, 27 joints, 5 effectors): the same, and its size', async () => {
    const preset = TREE_PRESETS.humanoid();
    const chain = createChain(preset.spec);
    // every third joint held; the rest move by up to ±0.5 (the root by a step and a turn)
    const { times, thetas } = sample(
      chain,
      preset.home,
      (j) => (j % 3 === 1 ? 0 : 0.5 * Math.sin(1.7 * j + 0.3)),
      10,
    );
    const { worst, worstRot, glb, json } = await checkExport(chain, preset.spec, times, thetas);
    const triangles = json.meshes![0].primitives.reduce(
      (s, p) => s + json.accessors[p.indices!].count / 3,
      0,
    );
    console.log(
      `humanoid .glb: ${glb.byteLength} bytes (${chain.n} joints, ${chain.effectors.count} effectors, 10 frames, ` +
        `${json.animations![0].channels.length} channels, ${triangles} triangles); worst position error ${worst.toExponential(2)} m, rotation entry ${worstRot.toExponential(2)}`,
    );
    expect(glb.byteLength).toBeLessThan(200_000);
  });

  it("yUp: false writes the chain's coordinates unchanged", async () => {
    const preset = TREE_PRESETS.ytree();
    const chain = createChain(preset.spec);
    const { times, thetas } = sample(chain, preset.home, (j) => (j === 4 ? 0 : 0.3 + 0.1 * j), 5);
    await checkExport(chain, preset.spec, times, thetas, false);
  });

  it('prismatic joints, origins with rpy, skew axes, a base pose, and names with ".", "/" and a joint and an effector of one name', async () => {
    const spec: ChainSpec = {
      name: 'odd.names',
      base: { xyz: [0.1, -0.2, 0.3], rpy: [0.2, -0.1, 0.4] },
      joints: [
        {
          name: 'slide.x',
          type: 'prismatic',
          axis: [1, 1, 0],
          origin: { xyz: [0, 0, 0.1], rpy: [0.3, 0, 0] },
          limits: [-1, 1],
        },
        { name: 'a/b', axis: [0.2, 0.5, 1], origin: { xyz: [0.2, 0, 0.3], rpy: [0, 0.4, -0.2] } },
        { name: 'tip', axis: [0, 1, 0], origin: { xyz: [0, 0, 0.4] } },
        {
          name: 'side:[0]',
          parent: 0,
          type: 'prismatic',
          axis: [0, 0, 1],
          origin: { xyz: [0, 0.2, 0], rpy: [0, 0, 1] },
        },
      ],
      effectors: [
        { name: 'tip', parent: 2, origin: { xyz: [0.1, 0, 0.1], rpy: [0.5, 0.5, 0] } },
        { name: 'side', parent: 3, origin: { xyz: [0, 0, 0.15] } },
      ],
    };
    const chain = createChain(spec);
    const home = [0.1, 0.4, -0.3, 0.05];
    const { times, thetas } = sample(chain, home, (j) => [0.3, 1.2, 0, -0.2][j], 7);
    const { json } = await checkExport(chain, spec, times, thetas);
    const names = json.nodes.map((nd) => nd.name);
    for (const name of ['slide.x', 'a/b', 'tip', 'side:[0]', 'side']) expect(names).toContain(name);
    expect(names.filter((x) => x === 'tip')).toHaveLength(2);
  });

  it('the clip takes options.name; a held joint keeps its value in the node; no joint varying means no animation', async () => {
    const preset = TREE_PRESETS.ytree();
    const chain = createChain(preset.spec);
    const { times, thetas } = sample(chain, preset.home, (j) => (j < 2 ? 0.5 : 0), 3);
    const named = glbJSON(await exportAnimationGLB(chain, times, thetas, { name: 'wave' }));
    expect(named.animations![0].name).toBe('wave');
    expect(named.animations![0].channels).toHaveLength(2);

    // one frame: the pose, no animation (glTF forbids one without channels); the bones at θ
    const one = await exportAndLoad(chain, [0], preset.home);
    expect(one.json.animations).toBeUndefined();
    expect(one.gltf.animations).toHaveLength(0);
    one.gltf.scene.updateMatrixWorld(true);
    const frames = computeFrames(chain, preset.home, new Float64Array(16 * chain.frameCount));
    const topIndex = one.json.nodes.findIndex((nd) => nd.name === chain.name);
    const top = one.byNode.get(topIndex)!;
    const base = one.json.nodes[topIndex].children!.find(
      (c) => one.json.nodes[c].name === BASE_BONE_NAME,
    )!;
    const { joints } = treeNodes(one.json, chain, base);
    for (let j = 0; j < chain.n; j++) {
      const obj = one.byNode.get(joints[j])!;
      const want = new Vector3(
        frames[16 * j + 12],
        frames[16 * j + 13],
        frames[16 * j + 14],
      ).applyMatrix4(top.matrixWorld);
      expect(new Vector3().setFromMatrixPosition(obj.matrixWorld).distanceTo(want)).toBeLessThan(
        1e-12,
      );
    }
    // every frame the same: likewise
    const same = glbJSON(await exportAnimationGLB(chain, [0, 1], [...preset.home, ...preset.home]));
    expect(same.animations).toBeUndefined();
  });

  it('the scene before export: bones per joint and effector, tracks by uuid, a rigid skin, no NaN', () => {
    const preset = TREE_PRESETS.humanoid();
    const chain = createChain(preset.spec);
    const { times, thetas } = sample(chain, preset.home, (j) => 0.2 * ((j % 4) - 1.5), 4);
    const built = buildChainAnimation(chain, times, thetas);
    expect(built.joints.map((b) => b.name)).toEqual(chain.jointNames);
    expect(built.effectors.map((b) => b.name)).toEqual([...chain.effectors.names]);
    expect(built.clip!.tracks).toHaveLength(built.animated.length);
    built.clip!.tracks.forEach((t, i) => {
      expect(t.name.startsWith(built.joints[built.animated[i]].uuid)).toBe(true);
      expect(t.times).toHaveLength(4);
      expect(Array.from(t.values).every(Number.isFinite)).toBe(true);
    });
    const g = built.mesh.geometry;
    for (const name of ['position', 'normal', 'skinWeight'])
      expect(Array.from(g.getAttribute(name).array as Float32Array).every(Number.isFinite)).toBe(
        true,
      );
    expect(built.mesh.skeleton.bones).toHaveLength(1 + chain.n + chain.effectors.count);
  });

  describe('bad inputs throw errors that name the field', () => {
    const preset = TREE_PRESETS.luxo();
    const chain = createChain(preset.spec);
    const n = chain.n,
      home = preset.home;
    const two = [...home, ...home.map((v) => v + 0.1)];
    const cases: [string, () => Promise<ArrayBuffer>, RegExp][] = [
      ['no frames', () => exportAnimationGLB(chain, [], []), /times must hold at least one frame/],
      [
        'times not an array',
        () => exportAnimationGLB(chain, 3 as unknown as number[], home),
        /times must be an array/,
      ],
      ['a NaN time', () => exportAnimationGLB(chain, [0, NaN], two), /times\[1\] is NaN/],
      [
        'an infinite time',
        () => exportAnimationGLB(chain, [0, Infinity], two),
        /times\[1\] is Infinity/,
      ],
      [
        'a time beyond float32',
        () => exportAnimationGLB(chain, [0, 1e39], two),
        /times\[1\] is 1e\+39/,
      ],
      [
        'a negative first time',
        () => exportAnimationGLB(chain, [-1, 0], two),
        /times\[0\] is -1; glTF needs times ≥ 0/,
      ],
      [
        'times not increasing',
        () => exportAnimationGLB(chain, [1, 1], two),
        /times\[1\] \(1\) is not after times\[0\] \(1\)/,
      ],
      [
        'times decreasing',
        () => exportAnimationGLB(chain, [1, 0.5], two),
        /times\[1\] \(0.5\) is not after times\[0\]/,
      ],
      [
        'times equal in float32',
        () => exportAnimationGLB(chain, [1, 1 + 1e-9], two),
        /not after times\[0\].*in float32/,
      ],
      [
        'thetas too short',
        () => exportAnimationGLB(chain, [0, 1], home),
        new RegExp(`thetas has ${n} entries; F × n = 2 × ${n} = ${2 * n}`),
      ],
      [
        'thetas not an array',
        () => exportAnimationGLB(chain, [0], 'x' as unknown as number[]),
        /thetas must be an array/,
      ],
      [
        'a NaN joint value',
        () =>
          exportAnimationGLB(
            chain,
            [0, 1],
            two.map((v, i) => (i === n + 7 ? NaN : v)),
          ),
        /thetas\[17\] \(frame 1, joint 7 "base hinge"\) is NaN/,
      ],
      [
        'an infinite joint value',
        () =>
          exportAnimationGLB(
            chain,
            [0],
            home.map((v, i) => (i === 0 ? -Infinity : v)),
          ),
        /thetas\[0\] \(frame 0, joint 0 "root x"\) is -Infinity/,
      ],
      [
        'a prismatic value out of range',
        () =>
          exportAnimationGLB(
            chain,
            [0],
            home.map((v, i) => (i === 2 ? 1e12 : v)),
          ),
        /thetas \(frame 0\) θ\[2\] \(joint "root z"\) is 1000000000000; a prismatic joint's value must lie within/,
      ],
      [
        'a bad name',
        () => exportAnimationGLB(chain, [0], home, { name: '' }),
        /options\.name must be a non-empty string/,
      ],
      [
        'a bad yUp',
        () => exportAnimationGLB(chain, [0], home, { yUp: 1 as unknown as boolean }),
        /options\.yUp must be true or false/,
      ],
      [
        'no chain',
        () => exportAnimationGLB(null as unknown as Chain, [0], home),
        /chain must be a Chain/,
      ],
    ];
    for (const [what, run, message] of cases) {
      it(what, async () => {
        await expect(run()).rejects.toThrow(RangeError);
        await expect(run()).rejects.toThrow(message);
      });
    }
  });
});

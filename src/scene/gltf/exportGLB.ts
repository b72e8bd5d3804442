/**
 * A keyframed animation of a chain as glTF 2.0 binary (.glb), for Blender and other DCC tools
 * (issue 12, item 6).
 *
 * The scene mirrors the chain's tree, one THREE.Bone per joint, named after it:
 *
 *   <chain name>            (an Object3D: the chain's z-up world turned to glTF's y-up, see yUp)
 *   └─ base                 (a Bone at the chain's base pose M_0)
 *      └─ <root joint> …    (each joint a Bone under its parent; a root, parent −1, under base)
 *            └─ <effector>  (each effector a leaf Bone under its joint, at its origin)
 *   <chain name> links      (a SkinnedMesh over all those bones, a root node at the identity, as
 *                            glTF wants: a skinned mesh's own node transform is not used)
 *
 * A joint's local transform is ʲ⁻¹M_j = Trans(origin.xyz) · RPY(origin.rpy) · Motion_j(θ_j), so
 * that a bone's world transform is the solver's T_j (kinematics.ts), and an effector's its E_e:
 *   revolute:  position = origin.xyz,                  quaternion = q(RPY) · q(axis, θ)
 *   prismatic: position = origin.xyz + RPY · (θ axis), quaternion = q(RPY)
 *
 * The mesh is a SkinnedMesh whose every vertex is weighted 1 to one bone (rigid skinning): a thin
 * box from each joint (and the base) to each of its child joints and effectors, weighted to the
 * parent (the child's origin is fixed in the parent's frame), a cube at each effector and at each joint
 * (one per run of joints at one point, such as the floating root's six).
 * Blender imports it as an armature (the base, the joints and the effectors are its bones) with
 * the mesh skinned to it. The bind pose, and the nodes' static transforms, are the first frame.
 *
 * The animation: one AnimationClip with one track per joint whose value varies across the frames
 * (a QuaternionKeyframeTrack on a revolute bone's .quaternion, the full local rotation; a
 * VectorKeyframeTrack on a prismatic bone's .position), each with all F keyframes. A joint held
 * constant has no track: its value is in the node's transform. The tracks address the bones by
 * uuid, not by name, so that any name (a '.' or '/' in it, a joint and an effector of the same
 * name) binds to the right bone. glTF forbids an animation without channels: when no joint
 * varies (F = 1, or every joint held), the file has the pose of frame 0 and no animation.
 *
 * Precision: the nodes' static transforms are written as JSON doubles; the keyframes (times,
 * quaternions, positions) and the mesh are float32, as glTF stores them.
 *
 * Browser code: GLTFExporter is imported on first use (a chunk of its own in the build). Nothing
 * here touches the DOM except GLTFExporter's own use of Blob and FileReader.
 */
import {
  AnimationClip,
  Bone,
  BufferGeometry,
  Float32BufferAttribute,
  type KeyframeTrack,
  Matrix3,
  Matrix4,
  MeshStandardMaterial,
  Object3D,
  Quaternion,
  QuaternionKeyframeTrack,
  Scene,
  Skeleton,
  SkinnedMesh,
  Uint16BufferAttribute,
  Vector3,
  VectorKeyframeTrack,
} from 'three';
import { type Chain, JOINT_PRISMATIC } from '../../solver/index.ts';

/** The clip's name when options.name is not given. */
export const DEFAULT_CLIP_NAME = 'ik animation';
/** The name of the bone at the chain's base pose, the parent of every root joint. */
export const BASE_BONE_NAME = 'base';

export interface ExportGLBOptions {
  /** The animation clip's name (default DEFAULT_CLIP_NAME). */
  name?: string;
  /**
   * true (the default): the top node turns the chain's world, z up as in the app, to glTF's y up
   * (−90° about x: (x, y, z) ↦ (x, z, −y)), so that Blender, which turns glTF's y up back into its
   * own z up, shows the chain upright, in the app's coordinates. false: the chain's coordinates go
   * to the file unchanged (the top node is the identity).
   */
  yUp?: boolean;
}

/** The three.js scene of an animation, before export (buildChainAnimation). */
export interface ChainAnimationScene {
  scene: Scene;
  /** The top node (the y-up turn), parent of the base bone (the mesh is the top node's sibling). */
  top: Object3D;
  base: Bone;
  /** One bone per joint, in the chain's order. */
  joints: Bone[];
  /** One bone per effector, in the chain's order. */
  effectors: Bone[];
  mesh: SkinnedMesh;
  /** The clip, or null when no joint varies (glTF forbids an animation without channels). */
  clip: AnimationClip | null;
  /** The indices of the joints with a track, in the order of clip.tracks. */
  animated: number[];
}

/** A RangeError whose message names the field. */
function fail(message: string): never {
  throw new RangeError(`exportAnimationGLB: ${message}`);
}

function isArrayLike(v: unknown): v is ArrayLike<number> {
  return (Array.isArray(v) || ArrayBuffer.isView(v)) && !(v instanceof DataView);
}

/** Validate the inputs; returns F. */
function validate(
  chain: Chain,
  times: ArrayLike<number>,
  thetas: ArrayLike<number>,
  options: ExportGLBOptions | undefined,
): number {
  if (
    chain === null ||
    typeof chain !== 'object' ||
    !(chain.parents instanceof Int32Array) ||
    typeof chain.n !== 'number'
  ) {
    fail('chain must be a Chain (createChain)');
  }
  if (!isArrayLike(times)) fail('times must be an array of frame times in seconds');
  const F = times.length;
  if (F < 1) fail('times must hold at least one frame (F ≥ 1)');
  let prev = -Infinity;
  for (let f = 0; f < F; f++) {
    const t = times[f];
    if (typeof t !== 'number' || !Number.isFinite(t) || !Number.isFinite(Math.fround(t))) {
      fail(
        `times[${f}] is ${String(t)}; times must be finite seconds (within float32's range, as glTF stores them)`,
      );
    }
    if (f === 0 && t < 0) fail(`times[0] is ${t}; glTF needs times ≥ 0`);
    const t32 = Math.fround(t);
    if (!(t32 > prev)) {
      fail(
        `times[${f}] (${t}) is not after times[${f - 1}] (${times[f - 1]})${t > times[f - 1] ? ' in float32, as glTF stores times' : ''}; times must be strictly increasing`,
      );
    }
    prev = t32;
  }
  const n = chain.n;
  if (!isArrayLike(thetas))
    fail(`thetas must be an array of F × n = ${F} × ${n} joint values (row-major, frame by frame)`);
  if (thetas.length !== F * n) {
    fail(
      `thetas has ${thetas.length} entries; F × n = ${F} × ${n} = ${F * n} are needed (${F} frame${F === 1 ? '' : 's'} of the ${n} joints of "${chain.name}", row-major)`,
    );
  }
  for (let i = 0; i < F * n; i++) {
    const v = thetas[i];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      const f = Math.floor(i / n),
        j = i - f * n;
      fail(
        `thetas[${i}] (frame ${f}, joint ${j} "${chain.jointNames[j]}") is ${String(v)}; joint values must be finite numbers`,
      );
    }
  }
  // the prismatic values within the supported range: the chain's own check, one frame at a time
  for (let f = 0; f < F; f++) {
    const row = Array.prototype.slice.call(thetas, f * n, (f + 1) * n) as number[];
    try {
      chain.checkTheta(row, `thetas (frame ${f}) θ`);
    } catch (e) {
      fail((e as Error).message);
    }
  }
  if (options !== undefined && (options === null || typeof options !== 'object'))
    fail('options must be an object { name?, yUp? }');
  if (
    options?.name !== undefined &&
    (typeof options.name !== 'string' || options.name.length === 0 || options.name.length > 200)
  ) {
    fail(
      `options.name must be a non-empty string of at most 200 characters (got ${typeof options.name === 'string' ? `${options.name.length} characters` : typeof options.name})`,
    );
  }
  if (options?.yUp !== undefined && typeof options.yUp !== 'boolean')
    fail(`options.yUp must be true or false (got ${typeof options.yUp})`);
  return F;
}

/** The origin's rotation and translation of joint j (chain.fixed). */
function fixedPose(chain: Chain, j: number): { p: Vector3; q: Quaternion } {
  const m = new Matrix4().fromArray(chain.fixed, 16 * j);
  const p = new Vector3(),
    q = new Quaternion(),
    s = new Vector3();
  m.decompose(p, q, s);
  return { p, q: q.normalize() };
}

/** Set a joint's local transform at θ: origin · Motion(θ). */
function poseJoint(
  bone: Bone,
  chain: Chain,
  j: number,
  origin: { p: Vector3; q: Quaternion },
  theta: number,
  tmp: Quaternion,
  axis: Vector3,
): void {
  axis.fromArray(chain.axes, 3 * j);
  if (chain.types[j] === JOINT_PRISMATIC) {
    bone.quaternion.copy(origin.q);
    bone.position.copy(axis).multiplyScalar(theta).applyQuaternion(origin.q).add(origin.p);
  } else {
    bone.position.copy(origin.p);
    bone.quaternion.multiplyQuaternions(origin.q, tmp.setFromAxisAngle(axis, theta)).normalize();
  }
}

/** Geometry being gathered: positions, normals, one bone per vertex, indices, two groups. */
class RigidSkinBuilder {
  readonly positions: number[] = [];
  readonly normals: number[] = [];
  readonly bones: number[] = [];
  readonly indices: number[][] = [[], []];
  private readonly box = unitBox();
  private readonly v = new Vector3();
  private readonly nm = new Matrix3();

  /** The unit box [−½, ½]³ through `m` (its local frame in the mesh's space), weighted to bone `b`, in group g. */
  add(m: Matrix4, b: number, g: 0 | 1): void {
    const start = this.positions.length / 3,
      { p, n, idx } = this.box;
    this.nm.getNormalMatrix(m);
    for (let i = 0; i < p.length; i += 3) {
      this.v.set(p[i], p[i + 1], p[i + 2]).applyMatrix4(m);
      this.positions.push(this.v.x, this.v.y, this.v.z);
      this.v.set(n[i], n[i + 1], n[i + 2]).applyMatrix3(this.nm);
      const l = this.v.length();
      if (l > 0 && Number.isFinite(l)) this.v.divideScalar(l);
      else this.v.set(0, 0, 0);
      this.normals.push(this.v.x, this.v.y, this.v.z);
      this.bones.push(b);
    }
    for (const i of idx) this.indices[g].push(start + i);
  }

  geometry(): BufferGeometry {
    const g = new BufferGeometry(),
      count = this.positions.length / 3;
    g.setAttribute('position', new Float32BufferAttribute(this.positions, 3));
    g.setAttribute('normal', new Float32BufferAttribute(this.normals, 3));
    const skinIndex = new Uint16Array(4 * count),
      skinWeight = new Float32Array(4 * count);
    for (let i = 0; i < count; i++) {
      skinIndex[4 * i] = this.bones[i];
      skinWeight[4 * i] = 1;
    }
    g.setAttribute('skinIndex', new Uint16BufferAttribute(skinIndex, 4));
    g.setAttribute('skinWeight', new Float32BufferAttribute(skinWeight, 4));
    g.setIndex([...this.indices[0], ...this.indices[1]]);
    g.addGroup(0, this.indices[0].length, 0);
    g.addGroup(this.indices[0].length, this.indices[1].length, 1);
    return g;
  }
}

/** A unit box, 4 vertices per face (flat normals), 2 triangles per face, counter-clockwise outside. */
function unitBox(): { p: number[]; n: number[]; idx: number[] } {
  const p: number[] = [],
    n: number[] = [],
    idx: number[] = [];
  for (let axis = 0; axis < 3; axis++) {
    for (const s of [1, -1]) {
      const u = (axis + 1) % 3,
        w = (axis + 2) % 3,
        base = p.length / 3;
      // corners (u, w) ∈ {±½}², ordered so that (u × w)·(s e_axis) > 0 gives CCW seen from outside
      const corners =
        s > 0
          ? [
              [-1, -1],
              [1, -1],
              [1, 1],
              [-1, 1],
            ]
          : [
              [-1, -1],
              [-1, 1],
              [1, 1],
              [1, -1],
            ];
      for (const [cu, cw] of corners) {
        const v = [0, 0, 0],
          nv = [0, 0, 0];
        v[axis] = 0.5 * s;
        v[u] = 0.5 * cu;
        v[w] = 0.5 * cw;
        nv[axis] = s;
        p.push(...v);
        n.push(...nv);
      }
      idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
    }
  }
  return { p, n, idx };
}

/**
 * The three.js scene and clip of an animation (what exportAnimationGLB exports), the bones at
 * frame 0. Validates like exportAnimationGLB. Runs anywhere three.js runs (no DOM).
 */
export function buildChainAnimation(
  chain: Chain,
  times: ArrayLike<number>,
  thetas: ArrayLike<number>,
  options?: ExportGLBOptions,
): ChainAnimationScene {
  const F = validate(chain, times, thetas, options);
  const n = chain.n,
    eff = chain.effectors,
    m = eff.count;
  const scene = new Scene();
  scene.name = chain.name;
  const top = new Object3D();
  top.name = chain.name;
  if (options?.yUp !== false) top.quaternion.setFromAxisAngle(new Vector3(1, 0, 0), -Math.PI / 2);
  scene.add(top);

  // the bones: base, joints (parents first: parent(j) < j), effectors
  const base = new Bone();
  base.name = BASE_BONE_NAME;
  new Matrix4().fromArray(chain.base).decompose(base.position, base.quaternion, base.scale);
  base.scale.set(1, 1, 1);
  top.add(base);
  // joints, not coordinates: with mimic joints θ (n per frame) drives jointCount bones,
  // q_j = a_j·θ_c(j) + b_j
  const nJ = chain.jointCount;
  const rows = Array.from(
    { length: F },
    (_, f) => Array.prototype.slice.call(thetas, f * n, (f + 1) * n) as number[],
  );
  const qOf = (f: number, j: number): number => chain.jointValue(rows[f], j);
  const origins = Array.from({ length: nJ }, (_, j) => fixedPose(chain, j));
  const tmpQ = new Quaternion(),
    axis = new Vector3();
  const joints: Bone[] = [];
  for (let j = 0; j < nJ; j++) {
    const bone = new Bone();
    bone.name = chain.frameNames[j];
    poseJoint(bone, chain, j, origins[j], qOf(0, j), tmpQ, axis);
    (chain.parents[j] < 0 ? base : joints[chain.parents[j]]).add(bone);
    joints.push(bone);
  }
  const effectors: Bone[] = [];
  for (let e = 0; e < m; e++) {
    const bone = new Bone();
    bone.name = eff.names[e];
    new Matrix4()
      .fromArray(eff.origins, 16 * e)
      .decompose(bone.position, bone.quaternion, bone.scale);
    bone.scale.set(1, 1, 1);
    bone.quaternion.normalize();
    joints[eff.parents[e]].add(bone);
    effectors.push(bone);
  }

  // the mesh, bound at frame 0: boxes from each bone to its children, cubes at the joints and effectors
  const mesh = new SkinnedMesh(new BufferGeometry(), [
    new MeshStandardMaterial({ name: 'links', color: 0x8a94a6, metalness: 0.1, roughness: 0.6 }),
    new MeshStandardMaterial({ name: 'joints', color: 0xe8883a, metalness: 0.1, roughness: 0.5 }),
  ]);
  mesh.name = `${chain.name} links`;
  scene.add(mesh);
  scene.updateMatrixWorld(true);
  const all: Bone[] = [base, ...joints, ...effectors];
  const meshInverse = mesh.matrixWorld.clone().invert();
  // the segments, in their parent's frame: [parent's skeleton index, end point]
  const segments: [number, Vector3][] = [];
  for (let j = 0; j < nJ; j++)
    segments.push([chain.parents[j] < 0 ? 0 : 1 + chain.parents[j], origins[j].p.clone()]);
  for (let e = 0; e < m; e++)
    segments.push([1 + eff.parents[e], new Vector3().fromArray(eff.origins, 16 * e + 12)]);
  let total = 0,
    count = 0;
  for (const [, d] of segments) {
    const l = d.length();
    if (l > 0) {
      total += l;
      count++;
    }
  }
  // a size from the chain's links: 8% of their mean length (the scale when it has none)
  const r = 0.08 * (count > 0 ? total / count : chain.scale);
  const builder = new RigidSkinBuilder();
  const local = new Matrix4(),
    inMesh = new Matrix4(),
    q = new Quaternion(),
    zAxis = new Vector3(0, 0, 1);
  const dir = new Vector3(),
    mid = new Vector3(),
    size = new Vector3();
  for (const [b, d] of segments) {
    const l = d.length();
    if (!(l > 1e-9 * r)) continue;
    dir.copy(d).divideScalar(l);
    q.setFromUnitVectors(zAxis, dir);
    local.compose(mid.copy(d).multiplyScalar(0.5), q, size.set(r, r, l));
    builder.add(inMesh.multiplyMatrices(meshInverse, all[b].matrixWorld).multiply(local), b, 0);
  }
  // a cube at each joint, but not at one with a child joint at its own origin (the floating
  // root's six, a 3-axis shoulder): that child's cube is there
  const coincident = new Uint8Array(nJ);
  for (let j = 0; j < nJ; j++)
    if (chain.parents[j] >= 0 && !(origins[j].p.length() > 1e-9 * r))
      coincident[chain.parents[j]] = 1;
  for (let b = 1; b < all.length; b++) {
    if (b <= nJ && coincident[b - 1]) continue;
    const s = b <= nJ ? 2.2 * r : 1.6 * r;
    local.makeScale(s, s, s);
    builder.add(inMesh.multiplyMatrices(meshInverse, all[b].matrixWorld).multiply(local), b, 1);
  }
  mesh.geometry = builder.geometry();
  mesh.geometry.computeBoundingBox();
  mesh.geometry.computeBoundingSphere();
  const skeleton = new Skeleton(all);
  mesh.bind(skeleton, mesh.matrixWorld.clone());

  // the tracks: one per joint that varies, all F keyframes
  const animated: number[] = [];
  const tracks: KeyframeTrack[] = [];
  const keyTimes = Float32Array.from({ length: F }, (_, f) => times[f]);
  const probe = new Bone();
  for (let j = 0; j < nJ; j++) {
    let varies = false;
    for (let f = 1; f < F && !varies; f++) if (qOf(f, j) !== qOf(0, j)) varies = true;
    if (!varies) continue;
    animated.push(j);
    const prismatic = chain.types[j] === JOINT_PRISMATIC,
      k = prismatic ? 3 : 4;
    const values = new Float32Array(k * F);
    let px = 0,
      py = 0,
      pz = 0,
      pw = 1;
    for (let f = 0; f < F; f++) {
      poseJoint(probe, chain, j, origins[j], qOf(f, j), tmpQ, axis);
      if (prismatic) {
        values[3 * f] = probe.position.x;
        values[3 * f + 1] = probe.position.y;
        values[3 * f + 2] = probe.position.z;
      } else {
        // q and −q are the same rotation: keep consecutive keys in one hemisphere, for the slerp between them
        const qq = probe.quaternion;
        const sign = f > 0 && qq.x * px + qq.y * py + qq.z * pz + qq.w * pw < 0 ? -1 : 1;
        [px, py, pz, pw] = [sign * qq.x, sign * qq.y, sign * qq.z, sign * qq.w];
        values[4 * f] = px;
        values[4 * f + 1] = py;
        values[4 * f + 2] = pz;
        values[4 * f + 3] = pw;
      }
    }
    // by uuid (hex and '-'), not by name: a name may hold PropertyBinding's reserved '.', ':', '/', '[]'
    const target = joints[j].uuid;
    tracks.push(
      prismatic
        ? new VectorKeyframeTrack(`${target}.position`, keyTimes, values)
        : new QuaternionKeyframeTrack(`${target}.quaternion`, keyTimes, values),
    );
  }
  const clip =
    tracks.length > 0 ? new AnimationClip(options?.name ?? DEFAULT_CLIP_NAME, -1, tracks) : null;
  return { scene, top, base, joints, effectors, mesh, clip, animated };
}

/**
 * The animation as a .glb: the chain's bones posed by `thetas` (F × n, row-major: frame f's joint
 * values at f·n … f·n + n − 1) at `times` (F seconds, strictly increasing, from 0 or later), with
 * a rigidly skinned mesh of the links. Throws a RangeError naming the field for bad inputs.
 */
export async function exportAnimationGLB(
  chain: Chain,
  times: ArrayLike<number>,
  thetas: ArrayLike<number>,
  options?: ExportGLBOptions,
): Promise<ArrayBuffer> {
  const built = buildChainAnimation(chain, times, thetas, options);
  let result: ArrayBuffer | { [key: string]: unknown };
  try {
    const { GLTFExporter } = await import('three/examples/jsm/exporters/GLTFExporter.js');
    result = await new GLTFExporter().parseAsync(built.scene, {
      binary: true,
      trs: true,
      onlyVisible: false,
      animations: built.clip ? [built.clip] : [],
    });
  } finally {
    built.mesh.geometry.dispose();
    for (const mat of built.mesh.material as MeshStandardMaterial[]) mat.dispose();
  }
  if (!(result instanceof ArrayBuffer))
    throw new Error('exportAnimationGLB: GLTFExporter did not return binary glTF');
  return result;
}

/**
 * A tree chain (a character) drawn from its frames, as a body: a limb from each joint's parent
 * (or the base) to it and from each effector's joint to the effector, as thick as its length
 * suggests (BODY_RADIUS_PER_LENGTH, within [BODY_RADIUS_MIN, BODY_RADIUS_MAX] × the marker size),
 * the joints as short cylinders along their axes u_j just wider than the limb they end, and the
 * parts the effectors' names say: a head ('head'), a lamp's shade ('shade') and its base plate
 * ('foot' on the joint of a vertical turntable). A sphere per effector and a goal per effector,
 * both in the effector's colour (EFFECTOR_COLORS, Okabe–Ito, cycled), with a line from each
 * effector to its goal; a pinned effector's goal is a cube, a free one a core inside a ring: they
 * differ by shape, not by colour alone. A goal is drawn at least GOAL_MIN_PX across on screen
 * whatever the camera's distance (and the drag's grab radius, 4× it, follows).
 *
 * Joints and limbs are one merged mesh each (two draw calls for any tree). update() allocates
 * nothing: module-level scratch objects.
 */
import { worldPerPixel } from './pixels.ts';
import {
  BackSide,
  Color,
  CylinderGeometry,
  BoxGeometry,
  Group,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  Quaternion,
  SphereGeometry,
  TorusGeometry,
  Vector3,
  type Camera,
  type Material,
} from 'three';
import type { Chain } from '../solver/index.ts';
import { type Theme, effectorColor } from '../theme/palette.ts';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import type { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { MergedInstances } from './mergedInstances.ts';
import { jointAxis } from './armView.ts';
import { FatSegmentsGeometry } from './fatSegments.ts';

/** The effector-to-goal line's width, CSS px (× the theme's thickness). */
export const GOAL_LINE_PX = 2;

/** A limb's radius: this × its length, within [BODY_RADIUS_MIN, BODY_RADIUS_MAX] × the marker size r. */
export const BODY_RADIUS_PER_LENGTH = 0.12;
export const BODY_RADIUS_MIN = 0.9;
export const BODY_RADIUS_MAX = 3;
/** A joint's cylinder: this × the radius of the limb that ends at it (at least the marker size). */
export const JOINT_OVER_LIMB = 1.3;
/** The smallest on-screen diameter of a goal's ring, CSS px (a mouse's target; the grab radius is 4× the goal's). */
export const GOAL_MIN_PX = 24;
/** The ring's outer diameter in units of the goal's scale (torus 0.88 + 0.14, × 2.1, × 2). */
const RING_DIAMETER = 2 * (0.88 + 0.14) * 2.1;

const UP = /*@__PURE__*/ new Vector3(0, 1, 0);
const _a = /*@__PURE__*/ new Vector3();
const _b = /*@__PURE__*/ new Vector3();
const _d = /*@__PURE__*/ new Vector3();
const _s = /*@__PURE__*/ new Vector3();
const _q = /*@__PURE__*/ new Quaternion();
const _q2 = /*@__PURE__*/ new Quaternion();
const _q3 = /*@__PURE__*/ new Quaternion();
const _m = /*@__PURE__*/ new Matrix4();

export class TreeView {
  readonly group = new Group();
  /** One per effector, in effector order. */
  readonly effectorMeshes: Mesh[] = [];
  /** One per effector: the goal's marker (dragged). */
  readonly goals: Mesh[] = [];
  private readonly pinMarkers: Mesh[] = [];
  /** Per effector, the free goal's ring and core (2e, 2e + 1). */
  private readonly freeMarkers: Mesh[] = [];
  private readonly joints: MergedInstances;
  private readonly links: MergedInstances;
  private readonly materials: Material[] = [];
  private readonly geometries: { dispose(): void }[] = [];
  private readonly r: number;
  private readonly jointLength: number;
  private readonly jointRadius: number;
  /** The base frame's origin (a root's link starts there). */
  private readonly base = new Vector3();
  /** Joints not drawn (the floating root's). */
  private readonly hidden: number;
  /** Per limb (n joints, then m effectors): its radius; per joint, its cylinder's radius. */
  private readonly limbRadius: Float64Array;
  private readonly jointR: Float64Array;
  /** The named parts: a head, a shade, a base plate (each on its effector, or null). */
  private readonly parts: { mesh: Mesh; effector: number; kind: 'head' | 'shade' | 'plate' }[] = [];
  /** Per effector, the line from the effector to its goal (none for an onion skin). */
  private readonly goalLines: LineSegments2[] = [];
  private readonly goalLineGeometries: FatSegmentsGeometry[] = [];
  /** The goals' smallest world scale (the marker size; the on-screen minimum may raise it). */
  private readonly goalScale: number;

  /**
   * `ghost`: an onion skin, the tree alone (no goals), translucent in `ghost.color`: a key's pose
   * next to the pose shown.
   */
  constructor(
    readonly chain: Chain,
    theme: Theme,
    ghost: { color: number; opacity: number } | null = null,
  ) {
    const n = chain.jointCount,
      m = chain.effectors.count;
    // marker sizes from the typical link (a character's scale, the sum of its links, is several
    // times its height): the median length of the joints' and effectors' offsets
    this.r = 0.06 * typicalLink(chain) * theme.thickness;

    this.jointLength = 2.2 * this.r;
    this.jointRadius = 0.9 * this.r;
    // the floating root's six joints sit at the pelvis with no offsets: not drawn (a root marker would hide the hips)
    this.hidden = chain.root === 'floating' ? 6 : 0;
    // limbs as thick as their lengths suggest, joints just wider than the limb they end
    const offset = (f: Float64Array, o: number) => Math.hypot(f[o + 12], f[o + 13], f[o + 14]);
    // (the bounds at the theme's unit thickness: a projector's thicker lines, not thicker limbs)
    const r0 = this.r / theme.thickness;
    const limb = (len: number) =>
      Math.min(BODY_RADIUS_MAX * r0, Math.max(BODY_RADIUS_MIN * r0, BODY_RADIUS_PER_LENGTH * len));
    this.limbRadius = new Float64Array(n + m);
    this.jointR = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      this.limbRadius[j] = limb(offset(chain.fixed, 16 * j));
      this.jointR[j] = Math.max(this.jointRadius, JOINT_OVER_LIMB * this.limbRadius[j]);
    }
    for (let e = 0; e < m; e++)
      this.limbRadius[n + e] = limb(offset(chain.effectors.origins, 16 * e));
    this.goalScale = 1.1 * this.r;
    const cyl = new CylinderGeometry(1, 1, 1, 16);
    const sphere = new SphereGeometry(1, 20, 14);
    const ring = new TorusGeometry(0.88, 0.14, 10, 40);
    const cube = new BoxGeometry(1.3, 1.3, 1.3);
    // a lamp's shade: an open cone, apex at y = +0.5, rim at y = −0.5
    const cone = new CylinderGeometry(0.12, 1, 1, 24, 1, true);
    this.geometries.push(cyl, sphere, ring, cube, cone);
    const std = (color: number) => {
      const mat = new MeshStandardMaterial({
        color: ghost ? ghost.color : color,
        roughness: 0.55,
        metalness: 0.05,
        ...(ghost ? { transparent: true, opacity: ghost.opacity, depthWrite: false } : {}),
      });
      this.materials.push(mat);
      return mat;
    };
    const flat = (color: number) => {
      const mat = new MeshBasicMaterial({ color });
      this.materials.push(mat);
      return mat;
    };
    // a goal's marker is a handle: drawn over the body (a head or a shade covers its effector's)
    const handle = (color: number) => {
      const mat = flat(color);
      mat.depthTest = false;
      return mat;
    };
    const jointMat = std(0xffffff);
    jointMat.vertexColors = true;
    this.joints = new MergedInstances(cyl, jointMat, Math.max(1, n), true);
    // joints in a neutral light grey: the effectors' colours are the goals' code
    const jc = new Color(0xc8ccd4);
    for (let j = 0; j < n; j++) this.joints.setColorAt(j, jc);
    this.joints.name = 'joints';
    const bodyMat = std(0x8a93a5);
    this.links = new MergedInstances(cyl, bodyMat, n + m);
    this.links.name = 'links';
    this.joints.frustumCulled = this.links.frustumCulled = false;
    this.group.add(this.joints, this.links);
    const b = chain.base;
    this.base.set(b[12], b[13], b[14]);
    // the parts the effectors' names say (a head, a shade, a base plate), in the body's colour
    chain.effectors.names.forEach((name, e) => {
      const kind =
        name === 'head' ? 'head' : name === 'shade' ? 'shade' : name === 'foot' ? 'plate' : null;
      if (kind === null) return;
      const mesh = new Mesh(kind === 'head' ? sphere : kind === 'shade' ? cone : cyl, bodyMat);
      if (kind === 'shade') {
        // the inside of the shade lit too (an open cone shows both faces)
        const inner = std(0xf3e6b0);
        inner.side = BackSide;
        mesh.add(new Mesh(cone, inner));
      }
      mesh.name = `${kind} of ${name}`;
      this.parts.push({ mesh, effector: e, kind });
      this.group.add(mesh);
    });
    for (let e = 0; e < m; e++) {
      const c = effectorColor(e);
      if (ghost) {
        // an onion skin's effectors: small spheres in the skin's colour, no goals
        const eff = new Mesh(sphere, std(c));
        eff.scale.setScalar(this.r);
        this.effectorMeshes.push(eff);
        this.group.add(eff);
        continue;
      }
      const eff = new Mesh(sphere, std(c));
      eff.scale.setScalar(1.5 * this.r);
      eff.name = `effector ${chain.effectors.names[e]}`;
      this.effectorMeshes.push(eff);
      // the goal: a free goal is a light core in a ring of the effector's colour (facing the
      // camera); a pinned one a cube of that colour
      // the goal object itself draws nothing (its children do): the core, the ring, the cube
      const hiddenMat = flat(0xffffff);
      hiddenMat.visible = false;
      const goal = new Mesh(sphere, hiddenMat);
      goal.scale.setScalar(this.goalScale);
      goal.name = `goal ${chain.effectors.names[e]}`;
      const core = new Mesh(sphere, handle(theme.goalCore));
      const ringMesh = new Mesh(ring, handle(c));
      ringMesh.scale.setScalar(2.1);
      // the ring faces the camera (the goal's size on screen: beforeDraw)
      ringMesh.onBeforeRender = (_r, _s2, camera: Camera) => {
        goal.getWorldQuaternion(_q2).invert();
        camera.getWorldQuaternion(_q3);
        ringMesh.quaternion.multiplyQuaternions(_q2, _q3);
        ringMesh.updateMatrixWorld();
      };
      const pin = new Mesh(cube, handle(c));
      pin.scale.setScalar(1.6);
      pin.visible = false;
      core.renderOrder = ringMesh.renderOrder = pin.renderOrder = 10;
      goal.add(core, ringMesh, pin);
      this.freeMarkers.push(ringMesh, core);
      this.pinMarkers.push(pin);
      this.goals.push(goal);
      // the line from the effector to its goal (hidden while they meet)
      const lineMat = new LineMaterial({
        color: c,
        linewidth: GOAL_LINE_PX * theme.thickness,
        transparent: true,
        opacity: 0.8,
      });
      this.materials.push(lineMat);
      const lg = new FatSegmentsGeometry(1);
      this.goalLineGeometries.push(lg);
      const line = new LineSegments2(lg as unknown as LineSegmentsGeometry, lineMat);
      line.name = `effector to goal ${chain.effectors.names[e]}`;
      line.frustumCulled = false;
      this.goalLines.push(line);
      this.group.add(eff, goal, line);
    }
  }

  /** Pose the meshes from frames (16·(n + m) numbers: T_1 … T_n, then E_1 … E_m). */
  update(frames: Float64Array): void {
    const chain = this.chain,
      n = chain.jointCount,
      axes = chain.axes,
      parents = chain.parents;
    for (let j = 0; j < n; j++) {
      const o = 16 * j;
      _a.set(frames[o + 12], frames[o + 13], frames[o + 14]);
      // u_j = T_j z_j
      _q.setFromUnitVectors(UP, jointAxis(_d, frames, axes, j).normalize());
      const size = j < this.hidden ? 0 : 1,
        jr = this.jointR[j] * size;
      this.joints.setMatrixAt(
        j,
        _m.compose(_a, _q, _s.set(jr, Math.max(this.jointLength, 2 * jr) * size, jr)),
      );
      // the link from the parent's origin (or the base's) to P_j; none for the floating root's
      // joints (its translation would draw a rod from the base to the pelvis)
      const p = parents[j];
      if (p >= 0) _b.set(frames[16 * p + 12], frames[16 * p + 13], frames[16 * p + 14]);
      else _b.copy(this.base);
      this.setLink(j, j < this.hidden ? _a : _b, _a);
    }
    const effParents = chain.effectors.parents;
    for (let e = 0; e < chain.effectors.count; e++) {
      const o = 16 * (n + e),
        p = effParents[e];
      _a.set(frames[o + 12], frames[o + 13], frames[o + 14]);
      this.effectorMeshes[e].position.copy(_a);
      if (p >= 0) _b.set(frames[16 * p + 12], frames[16 * p + 13], frames[16 * p + 14]);
      else _b.copy(this.base);
      this.setLink(n + e, _b, _a);
    }
    for (const part of this.parts) this.placePart(part, frames);
    this.joints.changed();
    this.links.changed();
  }

  /**
   * Before a draw (Stage.beforeRender), once for what update() and setGoal() changed: each goal at
   * least GOAL_MIN_PX across on screen, so that a far or small character's goals stay targets (the
   * drag's grab radius, 4× the goal's scale, follows), and the lines from the effectors to their
   * goals. Allocation-free.
   */
  beforeDraw(camera: Camera, heightPx: number): void {
    for (let e = 0; e < this.goalLines.length; e++) this.placeGoalLine(e);
    for (const goal of this.goals) {
      const px = worldPerPixel(camera, goal.position, heightPx);
      goal.scale.setScalar(Math.max(this.goalScale, (GOAL_MIN_PX * px) / RING_DIAMETER));
    }
  }

  /** A named part on its effector e, from its joint P_parent(e) to E_e (frames as update()'s). */
  private placePart(
    part: { mesh: Mesh; effector: number; kind: 'head' | 'shade' | 'plate' },
    frames: Float64Array,
  ): void {
    const chain = this.chain,
      e = part.effector,
      o = 16 * (chain.jointCount + e),
      p = chain.effectors.parents[e];
    _a.set(frames[o + 12], frames[o + 13], frames[o + 14]);
    if (p >= 0) _b.set(frames[16 * p + 12], frames[16 * p + 13], frames[16 * p + 14]);
    else _b.copy(this.base);
    _d.subVectors(_a, _b);
    const len = _d.length(),
      mesh = part.mesh;
    if (part.kind === 'plate') {
      // a base plate under the effector, square to its joint's axis u (a turntable's)
      _q.setFromUnitVectors(UP, jointAxis(_d, frames, chain.axes, Math.max(p, 0)).normalize());
      const radius = 2 * BODY_RADIUS_MAX * this.r;
      mesh.position.copy(_a);
      mesh.quaternion.copy(_q);
      mesh.scale.set(radius, 0.5 * this.r + 0.12 * radius, radius);
      return;
    }
    if (len < 1e-9) {
      mesh.visible = false;
      return;
    }
    mesh.visible = true;
    _d.multiplyScalar(1 / len);
    if (part.kind === 'head') {
      // a head: the top at the effector, on the neck's line
      mesh.position.copy(_b).addScaledVector(_d, 0.55 * len);
      mesh.scale.setScalar(0.5 * len);
      return;
    }
    // a shade: the apex near the joint, the open rim at the effector (the light's source)
    mesh.position.copy(_a).addScaledVector(_d, -0.45 * len);
    mesh.quaternion.setFromUnitVectors(UP, _d.negate());
    mesh.scale.set(0.55 * len, 0.9 * len, 0.55 * len);
  }

  /** The line from effector e to its goal, hidden when they meet (within the goal's core). */
  private placeGoalLine(e: number): void {
    const a = this.effectorMeshes[e].position,
      b = this.goals[e].position,
      line = this.goalLines[e];
    line.visible = a.distanceTo(b) > 2 * this.goalScale;
    if (!line.visible) return;
    const g = this.goalLineGeometries[e];
    g.setSegment(0, a.x, a.y, a.z, b.x, b.y, b.z);
    g.setCount(1);
    g.changed();
  }

  /** Link i: a unit cylinder stretched from a to b (a and b are scratch; not kept). */
  private setLink(i: number, a: Vector3, b: Vector3): void {
    _d.subVectors(b, a);
    const len = _d.length();
    if (len > 1e-9) _q.setFromUnitVectors(UP, _d.multiplyScalar(1 / len));
    else _q.identity();
    _d.addVectors(a, b).multiplyScalar(0.5);
    const radius = this.limbRadius[i];
    this.links.setMatrixAt(i, _m.compose(_d, _q, _s.set(radius, len > 1e-9 ? len : 0, radius)));
  }

  setGoal(e: number, p: ArrayLike<number>): void {
    this.goals[e].position.set(p[0], p[1], p[2]);
  }

  /** A pinned goal is drawn as a cube; a free one as a core in a ring. */
  setPinned(e: number, pinned: boolean): void {
    this.pinMarkers[e].visible = pinned;
    this.freeMarkers[2 * e].visible = this.freeMarkers[2 * e + 1].visible = !pinned;
  }

  dispose(): void {
    this.group.removeFromParent();
    for (const g of this.goalLineGeometries) g.dispose();
    for (const g of this.geometries) g.dispose();
    for (const m of this.materials) m.dispose();
    this.joints.dispose();
    this.links.dispose();
  }
}

/** The median length of the joints' and effectors' fixed offsets (non-zero ones), or chain.scale/10. */
export function typicalLink(chain: Chain): number {
  const lengths: number[] = [];
  const add = (f: Float64Array, o: number) => {
    const l = Math.hypot(f[o + 12], f[o + 13], f[o + 14]);
    if (l > 1e-9) lengths.push(l);
  };
  for (let j = 0; j < chain.jointCount; j++) add(chain.fixed, 16 * j);
  for (let e = 0; e < chain.effectors.count; e++) add(chain.effectors.origins, 16 * e);
  if (lengths.length === 0) return chain.scale / 10;
  lengths.sort((a, b) => a - b);
  return lengths[lengths.length >> 1];
}

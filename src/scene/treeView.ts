/**
 * A tree chain (a character) drawn from its frames: the joints as short cylinders along their
 * axes u_j, a link from each joint's parent (or the base) to it, a link from each effector's
 * joint to the effector, a sphere per effector and a goal per effector, both in the effector's
 * colour (EFFECTOR_COLORS, Okabe–Ito, cycled). A pinned effector's goal is a cube, a free one a
 * sphere inside a ring: they differ by shape, not by colour alone.
 *
 * Joints and links are one merged mesh each (two draw calls for any tree). update() allocates
 * nothing: module-level scratch objects.
 */
import {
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
import { OKABE_ITO, type Theme } from '../theme/palette.ts';
import { MergedInstances } from './mergedInstances.ts';
import { jointAxis } from './armView.ts';

/** The effectors' colours, in effector order (cycled): distinct hues, safe for colour-vision deficiencies. */
export const EFFECTOR_COLORS: readonly number[] = [
  OKABE_ITO.orange,
  OKABE_ITO.skyBlue,
  OKABE_ITO.green,
  OKABE_ITO.vermillion,
  OKABE_ITO.purple,
  OKABE_ITO.yellow,
  OKABE_ITO.blue,
];
export const effectorColor = (e: number): number => EFFECTOR_COLORS[e % EFFECTOR_COLORS.length];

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
  private readonly linkR: number;
  private readonly jointLength: number;
  private readonly jointRadius: number;
  /** The base frame's origin (a root's link starts there). */
  private readonly base = new Vector3();
  /** Joints not drawn (the floating root's). */
  private readonly hidden: number;

  /**
   * `ghost`: an onion skin, the tree alone (no goals), translucent in `ghost.color`: a key's pose
   * next to the pose shown.
   */
  constructor(
    readonly chain: Chain,
    theme: Theme,
    ghost: { color: number; opacity: number } | null = null,
  ) {
    const n = chain.n,
      m = chain.effectors.count;
    // marker sizes from the typical link (a character's scale, the sum of its links, is several
    // times its height): the median length of the joints' and effectors' offsets
    this.r = 0.06 * typicalLink(chain) * theme.thickness;
    this.linkR = 0.45 * this.r;
    this.jointLength = 2.2 * this.r;
    this.jointRadius = 0.9 * this.r;
    // the floating root's six joints sit at the pelvis with no offsets: not drawn (a root marker would hide the hips)
    this.hidden = chain.root === 'floating' ? 6 : 0;
    const cyl = new CylinderGeometry(1, 1, 1, 16);
    const sphere = new SphereGeometry(1, 20, 14);
    const ring = new TorusGeometry(0.88, 0.14, 10, 40);
    const cube = new BoxGeometry(1.3, 1.3, 1.3);
    this.geometries.push(cyl, sphere, ring, cube);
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
    const jointMat = std(0xffffff);
    jointMat.vertexColors = true;
    this.joints = new MergedInstances(cyl, jointMat, Math.max(1, n), true);
    // joints in a neutral light grey: the effectors' colours are the goals' code
    const jc = new Color(0xc8ccd4);
    for (let j = 0; j < n; j++) this.joints.setColorAt(j, jc);
    this.joints.name = 'joints';
    this.links = new MergedInstances(cyl, std(0x7d8594), n + m);
    this.links.name = 'links';
    this.joints.frustumCulled = this.links.frustumCulled = false;
    this.group.add(this.joints, this.links);
    const b = chain.base;
    this.base.set(b[12], b[13], b[14]);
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
      goal.scale.setScalar(1.1 * this.r);
      goal.name = `goal ${chain.effectors.names[e]}`;
      const core = new Mesh(sphere, flat(theme.goalCore));
      const ringMesh = new Mesh(ring, flat(c));
      ringMesh.scale.setScalar(2.1);
      ringMesh.onBeforeRender = (_r, _s2, camera: Camera) => {
        goal.getWorldQuaternion(_q2).invert();
        camera.getWorldQuaternion(_q3);
        ringMesh.quaternion.multiplyQuaternions(_q2, _q3);
        ringMesh.updateMatrixWorld();
      };
      const pin = new Mesh(cube, flat(c));
      pin.scale.setScalar(1.6);
      pin.visible = false;
      goal.add(core, ringMesh, pin);
      this.freeMarkers.push(ringMesh, core);
      this.pinMarkers.push(pin);
      this.goals.push(goal);
      this.group.add(eff, goal);
    }
  }

  /** Pose the meshes from frames (16·(n + m) numbers: T_1 … T_n, then E_1 … E_m). */
  update(frames: Float64Array): void {
    const chain = this.chain,
      n = chain.n,
      axes = chain.axes,
      parents = chain.parents;
    for (let j = 0; j < n; j++) {
      const o = 16 * j;
      _a.set(frames[o + 12], frames[o + 13], frames[o + 14]);
      // u_j = T_j z_j
      _q.setFromUnitVectors(UP, jointAxis(_d, frames, axes, j).normalize());
      const size = j < this.hidden ? 0 : 1;
      this.joints.setMatrixAt(
        j,
        _m.compose(
          _a,
          _q,
          _s.set(this.jointRadius * size, this.jointLength * size, this.jointRadius * size),
        ),
      );
      // the link from the parent's origin (or the base's) to P_j
      const p = parents[j];
      if (p >= 0) _b.set(frames[16 * p + 12], frames[16 * p + 13], frames[16 * p + 14]);
      else _b.copy(this.base);
      this.setLink(j, _b, _a);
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
    this.joints.changed();
    this.links.changed();
  }

  /** Link i: a unit cylinder stretched from a to b (a and b are scratch; not kept). */
  private setLink(i: number, a: Vector3, b: Vector3): void {
    _d.subVectors(b, a);
    const len = _d.length();
    if (len > 1e-9) _q.setFromUnitVectors(UP, _d.multiplyScalar(1 / len));
    else _q.identity();
    _d.addVectors(a, b).multiplyScalar(0.5);
    this.links.setMatrixAt(
      i,
      _m.compose(_d, _q, _s.set(this.linkR, len > 1e-9 ? len : 0, this.linkR)),
    );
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
  for (let j = 0; j < chain.n; j++) add(chain.fixed, 16 * j);
  for (let e = 0; e < chain.effectors.count; e++) add(chain.effectors.origins, 16 * e);
  if (lengths.length === 0) return chain.scale / 10;
  lengths.sort((a, b) => a - b);
  return lengths[lengths.length >> 1];
}

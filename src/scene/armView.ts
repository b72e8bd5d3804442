/**
 * The chain in the scene: joints as short cylinders along their axes u_j = T_j z_j at P_j,
 * links as tubes between consecutive joints, the end effector E, the goal G, and the
 * manipulability ellipsoid at E with axes σ_i u_i from the linear rows of J (it flattens at a
 * singularity). It reads frames and records only; it computes no mathematics of its own.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  InstancedMesh,
  CylinderGeometry,
  Group,
  Line,
  LineBasicMaterial,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  Quaternion,
  SphereGeometry,
  TorusGeometry,
  Vector3,
  type Camera,
} from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import type { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { FatSegmentsGeometry } from './fatSegments.ts';
import type { Sleeves } from './sleeves.ts';
import { MergedInstances } from './mergedInstances.ts';
import {
  type Chain,
  type IterationRecord,
  DEFAULT_RANK_RCOND,
  JOINT_PRISMATIC,
} from '../solver/index.ts';
import type { Theme } from '../theme/palette.ts';
import { FatArrow } from './fatArrow.ts';
import { drawnScale, worldPerPixel } from './pixels.ts';
import { LESSON_COLORS } from '../theme/palette.ts';

const _a = /*@__PURE__*/ new Vector3();
const _b = /*@__PURE__*/ new Vector3();
const _d = /*@__PURE__*/ new Vector3();
const _q = /*@__PURE__*/ new Quaternion();
const _m = /*@__PURE__*/ new Matrix4();
const UP = /*@__PURE__*/ new Vector3(0, 1, 0);
/** Points kept in the end effector's trail. */
const TRAIL_LENGTH = 400;

/**
 * Radial segments of the joints' and links' cylinders: 20 for a short chain, fewer for a long
 * one, whose links and joints are a few pixels across (snake(100): 8).
 */
export function cylinderSegments(n: number): number {
  return n <= 12 ? 20 : n <= 40 ? 12 : 8;
}
/** Segments of a dΘ_j arc. */
const ARC_SEGMENTS = 24;
/** Dashes per link of the compare (ghost) arm. */
export const GHOST_DASHES = 5;
/** The drawn fraction of each dash period. */
export const GHOST_DASH_DUTY = 0.6;
/** Screen widths (CSS px, times the theme's thickness) of the fat lines: the trail and the ellipse's outline. */
export const TRAIL_WIDTH_PX = 3;
export const ELLIPSE_OUTLINE_PX = 2.5;
/** Segments of each outline loop of the ellipsoid. */
const LOOP_SEGMENTS = 64;

/**
 * Dash k of `count` along a link, as fractions of its length: its centre (dashCentre) and its
 * length (dashLength). The dashes start and end (1 − duty)/2 of a period from the link's ends,
 * so that the joints at both ends stay clear. Plain numbers: nothing is allocated per frame.
 */
export function dashCentre(k: number, count = GHOST_DASHES): number {
  return (k + 0.5) / count;
}
export function dashLength(count = GHOST_DASHES, duty = GHOST_DASH_DUTY): number {
  return duty / count;
}

/**
 * A unit circle in a coordinate plane (`plane`: 0 = xy, 1 = yz, 2 = zx) as line segments:
 * 6 numbers (start, end) per segment, for FatSegmentsGeometry.
 */
export function unitLoopSegments(plane: 0 | 1 | 2, segments = LOOP_SEGMENTS): Float32Array {
  const out = new Float32Array(6 * segments);
  const a = plane,
    b = (plane + 1) % 3;
  for (let i = 0; i < segments; i++) {
    const t0 = (2 * Math.PI * i) / segments,
      t1 = (2 * Math.PI * (i + 1)) / segments;
    out[6 * i + a] = Math.cos(t0);
    out[6 * i + b] = Math.sin(t0);
    out[6 * i + 3 + a] = Math.cos(t1);
    out[6 * i + 3 + b] = Math.sin(t1);
  }
  return out;
}

const _s = /*@__PURE__*/ new Vector3();
const _c = /*@__PURE__*/ new Color();
const _axes = /*@__PURE__*/ [new Vector3(), new Vector3(), new Vector3()];
const _lens = /*@__PURE__*/ new Float64Array(3);
const _q2 = /*@__PURE__*/ new Quaternion();
const _q3 = /*@__PURE__*/ new Quaternion();
/** The axes of an orientation goal's frame and of E's: length × the chain's scale, radius × that length. */
const ORIENTATION_AXES = 0.2;
/** The next step's arrow is drawn at least this long on screen, CSS px (a true length shorter than it is lengthened). */
export const DX_MIN_PX = 24;
const ORIENTATION_AXIS_RADIUS_GOAL = 0.05;
const ORIENTATION_AXIS_RADIUS_EFFECTOR = 0.025;
const _up = /*@__PURE__*/ new Vector3(0, 1, 0);
const _m2 = /*@__PURE__*/ new Matrix4();

/** out = u_j = R_j z_j, joint j's axis in the world (frames: column-major 4×4 per joint; axes: 3 per joint). Returns out. */
export function jointAxis(
  out: Vector3,
  frames: ArrayLike<number>,
  axes: ArrayLike<number>,
  j: number,
): Vector3 {
  const o = 16 * j,
    ax = axes[3 * j],
    ay = axes[3 * j + 1],
    az = axes[3 * j + 2];
  return out.set(
    frames[o] * ax + frames[o + 4] * ay + frames[o + 8] * az,
    frames[o + 1] * ax + frames[o + 5] * ay + frames[o + 9] * az,
    frames[o + 2] * ax + frames[o + 6] * ay + frames[o + 10] * az,
  );
}

/**
 * The frame of the linear rows' singular directions, as a rotation `out` whose local x, y, z are
 * u_1, u_2, u_3 in world coordinates: for a planar chain the u_i lie in the plane (basis e1, e2)
 * and z is the plane's normal; a chain with fewer joints than task rows has its basis completed
 * (right-handed). Returns how many of x, y, z are singular directions u_i (min(k, rows)), or 0
 * when J has rows besides the linear ones (an orientation goal: the u_i then mix both kinds, and
 * no ellipsoid is drawn). Shared by the manipulability ellipsoid and the force ellipsoid
 * (forceEllipse.ts), whose axes lie along the same u_i. No allocation.
 */
export function singularFrame(chain: Chain, rec: IterationRecord, out: Quaternion): number {
  const pl = chain.planar;
  const k = rec.sigma.length,
    U = rec.U;
  const linearRows = pl ? 2 : 3;
  if (rec.m !== linearRows) return 0;
  let count = 0;
  // singular directions among the linear rows: for the position-only task every u_i is one
  for (let i = 0; i < Math.min(k, linearRows); i++) {
    if (pl) {
      const u1 = U[0 * k + i],
        u2 = U[1 * k + i];
      _axes[count].set(
        u1 * pl.e1[0] + u2 * pl.e2[0],
        u1 * pl.e1[1] + u2 * pl.e2[1],
        u1 * pl.e1[2] + u2 * pl.e2[2],
      );
    } else _axes[count].set(U[0 * k + i], U[1 * k + i], U[2 * k + i]);
    count++;
  }
  const singular = count;
  if (pl) _axes[count++].set(pl.normal[0], pl.normal[1], pl.normal[2]);
  // fewer directions than 3 (a chain with fewer joints than task rows): complete the basis
  if (count === 1) {
    _axes[1].set(0, 0, 1).cross(_axes[0]);
    if (_axes[1].lengthSq() < 1e-12) _axes[1].set(1, 0, 0).cross(_axes[0]);
    _axes[1].normalize();
    count++;
  }
  if (count === 2) _axes[2].crossVectors(_axes[0], _axes[1]).normalize();
  // right-handed basis for a rotation matrix
  if (_d.crossVectors(_axes[0], _axes[1]).dot(_axes[2]) < 0) _axes[2].negate();
  _m.makeBasis(_axes[0], _axes[1], _axes[2]);
  out.setFromRotationMatrix(_m);
  return singular;
}

export class ArmView {
  readonly group = new Group();
  /**
   * The goal marker: a core far lighter or darker than the joints (theme.goalCore), inside a
   * ring in the goal's hue that always faces the camera. It differs from the joints by shape
   * and lightness, not by hue alone. (The mesh is the core; the ring is its child.)
   */
  readonly goal: Mesh;
  private readonly goalRing: Mesh;
  readonly effector: Mesh;
  /**
   * With an orientation goal: the goal's frame (thick) and E's frame (thin) as x, y, z axes in
   * the axis colours, drawn over everything (the goal's marker would hide them): one draw call.
   */
  private readonly orientationAxes: InstancedMesh;
  private readonly axisGeometry = new CylinderGeometry(1, 1, 1, 8).translate(0, 0.5, 0);
  readonly ellipsoid: Mesh;
  /** The ellipsoid's principal ellipses as one fat line (a child of the ellipsoid): readable even when it is flat. */
  private readonly ellipsoidOutline: LineSegments2;
  /** Joints and links as one merged mesh each (mergedInstances.ts): two draw calls for any n (snake(100)). */
  readonly joints: MergedInstances;
  readonly links: MergedInstances;
  /**
   * The sliding joints' sleeves and rods (sleeves.ts, loaded with the first chain that has a
   * slide: no page opens on one), or null for a chain of hinges and until they are loaded.
   */
  private sleeves: Sleeves | null = null;
  /** The frames last drawn (the sleeves draw them when they arrive), and whether disposed. */
  lastFrames: Float64Array | null = null;
  private disposed = false;
  readonly jointColor: Color;
  readonly highlightColor: Color;
  private readonly unitCylinder: CylinderGeometry;
  /** The links' tube: without caps on the main arm (its ends are inside the joints and the end effector). */
  private readonly linkCylinder: CylinderGeometry;
  private readonly unitSphere = new SphereGeometry(1, 24, 16);
  private readonly goalCoreGeometry = new SphereGeometry(0.42, 24, 16);
  private readonly goalRingGeometry = new TorusGeometry(0.88, 0.14, 10, 48);
  private readonly materials: (MeshStandardMaterial | MeshBasicMaterial | LineMaterial)[] = [];
  private readonly lineGeometries: FatSegmentsGeometry[] = [];
  /** Instances per link: 1, or GHOST_DASHES for the compare arm's dashed links. */
  readonly dashes: number;
  private readonly r: number;
  /** A joint's drawn size: at most 0.7 of a link's mean length, so that long chains stay legible. */
  readonly jointLength: number;
  readonly linkR: number;
  readonly jointRadius: number;
  highlighted = -1;
  /** The length the chain is drawn at (drawnScale). */
  private readonly size: number;
  /** The iteration's dX as an arrow at E (shown in step mode). */
  readonly dxArrow: FatArrow;
  /** Per-joint arcs of the iteration's dΘ_j about u_j (step mode). */
  private readonly arcs: Line[] = [];
  /** Arrows σ_i u_i at E: the singular directions of the linear rows. */
  private readonly singularArrows: FatArrow[] = [];
  /** The end effector's recent path, as a fat line (screen-space width). */
  readonly trail: LineSegments2;
  private readonly trailPositions: Float32Array;
  /** The trail's segments (previous point → next), written in place (no allocation per frame). */
  private readonly trailGeometry: FatSegmentsGeometry;
  private trailCount = 0;

  /**
   * @param ghost draw a second arm (compare mode), solid, in the ghost colour, with dashed links
   *   wrapped around the main arm's (so both show where they coincide), without a goal, a trail
   *   and an ellipsoid of its own
   * @param onReady called when a part loaded later (a sliding joint's sleeve) is in the scene:
   *   the caller draws again
   */
  constructor(
    readonly chain: Chain,
    theme: Theme,
    readonly ghost = false,
    onReady?: () => void,
  ) {
    const s = drawnScale(chain);
    this.size = s;
    this.unitCylinder = new CylinderGeometry(1, 1, 1, cylinderSegments(chain.jointCount));
    // the compare arm's dashes are short tubes seen end on: they keep their caps
    this.linkCylinder = ghost
      ? this.unitCylinder
      : new CylinderGeometry(1, 1, 1, cylinderSegments(chain.jointCount), 1, true);
    // r: the size of markers (goal, end effector, arcs); links get thinner for long chains
    this.r = 0.014 * s * theme.thickness * (ghost ? 0.9 : 1);
    this.linkR = Math.max(0.3 * this.r, Math.min(this.r, (0.25 * s) / chain.jointCount));
    this.jointLength = Math.max(2 * this.linkR, Math.min(7 * this.r, (0.7 * s) / chain.jointCount));
    this.jointRadius = Math.max(1.4 * this.linkR, Math.min(2 * this.r, this.jointLength / 2));
    const mat = (color: number, opts: Partial<{ transparent: boolean; opacity: number }> = {}) => {
      const m = new MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.05, ...opts });
      this.materials.push(m);
      return m;
    };
    const ghostColor = theme.ghost ?? theme.highlight;
    const linkMat = mat(ghost ? ghostColor : theme.link);
    // vertex colours multiply the material's: a white material, coloured per joint
    const jointMat = mat(0xffffff);
    jointMat.vertexColors = true;
    this.jointColor = new Color(ghost ? ghostColor : theme.joint);
    this.highlightColor = new Color(theme.highlight);
    this.joints = new MergedInstances(this.unitCylinder, jointMat, chain.jointCount, true);
    this.joints.name = 'joints';
    for (let j = 0; j < chain.jointCount; j++) this.joints.setColorAt(j, this.jointColor);
    // the ghost's links: GHOST_DASHES short tubes each, a little fatter than the main arm's
    this.dashes = ghost ? GHOST_DASHES : 1;
    if (ghost)
      this.linkR =
        1.35 *
        Math.max((0.3 * this.r) / 0.9, Math.min(this.r / 0.9, (0.25 * s) / chain.jointCount));
    // a sliding joint: no hinge cylinder, but a sleeve in the joints' colour and a rod (one more
    // link copy, after the links) that slides out of it (sleeves.ts)
    let sliding = 0;
    for (let j = 0; j < chain.jointCount; j++) if (chain.types[j] === JOINT_PRISMATIC) sliding++;
    this.links = new MergedInstances(
      this.linkCylinder,
      linkMat,
      chain.jointCount * this.dashes + sliding,
    );
    this.links.name = ghost ? 'compare links (dashed)' : 'links';
    this.joints.frustumCulled = this.links.frustumCulled = false;
    this.group.add(this.joints, this.links);
    if (sliding)
      void import('./sleeves.ts').then(
        ({ Sleeves }) => {
          if (this.disposed) return;
          this.sleeves = new Sleeves(this, (g, k) => new MergedInstances(g, jointMat, k, true));
          onReady?.();
        },
        // offline without the chunk: the slide is drawn as its link alone
        () => {},
      );
    this.effector = new Mesh(this.unitSphere, mat(theme.effector));
    this.effector.scale.setScalar(this.r * 2.2);
    const flat = (color: number) => {
      const m = new MeshBasicMaterial({ color });
      this.materials.push(m);
      return m;
    };
    this.goal = new Mesh(this.goalCoreGeometry, flat(theme.goalCore));
    this.goal.scale.setScalar(this.r * 3.2);
    this.goal.name = 'goal';
    this.goalRing = new Mesh(this.goalRingGeometry, flat(theme.goal));
    this.goalRing.name = 'goal ring';
    // face the camera: the ring's world rotation is the camera's, whatever the goal's own
    // rotation (an orientation goal turns the goal mesh)
    this.goalRing.onBeforeRender = (_r, _s, camera: Camera) => {
      this.goal.getWorldQuaternion(_q2).invert();
      camera.getWorldQuaternion(_q3);
      this.goalRing.quaternion.multiplyQuaternions(_q2, _q3);
      this.goalRing.updateMatrixWorld();
    };
    this.goal.add(this.goalRing);
    this.orientationAxes = new InstancedMesh(this.axisGeometry, flat(0xffffff), 6);
    (this.orientationAxes.material as MeshBasicMaterial).depthTest = false;
    (this.orientationAxes.material as MeshBasicMaterial).transparent = true;
    for (let i = 0; i < 6; i++)
      this.orientationAxes.setColorAt(
        i,
        _c.set([LESSON_COLORS.axisX, LESSON_COLORS.axisY, LESSON_COLORS.axisZ][i % 3]),
      );
    this.orientationAxes.renderOrder = 3;
    this.orientationAxes.frustumCulled = false;
    this.orientationAxes.visible = false;
    this.orientationAxes.name = 'orientation frames';
    this.ellipsoid = new Mesh(
      this.unitSphere,
      mat(theme.ellipsoid, { transparent: true, opacity: 0.28 }),
    );
    this.ellipsoid.name = 'manipulability ellipsoid';
    const outlineMat = new LineMaterial({
      color: theme.ellipsoid,
      linewidth: ELLIPSE_OUTLINE_PX * theme.thickness,
    });
    this.materials.push(outlineMat);
    // the principal ellipses as one fat line (one draw call): a planar chain's ellipse is the
    // loop in the plane (local x, y: u₁, u₂; the others would be edge-on), a spatial chain's all three
    const planes: readonly (0 | 1 | 2)[] = chain.planar ? [0] : [0, 1, 2];
    const loops = new Float32Array(6 * LOOP_SEGMENTS * planes.length);
    planes.forEach((plane, k) => loops.set(unitLoopSegments(plane), 6 * LOOP_SEGMENTS * k));
    const outlineGeometry = new FatSegmentsGeometry(LOOP_SEGMENTS * planes.length);
    outlineGeometry.setSegments(loops);
    this.lineGeometries.push(outlineGeometry);
    // (LineSegments2 for its resolution uniform and LineMaterial's shader; the geometry is our
    // non-instanced one, which carries the attributes that shader reads: see fatSegments.ts)
    this.ellipsoidOutline = new LineSegments2(
      outlineGeometry as unknown as LineSegmentsGeometry,
      outlineMat,
    );
    this.ellipsoidOutline.name = 'ellipsoid outline';
    this.ellipsoidOutline.frustumCulled = false;
    this.ellipsoid.add(this.ellipsoidOutline);
    this.group.add(this.effector, this.goal, this.ellipsoid, this.orientationAxes);
    // over the effector's sphere, never under it (issue 21: the step's arrow hid there)
    this.dxArrow = new FatArrow(theme.step ?? theme.highlight, 0.45 * this.r).drawOnTop();
    this.dxArrow.visible = false;
    this.dxArrow.name = 'dX';
    this.trailPositions = new Float32Array(3 * TRAIL_LENGTH);
    const tg = (this.trailGeometry = new FatSegmentsGeometry(TRAIL_LENGTH - 1));
    this.lineGeometries.push(tg);
    const trailMat = new LineMaterial({
      color: theme.effector,
      linewidth: TRAIL_WIDTH_PX * theme.thickness,
      transparent: true,
      opacity: 0.85,
    });
    this.materials.push(trailMat);
    this.trail = new LineSegments2(tg as unknown as LineSegmentsGeometry, trailMat);
    this.trail.name = 'trail';
    this.trail.frustumCulled = false;
    this.group.add(this.dxArrow, this.trail);
    for (let j = 0; j < chain.jointCount; j++) {
      const g = new BufferGeometry();
      g.setAttribute('position', new BufferAttribute(new Float32Array(3 * (ARC_SEGMENTS + 1)), 3));
      const arc = new Line(g, new LineBasicMaterial({ color: theme.step ?? theme.highlight }));
      arc.visible = false;
      arc.frustumCulled = false;
      this.arcs.push(arc);
      this.group.add(arc);
    }
    for (let i = 0; i < 3; i++) {
      const a = new FatArrow([theme.ellipsoid, theme.link, theme.joint][i], 0.35 * this.r);
      a.visible = false;
      this.singularArrows.push(a);
      this.group.add(a);
    }
    if (ghost) this.goal.visible = this.ellipsoid.visible = this.trail.visible = false;
  }

  /** Pose the meshes from frames (16·(n+1) numbers: T_1 … T_n and the end frame; n = chain.jointCount). */
  update(frames: Float64Array): void {
    const n = this.chain.jointCount,
      axes = this.chain.axes,
      coordinate = this.chain.jointCoordinate;
    for (let j = 0; j < n; j++) {
      const o = 16 * j;
      _a.set(frames[o + 12], frames[o + 13], frames[o + 14]);
      jointAxis(_d, frames, axes, j);
      const big = coordinate[j] === this.highlighted ? 1.35 : 1;
      _q.setFromUnitVectors(UP, _d);
      this.joints.setMatrixAt(
        j,
        _m.compose(
          _a,
          _q,
          _s.set(this.jointRadius * big, this.jointLength * big, this.jointRadius * big),
        ),
      );
      // the link from P_j to P_{j+1} (or to E): a unit cylinder stretched between them
      const next = 16 * (j + 1);
      _b.set(frames[next + 12], frames[next + 13], frames[next + 14]);
      _d.subVectors(_b, _a);
      const len = _d.length();
      if (len > 1e-9) _q.setFromUnitVectors(UP, _d.multiplyScalar(1 / len));
      if (this.dashes === 1) {
        _b.add(_a).multiplyScalar(0.5);
        this.links.setMatrixAt(
          j,
          _m.compose(_b, _q, _s.set(this.linkR, len > 1e-9 ? len : 0, this.linkR)),
        );
      } else {
        // _d is the unit direction (or stale when len ≈ 0: the dashes then have no length)
        const dash = len > 1e-9 ? dashLength(this.dashes) * len : 0;
        for (let k = 0; k < this.dashes; k++) {
          _b.copy(_a).addScaledVector(_d, dashCentre(k, this.dashes) * len);
          this.links.setMatrixAt(
            j * this.dashes + k,
            _m.compose(_b, _q, _s.set(this.linkR, dash, this.linkR)),
          );
        }
      }
    }
    this.lastFrames = frames;
    this.sleeves?.update(frames, this.highlighted);
    this.joints.changed();
    this.links.changed();
    const e = 16 * n;
    this.effector.position.set(frames[e + 12], frames[e + 13], frames[e + 14]);
  }

  /** Show the task-space step dX of a record as an arrow at E (its linear part, in world). */
  showStep(rec: IterationRecord | null): void {
    if (!rec || (rec.dThetaNorm === 0 && rec.status !== 'running')) {
      this.dxArrow.visible = false;
      return;
    }
    const pl = this.chain.planar;
    if (pl) {
      const a = rec.dX[0],
        b = rec.dX[1];
      _d.set(a * pl.e1[0] + b * pl.e2[0], a * pl.e1[1] + b * pl.e2[1], a * pl.e1[2] + b * pl.e2[2]);
    } else _d.set(rec.dX[0], rec.dX[1], rec.dX[2]);
    const len = _d.length();
    if (!(len > 1e-9)) {
      this.dxArrow.visible = false;
      return;
    }
    // drawn at E as it is now (after the step), so that it stays on the arm
    this.dxArrow.position.copy(this.effector.position);
    this.dxArrow.setDirection(_d.multiplyScalar(1 / len));
    this.stepLength = len;
    this.placeStepArrow(len);
    this.dxArrow.visible = true;
  }

  /** ‖dX‖ of the step shown (world units), and whether beforeDraw drew its arrow longer than it. */
  private stepLength = 0;
  stepArrowLengthened = false;

  private placeStepArrow(len: number): void {
    const head = Math.min(0.3 * len, 0.05 * this.size);
    this.dxArrow.setLength(len, head, head * 0.6);
  }

  /**
   * Before a frame is drawn: the step's arrow at least DX_MIN_PX CSS pixels long on screen (a
   * step of 0.03 drew it 4 px long, under the effector; the legend says it may be lengthened).
   */
  beforeDraw(camera: Camera, heightPx: number): void {
    if (!this.dxArrow.visible) return;
    const min = DX_MIN_PX * worldPerPixel(camera, this.effector.position, heightPx);
    this.stepArrowLengthened = this.stepLength < min;
    this.placeStepArrow(Math.max(this.stepLength, min));
  }

  /**
   * dΘ_j as an arc about each revolute joint's axis u_j at P_j, from the direction of the next
   * link, so that large joint steps are seen at a glance (hidden when dΘ = 0 or `rec` is null).
   */
  showJointSteps(rec: IterationRecord | null, frames: Float64Array): void {
    const n = this.chain.jointCount,
      coordinate = this.chain.jointCoordinate,
      multiplier = this.chain.jointMultiplier;
    for (let j = 0; j < n; j++) {
      const arc = this.arcs[j];
      // the joint's own step: dq_j = a_j dθ_c(j) (dθ_j without mimic joints)
      const dq = rec ? multiplier[j] * rec.dTheta[coordinate[j]] : 0;
      if (!rec || this.chain.types[j] !== 0 || Math.abs(dq) < 1e-6) {
        arc.visible = false;
        continue;
      }
      const o = 16 * j;
      const u = jointAxis(_a, frames, this.chain.axes, j);
      // start direction: toward the next joint, made perpendicular to u
      const next = 16 * (j + 1);
      const start = _b.set(
        frames[next + 12] - frames[o + 12],
        frames[next + 13] - frames[o + 13],
        frames[next + 14] - frames[o + 14],
      );
      start.addScaledVector(u, -start.dot(u));
      if (start.lengthSq() < 1e-12) start.set(1, 0, 0).addScaledVector(u, -u.x);
      if (start.lengthSq() < 1e-12) start.set(0, 1, 0).addScaledVector(u, -u.y);
      start.normalize();
      const radius = this.r * 6;
      const sweep = Math.max(-2 * Math.PI, Math.min(2 * Math.PI, dq));
      const pos = arc.geometry.getAttribute('position') as BufferAttribute;
      const arr = pos.array as Float32Array;
      for (let k = 0; k <= ARC_SEGMENTS; k++) {
        _q.setFromAxisAngle(u, (sweep * k) / ARC_SEGMENTS);
        _d.copy(start).applyQuaternion(_q).multiplyScalar(radius);
        arr[3 * k] = frames[o + 12] + _d.x;
        arr[3 * k + 1] = frames[o + 13] + _d.y;
        arr[3 * k + 2] = frames[o + 14] + _d.z;
      }
      pos.needsUpdate = true;
      arc.visible = true;
    }
  }

  /**
   * σ_i u_i (linear rows, position-only task) as arrows at E, scaled like the ellipsoid. A σ_i at or
   * below the SVD's rank cut-off (DEFAULT_RANK_RCOND·σ_max) gets no arrow: its u_i is one of many
   * directions of a null space (or rounding error), not a direction of the arm.
   */
  showSingularDirections(rec: IterationRecord | null, scale: number): void {
    const pl = this.chain.planar,
      linearRows = pl ? 2 : 3;
    for (let i = 0; i < this.singularArrows.length; i++) {
      const a = this.singularArrows[i];
      if (!rec || rec.m !== linearRows || i >= rec.sigma.length) {
        a.visible = false;
        continue;
      }
      if (!(rec.sigma[i] > DEFAULT_RANK_RCOND * rec.sigma[0])) {
        a.visible = false;
        continue;
      }
      const k = rec.sigma.length,
        U = rec.U;
      if (pl) {
        const u1 = U[i],
          u2 = U[k + i];
        _d.set(
          u1 * pl.e1[0] + u2 * pl.e2[0],
          u1 * pl.e1[1] + u2 * pl.e2[1],
          u1 * pl.e1[2] + u2 * pl.e2[2],
        );
      } else _d.set(U[i], U[k + i], U[2 * k + i]);
      const len = Math.max(rec.sigma[i] * scale, 1e-6);
      a.position.copy(this.effector.position);
      a.setDirection(_d.normalize());
      const head = Math.min(0.3 * len, 0.03 * this.size);
      a.setLength(len, head, head * 0.6);
      a.visible = true;
    }
  }

  /** Add the current end-effector position to the trail. */
  pushTrail(): void {
    const p = this.effector.position,
      t = this.trailPositions;
    if (this.trailCount > 0) {
      const o = 3 * (this.trailCount - 1);
      if (
        Math.abs(t[o] - p.x) + Math.abs(t[o + 1] - p.y) + Math.abs(t[o + 2] - p.z) <
        1e-4 * this.size
      )
        return;
    }
    const g = this.trailGeometry;
    if (this.trailCount === TRAIL_LENGTH) {
      t.copyWithin(0, 3);
      g.shift();
      this.trailCount--;
    }
    const o = 3 * this.trailCount++;
    t[o] = p.x;
    t[o + 1] = p.y;
    t[o + 2] = p.z;
    // segment (previous point → this one), written in place
    if (this.trailCount >= 2)
      g.setSegment(this.trailCount - 2, t[o - 3], t[o - 2], t[o - 1], p.x, p.y, p.z);
    g.setCount(this.trailCount - 1);
    g.changed();
  }

  /** Points in the trail (for tests and display()). */
  trailLength(): number {
    return this.trailCount;
  }

  clearTrail(): void {
    this.trailCount = 0;
    this.trailGeometry.setCount(0);
  }

  setGoal(p: ArrayLike<number>): void {
    this.goal.position.set(p[0], p[1], p[2]);
  }

  /**
   * An orientation goal q = [x, y, z, w] turns the goal and shows its frame beside E's frame (the
   * last 4×4 of `frames`), both as x, y, z axes 0.12 × the chain's scale long; null hides both.
   */
  showOrientation(q: ArrayLike<number> | null, frames: Float64Array): void {
    const on = q !== null;
    this.orientationAxes.visible = on;
    if (!on) {
      this.goal.quaternion.identity();
      return;
    }
    this.goal.quaternion.set(q[0], q[1], q[2], q[3]);
    const L = ORIENTATION_AXES * this.size,
      o = 16 * this.chain.jointCount;
    // the goal's frame: the columns of R(q); E's frame: the columns of its 4×4
    _m.makeRotationFromQuaternion(this.goal.quaternion);
    for (let f = 0; f < 2; f++) {
      const r = (f === 0 ? ORIENTATION_AXIS_RADIUS_GOAL : ORIENTATION_AXIS_RADIUS_EFFECTOR) * L;
      if (f === 0) _a.copy(this.goal.position);
      else _a.set(frames[o + 12], frames[o + 13], frames[o + 14]);
      for (let k = 0; k < 3; k++) {
        if (f === 0) _d.set(_m.elements[4 * k], _m.elements[4 * k + 1], _m.elements[4 * k + 2]);
        else _d.set(frames[o + 4 * k], frames[o + 4 * k + 1], frames[o + 4 * k + 2]).normalize();
        _q.setFromUnitVectors(_up, _d);
        this.orientationAxes.setMatrixAt(3 * f + k, _m2.compose(_a, _q, _s.set(r, L, r)));
      }
    }
    this.orientationAxes.instanceMatrix.needsUpdate = true;
  }

  /**
   * The ellipsoid {J dΘ : ‖dΘ‖ ≤ 1} of the linear rows: axes σ_i u_i, drawn at E, scaled by
   * `scale` so that it fits the scene. For a planar chain u_i lie in the plane (basis e1, e2).
   */
  updateEllipsoid(rec: IterationRecord, scale: number): void {
    // (with an orientation goal J also has angular rows, and u_i mix both: no ellipsoid then)
    const count = singularFrame(this.chain, rec, _q);
    if (count === 0) {
      this.ellipsoid.visible = false;
      return;
    }
    // the directions beyond the singular ones (a planar chain's normal, a chain with fewer
    // joints than task rows) are drawn thin
    for (let i = 0; i < 3; i++) _lens[i] = i < count ? rec.sigma[i] * scale : this.r * 0.5;
    this.ellipsoid.quaternion.copy(_q);
    const lens = _lens;
    const floor = this.r * 0.3; // a collapsed axis stays visible as a thin disc
    this.ellipsoid.scale.set(
      Math.max(lens[0], floor),
      Math.max(lens[1], floor),
      Math.max(lens[2], floor),
    );
    this.ellipsoid.position.copy(this.effector.position);
    this.ellipsoid.visible = true;
  }

  /**
   * Emphasize coordinate j's joints (−1: none), e.g. while its Jacobian column is hovered: joint j,
   * or with mimic joints the leader and its followers.
   */
  highlight(j: number): void {
    const coordinate = this.chain.jointCoordinate;
    this.highlighted = j;
    for (let k = 0; k < this.chain.jointCount; k++) {
      const c = coordinate[k] === j ? this.highlightColor : this.jointColor;
      this.joints.setColorAt(k, c);
      this.sleeves?.colorJoint(k, c);
    }
    this.joints.colorsChanged();
  }

  dispose(): void {
    this.group.removeFromParent();
    this.axisGeometry.dispose();
    this.orientationAxes.dispose();
    this.unitCylinder.dispose();
    if (this.linkCylinder !== this.unitCylinder) this.linkCylinder.dispose();
    this.unitSphere.dispose();
    this.goalCoreGeometry.dispose();
    this.goalRingGeometry.dispose();
    for (const g of this.lineGeometries) g.dispose();
    for (const m of this.materials) m.dispose();
    this.joints.dispose();
    this.links.dispose();
    this.disposed = true;
    this.sleeves?.dispose();
    this.dxArrow.dispose();
    for (const a of this.arcs) {
      a.geometry.dispose();
      (a.material as LineBasicMaterial).dispose();
    }
    for (const a of this.singularArrows) a.dispose();
  }
}

/**
 * A chain's sliding (prismatic) joints as the scene draws them: each a sleeve, a box along the
 * slide in the joints' colour, and a rod, as thick as a link, that slides out of it to the joint's
 * origin P_j. One merged mesh for the sleeves (only for a chain that has a sliding joint); the rods
 * are copies of the arm's link mesh, after its links. It reads frames only.
 */
import {
  BoxGeometry,
  type BufferGeometry,
  type Color,
  type Group,
  Matrix4,
  Quaternion,
  Vector3,
} from 'three';
import { type Chain, JOINT_PRISMATIC } from '../solver/index.ts';
// (the type only: the arm's module makes the mesh, so that MergedInstances stays in its chunk)
import type { MergedInstances } from './mergedInstances.ts';

const _o = /*@__PURE__*/ new Vector3();
const _u = /*@__PURE__*/ new Vector3();
const _p = /*@__PURE__*/ new Vector3();
const _c = /*@__PURE__*/ new Vector3();
const _s = /*@__PURE__*/ new Vector3();
const _q = /*@__PURE__*/ new Quaternion();
const _m = /*@__PURE__*/ new Matrix4();
const UP = /*@__PURE__*/ new Vector3(0, 1, 0);
/** A highlighted sleeve is drawn this much wider (as a highlighted hinge is). */
const HIGHLIGHT = 1.35;

/**
 * A sliding joint's sleeve, as distances along its axis u from the slide's zero O⁰ (where the
 * joint's origin is at θ = 0): [back, front]. With a travel that starts at lo > 0 the sleeve is
 * [0, lo], so that the rod (from the sleeve's back to P_j = O⁰ + θ u) is always in it and slides
 * out of it as θ grows; without one (lo ≤ 0, or no limit) it is [−min, 0].
 */
export function sleeveSpan(lo: number, min: number): [number, number] {
  return Number.isFinite(lo) && lo > 0 ? [0, lo] : [-min, 0];
}

/** The indices of a chain's sliding joints. */
export function slidingJoints(chain: Chain): number[] {
  const out: number[] = [];
  for (let j = 0; j < chain.jointCount; j++) if (chain.types[j] === JOINT_PRISMATIC) out.push(j);
  return out;
}

/** What the sleeves read of the arm that draws them (ArmView). */
export interface SleeveHost {
  readonly chain: Chain;
  readonly group: Group;
  /** The hinge cylinders, one per joint: a sliding joint's is not drawn. */
  readonly joints: MergedInstances;
  /** The link mesh: its copies after the n·dashes links are the rods. */
  readonly links: MergedInstances;
  readonly dashes: number;
  readonly jointRadius: number;
  readonly jointLength: number;
  readonly linkR: number;
  readonly jointColor: Color;
  readonly highlightColor: Color;
  readonly highlighted: number;
  readonly lastFrames: Float64Array | null;
  /** The compare arm's (its meshes are named so). */
  readonly ghost: boolean;
}

export class Sleeves {
  readonly mesh: MergedInstances;
  readonly joints: readonly number[];
  private readonly geometry = new BoxGeometry(1, 1, 1);
  /** A sleeve's side, its length without a travel (sleeveSpan), and the first rod's link copy. */
  private readonly width: number;
  private readonly min: number;
  private readonly rodFrom: number;
  /** Each sleeve's [back, front] along its axis (sleeveSpan of its joint's lowest value): fixed. */
  private readonly spans: [number, number][];

  /**
   * The sleeves of `arm`'s sliding joints, added to its group and drawn at its last frames;
   * `merged(geometry, copies)` makes a merged mesh with a colour per copy in the joints' material.
   */
  constructor(
    private readonly arm: SleeveHost,
    merged: (geometry: BufferGeometry, copies: number) => MergedInstances,
  ) {
    const chain = arm.chain;
    this.joints = slidingJoints(chain);
    this.width = 1.6 * arm.jointRadius;
    this.min = 2 * arm.jointLength;
    this.rodFrom = chain.jointCount * arm.dashes;
    // a joint's own lowest value (with mimic joints a_j·θ + b_j over its coordinate's range)
    this.spans = this.joints.map((j) => sleeveSpan(chain.jointRange(j)[0], this.min));
    this.mesh = merged(this.geometry, this.joints.length);
    this.joints.forEach((j, k) =>
      this.mesh.setColorAt(
        k,
        arm.chain.jointCoordinate[j] === arm.highlighted ? arm.highlightColor : arm.jointColor,
      ),
    );
    this.mesh.frustumCulled = false;
    this.mesh.name = arm.ghost ? 'compare sliding joints' : 'sliding joints';
    arm.group.add(this.mesh);
    if (arm.lastFrames) {
      this.update(arm.lastFrames, arm.highlighted);
      arm.links.changed();
      arm.joints.changed();
    }
  }

  /**
   * Joint j's slide's zero O⁰ = T_parent · origin_j, its axis u_j (T_j turns as T_parent · RPY
   * does: a slide does not rotate), θ_j = (P_j − O⁰) · u_j; the sleeve spans sleeveSpan(lo_j)
   * along u_j from O⁰, and the rod runs from the sleeve's back to P_j. `highlighted`: a coordinate, whose joints are
   * drawn wider, or −1. The caller marks the links and the joints changed.
   */
  update(frames: Float64Array, highlighted: number): void {
    const chain = this.arm.chain,
      fixed = chain.fixed,
      axes = chain.axes,
      rodRadius = this.arm.linkR;
    this.joints.forEach((j, k) => {
      const p = chain.parents[j];
      const prev = p < 0 ? chain.base : frames,
        po = p < 0 ? 0 : 16 * p,
        o = 16 * j;
      const x = fixed[o + 12],
        y = fixed[o + 13],
        z = fixed[o + 14];
      _o.set(
        prev[po] * x + prev[po + 4] * y + prev[po + 8] * z + prev[po + 12],
        prev[po + 1] * x + prev[po + 5] * y + prev[po + 9] * z + prev[po + 13],
        prev[po + 2] * x + prev[po + 6] * y + prev[po + 10] * z + prev[po + 14],
      );
      // u_j = R_j a_j, the slide's axis in the world
      const ax = axes[3 * j],
        ay = axes[3 * j + 1],
        az = axes[3 * j + 2];
      _u.set(
        frames[o] * ax + frames[o + 4] * ay + frames[o + 8] * az,
        frames[o + 1] * ax + frames[o + 5] * ay + frames[o + 9] * az,
        frames[o + 2] * ax + frames[o + 6] * ay + frames[o + 10] * az,
      );
      _p.set(frames[o + 12], frames[o + 13], frames[o + 14]);
      const theta = _c.subVectors(_p, _o).dot(_u);
      const [back, front] = this.spans[k];
      _q.setFromUnitVectors(UP, _u);
      const w = this.width * (chain.jointCoordinate[j] === highlighted ? HIGHLIGHT : 1);
      _c.copy(_o).addScaledVector(_u, 0.5 * (back + front));
      this.mesh.setMatrixAt(k, _m.compose(_c, _q, _s.set(w, front - back, w)));
      // no hinge at a slide: its cylinder collapsed to a point
      this.arm.joints.setMatrixAt(j, _m.makeScale(0, 0, 0).setPosition(_p));
      const rod = theta - back;
      _c.copy(_o).addScaledVector(_u, back + 0.5 * rod);
      this.arm.links.setMatrixAt(
        this.rodFrom + k,
        _m.compose(_c, _q, _s.set(rodRadius, Math.abs(rod), rodRadius)),
      );
    });
    this.mesh.changed();
  }

  /** Colour joint j's sleeve, if j slides; returns whether it does. */
  colorJoint(j: number, color: Color): boolean {
    const k = this.joints.indexOf(j);
    if (k < 0) return false;
    this.mesh.setColorAt(k, color);
    this.mesh.colorsChanged();
    return true;
  }

  dispose(): void {
    this.mesh.dispose();
    this.geometry.dispose();
  }
}

/**
 * Lesson overlays on an arm: each joint's local frame (x, y, z axes of T_j), and the Jacobian's
 * columns as arrows: u_j = T_j z_j at P_j, and v_j = u_j × (P_n − P_j) at the end effector (the
 * velocity E gets from a unit speed of joint j). They read the frames and the solver's 6×n
 * Jacobian; they compute nothing of their own.
 */
import {
  Color,
  CylinderGeometry,
  Group,
  InstancedMesh,
  Matrix4,
  MeshBasicMaterial,
  Quaternion,
  Vector3,
} from 'three';
import { FatArrow } from './fatArrow.ts';
import type { Chain } from '../solver/index.ts';
import { LESSON_COLORS } from '../theme/palette.ts';

const _o = /*@__PURE__*/ new Vector3();
const _d = /*@__PURE__*/ new Vector3();
const _s = /*@__PURE__*/ new Vector3();
const _up = /*@__PURE__*/ new Vector3(0, 1, 0);
const _q = /*@__PURE__*/ new Quaternion();
const _m = /*@__PURE__*/ new Matrix4();

/**
 * The x, y, z axes of T_1 … T_n as thin rods coloured x, y, z (one instanced mesh), drawn over
 * the arm: an axis starts inside its joint, and the x axis lies along the link.
 */
export class FrameAxes {
  readonly object: InstancedMesh;
  private readonly geometry = new CylinderGeometry(1, 1, 1, 8).translate(0, 0.5, 0);

  constructor(
    private readonly chain: Chain,
    private readonly length: number,
    private readonly radius = 0.05 * length,
  ) {
    const n = chain.jointCount;
    this.object = new InstancedMesh(
      this.geometry,
      new MeshBasicMaterial({ depthTest: false, transparent: true }),
      3 * n,
    );
    const colors = [LESSON_COLORS.axisX, LESSON_COLORS.axisY, LESSON_COLORS.axisZ].map(
      (c) => new Color(c),
    );
    for (let j = 0; j < n; j++)
      for (let a = 0; a < 3; a++) this.object.setColorAt(3 * j + a, colors[a]);
    this.object.renderOrder = 2;
    this.object.frustumCulled = false;
    this.object.name = 'local frames';
  }

  update(frames: Float64Array): void {
    const L = this.length,
      r = this.radius;
    for (let j = 0; j < this.chain.jointCount; j++) {
      const o = 16 * j;
      _o.set(frames[o + 12], frames[o + 13], frames[o + 14]);
      for (let a = 0; a < 3; a++) {
        // column a of T_j is the direction of its local axis a
        _d.set(frames[o + 4 * a], frames[o + 4 * a + 1], frames[o + 4 * a + 2]).normalize();
        _q.setFromUnitVectors(_up, _d);
        this.object.setMatrixAt(3 * j + a, _m.compose(_o, _q, _s.set(r, L, r)));
      }
    }
    this.object.instanceMatrix.needsUpdate = true;
  }

  dispose(): void {
    this.object.removeFromParent();
    this.geometry.dispose();
    (this.object.material as MeshBasicMaterial).dispose();
    this.object.dispose();
  }
}

/** u_j at P_j and v_j at E, from the 6×n Jacobian (rows v_x v_y v_z ω_x ω_y ω_z). */
export class ColumnArrows {
  readonly object = new Group();
  private readonly u: FatArrow[] = [];
  private readonly v: FatArrow[] = [];

  constructor(
    private readonly chain: Chain,
    private readonly scale: number,
  ) {
    for (let j = 0; j < chain.n; j++) {
      const u = new FatArrow(LESSON_COLORS.u, 0.011 * scale);
      const v = new FatArrow(LESSON_COLORS.v, 0.011 * scale);
      u.name = `u${j + 1}`;
      v.name = `v${j + 1}`;
      this.u.push(u);
      this.v.push(v);
      this.object.add(u, v);
    }
    this.object.name = 'Jacobian columns';
  }

  update(frames: Float64Array, J6: Float64Array): void {
    const n = this.chain.n,
      s = this.scale,
      e = 16 * this.chain.jointCount,
      leader = this.chain.leaderJoint;
    for (let j = 0; j < n; j++) {
      // column j's joint: joint j, or with mimic joints coordinate j's leader (whose column is Σ a_k u_k)
      const o = 16 * leader[j];
      // u_j = T_j z_j, drawn at P_j with a fixed length (it is a unit vector)
      _d.set(J6[3 * n + j], J6[4 * n + j], J6[5 * n + j]);
      this.place(this.u[j], _o.set(frames[o + 12], frames[o + 13], frames[o + 14]), _d, 0.18 * s);
      // v_j = u_j × (P_n − P_j), drawn at E with its true length (× 0.5 to fit)
      _d.set(J6[j], J6[n + j], J6[2 * n + j]);
      this.place(
        this.v[j],
        _o.set(frames[e + 12], frames[e + 13], frames[e + 14]),
        _d,
        0.5 * _d.length(),
      );
    }
  }

  private place(a: FatArrow, at: Vector3, dir: Vector3, len: number): void {
    const l = dir.length();
    if (!(l > 1e-9) || !(len > 1e-6)) {
      a.visible = false;
      return;
    }
    a.visible = true;
    a.position.copy(at);
    a.setDirection(dir.multiplyScalar(1 / l));
    const head = Math.min(0.35 * len, 0.06 * this.scale);
    a.setLength(len, head, head * 0.55);
  }

  dispose(): void {
    this.object.removeFromParent();
    for (const a of [...this.u, ...this.v]) a.dispose();
  }
}

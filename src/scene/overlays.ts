/**
 * Lesson overlays on an arm: each joint's local frame (x, y, z axes of T_j), and the Jacobian's
 * columns as arrows: u_j = T_j z_j at P_j, and v_j = u_j × (P_n − P_j) at the end effector (the
 * velocity E gets from a unit speed of joint j). They read the frames and the solver's 6×n
 * Jacobian; they compute nothing of their own.
 */
import { ArrowHelper, BufferAttribute, BufferGeometry, Group, LineBasicMaterial, LineSegments, Vector3 } from 'three';
import type { Chain } from '../solver/chain.ts';
import { LESSON_COLORS } from './palette.ts';

const _o = /*@__PURE__*/ new Vector3();
const _d = /*@__PURE__*/ new Vector3();

/** The x, y, z axes of T_1 … T_n as line segments, coloured x, y, z. */
export class FrameAxes {
  readonly object: LineSegments;
  private readonly positions: Float32Array;

  constructor(private readonly chain: Chain, private readonly length: number) {
    const n = chain.n;
    this.positions = new Float32Array(n * 6 * 3);
    const colors = new Float32Array(n * 6 * 3);
    const rgb = [LESSON_COLORS.axisX, LESSON_COLORS.axisY, LESSON_COLORS.axisZ].map((c) => [(c >> 16 & 255) / 255, (c >> 8 & 255) / 255, (c & 255) / 255]);
    for (let j = 0; j < n; j++) for (let a = 0; a < 3; a++) for (let e = 0; e < 2; e++) colors.set(rgb[a], ((j * 3 + a) * 2 + e) * 3);
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(this.positions, 3));
    g.setAttribute('color', new BufferAttribute(colors, 3));
    // drawn over the arm: the axes start inside the joints, and would be hidden there
    this.object = new LineSegments(g, new LineBasicMaterial({ vertexColors: true, depthTest: false, transparent: true }));
    this.object.renderOrder = 2;
    this.object.name = 'local frames';
    this.object.frustumCulled = false;
  }

  update(frames: Float64Array): void {
    const p = this.positions, L = this.length;
    for (let j = 0; j < this.chain.n; j++) {
      const o = 16 * j;
      for (let a = 0; a < 3; a++) {
        const k = ((j * 3 + a) * 2) * 3;
        p[k] = frames[o + 12]; p[k + 1] = frames[o + 13]; p[k + 2] = frames[o + 14];
        // column a of T_j is the direction of its local axis a
        p[k + 3] = frames[o + 12] + L * frames[o + 4 * a]; p[k + 4] = frames[o + 13] + L * frames[o + 4 * a + 1]; p[k + 5] = frames[o + 14] + L * frames[o + 4 * a + 2];
      }
    }
    (this.object.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
  }

  dispose(): void {
    this.object.removeFromParent();
    this.object.geometry.dispose();
    (this.object.material as LineBasicMaterial).dispose();
  }
}

/** u_j at P_j and v_j at E, from the 6×n Jacobian (rows v_x v_y v_z ω_x ω_y ω_z). */
export class ColumnArrows {
  readonly object = new Group();
  private readonly u: ArrowHelper[] = [];
  private readonly v: ArrowHelper[] = [];

  constructor(private readonly chain: Chain, private readonly scale: number) {
    for (let j = 0; j < chain.n; j++) {
      const u = new ArrowHelper(new Vector3(0, 0, 1), new Vector3(), 1, LESSON_COLORS.u);
      const v = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(), 1, LESSON_COLORS.v);
      u.name = `u${j + 1}`; v.name = `v${j + 1}`;
      this.u.push(u); this.v.push(v);
      this.object.add(u, v);
    }
    this.object.name = 'Jacobian columns';
  }

  update(frames: Float64Array, J6: Float64Array): void {
    const n = this.chain.n, s = this.scale, e = 16 * n;
    for (let j = 0; j < n; j++) {
      const o = 16 * j;
      // u_j = T_j z_j, drawn at P_j with a fixed length (it is a unit vector)
      _d.set(J6[3 * n + j], J6[4 * n + j], J6[5 * n + j]);
      this.place(this.u[j], _o.set(frames[o + 12], frames[o + 13], frames[o + 14]), _d, 0.18 * s);
      // v_j = u_j × (P_n − P_j), drawn at E with its true length (× 0.5 to fit)
      _d.set(J6[j], J6[n + j], J6[2 * n + j]);
      this.place(this.v[j], _o.set(frames[e + 12], frames[e + 13], frames[e + 14]), _d, 0.5 * _d.length());
    }
  }

  private place(a: ArrowHelper, at: Vector3, dir: Vector3, len: number): void {
    const l = dir.length();
    if (!(l > 1e-9) || !(len > 1e-6)) { a.visible = false; return; }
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

/**
 * An arrow with a solid shaft (a cylinder) and a cone head, so that it reads on a projector and
 * a phone; three.js's ArrowHelper draws its shaft as a 1-pixel line. Same use as ArrowHelper:
 * position at the tail, setDirection(unit), setLength(length, headLength, headWidth).
 * The geometries are shared by every arrow; each arrow has its own material.
 */
import {
  ConeGeometry,
  CylinderGeometry,
  Group,
  Mesh,
  MeshBasicMaterial,
  Quaternion,
  Vector3,
} from 'three';

const _up = /*@__PURE__*/ new Vector3(0, 1, 0);
const _q = /*@__PURE__*/ new Quaternion();
// unit shaft and head along +y, from y = 0 to y = 1
const SHAFT = /*@__PURE__*/ new CylinderGeometry(1, 1, 1, 10).translate(0, 0.5, 0);
const HEAD = /*@__PURE__*/ new ConeGeometry(1, 1, 14).translate(0, 0.5, 0);

export class FatArrow extends Group {
  private readonly shaft: Mesh;
  private readonly head: Mesh;
  private readonly material: MeshBasicMaterial;

  /** @param radius shaft radius (world units) */
  constructor(
    color: number,
    private readonly radius: number,
  ) {
    super();
    this.material = new MeshBasicMaterial({ color });
    this.shaft = new Mesh(SHAFT, this.material);
    this.head = new Mesh(HEAD, this.material);
    this.add(this.shaft, this.head);
  }

  setDirection(dir: Vector3): this {
    // dir is a unit vector; (0, −1, 0) needs the explicit half turn
    if (dir.y < -0.99999) this.quaternion.set(1, 0, 0, 0);
    else this.quaternion.copy(_q.setFromUnitVectors(_up, dir));
    return this;
  }

  setLength(length: number, headLength = 0.2 * length, headWidth = 0.2 * headLength): this {
    const h = Math.min(headLength, length);
    this.shaft.scale.set(this.radius, Math.max(length - h, 1e-9), this.radius);
    this.head.scale.set(
      Math.max(headWidth / 2, 1.6 * this.radius),
      h,
      Math.max(headWidth / 2, 1.6 * this.radius),
    );
    this.head.position.y = length - h;
    return this;
  }

  /** Drawn over everything else (no depth test, drawn last): an arrow that must not hide under a sphere. */
  drawOnTop(): this {
    this.material.depthTest = false;
    this.shaft.renderOrder = this.head.renderOrder = 10;
    return this;
  }

  /** The arrow's tip in world coordinates (into `out`): its tail, the position, plus its length along its direction. */
  tipWorld(out: Vector3): Vector3 {
    this.updateWorldMatrix(true, false);
    return out.set(0, this.head.position.y + this.head.scale.y, 0).applyMatrix4(this.matrixWorld);
  }

  setColor(color: number): this {
    this.material.color.set(color);
    return this;
  }

  /** Frees the material (the geometries are shared by all arrows and stay). */
  override dispose(): void {
    this.material.dispose();
    super.dispose();
  }
}

/**
 * Many copies of one small geometry (the joints' or the links' cylinder) as ONE ordinary mesh:
 * each copy's vertices are placed by its matrix here, in JavaScript, and drawn in one draw call
 * without instancing. An InstancedMesh would draw them in one call too, but a software renderer
 * (SwiftShader, llvmpipe) pays for each instance as for a draw of its own: snake(100)'s 200
 * cylinders cost it about a quarter of the frame (`npm run bench`). Placing a copy is a
 * 4×4 transform of its vertices (and the inverse-transpose of its normals), a few thousand
 * vertices a frame for snake(100), and allocates nothing. The API is the part of InstancedMesh's
 * that the arm uses: setMatrixAt, setColorAt, then changed().
 */
import {
  BufferAttribute,
  BufferGeometry,
  type Color,
  type Material,
  Matrix3,
  type Matrix4,
  Mesh,
} from 'three';

const _n = /*@__PURE__*/ new Matrix3();

export class MergedInstances extends Mesh<BufferGeometry, Material> {
  private readonly basePositions: ArrayLike<number>;
  private readonly baseNormals: ArrayLike<number>;
  /** Vertices per copy. */
  private readonly per: number;
  private readonly positions: Float32Array;
  private readonly normals: Float32Array;
  private readonly colors: Float32Array | null;

  /**
   * `copies` copies of `base` (indexed or not; its positions and normals are read once); with
   * `colors`, a colour per copy (the material must have vertexColors: the colour multiplies it).
   */
  constructor(
    base: BufferGeometry,
    material: Material,
    readonly copies: number,
    colors = false,
  ) {
    const p = base.getAttribute('position'),
      nrm = base.getAttribute('normal');
    if (!p || !nrm)
      throw new Error('MergedInstances: the base geometry needs positions and normals');
    const per = p.count;
    const geometry = new BufferGeometry();
    const count = copies;
    const positions = new Float32Array(3 * per * count),
      normals = new Float32Array(3 * per * count);
    geometry.setAttribute('position', new BufferAttribute(positions, 3));
    geometry.setAttribute('normal', new BufferAttribute(normals, 3));
    const colorArray = colors ? new Float32Array(3 * per * count).fill(1) : null;
    if (colorArray) geometry.setAttribute('color', new BufferAttribute(colorArray, 3));
    const idx = base.getIndex();
    if (idx) {
      const k = idx.count,
        index = new (per * count > 65535 ? Uint32Array : Uint16Array)(k * count);
      for (let c = 0; c < count; c++)
        for (let i = 0; i < k; i++) index[k * c + i] = per * c + idx.getX(i);
      geometry.setIndex(new BufferAttribute(index, 1));
    }
    super(geometry, material);
    this.basePositions = Float32Array.from({ length: 3 * per }, (_, i) =>
      p.getComponent(Math.floor(i / 3), i % 3),
    );
    this.baseNormals = Float32Array.from({ length: 3 * per }, (_, i) =>
      nrm.getComponent(Math.floor(i / 3), i % 3),
    );
    this.per = per;
    this.positions = positions;
    this.normals = normals;
    this.colors = colorArray;
  }

  /** Place copy `i` by `m`: p' = m p, n' = normalize((m₃ₓ₃)⁻ᵀ n). A degenerate m (a link of length 0) leaves zero normals. */
  setMatrixAt(i: number, m: Matrix4): void {
    const e = m.elements,
      ne = _n.getNormalMatrix(m).elements;
    const bp = this.basePositions,
      bn = this.baseNormals,
      P = this.positions,
      N = this.normals;
    for (let v = 0, o = 3 * this.per * i, b = 0; v < this.per; v++, o += 3, b += 3) {
      const x = bp[b],
        y = bp[b + 1],
        z = bp[b + 2];
      P[o] = e[0] * x + e[4] * y + e[8] * z + e[12];
      P[o + 1] = e[1] * x + e[5] * y + e[9] * z + e[13];
      P[o + 2] = e[2] * x + e[6] * y + e[10] * z + e[14];
      const a = bn[b],
        c = bn[b + 1],
        d = bn[b + 2];
      const nx = ne[0] * a + ne[3] * c + ne[6] * d,
        ny = ne[1] * a + ne[4] * c + ne[7] * d,
        nz = ne[2] * a + ne[5] * c + ne[8] * d;
      const len = Math.hypot(nx, ny, nz);
      const s = len > 0 && Number.isFinite(len) ? 1 / len : 0;
      N[o] = nx * s;
      N[o + 1] = ny * s;
      N[o + 2] = nz * s;
    }
  }

  /** Colour copy `i` (with colors on); call colorsChanged() after the last, as InstancedMesh's instanceColor.needsUpdate. */
  setColorAt(i: number, c: Color): void {
    const C = this.colors;
    if (!C) return;
    for (let v = 0, o = 3 * this.per * i; v < this.per; v++, o += 3) {
      C[o] = c.r;
      C[o + 1] = c.g;
      C[o + 2] = c.b;
    }
  }

  /** Upload what setMatrixAt() wrote. */
  changed(): void {
    this.geometry.getAttribute('position').needsUpdate = true;
    this.geometry.getAttribute('normal').needsUpdate = true;
    // the copies moved: the bounds are computed again when asked for
    this.geometry.boundingSphere = null;
    this.geometry.boundingBox = null;
  }

  colorsChanged(): void {
    const c = this.geometry.getAttribute('color');
    if (c) c.needsUpdate = true;
  }

  /** Free the merged geometry (the base geometry is its owner's). */
  override dispose(): void {
    this.geometry.dispose();
  }
}

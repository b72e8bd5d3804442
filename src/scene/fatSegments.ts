/**
 * Fat line segments drawn with three's LineMaterial (a width in screen pixels) but without
 * instancing. three's LineSegmentsGeometry draws one instance per segment; a software renderer
 * (SwiftShader, llvmpipe) pays for every instance as for a draw of its own, so the trail's 400
 * segments and the ellipse's 192 cost more than the whole arm (`npm run bench`: arm7 about 38
 * fps with them instanced, about 50 without). Here each segment's eight corner vertices carry the
 * segment's ends as ordinary vertex attributes, under the names LineMaterial's shader reads
 * (instanceStart, instanceEnd), so that one ordinary draw of 18 indices per segment draws them
 * all, with the same shader and the same look. Writing a segment allocates nothing.
 */
import { BufferAttribute, BufferGeometry } from 'three';

/** The corners of one segment's quad and round ends, as LineSegmentsGeometry has them. */
const CORNERS = [-1, 2, 0, 1, 2, 0, -1, 1, 0, 1, 1, 0, -1, 0, 0, 1, 0, 0, -1, -1, 0, 1, -1, 0];
const UVS = [-1, 2, 1, 2, -1, 1, 1, 1, -1, -1, 1, -1, -1, -2, 1, -2];
const INDEX = [0, 2, 1, 2, 3, 1, 2, 4, 3, 4, 5, 3, 4, 6, 5, 6, 7, 5];
/** Vertices and indices per segment. */
const V = 8,
  I = INDEX.length;

export class FatSegmentsGeometry extends BufferGeometry {
  private readonly starts: Float32Array;
  private readonly ends: Float32Array;
  private readonly startAttribute: BufferAttribute;
  private readonly endAttribute: BufferAttribute;
  private drawn = 0;

  /** Room for `capacity` segments; none is drawn until setCount(). */
  constructor(readonly capacity: number) {
    super();
    const positions = new Float32Array(3 * V * capacity),
      uvs = new Float32Array(2 * V * capacity);
    const index = new (capacity * V > 65535 ? Uint32Array : Uint16Array)(I * capacity);
    for (let s = 0; s < capacity; s++) {
      positions.set(CORNERS, 3 * V * s);
      uvs.set(UVS, 2 * V * s);
      for (let k = 0; k < I; k++) index[I * s + k] = V * s + INDEX[k];
    }
    this.setIndex(new BufferAttribute(index, 1));
    this.setAttribute('position', new BufferAttribute(positions, 3));
    this.setAttribute('uv', new BufferAttribute(uvs, 2));
    this.starts = new Float32Array(3 * V * capacity);
    this.ends = new Float32Array(3 * V * capacity);
    this.startAttribute = new BufferAttribute(this.starts, 3);
    this.endAttribute = new BufferAttribute(this.ends, 3);
    this.setAttribute('instanceStart', this.startAttribute);
    this.setAttribute('instanceEnd', this.endAttribute);
    this.setDrawRange(0, 0);
  }

  /** Segments drawn. */
  get count(): number {
    return this.drawn;
  }

  /** Segment `i` from a to b (call changed() after the last). */
  setSegment(
    i: number,
    ax: number,
    ay: number,
    az: number,
    bx: number,
    by: number,
    bz: number,
  ): void {
    const s = this.starts,
      e = this.ends;
    for (let v = 0, o = 3 * V * i; v < V; v++, o += 3) {
      s[o] = ax;
      s[o + 1] = ay;
      s[o + 2] = az;
      e[o] = bx;
      e[o + 1] = by;
      e[o + 2] = bz;
    }
  }

  /** Segments from `pairs` (6 numbers each: a, b), from segment 0. */
  setSegments(pairs: ArrayLike<number>): void {
    const n = Math.min(this.capacity, Math.floor(pairs.length / 6));
    for (let i = 0; i < n; i++) {
      const o = 6 * i;
      this.setSegment(
        i,
        pairs[o],
        pairs[o + 1],
        pairs[o + 2],
        pairs[o + 3],
        pairs[o + 4],
        pairs[o + 5],
      );
    }
    this.setCount(n);
    this.changed();
  }

  /** Drop the first segment; the others move down by one. */
  shift(): void {
    this.starts.copyWithin(0, 3 * V);
    this.ends.copyWithin(0, 3 * V);
  }

  /** Draw the first `n` segments. */
  setCount(n: number): void {
    this.drawn = Math.max(0, Math.min(this.capacity, n));
    this.setDrawRange(0, I * this.drawn);
  }

  /** Upload what setSegment() and shift() wrote. */
  changed(): void {
    this.startAttribute.needsUpdate = true;
    this.endAttribute.needsUpdate = true;
  }
}

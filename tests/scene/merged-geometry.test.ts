/**
 * The non-instanced geometry of the arm (issue 10, item 10): MergedInstances places copies of a
 * geometry in JavaScript, FatSegmentsGeometry carries fat-line segments as ordinary vertex
 * attributes. Checked against three.js's own transforms (Vector3.applyMatrix4, Matrix3
 * getNormalMatrix) in Node, where three runs without WebGL.
 */
import {
  BufferGeometry,
  Color,
  CylinderGeometry,
  Matrix3,
  Matrix4,
  MeshBasicMaterial,
  Quaternion,
  Vector3,
} from 'three';
import { describe, expect, it } from 'vitest';
import { MergedInstances } from '../../src/scene/mergedInstances.ts';
import { FatSegmentsGeometry } from '../../src/scene/fatSegments.ts';
import { cylinderSegments } from '../../src/scene/armView.ts';

describe('MergedInstances', () => {
  const base = new CylinderGeometry(1, 1, 1, 8);
  const per = base.getAttribute('position').count;
  const m = new Matrix4().compose(
    new Vector3(1, -2, 3),
    new Quaternion().setFromAxisAngle(new Vector3(1, 1, 0).normalize(), 0.7),
    new Vector3(0.1, 2, 0.1),
  );

  it('copy i: positions are m·p and normals normalize((m₃ₓ₃)⁻ᵀ n), as three computes them', () => {
    const mesh = new MergedInstances(base, new MeshBasicMaterial(), 3, true);
    mesh.setMatrixAt(2, m);
    const P = mesh.geometry.getAttribute('position'),
      N = mesh.geometry.getAttribute('normal');
    const nm = new Matrix3().getNormalMatrix(m);
    for (let v = 0; v < per; v++) {
      const p = new Vector3().fromBufferAttribute(base.getAttribute('position'), v).applyMatrix4(m);
      const n = new Vector3()
        .fromBufferAttribute(base.getAttribute('normal'), v)
        .applyMatrix3(nm)
        .normalize();
      const k = 2 * per + v;
      expect(P.getX(k)).toBeCloseTo(p.x, 5);
      expect(P.getY(k)).toBeCloseTo(p.y, 5);
      expect(P.getZ(k)).toBeCloseTo(p.z, 5);
      expect(N.getX(k)).toBeCloseTo(n.x, 5);
      expect(N.getY(k)).toBeCloseTo(n.y, 5);
      expect(N.getZ(k)).toBeCloseTo(n.z, 5);
    }
    // the other copies are untouched (zeros), and the index points into each copy's own vertices
    expect(P.getX(0)).toBe(0);
    const idx = mesh.geometry.getIndex()!,
      k = base.getIndex()!.count;
    expect(idx.count).toBe(3 * k);
    for (let i = 0; i < k; i++)
      expect(idx.getX(2 * k + i)).toBe(2 * per + base.getIndex()!.getX(i));
  });

  it('a degenerate matrix (a link of length 0) gives zero normals, never NaN; colours go to one copy', () => {
    const mesh = new MergedInstances(base, new MeshBasicMaterial({ vertexColors: true }), 2, true);
    mesh.setMatrixAt(0, new Matrix4().makeScale(1, 0, 1));
    const N = mesh.geometry.getAttribute('normal').array as Float32Array;
    expect([...N].every(Number.isFinite)).toBe(true);
    mesh.setColorAt(1, new Color(1, 0.5, 0.25));
    const C = mesh.geometry.getAttribute('color');
    expect([C.getX(0), C.getY(0), C.getZ(0)]).toEqual([1, 1, 1]);
    expect([C.getX(per), C.getY(per), C.getZ(per)]).toEqual([1, 0.5, 0.25]);
  });

  it('refuses a geometry without normals', () => {
    expect(() => new MergedInstances(new BufferGeometry(), new MeshBasicMaterial(), 1)).toThrow(
      /positions and normals/,
    );
  });

  it('long chains get fewer radial segments', () => {
    expect([3, 12, 13, 40, 41, 100].map(cylinderSegments)).toEqual([20, 20, 12, 12, 8, 8]);
  });
});

describe('FatSegmentsGeometry', () => {
  it('each segment’s 8 corners carry its ends; setCount draws 18 indices per segment; shift drops the first', () => {
    const g = new FatSegmentsGeometry(3);
    g.setSegments([0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 1, 0]);
    expect(g.count).toBe(2);
    expect(g.drawRange).toMatchObject({ start: 0, count: 36 });
    const S = g.getAttribute('instanceStart'),
      E = g.getAttribute('instanceEnd');
    for (let v = 0; v < 8; v++) {
      expect([S.getX(8 + v), S.getY(8 + v), E.getX(8 + v), E.getY(8 + v)]).toEqual([1, 0, 1, 1]);
    }
    g.shift();
    expect([S.getX(0), S.getY(0), E.getX(0), E.getY(0)]).toEqual([1, 0, 1, 1]);
    // the corners are LineSegmentsGeometry's, repeated, and the index stays inside each segment
    const idx = g.getIndex()!;
    for (let i = 0; i < idx.count; i++)
      expect(Math.floor(idx.getX(i) / 8)).toBe(Math.floor(i / 18));
    g.setCount(99);
    expect(g.count).toBe(3);
  });

  it('past 65,535 vertices the index is 32-bit', () => {
    expect(new FatSegmentsGeometry(9000).getIndex()!.array).toBeInstanceOf(Uint32Array);
    expect(new FatSegmentsGeometry(100).getIndex()!.array).toBeInstanceOf(Uint16Array);
  });
});

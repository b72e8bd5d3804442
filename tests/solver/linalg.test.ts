import { describe, expect, it } from 'vitest';
import { Matrix } from 'ml-matrix';
import {
  approxEqual,
  mat4FromPose,
  quatFromMat4,
  rotationVectorBetween,
  rpyFromMat4,
} from '../../src/solver/linalg.ts';
import { mulberry32 } from '../helpers/random.ts';
import { maxAbsDiff } from '../helpers/matrix.ts';

// ---------------------------------------------------------------------------------------------
// Independent references, built with ml-matrix (3×3 rotations, row-major, textbook formulas)
// ---------------------------------------------------------------------------------------------

const rotX = (t: number) =>
  new Matrix([
    [1, 0, 0],
    [0, Math.cos(t), -Math.sin(t)],
    [0, Math.sin(t), Math.cos(t)],
  ]);
const rotY = (t: number) =>
  new Matrix([
    [Math.cos(t), 0, Math.sin(t)],
    [0, 1, 0],
    [-Math.sin(t), 0, Math.cos(t)],
  ]);
const rotZ = (t: number) =>
  new Matrix([
    [Math.cos(t), -Math.sin(t), 0],
    [Math.sin(t), Math.cos(t), 0],
    [0, 0, 1],
  ]);
/** URDF: R = Rz(yaw)·Ry(pitch)·Rx(roll). */
const rpyMatrix = (roll: number, pitch: number, yaw: number) =>
  rotZ(yaw).mmul(rotY(pitch)).mmul(rotX(roll));

/** Rotation by angle φ about unit axis u, as I + sin φ K + (1 − cos φ) K². */
function axisAngle(u: number[], phi: number): Matrix {
  const K = new Matrix([
    [0, -u[2], u[1]],
    [u[2], 0, -u[0]],
    [-u[1], u[0], 0],
  ]);
  return Matrix.eye(3, 3)
    .add(K.clone().mul(Math.sin(phi)))
    .add(K.mmul(K).mul(1 - Math.cos(phi)));
}

function randomUnit(rand: () => number): number[] {
  for (;;) {
    const v = [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1];
    const n = Math.hypot(v[0], v[1], v[2]);
    if (n > 0.1 && n <= 1) return v.map((x) => x / n);
  }
}

/** A column-major 4×4 (the solver's storage) holding rotation R, at offset o of a buffer of `size`. */
function toMat4(R: Matrix, o = 0, size = 16): Float64Array {
  const m = new Float64Array(size);
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) m[o + 4 * c + r] = R.get(r, c);
  m[o + 15] = 1;
  return m;
}

// Hamilton product of [x, y, z, w] quaternions, and rotating a vector by q v q*.
function qmul(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  const [ax, ay, az, aw] = [a[0], a[1], a[2], a[3]];
  const [bx, by, bz, bw] = [b[0], b[1], b[2], b[3]];
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}
function qrotate(q: ArrayLike<number>, v: number[]): number[] {
  const r = qmul(qmul(q, [v[0], v[1], v[2], 0]), [-q[0], -q[1], -q[2], q[3]]);
  return [r[0], r[1], r[2]];
}
const quatOfAxisAngle = (u: number[], phi: number) => [
  u[0] * Math.sin(phi / 2),
  u[1] * Math.sin(phi / 2),
  u[2] * Math.sin(phi / 2),
  Math.cos(phi / 2),
];
const vmaxdiff = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.max(...Array.from(a, (x, i) => Math.abs(x - b[i])));

// ---------------------------------------------------------------------------------------------

describe('approxEqual: |a − b| ≤ max(atol, rtol · max(|a|, |b|))', () => {
  it('relative tolerance for large values', () => {
    expect(approxEqual(1e6, 1e6 * (1 + 1e-13))).toBe(true); // default rtol = 1e-12
    expect(approxEqual(1e6, 1e6 * (1 + 1e-11))).toBe(false);
    expect(approxEqual(-3e200, -3e200 * (1 + 5e-13))).toBe(true);
    expect(approxEqual(1e9, 1e9 + 0.5, 1e-9)).toBe(true); // rtol · 1e9 = 1
    expect(approxEqual(1e9, 1e9 + 2, 1e-9)).toBe(false);
  });

  it('absolute tolerance near zero (default atol = 0, so tiny values are not close to 0)', () => {
    expect(approxEqual(1e-20, 0)).toBe(false);
    expect(approxEqual(1e-20, 0, 1e-12, 1e-15)).toBe(true);
    expect(approxEqual(0, -0)).toBe(true);
    expect(approxEqual(-1e-16, 1e-16, 1e-12, 1e-15)).toBe(true);
    expect(approxEqual(-1e-14, 1e-14, 1e-12, 1e-15)).toBe(false);
  });

  it('relative and absolute together: whichever bound is larger applies, and the bound is inclusive', () => {
    const rtol = 1e-6,
      atol = 1e-3;
    expect(approxEqual(1e-3, 2e-3, rtol, atol)).toBe(true); // |Δ| = 1e-3 = atol
    expect(approxEqual(1e-3, 2.1e-3, rtol, atol)).toBe(false);
    expect(approxEqual(1e4, 1e4 + 9e-3, rtol, atol)).toBe(true); // rtol · 1e4 = 1e-2 > atol
    expect(approxEqual(1e4, 1e4 + 2e-2, rtol, atol)).toBe(false);
    expect(approxEqual(1, 1.5, 0, 0.5)).toBe(true); // exactly on the bound (0.5 and 1.5 are exact)
    expect(approxEqual(1, 1.5, 0, 0.4999)).toBe(false);
    // symmetric in a and b
    for (const [a, b] of [
      [1, 1 + 1e-7],
      [3e-9, -2e-9],
      [1e5, 1.0001e5],
    ]) {
      expect(approxEqual(a, b, rtol, atol)).toBe(approxEqual(b, a, rtol, atol));
    }
  });

  it('NaN is never close to anything, whatever the tolerances', () => {
    expect(approxEqual(NaN, NaN)).toBe(false);
    expect(approxEqual(NaN, 0)).toBe(false);
    expect(approxEqual(0, NaN, 1, 1e300)).toBe(false);
    expect(approxEqual(NaN, 1, Infinity, Infinity)).toBe(false);
    expect(approxEqual(NaN, Infinity)).toBe(false);
  });

  it('equal infinities are close; an infinity is not close to a different infinity or to a finite number', () => {
    expect(approxEqual(Infinity, Infinity)).toBe(true);
    expect(approxEqual(-Infinity, -Infinity)).toBe(true);
    // |∞ − x| = ∞ can never be within a relative bound of a finite difference
    expect(approxEqual(Infinity, -Infinity)).toBe(false);
    expect(approxEqual(Infinity, 1e308)).toBe(false);
    expect(approxEqual(0, -Infinity)).toBe(false);
  });
});

describe('mat4FromPose: Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll), column-major', () => {
  it('matches the explicit ml-matrix product, random poses (seed 101)', () => {
    const rand = mulberry32(101);
    for (let t = 0; t < 200; t++) {
      const [x, y, z] = [rand() * 4 - 2, rand() * 4 - 2, rand() * 4 - 2];
      const [roll, pitch, yaw] = [
        (rand() * 2 - 1) * Math.PI,
        (rand() * 2 - 1) * Math.PI,
        (rand() * 2 - 1) * Math.PI,
      ];
      const ref = new Matrix(4, 4);
      ref.setSubMatrix(rpyMatrix(roll, pitch, yaw), 0, 0);
      ref.set(0, 3, x);
      ref.set(1, 3, y);
      ref.set(2, 3, z);
      ref.set(3, 3, 1);
      const m = mat4FromPose(new Float64Array(16), 0, x, y, z, roll, pitch, yaw);
      const got = new Matrix([0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m[4 * c + r])));
      expect(maxAbsDiff(got, ref)).toBeLessThan(1e-15);
    }
  });

  it('writes at the offset and nowhere else; the columns of pure rotations are the rotated unit axes', () => {
    const buf = new Float64Array(48).fill(7);
    mat4FromPose(buf, 16, 1, 2, 3, 0, 0, Math.PI / 2);
    expect(Array.from(buf.subarray(0, 16))).toEqual(new Array(16).fill(7));
    expect(Array.from(buf.subarray(32))).toEqual(new Array(16).fill(7));
    // yaw = 90°: x ↦ y, y ↦ −x, translation (1, 2, 3) in the last column, bottom row 0 0 0 1
    const m = buf.subarray(16, 32);
    expect(vmaxdiff(m, [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1])).toBeLessThan(1e-16);
  });
});

describe('rpyFromMat4: inverse of mat4FromPose', () => {
  function roundTripError(R: Matrix): { err: number; rpy: number[] } {
    const rpy = Array.from(rpyFromMat4([0, 0, 0], toMat4(R)));
    return { err: maxAbsDiff(rpyMatrix(rpy[0], rpy[1], rpy[2]), R), rpy };
  }

  it('random rotations (random axis and angle, seed 202): same matrix, angles in range', () => {
    const rand = mulberry32(202);
    for (let t = 0; t < 500; t++) {
      const R = axisAngle(randomUnit(rand), (rand() * 2 - 1) * Math.PI);
      const { err, rpy } = roundTripError(R);
      expect(err).toBeLessThan(1e-14);
      expect(Math.abs(rpy[0])).toBeLessThanOrEqual(Math.PI);
      expect(Math.abs(rpy[1])).toBeLessThanOrEqual(Math.PI / 2);
      expect(Math.abs(rpy[2])).toBeLessThanOrEqual(Math.PI);
    }
  });

  it('recovers the angles themselves away from gimbal lock (seed 203)', () => {
    const rand = mulberry32(203);
    for (let t = 0; t < 200; t++) {
      const rpy = [(rand() * 2 - 1) * 3.1, (rand() * 2 - 1) * 1.5, (rand() * 2 - 1) * 3.1];
      const out = rpyFromMat4([0, 0, 0], toMat4(rpyMatrix(rpy[0], rpy[1], rpy[2])));
      expect(vmaxdiff(out, rpy)).toBeLessThan(1e-13);
    }
  });

  it('gimbal lock, pitch = ±π/2 exactly (seed 204): the same rotation matrix (angles are not unique there)', () => {
    const rand = mulberry32(204);
    for (const s of [1, -1]) {
      for (let t = 0; t < 100; t++) {
        const R = rpyMatrix(
          (rand() * 2 - 1) * Math.PI,
          (s * Math.PI) / 2,
          (rand() * 2 - 1) * Math.PI,
        );
        const { err, rpy } = roundTripError(R);
        expect(err).toBeLessThan(1e-14);
        expect(rpy[1]).toBeCloseTo((s * Math.PI) / 2, 12);
      }
    }
  });

  it('near gimbal lock, pitch = ±(π/2 − δ), for rotations that come out of a matrix product (δ = 1e-13 … 1e-5)', () => {
    // A rotation produced by arithmetic (here Q · (Qᵀ · R₀), equal to R₀ up to rounding) carries
    // absolute errors of a few ulps in every entry. The inverse must still give angles whose
    // matrix is R to about that accuracy; 1e-11 leaves a wide margin.
    const Q = rotZ(0.3).mmul(rotY(0.7)).mmul(rotX(1.1));
    let worst = 0,
      worstDelta = 0;
    for (const delta of [1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5]) {
      for (const s of [1, -1]) {
        for (let k = 0; k < 20; k++) {
          const R0 = rpyMatrix(-0.3 + 0.21 * k, s * (Math.PI / 2 - delta), 0.1 + 0.37 * k);
          const R = Q.mmul(Q.transpose().mmul(R0));
          const { err } = roundTripError(R);
          if (err > worst) {
            worst = err;
            worstDelta = delta;
          }
        }
      }
    }
    expect(worst, `worst round-trip error ${worst} at δ = ${worstDelta}`).toBeLessThan(1e-11);
  });
});

describe('quatFromMat4: unit quaternion [x, y, z, w] with w ≥ 0', () => {
  function checkQuat(R: Matrix, rand: () => number) {
    const q = quatFromMat4([0, 0, 0, 0], toMat4(R));
    expect(Math.abs(Math.hypot(q[0], q[1], q[2], q[3]) - 1)).toBeLessThan(1e-15);
    expect(q[3]).toBeGreaterThanOrEqual(0);
    // the quaternion rotates vectors exactly as the matrix does
    for (let k = 0; k < 3; k++) {
      const v = [rand() * 2 - 1, rand() * 2 - 1, rand() * 2 - 1];
      const Rv = R.mmul(Matrix.columnVector(v)).getColumn(0);
      expect(vmaxdiff(qrotate(q, v), Rv)).toBeLessThan(1e-14);
    }
    return q;
  }

  it('random rotations (seed 301): matches (u sin φ/2, cos φ/2) for the known axis u and angle φ ∈ (0, π)', () => {
    const rand = mulberry32(301);
    for (let t = 0; t < 500; t++) {
      const u = randomUnit(rand),
        phi = rand() * Math.PI;
      const q = checkQuat(axisAngle(u, phi), rand);
      expect(vmaxdiff(q, quatOfAxisAngle(u, phi))).toBeLessThan(1e-14);
    }
  });

  it('identity, tiny angles, and every branch of Shepperd’s method (half-turns about x, y, z and oblique axes; test vectors seed 302)', () => {
    const rand = mulberry32(302);
    expect(Array.from(checkQuat(Matrix.eye(3, 3), rand))).toEqual([0, 0, 0, 1]);
    const q0 = checkQuat(axisAngle([0, 0, 1], 1e-9), rand);
    expect(q0[2]).toBeCloseTo(0.5e-9, 20);
    const axes = [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [1, 1, 1],
      [-1, 2, 0.5],
      [0.2, -0.3, 3],
      [1, -1, 0],
    ].map((v) => {
      const n = Math.hypot(v[0], v[1], v[2]);
      return v.map((x) => x / n);
    });
    for (const u of axes) {
      for (const phi of [Math.PI, Math.PI - 1e-9, Math.PI - 1e-4, 2.5, Math.PI / 2]) {
        const q = checkQuat(axisAngle(u, phi), rand);
        // the same rotation as (u sin φ/2, cos φ/2) up to the sign: |⟨q, q_ref⟩| = 1
        const ref = quatOfAxisAngle(u, phi);
        expect(Math.abs(q[0] * ref[0] + q[1] * ref[1] + q[2] * ref[2] + q[3] * ref[3])).toBeCloseTo(
          1,
          14,
        );
      }
    }
  });

  it('reads the matrix at an offset', () => {
    const u = [0, 0.6, 0.8],
      phi = 1.2;
    const q = quatFromMat4([0, 0, 0, 0], toMat4(axisAngle(u, phi), 32, 48), 32);
    expect(vmaxdiff(q, quatOfAxisAngle(u, phi))).toBeLessThan(1e-15);
  });
});

describe('rotationVectorBetween: rotation vector (axis · angle) of q_a ⊗ q_b⁻¹, world frame', () => {
  function randomQuat(rand: () => number): number[] {
    return quatOfAxisAngle(randomUnit(rand), rand() * 2 * Math.PI);
  }
  const between = (a: number[], b: number[]) =>
    Array.from(rotationVectorBetween(new Float64Array(3), 0, a, b));

  it('the angle is the known rotation angle about the known axis, for angles in (0, π] (seed 401)', () => {
    const rand = mulberry32(401);
    for (let t = 0; t < 300; t++) {
      const b = randomQuat(rand);
      const u = randomUnit(rand),
        phi = (t === 0 ? 1 : rand()) * Math.PI;
      const a = qmul(quatOfAxisAngle(u, phi), b); // orientation a = Rot(u, φ) · orientation b
      const w = between(a, b);
      expect(Math.hypot(w[0], w[1], w[2])).toBeCloseTo(phi, 12);
      if (phi < Math.PI - 1e-6)
        expect(
          vmaxdiff(
            w,
            u.map((x) => x * phi),
          ),
        ).toBeLessThan(1e-12);
    }
  });

  it('takes the shorter way round: a turn by φ ∈ (π, 2π) is reported as −u · (2π − φ) (seed 402)', () => {
    const rand = mulberry32(402);
    for (let t = 0; t < 200; t++) {
      const b = randomQuat(rand);
      const u = randomUnit(rand),
        phi = Math.PI + (0.001 + 0.998 * rand()) * Math.PI;
      const w = between(qmul(quatOfAxisAngle(u, phi), b), b);
      expect(Math.hypot(w[0], w[1], w[2])).toBeLessThanOrEqual(Math.PI);
      expect(
        vmaxdiff(
          w,
          u.map((x) => -x * (2 * Math.PI - phi)),
        ),
      ).toBeLessThan(1e-12);
    }
  });

  it('q and −q are the same rotation: every sign combination gives the same vector (seed 403)', () => {
    const rand = mulberry32(403);
    for (let t = 0; t < 200; t++) {
      const a = randomQuat(rand),
        b = randomQuat(rand);
      const neg = (q: number[]) => q.map((x) => -x);
      const ref = between(a, b);
      expect(Math.hypot(ref[0], ref[1], ref[2])).toBeLessThanOrEqual(Math.PI + 1e-15);
      for (const [x, y] of [
        [neg(a), b],
        [a, neg(b)],
        [neg(a), neg(b)],
      ])
        expect(vmaxdiff(between(x, y), ref)).toBeLessThan(1e-14);
    }
  });

  it('zero for equal orientations, accurate for tiny angles, and written at the offset', () => {
    const b = quatOfAxisAngle([0.6, 0, 0.8], 2);
    expect(between(b, b).map(Math.abs)).toEqual([0, 0, 0]);
    const u = [0, 1, 0];
    const w = between(qmul(quatOfAxisAngle(u, 1e-9), b), b);
    // absolute error at the rounding level of the inputs (ε ≈ 2e-16), not the O(φ) of a cos-based angle
    expect(vmaxdiff(w, [0, 1e-9, 0])).toBeLessThan(1e-15);
    const out = new Float64Array(6).fill(5);
    rotationVectorBetween(out, 3, qmul(quatOfAxisAngle([0, 0, 1], 0.5), b), b);
    expect(Array.from(out.subarray(0, 3))).toEqual([5, 5, 5]);
    expect(vmaxdiff(out.subarray(3), [0, 0, 0.5])).toBeLessThan(1e-15);
  });
});

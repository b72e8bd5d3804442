/**
 * Small dense helpers on Float64Array, in the gl-matrix style: free functions take an `out`
 * argument, write into it and return it. Nothing here allocates.
 *
 * Conventions
 * - 4×4 transforms are stored column-major (as three.js `Matrix4.elements` and gl-matrix), so
 *   that a scene can `matrix.fromArray(frames, 16 * j)`. Entry (row r, column c) is `m[o + 4c + r]`.
 * - Other matrices (the Jacobian, SVD factors) are row-major: entry (r, c) of an m×n matrix is
 *   `a[r * n + c]`.
 */

/** Machine epsilon for doubles, 2⁻⁵². */
export const EPS = Number.EPSILON;

/**
 * The one tolerance test used across the project: |a − b| ≤ max(atol, rtol · max(|a|, |b|)).
 * Relative for large values, absolute near zero. NaN is never close to anything.
 */
export function approxEqual(a: number, b: number, rtol = 1e-12, atol = 0): boolean {
  if (a === b) return true; // also equal infinities
  const diff = Math.abs(a - b);
  if (!Number.isFinite(diff)) return false; // an infinity is close only to itself; NaN to nothing
  return diff <= Math.max(atol, rtol * Math.max(Math.abs(a), Math.abs(b)));
}

/** Relative difference |a − b| / max(|a|, |b|), 0 when both are 0. */
export function relativeError(a: number, b: number): number {
  if (a === b) return 0;
  return Math.abs(a - b) / Math.max(Math.abs(a), Math.abs(b));
}

/** Dot product of `len` entries of a (from offset ao) and b (from offset bo), both with stride 1. */
export function dot(
  a: ArrayLike<number>,
  ao: number,
  b: ArrayLike<number>,
  bo: number,
  len: number,
): number {
  let s = 0;
  for (let i = 0; i < len; i++) s += a[ao + i] * b[bo + i];
  return s;
}

// ---------------------------------------------------------------------------------------------
// Euclidean norms without overflow or underflow
// ---------------------------------------------------------------------------------------------
//
// ‖x‖ = √(Σ x_i²) formed naively overflows once an entry passes √(2¹⁰²⁴) ≈ 1.3e154 (‖G − E‖ of a
// goal 10¹⁵⁵ away came out ∞) and loses every digit once the entries fall below 2⁻⁵³⁷ ≈ 1e-162.
// Blue's algorithm (ACM TOMS 4, 1978), as LAPACK's dnrm2 (3.10) has it, sums the squares of the
// entries in three accumulators by their size, each scaled by a power of two (exact) so that no
// square over- or underflows, and combines them at the end: one pass, no division.
// The thresholds come from the binary64 format (Fortran's conventions, as LAPACK's
// la_constants: minexponent = −1021, maxexponent = 1024, digits = 53).

/** Entries below this are summed scaled up: 2^⌈(minexponent − 1)/2⌉ = 2⁻⁵¹¹. */
export const NORM_SMALL = 2 ** -511;
/** Entries above this are summed scaled down: 2^⌊(maxexponent − digits + 1)/2⌋ = 2⁴⁸⁶. */
export const NORM_BIG = 2 ** 486;
/** The scale of the small entries: 2^−⌊(minexponent − digits)/2⌋ = 2⁵³⁷. */
export const NORM_SCALE_SMALL = 2 ** 537;
/** The scale of the big entries: 2^−⌈(maxexponent + digits − 1)/2⌉ = 2⁻⁵³⁸. */
export const NORM_SCALE_BIG = 2 ** -538;
/** (a module constant: read as a constant by the optimizer, no property load) */
const MAX_DOUBLE = Number.MAX_VALUE;

/**
 * The smallest normal double, 2⁻¹⁰²², the one definition (the SVD's thresholds, the pages'
 * refusal of subnormal input). In norm2Into: a plain sum of squares at or above it (and finite)
 * is as good as a scaled one: a square that underflowed to a subnormal or to 0 is off by at most
 * 2⁻¹⁰⁷⁵ = 2⁻⁵³·2⁻¹⁰²², half an ulp of the sum.
 */
export const MIN_NORMAL = 2 ** -1022;

/** Whether x is subnormal: non-zero and of magnitude below MIN_NORMAL. */
export function isSubnormal(x: number): boolean {
  return x !== 0 && Math.abs(x) < MIN_NORMAL;
}

/**
 * ‖x‖₂ of `len` entries of `a` from offset o with stride `stride`, into out[at], exact to a few
 * ulps for every finite input; ∞ if an entry is ±∞, NaN if one is NaN. The plain √(Σ x_i²)
 * when its sum of squares can have neither over- nor underflowed (the usual case), else Blue's
 * scaled sums (see above).
 *
 * It writes its result instead of returning it, and it takes no double argument: IKSolver.step()
 * calls it about ten times a step, and a double passed to or returned from a call that is not
 * inlined is boxed, one allocation each. (It is also longer than TurboFan's per-function
 * inlining limit, 460 bytecodes, so it is called rather than inlined, and the small helpers of
 * step() that do pass doubles keep the inlining budget: tests/solver/alloc.test.ts holds it.)
 */
export function norm2Into(
  out: Float64Array,
  at: number,
  a: ArrayLike<number>,
  o: number,
  len: number,
  stride = 1,
): void {
  let s = 0;
  for (let i = 0, p = o; i < len; i++, p += stride) {
    const x = a[p];
    s += x * x;
  }
  if (s >= MIN_NORMAL && s <= MAX_DOUBLE) {
    out[at] = Math.sqrt(s);
    return;
  }
  // zero, tiny, huge, ∞ or NaN: Blue's three sums
  let small = 0,
    mid = 0,
    big = 0;
  let noBig = true;
  for (let i = 0, p = o; i < len; i++, p += stride) {
    const x = a[p];
    const ax = x < 0 ? -x : x;
    if (ax > NORM_BIG) {
      const y = ax * NORM_SCALE_BIG;
      big += y * y;
      noBig = false;
    } else if (ax < NORM_SMALL) {
      // (the small sum is not needed once there is a big one)
      if (noBig) {
        const y = ax * NORM_SCALE_SMALL;
        small += y * y;
      }
    } else mid += ax * ax; // (NaN lands here and makes the result NaN)
  }
  let scale = 1,
    sumsq = mid;
  if (big > 0) {
    // big and mid: mid in the big scale (the small ones are below its rounding)
    if (mid > 0 || mid > MAX_DOUBLE || mid !== mid) big += mid * NORM_SCALE_BIG * NORM_SCALE_BIG;
    scale = 1 / NORM_SCALE_BIG;
    sumsq = big;
  } else if (small > 0) {
    if (mid > 0 || mid > MAX_DOUBLE || mid !== mid) {
      // mid and small: √(mid) and √(small) unscaled, then ymax·√(1 + (ymin/ymax)²)
      const m = Math.sqrt(mid),
        q = Math.sqrt(small) / NORM_SCALE_SMALL;
      const ymin = q > m ? m : q,
        ymax = q > m ? q : m;
      const r = ymin / ymax;
      sumsq = ymax * ymax * (1 + r * r);
    } else {
      scale = 1 / NORM_SCALE_SMALL;
      sumsq = small;
    }
  }
  out[at] = scale * Math.sqrt(sumsq);
}

/** (norm2's and hypot3's result slot: they return through norm2Into) */
const NORM_OUT = /*@__PURE__*/ new Float64Array(4);

/** Euclidean norm of `len` entries from offset o (stride `stride`), without overflow or underflow (norm2Into). */
export function norm2(a: ArrayLike<number>, o: number, len: number, stride = 1): number {
  norm2Into(NORM_OUT, 0, a, o, len, stride);
  return NORM_OUT[0];
}

/** √(x² + y² + z²) without overflow or underflow (norm2Into); for set-up code, not per step. */
export function hypot3(x: number, y: number, z: number): number {
  NORM_OUT[1] = x;
  NORM_OUT[2] = y;
  NORM_OUT[3] = z;
  norm2Into(NORM_OUT, 0, NORM_OUT, 1, 3);
  return NORM_OUT[0];
}

/** Index of the first non-finite entry of the first `len` entries, or −1. */
export function firstNonFinite(a: ArrayLike<number>, len = a.length): number {
  for (let i = 0; i < len; i++) if (!Number.isFinite(a[i])) return i;
  return -1;
}

// ---------------------------------------------------------------------------------------------
// 4×4 rigid transforms, column-major
// ---------------------------------------------------------------------------------------------

export function mat4Identity(out: Float64Array, o = 0): Float64Array {
  for (let i = 0; i < 16; i++) out[o + i] = 0;
  out[o] = out[o + 5] = out[o + 10] = out[o + 15] = 1;
  return out;
}

export function mat4Copy(out: Float64Array, oo: number, a: Float64Array, ao: number): Float64Array {
  for (let i = 0; i < 16; i++) out[oo + i] = a[ao + i];
  return out;
}

/**
 * out = a · b for affine 4×4 matrices (bottom row 0 0 0 1), column-major, with offsets.
 * `out` may alias neither a nor b at the same offset.
 */
export function mat4MultiplyAffine(
  out: Float64Array,
  oo: number,
  a: Float64Array,
  ao: number,
  b: Float64Array,
  bo: number,
): Float64Array {
  const a00 = a[ao],
    a10 = a[ao + 1],
    a20 = a[ao + 2];
  const a01 = a[ao + 4],
    a11 = a[ao + 5],
    a21 = a[ao + 6];
  const a02 = a[ao + 8],
    a12 = a[ao + 9],
    a22 = a[ao + 10];
  const a03 = a[ao + 12],
    a13 = a[ao + 13],
    a23 = a[ao + 14];
  for (let c = 0; c < 4; c++) {
    const b0 = b[bo + 4 * c],
      b1 = b[bo + 4 * c + 1],
      b2 = b[bo + 4 * c + 2];
    const w = c === 3 ? 1 : 0;
    out[oo + 4 * c] = a00 * b0 + a01 * b1 + a02 * b2 + a03 * w;
    out[oo + 4 * c + 1] = a10 * b0 + a11 * b1 + a12 * b2 + a13 * w;
    out[oo + 4 * c + 2] = a20 * b0 + a21 * b1 + a22 * b2 + a23 * w;
    out[oo + 4 * c + 3] = w;
  }
  return out;
}

/**
 * The URDF pose Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll), written into `out` at offset o.
 */
export function mat4FromPose(
  out: Float64Array,
  o: number,
  x: number,
  y: number,
  z: number,
  roll: number,
  pitch: number,
  yaw: number,
): Float64Array {
  const cr = Math.cos(roll),
    sr = Math.sin(roll);
  const cp = Math.cos(pitch),
    sp = Math.sin(pitch);
  const cy = Math.cos(yaw),
    sy = Math.sin(yaw);
  // R = Rz(yaw)·Ry(pitch)·Rx(roll)
  out[o] = cy * cp;
  out[o + 4] = cy * sp * sr - sy * cr;
  out[o + 8] = cy * sp * cr + sy * sr;
  out[o + 1] = sy * cp;
  out[o + 5] = sy * sp * sr + cy * cr;
  out[o + 9] = sy * sp * cr - cy * sr;
  out[o + 2] = -sp;
  out[o + 6] = cp * sr;
  out[o + 10] = cp * cr;
  out[o + 3] = 0;
  out[o + 7] = 0;
  out[o + 11] = 0;
  out[o + 12] = x;
  out[o + 13] = y;
  out[o + 14] = z;
  out[o + 15] = 1;
  return out;
}

/**
 * Roll, pitch, yaw of the rotation part of a column-major 4×4, inverse of mat4FromPose:
 * R = Rz(yaw)·Ry(pitch)·Rx(roll). yaw is read from the first column; roll and pitch are then
 * read after undoing yaw, which stays accurate up to and at gimbal lock (|pitch| = π/2, where
 * only roll ∓ yaw is defined and yaw comes out 0).
 */
export function rpyFromMat4(out: number[] | Float64Array, m: Float64Array, o = 0): typeof out {
  const r00 = m[o],
    r10 = m[o + 1],
    r20 = m[o + 2];
  const r01 = m[o + 4],
    r11 = m[o + 5];
  const r02 = m[o + 8],
    r12 = m[o + 9];
  const cp = Math.hypot(r00, r10);
  // At exact lock the first column is (0, 0, ∓1) and atan2(0, 0) = 0 picks yaw = 0.
  const yaw = cp > 0 ? Math.atan2(r10, r00) : 0;
  const cy = Math.cos(yaw),
    sy = Math.sin(yaw);
  // Rz(−yaw)·R = Ry(pitch)·Rx(roll): its (0,0) entry is cos p, (2,0) is −sin p,
  // and its (1,1), (1,2) entries are cos r, −sin r.
  out[0] = Math.atan2(sy * r02 - cy * r12, cy * r11 - sy * r01);
  out[1] = Math.atan2(-r20, cy * r00 + sy * r10);
  out[2] = yaw;
  return out;
}

/**
 * Unit quaternion [x, y, z, w] of the rotation part of a column-major 4×4 (Shepperd's method:
 * divide by the largest of the four candidates, so it is accurate for every rotation).
 * The sign is chosen with w ≥ 0.
 */
export function quatFromMat4(out: number[] | Float64Array, m: Float64Array, o = 0): typeof out {
  const m00 = m[o],
    m10 = m[o + 1],
    m20 = m[o + 2];
  const m01 = m[o + 4],
    m11 = m[o + 5],
    m21 = m[o + 6];
  const m02 = m[o + 8],
    m12 = m[o + 9],
    m22 = m[o + 10];
  const tr = m00 + m11 + m22;
  let x: number, y: number, z: number, w: number;
  if (tr > 0) {
    const s = 0.5 / Math.sqrt(tr + 1);
    w = 0.25 / s;
    x = (m21 - m12) * s;
    y = (m02 - m20) * s;
    z = (m10 - m01) * s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    w = (m21 - m12) / s;
    x = 0.25 * s;
    y = (m01 + m10) / s;
    z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    w = (m02 - m20) / s;
    x = (m01 + m10) / s;
    y = 0.25 * s;
    z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    w = (m10 - m01) / s;
    x = (m02 + m20) / s;
    y = (m12 + m21) / s;
    z = 0.25 * s;
  }
  const inv = (w < 0 ? -1 : 1) / Math.sqrt(x * x + y * y + z * z + w * w);
  out[0] = x * inv;
  out[1] = y * inv;
  out[2] = z * inv;
  out[3] = w * inv;
  return out;
}

/**
 * Rotation vector (axis · angle, angle in [0, π]) of the rotation q_a ⊗ q_b⁻¹, i.e. the rotation
 * that takes orientation b to orientation a, in world coordinates. Inputs are unit quaternions
 * [x, y, z, w]; q and −q are the same rotation, and the shorter way round is taken.
 */
export function rotationVectorBetween(
  out: Float64Array,
  oo: number,
  a: ArrayLike<number>,
  b: ArrayLike<number>,
): Float64Array {
  const ax = a[0],
    ay = a[1],
    az = a[2],
    aw = a[3];
  // q_b⁻¹ = conj(q_b) for unit quaternions
  const bx = -b[0],
    by = -b[1],
    bz = -b[2],
    bw = b[3];
  let x = aw * bx + ax * bw + ay * bz - az * by;
  let y = aw * by - ax * bz + ay * bw + az * bx;
  let z = aw * bz + ax * by - ay * bx + az * bw;
  let w = aw * bw - ax * bx - ay * by - az * bz;
  if (w < 0) {
    x = -x;
    y = -y;
    z = -z;
    w = -w;
  }
  const s = Math.sqrt(x * x + y * y + z * z);
  // angle = 2·atan2(|xyz|, w); the vector is xyz/|xyz| · angle, and → 2·xyz as s → 0.
  const k = s < 1e-300 ? 2 : (2 * Math.atan2(s, w)) / s;
  out[oo] = x * k;
  out[oo + 1] = y * k;
  out[oo + 2] = z * k;
  return out;
}

/**
 * out.fill(value) as a plain loop: the TypedArray builtins can allocate when called from
 * optimized code, and the per-iteration paths must not.
 */
export function fillWith(
  out: Float64Array | Uint8Array,
  value: number,
  len = out.length,
): typeof out {
  for (let i = 0; i < len; i++) out[i] = value;
  return out;
}

/**
 * Float64Array views of the given lengths, all in one ArrayBuffer, each starting on its own
 * 64-byte line with a line between neighbours. Workspaces use it for their scratch buffers:
 * small buffers allocated one by one land at addresses that can alias in the processor's store
 * buffer (a multiple of 4 KiB apart), which made run-to-run timings bimodal (measured: 11 µs
 * or 17 µs per arm7 solve, depending on the run).
 */
export function arenaViews(lengths: readonly number[]): Float64Array<ArrayBuffer>[] {
  const pad = (x: number) => Math.ceil(x / 8) * 8 + 8;
  let total = 0;
  for (const len of lengths) total += pad(len);
  const arena = new Float64Array(total);
  const out: Float64Array<ArrayBuffer>[] = [];
  let at = 0;
  for (const len of lengths) {
    out.push(arena.subarray(at, at + len));
    at += pad(len);
  }
  return out;
}

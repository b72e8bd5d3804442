/**
 * The SVD's named constants: the stopping rule, the sweep cap, the rank cut-off, and the
 * thresholds that keep every intermediate quantity inside the double range, each derived from
 * the floating-point format (IEEE 754 binary64: ε = 2⁻⁵², smallest normal 2⁻¹⁰²², smallest
 * subnormal 2⁻¹⁰⁷⁴, largest finite (2 − ε)·2¹⁰²³).
 */
import { EPS, MIN_NORMAL } from '../linalg.ts';

/** Sweep cap; LAPACK dgesvj uses 30. Jacobi converges quadratically, so 5–10 is typical. */
export const MAX_SWEEPS = 40;

/** Rotate a pair while its cosine exceeds √ℓ · ε (ℓ = row length), as LAPACK dgesvj's CTOL·ε. */
export function rotationTolerance(rowLength: number): number {
  return Math.sqrt(rowLength) * EPS;
}

/** Recompute a cached squared norm exactly when an update shrinks it below this fraction. */
export const NORM_RECOMPUTE_RATIO = 0.01;

/** Default relative rank cut-off for `rank`: σ_i counts when σ_i > rcond · σ_max. */
export const DEFAULT_RANK_RCOND = 1e-12;

/** The smallest positive normal double, 2⁻¹⁰²² (linalg.ts). */
export { MIN_NORMAL };
/** The exponent of the smallest subnormal double: 2⁻¹⁰⁷⁴ = Number.MIN_VALUE. */
export const MIN_SUBNORMAL_EXPONENT = -1074;

/**
 * The fast kernels (k = 3, k = 6) form squared norms α, β, their product αβ and γ² directly. They
 * run on rows whose largest entry is at most 2¹⁰⁰ (prescaled when needed), and only while every
 * nonzero squared row norm is at least this. Then αβ ≥ 2⁻⁸⁰⁰, and for any cosine above the
 * tolerance (≥ ε) γ² = cos²·αβ ≥ 2⁻⁹⁰⁴: all normal doubles with full precision. A row that falls
 * below it (a singular value far below the largest) hands the sweeps over to the reference kernel,
 * which scales each row on its own.
 */
export const KERNEL_MIN_NORM2 = 2 ** -400;
/**
 * KERNEL_MIN_NORM2 as a bound on a row's largest entry, as an exponent: a row whose largest entry
 * is at least 2⁻²⁰⁰ (after the common prescale) has ‖w_i‖² ≥ 2⁻⁴⁰⁰.
 */
export const KERNEL_MIN_ROW_MAX_EXPONENT = -200;

/**
 * Below this a product of two doubles may be subnormal and lose precision (2⁻¹⁰²²/ε = 2⁻⁹⁷⁰).
 * Within a sweep a fast kernel's row can drop below KERNEL_MIN_NORM2 before the sweep ends; its
 * cosine and rotation are then formed without the product (and the sweep's end hands over).
 */
export const SAFE_PRODUCT_MIN = MIN_NORMAL / EPS;

/**
 * For |ζ| above 1/√ε = 2²⁶, √(1 + ζ²) rounds to |ζ|, and t = sign(ζ)/(|ζ| + √(1+ζ²)) is formed
 * as sign(ζ)/(2|ζ|) (relative error below ε/4), without squaring ζ (LAPACK dgesvj's BIGTHETA).
 */
export const BIG_ZETA = 1 / Math.sqrt(EPS);

/**
 * The reference kernel keeps each row as 2^e_i · ŵ_i and rescales ŵ_i (exactly, by a power of two)
 * whenever its squared norm leaves [ROW_NORM2_MIN, ROW_NORM2_MAX]. With both bounds 2^±128, every
 * product of two cached norms, γ̂² and ζ² stays far inside the double range.
 */
export const ROW_NORM2_MIN = 2 ** -128;
export const ROW_NORM2_MAX = 2 ** 128;

/**
 * A row whose norm falls below 2⁻¹⁶⁰ (≈ 7e-49) of the largest norm it has had is numerically zero,
 * and is set to zero. A row can only shrink that much by cancellation with the others, and what a
 * cancellation leaves is exact only down to the spread of the row's own entries: rows each spanning
 * up to 48 decades keep every digit (the shared graded sets span at most 40), and below that the
 * remainder is rounding error. Without this rule an exactly rank-deficient matrix whose rows lie in a
 * subspace of lower dimension (a planar chain's 6×3 Jacobian at θ = 0) loses a factor ε per sweep
 * but never reaches zero, and sweeps until the underflow threshold, some 20 sweeps.
 * Stored squared: ‖w_i‖² < COLLAPSE_NORM2_RATIO · h_i, where h_i is the row's squared norm when the
 * kernel started (the fast kernels) or the largest it has had (the reference, which raises h_i
 * as the row grows). A row shrinks only when it is the smaller of a rotated pair, so the two marks
 * differ only for a row that first grew and then collapsed; the lower mark only delays its zeroing.
 */
export const COLLAPSE_NORM2_RATIO = 2 ** -320;
/** log₂ of COLLAPSE_NORM2_RATIO. */
export const COLLAPSE_NORM2_LOG2 = -320;

/**
 * 2^e for any integer e, exactly (0 below 2⁻¹⁰⁷⁴, Infinity above 2¹⁰²³; V8's `2 ** e` is exact
 * for every integer e, measured over −1100..1100). Hot paths write `2 ** e` inline instead: a
 * double returned from a call that is not inlined is boxed.
 */
export function pow2(e: number): number {
  return 2 ** e;
}

/** x · 2^e without intermediate overflow or underflow (two exact steps), like C's ldexp. */
export function ldexp(x: number, e: number): number {
  const h = e >> 1;
  return x * 2 ** h * 2 ** (e - h);
}

/**
 * The exponent of |a[i]|: the integer e with 2^e ≤ |a[i]| < 2^(e+1), for finite a[i] ≠ 0. It reads
 * the value from the array and returns an int32, so that no double crosses the call (a double
 * argument or result of a call that is not inlined is boxed, and this runs on every IK step).
 */
export function exponentAt(a: Float64Array, i: number): number {
  const x = Math.abs(a[i]);
  let e = Math.floor(Math.log2(x));
  // Math.log2 may round across a power of two; correct by one either way (x·2^(−e) in two exact factors)
  const h = -e >> 1;
  const r = x * 2 ** h * 2 ** (-e - h);
  if (r < 1) e--;
  else if (r >= 2) e++;
  return e | 0;
}

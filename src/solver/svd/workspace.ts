/**
 * SVDWorkspace: every buffer of the SVD, sized for one shape and reused. A buffer that only one
 * path needs (the preconditioner's reflectors, the k = 6 kernel's ring) is allocated the first
 * time that path runs for the shape, so a one-shot call allocates only what its path uses.
 */
import { arenaViews } from '../linalg.ts';
import { MAX_SWEEPS } from './constants.ts';

/**
 * The buffers of a workspace that has not been reserved: shared, since nothing can be written to
 * an empty array. (Each `new Float64Array(0)` creates an ArrayBuffer: twenty of them made
 * `new SVDWorkspace()` cost 5 µs, more than a 3×7 SVD, and IKSolver builds two.)
 */
const EMPTY_F64 = /*@__PURE__*/ new Float64Array(0);
const EMPTY_I32 = /*@__PURE__*/ new Int32Array(0);

/** The sweep kernels: the reference (any k), and the specialisations registered by k. */
export type KernelName = 'reference' | 'k3' | 'k6';

export interface SVDOptions {
  /** Start from the previous short-side factor kept in the workspace (same m, n). */
  warmStart?: boolean;
  /** The preconditioning policy (see precondition.ts); 'auto' by default. */
  precondition?: 'auto' | 'always' | 'never';
  /** 'reference' forces the plain sweep of reference.ts; 'auto' (default) uses a kernel registered for k. */
  kernel?: 'auto' | 'reference';
  /** Relative cut-off for the reported `rank`. */
  rcond?: number;
}

export interface SVDResult {
  /** m×k row-major, orthonormal columns u_i. */
  U: Float64Array;
  /** k singular values, descending. */
  S: Float64Array;
  /** n×k row-major, orthonormal columns v_i. */
  V: Float64Array;
  m: number;
  n: number;
  k: number;
  /** Sweeps run (the last one rotates nothing when converged). */
  sweeps: number;
  /** Largest column cosine |w_pᵀw_q|/(‖w_p‖‖w_q‖) seen in each sweep, length `sweeps`. */
  offness: Float64Array;
  /** Whether the stopping rule was met within MAX_SWEEPS. */
  converged: boolean;
  /** Rotations applied in total. */
  rotations: number;
  /** Whether the pivoted LQ preconditioning step ran. */
  preconditioned: boolean;
  /** The kernel that ran the sweeps. */
  kernel: KernelName;
  /** Whether that kernel handed the sweeps over to the reference kernel (a row left its safe range). */
  handedOver: boolean;
  /** Numerical rank: number of σ_i > rcond · σ_max (and > 0). */
  rank: number;
}

/**
 * Preallocated buffers for svdInto. Buffers grow when a larger matrix arrives and are reused
 * otherwise, so repeated calls of one shape allocate nothing. After a call, U, S, V and the
 * diagnostics hold the result (U, S, V are exactly sized views for the last shape).
 */
export class SVDWorkspace implements SVDResult {
  U = EMPTY_F64;
  S = EMPTY_F64;
  V = EMPTY_F64;
  m = 0;
  n = 0;
  k = 0;
  sweeps = 0;
  converged = false;
  rotations = 0;
  preconditioned = false;
  kernel: KernelName = 'reference';
  handedOver = false;
  rank = 0;
  /** Per-sweep offness (MAX_SWEEPS entries once reserved); the first `sweeps` are valid (see `offness`). */
  offnessBuffer = EMPTY_F64;

  // Working storage (all paths)
  /** k×L working rows (or k×k after preconditioning). */
  w = EMPTY_F64;
  /** k×k accumulated rotations Qᵀ (row-major: row i is the i-th column of Q). */
  q = EMPTY_F64;
  /** The previous short-side factor, for warm starts (k×k row-major; swapped with q). */
  qPrev = EMPTY_F64;
  /** Cached squared row norms; after the sweeps, the row norms. */
  d = EMPTY_F64;
  /** The largest |entry| of each working row, found while copying the input. */
  rowMax = EMPTY_F64;
  /** For a square input, the largest |entry| of each column of A (to choose the orientation). */
  colMax = EMPTY_F64;
  /** Whether the working rows are A's rows (true) or A's columns; square inputs choose. */
  rowsAreRows = true;
  /** The kernels' high-water marks: each row's squared norm when the kernel started (prescaled units). */
  high = EMPTY_F64;
  /** The reference kernel's high-water marks, as log₂ of the largest squared norm (input units). */
  highLog = EMPTY_F64;
  /** The reference kernel's row exponents: row i of w is 2^rowExp[i] · ŵ_i. */
  rowExp = EMPTY_I32;
  /** The exponent of the prescale: w = A · 2^(−scaleExp) (or Aᵀ). */
  scaleExp = 0;
  /** The rows by decreasing σ. */
  order = EMPTY_I32;
  /** Normalized rows before they are copied out (k×L), and scratch. */
  long = EMPTY_F64;

  // The preconditioner (allocated on first use for the shape)
  /** Householder vectors, k×L, and their β. */
  house = EMPTY_F64;
  houseBeta = EMPTY_F64;
  /** Row permutation of the preconditioning step. */
  piv = EMPTY_I32;
  /** Column order of the preconditioning step (by decreasing ∞-norm), and its sort keys. */
  colPerm = EMPTY_I32;
  colKey = EMPTY_F64;
  /** Long-side vectors of the preconditioned path (k×L). */
  house2 = EMPTY_F64;

  // The k = 6 kernel
  /** The rows' cached squared norms between sweeps. */
  round6 = EMPTY_F64;
  /** The row at each ring position, and the rows by decreasing norm. */
  ring6 = EMPTY_I32;
  rank6 = EMPTY_I32;

  private shapeM = -1;
  private shapeN = -1;
  private preconditionReady = false;
  private warmValid = false;

  /** A view of the first `sweeps` entries of offnessBuffer (creates the view on each read). */
  get offness(): Float64Array {
    return this.offnessBuffer.subarray(0, this.sweeps);
  }

  /** Size the buffers every path needs for an m×n input. Allocates only when the shape changes. */
  reserve(m: number, n: number): this {
    if (m === this.shapeM && n === this.shapeN) return this;
    const k = Math.min(m, n),
      L = Math.max(m, n);
    // the Float64 buffers in one arena (see arenaViews)
    [
      this.U,
      this.S,
      this.V,
      this.w,
      this.q,
      this.qPrev,
      this.d,
      this.rowMax,
      this.colMax,
      this.high,
      this.highLog,
      this.long,
      this.offnessBuffer,
    ] = arenaViews([
      m * k,
      k,
      n * k,
      k * L,
      k * k,
      k * k,
      k,
      k,
      m === n ? k : 0,
      k,
      k,
      k * L,
      MAX_SWEEPS,
    ]);
    const ints = new Int32Array(2 * k);
    this.rowExp = ints.subarray(0, k);
    this.order = ints.subarray(k, 2 * k);
    if (k === 6 && this.ring6.length !== 6) {
      this.round6 = new Float64Array(6);
      const ring = new Int32Array(12);
      this.ring6 = ring.subarray(0, 6);
      this.rank6 = ring.subarray(6, 12);
    }
    this.shapeM = m;
    this.shapeN = n;
    this.preconditionReady = false;
    this.warmValid = false;
    return this;
  }

  /** Size the preconditioner's buffers for the reserved shape (once per shape). */
  reservePrecondition(): this {
    if (this.preconditionReady) return this;
    const k = Math.min(this.shapeM, this.shapeN),
      L = Math.max(this.shapeM, this.shapeN);
    [this.house, this.houseBeta, this.colKey, this.house2] = arenaViews([k * L, k, L, k * L]);
    const ints = new Int32Array(k + L);
    this.piv = ints.subarray(0, k);
    this.colPerm = ints.subarray(k, k + L);
    this.preconditionReady = true;
    return this;
  }

  /**
   * Take `other`'s last short-side factor as this workspace's warm start (same shape), e.g. to
   * factor a matrix that differs from other's last one by a zeroed column. Allocation-free.
   */
  warmStartFrom(other: SVDWorkspace): this {
    this.reserve(other.m, other.n);
    if (!other.warmValid || other.qPrev.length !== this.qPrev.length) return this;
    const a = this.qPrev,
      b = other.qPrev;
    for (let i = 0; i < a.length; i++) a[i] = b[i];
    this.warmValid = true;
    return this;
  }

  /** @internal The orientation qPrev belongs to. */
  warmRowsAreRows = true;
  /** @internal Whether qPrev holds a short-side factor to warm-start from. */
  get hasWarm(): boolean {
    return this.warmValid;
  }
  /** @internal */
  set hasWarm(v: boolean) {
    this.warmValid = v;
  }
}

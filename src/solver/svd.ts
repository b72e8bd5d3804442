/**
 * One-sided Jacobi SVD (Hestenes 1958), written for small dense matrices such as a 6×n Jacobian.
 *
 * Algorithm
 *   Let k = min(m, n), L = max(m, n). The k "short-side" vectors of A are orthogonalized by plane
 *   rotations: the rows of A when m ≤ n, the columns of A (rows of Aᵀ) when m > n. Writing the
 *   working k×L matrix as W (W = A or W = Aᵀ), a sequence of rotations Q gives
 *       W = Q · B,   rows b_i of B mutually orthogonal,
 *   so σ_i = ‖b_i‖, the short-side singular vectors are the columns of Q, and the long-side ones
 *   are b_i / σ_i. For a pair (p, q) with Gram entries α = ‖w_p‖², β = ‖w_q‖², γ = w_pᵀ w_q, the
 *   rotation that zeroes γ is (Rutishauser's formulas, stable for every ζ):
 *       ζ = (β − α) / (2γ),  t = sign(ζ) / (|ζ| + √(1 + ζ²)),  c = 1/√(1 + t²),  s = c·t,
 *       w_p ← c·w_p − s·w_q,  w_q ← s·w_p + c·w_q,  α ← α − tγ,  β ← β + tγ.
 *   The squared norms α, β are computed once, then cached and updated with the last two formulas
 *   (as in LAPACK dgesvj); one is recomputed exactly whenever an update shrinks it by more than
 *   NORM_RECOMPUTE_RATIO (where the update would cancel). σ_i are computed exactly at the end.
 *   The kernels for k = 3 and k = 6 (jacobiSweeps3, jacobiSweeps6: the IK Jacobian's position
 *   rows, and a full 6×n Jacobian) compute the same t and c with a shorter chain of dependent
 *   operations, c = √((|D| + ρ)/(2ρ)) with D = β − α, ρ = √(D² + 4γ²), and apply the rotation as
 *   w_p ← c·(w_p − t·w_q), w_q ← c·(t·w_p + w_q).
 *
 * Preconditioning (Drmač & Veselić 2008, as in LAPACK dgejsv): when L ≥ PRECONDITION_RATIO · k,
 *   W is first reduced by Householder reflectors with pivoting, W = Π · Lo · Qh (Lo k×k lower
 *   triangular, Qh k×L with orthonormal rows; Π picks at each step the remaining vector of
 *   largest norm). Jacobi then runs on the k×k matrix Lo, whose rows are far shorter than W's,
 *   and the long-side vectors are mapped back with Qhᵀ. Not by default when k = 6
 *   (PRECONDITION_K6): there the sweeps of jacobiSweeps6 on the full rows cost less than the
 *   LQ step and the map back, at every row length measured.
 *
 * Stopping rule
 *   A sweep visits every pair p < q once: in cyclic row order for k ≤ 3, in round-robin rounds
 *   for k ≥ 4 (see jacobiSweeps, jacobiSweeps6). A pair is rotated only when
 *       |w_pᵀ w_q| / (‖w_p‖ ‖w_q‖) > ROTATION_TOLERANCE(ℓ) = √ℓ · ε        (ℓ = row length)
 *   and the iteration stops after the first sweep that rotates no pair, or after MAX_SWEEPS sweeps
 *   (then `converged` is false). The largest column cosine seen in each sweep is returned as
 *   `offness[sweep]`; it measures how far from orthogonal the vectors still were.
 *
 * Guarantees
 *   - Terminates on every input: a finite sweep cap, and a RangeError naming the first non-finite
 *     entry before any work is done.
 *   - σ sorted in descending order, all finite and ≥ 0. U and V have orthonormal columns, also
 *     when A is rank-deficient or zero: a vector with σ_i = 0 is completed to an orthonormal
 *     basis from the coordinate vectors.
 *   - High relative accuracy: on matrices that are well conditioned up to row and column scaling
 *     (A = D1·B·D2), every σ_i, tiny ones included, is computed to a few ε relative, not merely
 *     to ε·σ_max (Demmel & Veselić 1992). No singular value is truncated here; `rank` reports the
 *     numerical rank with the relative cut-off σ_i > rcond · σ_max (DEFAULT_RANK_RCOND).
 *   - The input is scaled by a power of two so that squared norms never overflow or underflow;
 *     this scaling is exact.
 *
 * Warm start (Maciejewski & Klein 1989, incremental SVD for IK): in the IK loop J changes little
 *   per step. Maciejewski–Klein keep the previous rotation and orthogonalize J·V_prev, which is
 *   already nearly orthogonal, so one sweep usually suffices. Here the short-side vectors are the
 *   ones rotated, so the kept factor is the previous short-side one: U for a wide J (the usual
 *   Jacobian, m ≤ n), V for a tall one. With `warmStart`, W is replaced by Q_prevᵀ W and Q starts
 *   at Q_prev.
 *
 * Storage: all matrices are row-major Float64Array. U is m×k, V is n×k, S has k entries.
 */
import { EPS, arenaViews } from './linalg.ts';

/** Sweep cap; LAPACK dgesvj uses 30. Jacobi converges quadratically, so 5–10 is typical. */
export const MAX_SWEEPS = 40;
/** Rotate a pair while its cosine exceeds √ℓ · ε (as LAPACK dgesvj's CTOL). */
export function rotationTolerance(rowLength: number): number {
  return Math.sqrt(rowLength) * EPS;
}
/** Recompute a cached squared norm exactly when an update shrinks it below this fraction. */
export const NORM_RECOMPUTE_RATIO = 0.01;
/** Precondition with a pivoted LQ step when max(m, n) ≥ this times min(m, n). */
export const PRECONDITION_RATIO = 2.5;
/**
 * Whether 'auto' preconditions when k = min(m, n) = 6 (and L ≥ PRECONDITION_RATIO·k): no. With
 * jacobiSweeps6, measured on this project's 2-core machine, µs per SVD with the LQ step and
 * without: snake Jacobians 6×15 5.8 / 3.6, 6×30 10.1 / 5.9, 6×100 25.4 / 15.0, 6×500 114.9 /
 * 67.5; uniform 6×100 25.4 / 17.2, 6×1000 212.6 / 151.3. (The LQ step saves at most half a
 * sweep.) 'always' still preconditions; every case of the graded set keeps 1e-13 relative
 * either way.
 */
export const PRECONDITION_K6 = false;
/** Default relative rank cut-off for `rank`: σ_i counts when σ_i > rcond · σ_max. */
export const DEFAULT_RANK_RCOND = 1e-12;

export interface SVDOptions {
  /** Start from the previous short-side factor kept in the workspace (same m, n). */
  warmStart?: boolean;
  /** 'auto' (default) preconditions when max(m,n) ≥ PRECONDITION_RATIO·min(m,n), except for min(m,n) = 6 (PRECONDITION_K6). */
  precondition?: 'auto' | 'always' | 'never';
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
  /** Numerical rank: number of σ_i > rcond · σ_max (and > 0). */
  rank: number;
}

/**
 * Preallocated buffers for svdInto. Buffers grow when a larger matrix arrives and are reused
 * otherwise, so repeated calls of one shape allocate nothing. After a call, U, S, V and the
 * diagnostics hold the result (U, S, V are exactly sized views for the last shape).
 */
export class SVDWorkspace implements SVDResult {
  U = new Float64Array(0);
  S = new Float64Array(0);
  V = new Float64Array(0);
  m = 0;
  n = 0;
  k = 0;
  sweeps = 0;
  converged = false;
  rotations = 0;
  preconditioned = false;
  rank = 0;
  /** Per-sweep offness; the first `sweeps` entries are valid (see `offness`). */
  readonly offnessBuffer = new Float64Array(MAX_SWEEPS);

  // Working storage
  /** k×L working rows (or k×k after preconditioning). */
  w = new Float64Array(0);
  /** k×k accumulated rotations (row-major). */
  q = new Float64Array(0);
  /** The previous short-side factor, for warm starts (k×k row-major; swapped with q). */
  qPrev = new Float64Array(0);
  /** Householder vectors, k×L. */
  house = new Float64Array(0);
  houseBeta = new Float64Array(0);
  /** Row permutation of the preconditioning step. */
  piv = new Int32Array(0);
  /** Column order of the preconditioning step (by decreasing ∞-norm), and its sort keys. */
  colPerm = new Int32Array(0);
  colKey = new Float64Array(0);
  /** Cached squared norms. */
  d = new Float64Array(0);
  order = new Int32Array(0);
  /** Normalized rows before they are copied out (k×L), and scratch. */
  long = new Float64Array(0);
  /** The k(k−1)/2 pairs (p, q) of one sweep, flattened, in round-robin order. */
  pairs = new Int32Array(0);
  /** Rotation parameters of one round: c, s, t, γ and whether to rotate, per pair. */
  rotC = new Float64Array(0);
  rotS = new Float64Array(0);
  rotT = new Float64Array(0);
  rotG = new Float64Array(0);
  rotF = new Uint8Array(0);
  cyclic = new Int32Array(0);
  /** Long-side vectors of the preconditioned path (k×L). */
  house2 = new Float64Array(0);
  /** jacobiSweeps6: the rows' cached squared norms between sweeps. */
  round6 = new Float64Array(0);
  /** jacobiSweeps6: the row at each ring position, and the rows by decreasing norm. */
  ring6 = new Int32Array(6);
  rank6 = new Int32Array(6);
  private shapeM = -1;
  private shapeN = -1;
  private warmValid = false;

  /** A view of the first `sweeps` entries of offnessBuffer (creates the view on each read). */
  get offness(): Float64Array {
    return this.offnessBuffer.subarray(0, this.sweeps);
  }

  /** Size every buffer for an m×n input. Allocates only when the shape changes. */
  reserve(m: number, n: number): this {
    if (m === this.shapeM && n === this.shapeN) return this;
    const k = Math.min(m, n), L = Math.max(m, n);
    // every Float64 buffer in one arena (see arenaViews)
    [this.U, this.S, this.V, this.w, this.q, this.qPrev, this.house, this.houseBeta, this.colKey, this.d, this.long, this.house2, this.round6] =
      arenaViews([m * k, k, n * k, k * L, k * k, k * k, k * L, k, L, k, k * L, k * L, k === 6 ? 6 : 0]);
    this.piv = new Int32Array(k);
    this.colPerm = new Int32Array(L);
    this.order = new Int32Array(k);
    this.pairs = roundRobinPairs(k);
    const half = Math.max(1, k >> 1);
    this.rotC = new Float64Array(half);
    this.rotS = new Float64Array(half);
    this.rotT = new Float64Array(half);
    this.rotG = new Float64Array(half);
    this.rotF = new Uint8Array(half);
    this.cyclic = cyclicPairs(k);
    this.shapeM = m;
    this.shapeN = n;
    this.warmValid = false;
    return this;
  }

  /**
   * Take `other`'s last short-side factor as this workspace's warm start (same shape), e.g. to
   * factor a matrix that differs from other's last one by a zeroed column. Allocation-free.
   */
  warmStartFrom(other: SVDWorkspace): this {
    this.reserve(other.m, other.n);
    if (!other.warmValid || other.qPrev.length !== this.qPrev.length) return this;
    const a = this.qPrev, b = other.qPrev;
    for (let i = 0; i < a.length; i++) a[i] = b[i];
    this.warmValid = true;
    return this;
  }

  /** @internal */
  get hasWarm(): boolean {
    return this.warmValid;
  }
  /** @internal */
  set hasWarm(v: boolean) {
    this.warmValid = v;
  }
}

/**
 * Every pair p < q once, in the round-robin (circle) tournament order: k − 1 rounds (k even)
 * of k/2 disjoint pairs. For odd k a dummy player sits out each round.
 */
export function roundRobinPairs(k: number): Int32Array<ArrayBuffer> {
  const out = new Int32Array(k * (k - 1));
  const players = k % 2 === 0 ? k : k + 1;
  const ring = Array.from({ length: players }, (_, i) => i);
  let o = 0;
  for (let round = 0; round < players - 1; round++) {
    for (let i = 0; i < players / 2; i++) {
      const a = ring[i], b = ring[players - 1 - i];
      if (a < k && b < k) {
        out[o++] = Math.min(a, b);
        out[o++] = Math.max(a, b);
      }
    }
    // rotate all but the first
    ring.splice(1, 0, ring.pop() as number);
  }
  return out;
}

export function cyclicPairs(k: number): Int32Array<ArrayBuffer> {
  const out = new Int32Array(k * (k - 1));
  let o = 0;
  for (let p = 0; p < k - 1; p++) for (let q = p + 1; q < k; q++) { out[o++] = p; out[o++] = q; }
  return out;
}

function checkShape(a: ArrayLike<number>, m: number, n: number): void {
  if (!Number.isInteger(m) || !Number.isInteger(n) || m < 1 || n < 1) {
    throw new RangeError(`svd: m and n must be positive integers (got m = ${m}, n = ${n})`);
  }
  if (a.length < m * n) {
    throw new RangeError(`svd: a has ${a.length} entries, an ${m}×${n} matrix needs ${m * n}`);
  }
}

function throwNonFinite(v: unknown, r: number, c: number, n: number): never {
  throw new RangeError(`svd: a[${r * n + c}] (row ${r}, column ${c}) is ${String(v)}; every entry must be a finite number`);
}

/**
 * Thin SVD A = U·diag(S)·Vᵀ of a row-major m×n matrix, into a reusable workspace.
 * Allocation-free once the workspace has seen this shape. Returns the workspace.
 */
export function svdInto(ws: SVDWorkspace, a: ArrayLike<number>, m: number, n: number, options?: SVDOptions): SVDWorkspace {
  checkShape(a, m, n);
  ws.reserve(m, n);
  const k = Math.min(m, n), L = Math.max(m, n);
  const wide = m <= n;
  const w = ws.w, qt = ws.q, d = ws.d;
  ws.m = m; ws.n = n; ws.k = k;

  // W: k×L, rows are the short-side vectors (A, or Aᵀ when A is tall); one pass also checks
  // that every entry is finite and finds max |a_ij|.
  let amax = 0;
  for (let r = 0; r < m; r++) {
    const ro = r * n;
    for (let c = 0; c < n; c++) {
      const v = a[ro + c];
      const av = Math.abs(v);
      if (!(av <= Number.MAX_VALUE)) throwNonFinite(v, r, c, n);
      if (av > amax) amax = av;
      if (wide) w[ro + c] = v;
      else w[c * m + r] = v;
    }
  }
  if (amax === 0) {
    zeroResult(ws, m, n, k);
    return ws;
  }
  // Scale by an exact power of two, 2^-e, when squared norms could leave the double range.
  // 2^e is split in two factors so that neither overflows for the extreme exponents (|e| ≤ 1075).
  let e1 = 0, e2 = 0;
  if (amax > 2 ** 100 || amax < 2 ** -100) {
    const e = Math.ceil(Math.log2(amax));
    e1 = Math.trunc(e / 2);
    e2 = e - e1;
    const s1 = 2 ** -e1, s2 = 2 ** -e2;
    for (let i = 0; i < m * n; i++) w[i] = w[i] * s1 * s2;
  }

  const pre = options?.precondition ?? 'auto';
  const precondition = k > 1 && (pre === 'always' || (pre === 'auto' && (k !== 6 || PRECONDITION_K6) && L >= PRECONDITION_RATIO * k));
  ws.preconditioned = precondition;
  // Rows to orthogonalize: W itself (length L), or, after W = Π·Lo·Qh, the rows of Loᵀ
  // (length k): Jacobi runs on Loᵀ because the pivoted LQ leaves Lo's columns nearly
  // orthogonal, which is what makes the following sweeps few (dgejsv runs on Rᵀ for this).
  let ell = L;
  if (precondition) {
    lqPivoted(ws, k, L);
    ell = k;
  }

  // qt = Qᵀ (row i is the i-th column of Q): I, or the previous short-side factor (warm start).
  const warm = !precondition && options?.warmStart === true && ws.hasWarm;
  if (warm) {
    const qp = ws.qPrev;
    for (let i = 0; i < k * k; i++) qt[i] = qp[i];
    // W ← Q_prevᵀ W   (k = 3: in place, column by column; otherwise with `long` as scratch)
    if (k === 3) {
      const a0 = qt[0], a1 = qt[1], a2 = qt[2], b0 = qt[3], b1 = qt[4], b2 = qt[5], c0 = qt[6], c1 = qt[7], c2 = qt[8];
      const o1 = ell, o2 = 2 * ell;
      for (let c = 0; c < ell; c++) {
        const x0 = w[c], x1 = w[o1 + c], x2 = w[o2 + c];
        w[c] = a0 * x0 + a1 * x1 + a2 * x2;
        w[o1 + c] = b0 * x0 + b1 * x1 + b2 * x2;
        w[o2 + c] = c0 * x0 + c1 * x1 + c2 * x2;
      }
    } else {
      const tmp = ws.long;
      for (let i = 0; i < k; i++) {
        for (let c = 0; c < ell; c++) {
          let s = 0;
          for (let r = 0; r < k; r++) s += qt[i * k + r] * w[r * ell + c];
          tmp[i * ell + c] = s;
        }
      }
      for (let i = 0; i < k * ell; i++) w[i] = tmp[i];
    }
  } else {
    for (let i = 0; i < k * k; i++) qt[i] = 0;
    for (let i = 0; i < k; i++) qt[i * k + i] = 1;
  }

  if (k === 3) jacobiSweeps3(ws, w, qt, d, ell);
  else if (k === 6) jacobiSweeps6(ws, w, qt, ell);
  else jacobiSweeps(ws, w, qt, d, k, ell);

  // Now rows = Q · B with orthogonal rows b_i:  σ_i = ‖b_i‖, computed exactly from the final rows.
  const order = ws.order;
  for (let i = 0; i < k; i++) {
    let s = 0;
    const o = i * ell;
    for (let c = 0; c < ell; c++) s += w[o + c] * w[o + c];
    d[i] = Math.sqrt(s);
    order[i] = i;
  }
  // Sort descending (insertion sort: k is small, and the order is usually nearly sorted).
  for (let i = 1; i < k; i++) {
    const oi = order[i], si = d[oi];
    let j = i - 1;
    while (j >= 0 && d[order[j]] < si) {
      order[j + 1] = order[j];
      j--;
    }
    order[j + 1] = oi;
  }

  const S = ws.S, U = ws.U, V = ws.V;
  if (e1 === 0 && e2 === 0) for (let i = 0; i < k; i++) S[i] = d[order[i]];
  else {
    const u1 = 2 ** e1, u2 = 2 ** e2;
    for (let i = 0; i < k; i++) S[i] = d[order[i]] * u1 * u2;
  }
  const shortOut = wide ? U : V;
  const longOut = wide ? V : U;
  const full = d[order[k - 1]] > 0;

  // Normalized rows n_i = b_i/σ_i (length ell), sorted. With every σ_i > 0 on the plain path
  // they go straight to their output; otherwise into ws.long (k×ell), completed to an
  // orthonormal set where σ_i = 0.
  const rows = ws.long;
  if (!(full && !precondition)) {
    for (let i = 0; i < k; i++) {
      const src = order[i], sigma = d[src];
      const o = i * ell, so = src * ell;
      const inv = sigma > 0 ? 1 / sigma : 0;
      for (let c = 0; c < ell; c++) rows[o + c] = w[so + c] * inv;
    }
    completeBasis(rows, k, ell, d, order);
  }

  if (!precondition) {
    // W = Q·B:  short side = columns of Q, long side = n_i.
    for (let i = 0; i < k; i++) {
      const so = order[i] * k;
      for (let r = 0; r < k; r++) shortOut[r * k + i] = qt[so + r];
    }
    if (full && k === 3) {
      const s0 = order[0] * L, s1 = order[1] * L, s2 = order[2] * L;
      const i0 = 1 / d[order[0]], i1 = 1 / d[order[1]], i2 = 1 / d[order[2]];
      for (let c = 0; c < L; c++) {
        longOut[3 * c] = w[s0 + c] * i0;
        longOut[3 * c + 1] = w[s1 + c] * i1;
        longOut[3 * c + 2] = w[s2 + c] * i2;
      }
    } else if (full && k === 6) {
      const s0 = order[0] * L, s1 = order[1] * L, s2 = order[2] * L, s3 = order[3] * L, s4 = order[4] * L, s5 = order[5] * L;
      const i0 = 1 / d[order[0]], i1 = 1 / d[order[1]], i2 = 1 / d[order[2]];
      const i3 = 1 / d[order[3]], i4 = 1 / d[order[4]], i5 = 1 / d[order[5]];
      for (let c = 0; c < L; c++) {
        const o = 6 * c;
        longOut[o] = w[s0 + c] * i0; longOut[o + 1] = w[s1 + c] * i1; longOut[o + 2] = w[s2 + c] * i2;
        longOut[o + 3] = w[s3 + c] * i3; longOut[o + 4] = w[s4 + c] * i4; longOut[o + 5] = w[s5 + c] * i5;
      }
    } else if (full) {
      for (let i = 0; i < k; i++) {
        const so = order[i] * L, inv = 1 / d[order[i]];
        for (let c = 0; c < L; c++) longOut[c * k + i] = w[so + c] * inv;
      }
    } else {
      for (let c = 0; c < L; c++) for (let i = 0; i < k; i++) longOut[c * k + i] = rows[i * L + c];
    }
    // Keep Qᵀ for a warm start: qt becomes qPrev, and the old qPrev the next call's qt.
    ws.q = ws.qPrev;
    ws.qPrev = qt;
    ws.hasWarm = true;
  } else {
    // Loᵀ = Q·B  ⇒  Lo = Bᵀ·Qᵀ = Σ_i σ_i n_i q_iᵀ, and W = Π·Lo·Qh:
    //   short side = Π n_i,   long side = Qhᵀ [q_i; 0].
    const piv = ws.piv;
    for (let r = 0; r < k; r++) for (let i = 0; i < k; i++) shortOut[piv[r] * k + i] = rows[i * k + r];
    const lv = ws.house2;
    for (let i = 0; i < k; i++) {
      const o = i * L, qo = order[i] * k;
      for (let c = 0; c < k; c++) lv[o + c] = qt[qo + c];
      for (let c = k; c < L; c++) lv[o + c] = 0;
    }
    applyQhTranspose(ws, lv, k, L);
    for (let c = 0; c < L; c++) for (let i = 0; i < k; i++) longOut[c * k + i] = lv[i * L + c];
    ws.hasWarm = false;
  }

  const rcond = options?.rcond ?? DEFAULT_RANK_RCOND;
  let rank = 0;
  const cut = rcond * S[0];
  for (let i = 0; i < k; i++) if (S[i] > cut && S[i] > 0) rank++;
  ws.rank = rank;
  return ws;
}

/**
 * The sweeps of the one-sided Jacobi method on the k rows (length ell) of w, accumulating the
 * rotations into qt = Qᵀ (so that both updates run along contiguous rows).
 *
 * For k ≤ 3 the pairs go in cyclic row order after de Rijk's sort. For k ≥ 4 they go in
 * round-robin rounds of ⌊k/2⌋ disjoint pairs (Brent & Luk's parallel ordering): all rotation
 * angles of a round are computed first, then applied. The angles of disjoint pairs do not
 * depend on one another, so the processor overlaps their chains of divisions and square roots,
 * which otherwise dominate the cost for short rows.
 */
function jacobiSweeps(ws: SVDWorkspace, w: Float64Array, qt: Float64Array, d: Float64Array, k: number, ell: number): void {
  // tol = rotationTolerance(ell) = √ℓ·ε, inlined (a call returning a double would allocate)
  const tol2 = ell * EPS * EPS;
  const parallel = k >= 4;
  const pairs = parallel ? ws.pairs : ws.cyclic;
  const perRound = parallel ? k >> 1 : 1;
  const rounds = (k * (k - 1)) / 2 / perRound;
  const rc = ws.rotC, rs = ws.rotS, rt = ws.rotT, rg = ws.rotG, rf = ws.rotF;
  const off = ws.offnessBuffer;
  let sweeps = 0, rotations = 0, converged = false;
  for (let i = 0; i < k; i++) {
    let s = 0;
    const o = i * ell;
    for (let c = 0; c < ell; c++) s += w[o + c] * w[o + c];
    d[i] = s;
  }
  for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    // de Rijk's pivoting: rows in order of decreasing norm (selection sort, swapping rows).
    for (let i = 0; i < k - 1; i++) {
      let b = i;
      for (let j = i + 1; j < k; j++) if (d[j] > d[b]) b = j;
      if (b !== i) {
        const t = d[i]; d[i] = d[b]; d[b] = t;
        const oi = i * ell, ob = b * ell;
        for (let c = 0; c < ell; c++) { const x = w[oi + c]; w[oi + c] = w[ob + c]; w[ob + c] = x; }
        const qi = i * k, qb = b * k;
        for (let c = 0; c < k; c++) { const x = qt[qi + c]; qt[qi + c] = qt[qb + c]; qt[qb + c] = x; }
      }
    }
    let maxCos2 = 0, rotated = 0;
    for (let round = 0; round < rounds; round++) {
      const first = round * perRound;
      // 1. The rotation of each pair of the round, from its Gram entries α, β, γ.
      for (let e = 0; e < perRound; e++) {
        const p = pairs[2 * (first + e)], q = pairs[2 * (first + e) + 1];
        rf[e] = 0;
        const alpha = d[p], beta = d[q];
        if (alpha === 0 || beta === 0) continue;
        const op = p * ell, oq = q * ell;
        let g0 = 0, g1 = 0, c = 0;
        for (; c + 1 < ell; c += 2) {
          g0 += w[op + c] * w[oq + c];
          g1 += w[op + c + 1] * w[oq + c + 1];
        }
        if (c < ell) g0 += w[op + c] * w[oq + c];
        const gamma = g0 + g1;
        // cos² = γ²/(αβ), compared without a square root; αβ is formed only where it cannot underflow.
        const ab = alpha * beta;
        const cos2 = ab > 1e-280 ? (gamma * gamma) / ab : (gamma / Math.sqrt(alpha)) * (gamma / Math.sqrt(beta));
        if (cos2 > maxCos2) maxCos2 = cos2;
        if (cos2 <= tol2) continue;
        // ζ = (β − α)/(2γ),  t = sign(ζ)/(|ζ| + √(1+ζ²)),  c = 1/√(1+t²),  s = c·t,
        // computed with one division fewer as t = 2γ / (D + sign(D)·√(D² + 4γ²)), D = β − α
        // (the same t: multiply Rutishauser's form through by 2|γ|). The squares cannot
        // overflow (entries are scaled to at most 2^100) and underflow only for rows below
        // ~1e-150 of the largest, where the original form is used.
        const D = beta - alpha;
        const r2 = D * D + 4 * gamma * gamma;
        let t: number;
        if (r2 > 1e-290) t = (2 * gamma) / (D >= 0 ? D + Math.sqrt(r2) : D - Math.sqrt(r2));
        else {
          const zeta = D / (2 * gamma), az = Math.abs(zeta);
          t = (zeta >= 0 ? 1 : -1) / (az > 1e150 ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
        }
        const cs = 1 / Math.sqrt(1 + t * t);
        rc[e] = cs; rs[e] = cs * t; rt[e] = t; rg[e] = gamma; rf[e] = 1;
      }
      // 2. Apply them: w_p ← c·w_p − s·w_q, w_q ← s·w_p + c·w_q (and the same on Qᵀ).
      for (let e = 0; e < perRound; e++) {
        if (rf[e] === 0) continue;
        const p = pairs[2 * (first + e)], q = pairs[2 * (first + e) + 1];
        const cs = rc[e], sn = rs[e], t = rt[e], gamma = rg[e];
        const op = p * ell, oq = q * ell;
        for (let c = 0; c < ell; c++) {
          const x = w[op + c], y = w[oq + c];
          w[op + c] = cs * x - sn * y;
          w[oq + c] = sn * x + cs * y;
        }
        const qp = p * k, qq = q * k;
        for (let c = 0; c < k; c++) {
          const x = qt[qp + c], y = qt[qq + c];
          qt[qp + c] = cs * x - sn * y;
          qt[qq + c] = sn * x + cs * y;
        }
        // α ← α − tγ, β ← β + tγ, recomputed where the update cancels.
        const alpha = d[p], beta = d[q];
        let na = alpha - t * gamma, nb = beta + t * gamma;
        if (!(na > alpha * NORM_RECOMPUTE_RATIO)) {
          na = 0;
          for (let c = 0; c < ell; c++) na += w[op + c] * w[op + c];
        }
        if (!(nb > beta * NORM_RECOMPUTE_RATIO)) {
          nb = 0;
          for (let c = 0; c < ell; c++) nb += w[oq + c] * w[oq + c];
        }
        d[p] = na;
        d[q] = nb;
        rotated++;
      }
    }
    off[sweep] = Math.sqrt(maxCos2);
    sweeps = sweep + 1;
    rotations += rotated;
    if (rotated === 0) {
      converged = true;
      break;
    }
  }
  ws.sweeps = sweeps;
  ws.rotations = rotations;
  ws.converged = converged;
}

/**
 * Indices masked to 30 bits: offset + column then provably fits an int32, so the optimizer
 * drops the overflow checks from the inner loops (no workspace comes near 2³⁰ entries).
 */
const INDEX_MASK = 0x3fffffff;

/**
 * jacobiSweeps for k = 3 (the position rows of an IK Jacobian): the same cyclic sweeps, pairs
 * (0,1), (0,2), (1,2) after de Rijk's sort, same rotations, same stopping rule, same
 * diagnostics. The rows stay in place in w; the sort permutes the locals that name them (the
 * row of rank i, its cached norm, its row of Qᵀ, all in locals). Each rotation's pass over the
 * two rows also reads the third and accumulates the Gram entry γ the next pair needs: (0,1)
 * gives γ₀₂, (0,2) gives γ₁₂, (1,2) gives the next sweep's γ₀₁ (used when the sort keeps the
 * order), so a pair costs one pass instead of a dot product and a pass. The rotation is
 * applied as c·(x − t·y), c·(t·x + y), with c = √((|D| + ρ)/(2ρ)) as in jacobiSweeps6: the pass
 * can start once t is known, while c is still being computed.
 */
function jacobiSweeps3(ws: SVDWorkspace, w: Float64Array, qt: Float64Array, d: Float64Array, ellIn: number): void {
  const ell = ellIn & INDEX_MASK;
  const tol2 = ell * EPS * EPS;
  const off = ws.offnessBuffer;
  // rank i: physical row p_i of w, its cached squared norm n_i, its row (qa_i, qb_i, qc_i) of Qᵀ
  let p0 = 0, p1 = 1, p2 = 2;
  let qa0 = qt[0], qb0 = qt[1], qc0 = qt[2], qa1 = qt[3], qb1 = qt[4], qc1 = qt[5], qa2 = qt[6], qb2 = qt[7], qc2 = qt[8];
  let n0 = 0, n1 = 0, n2 = 0;
  {
    const o1 = ell, o2 = (2 * ell) & INDEX_MASK;
    for (let j = 0; j < ell; j++) {
      const a = w[j], b = w[o1 + j], e = w[o2 + j];
      n0 += a * a; n1 += b * b; n2 += e * e;
    }
  }
  // γ₀₁ of the current ranking, valid when haveGamma
  let g01 = 0, haveGamma = false;
  let c = 1, t = 0, f = false;
  let sweeps = 0, rotations = 0, converged = false;
  for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    // de Rijk's sort of the three rows by decreasing norm (swapping what names them)
    for (let pass = 0; pass < 2; pass++) {
      if (n1 > n0) {
        let i = p0; p0 = p1; p1 = i;
        let x = n0; n0 = n1; n1 = x;
        x = qa0; qa0 = qa1; qa1 = x; x = qb0; qb0 = qb1; qb1 = x; x = qc0; qc0 = qc1; qc1 = x;
        haveGamma = false;
      }
      if (n2 > n1) {
        let i = p1; p1 = p2; p2 = i;
        let x = n1; n1 = n2; n2 = x;
        x = qa1; qa1 = qa2; qa2 = x; x = qb1; qb1 = qb2; qb2 = x; x = qc1; qc1 = qc2; qc2 = x;
        haveGamma = false;
      }
    }
    const o0 = (p0 * ell) & INDEX_MASK, o1 = (p1 * ell) & INDEX_MASK, o2 = (p2 * ell) & INDEX_MASK;
    if (!haveGamma) {
      g01 = 0;
      for (let j = 0; j < ell; j++) g01 += w[o0 + j] * w[o1 + j];
    }
    let maxCos2 = 0, rotated = 0;
    // pair (0,1), rotated when its cosine exceeds tol (t and c as in the header above); its pass
    // accumulates γ₀₂
    c = 1; t = 0; f = false;
    if (n0 !== 0 && n1 !== 0) {
      const ab = n0 * n1;
      const cos2 = ab > 1e-280 ? (g01 * g01) / ab : (g01 / Math.sqrt(n0)) * (g01 / Math.sqrt(n1));
      if (cos2 > maxCos2) maxCos2 = cos2;
      if (cos2 > tol2) {
        const D = n1 - n0;
        const r2 = D * D + 4 * g01 * g01;
        if (r2 > 1e-290) {
          const rho = Math.sqrt(r2), u = Math.abs(D) + rho;
          t = (D >= 0 ? 2 * g01 : -2 * g01) / u;
          c = Math.sqrt(u / (2 * rho));
        } else {
          const zeta = D / (2 * g01), az = Math.abs(zeta);
          t = (zeta >= 0 ? 1 : -1) / (az > 1e150 ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
          c = 1 / Math.sqrt(1 + t * t);
        }
        f = true;
      }
    }
    let g02 = 0;
    if (f) {
      for (let j = 0; j < ell; j++) {
        const x0 = w[o0 + j], x1 = w[o1 + j], y0 = c * (x0 - t * x1);
        w[o0 + j] = y0; w[o1 + j] = c * (t * x0 + x1);
        g02 += y0 * w[o2 + j];
      }
      // the same rotation on the two rows of Qᵀ
      {
        let x = qa0, y = qa1; qa0 = c * (x - t * y); qa1 = c * (t * x + y);
        x = qb0; y = qb1; qb0 = c * (x - t * y); qb1 = c * (t * x + y);
        x = qc0; y = qc1; qc0 = c * (x - t * y); qc1 = c * (t * x + y);
      }
      // α ← α − tγ, β ← β + tγ, recomputed where the update cancels
      {
        const alpha = n0, beta = n1;
        n0 = alpha - t * g01;
        n1 = beta + t * g01;
        if (!(n0 > alpha * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o0 + j] * w[o0 + j];
          n0 = x;
        }
        if (!(n1 > beta * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o1 + j] * w[o1 + j];
          n1 = x;
        }
        rotated++;
      }
    } else for (let j = 0; j < ell; j++) g02 += w[o0 + j] * w[o2 + j];
    // pair (0,2); its pass accumulates γ₁₂
    c = 1; t = 0; f = false;
    if (n0 !== 0 && n2 !== 0) {
      const ab = n0 * n2;
      const cos2 = ab > 1e-280 ? (g02 * g02) / ab : (g02 / Math.sqrt(n0)) * (g02 / Math.sqrt(n2));
      if (cos2 > maxCos2) maxCos2 = cos2;
      if (cos2 > tol2) {
        const D = n2 - n0;
        const r2 = D * D + 4 * g02 * g02;
        if (r2 > 1e-290) {
          const rho = Math.sqrt(r2), u = Math.abs(D) + rho;
          t = (D >= 0 ? 2 * g02 : -2 * g02) / u;
          c = Math.sqrt(u / (2 * rho));
        } else {
          const zeta = D / (2 * g02), az = Math.abs(zeta);
          t = (zeta >= 0 ? 1 : -1) / (az > 1e150 ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
          c = 1 / Math.sqrt(1 + t * t);
        }
        f = true;
      }
    }
    let g12 = 0;
    if (f) {
      for (let j = 0; j < ell; j++) {
        const x0 = w[o0 + j], x2 = w[o2 + j], y2 = c * (t * x0 + x2);
        w[o0 + j] = c * (x0 - t * x2); w[o2 + j] = y2;
        g12 += w[o1 + j] * y2;
      }
      // the same rotation on the two rows of Qᵀ
      {
        let x = qa0, y = qa2; qa0 = c * (x - t * y); qa2 = c * (t * x + y);
        x = qb0; y = qb2; qb0 = c * (x - t * y); qb2 = c * (t * x + y);
        x = qc0; y = qc2; qc0 = c * (x - t * y); qc2 = c * (t * x + y);
      }
      // α ← α − tγ, β ← β + tγ, recomputed where the update cancels
      {
        const alpha = n0, beta = n2;
        n0 = alpha - t * g02;
        n2 = beta + t * g02;
        if (!(n0 > alpha * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o0 + j] * w[o0 + j];
          n0 = x;
        }
        if (!(n2 > beta * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o2 + j] * w[o2 + j];
          n2 = x;
        }
        rotated++;
      }
    } else for (let j = 0; j < ell; j++) g12 += w[o1 + j] * w[o2 + j];
    // pair (1,2); its pass accumulates the next sweep's γ₀₁
    c = 1; t = 0; f = false;
    if (n1 !== 0 && n2 !== 0) {
      const ab = n1 * n2;
      const cos2 = ab > 1e-280 ? (g12 * g12) / ab : (g12 / Math.sqrt(n1)) * (g12 / Math.sqrt(n2));
      if (cos2 > maxCos2) maxCos2 = cos2;
      if (cos2 > tol2) {
        const D = n2 - n1;
        const r2 = D * D + 4 * g12 * g12;
        if (r2 > 1e-290) {
          const rho = Math.sqrt(r2), u = Math.abs(D) + rho;
          t = (D >= 0 ? 2 * g12 : -2 * g12) / u;
          c = Math.sqrt(u / (2 * rho));
        } else {
          const zeta = D / (2 * g12), az = Math.abs(zeta);
          t = (zeta >= 0 ? 1 : -1) / (az > 1e150 ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
          c = 1 / Math.sqrt(1 + t * t);
        }
        f = true;
      }
    }
    g01 = 0;
    if (f) {
      for (let j = 0; j < ell; j++) {
        const x1 = w[o1 + j], x2 = w[o2 + j], y1 = c * (x1 - t * x2);
        w[o1 + j] = y1; w[o2 + j] = c * (t * x1 + x2);
        g01 += w[o0 + j] * y1;
      }
      // the same rotation on the two rows of Qᵀ
      {
        let x = qa1, y = qa2; qa1 = c * (x - t * y); qa2 = c * (t * x + y);
        x = qb1; y = qb2; qb1 = c * (x - t * y); qb2 = c * (t * x + y);
        x = qc1; y = qc2; qc1 = c * (x - t * y); qc2 = c * (t * x + y);
      }
      // α ← α − tγ, β ← β + tγ, recomputed where the update cancels
      {
        const alpha = n1, beta = n2;
        n1 = alpha - t * g12;
        n2 = beta + t * g12;
        if (!(n1 > alpha * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o1 + j] * w[o1 + j];
          n1 = x;
        }
        if (!(n2 > beta * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o2 + j] * w[o2 + j];
          n2 = x;
        }
        rotated++;
      }
    } else for (let j = 0; j < ell; j++) g01 += w[o0 + j] * w[o1 + j];
    haveGamma = true;
    off[sweep] = Math.sqrt(maxCos2);
    sweeps = sweep + 1;
    rotations += rotated;
    if (rotated === 0) {
      converged = true;
      break;
    }
  }
  // Qᵀ and the norms back by physical row
  const a0 = 3 * p0, a1 = 3 * p1, a2 = 3 * p2;
  qt[a0] = qa0; qt[a0 + 1] = qb0; qt[a0 + 2] = qc0;
  qt[a1] = qa1; qt[a1 + 1] = qb1; qt[a1 + 2] = qc1;
  qt[a2] = qa2; qt[a2 + 1] = qb2; qt[a2 + 2] = qc2;
  d[p0] = n0; d[p1] = n1; d[p2] = n2;
  ws.sweeps = sweeps;
  ws.rotations = rotations;
  ws.converged = converged;
}

/**
 * Where de Rijk's sort puts the rows for jacobiSweeps6: the row of rank i (the i-th largest
 * norm) goes to ring position RING_POSITION_OF_RANK[i], so the first round pairs ranks (0,2),
 * (1,3), (4,5). The placement only decides which pairs share a round. This one was chosen by
 * simulating the sweeps of all 720 placements (arm7 and snake Jacobians and uniform random
 * matrices, seed 99, not the benchmark's), then the accuracy of the best few on graded
 * matrices. Measured on 100 matrices of each kind with seed 99: on the 6×7, 6×20 and 6×100
 * Jacobians 8–12% fewer rotations and half a sweep fewer than the identity placement (6×7:
 * 57.5 rotations, 5.26 sweeps against 62.7, 5.73), on uniform random matrices 3–6% fewer
 * rotations; on 320 graded 6×7, 6×12 and 6×20 matrices (A = P₁D₁BD₂P₂, 6–14 decades) the
 * relative error of σ was as small as the identity placement's or smaller (mean 4.2ε against
 * 7.0ε on 6×7), while some placements that were as fast doubled it.
 */
export const RING_POSITION_OF_RANK: readonly number[] = [2, 5, 3, 0, 1, 4];

/**
 * jacobiSweeps for k = 6 (a full 6×n Jacobian; every 6×n or n×6 matrix, on its full rows or, with
 * precondition 'always', on Loᵀ): round-robin rounds (Brent & Luk's ring), the same rotations,
 * stopping rule and diagnostics, arranged so that a round is one pass over the rows.
 *
 * The rows stay where they are in w and qt; a ring of six positions names them. A round rotates
 * the rows at ring positions (0,5), (1,4), (2,3); then the ring turns (position 0 stays, 1 ← 5,
 * j ← j−1), and after five rounds every pair has met once and the ring is back where it
 * started. One pass per round reads each column of the six rows once, applies the three
 * rotations in registers, writes the column back and accumulates the three Gram entries γ of
 * the next round (the rotated values at positions (0,4), (5,3), (1,2)), instead of a dot product
 * and two row updates per pair. A round that rotates nothing only accumulates those γ. A pair
 * that is not rotated gets c = 1, t = 0, which leaves it exactly unchanged. The row of each
 * ring position and its cached norm are held in locals (turning the ring renames them).
 * The rotations of Qᵀ lag one round behind: round r's are applied after round r+1's angles are
 * computed, so that the processor overlaps them with that chain of square roots and divisions.
 * de Rijk's sort at the start of a sweep places the rows on the ring by decreasing cached norm
 * (RING_POSITION_OF_RANK); the last round's γ serve the next sweep's first round when the
 * placement did not change.
 * The rotation is jacobiSweeps' t, with c = 1/√(1+t²) computed as √((|D| + ρ)/(2ρ)),
 * ρ = √(D² + 4γ²) (the same c; t and c are then computed side by side, one dependent division
 * fewer), applied as c·(x − t·y), c·(t·x + y): the pass can start once t is known.
 */
function jacobiSweeps6(ws: SVDWorkspace, w: Float64Array, qt: Float64Array, ellIn: number): void {
  const ell = ellIn & INDEX_MASK;
  const tol2 = ell * EPS * EPS;
  const off = ws.offnessBuffer, nrm = ws.round6, ring = ws.ring6, rank = ws.rank6;
  // nrm[r]: the cached squared norm of row r, between sweeps
  for (let r = 0; r < 6; r++) {
    let a = 0;
    const o = r * ell;
    for (let c = 0; c < ell; c++) a += w[o + c] * w[o + c];
    nrm[r] = a;
    ring[r] = -1;
    rank[r] = r;
  }
  // ring position i: row r_i, its offset o_i in w, its cached squared norm n_i
  let r0 = 0, r1 = 0, r2 = 0, r3 = 0, r4 = 0, r5 = 0;
  let n0 = 0, n1 = 0, n2 = 0, n3 = 0, n4 = 0, n5 = 0;
  // γ of the pairs (0,5), (1,4), (2,3)
  let g0 = 0, g1 = 0, g2 = 0;
  // the previous round's rotations (c, t of each pair), still to be applied to Qᵀ (rows at
  // offsets q0..q5 of qt)
  let qPending = false, pc0 = 1, pt0 = 0, pc1 = 1, pt1 = 0, pc2 = 1, pt2 = 0;
  let q0 = 0, q1 = 0, q2 = 0, q3 = 0, q4 = 0, q5 = 0;
  let sweeps = 0, rotations = 0, converged = false;
  for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    if (sweep > 0) { nrm[r0] = n0; nrm[r1] = n1; nrm[r2] = n2; nrm[r3] = n3; nrm[r4] = n4; nrm[r5] = n5; }
    // de Rijk's pivoting: rank the rows by decreasing norm, place them. (Insertion sort from the
    // previous sweep's ranking, which is usually still in order.)
    for (let i = 1; i < 6; i++) {
      const ri = rank[i], ni = nrm[ri];
      let j = i - 1;
      while (j >= 0 && nrm[rank[j]] < ni) { rank[j + 1] = rank[j]; j--; }
      rank[j + 1] = ri;
    }
    let moved = false;
    for (let i = 0; i < 6; i++) {
      const pos = RING_POSITION_OF_RANK[i];
      if (ring[pos] !== rank[i]) { ring[pos] = rank[i]; moved = true; }
    }
    r0 = ring[0]; r1 = ring[1]; r2 = ring[2]; r3 = ring[3]; r4 = ring[4]; r5 = ring[5];
    n0 = nrm[r0]; n1 = nrm[r1]; n2 = nrm[r2]; n3 = nrm[r3]; n4 = nrm[r4]; n5 = nrm[r5];
    if (moved) {
      const o0 = (r0 * ell) & INDEX_MASK, o1 = (r1 * ell) & INDEX_MASK, o2 = (r2 * ell) & INDEX_MASK;
      const o3 = (r3 * ell) & INDEX_MASK, o4 = (r4 * ell) & INDEX_MASK, o5 = (r5 * ell) & INDEX_MASK;
      g0 = 0; g1 = 0; g2 = 0;
      for (let c = 0; c < ell; c++) {
        g0 += w[o0 + c] * w[o5 + c];
        g1 += w[o1 + c] * w[o4 + c];
        g2 += w[o2 + c] * w[o3 + c];
      }
    }
    let maxCos2 = 0, rotated = 0;
    for (let round = 0; round < 5; round++) {
      // 1. The three rotations of the round, from α, β (cached norms) and γ.
      let c0 = 1, t0 = 0, f0 = false;
      if (n0 !== 0 && n5 !== 0) {
        const ab = n0 * n5;
        const cos2 = ab > 1e-280 ? (g0 * g0) / ab : (g0 / Math.sqrt(n0)) * (g0 / Math.sqrt(n5));
        if (cos2 > maxCos2) maxCos2 = cos2;
        if (cos2 > tol2) {
          const D = n5 - n0;
          const r2 = D * D + 4 * g0 * g0;
          if (r2 > 1e-290) {
            const rho = Math.sqrt(r2), u = Math.abs(D) + rho;
            t0 = (D >= 0 ? 2 * g0 : -2 * g0) / u;
            c0 = Math.sqrt(u / (2 * rho));
          } else {
            const zeta = D / (2 * g0), az = Math.abs(zeta);
            t0 = (zeta >= 0 ? 1 : -1) / (az > 1e150 ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
            c0 = 1 / Math.sqrt(1 + t0 * t0);
          }
          f0 = true;
        }
      }
      let c1 = 1, t1 = 0, f1 = false;
      if (n1 !== 0 && n4 !== 0) {
        const ab = n1 * n4;
        const cos2 = ab > 1e-280 ? (g1 * g1) / ab : (g1 / Math.sqrt(n1)) * (g1 / Math.sqrt(n4));
        if (cos2 > maxCos2) maxCos2 = cos2;
        if (cos2 > tol2) {
          const D = n4 - n1;
          const r2 = D * D + 4 * g1 * g1;
          if (r2 > 1e-290) {
            const rho = Math.sqrt(r2), u = Math.abs(D) + rho;
            t1 = (D >= 0 ? 2 * g1 : -2 * g1) / u;
            c1 = Math.sqrt(u / (2 * rho));
          } else {
            const zeta = D / (2 * g1), az = Math.abs(zeta);
            t1 = (zeta >= 0 ? 1 : -1) / (az > 1e150 ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
            c1 = 1 / Math.sqrt(1 + t1 * t1);
          }
          f1 = true;
        }
      }
      let c2 = 1, t2 = 0, f2 = false;
      if (n2 !== 0 && n3 !== 0) {
        const ab = n2 * n3;
        const cos2 = ab > 1e-280 ? (g2 * g2) / ab : (g2 / Math.sqrt(n2)) * (g2 / Math.sqrt(n3));
        if (cos2 > maxCos2) maxCos2 = cos2;
        if (cos2 > tol2) {
          const D = n3 - n2;
          const r2 = D * D + 4 * g2 * g2;
          if (r2 > 1e-290) {
            const rho = Math.sqrt(r2), u = Math.abs(D) + rho;
            t2 = (D >= 0 ? 2 * g2 : -2 * g2) / u;
            c2 = Math.sqrt(u / (2 * rho));
          } else {
            const zeta = D / (2 * g2), az = Math.abs(zeta);
            t2 = (zeta >= 0 ? 1 : -1) / (az > 1e150 ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
            c2 = 1 / Math.sqrt(1 + t2 * t2);
          }
          f2 = true;
        }
      }
      // 2. The previous round's rotations of Qᵀ.
      if (qPending) {
        for (let c = 0; c < 6; c++) {
          const x0 = qt[q0 + c], x1 = qt[q1 + c], x2 = qt[q2 + c], x3 = qt[q3 + c], x4 = qt[q4 + c], x5 = qt[q5 + c];
          qt[q0 + c] = pc0 * (x0 - pt0 * x5); qt[q5 + c] = pc0 * (pt0 * x0 + x5);
          qt[q1 + c] = pc1 * (x1 - pt1 * x4); qt[q4 + c] = pc1 * (pt1 * x1 + x4);
          qt[q2 + c] = pc2 * (x2 - pt2 * x3); qt[q3 + c] = pc2 * (pt2 * x2 + x3);
        }
        qPending = false;
      }
      // 3. One pass over the columns of W: rotate, write back, accumulate the next round's γ.
      const o0 = (r0 * ell) & INDEX_MASK, o1 = (r1 * ell) & INDEX_MASK, o2 = (r2 * ell) & INDEX_MASK;
      const o3 = (r3 * ell) & INDEX_MASK, o4 = (r4 * ell) & INDEX_MASK, o5 = (r5 * ell) & INDEX_MASK;
      let h0 = 0, h1 = 0, h2 = 0;
      if (!(f0 || f1 || f2)) {
        for (let c = 0; c < ell; c++) {
          h0 += w[o0 + c] * w[o4 + c];
          h1 += w[o5 + c] * w[o3 + c];
          h2 += w[o1 + c] * w[o2 + c];
        }
      } else {
        for (let c = 0; c < ell; c++) {
          const x0 = w[o0 + c], x1 = w[o1 + c], x2 = w[o2 + c], x3 = w[o3 + c], x4 = w[o4 + c], x5 = w[o5 + c];
          const y0 = c0 * (x0 - t0 * x5), y5 = c0 * (t0 * x0 + x5);
          const y1 = c1 * (x1 - t1 * x4), y4 = c1 * (t1 * x1 + x4);
          const y2 = c2 * (x2 - t2 * x3), y3 = c2 * (t2 * x2 + x3);
          w[o0 + c] = y0; w[o1 + c] = y1; w[o2 + c] = y2; w[o3 + c] = y3; w[o4 + c] = y4; w[o5 + c] = y5;
          h0 += y0 * y4;
          h1 += y5 * y3;
          h2 += y1 * y2;
        }
        // α ← α − tγ, β ← β + tγ, recomputed where the update cancels.
        if (f0) {
          const alpha = n0, beta = n5;
          n0 = alpha - t0 * g0;
          n5 = beta + t0 * g0;
          if (!(n0 > alpha * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o0 + c] * w[o0 + c];
            n0 = x;
          }
          if (!(n5 > beta * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o5 + c] * w[o5 + c];
            n5 = x;
          }
          rotated++;
        }
        if (f1) {
          const alpha = n1, beta = n4;
          n1 = alpha - t1 * g1;
          n4 = beta + t1 * g1;
          if (!(n1 > alpha * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o1 + c] * w[o1 + c];
            n1 = x;
          }
          if (!(n4 > beta * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o4 + c] * w[o4 + c];
            n4 = x;
          }
          rotated++;
        }
        if (f2) {
          const alpha = n2, beta = n3;
          n2 = alpha - t2 * g2;
          n3 = beta + t2 * g2;
          if (!(n2 > alpha * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o2 + c] * w[o2 + c];
            n2 = x;
          }
          if (!(n3 > beta * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o3 + c] * w[o3 + c];
            n3 = x;
          }
          rotated++;
        }
        qPending = true;
        pc0 = c0; pt0 = t0; pc1 = c1; pt1 = t1; pc2 = c2; pt2 = t2;
        q0 = (r0 * 6) & 63; q1 = (r1 * 6) & 63; q2 = (r2 * 6) & 63; q3 = (r3 * 6) & 63; q4 = (r4 * 6) & 63; q5 = (r5 * 6) & 63;
      }
      g0 = h0; g1 = h1; g2 = h2;
      // 4. Turn the ring: position 1 ← 5, j ← j − 1 (j = 2..5).
      const rt = r5, nt = n5;
      r5 = r4; r4 = r3; r3 = r2; r2 = r1; r1 = rt;
      n5 = n4; n4 = n3; n3 = n2; n2 = n1; n1 = nt;
    }
    off[sweep] = Math.sqrt(maxCos2);
    sweeps = sweep + 1;
    rotations += rotated;
    if (rotated === 0) {
      converged = true;
      break;
    }
  }
  if (qPending) {
    for (let c = 0; c < 6; c++) {
      const x0 = qt[q0 + c], x1 = qt[q1 + c], x2 = qt[q2 + c], x3 = qt[q3 + c], x4 = qt[q4 + c], x5 = qt[q5 + c];
      qt[q0 + c] = pc0 * (x0 - pt0 * x5); qt[q5 + c] = pc0 * (pt0 * x0 + x5);
      qt[q1 + c] = pc1 * (x1 - pt1 * x4); qt[q4 + c] = pc1 * (pt1 * x1 + x4);
      qt[q2 + c] = pc2 * (x2 - pt2 * x3); qt[q3 + c] = pc2 * (pt2 * x2 + x3);
    }
  }
  ws.sweeps = sweeps;
  ws.rotations = rotations;
  ws.converged = converged;
}

const SHELL_GAPS = [1, 4, 10, 23, 57, 132, 301, 701, 1577, 3548];

/** Scratch for dotInto (module level, as three.js keeps its `_v` scratch objects). */
const _dot = /*@__PURE__*/ new Float64Array(1);

/**
 * _dot[0] = Σ_{c<len} a[ao+c]·b[bo+c], with four independent partial sums so that the adds do
 * not wait on one another (a single running sum is bound by the add latency). The result goes
 * through a typed array rather than a return value: a returned double is boxed when the call
 * is not inlined.
 */
function dotInto(a: Float64Array, ao: number, b: Float64Array, bo: number, len: number): void {
  let s0 = 0, s1 = 0, s2 = 0, s3 = 0, c = 0;
  for (; c + 3 < len; c += 4) {
    s0 += a[ao + c] * b[bo + c];
    s1 += a[ao + c + 1] * b[bo + c + 1];
    s2 += a[ao + c + 2] * b[bo + c + 2];
    s3 += a[ao + c + 3] * b[bo + c + 3];
  }
  for (; c < len; c++) s0 += a[ao + c] * b[bo + c];
  _dot[0] = s0 + s1 + (s2 + s3);
}

/** Reorder the columns of w (k×L) by decreasing ∞-norm; perm[c] = the original column. */
function sortColumns(w: Float64Array, k: number, L: number, perm: Int32Array, key: Float64Array, tmp: Float64Array): void {
  for (let i = 0; i < k; i++) {
    const o = i * L;
    for (let c = 0; c < L; c++) {
      const v = Math.abs(w[o + c]);
      if (v > key[c]) key[c] = v;
    }
  }
  for (let g = SHELL_GAPS.length - 1; g >= 0; g--) {
    const gap = SHELL_GAPS[g];
    for (let c = gap; c < L; c++) {
      const pc = perm[c], kc = key[c];
      let j = c;
      while (j >= gap && key[j - gap] < kc) {
        perm[j] = perm[j - gap];
        key[j] = key[j - gap];
        j -= gap;
      }
      perm[j] = pc;
      key[j] = kc;
    }
  }
  for (let i = 0; i < k * L; i++) tmp[i] = w[i];
  for (let i = 0; i < k; i++) {
    const o = i * L;
    for (let c = 0; c < L; c++) w[o + c] = tmp[o + perm[c]];
  }
}

/**
 * Householder LQ with pivoting on the k×L rows of ws.w:  Πᵀ W P = [Lo 0] · H_{k−1}⋯H_0.
 * P sorts the columns by decreasing ∞-norm and Π picks, at each step, the remaining row of largest
 * norm: with both, the LQ step is backward stable row- and column-wise, which is what keeps the
 * relative accuracy of the following Jacobi sweeps on graded matrices (Drmač & Veselić's dgejsv
 * sorts the rows of the tall matrix for the same reason; without P, square graded matrices lose
 * up to 1e-10 relative on the shared graded set and wide ones (4×12, 6×24) up to 1e-2; with it
 * both keep ~1e-14. The sort is applied at every shape: an earlier version skipped it when
 * max(m,n) ≥ 2·min(m,n), which the wide set showed to be wrong).
 * On return ws.w holds Loᵀ as a k×k row-major matrix, ws.house/houseBeta the reflectors
 * (H_j = I − β_j h_j h_jᵀ acting on entries j..L−1), ws.piv[i] the row of W that became row i
 * of Lo, and ws.colPerm[c] the column of W that became column c.
 */
function lqPivoted(ws: SVDWorkspace, k: number, L: number): void {
  const w = ws.w, h = ws.house, beta = ws.houseBeta, piv = ws.piv, d = ws.d;
  // P: columns by decreasing ∞-norm. The keys move with the indices, so that the sort compares
  // keys directly (Shell sort with Ciura's gaps; allocation-free).
  const perm = ws.colPerm, key = ws.colKey, tmp = ws.long;
  for (let c = 0; c < L; c++) { key[c] = 0; perm[c] = c; }
  sortColumns(w, k, L, perm, key, tmp);
  for (let i = 0; i < k; i++) piv[i] = i;
  for (let j = 0; j < k; j++) {
    // Pivot: the remaining row with the largest norm over columns j..L−1 (recomputed at each
    // step: downdated norms pick different pivots and cost the graded cases a digit).
    let best = j, bestNorm = -1;
    for (let i = j; i < k; i++) {
      dotInto(w, i * L + j, w, i * L + j, L - j);
      const s = _dot[0];
      d[i] = s;
      if (s > bestNorm) { bestNorm = s; best = i; }
    }
    if (best !== j) {
      const oj = j * L, ob = best * L;
      for (let c = 0; c < L; c++) {
        const t = w[oj + c]; w[oj + c] = w[ob + c]; w[ob + c] = t;
      }
      const t = piv[j]; piv[j] = piv[best]; piv[best] = t;
    }
    // Reflector for x = W[j, j:L]:  H x = α e_1, α = −sign(x_0)‖x‖, h = x − α e_1, β = 2/(hᵀh).
    // (Entries 0..j−1 of h's row j stay 0 from the allocation: nothing else writes them.)
    const oj = j * L;
    const ho = j * L;
    const xnorm = Math.sqrt(bestNorm);
    if (xnorm === 0) {
      for (let c = j; c < L; c++) h[ho + c] = 0;
      beta[j] = 0;
      continue;
    }
    const x0 = w[oj + j];
    const alpha = x0 >= 0 ? -xnorm : xnorm;
    h[ho + j] = x0 - alpha;
    for (let c = j + 1; c < L; c++) h[ho + c] = w[oj + c];
    // hᵀh = (x0 − α)² + (‖x‖² − x0²) = 2·(‖x‖² − α x0)
    const hh = 2 * (bestNorm - alpha * x0);
    const bj = hh > 0 ? 2 / hh : 0;
    beta[j] = bj;
    w[oj + j] = alpha;
    for (let c = j + 1; c < L; c++) w[oj + c] = 0;
    for (let i = j + 1; i < k; i++) {
      const oi = i * L;
      dotInto(w, oi + j, h, ho + j, L - j);
      const s = _dot[0] * bj;
      if (s !== 0) for (let c = j; c < L; c++) w[oi + c] -= s * h[ho + c];
    }
  }
  // Loᵀ (upper triangular, k×k) into the front of w; Lo's entries come from w's first k columns.
  const tmp2 = ws.long;
  for (let i = 0; i < k; i++) for (let c = 0; c < k; c++) tmp2[c * k + i] = c <= i ? w[i * L + c] : 0;
  for (let i = 0; i < k * k; i++) w[i] = tmp2[i];
}

/** long_i ← P · H_0 H_1 ⋯ H_{k−1} long_i for every row i of `long` (k×L): the map (Qh Pᵀ)ᵀ. */
function applyQhTranspose(ws: SVDWorkspace, long: Float64Array, k: number, L: number): void {
  const h = ws.house, beta = ws.houseBeta, perm = ws.colPerm, key = ws.colKey;
  for (let j = k - 1; j >= 0; j--) {
    const bj = beta[j];
    if (bj === 0) continue;
    const ho = j * L;
    for (let i = 0; i < k; i++) {
      const o = i * L;
      dotInto(long, o + j, h, ho + j, L - j);
      const s = _dot[0] * bj;
      if (s !== 0) for (let c = j; c < L; c++) long[o + c] -= s * h[ho + c];
    }
  }
  // Undo the column sort: entry c of a sorted vector belongs at column perm[c].
  for (let i = 0; i < k; i++) {
    const o = i * L;
    for (let c = 0; c < L; c++) key[perm[c]] = long[o + c];
    for (let c = 0; c < L; c++) long[o + c] = key[c];
  }
}

/**
 * Rows i of `long` (k×L, already in sorted order) whose σ is 0 are replaced by unit vectors
 * orthogonal to all other rows: for each, the coordinate vector e_c with the largest component
 * outside the span so far, orthogonalized twice (classical Gram–Schmidt, twice is enough).
 */
function completeBasis(long: Float64Array, k: number, L: number, sigma: Float64Array, order: Int32Array): void {
  for (let i = 0; i < k; i++) {
    if (sigma[order[i]] > 0) continue;
    let bestC = 0, bestR = -1;
    for (let c = 0; c < L; c++) {
      // residual² of e_c after projecting out the accepted rows = 1 − Σ_r long[r][c]²
      let s = 1;
      for (let r = 0; r < k; r++) {
        if (r === i || (sigma[order[r]] === 0 && r > i)) continue;
        s -= long[r * L + c] * long[r * L + c];
      }
      if (s > bestR) { bestR = s; bestC = c; }
    }
    const o = i * L;
    for (let c = 0; c < L; c++) long[o + c] = c === bestC ? 1 : 0;
    for (let pass = 0; pass < 2; pass++) {
      for (let r = 0; r < k; r++) {
        if (r === i || (sigma[order[r]] === 0 && r > i)) continue;
        let s = 0;
        for (let c = 0; c < L; c++) s += long[r * L + c] * long[o + c];
        for (let c = 0; c < L; c++) long[o + c] -= s * long[r * L + c];
      }
    }
    let nn = 0;
    for (let c = 0; c < L; c++) nn += long[o + c] * long[o + c];
    const inv = 1 / Math.sqrt(nn);
    for (let c = 0; c < L; c++) long[o + c] *= inv;
  }
}

function zeroResult(ws: SVDWorkspace, m: number, n: number, k: number): void {
  // A = 0: σ = 0, U and V the leading columns of the identity.
  ws.S.fill(0);
  ws.U.fill(0);
  ws.V.fill(0);
  for (let i = 0; i < k; i++) {
    ws.U[i * k + i] = 1;
    ws.V[i * k + i] = 1;
  }
  ws.sweeps = 0;
  ws.rotations = 0;
  ws.converged = true;
  ws.preconditioned = false;
  ws.rank = 0;
  ws.hasWarm = false;
}

/** Thin SVD of a row-major m×n matrix. Allocates a fresh result; see svdInto for the hot path. */
export function svd(a: ArrayLike<number>, m: number, n: number, options?: SVDOptions): SVDResult {
  const ws = svdInto(new SVDWorkspace(), a, m, n, options);
  return {
    U: ws.U, S: ws.S, V: ws.V, m, n, k: ws.k,
    sweeps: ws.sweeps,
    offness: Float64Array.from(ws.offness),
    converged: ws.converged,
    rotations: ws.rotations,
    preconditioned: ws.preconditioned,
    rank: ws.rank,
  };
}

/**
 * One-sided Jacobi SVD (Hestenes 1958), written for small dense matrices such as a 6×n Jacobian.
 *
 * Algorithm
 *   Let k = min(m, n), L = max(m, n). The k "short-side" vectors of A are orthogonalized by plane
 *   rotations: the rows of A when m ≤ n, the columns of A (rows of Aᵀ) when m > n. Writing the
 *   working k×L matrix as W (W = A or W = Aᵀ), a sequence of rotations Q gives
 *       W = Q · B,   rows b_i of B mutually orthogonal,
 *   so σ_i = ‖b_i‖, the short-side singular vectors are the columns of Q, and the long-side ones
 *   are b_i / σ_i. The sweep that does it is reference.ts (the plain sweep, with its rotation and
 *   stopping rule); kernels/ holds faster specialisations for k = 3 and k = 6, registered by k and
 *   tested to agree with it. `kernel: 'reference'` forces the plain sweep.
 *
 * Preconditioning (Drmač & Veselić 2008, as in LAPACK dgejsv; precondition.ts): a policy decides
 *   whether W is first reduced by a pivoted Householder LQ step, W = Π · Lo · Qh, so that Jacobi
 *   runs on the k×k matrix Lo, whose rows are far shorter than W's; the long-side vectors are
 *   mapped back with Qhᵀ. 'auto' (default) does it when L ≥ PRECONDITION_RATIO · k and k ≠ 6.
 *
 * Stopping rule
 *   Every pair p < q is visited once per sweep and rotated only when
 *       |w_pᵀ w_q| / (‖w_p‖ ‖w_q‖) > ROTATION_TOLERANCE(ℓ) = √ℓ · ε        (ℓ = row length)
 *   and the iteration stops after the first sweep that rotates no pair, or after MAX_SWEEPS sweeps
 *   (then `converged` is false). The largest column cosine seen in each sweep is returned as
 *   `offness[sweep]`; it measures how far from orthogonal the vectors still were.
 *
 * Guarantees
 *   - Terminates on every input: a finite sweep cap, and a RangeError naming the first non-finite
 *     entry (or an unknown option) before any work is done.
 *   - σ sorted in descending order, all finite and ≥ 0; a RangeError when σ_1 exceeds the largest
 *     double (only possible when entries come within a factor √(mn) of it).
 *   - U and V have orthonormal columns in every case: a vector with σ_i = 0 is completed to an
 *     orthonormal basis from the coordinate vectors (Gram–Schmidt, twice), and after a sweep cap
 *     the long-side vectors are reorthogonalized.
 *   - High relative accuracy: on matrices that are well conditioned up to row and column scaling
 *     (A = D1·B·D2), every σ_i, tiny ones included, is computed to a few ε relative, not merely
 *     to ε·σ_max (Demmel & Veselić 1992). No singular value is truncated here; `rank` reports the
 *     numerical rank with the relative cut-off σ_i > rcond · σ_max (DEFAULT_RANK_RCOND).
 *   - The whole double range: an input whose largest entry is outside 2^±100 is prescaled by a
 *     power of two (exact); the fast kernels run while every row's squared norm stays far inside
 *     the normal range (KERNEL_MIN_NORM2), and the reference kernel scales each row on its own, so
 *     a σ_i is lost only below the smallest subnormal (2⁻¹⁰⁷⁴), where it is returned as 0. Entries
 *     below 2⁻¹⁰⁷⁴ of their own row's largest are lost, so a square matrix is factored in the
 *     orientation whose rows span fewer scales, and a row that collapses below 2⁻¹⁶⁰ of its largest
 *     norm is rounding error and becomes zero (COLLAPSE_NORM2_RATIO): within a short-side vector
 *     48 decades are resolved.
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
import { KERNEL_BY_K } from './kernels/index.ts';
import {
  PRECONDITION_POLICIES,
  applyQhTranspose,
  lqPivoted,
  type PreconditionPolicyName,
} from './precondition.ts';
import { referenceSweeps } from './reference.ts';
import { DEFAULT_RANK_RCOND, KERNEL_MIN_ROW_MAX_EXPONENT, exponentAt } from './constants.ts';
import { SVDWorkspace, type KernelName, type SVDOptions, type SVDResult } from './workspace.ts';

export {
  MAX_SWEEPS,
  rotationTolerance,
  NORM_RECOMPUTE_RATIO,
  DEFAULT_RANK_RCOND,
  KERNEL_MIN_NORM2,
  MIN_NORMAL,
} from './constants.ts';
export {
  PRECONDITION_RATIO,
  PRECONDITION_POLICIES,
  type PreconditionPolicy,
  type PreconditionPolicyName,
} from './precondition.ts';
export {
  KERNELS,
  RING_POSITION_OF_RANK,
  type Kernel,
  type RegisteredKernel,
} from './kernels/index.ts';
export { SVDWorkspace, type KernelName, type SVDOptions, type SVDResult } from './workspace.ts';

function checkShape(a: ArrayLike<number>, m: number, n: number): void {
  if (!Number.isInteger(m) || !Number.isInteger(n) || m < 1 || n < 1) {
    throw new RangeError(`svd: m and n must be positive integers (got m = ${m}, n = ${n})`);
  }
  if (a.length < m * n) {
    throw new RangeError(`svd: a has ${a.length} entries, an ${m}×${n} matrix needs ${m * n}`);
  }
}

function throwNonFinite(v: unknown, r: number, c: number, n: number): never {
  throw new RangeError(
    `svd: a[${r * n + c}] (row ${r}, column ${c}) is ${String(v)}; every entry must be a finite number`,
  );
}

function policyOf(options: SVDOptions | undefined): PreconditionPolicyName {
  const p = options?.precondition ?? 'auto';
  if (p !== 'auto' && p !== 'always' && p !== 'never') {
    throw new RangeError(
      `svd: options.precondition must be 'auto', 'always' or 'never' (got ${String(p)})`,
    );
  }
  return p;
}

function referenceForced(options: SVDOptions | undefined): boolean {
  const k = options?.kernel ?? 'auto';
  if (k !== 'auto' && k !== 'reference') {
    throw new RangeError(`svd: options.kernel must be 'auto' or 'reference' (got ${String(k)})`);
  }
  return k === 'reference';
}

/**
 * W ← A (wide) or Aᵀ (tall), as k rows of length L, checking that every entry is finite.
 * ws.rowMax[i] ← max_j |w_ij|. (Nothing is returned: a double returned from a call that is not
 * inlined is boxed, and this runs on every IK step.)
 */
function loadRows(ws: SVDWorkspace, a: ArrayLike<number>, m: number, n: number): void {
  const w = ws.w,
    rowMax = ws.rowMax,
    wide = m <= n;
  for (let i = 0; i < Math.min(m, n); i++) rowMax[i] = 0;
  if (m === n) {
    loadSquare(ws, a, n);
    return;
  }
  if (wide) {
    for (let r = 0; r < m; r++) {
      const ro = r * n;
      let big = 0;
      for (let c = 0; c < n; c++) {
        const v = a[ro + c];
        const av = Math.abs(v);
        if (!(av <= Number.MAX_VALUE)) throwNonFinite(v, r, c, n);
        w[ro + c] = v;
        if (av > big) big = av;
      }
      rowMax[r] = big;
    }
  } else {
    for (let r = 0; r < m; r++) {
      const ro = r * n;
      for (let c = 0; c < n; c++) {
        const v = a[ro + c];
        const av = Math.abs(v);
        if (!(av <= Number.MAX_VALUE)) throwNonFinite(v, r, c, n);
        w[c * m + r] = v;
        if (av > rowMax[c]) rowMax[c] = av;
      }
    }
  }
  ws.rowsAreRows = wide;
}

/**
 * Transpose a square input when its columns differ in scale by this many more binary orders of
 * magnitude than its rows (log₂ of the ratio of the largest to the smallest nonzero row or column
 * maximum). The working rows should be the vectors whose entries span the least: the sweeps keep
 * every digit of rows of any scale, but only COLLAPSE_NORM2_RATIO of the spread within a row.
 * The margin keeps ordinary matrices (an IK Jacobian) in one orientation from call to call.
 */
export const TRANSPOSE_MARGIN_LOG2 = 64;

/** log₂(max/min) of the nonzero entries of x[0..k); 0 when fewer than two. */
function spreadLog2(x: Float64Array, k: number): number {
  let hi = 0,
    lo = Infinity;
  for (let i = 0; i < k; i++) {
    const v = x[i];
    if (v === 0) continue;
    if (v > hi) hi = v;
    if (v < lo) lo = v;
  }
  return hi > 0 ? Math.log2(hi) - Math.log2(lo) : 0;
}

/** loadRows for m = n: W = A, or Aᵀ when A's columns span more scales than its rows. */
function loadSquare(ws: SVDWorkspace, a: ArrayLike<number>, n: number): void {
  const w = ws.w,
    rowMax = ws.rowMax,
    colMax = ws.colMax;
  for (let i = 0; i < n; i++) colMax[i] = 0;
  for (let r = 0; r < n; r++) {
    const ro = r * n;
    for (let c = 0; c < n; c++) {
      const v = a[ro + c];
      const av = Math.abs(v);
      if (!(av <= Number.MAX_VALUE)) throwNonFinite(v, r, c, n);
      w[ro + c] = v;
      if (av > rowMax[r]) rowMax[r] = av;
      if (av > colMax[c]) colMax[c] = av;
    }
  }
  // rows of W = A span the columns' scales; rows of W = Aᵀ span the rows'
  const transpose = spreadLog2(colMax, n) > spreadLog2(rowMax, n) + TRANSPOSE_MARGIN_LOG2;
  ws.rowsAreRows = !transpose;
  if (transpose) {
    for (let r = 0; r < n; r++) {
      for (let c = r + 1; c < n; c++) {
        const t = w[r * n + c];
        w[r * n + c] = w[c * n + r];
        w[c * n + r] = t;
      }
      rowMax[r] = colMax[r];
    }
  }
}

/** x ← x · 2^(−e) for `len` entries from offset o (exact; in two factors, so neither over- nor underflows). */
function scaleBy(w: Float64Array, o: number, len: number, e: number): void {
  if (e === 0) return;
  // |e| ≤ 1074, so both factors are normal powers of two (inline: a double returned by a call
  // that is not inlined is boxed, and this runs on every IK step)
  const h = -e >> 1,
    s1 = 2 ** h,
    s2 = 2 ** (-e - h);
  for (let i = o; i < o + len; i++) w[i] = w[i] * s1 * s2;
}

/**
 * A matrix whose largest entry is in [2^−PRESCALE_FREE_EXPONENT, 2^PRESCALE_FREE_EXPONENT] is not
 * prescaled: its squared norms (at most ℓ·2²⁰² for ℓ entries) cannot overflow. Outside that range
 * a common power of two brings the largest entry to [1, 2).
 */
export const PRESCALE_FREE_EXPONENT = 100;
const PRESCALE_FREE_MIN = 2 ** -PRESCALE_FREE_EXPONENT,
  PRESCALE_FREE_MAX = 2 ** PRESCALE_FREE_EXPONENT;
const KERNEL_MIN_ROW_MAX = 2 ** KERNEL_MIN_ROW_MAX_EXPONENT;

/**
 * Scale the loaded rows exactly by powers of two. When every nonzero row's largest entry is at
 * least 2^KERNEL_MIN_ROW_MAX_EXPONENT after a common scaling (none, when the largest entry is
 * within 2^±PRESCALE_FREE_EXPONENT), that common scaling is used: the kernels' and the
 * preconditioner's range. Otherwise each row gets its own exponent (ws.rowExp), and only the
 * reference kernel runs. Returns whether the common scaling was used.
 */
function prescale(ws: SVDWorkspace, k: number, L: number): boolean {
  const rowMax = ws.rowMax,
    rowExp = ws.rowExp,
    w = ws.w;
  // the largest entry is found here rather than passed: a double argument to a call that is not
  // inlined is boxed
  let iMax = 0;
  for (let i = 1; i < k; i++) if (rowMax[i] > rowMax[iMax]) iMax = i;
  const amax = rowMax[iMax];
  let e0 = 0,
    floor = KERNEL_MIN_ROW_MAX;
  if (!(amax >= PRESCALE_FREE_MIN && amax < PRESCALE_FREE_MAX)) {
    e0 = exponentAt(rowMax, iMax);
    // 2^(e0 + KERNEL_MIN_ROW_MAX_EXPONENT) in two exact factors (0 for a matrix of subnormal
    // entries, which only lets more rows through: the kernels check their rows again)
    const h = (e0 + KERNEL_MIN_ROW_MAX_EXPONENT) >> 1;
    floor = 2 ** h * 2 ** (e0 + KERNEL_MIN_ROW_MAX_EXPONENT - h);
  }
  let common = true;
  for (let i = 0; i < k; i++) if (rowMax[i] !== 0 && rowMax[i] < floor) common = false;
  if (common) {
    ws.scaleExp = e0;
    for (let i = 0; i < k; i++) rowExp[i] = 0;
    scaleBy(w, 0, k * L, e0);
  } else {
    ws.scaleExp = 0;
    for (let i = 0; i < k; i++) {
      const e = rowMax[i] === 0 ? 0 : exponentAt(rowMax, i);
      rowExp[i] = e;
      scaleBy(w, i * L, L, e);
    }
  }
  return common;
}

/**
 * Thin SVD A = U·diag(S)·Vᵀ of a row-major m×n matrix, into a reusable workspace.
 * Allocation-free once the workspace has seen this shape (and path). Returns the workspace.
 */
export function svdInto(
  ws: SVDWorkspace,
  a: ArrayLike<number>,
  m: number,
  n: number,
  options?: SVDOptions,
): SVDWorkspace {
  checkShape(a, m, n);
  const policy = PRECONDITION_POLICIES[policyOf(options)];
  const forceReference = referenceForced(options);
  ws.reserve(m, n);
  const k = Math.min(m, n),
    L = Math.max(m, n);
  ws.m = m;
  ws.n = n;
  ws.k = k;
  ws.sweeps = 0;
  ws.rotations = 0;
  ws.converged = false;
  ws.handedOver = false;

  loadRows(ws, a, m, n);
  let amax = 0;
  for (let i = 0; i < k; i++) if (ws.rowMax[i] > amax) amax = ws.rowMax[i];
  if (amax === 0) {
    zeroResult(ws, m, n, k);
    return ws;
  }
  // Prescale by exact powers of two: a common one when the rows' range allows (inRange).
  const inRange = prescale(ws, k, L);

  // Rows to orthogonalize: W itself (length L), or, after W = Π·Lo·Qh, the rows of Loᵀ
  // (length k): Jacobi runs on Loᵀ because the pivoted LQ leaves Lo's columns nearly
  // orthogonal, which is what makes the following sweeps few (dgejsv runs on Rᵀ for this).
  let precondition = inRange && policy.applies(k, L);
  let ell = L;
  if (precondition) {
    ws.reservePrecondition();
    if (lqPivoted(ws, k, L)) ell = k;
    else {
      // a remainder too small for the LQ step's squared norms: factor W itself
      precondition = false;
      loadRows(ws, a, m, n);
      prescale(ws, k, L);
    }
  }
  ws.preconditioned = precondition;

  // qt = Qᵀ (row i is the i-th column of Q): I, or the previous short-side factor (warm start;
  // not with rows of their own exponents, which Q_prevᵀ would mix).
  const w = ws.w,
    qt = ws.q;
  const warm =
    inRange &&
    !precondition &&
    options?.warmStart === true &&
    ws.hasWarm &&
    ws.warmRowsAreRows === ws.rowsAreRows;
  if (warm) applyWarmStart(ws, k, ell);
  else {
    for (let i = 0; i < k * k; i++) qt[i] = 0;
    for (let i = 0; i < k; i++) qt[i * k + i] = 1;
  }

  // The sweeps: the kernel registered for k if any (it hands over to the reference when a row
  // leaves its range), else the reference.
  const registered = forceReference || !inRange ? undefined : KERNEL_BY_K[k];
  const rowExp = ws.rowExp,
    scaleExp = ws.scaleExp;
  let kernel: KernelName = 'reference';
  if (registered !== undefined) {
    kernel = registered.name;
    if (!registered.run(ws, ell)) {
      ws.handedOver = true;
      referenceSweeps(ws, k, ell);
    }
  } else referenceSweeps(ws, k, ell);
  ws.kernel = kernel;

  // Now rows = Q · B with orthogonal rows b_i = 2^(rowExp_i) · ŵ_i (prescaled units):
  //   σ_i = ‖ŵ_i‖ · 2^(rowExp_i + scaleExp), ‖ŵ_i‖ computed exactly from the final rows.
  const d = ws.d,
    order = ws.order,
    S = ws.S;
  for (let i = 0; i < k; i++) {
    let s = 0;
    const o = i * ell;
    for (let c = 0; c < ell; c++) s += w[o + c] * w[o + c];
    d[i] = Math.sqrt(s);
    order[i] = i;
  }
  // Sort descending by σ (insertion sort: k is small, and the order is usually nearly sorted).
  // With one common scale (every rowExp 0) σ_i ∝ ‖ŵ_i‖ and d sorts; otherwise σ_i by physical row
  // goes to ws.long first.
  let common = true;
  for (let i = 0; i < k; i++) if (rowExp[i] !== 0) common = false;
  const key = common ? d : ws.long;
  if (!common) {
    for (let i = 0; i < k; i++) {
      // ldexp(d_i, E) inline, in two factors (E may be far outside ±1023 for the reference's rows)
      const E = rowExp[i] + scaleExp,
        h = E >> 1;
      key[i] = d[i] * 2 ** h * 2 ** (E - h);
    }
  }
  for (let i = 1; i < k; i++) {
    const oi = order[i],
      si = key[oi];
    let j = i - 1;
    while (j >= 0 && key[order[j]] < si) {
      order[j + 1] = order[j];
      j--;
    }
    order[j + 1] = oi;
  }
  if (common && scaleExp === 0) for (let i = 0; i < k; i++) S[i] = d[order[i]];
  else if (common) {
    const h = scaleExp >> 1,
      f1 = 2 ** h,
      f2 = 2 ** (scaleExp - h);
    for (let i = 0; i < k; i++) S[i] = d[order[i]] * f1 * f2;
  } else for (let i = 0; i < k; i++) S[i] = key[order[i]];
  if (S[0] === Infinity) {
    throw new RangeError(
      `svd: σ_1 exceeds the largest double (${Number.MAX_VALUE}); the largest entry is ${amax}, scale the matrix down first`,
    );
  }

  const U = ws.U,
    V = ws.V;
  // the working rows are A's rows (short side U) or A's columns (short side V)
  const shortOut = ws.rowsAreRows ? U : V;
  const longOut = ws.rowsAreRows ? V : U;
  const full = d[order[k - 1]] > 0;
  const converged = ws.converged;

  // Normalized rows n_i = ŵ_i/‖ŵ_i‖ (length ell), sorted. With every row nonzero, converged, on the
  // plain path they go straight to their output; otherwise into ws.long (k×ell), completed to an
  // orthonormal set where a row is zero, and reorthogonalized after a sweep cap.
  const rows = ws.long;
  if (!(full && !precondition && converged)) {
    for (let i = 0; i < k; i++) {
      const src = order[i],
        norm = d[src];
      const o = i * ell,
        so = src * ell;
      const inv = norm > 0 ? 1 / norm : 0;
      for (let c = 0; c < ell; c++) rows[o + c] = w[so + c] * inv;
    }
    if (!converged) reorthogonalize(rows, k, ell, d, order);
    completeBasis(rows, k, ell, d, order);
  }

  if (!precondition) {
    // W = Q·B:  short side = columns of Q, long side = n_i.
    for (let i = 0; i < k; i++) {
      const so = order[i] * k;
      for (let r = 0; r < k; r++) shortOut[r * k + i] = qt[so + r];
    }
    if (full && converged) writeNormalizedRows(longOut, w, d, order, k, L);
    else
      for (let c = 0; c < L; c++) for (let i = 0; i < k; i++) longOut[c * k + i] = rows[i * L + c];
    // Keep Qᵀ for a warm start: qt becomes qPrev, and the old qPrev the next call's qt.
    ws.q = ws.qPrev;
    ws.qPrev = qt;
    ws.hasWarm = true;
    ws.warmRowsAreRows = ws.rowsAreRows;
  } else {
    // Loᵀ = Q·B  ⇒  Lo = Bᵀ·Qᵀ = Σ_i σ_i n_i q_iᵀ, and W = Π·Lo·Qh:
    //   short side = Π n_i,   long side = Qhᵀ [q_i; 0].
    const piv = ws.piv;
    for (let r = 0; r < k; r++)
      for (let i = 0; i < k; i++) shortOut[piv[r] * k + i] = rows[i * k + r];
    const lv = ws.house2;
    for (let i = 0; i < k; i++) {
      const o = i * L,
        qo = order[i] * k;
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

/** W ← Q_prevᵀ W and qt ← Q_prevᵀ (k = 3: in place, column by column; otherwise via ws.long). */
function applyWarmStart(ws: SVDWorkspace, k: number, ell: number): void {
  const w = ws.w,
    qt = ws.q,
    qp = ws.qPrev;
  for (let i = 0; i < k * k; i++) qt[i] = qp[i];
  if (k === 3) {
    const a0 = qt[0],
      a1 = qt[1],
      a2 = qt[2],
      b0 = qt[3],
      b1 = qt[4],
      b2 = qt[5],
      c0 = qt[6],
      c1 = qt[7],
      c2 = qt[8];
    const o1 = ell,
      o2 = 2 * ell;
    for (let c = 0; c < ell; c++) {
      const x0 = w[c],
        x1 = w[o1 + c],
        x2 = w[o2 + c];
      w[c] = a0 * x0 + a1 * x1 + a2 * x2;
      w[o1 + c] = b0 * x0 + b1 * x1 + b2 * x2;
      w[o2 + c] = c0 * x0 + c1 * x1 + c2 * x2;
    }
    return;
  }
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

/** out (L×k, column i = row order[i] of w divided by its norm), unrolled for k = 3 and k = 6. */
function writeNormalizedRows(
  out: Float64Array,
  w: Float64Array,
  d: Float64Array,
  order: Int32Array,
  k: number,
  L: number,
): void {
  if (k === 3) {
    const s0 = order[0] * L,
      s1 = order[1] * L,
      s2 = order[2] * L;
    const i0 = 1 / d[order[0]],
      i1 = 1 / d[order[1]],
      i2 = 1 / d[order[2]];
    for (let c = 0; c < L; c++) {
      out[3 * c] = w[s0 + c] * i0;
      out[3 * c + 1] = w[s1 + c] * i1;
      out[3 * c + 2] = w[s2 + c] * i2;
    }
  } else if (k === 6) {
    const s0 = order[0] * L,
      s1 = order[1] * L,
      s2 = order[2] * L,
      s3 = order[3] * L,
      s4 = order[4] * L,
      s5 = order[5] * L;
    const i0 = 1 / d[order[0]],
      i1 = 1 / d[order[1]],
      i2 = 1 / d[order[2]];
    const i3 = 1 / d[order[3]],
      i4 = 1 / d[order[4]],
      i5 = 1 / d[order[5]];
    for (let c = 0; c < L; c++) {
      const o = 6 * c;
      out[o] = w[s0 + c] * i0;
      out[o + 1] = w[s1 + c] * i1;
      out[o + 2] = w[s2 + c] * i2;
      out[o + 3] = w[s3 + c] * i3;
      out[o + 4] = w[s4 + c] * i4;
      out[o + 5] = w[s5 + c] * i5;
    }
  } else {
    for (let i = 0; i < k; i++) {
      const so = order[i] * L,
        inv = 1 / d[order[i]];
      for (let c = 0; c < L; c++) out[c * k + i] = w[so + c] * inv;
    }
  }
}

/**
 * After a sweep cap the normalized rows need not be orthogonal: modified Gram–Schmidt, twice, in
 * order of decreasing σ. A row that loses more than half its length to the projections is
 * dependent on the rows before it and is marked zero (d = 0) for completeBasis.
 */
function reorthogonalize(
  rows: Float64Array,
  k: number,
  L: number,
  d: Float64Array,
  order: Int32Array,
): void {
  for (let i = 0; i < k; i++) {
    if (d[order[i]] === 0) continue;
    const o = i * L;
    for (let pass = 0; pass < 2; pass++) {
      for (let r = 0; r < i; r++) {
        if (d[order[r]] === 0) continue;
        let s = 0;
        for (let c = 0; c < L; c++) s += rows[r * L + c] * rows[o + c];
        for (let c = 0; c < L; c++) rows[o + c] -= s * rows[r * L + c];
      }
    }
    let nn = 0;
    for (let c = 0; c < L; c++) nn += rows[o + c] * rows[o + c];
    if (!(nn > 0.25)) {
      d[order[i]] = 0;
      continue;
    }
    const inv = 1 / Math.sqrt(nn);
    for (let c = 0; c < L; c++) rows[o + c] *= inv;
  }
}

/**
 * Rows i of `long` (k×L, already in sorted order) whose norm is 0 are replaced by unit vectors
 * orthogonal to all other rows: for each, the coordinate vector e_c with the largest component
 * outside the span so far, orthogonalized twice (classical Gram–Schmidt, twice is enough).
 */
function completeBasis(
  long: Float64Array,
  k: number,
  L: number,
  norm: Float64Array,
  order: Int32Array,
): void {
  for (let i = 0; i < k; i++) {
    if (norm[order[i]] > 0) continue;
    let bestC = 0,
      bestR = -1;
    for (let c = 0; c < L; c++) {
      // residual² of e_c after projecting out the accepted rows = 1 − Σ_r long[r][c]²
      let s = 1;
      for (let r = 0; r < k; r++) {
        if (r === i || (norm[order[r]] === 0 && r > i)) continue;
        s -= long[r * L + c] * long[r * L + c];
      }
      if (s > bestR) {
        bestR = s;
        bestC = c;
      }
    }
    const o = i * L;
    for (let c = 0; c < L; c++) long[o + c] = c === bestC ? 1 : 0;
    for (let pass = 0; pass < 2; pass++) {
      for (let r = 0; r < k; r++) {
        if (r === i || (norm[order[r]] === 0 && r > i)) continue;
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
  ws.kernel = 'reference';
  ws.handedOver = false;
  ws.rank = 0;
  ws.hasWarm = false;
}

/**
 * svd()'s workspaces, one per recent shape: a one-shot call reuses the buffers of the last call
 * of its shape instead of allocating a workspace (about 25 typed arrays) each time. At most
 * ONE_SHOT_CACHE_SHAPES shapes are kept (the oldest goes), and none above ONE_SHOT_CACHE_MAX_ENTRIES
 * entries, where the factorization's own cost dwarfs the allocation.
 */
export const ONE_SHOT_CACHE_SHAPES = 8;
export const ONE_SHOT_CACHE_MAX_ENTRIES = 4096;
const _oneShot = new Map<number, SVDWorkspace>();

function oneShotWorkspace(m: number, n: number): SVDWorkspace {
  if (m * n > ONE_SHOT_CACHE_MAX_ENTRIES) return new SVDWorkspace();
  const key = m * 65536 + n;
  let ws = _oneShot.get(key);
  if (ws === undefined) {
    if (_oneShot.size >= ONE_SHOT_CACHE_SHAPES)
      _oneShot.delete(_oneShot.keys().next().value as number);
    ws = new SVDWorkspace();
    _oneShot.set(key, ws);
  }
  ws.hasWarm = false; // a one-shot call never starts from another call's factor
  return ws;
}

/**
 * svd()'s results are views into blocks of RESULT_BLOCK_BYTES, handed out in turn (a bump
 * allocator): a new ArrayBuffer per call costs more than a small SVD (its backing store lives
 * outside the JS heap, measured 0.3–0.7 µs a call). Each result's arrays are its own; a result that
 * is kept keeps its block alive. A result larger than a quarter block gets a buffer of its own.
 */
export const RESULT_BLOCK_BYTES = 1 << 16;
const _results = { buffer: new ArrayBuffer(RESULT_BLOCK_BYTES), at: 0 };

/** The byte offset in _results.buffer of `bytes` fresh bytes (a new block when this one is full). */
function takeResultBytes(bytes: number): number {
  if (bytes > RESULT_BLOCK_BYTES / 4) {
    _results.buffer = new ArrayBuffer(bytes);
    _results.at = bytes;
    return 0;
  }
  if (_results.at + bytes > _results.buffer.byteLength) {
    _results.buffer = new ArrayBuffer(RESULT_BLOCK_BYTES);
    _results.at = 0;
  }
  const at = _results.at;
  _results.at += bytes;
  return at;
}

/**
 * Thin SVD of a row-major m×n matrix. Returns fresh arrays (U, S, V and offness, see RESULT_BLOCK_BYTES);
 * the working storage is reused between calls of one shape. `warmStart` has no effect here: see
 * svdInto for the hot path and warm starts.
 */
export function svd(a: ArrayLike<number>, m: number, n: number, options?: SVDOptions): SVDResult {
  checkShape(a, m, n);
  const ws = svdInto(oneShotWorkspace(m, n), a, m, n, options);
  const k = ws.k,
    sweeps = ws.sweeps;
  const nu = m * k,
    nv = n * k;
  const at = takeResultBytes(8 * (nu + k + nv + sweeps)),
    buffer = _results.buffer;
  const U = new Float64Array(buffer, at, nu),
    S = new Float64Array(buffer, at + 8 * nu, k);
  const V = new Float64Array(buffer, at + 8 * (nu + k), nv),
    offness = new Float64Array(buffer, at + 8 * (nu + k + nv), sweeps);
  const wU = ws.U,
    wS = ws.S,
    wV = ws.V,
    wo = ws.offnessBuffer;
  for (let i = 0; i < nu; i++) U[i] = wU[i];
  for (let i = 0; i < k; i++) S[i] = wS[i];
  for (let i = 0; i < nv; i++) V[i] = wV[i];
  for (let i = 0; i < sweeps; i++) offness[i] = wo[i];
  return {
    U,
    S,
    V,
    m,
    n,
    k,
    sweeps,
    offness,
    converged: ws.converged,
    rotations: ws.rotations,
    preconditioned: ws.preconditioned,
    kernel: ws.kernel,
    handedOver: ws.handedOver,
    rank: ws.rank,
  };
}

/**
 * The preconditioner of the SVD (Drmač & Veselić 2008, as in LAPACK dgejsv), and the policy that
 * decides when it runs (as Eigen's JacobiSVD takes a QR preconditioner as a policy).
 *
 * W (k×L, the short-side vectors as rows) is reduced by Householder reflectors with pivoting,
 *     Πᵀ W P = [Lo 0] · Qh      (Lo k×k lower triangular, Qh with orthonormal rows),
 * P sorting the columns by decreasing ∞-norm and Π picking at each step the remaining row of
 * largest norm. Jacobi then runs on the rows of Loᵀ (length k instead of L), whose columns the
 * pivoted LQ leaves nearly orthogonal, so the sweeps are few and short; the long-side vectors are
 * mapped back with Qh. With both P and Π the step is backward stable row- and column-wise, which
 * keeps the relative accuracy of the following sweeps on graded matrices.
 */
import { SAFE_PRODUCT_MIN } from './constants.ts';
import type { SVDWorkspace } from './workspace.ts';

/** The 'auto' policy preconditions when max(m, n) ≥ this times min(m, n) (and k ≠ 6, see below). */
export const PRECONDITION_RATIO = 2.5;

export type PreconditionPolicyName = 'auto' | 'always' | 'never';

export interface PreconditionPolicy {
  readonly name: PreconditionPolicyName;
  /** Whether to run the LQ step on a k×L problem (k = min(m, n), L = max(m, n)). */
  applies(k: number, L: number): boolean;
}

/**
 * The policies. 'auto' (the default) runs the LQ step where it saves time: when
 * L ≥ PRECONDITION_RATIO·k, except k = 6, where the k = 6 kernel's sweeps on the full rows cost
 * less than the LQ step and the map back at every row length measured (µs per SVD with the LQ step
 * and without, on this project's 2-core machine: snake Jacobians 6×15 5.8 / 3.6, 6×30 10.1 / 5.9,
 * 6×100 25.4 / 15.0, 6×500 114.9 / 67.5; uniform 6×100 25.4 / 17.2, 6×1000 212.6 / 151.3). Every
 * policy keeps the accuracy goals of tests/solver/regression-precondition-wide.test.ts.
 */
export const PRECONDITION_POLICIES: Readonly<Record<PreconditionPolicyName, PreconditionPolicy>> = {
  auto: { name: 'auto', applies: (k, L) => k > 1 && k !== 6 && L >= PRECONDITION_RATIO * k },
  always: { name: 'always', applies: (k) => k > 1 },
  never: { name: 'never', applies: () => false },
};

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
  let s0 = 0,
    s1 = 0,
    s2 = 0,
    s3 = 0,
    c = 0;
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
function sortColumns(
  w: Float64Array,
  k: number,
  L: number,
  perm: Int32Array,
  key: Float64Array,
  tmp: Float64Array,
): void {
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
      const pc = perm[c],
        kc = key[c];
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
 * of Lo, and ws.colPerm[c] the column of W that became column c. Returns false, with ws.w
 * overwritten, when a pivot's squared norm falls below SAFE_PRODUCT_MIN (2⁻⁹⁷⁰: a remaining row
 * so far below the largest entry that its squared norm would lose digits to underflow).
 */
export function lqPivoted(ws: SVDWorkspace, k: number, L: number): boolean {
  const w = ws.w,
    h = ws.house,
    beta = ws.houseBeta,
    piv = ws.piv,
    d = ws.d;
  // P: columns by decreasing ∞-norm. The keys move with the indices, so that the sort compares
  // keys directly (Shell sort with Ciura's gaps; allocation-free).
  const perm = ws.colPerm,
    key = ws.colKey,
    tmp = ws.long;
  for (let c = 0; c < L; c++) {
    key[c] = 0;
    perm[c] = c;
  }
  sortColumns(w, k, L, perm, key, tmp);
  for (let i = 0; i < k; i++) piv[i] = i;
  for (let j = 0; j < k; j++) {
    // Pivot: the remaining row with the largest norm over columns j..L−1 (recomputed at each
    // step: downdated norms pick different pivots and cost the graded cases a digit).
    let best = j,
      bestNorm = -1;
    for (let i = j; i < k; i++) {
      dotInto(w, i * L + j, w, i * L + j, L - j);
      const s = _dot[0];
      d[i] = s;
      if (s > bestNorm) {
        bestNorm = s;
        best = i;
      }
    }
    // Squared norms below SAFE_PRODUCT_MIN may have lost digits to underflow: unless what remains
    // is exactly zero, give up (the caller factors W without the LQ step).
    if (bestNorm < SAFE_PRODUCT_MIN && !remainderIsZero(w, j, k, L)) return false;
    if (best !== j) {
      const oj = j * L,
        ob = best * L;
      for (let c = 0; c < L; c++) {
        const t = w[oj + c];
        w[oj + c] = w[ob + c];
        w[ob + c] = t;
      }
      const t = piv[j];
      piv[j] = piv[best];
      piv[best] = t;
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
  for (let i = 0; i < k; i++)
    for (let c = 0; c < k; c++) tmp2[c * k + i] = c <= i ? w[i * L + c] : 0;
  for (let i = 0; i < k * k; i++) w[i] = tmp2[i];
  return true;
}

/** Whether rows j.. of the k×L block w are exactly zero from column j on. */
function remainderIsZero(w: Float64Array, j: number, k: number, L: number): boolean {
  for (let i = j; i < k; i++) for (let c = j; c < L; c++) if (w[i * L + c] !== 0) return false;
  return true;
}

/** long_i ← P · H_0 H_1 ⋯ H_{k−1} long_i for every row i of `long` (k×L): the map (Qh Pᵀ)ᵀ. */
export function applyQhTranspose(ws: SVDWorkspace, long: Float64Array, k: number, L: number): void {
  const h = ws.house,
    beta = ws.houseBeta,
    perm = ws.colPerm,
    key = ws.colKey;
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

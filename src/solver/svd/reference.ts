/**
 * The reference kernel: the plain one-sided Jacobi sweep (Hestenes 1958), written to be read
 * beside the lecture and LAPACK's dgesvj. Every other kernel (kernels/) is a faster specialisation
 * of this one for one k, tested to agree with it.
 *
 * The k rows w_i of W (length ℓ) are made mutually orthogonal by plane rotations of pairs of rows.
 * When they are, W = Q·B with B's rows orthogonal: σ_i = ‖b_i‖ (see index.ts).
 *
 * One sweep: sort the rows by decreasing norm (de Rijk's pivoting), then visit every pair p < q in
 * row order, (0,1), (0,2), …, (k−2,k−1). For a pair, with α = ‖w_p‖², β = ‖w_q‖², γ = w_pᵀw_q:
 *
 *   cos = |γ| / √(αβ);  rotate only when  cos > tol = √ℓ·ε           (rotationTolerance)
 *   ζ = (β − α) / (2γ),  t = sign(ζ) / (|ζ| + √(1 + ζ²)),  c = 1/√(1 + t²),  s = c·t
 *   w_p ← c·w_p − s·w_q,   w_q ← s·w_p + c·w_q          (this zeroes γ: w_pᵀw_q = 0 after)
 *   α ← α − tγ,   β ← β + tγ                              (the new squared norms, without a pass)
 *
 * Stopping rule: stop after the first sweep that rotates no pair, i.e. when
 *   max_{p<q} |w_pᵀw_q| / (‖w_p‖‖w_q‖) ≤ √ℓ·ε,
 * or after MAX_SWEEPS sweeps (then not converged). The largest cosine of each sweep is recorded.
 *
 * Range: each row is kept as w_i = 2^(e_i) · ŵ_i with ‖ŵ_i‖² in [ROW_NORM2_MIN, ROW_NORM2_MAX], and
 * the rotation is computed from the scaled rows, so that nothing under- or overflows whatever the
 * norms of the rows: the exponents absorb the range. A row whose entries all fall below the
 * smallest subnormal, 2⁻¹⁰⁷⁴ (in the units of the input), is set to zero: its σ is not a double.
 *
 * Collapse: a row whose norm falls below 2⁻¹⁶⁰ of the largest it has had is set to zero
 * (COLLAPSE_NORM2_RATIO): it is rounding error, and without the rule an exactly rank-deficient
 * matrix would sweep until that error underflows.
 */
import { EPS } from '../linalg.ts';
import {
  BIG_ZETA,
  COLLAPSE_NORM2_LOG2,
  MAX_SWEEPS,
  MIN_SUBNORMAL_EXPONENT,
  NORM_RECOMPUTE_RATIO,
  ROW_NORM2_MAX,
  ROW_NORM2_MIN,
  exponentAt,
} from './constants.ts';
import type { SVDWorkspace } from './workspace.ts';

/**
 * Run reference sweeps on the k rows (length ell) of ws.w, accumulating the rotations into
 * qt = Qᵀ, from sweep number ws.sweeps on (a kernel may have run the first sweeps). Row i of
 * ws.w stands for 2^(ws.rowExp[i]) times itself on entry (in the units of ws.scaleExp). On return
 * ws.w holds the rows ŵ_i, ws.rowExp their exponents (row i = 2^rowExp[i] · ŵ_i in the prescaled
 * units), and ws.sweeps, ws.rotations, ws.converged, ws.offnessBuffer the diagnostics.
 */
export function referenceSweeps(ws: SVDWorkspace, k: number, ell: number): void {
  const w = ws.w,
    n = ws.d,
    e = ws.rowExp,
    off = ws.offnessBuffer;
  const tol = Math.sqrt(ell) * EPS; // rotationTolerance(ell)
  // rows arrive with exponents (0 after a common prescale or a kernel); normalize each, and start
  // its high-water mark (a kernel hands its marks over, in the same units)
  const highLog = ws.highLog,
    high = ws.high;
  for (let i = 0; i < k; i++) {
    rescaleRow(ws, i, ell);
    // log₂ ‖w_i‖² (−∞ for a zero row), and a kernel's mark (log₂ 0 = −∞ when it has none). Both
    // are read on every call: a load on a branch that runs only after a hand-over compiles
    // without type feedback, and deoptimizes this function when it comes.
    const key = 2 * e[i] + Math.log2(n[i]),
      mark = Math.log2(high[i]);
    highLog[i] = ws.handedOver && mark > key ? mark : key;
  }
  let sweep = ws.sweeps,
    rotations = ws.rotations,
    converged = false;
  for (; sweep < MAX_SWEEPS; sweep++) {
    sortRowsByNorm(ws, k, ell);
    let maxCos = 0,
      rotated = 0;
    for (let p = 0; p < k - 1; p++) {
      for (let q = p + 1; q < k; q++) {
        if (n[p] === 0 || n[q] === 0) continue; // a zero row is orthogonal to every row
        // cos = |γ| / √(αβ), formed on the scaled rows: the exponents cancel
        let g = 0;
        const op = p * ell,
          oq = q * ell;
        for (let c = 0; c < ell; c++) g += w[op + c] * w[oq + c];
        const cos = Math.abs(g) / Math.sqrt(n[p] * n[q]);
        if (cos > maxCos) maxCos = cos;
        if (cos <= tol) continue;
        _gamma[0] = g;
        rotatePair(ws, p, q, ell, k);
        rotated++;
      }
    }
    off[sweep] = maxCos;
    rotations += rotated;
    if (rotated === 0) {
      converged = true;
      sweep++;
      break;
    }
  }
  ws.sweeps = sweep;
  ws.rotations = rotations;
  ws.converged = converged;
}

/**
 * The 2×2 rotation of rows p and q of W, in the rows' scaled form. Let x be the row with the
 * smaller exponent and y the other, δ = e_y − e_x ≥ 0, ρ = 4^(−δ) (rotating (p, q) or (q, p) is the
 * same map: swapping the rows flips the signs of ζ, t and s together). With α = 4^(e_x)·n_x,
 * β = 4^(e_y)·n_y, γ = 2^(e_x+e_y)·ĝ (n = ‖ŵ‖², ĝ = ŵ_xᵀŵ_y), the formulas of the header become
 *
 *   ζ·2^(−δ) = (n_y − ρ·n_x) / (2ĝ) =: ζ',    τ := t·2^δ = sign(ζ') / (|ζ'| + √(ρ + ζ'²))
 *   ŵ_x ← c·(ŵ_x − τ·ŵ_y),   ŵ_y ← c·(τρ·ŵ_x + ŵ_y)     (w_x ← c·w_x − s·w_y, w_y ← s·w_x + c·w_y)
 *   n_x ← n_x − τ·ĝ,         n_y ← n_y + τρ·ĝ          (α ← α − tγ, β ← β + tγ)
 *
 * where every quantity is of the order of the scaled rows (τ is, when row x is the short one, the
 * Gram–Schmidt coefficient ĝ/n_y), and t = τ·2^(−δ) may underflow harmlessly. Qᵀ's rows rotate by
 * the true c and s = c·t. (ĝ comes in _gamma[0]: a double argument of a call that is not inlined
 * would be boxed.)
 */
function rotatePair(ws: SVDWorkspace, p: number, q: number, ell: number, k: number): void {
  const w = ws.w,
    qt = ws.q,
    n = ws.d,
    e = ws.rowExp,
    g = _gamma[0];
  const swap = e[p] > e[q];
  const x = swap ? q : p,
    y = swap ? p : q;
  const delta = e[y] - e[x];
  const rho = 2 ** (-2 * delta); // exact; 0 when it underflows
  const zeta = (n[y] - rho * n[x]) / (2 * g),
    az = Math.abs(zeta);
  // beyond BIG_ZETA, √(ρ + ζ'²) rounds to |ζ'| (ρ ≤ 1), and ζ'² could overflow
  const tau = (zeta >= 0 ? 1 : -1) / (az > BIG_ZETA ? 2 * az : az + Math.sqrt(rho + zeta * zeta));
  const t = tau * 2 ** -delta;
  const c = 1 / Math.sqrt(1 + t * t);
  const tr = tau * rho;
  const ox = x * ell,
    oy = y * ell;
  for (let j = 0; j < ell; j++) {
    const xv = w[ox + j],
      yv = w[oy + j];
    w[ox + j] = c * (xv - tau * yv);
    w[oy + j] = c * (tr * xv + yv);
  }
  const qx = x * k,
    qy = y * k;
  for (let j = 0; j < k; j++) {
    const xv = qt[qx + j],
      yv = qt[qy + j];
    qt[qx + j] = c * (xv - t * yv);
    qt[qy + j] = c * (t * xv + yv);
  }
  const nx = n[x],
    ny = n[y];
  n[x] = nx - tau * g;
  n[y] = ny + tr * g;
  // recompute where the update cancels
  if (!(n[x] > nx * NORM_RECOMPUTE_RATIO)) setSquaredNorm(ws, x, ell);
  if (!(n[y] > ny * NORM_RECOMPUTE_RATIO)) setSquaredNorm(ws, y, ell);
  settleRow(ws, x, ell);
  settleRow(ws, y, ell);
}

/**
 * After a rotation: rescale row i if ‖ŵ_i‖² left [ROW_NORM2_MIN, ROW_NORM2_MAX]; set it to zero if
 * it collapsed below COLLAPSE_NORM2_RATIO of its high-water mark; else raise the mark.
 */
function settleRow(ws: SVDWorkspace, i: number, ell: number): void {
  const n = ws.d;
  if (!(n[i] >= ROW_NORM2_MIN && n[i] <= ROW_NORM2_MAX)) rescaleRow(ws, i, ell);
  if (n[i] === 0) return;
  const key = 2 * ws.rowExp[i] + Math.log2(n[i]); // log₂ ‖w_i‖² (n_i > 0 here)
  if (key < ws.highLog[i] + COLLAPSE_NORM2_LOG2) {
    const o = i * ell;
    for (let j = 0; j < ell; j++) ws.w[o + j] = 0;
    n[i] = 0;
    return;
  }
  if (key > ws.highLog[i]) ws.highLog[i] = key;
}

/**
 * ŵ_i ← ŵ_i · 2^(−s), e_i ← e_i + s, with s the exponent of max_j |ŵ_ij|: the largest entry then
 * lies in [1, 2) and ‖ŵ_i‖² in [1, 4ℓ). A row whose largest entry is below 2⁻¹⁰⁷⁴ in the input's
 * units (2^(e_i + scaleExp) · max |ŵ_ij|) becomes exactly zero.
 */
function rescaleRow(ws: SVDWorkspace, i: number, ell: number): void {
  const w = ws.w,
    o = i * ell;
  let big = 0,
    jb = 0;
  for (let j = 0; j < ell; j++) {
    const a = Math.abs(w[o + j]);
    if (a > big) {
      big = a;
      jb = j;
    }
  }
  if (big === 0) {
    ws.d[i] = 0;
    return;
  }
  const s = exponentAt(w, o + jb);
  if (ws.rowExp[i] + s + ws.scaleExp < MIN_SUBNORMAL_EXPONENT) {
    for (let j = 0; j < ell; j++) w[o + j] = 0;
    ws.d[i] = 0;
    return;
  }
  if (s !== 0) {
    // w_i · 2^(−s) in two exact factors: a subnormal row has s down to −1074, and 2^1074 alone
    // is Infinity (0 · Infinity = NaN: a warm start's near-zero row gave σ = NaN, issue 20)
    const h = -s >> 1,
      f1 = 2 ** h,
      f2 = 2 ** (-s - h);
    for (let j = 0; j < ell; j++) w[o + j] = w[o + j] * f1 * f2;
    ws.rowExp[i] += s;
  }
  setSquaredNorm(ws, i, ell);
}

/** ws.d[i] ← ‖ŵ_i‖². */
function setSquaredNorm(ws: SVDWorkspace, i: number, ell: number): void {
  const w = ws.w,
    o = i * ell;
  let s = 0;
  for (let j = 0; j < ell; j++) s += w[o + j] * w[o + j];
  ws.d[i] = s;
}

/** rotatePair's ĝ (module-level scratch, as three.js keeps its `_v` objects). */
const _gamma = /*@__PURE__*/ new Float64Array(1);

/**
 * de Rijk's pivoting: at the start of each sweep the rows are put in order of decreasing norm
 * ‖w_i‖ = 2^(e_i)·√n_i, compared as log₂‖w_i‖² = 2e_i + log₂ n_i (zero rows last). (dgesvj moves
 * the largest of rows p..k−1 to p before the pairs of each row p; sorting once per sweep gives the
 * same order at the sweep's start and lets the k = 3 kernel follow this kernel exactly.) Selection
 * sort, swapping the rows of w and Qᵀ.
 */
function sortRowsByNorm(ws: SVDWorkspace, k: number, ell: number): void {
  const w = ws.w,
    qt = ws.q,
    n = ws.d,
    e = ws.rowExp,
    highLog = ws.highLog;
  for (let i = 0; i < k - 1; i++) {
    let b = i,
      kb = n[i] === 0 ? -Infinity : 2 * e[i] + Math.log2(n[i]);
    for (let j = i + 1; j < k; j++) {
      const kj = n[j] === 0 ? -Infinity : 2 * e[j] + Math.log2(n[j]);
      if (kj > kb) {
        b = j;
        kb = kj;
      }
    }
    if (b === i) continue;
    const tn = n[i];
    n[i] = n[b];
    n[b] = tn;
    const te = e[i];
    e[i] = e[b];
    e[b] = te;
    const th = highLog[i];
    highLog[i] = highLog[b];
    highLog[b] = th;
    const oi = i * ell,
      ob = b * ell;
    for (let c = 0; c < ell; c++) {
      const t = w[oi + c];
      w[oi + c] = w[ob + c];
      w[ob + c] = t;
    }
    const qi = i * k,
      qb = b * k;
    for (let c = 0; c < k; c++) {
      const t = qt[qi + c];
      qt[qi + c] = qt[qb + c];
      qt[qb + c] = t;
    }
  }
}

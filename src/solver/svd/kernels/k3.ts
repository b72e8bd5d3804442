/**
 * The k = 3 kernel (the position rows of an IK Jacobian, and every 3×n or n×3 matrix): the
 * reference kernel's sweeps (reference.ts) for k = 3, specialised. The same pairs in the same order
 * after the same de Rijk sort, the same rotation, stopping rule and diagnostics; tested to agree
 * with the reference (tests/solver/svd-kernels.test.ts).
 *
 * It runs on rows whose largest entry is at most 2¹⁰⁰ (prescaled when needed), with squared norms
 * formed directly, and only while every nonzero squared row norm is at least KERNEL_MIN_NORM2 (see
 * constants.ts); when a sweep leaves a row below it, the kernel returns false and the reference
 * kernel continues from the current rows and rotations.
 */
import { EPS } from '../../linalg.ts';
import {
  BIG_ZETA,
  COLLAPSE_NORM2_RATIO,
  KERNEL_MIN_NORM2,
  MAX_SWEEPS,
  NORM_RECOMPUTE_RATIO,
  SAFE_PRODUCT_MIN,
} from '../constants.ts';
import type { SVDWorkspace } from '../workspace.ts';
import { INDEX_MASK } from './indexMask.ts';
import { isZeroRow } from './zeroRow.ts';

/**
 * The sweeps for k = 3 (the position rows of an IK Jacobian): the same cyclic sweeps, pairs
 * (0,1), (0,2), (1,2) after de Rijk's sort, same rotations, same stopping rule, same
 * diagnostics. The rows stay in place in w; the sort permutes the locals that name them (the
 * row of rank i, its cached norm, its row of Qᵀ, all in locals). Each rotation's pass over the
 * two rows also reads the third and accumulates the Gram entry γ the next pair needs: (0,1)
 * gives γ₀₂, (0,2) gives γ₁₂, (1,2) gives the next sweep's γ₀₁ (used when the sort keeps the
 * order), so a pair costs one pass instead of a dot product and a pass. The rotation is
 * applied as c·(x − t·y), c·(t·x + y), with c = √((|D| + ρ)/(2ρ)) as in jacobiSweeps6: the pass
 * can start once t is known, while c is still being computed.
 */
export function jacobiSweeps3(ws: SVDWorkspace, ellIn: number): boolean {
  const w = ws.w,
    qt = ws.q,
    d = ws.d,
    high = ws.high;
  const ell = ellIn & INDEX_MASK;
  const tol2 = ell * EPS * EPS;
  const off = ws.offnessBuffer;
  // rank i: physical row p_i of w, its cached squared norm n_i, its row (qa_i, qb_i, qc_i) of Qᵀ
  let p0 = 0,
    p1 = 1,
    p2 = 2;
  let qa0 = qt[0],
    qb0 = qt[1],
    qc0 = qt[2],
    qa1 = qt[3],
    qb1 = qt[4],
    qc1 = qt[5],
    qa2 = qt[6],
    qb2 = qt[7],
    qc2 = qt[8];
  let n0 = 0,
    n1 = 0,
    n2 = 0;
  {
    const o1 = ell,
      o2 = (2 * ell) & INDEX_MASK;
    for (let j = 0; j < ell; j++) {
      const a = w[j],
        b = w[o1 + j],
        e = w[o2 + j];
      n0 += a * a;
      n1 += b * b;
      n2 += e * e;
    }
  }
  high[0] = n0;
  high[1] = n1;
  high[2] = n2;
  // entry: every row exactly zero or of squared norm ≥ KERNEL_MIN_NORM2, else the reference runs
  if (
    (n0 < KERNEL_MIN_NORM2 && !isZeroRow(w, 0, ell)) ||
    (n1 < KERNEL_MIN_NORM2 && !isZeroRow(w, ell, ell)) ||
    (n2 < KERNEL_MIN_NORM2 && !isZeroRow(w, 2 * ell, ell))
  ) {
    ws.sweeps = 0;
    ws.rotations = 0;
    ws.converged = false;
    return false;
  }
  // γ₀₁ of the current ranking, valid when haveGamma
  let g01 = 0,
    haveGamma = false;
  // the rotation of the pair at hand: set at the start of each pair, before any use
  let c: number, t: number, f: boolean;
  let sweeps = 0,
    rotations = 0,
    converged = false,
    low = false;
  for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    // de Rijk's sort of the three rows by decreasing norm (swapping what names them)
    for (let pass = 0; pass < 2; pass++) {
      if (n1 > n0) {
        const i = p0;
        p0 = p1;
        p1 = i;
        let x = n0;
        n0 = n1;
        n1 = x;
        x = qa0;
        qa0 = qa1;
        qa1 = x;
        x = qb0;
        qb0 = qb1;
        qb1 = x;
        x = qc0;
        qc0 = qc1;
        qc1 = x;
        haveGamma = false;
      }
      if (n2 > n1) {
        const i = p1;
        p1 = p2;
        p2 = i;
        let x = n1;
        n1 = n2;
        n2 = x;
        x = qa1;
        qa1 = qa2;
        qa2 = x;
        x = qb1;
        qb1 = qb2;
        qb2 = x;
        x = qc1;
        qc1 = qc2;
        qc2 = x;
        haveGamma = false;
      }
    }
    const o0 = (p0 * ell) & INDEX_MASK,
      o1 = (p1 * ell) & INDEX_MASK,
      o2 = (p2 * ell) & INDEX_MASK;
    if (!haveGamma) {
      g01 = 0;
      for (let j = 0; j < ell; j++) g01 += w[o0 + j] * w[o1 + j];
    }
    let maxCos2 = 0,
      rotated = 0;
    // pair (0,1), rotated when its cosine exceeds tol (t and c as in the header above); its pass
    // accumulates γ₀₂
    c = 1;
    t = 0;
    f = false;
    if (n0 !== 0 && n1 !== 0) {
      const ab = n0 * n1;
      const cos2 =
        ab > SAFE_PRODUCT_MIN ? (g01 * g01) / ab : (g01 / Math.sqrt(n0)) * (g01 / Math.sqrt(n1));
      if (cos2 > maxCos2) maxCos2 = cos2;
      if (cos2 > tol2) {
        const D = n1 - n0;
        const r2 = D * D + 4 * g01 * g01;
        if (r2 > SAFE_PRODUCT_MIN) {
          const rho = Math.sqrt(r2),
            u = Math.abs(D) + rho;
          t = (D >= 0 ? 2 * g01 : -2 * g01) / u;
          c = Math.sqrt(u / (2 * rho));
        } else {
          const zeta = D / (2 * g01),
            az = Math.abs(zeta);
          t = (zeta >= 0 ? 1 : -1) / (az > BIG_ZETA ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
          c = 1 / Math.sqrt(1 + t * t);
        }
        f = true;
      }
    }
    let g02 = 0;
    if (f) {
      for (let j = 0; j < ell; j++) {
        const x0 = w[o0 + j],
          x1 = w[o1 + j],
          y0 = c * (x0 - t * x1);
        w[o0 + j] = y0;
        w[o1 + j] = c * (t * x0 + x1);
        g02 += y0 * w[o2 + j];
      }
      // the same rotation on the two rows of Qᵀ
      {
        let x = qa0,
          y = qa1;
        qa0 = c * (x - t * y);
        qa1 = c * (t * x + y);
        x = qb0;
        y = qb1;
        qb0 = c * (x - t * y);
        qb1 = c * (t * x + y);
        x = qc0;
        y = qc1;
        qc0 = c * (x - t * y);
        qc1 = c * (t * x + y);
      }
      // α ← α − tγ, β ← β + tγ, recomputed where the update cancels
      {
        const alpha = n0,
          beta = n1;
        n0 = alpha - t * g01;
        n1 = beta + t * g01;
        if (!(n0 > alpha * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o0 + j] * w[o0 + j];
          // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
          if (x < high[p0] * COLLAPSE_NORM2_RATIO) {
            for (let j = 0; j < ell; j++) w[o0 + j] = 0;
            x = 0;
          } else if (x < KERNEL_MIN_NORM2) low = true;
          n0 = x;
        }
        if (!(n1 > beta * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o1 + j] * w[o1 + j];
          // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
          if (x < high[p1] * COLLAPSE_NORM2_RATIO) {
            for (let j = 0; j < ell; j++) w[o1 + j] = 0;
            x = 0;
          } else if (x < KERNEL_MIN_NORM2) low = true;
          n1 = x;
        }
        rotated++;
      }
    } else for (let j = 0; j < ell; j++) g02 += w[o0 + j] * w[o2 + j];
    // pair (0,2); its pass accumulates γ₁₂
    c = 1;
    t = 0;
    f = false;
    if (n0 !== 0 && n2 !== 0) {
      const ab = n0 * n2;
      const cos2 =
        ab > SAFE_PRODUCT_MIN ? (g02 * g02) / ab : (g02 / Math.sqrt(n0)) * (g02 / Math.sqrt(n2));
      if (cos2 > maxCos2) maxCos2 = cos2;
      if (cos2 > tol2) {
        const D = n2 - n0;
        const r2 = D * D + 4 * g02 * g02;
        if (r2 > SAFE_PRODUCT_MIN) {
          const rho = Math.sqrt(r2),
            u = Math.abs(D) + rho;
          t = (D >= 0 ? 2 * g02 : -2 * g02) / u;
          c = Math.sqrt(u / (2 * rho));
        } else {
          const zeta = D / (2 * g02),
            az = Math.abs(zeta);
          t = (zeta >= 0 ? 1 : -1) / (az > BIG_ZETA ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
          c = 1 / Math.sqrt(1 + t * t);
        }
        f = true;
      }
    }
    let g12 = 0;
    if (f) {
      for (let j = 0; j < ell; j++) {
        const x0 = w[o0 + j],
          x2 = w[o2 + j],
          y2 = c * (t * x0 + x2);
        w[o0 + j] = c * (x0 - t * x2);
        w[o2 + j] = y2;
        g12 += w[o1 + j] * y2;
      }
      // the same rotation on the two rows of Qᵀ
      {
        let x = qa0,
          y = qa2;
        qa0 = c * (x - t * y);
        qa2 = c * (t * x + y);
        x = qb0;
        y = qb2;
        qb0 = c * (x - t * y);
        qb2 = c * (t * x + y);
        x = qc0;
        y = qc2;
        qc0 = c * (x - t * y);
        qc2 = c * (t * x + y);
      }
      // α ← α − tγ, β ← β + tγ, recomputed where the update cancels
      {
        const alpha = n0,
          beta = n2;
        n0 = alpha - t * g02;
        n2 = beta + t * g02;
        if (!(n0 > alpha * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o0 + j] * w[o0 + j];
          // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
          if (x < high[p0] * COLLAPSE_NORM2_RATIO) {
            for (let j = 0; j < ell; j++) w[o0 + j] = 0;
            x = 0;
          } else if (x < KERNEL_MIN_NORM2) low = true;
          n0 = x;
        }
        if (!(n2 > beta * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o2 + j] * w[o2 + j];
          // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
          if (x < high[p2] * COLLAPSE_NORM2_RATIO) {
            for (let j = 0; j < ell; j++) w[o2 + j] = 0;
            x = 0;
          } else if (x < KERNEL_MIN_NORM2) low = true;
          n2 = x;
        }
        rotated++;
      }
    } else for (let j = 0; j < ell; j++) g12 += w[o1 + j] * w[o2 + j];
    // pair (1,2); its pass accumulates the next sweep's γ₀₁
    c = 1;
    t = 0;
    f = false;
    if (n1 !== 0 && n2 !== 0) {
      const ab = n1 * n2;
      const cos2 =
        ab > SAFE_PRODUCT_MIN ? (g12 * g12) / ab : (g12 / Math.sqrt(n1)) * (g12 / Math.sqrt(n2));
      if (cos2 > maxCos2) maxCos2 = cos2;
      if (cos2 > tol2) {
        const D = n2 - n1;
        const r2 = D * D + 4 * g12 * g12;
        if (r2 > SAFE_PRODUCT_MIN) {
          const rho = Math.sqrt(r2),
            u = Math.abs(D) + rho;
          t = (D >= 0 ? 2 * g12 : -2 * g12) / u;
          c = Math.sqrt(u / (2 * rho));
        } else {
          const zeta = D / (2 * g12),
            az = Math.abs(zeta);
          t = (zeta >= 0 ? 1 : -1) / (az > BIG_ZETA ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
          c = 1 / Math.sqrt(1 + t * t);
        }
        f = true;
      }
    }
    g01 = 0;
    if (f) {
      for (let j = 0; j < ell; j++) {
        const x1 = w[o1 + j],
          x2 = w[o2 + j],
          y1 = c * (x1 - t * x2);
        w[o1 + j] = y1;
        w[o2 + j] = c * (t * x1 + x2);
        g01 += w[o0 + j] * y1;
      }
      // the same rotation on the two rows of Qᵀ
      {
        let x = qa1,
          y = qa2;
        qa1 = c * (x - t * y);
        qa2 = c * (t * x + y);
        x = qb1;
        y = qb2;
        qb1 = c * (x - t * y);
        qb2 = c * (t * x + y);
        x = qc1;
        y = qc2;
        qc1 = c * (x - t * y);
        qc2 = c * (t * x + y);
      }
      // α ← α − tγ, β ← β + tγ, recomputed where the update cancels
      {
        const alpha = n1,
          beta = n2;
        n1 = alpha - t * g12;
        n2 = beta + t * g12;
        if (!(n1 > alpha * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o1 + j] * w[o1 + j];
          // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
          if (x < high[p1] * COLLAPSE_NORM2_RATIO) {
            for (let j = 0; j < ell; j++) w[o1 + j] = 0;
            x = 0;
          } else if (x < KERNEL_MIN_NORM2) low = true;
          n1 = x;
        }
        if (!(n2 > beta * NORM_RECOMPUTE_RATIO)) {
          let x = 0;
          for (let j = 0; j < ell; j++) x += w[o2 + j] * w[o2 + j];
          // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
          if (x < high[p2] * COLLAPSE_NORM2_RATIO) {
            for (let j = 0; j < ell; j++) w[o2 + j] = 0;
            x = 0;
          } else if (x < KERNEL_MIN_NORM2) low = true;
          n2 = x;
        }
        rotated++;
      }
    } else for (let j = 0; j < ell; j++) g01 += w[o0 + j] * w[o1 + j];
    haveGamma = true;
    off[sweep] = Math.sqrt(maxCos2);
    sweeps = sweep + 1;
    rotations += rotated;
    // a row below KERNEL_MIN_NORM2: the reference kernel takes over from here
    if (
      low ||
      (n0 < KERNEL_MIN_NORM2 && n0 !== 0) ||
      (n1 < KERNEL_MIN_NORM2 && n1 !== 0) ||
      (n2 < KERNEL_MIN_NORM2 && n2 !== 0)
    )
      break;
    if (rotated === 0) {
      converged = true;
      break;
    }
  }
  // Qᵀ and the norms back by physical row
  const a0 = 3 * p0,
    a1 = 3 * p1,
    a2 = 3 * p2;
  qt[a0] = qa0;
  qt[a0 + 1] = qb0;
  qt[a0 + 2] = qc0;
  qt[a1] = qa1;
  qt[a1 + 1] = qb1;
  qt[a1 + 2] = qc1;
  qt[a2] = qa2;
  qt[a2 + 1] = qb2;
  qt[a2 + 2] = qc2;
  d[p0] = n0;
  d[p1] = n1;
  d[p2] = n2;
  ws.sweeps = sweeps;
  ws.rotations = rotations;
  ws.converged = converged;
  return converged || sweeps === MAX_SWEEPS;
}

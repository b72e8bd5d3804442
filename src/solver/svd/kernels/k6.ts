/**
 * The k = 6 kernel (a full 6×n Jacobian, and every 6×n or n×6 matrix): the reference kernel's
 * sweeps (reference.ts) for k = 6, specialised; the pairs go in round-robin rounds instead of row
 * order, which changes the rounding of the result, not its accuracy (tested to agree with the
 * reference within a few ulps, tests/solver/svd-kernels.test.ts).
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
 * The sweeps for k = 6 (a full 6×n Jacobian; every 6×n or n×6 matrix, on its full rows or, with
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
 * The rotation is the reference kernel's t, with c = 1/√(1+t²) computed as √((|D| + ρ)/(2ρ)),
 * ρ = √(D² + 4γ²) (the same c; t and c are then computed side by side, one dependent division
 * fewer), applied as c·(x − t·y), c·(t·x + y): the pass can start once t is known.
 */
export function jacobiSweeps6(ws: SVDWorkspace, ellIn: number): boolean {
  const w = ws.w,
    qt = ws.q,
    high = ws.high;
  const ell = ellIn & INDEX_MASK;
  const tol2 = ell * EPS * EPS;
  const off = ws.offnessBuffer,
    nrm = ws.round6,
    ring = ws.ring6,
    rank = ws.rank6;
  // nrm[r]: the cached squared norm of row r, between sweeps
  for (let r = 0; r < 6; r++) {
    let a = 0;
    const o = r * ell;
    for (let c = 0; c < ell; c++) a += w[o + c] * w[o + c];
    nrm[r] = a;
    high[r] = a;
    ring[r] = -1;
    rank[r] = r;
  }
  // entry: every row exactly zero or of squared norm ≥ KERNEL_MIN_NORM2, else the reference runs
  for (let r = 0; r < 6; r++) {
    if (nrm[r] < KERNEL_MIN_NORM2 && !isZeroRow(w, r * ell, ell)) {
      ws.sweeps = 0;
      ws.rotations = 0;
      ws.converged = false;
      return false;
    }
  }
  // ring position i: row r_i, its offset o_i in w, its cached squared norm n_i
  let r0 = 0,
    r1 = 0,
    r2 = 0,
    r3 = 0,
    r4 = 0,
    r5 = 0;
  let n0 = 0,
    n1 = 0,
    n2 = 0,
    n3 = 0,
    n4 = 0,
    n5 = 0;
  // γ of the pairs (0,5), (1,4), (2,3)
  let g0 = 0,
    g1 = 0,
    g2 = 0;
  // the previous round's rotations (c, t of each pair), still to be applied to Qᵀ (rows at
  // offsets q0..q5 of qt)
  let qPending = false,
    pc0 = 1,
    pt0 = 0,
    pc1 = 1,
    pt1 = 0,
    pc2 = 1,
    pt2 = 0;
  let q0 = 0,
    q1 = 0,
    q2 = 0,
    q3 = 0,
    q4 = 0,
    q5 = 0;
  let sweeps = 0,
    rotations = 0,
    converged = false,
    low = false;
  for (let sweep = 0; sweep < MAX_SWEEPS; sweep++) {
    if (sweep > 0) {
      nrm[r0] = n0;
      nrm[r1] = n1;
      nrm[r2] = n2;
      nrm[r3] = n3;
      nrm[r4] = n4;
      nrm[r5] = n5;
    }
    // de Rijk's pivoting: rank the rows by decreasing norm, place them. (Insertion sort from the
    // previous sweep's ranking, which is usually still in order.)
    for (let i = 1; i < 6; i++) {
      const ri = rank[i],
        ni = nrm[ri];
      let j = i - 1;
      while (j >= 0 && nrm[rank[j]] < ni) {
        rank[j + 1] = rank[j];
        j--;
      }
      rank[j + 1] = ri;
    }
    let moved = false;
    for (let i = 0; i < 6; i++) {
      const pos = RING_POSITION_OF_RANK[i];
      if (ring[pos] !== rank[i]) {
        ring[pos] = rank[i];
        moved = true;
      }
    }
    r0 = ring[0];
    r1 = ring[1];
    r2 = ring[2];
    r3 = ring[3];
    r4 = ring[4];
    r5 = ring[5];
    n0 = nrm[r0];
    n1 = nrm[r1];
    n2 = nrm[r2];
    n3 = nrm[r3];
    n4 = nrm[r4];
    n5 = nrm[r5];
    if (moved) {
      const o0 = (r0 * ell) & INDEX_MASK,
        o1 = (r1 * ell) & INDEX_MASK,
        o2 = (r2 * ell) & INDEX_MASK;
      const o3 = (r3 * ell) & INDEX_MASK,
        o4 = (r4 * ell) & INDEX_MASK,
        o5 = (r5 * ell) & INDEX_MASK;
      g0 = 0;
      g1 = 0;
      g2 = 0;
      for (let c = 0; c < ell; c++) {
        g0 += w[o0 + c] * w[o5 + c];
        g1 += w[o1 + c] * w[o4 + c];
        g2 += w[o2 + c] * w[o3 + c];
      }
    }
    let maxCos2 = 0,
      rotated = 0;
    for (let round = 0; round < 5; round++) {
      // 1. The three rotations of the round, from α, β (cached norms) and γ.
      let c0 = 1,
        t0 = 0,
        f0 = false;
      if (n0 !== 0 && n5 !== 0) {
        const ab = n0 * n5;
        const cos2 =
          ab > SAFE_PRODUCT_MIN ? (g0 * g0) / ab : (g0 / Math.sqrt(n0)) * (g0 / Math.sqrt(n5));
        if (cos2 > maxCos2) maxCos2 = cos2;
        if (cos2 > tol2) {
          const D = n5 - n0;
          const r2 = D * D + 4 * g0 * g0;
          if (r2 > SAFE_PRODUCT_MIN) {
            const rho = Math.sqrt(r2),
              u = Math.abs(D) + rho;
            t0 = (D >= 0 ? 2 * g0 : -2 * g0) / u;
            c0 = Math.sqrt(u / (2 * rho));
          } else {
            const zeta = D / (2 * g0),
              az = Math.abs(zeta);
            t0 = (zeta >= 0 ? 1 : -1) / (az > BIG_ZETA ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
            c0 = 1 / Math.sqrt(1 + t0 * t0);
          }
          f0 = true;
        }
      }
      let c1 = 1,
        t1 = 0,
        f1 = false;
      if (n1 !== 0 && n4 !== 0) {
        const ab = n1 * n4;
        const cos2 =
          ab > SAFE_PRODUCT_MIN ? (g1 * g1) / ab : (g1 / Math.sqrt(n1)) * (g1 / Math.sqrt(n4));
        if (cos2 > maxCos2) maxCos2 = cos2;
        if (cos2 > tol2) {
          const D = n4 - n1;
          const r2 = D * D + 4 * g1 * g1;
          if (r2 > SAFE_PRODUCT_MIN) {
            const rho = Math.sqrt(r2),
              u = Math.abs(D) + rho;
            t1 = (D >= 0 ? 2 * g1 : -2 * g1) / u;
            c1 = Math.sqrt(u / (2 * rho));
          } else {
            const zeta = D / (2 * g1),
              az = Math.abs(zeta);
            t1 = (zeta >= 0 ? 1 : -1) / (az > BIG_ZETA ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
            c1 = 1 / Math.sqrt(1 + t1 * t1);
          }
          f1 = true;
        }
      }
      let c2 = 1,
        t2 = 0,
        f2 = false;
      if (n2 !== 0 && n3 !== 0) {
        const ab = n2 * n3;
        const cos2 =
          ab > SAFE_PRODUCT_MIN ? (g2 * g2) / ab : (g2 / Math.sqrt(n2)) * (g2 / Math.sqrt(n3));
        if (cos2 > maxCos2) maxCos2 = cos2;
        if (cos2 > tol2) {
          const D = n3 - n2;
          const r2 = D * D + 4 * g2 * g2;
          if (r2 > SAFE_PRODUCT_MIN) {
            const rho = Math.sqrt(r2),
              u = Math.abs(D) + rho;
            t2 = (D >= 0 ? 2 * g2 : -2 * g2) / u;
            c2 = Math.sqrt(u / (2 * rho));
          } else {
            const zeta = D / (2 * g2),
              az = Math.abs(zeta);
            t2 = (zeta >= 0 ? 1 : -1) / (az > BIG_ZETA ? 2 * az : az + Math.sqrt(1 + zeta * zeta));
            c2 = 1 / Math.sqrt(1 + t2 * t2);
          }
          f2 = true;
        }
      }
      // 2. The previous round's rotations of Qᵀ.
      if (qPending) {
        for (let c = 0; c < 6; c++) {
          const x0 = qt[q0 + c],
            x1 = qt[q1 + c],
            x2 = qt[q2 + c],
            x3 = qt[q3 + c],
            x4 = qt[q4 + c],
            x5 = qt[q5 + c];
          qt[q0 + c] = pc0 * (x0 - pt0 * x5);
          qt[q5 + c] = pc0 * (pt0 * x0 + x5);
          qt[q1 + c] = pc1 * (x1 - pt1 * x4);
          qt[q4 + c] = pc1 * (pt1 * x1 + x4);
          qt[q2 + c] = pc2 * (x2 - pt2 * x3);
          qt[q3 + c] = pc2 * (pt2 * x2 + x3);
        }
        qPending = false;
      }
      // 3. One pass over the columns of W: rotate, write back, accumulate the next round's γ.
      const o0 = (r0 * ell) & INDEX_MASK,
        o1 = (r1 * ell) & INDEX_MASK,
        o2 = (r2 * ell) & INDEX_MASK;
      const o3 = (r3 * ell) & INDEX_MASK,
        o4 = (r4 * ell) & INDEX_MASK,
        o5 = (r5 * ell) & INDEX_MASK;
      let h0 = 0,
        h1 = 0,
        h2 = 0;
      if (!(f0 || f1 || f2)) {
        for (let c = 0; c < ell; c++) {
          h0 += w[o0 + c] * w[o4 + c];
          h1 += w[o5 + c] * w[o3 + c];
          h2 += w[o1 + c] * w[o2 + c];
        }
      } else {
        for (let c = 0; c < ell; c++) {
          const x0 = w[o0 + c],
            x1 = w[o1 + c],
            x2 = w[o2 + c],
            x3 = w[o3 + c],
            x4 = w[o4 + c],
            x5 = w[o5 + c];
          const y0 = c0 * (x0 - t0 * x5),
            y5 = c0 * (t0 * x0 + x5);
          const y1 = c1 * (x1 - t1 * x4),
            y4 = c1 * (t1 * x1 + x4);
          const y2 = c2 * (x2 - t2 * x3),
            y3 = c2 * (t2 * x2 + x3);
          w[o0 + c] = y0;
          w[o1 + c] = y1;
          w[o2 + c] = y2;
          w[o3 + c] = y3;
          w[o4 + c] = y4;
          w[o5 + c] = y5;
          h0 += y0 * y4;
          h1 += y5 * y3;
          h2 += y1 * y2;
        }
        // α ← α − tγ, β ← β + tγ, recomputed where the update cancels.
        if (f0) {
          const alpha = n0,
            beta = n5;
          n0 = alpha - t0 * g0;
          n5 = beta + t0 * g0;
          if (!(n0 > alpha * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o0 + c] * w[o0 + c];
            // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
            if (x < high[r0] * COLLAPSE_NORM2_RATIO) {
              for (let c = 0; c < ell; c++) w[o0 + c] = 0;
              x = 0;
            } else if (x < KERNEL_MIN_NORM2) low = true;
            n0 = x;
          }
          if (!(n5 > beta * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o5 + c] * w[o5 + c];
            // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
            if (x < high[r5] * COLLAPSE_NORM2_RATIO) {
              for (let c = 0; c < ell; c++) w[o5 + c] = 0;
              x = 0;
            } else if (x < KERNEL_MIN_NORM2) low = true;
            n5 = x;
          }
          rotated++;
        }
        if (f1) {
          const alpha = n1,
            beta = n4;
          n1 = alpha - t1 * g1;
          n4 = beta + t1 * g1;
          if (!(n1 > alpha * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o1 + c] * w[o1 + c];
            // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
            if (x < high[r1] * COLLAPSE_NORM2_RATIO) {
              for (let c = 0; c < ell; c++) w[o1 + c] = 0;
              x = 0;
            } else if (x < KERNEL_MIN_NORM2) low = true;
            n1 = x;
          }
          if (!(n4 > beta * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o4 + c] * w[o4 + c];
            // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
            if (x < high[r4] * COLLAPSE_NORM2_RATIO) {
              for (let c = 0; c < ell; c++) w[o4 + c] = 0;
              x = 0;
            } else if (x < KERNEL_MIN_NORM2) low = true;
            n4 = x;
          }
          rotated++;
        }
        if (f2) {
          const alpha = n2,
            beta = n3;
          n2 = alpha - t2 * g2;
          n3 = beta + t2 * g2;
          if (!(n2 > alpha * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o2 + c] * w[o2 + c];
            // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
            if (x < high[r2] * COLLAPSE_NORM2_RATIO) {
              for (let c = 0; c < ell; c++) w[o2 + c] = 0;
              x = 0;
            } else if (x < KERNEL_MIN_NORM2) low = true;
            n2 = x;
          }
          if (!(n3 > beta * NORM_RECOMPUTE_RATIO)) {
            let x = 0;
            for (let c = 0; c < ell; c++) x += w[o3 + c] * w[o3 + c];
            // collapsed below its high-water mark: rounding error, set to zero (COLLAPSE_NORM2_RATIO)
            if (x < high[r3] * COLLAPSE_NORM2_RATIO) {
              for (let c = 0; c < ell; c++) w[o3 + c] = 0;
              x = 0;
            } else if (x < KERNEL_MIN_NORM2) low = true;
            n3 = x;
          }
          rotated++;
        }
        qPending = true;
        pc0 = c0;
        pt0 = t0;
        pc1 = c1;
        pt1 = t1;
        pc2 = c2;
        pt2 = t2;
        q0 = (r0 * 6) & 63;
        q1 = (r1 * 6) & 63;
        q2 = (r2 * 6) & 63;
        q3 = (r3 * 6) & 63;
        q4 = (r4 * 6) & 63;
        q5 = (r5 * 6) & 63;
      }
      g0 = h0;
      g1 = h1;
      g2 = h2;
      // 4. Turn the ring: position 1 ← 5, j ← j − 1 (j = 2..5).
      const rt = r5,
        nt = n5;
      r5 = r4;
      r4 = r3;
      r3 = r2;
      r2 = r1;
      r1 = rt;
      n5 = n4;
      n4 = n3;
      n3 = n2;
      n2 = n1;
      n1 = nt;
    }
    off[sweep] = Math.sqrt(maxCos2);
    sweeps = sweep + 1;
    rotations += rotated;
    // a row below KERNEL_MIN_NORM2: the reference kernel takes over from here
    if (
      low ||
      (n0 < KERNEL_MIN_NORM2 && n0 !== 0) ||
      (n1 < KERNEL_MIN_NORM2 && n1 !== 0) ||
      (n2 < KERNEL_MIN_NORM2 && n2 !== 0) ||
      (n3 < KERNEL_MIN_NORM2 && n3 !== 0) ||
      (n4 < KERNEL_MIN_NORM2 && n4 !== 0) ||
      (n5 < KERNEL_MIN_NORM2 && n5 !== 0)
    )
      break;
    if (rotated === 0) {
      converged = true;
      break;
    }
  }
  if (qPending) {
    for (let c = 0; c < 6; c++) {
      const x0 = qt[q0 + c],
        x1 = qt[q1 + c],
        x2 = qt[q2 + c],
        x3 = qt[q3 + c],
        x4 = qt[q4 + c],
        x5 = qt[q5 + c];
      qt[q0 + c] = pc0 * (x0 - pt0 * x5);
      qt[q5 + c] = pc0 * (pt0 * x0 + x5);
      qt[q1 + c] = pc1 * (x1 - pt1 * x4);
      qt[q4 + c] = pc1 * (pt1 * x1 + x4);
      qt[q2 + c] = pc2 * (x2 - pt2 * x3);
      qt[q3 + c] = pc2 * (pt2 * x2 + x3);
    }
  }
  ws.sweeps = sweeps;
  ws.rotations = rotations;
  ws.converged = converged;
  return converged || sweeps === MAX_SWEEPS;
}

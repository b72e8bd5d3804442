/**
 * Kinematics of trees: chains whose joints branch, with several end effectors (a character's
 * hands, feet and head). The format is documented in types.ts; chain.ts validates it and builds
 * `chain.parents`, `chain.effectors` and `chain.isTree`.
 *
 * Frames. The product of the lecture runs up the parents instead of along the list:
 *   T_j = T_parent(j) · Trans(origin_j.xyz) · RPY(origin_j.rpy) · Motion_j(θ_j),  T_parent = M_0 (the base) for a root,
 *   E_e = T_parent(e) · Trans(origin_e.xyz) · RPY(origin_e.rpy)   for every effector e.
 * Joints come after their parents (parent(j) < j), so one pass in index order has every
 * parent's frame ready. A serial chain is the tree with parent(j) = j − 1 and one effector (the
 * tool) on the last joint: computeFrames in kinematics.ts keeps its own fast path for it, and
 * sends trees here; both give the same numbers, bit for bit, on a serial chain.
 *
 * Storage: frames are column-major 4×4, 16 numbers each: T_1 … T_n, then E_1 … E_m (for a serial
 * chain n + 1 frames, the last the end effector, as before). The stacked Jacobian is row-major,
 * effector by effector: 3 rows (v) per effector for `rows: 'position'`, 6 rows (v then ω) for
 * `rows: 'pose'`, n columns.
 */
import { type Chain, JOINT_PRISMATIC } from './chain.ts';
import { mat4MultiplyAffine } from './linalg.ts';

/** The rows of a stacked Jacobian: 'position' v (3 per effector), or 'pose' v then ω (6 per effector). */
export type JacobianRows = 'position' | 'pose';

/**
 * Fill `frames` (16·(n + m) numbers, m = chain.effectors.count) with T_1 … T_n and then the
 * effector frames E_1 … E_m, following the parents. Allocation-free. Returns `frames`.
 *   T_j = T_parent(j) · Trans(origin_j)·RPY(origin_j) · Motion_j(θ_j),  E_e = T_parent(e) · origin_e
 */
export function computeTreeFrames(
  chain: Chain,
  theta: ArrayLike<number>,
  frames: Float64Array,
): Float64Array {
  const n = chain.n,
    parents = chain.parents,
    eff = chain.effectors,
    m = eff.count;
  if (frames.length < 16 * (n + m)) {
    throw new RangeError(
      `computeFrames: frames has ${frames.length} entries; the chain "${chain.name}" needs 16·(n + m) = 16·(${n} + ${m}) = ${16 * (n + m)} (its ${n} joints and ${m} effectors)`,
    );
  }
  const fixed = chain.fixed,
    axes = chain.axes,
    types = chain.types,
    axisKind = chain.axisKind,
    pureTranslation = chain.pureTranslation;
  const base = chain.base;
  // the loop of computeFrames (kinematics.ts), the same operations in the same order, with the
  // parent's frame as T_prev (one function, no calls: a joint value passed to a call that is not
  // inlined would be boxed, an allocation per joint)
  for (let j = 0; j < n; j++) {
    const p = parents[j];
    const prev = p < 0 ? base : frames,
      po = p < 0 ? 0 : 16 * p;
    const o = 16 * j,
      q = theta[j];
    // A = T_parent(j) · Trans(origin)·RPY(origin)
    if (pureTranslation[j] === 1) {
      // RPY = I: A keeps T_parent's rotation R, and its origin moves to t + R·xyz
      const x = fixed[o + 12],
        y = fixed[o + 13],
        z = fixed[o + 14];
      for (let c = 0; c < 12; c++) frames[o + c] = prev[po + c];
      frames[o + 12] = prev[po] * x + prev[po + 4] * y + prev[po + 8] * z + prev[po + 12];
      frames[o + 13] = prev[po + 1] * x + prev[po + 5] * y + prev[po + 9] * z + prev[po + 13];
      frames[o + 14] = prev[po + 2] * x + prev[po + 6] * y + prev[po + 10] * z + prev[po + 14];
      frames[o + 15] = 1;
    } else mat4MultiplyAffine(frames, o, prev, po, fixed, o);
    const ax = axes[3 * j],
      ay = axes[3 * j + 1],
      az = axes[3 * j + 2];
    if (types[j] === JOINT_PRISMATIC) {
      // T_j = A · Trans(θ_j a): the translation moves by A_R (θ_j a)
      const tx = q * ax,
        ty = q * ay,
        tz = q * az;
      frames[o + 12] += frames[o] * tx + frames[o + 4] * ty + frames[o + 8] * tz;
      frames[o + 13] += frames[o + 1] * tx + frames[o + 5] * ty + frames[o + 9] * tz;
      frames[o + 14] += frames[o + 2] * tx + frames[o + 6] * ty + frames[o + 10] * tz;
    } else if (axisKind[j] !== 0) {
      // a = ±e_x, ±e_y or ±e_z: Rot only mixes the two columns of A orthogonal to the axis,
      //   col_u ← c·col_u + s·col_v,  col_v ← −s·col_u + c·col_v  (u, v the cyclic successors)
      const kind = axisKind[j];
      const c = Math.cos(q),
        s = kind > 0 ? Math.sin(q) : -Math.sin(q);
      const axis = (kind > 0 ? kind : -kind) - 1; // 0, 1, 2
      const u = o + 4 * ((axis + 1) % 3),
        v = o + 4 * ((axis + 2) % 3);
      const u0 = frames[u],
        u1 = frames[u + 1],
        u2 = frames[u + 2];
      const v0 = frames[v],
        v1 = frames[v + 1],
        v2 = frames[v + 2];
      frames[u] = c * u0 + s * v0;
      frames[u + 1] = c * u1 + s * v1;
      frames[u + 2] = c * u2 + s * v2;
      frames[v] = c * v0 - s * u0;
      frames[v + 1] = c * v1 - s * u1;
      frames[v + 2] = c * v2 - s * u2;
    } else {
      // T_j = A · Rot(a, θ_j), Rot = cos θ I + sin θ [a]× + (1 − cos θ) a aᵀ (Rodrigues)
      const c = Math.cos(q),
        s = Math.sin(q),
        t = 1 - c;
      const r00 = c + t * ax * ax,
        r01 = t * ax * ay - s * az,
        r02 = t * ax * az + s * ay;
      const r10 = t * ax * ay + s * az,
        r11 = c + t * ay * ay,
        r12 = t * ay * az - s * ax;
      const r20 = t * ax * az - s * ay,
        r21 = t * ay * az + s * ax,
        r22 = c + t * az * az;
      const a00 = frames[o],
        a10 = frames[o + 1],
        a20 = frames[o + 2];
      const a01 = frames[o + 4],
        a11 = frames[o + 5],
        a21 = frames[o + 6];
      const a02 = frames[o + 8],
        a12 = frames[o + 9],
        a22 = frames[o + 10];
      frames[o] = a00 * r00 + a01 * r10 + a02 * r20;
      frames[o + 1] = a10 * r00 + a11 * r10 + a12 * r20;
      frames[o + 2] = a20 * r00 + a21 * r10 + a22 * r20;
      frames[o + 4] = a00 * r01 + a01 * r11 + a02 * r21;
      frames[o + 5] = a10 * r01 + a11 * r11 + a12 * r21;
      frames[o + 6] = a20 * r01 + a21 * r11 + a22 * r21;
      frames[o + 8] = a00 * r02 + a01 * r12 + a02 * r22;
      frames[o + 9] = a10 * r02 + a11 * r12 + a12 * r22;
      frames[o + 10] = a20 * r02 + a21 * r12 + a22 * r22;
    }
  }
  const eParents = eff.parents,
    origins = eff.origins;
  for (let e = 0; e < m; e++)
    mat4MultiplyAffine(frames, 16 * (n + e), frames, 16 * eParents[e], origins, 16 * e);
  return frames;
}

/** Rows of the stacked Jacobian: rowsPerEffector(rows) · (number of effectors). */
export function rowsPerEffector(rows: JacobianRows): 3 | 6 {
  return rows === 'position' ? 3 : 6;
}

/**
 * The effectors of a Jacobian: 'all' (every effector, in order), or a list of names, as indices
 * into chain.effectors. Throws a RangeError naming an unknown or repeated name. Allocates (set-up,
 * not a hot path): keep the result and pass it to stackedJacobianFromFrames.
 */
export function effectorIndices(
  chain: Chain,
  effectors: 'all' | readonly string[] = 'all',
): Int32Array {
  const eff = chain.effectors;
  if (effectors === 'all') return Int32Array.from({ length: eff.count }, (_, e) => e);
  if (!Array.isArray(effectors))
    throw new RangeError(
      `effectors must be 'all' or an array of effector names (the chain "${chain.name}" has: ${eff.names.join(', ')})`,
    );
  if (effectors.length === 0)
    throw new RangeError(
      `effectors must name at least one effector (the chain "${chain.name}" has: ${eff.names.join(', ')})`,
    );
  const out = new Int32Array(effectors.length);
  effectors.forEach((name, s) => {
    const e = typeof name === 'string' ? chain.effectorIndex(name) : -1;
    if (e < 0)
      throw new RangeError(
        `effectors[${s}]: the chain "${chain.name}" has no effector named ${JSON.stringify(String(name))} (it has: ${eff.names.join(', ')})`,
      );
    if (effectors.indexOf(name) !== s)
      throw new RangeError(`effectors[${s}]: "${name}" is listed twice`);
    out[s] = e;
  });
  return out;
}

/**
 * The stacked geometric Jacobian from frames computed by computeFrames, into `out` (row-major,
 * k·r × n for k effectors, r = 3 or 6 rows each), effector by effector in the order of `selection`
 * (indices from effectorIndices; null: every effector in order). Allocation-free.
 *   u_j = R_j z_j (the joint axis in world), P_j = T_j O_j, P_e the effector's position;
 *   revolute j:  v_j = u_j × (P_e − P_j),  ω_j = u_j,   for j an ancestor of e (j moves e)
 *   prismatic j: v_j = u_j,                ω_j = 0
 *   v_j = ω_j = 0 for every other joint (a joint on another branch does not move e).
 */
export function stackedJacobianFromFrames(
  chain: Chain,
  frames: Float64Array,
  out: Float64Array,
  rows: JacobianRows = 'pose',
  selection: Int32Array | null = null,
): Float64Array {
  const n = chain.n,
    axes = chain.axes,
    types = chain.types,
    eff = chain.effectors,
    moves = eff.ancestors;
  const r = rows === 'position' ? 3 : 6;
  const k = selection === null ? eff.count : selection.length;
  if (out.length < r * k * n) {
    throw new RangeError(
      `jacobian: out has ${out.length} entries, ${r * k}×${n} = ${r * k * n} are needed (${k} effector${k === 1 ? '' : 's'}, ${r} rows each)`,
    );
  }
  for (let s = 0; s < k; s++) {
    const e = selection === null ? s : selection[s];
    const eo = 16 * (n + e),
      mo = n * e;
    const px = frames[eo + 12],
      py = frames[eo + 13],
      pz = frames[eo + 14];
    // rows of effector s: v_x v_y v_z (ω_x ω_y ω_z)
    const vx = r * s * n,
      vy = vx + n,
      vz = vy + n,
      wx = vz + n,
      wy = wx + n,
      wz = wy + n;
    for (let j = 0; j < n; j++) {
      if (moves[mo + j] === 0) {
        out[vx + j] = 0;
        out[vy + j] = 0;
        out[vz + j] = 0;
        if (r === 6) {
          out[wx + j] = 0;
          out[wy + j] = 0;
          out[wz + j] = 0;
        }
        continue;
      }
      const o = 16 * j;
      const ax = axes[3 * j],
        ay = axes[3 * j + 1],
        az = axes[3 * j + 2];
      // u_j = R_j z_j  (rotation part of T_j times the local axis)
      const ux = frames[o] * ax + frames[o + 4] * ay + frames[o + 8] * az;
      const uy = frames[o + 1] * ax + frames[o + 5] * ay + frames[o + 9] * az;
      const uz = frames[o + 2] * ax + frames[o + 6] * ay + frames[o + 10] * az;
      if (types[j] === JOINT_PRISMATIC) {
        out[vx + j] = ux;
        out[vy + j] = uy;
        out[vz + j] = uz;
        if (r === 6) {
          out[wx + j] = 0;
          out[wy + j] = 0;
          out[wz + j] = 0;
        }
      } else {
        // v_j = u_j × (P_e − P_j)
        const dx = px - frames[o + 12],
          dy = py - frames[o + 13],
          dz = pz - frames[o + 14];
        out[vx + j] = uy * dz - uz * dy;
        out[vy + j] = uz * dx - ux * dz;
        out[vz + j] = ux * dy - uy * dx;
        if (r === 6) {
          out[wx + j] = ux;
          out[wy + j] = uy;
          out[wz + j] = uz;
        }
      }
    }
  }
  return out;
}

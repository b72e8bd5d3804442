/**
 * Forward kinematics and the geometric Jacobian, as in the lecture, for serial chains and trees
 * alike: a serial chain is the tree with parent(j) = j − 1 and one effector (the tool) on the
 * last joint, and runs the same code.
 *
 * The chain of local frames: a point p_j of frame {j} is, in world coordinates,
 *   p_0 = M_0 · ⁰M_1 ⋯ ʲ⁻²M_{j−1} · ʲ⁻¹M_j p_j,
 * and T_j is that product, the transform from {j} to the world. Here ʲ⁻¹M_j =
 * Trans(origin_j.xyz) · RPY(origin_j.rpy) · Motion_j(θ_j) and M_0 is the base pose. In a tree
 * (several end effectors: a character's hands, feet and head) the product runs up the parents
 * instead of along the list:
 *   T_j = T_parent(j) · Trans(origin_j.xyz) · RPY(origin_j.rpy) · Motion_j(θ_j),  T_parent = M_0 for a root,
 *   E_e = T_parent(e) · Trans(origin_e.xyz) · RPY(origin_e.rpy)   for every effector e
 * (a serial chain's one effector: E = T_n · tool). Joints come after their parents
 * (parent(j) < j), so one pass in index order has every parent's frame ready. The format is
 * documented in types.ts; chain.ts validates it and builds `chain.parents`, `chain.effectors`.
 *
 * Storage: frames are column-major 4×4 (three.js `Matrix4.fromArray` order), 16 numbers each:
 * T_1 … T_n, then E_1 … E_m. The Jacobian is row-major with rows v_x v_y v_z ω_x ω_y ω_z, in world
 * coordinates, at the effector; stacked effector by effector (3 rows, v, per effector for
 * `rows: 'position'`, 6 for `rows: 'pose'`), with zero columns for the joints that do not move
 * an effector. A serial chain's is the lecture's 6×n.
 */
import type { Quat, Vec3 } from './types.ts';
import { type Chain, JOINT_PRISMATIC } from './chain.ts';
import { mat4Copy, mat4MultiplyAffine, quatFromMat4 } from './linalg.ts';

/** The rows of a stacked Jacobian: 'position' v (3 per effector), or 'pose' v then ω (6 per effector). */
export type JacobianRows = 'position' | 'pose';

/**
 * Fill `frames` (16·(n + m) numbers, n = chain.jointCount, m = chain.effectors.count:
 * chain.frameCount) with T_1 … T_n
 * (the world frame of each joint, after its motion) and then the effector frames E_1 … E_m,
 * following the parents (a serial chain: n + 1 frames, the last the end effector T_n · tool).
 * Allocation-free. Returns `frames`.
 *   T_j = T_parent(j) · Trans(origin_j)·RPY(origin_j) · Motion_j(θ_j),  E_e = T_parent(e) · origin_e
 */
export function computeFrames(
  chain: Chain,
  theta: ArrayLike<number>,
  frames: Float64Array,
): Float64Array {
  const n = chain.jointCount,
    parents = chain.parents,
    eff = chain.effectors,
    m = eff.count;
  if (frames.length < 16 * (n + m)) {
    throw new RangeError(
      `computeFrames: frames has ${frames.length} entries; the chain "${chain.name}" needs 16·(n + m) = 16·(${n} + ${m}) = ${16 * (n + m)} (its ${n} joints and ${m} effectors)`,
    );
  }
  const coupled = chain.coupled,
    coordinate = chain.jointCoordinate,
    multiplier = chain.jointMultiplier,
    shift = chain.jointOffset;
  const fixed = chain.fixed,
    axes = chain.axes,
    types = chain.types,
    axisKind = chain.axisKind,
    pureTranslation = chain.pureTranslation;
  const base = chain.base;
  // one function, no calls: a joint value passed to a call that is not inlined would be boxed,
  // an allocation per joint
  for (let j = 0; j < n; j++) {
    const p = parents[j];
    const prev = p < 0 ? base : frames,
      po = p < 0 ? 0 : 16 * p;
    // q_j = θ_j, or a_j·θ_{c(j)} + b_j for a coupled chain (mimic)
    const o = 16 * j,
      q = coupled ? multiplier[j] * theta[coordinate[j]] + shift[j] : theta[j];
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
  // E_e = T_parent(e) · origin_e (the base for an effector on no joint)
  for (let e = 0; e < m; e++) {
    const p = eParents[e];
    mat4MultiplyAffine(
      frames,
      16 * (n + e),
      p < 0 ? base : frames,
      p < 0 ? 0 : 16 * p,
      origins,
      16 * e,
    );
  }
  return frames;
}

/**
 * The geometric Jacobian from frames computed by computeFrames, into `out`: every effector's
 * 6 rows (6×n for a serial chain), as stackedJacobianFromFrames with rows 'pose'.
 *   revolute j:  u_j = T_j z_j (the joint axis in world),  v_j = u_j × (P_n − P_j)
 *   prismatic j: v_j = u_j,  ω part 0
 * with P_j = T_j O_j the joint's origin and P_n the end effector's position.
 */
export function jacobianFromFrames(
  chain: Chain,
  frames: Float64Array,
  out: Float64Array,
): Float64Array {
  return stackedJacobianFromFrames(chain, frames, out, 'pose', null);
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
 * With coupled (mimic) joints the column of coordinate c is the chain rule's sum over the joints
 * it moves, J_c = Σ_{j: c(j) = c} a_j·J_j (q_j = a_j θ_c + b_j), n = chain.n columns in all.
 */
export function stackedJacobianFromFrames(
  chain: Chain,
  frames: Float64Array,
  out: Float64Array,
  rows: JacobianRows = 'pose',
  selection: Int32Array | null = null,
): Float64Array {
  const n = chain.n,
    J = chain.jointCount,
    axes = chain.axes,
    types = chain.types,
    eff = chain.effectors,
    moves = eff.jointAncestors,
    coupled = chain.coupled,
    coordinate = chain.jointCoordinate,
    multiplier = chain.jointMultiplier;
  const r = rows === 'position' ? 3 : 6;
  const k = selection === null ? eff.count : selection.length;
  if (out.length < r * k * n) {
    throw new RangeError(
      `jacobian: out has ${out.length} entries, ${r * k}×${n} = ${r * k * n} are needed (${k} effector${k === 1 ? '' : 's'}, ${r} rows each)`,
    );
  }
  for (let s = 0; s < k; s++) {
    const e = selection === null ? s : selection[s];
    const eo = 16 * (J + e),
      mo = J * e;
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
    // J_c = Σ_{j: c(j) = c} a_j J_j: every column starts at 0 (a joint that does not move e adds
    // nothing) and takes its joints' terms (without mimic joints: its one joint's, a_j = 1)
    out.fill(0, vx, vx + r * n);
    for (let j = 0; j < J; j++) {
      if (moves[mo + j] === 0) continue;
      const c = coupled ? coordinate[j] : j,
        a = coupled ? multiplier[j] : 1;
      const o = 16 * j;
      const ax = axes[3 * j],
        ay = axes[3 * j + 1],
        az = axes[3 * j + 2];
      // u_j = R_j z_j  (rotation part of T_j times the local axis)
      const ux = frames[o] * ax + frames[o + 4] * ay + frames[o + 8] * az;
      const uy = frames[o + 1] * ax + frames[o + 5] * ay + frames[o + 9] * az;
      const uz = frames[o + 2] * ax + frames[o + 6] * ay + frames[o + 10] * az;
      if (types[j] === JOINT_PRISMATIC) {
        // v_j = u_j, ω_j = 0
        out[vx + c] += a * ux;
        out[vy + c] += a * uy;
        out[vz + c] += a * uz;
        continue;
      }
      // v_j = u_j × (P_e − P_j), ω_j = u_j
      const dx = px - frames[o + 12],
        dy = py - frames[o + 13],
        dz = pz - frames[o + 14];
      out[vx + c] += a * (uy * dz - uz * dy);
      out[vy + c] += a * (uz * dx - ux * dz);
      out[vz + c] += a * (ux * dy - uy * dx);
      if (r === 6) {
        out[wx + c] += a * ux;
        out[wy + c] += a * uy;
        out[wz + c] += a * uz;
      }
    }
  }
  return out;
}

/** An end effector's pose, in world coordinates. */
export interface EffectorPose {
  name: string;
  /** Its position E_e (world). */
  position: Vec3;
  /** Its orientation, unit quaternion [x, y, z, w] with w ≥ 0. */
  orientation: Quat;
  /** Its frame E_e, column-major. */
  frame: Float64Array;
}

export interface ForwardKinematicsResult {
  /** End-effector position P_n (world); for a tree, effector 0's. */
  position: Vec3;
  /** End-effector orientation, unit quaternion [x, y, z, w] with w ≥ 0; for a tree, effector 0's. */
  orientation: Quat;
  /** T_j for every joint j = 1..jointCount (coupled ones too): world transforms, 16 numbers each, column-major. */
  frames: Float64Array[];
  /** The end-effector frame T_n · tool, column-major (for a tree, effector 0's: effectors[0].frame, the same array). */
  endFrame: Float64Array;
  /** Every effector, in the chain's order (a serial chain's one: `tool`, equal to position, orientation, endFrame). */
  effectors: EffectorPose[];
}

/** Forward kinematics X = f(Θ): end-effector pose and every joint frame. Allocates the result. */
export function forwardKinematics(chain: Chain, theta: ArrayLike<number>): ForwardKinematicsResult {
  chain.checkTheta(theta);
  const n = chain.jointCount;
  const all = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount));
  const frames: Float64Array[] = [];
  for (let j = 0; j < n; j++) frames.push(mat4Copy(new Float64Array(16), 0, all, 16 * j));
  const effectors = chain.effectors.names.map((name, e): EffectorPose => {
    const frame = mat4Copy(new Float64Array(16), 0, all, 16 * (n + e));
    return {
      name,
      position: [frame[12], frame[13], frame[14]],
      orientation: quatFromMat4([0, 0, 0, 1], frame) as Quat,
      frame,
    };
  });
  const end = effectors[0];
  return {
    position: [...end.position],
    orientation: [...end.orientation],
    frames,
    endFrame: end.frame,
    effectors,
  };
}

/** Options of jacobian(): which effectors, which rows, and where to write. */
export interface JacobianOptions {
  /** 'all' (the default: every effector, in the chain's order) or effector names, in the order of the rows. */
  effectors?: 'all' | readonly string[];
  /** 'pose' (the default): 6 rows per effector, v then ω; 'position': 3 rows, v. */
  rows?: JacobianRows;
  /** Written in place when given (at least rows × n entries). */
  out?: Float64Array;
}

/**
 * The geometric Jacobian J(Θ), row-major. With no options (or only `out`, as the third argument
 * or in the options): every effector's 6 rows v_x v_y v_z ω_x ω_y ω_z, stacked (6×n for a serial
 * chain, as always). With options: the effectors named, in their order, 3 ('position') or 6
 * ('pose') rows each; the columns of joints that do not move an effector are zero in its rows.
 * Allocates its frames (and `out` when not given); the hot path is computeFrames with
 * stackedJacobianFromFrames.
 */
export function jacobian(
  chain: Chain,
  theta: ArrayLike<number>,
  options?: Float64Array | JacobianOptions,
): Float64Array {
  chain.checkTheta(theta);
  const n = chain.n;
  // the old third argument, an array to write into (any array, as before), or the options
  const o: JacobianOptions =
    ArrayBuffer.isView(options) || Array.isArray(options)
      ? { out: options as Float64Array }
      : (options ?? {});
  if (typeof o !== 'object' || o === null)
    throw new RangeError(
      'jacobian: the third argument must be a Float64Array (out) or options { effectors?, rows?, out? }',
    );
  const rows = o.rows ?? 'pose';
  if (rows !== 'pose' && rows !== 'position')
    throw new RangeError(`jacobian: rows must be 'position' or 'pose' (got ${String(rows)})`);
  const out = o.out;
  if (out !== undefined && !(ArrayBuffer.isView(out) || Array.isArray(out)))
    throw new RangeError('jacobian: out must be a Float64Array');
  const all = o.effectors === undefined || o.effectors === 'all';
  if (!chain.isTree && all && rows === 'pose') {
    // the serial chain's 6×n Jacobian, as it always was
    if (out && out.length < 6 * n)
      throw new RangeError(`jacobian: out has ${out.length} entries, 6×${n} = ${6 * n} are needed`);
    const frames = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount));
    return jacobianFromFrames(chain, frames, out ?? new Float64Array(6 * n));
  }
  const selection = all ? null : effectorIndices(chain, o.effectors as readonly string[]);
  const size = rowsPerEffector(rows) * (selection ? selection.length : chain.effectors.count) * n;
  const frames = computeFrames(chain, theta, new Float64Array(16 * chain.frameCount));
  return stackedJacobianFromFrames(chain, frames, out ?? new Float64Array(size), rows, selection);
}

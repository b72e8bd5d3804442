/**
 * Chain specs from the two constructions most courses use.
 *
 * - fromPlanarLengths: the lecture's construction. z is the hinge axis; link j is added by
 *   translating along the local x-axis by l_{j−1}, then rotating about the new z.
 * - fromDH: a Denavit–Hartenberg table, standard (Denavit–Hartenberg 1955, as in Spong and the
 *   Robotics Toolbox `DHRobot`) or modified (Craig 1986):
 *     standard: ʲ⁻¹A_j = Rz(θ_j) · Tz(d_j) · Tx(a_j) · Rx(α_j)
 *     modified: ʲ⁻¹A_j = Rx(α_{j−1}) · Tx(a_{j−1}) · Rz(θ_j) · Tz(d_j)
 *   where, in a modified table, row j holds a_{j−1} and α_{j−1}. A revolute row moves
 *   θ_j = theta + q_j, a prismatic row d_j = d + q_j.
 * Each DH link transform is split into a fixed part before the motion, the motion (about or
 * along local z), and a fixed part after it; the part after joint j is merged with the part
 * before joint j+1 into that joint's `origin`, and the last one into the tool.
 */
import type { ChainSpec, JointSpec, Pose } from './types.ts';
import { mat4FromPose, mat4Identity, mat4MultiplyAffine, rpyFromMat4 } from './linalg.ts';

export function fromPlanarLengths(
  lengths: readonly number[],
  options: { name?: string; base?: Pose } = {},
): ChainSpec {
  if (!Array.isArray(lengths) || lengths.length === 0) {
    throw new RangeError('fromPlanarLengths: lengths must be a non-empty array of link lengths');
  }
  lengths.forEach((l, i) => {
    if (typeof l !== 'number' || !Number.isFinite(l) || l < 0) {
      throw new RangeError(
        `fromPlanarLengths: lengths[${i}] must be a finite length ≥ 0 (got ${String(l)})`,
      );
    }
  });
  const joints: JointSpec[] = lengths.map((_, j) => ({
    name: `θ${j + 1}`,
    axis: [0, 0, 1],
    // translate along the local x-axis by l_{j−1}, then rotate about z
    origin: { xyz: [j === 0 ? 0 : lengths[j - 1], 0, 0] },
  }));
  return {
    name: options.name ?? `planar${lengths.length}`,
    ...(options.base ? { base: options.base } : {}),
    joints,
    tool: { xyz: [lengths[lengths.length - 1], 0, 0] },
  };
}

export interface DHRow {
  a: number;
  alpha: number;
  d: number;
  theta: number;
  type?: 'revolute' | 'prismatic';
  /** Joint limits [lo, hi] for q_j (rad or length). */
  limits?: [number, number];
  name?: string;
}

// Elementary transforms, column-major.
function rz(out: Float64Array, t: number): Float64Array {
  return mat4FromPose(out, 0, 0, 0, 0, 0, 0, t);
}
function rx(out: Float64Array, t: number): Float64Array {
  return mat4FromPose(out, 0, 0, 0, 0, t, 0, 0);
}
function trans(out: Float64Array, x: number, y: number, z: number): Float64Array {
  return mat4FromPose(out, 0, x, y, z, 0, 0, 0);
}

function product(...ms: Float64Array[]): Float64Array {
  const acc = mat4Identity(new Float64Array(16));
  const tmp = new Float64Array(16);
  for (const m of ms) {
    mat4MultiplyAffine(tmp, 0, acc, 0, m, 0);
    acc.set(tmp);
  }
  return acc;
}

function poseOf(m: Float64Array): Required<Pose> {
  const rpy = rpyFromMat4([0, 0, 0], m) as [number, number, number];
  return { xyz: [m[12], m[13], m[14]], rpy };
}

function poseMatrix(p: Pose | undefined): Float64Array {
  const xyz = p?.xyz ?? [0, 0, 0],
    rpy = p?.rpy ?? [0, 0, 0];
  return mat4FromPose(new Float64Array(16), 0, xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]);
}

export function fromDH(
  rows: readonly DHRow[],
  convention: 'standard' | 'modified',
  options: { base?: Pose; tool?: Pose; name?: string } = {},
): ChainSpec {
  if (convention !== 'standard' && convention !== 'modified') {
    throw new RangeError(
      `fromDH: convention must be 'standard' or 'modified' (got ${String(convention)})`,
    );
  }
  if (!Array.isArray(rows) || rows.length === 0)
    throw new RangeError('fromDH: rows must be a non-empty array');
  rows.forEach((r, i) => {
    for (const key of ['a', 'alpha', 'd', 'theta'] as const) {
      if (typeof r?.[key] !== 'number' || !Number.isFinite(r[key])) {
        throw new RangeError(
          `fromDH: rows[${i}].${key} must be a finite number (got ${String(r?.[key])})`,
        );
      }
    }
    if (r.type !== undefined && r.type !== 'revolute' && r.type !== 'prismatic') {
      throw new RangeError(`fromDH: rows[${i}].type must be 'revolute' or 'prismatic'`);
    }
  });
  const m1 = () => new Float64Array(16);
  let after = mat4Identity(m1()); // fixed part after the previous joint's motion
  const joints: JointSpec[] = [];
  rows.forEach((r, i) => {
    const prismatic = r.type === 'prismatic';
    let before: Float64Array, next: Float64Array;
    if (convention === 'standard') {
      // Rz(θ) Tz(d) Tx(a) Rx(α): revolute  = [Rz(theta)] · Rz(q) · [Tz(d) Tx(a) Rx(α)]
      //                          prismatic = [Rz(theta) Tz(d)] · Tz(q) · [Tx(a) Rx(α)]
      before = prismatic ? product(rz(m1(), r.theta), trans(m1(), 0, 0, r.d)) : rz(m1(), r.theta);
      next = prismatic
        ? product(trans(m1(), r.a, 0, 0), rx(m1(), r.alpha))
        : product(trans(m1(), r.a, 0, r.d), rx(m1(), r.alpha));
    } else {
      // Rx(α) Tx(a) Rz(θ) Tz(d): revolute  = [Rx(α) Tx(a) Rz(theta)] · Rz(q) · [Tz(d)]
      //                          prismatic = [Rx(α) Tx(a) Rz(theta) Tz(d)] · Tz(q)
      const lead = product(rx(m1(), r.alpha), trans(m1(), r.a, 0, 0), rz(m1(), r.theta));
      before = prismatic ? product(lead, trans(m1(), 0, 0, r.d)) : lead;
      next = prismatic ? mat4Identity(m1()) : trans(m1(), 0, 0, r.d);
    }
    const joint: JointSpec = {
      name: r.name ?? `q${i + 1}`,
      type: prismatic ? 'prismatic' : 'revolute',
      axis: [0, 0, 1],
      origin: poseOf(product(after, before)),
    };
    if (r.limits) joint.limits = [r.limits[0], r.limits[1]];
    joints.push(joint);
    after = next;
  });
  return {
    name: options.name ?? `dh-${convention}`,
    ...(options.base ? { base: options.base } : {}),
    joints,
    tool: poseOf(product(after, poseMatrix(options.tool))),
  };
}

/**
 * Small helpers shared by the peer adapters to read a ChainSpec with three.js math types.
 * Everything here is double precision.
 */
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import type { ChainSpec, JointSpec, Pose } from '../../src/solver/types.js';

/** Translation part of a pose (zero when absent). */
export function posePosition(pose: Pose | undefined, out: Vector3 = new Vector3()): Vector3 {
  const xyz = pose?.xyz;
  return xyz ? out.set(xyz[0], xyz[1], xyz[2]) : out.set(0, 0, 0);
}

/**
 * Rotation part of a pose. URDF rpy means R = Rz(yaw)·Ry(pitch)·Rx(roll); three's Euler
 * order 'ZYX' builds exactly that product (matrix = Rz·Ry·Rx).
 */
export function poseQuaternion(
  pose: Pose | undefined,
  out: Quaternion = new Quaternion(),
): Quaternion {
  const rpy = pose?.rpy;
  if (!rpy) return out.identity();
  return out.setFromEuler(new Euler(rpy[0], rpy[1], rpy[2], 'ZYX'));
}

export function jointKind(joint: JointSpec): 'revolute' | 'prismatic' {
  return joint.type ?? 'revolute';
}

/** Normalized joint axis; throws on a zero or non-finite axis. */
export function unitAxis(joint: JointSpec, out: Vector3 = new Vector3()): Vector3 {
  const [x, y, z] = joint.axis;
  const n = Math.hypot(x, y, z);
  if (!(n > 0) || !Number.isFinite(n)) {
    throw new Error(`joint ${joint.name ?? '?'}: axis must be a finite non-zero vector`);
  }
  return out.set(x / n, y / n, z / n);
}

export interface SignedAxis {
  /** 0 = x, 1 = y, 2 = z */
  index: 0 | 1 | 2;
  sign: 1 | -1;
}

/** If the unit vector v is (within tol) ±x, ±y or ±z, say which; otherwise null. */
export function asSignedAxis(v: Vector3, tol = 1e-12): SignedAxis | null {
  const c = [v.x, v.y, v.z];
  for (let k = 0; k < 3; k++) {
    const others = [0, 1, 2].filter((i) => i !== k).map((i) => Math.abs(c[i]));
    if (others[0] <= tol && others[1] <= tol && Math.abs(Math.abs(c[k]) - 1) <= tol) {
      return { index: k as 0 | 1 | 2, sign: c[k] > 0 ? 1 : -1 };
    }
  }
  return null;
}

/** Unit vector along a signed coordinate axis. */
export function signedAxisVector(a: SignedAxis, out: Vector3 = new Vector3()): Vector3 {
  out.set(0, 0, 0).setComponent(a.index, a.sign);
  return out;
}

/** Validates the joint-angle vector length and finiteness against a spec. */
export function checkTheta(spec: ChainSpec, theta: ArrayLike<number>, what = 'theta'): void {
  if (theta.length !== spec.joints.length) {
    throw new Error(`${what}: expected ${spec.joints.length} values, got ${theta.length}`);
  }
  for (let i = 0; i < theta.length; i++) {
    if (!Number.isFinite(theta[i])) throw new Error(`${what}[${i}] is not finite`);
  }
}

/**
 * The 24 proper rotations that map coordinate axes onto signed coordinate axes
 * (identity first, so that ties prefer it).
 */
export function cubeRotations(): Quaternion[] {
  const out: Quaternion[] = [];
  const perms: Array<[0 | 1 | 2, 0 | 1 | 2, 0 | 1 | 2]> = [
    [0, 1, 2],
    [0, 2, 1],
    [1, 0, 2],
    [1, 2, 0],
    [2, 0, 1],
    [2, 1, 0],
  ];
  const basis = new Matrix4();
  for (const p of perms) {
    for (let s = 0; s < 8; s++) {
      const cols = [0, 1, 2].map((c) =>
        signedAxisVector({ index: p[c], sign: (s >> c) & 1 ? -1 : 1 }),
      );
      if (cols[0].clone().cross(cols[1]).dot(cols[2]) < 0) continue;
      basis.makeBasis(cols[0], cols[1], cols[2]);
      out.push(new Quaternion().setFromRotationMatrix(basis));
    }
  }
  out.sort((a, b) => Math.abs(b.w) - Math.abs(a.w));
  return out;
}

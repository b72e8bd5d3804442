/**
 * Independent forward kinematics for tests: ml-matrix 4×4 products from a chain's normalized
 * spec, written without the solver's code, and the Jacobian by finite differences of it.
 */
import { Matrix } from 'ml-matrix';
import type { Chain } from '../../src/solver/chain.ts';
import type { Pose } from '../../src/solver/types.ts';

// ---------------------------------------------------------------------------------------------
// Independent forward kinematics: ml-matrix 4×4 products from the normalized spec,
//   base · Π_j [ Trans(origin.xyz) · RPY(origin.rpy) · Motion_j(θ_j) ] · tool
// ---------------------------------------------------------------------------------------------

export const Rx = (t: number) =>
  new Matrix([
    [1, 0, 0, 0],
    [0, Math.cos(t), -Math.sin(t), 0],
    [0, Math.sin(t), Math.cos(t), 0],
    [0, 0, 0, 1],
  ]);
export const Ry = (t: number) =>
  new Matrix([
    [Math.cos(t), 0, Math.sin(t), 0],
    [0, 1, 0, 0],
    [-Math.sin(t), 0, Math.cos(t), 0],
    [0, 0, 0, 1],
  ]);
export const Rz = (t: number) =>
  new Matrix([
    [Math.cos(t), -Math.sin(t), 0, 0],
    [Math.sin(t), Math.cos(t), 0, 0],
    [0, 0, 1, 0],
    [0, 0, 0, 1],
  ]);
export const Trans = (v: number[]) =>
  new Matrix([
    [1, 0, 0, v[0]],
    [0, 1, 0, v[1]],
    [0, 0, 1, v[2]],
    [0, 0, 0, 1],
  ]);
/** URDF: Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll). */
export const poseMatrix = (p: Required<Pose>) =>
  Trans(p.xyz).mmul(Rz(p.rpy[2])).mmul(Ry(p.rpy[1])).mmul(Rx(p.rpy[0]));
/** Rotation by θ about unit axis u: I + sin θ K + (1 − cos θ) K², embedded in 4×4. */
export function rotAbout(u: number[], theta: number): Matrix {
  const K = new Matrix([
    [0, -u[2], u[1]],
    [u[2], 0, -u[0]],
    [-u[1], u[0], 0],
  ]);
  const R = Matrix.eye(3, 3)
    .add(K.clone().mul(Math.sin(theta)))
    .add(K.mmul(K).mul(1 - Math.cos(theta)));
  const M = Matrix.eye(4, 4);
  M.setSubMatrix(R, 0, 0);
  return M;
}

export interface RefFK {
  frames: Matrix[];
  end: Matrix;
}
export function referenceFK(chain: Chain, theta: ArrayLike<number>): RefFK {
  const s = chain.spec;
  let T = poseMatrix(s.base);
  const frames: Matrix[] = [];
  s.joints.forEach((j, i) => {
    const motion =
      j.type === 'prismatic' ? Trans(j.axis.map((a) => a * theta[i])) : rotAbout(j.axis, theta[i]);
    T = T.mmul(poseMatrix(j.origin)).mmul(motion);
    frames.push(T);
  });
  return { frames, end: T.mmul(poseMatrix(s.tool)) };
}

export const fromColumnMajor = (m: ArrayLike<number>) =>
  new Matrix([0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m[4 * c + r])));
export const position = (M: Matrix) => [M.get(0, 3), M.get(1, 3), M.get(2, 3)];
export const rotation = (M: Matrix) => M.subMatrix(0, 2, 0, 2);
export const apply = (R: Matrix, v: number[]) => R.mmul(Matrix.columnVector(v)).getColumn(0);
export const cross = (a: number[], b: number[]) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const vdiff = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.max(...Array.from(a, (x, i) => Math.abs(x - b[i])));
/** Column j of a 6×n row-major Jacobian: [v; ω]. */
export const column = (J: Float64Array, n: number, j: number) =>
  [0, 1, 2, 3, 4, 5].map((r) => J[r * n + j]);

/** Rotation vector (axis · angle) of a rotation matrix, accurate for small angles. */
export function rotationVector(R: Matrix): number[] {
  const w = [R.get(2, 1) - R.get(1, 2), R.get(0, 2) - R.get(2, 0), R.get(1, 0) - R.get(0, 1)].map(
    (x) => x / 2,
  ); // sin φ · u
  const s = Math.hypot(w[0], w[1], w[2]);
  const c = (R.get(0, 0) + R.get(1, 1) + R.get(2, 2) - 1) / 2;
  const phi = Math.atan2(s, c);
  return s === 0 ? [0, 0, 0] : w.map((x) => (x * phi) / s);
}

/**
 * The Jacobian by central finite differences of the reference FK, h = 1e-6:
 *   v_j ≈ (P(θ + h e_j) − P(θ − h e_j)) / 2h,  ω_j ≈ rotvec(R(θ + h e_j) · R(θ − h e_j)ᵀ) / 2h.
 */
export function finiteDifferenceJacobian(chain: Chain, theta: number[], h = 1e-6): number[][] {
  return theta.map((_, j) => {
    const plus = [...theta],
      minus = [...theta];
    plus[j] += h;
    minus[j] -= h;
    const Ep = referenceFK(chain, plus).end,
      Em = referenceFK(chain, minus).end;
    const v = position(Ep).map((x, k) => (x - position(Em)[k]) / (2 * h));
    const w = rotationVector(rotation(Ep).mmul(rotation(Em).transpose())).map((x) => x / (2 * h));
    return [...v, ...w];
  });
}

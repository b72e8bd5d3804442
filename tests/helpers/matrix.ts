/** Small dense helpers for tests, built on ml-matrix (the independent reference). */
import { Matrix } from 'ml-matrix';

export function toMatrix(a: ArrayLike<number>, m: number, n: number): Matrix {
  return Matrix.from1DArray(m, n, Array.from(a));
}

/** max |a_ij − b_ij| */
export function maxAbsDiff(a: Matrix, b: Matrix): number {
  let d = 0;
  for (let i = 0; i < a.rows; i++)
    for (let j = 0; j < a.columns; j++) d = Math.max(d, Math.abs(a.get(i, j) - b.get(i, j)));
  return d;
}

/** ‖QᵀQ − I‖_max for a matrix with orthonormal columns. */
export function orthonormalityError(q: Matrix): number {
  return maxAbsDiff(q.transpose().mmul(q), Matrix.eye(q.columns, q.columns));
}

export function frobenius(a: Matrix): number {
  return a.norm('frobenius');
}

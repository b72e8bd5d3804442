/**
 * Lesson 7.5, "Climbing w in the null space": the numbers its text quotes, recomputed from first
 * principles, not by the solver. The three-link arm (l = 1, 0.8, 0.5) in closed form, the
 * pseudoinverse and the SVD from ml-matrix, ∇ ln w by central differences of ln σ₁σ₂, and the
 * lecture's iteration as the figure runs it: dΘ = J⁺dX + (I − J⁺J) k ∇ln w with k = 1 (or 0),
 * dX = G − E (the figure's largest step, the arm's reach 2.3, never binds here), stopping once
 * ‖G − E‖ < 1e-7 (the solver's default tolerance, 1e-7 × min(1, 2.3)).
 */
import { describe, expect, it } from 'vitest';
import { Matrix, SVD, pseudoInverse } from 'ml-matrix';

const L = [1, 0.8, 0.5];
const G = [0.6, 1.6];
const TOLERANCE = 1e-7;

/** E and the 2×3 J of the planar arm at Θ: φ_i = θ₁ + … + θ_i. */
function arm(t: number[]): { E: number[]; J: Matrix } {
  const phi = [t[0]!, t[0]! + t[1]!, t[0]! + t[1]! + t[2]!];
  const E = [0, 0];
  for (let i = 0; i < 3; i++) {
    E[0] += L[i]! * Math.cos(phi[i]!);
    E[1] += L[i]! * Math.sin(phi[i]!);
  }
  const J = new Matrix(2, 3);
  for (let j = 0; j < 3; j++)
    for (let i = j; i < 3; i++) {
      J.set(0, j, J.get(0, j) - L[i]! * Math.sin(phi[i]!));
      J.set(1, j, J.get(1, j) + L[i]! * Math.cos(phi[i]!));
    }
  return { E, J };
}

const w = (t: number[]) => {
  const s = new SVD(arm(t).J, { autoTranspose: true }).diagonal;
  return s[0]! * s[1]!;
};

/** ∇ ln w by central differences. */
function gradLnW(t: number[]): number[] {
  const h = 1e-6;
  return t.map((_, j) => {
    const p = [...t],
      m = [...t];
    p[j] += h;
    m[j] -= h;
    return (Math.log(w(p)) - Math.log(w(m))) / (2 * h);
  });
}

/** The lecture's pinv iteration with the null-space term k ∇ln w: the end pose and the iterations. */
function solve(start: number[], k: number): { theta: number[]; iterations: number } {
  let t = [...start];
  for (let it = 0; it < 1000; it++) {
    const { E, J } = arm(t);
    const dX = [G[0]! - E[0]!, G[1]! - E[1]!];
    if (Math.hypot(dX[0]!, dX[1]!) < TOLERANCE) return { theta: t, iterations: it };
    const Jp = pseudoInverse(J);
    const P = Matrix.eye(3).sub(Jp.mmul(J));
    const z = Matrix.columnVector(gradLnW(t).map((g) => k * g));
    const dT = Jp.mmul(Matrix.columnVector(dX)).add(P.mmul(z)).getColumn(0);
    t = t.map((x, j) => x + dT[j]!);
  }
  throw new Error('did not converge in 1000 iterations');
}

describe('lesson 7.5, climbing w: the quoted numbers, recomputed', () => {
  const start = [1, -1.8, 1.5],
    lesson9 = [0.4, 0.8, 0.6];

  it('from (1, −1.8, 1.5): w = 1.04 at the start; without the task 5 iterations to w = 0.951, with it 36 to w = 1.441', () => {
    expect(+w(start).toFixed(2)).toBe(1.04);
    const off = solve(start, 0),
      on = solve(start, 1);
    expect(off.iterations).toBe(5);
    expect(+w(off.theta).toFixed(3)).toBe(0.951);
    expect(on.iterations).toBe(36);
    expect(+w(on.theta).toFixed(3)).toBe(1.441);
    // both at the goal
    for (const r of [off, on]) {
      const { E } = arm(r.theta);
      expect(Math.hypot(G[0]! - E[0]!, G[1]! - E[1]!)).toBeLessThan(TOLERANCE);
    }
  });

  it('from lesson 9’s start (0.4, 0.8, 0.6): with the task w = 1.441 again, without it 1.436', () => {
    expect(+w(solve(lesson9, 1).theta).toFixed(3)).toBe(1.441);
    expect(+w(solve(lesson9, 0).theta).toFixed(3)).toBe(1.436);
  });

  it('the climb stops near the top of the hill: climbing on to the top along the self-motion leaves w at 1.441', () => {
    // keep iterating past the stop: the hand stays at G, the posture goes on up ∇ln w
    let t = solve(start, 1).theta;
    const projected = (x: number[]) => {
      const { J } = arm(x);
      const P = Matrix.eye(3).sub(pseudoInverse(J).mmul(J));
      return P.mmul(Matrix.columnVector(gradLnW(x))).getColumn(0);
    };
    const atStop = Math.hypot(...projected(t));
    for (let i = 0; i < 200; i++) {
      const { E, J } = arm(t);
      const Jp = pseudoInverse(J);
      const dT = Jp.mmul(Matrix.columnVector([G[0]! - E[0]!, G[1]! - E[1]!]))
        .add(
          Matrix.eye(3)
            .sub(Jp.mmul(J))
            .mmul(Matrix.columnVector(gradLnW(t))),
        )
        .getColumn(0);
      t = t.map((x, j) => x + dT[j]!);
    }
    const atTop = Math.hypot(...projected(t));
    expect(atTop).toBeLessThan(1e-6);
    expect(atTop).toBeLessThan(atStop);
    expect(+w(t).toFixed(3)).toBe(1.441);
  });
});

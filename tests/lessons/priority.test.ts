/**
 * Lesson 9, "Two goals, one first": the numbers its text and exercises state, recomputed from
 * first principles, not by the solver: planar3 (l = 1, 0.8, 0.5) in closed form, its wrist
 * E₂ = l₁(c₁, s₁) + l₂(c₁₂, s₁₂) and hand E₁ = E₂ + l₃(c₁₂₃, s₁₂₃), their 2×3 Jacobians, the
 * pseudoinverse from ml-matrix, and plane geometry. Then the priority plot's solves (the solver)
 * are checked against those numbers over a grid of G₂.
 */
import { describe, expect, it } from 'vitest';
import { Matrix, SVD, pseudoInverse } from 'ml-matrix';
import { createChain } from '../../src/solver/index.ts';
import {
  PRIORITY_G1,
  PRIORITY_G2_START,
  PRIORITY_LENGTHS,
  PRIORITY_SOLVE_OPTIONS,
  priorityArmSpec,
  solvePriorityArm,
} from '../../src/plots/priority.ts';
import { presetByKey } from '../../src/solver/presets.ts';
import { IKSolver, PRIORITY_NULL_CUTOFF } from '../../src/solver/ik/index.ts';
import { resolveOptions } from '../../src/solver/ik/options.ts';

const [L1, L2, L3] = [1, 0.8, 0.5];
const G1 = [1.2, 1.1];
/** The exercises' G₂: beyond the wrist's reach l₁ + l₂ = 1.8 m. */
const G2_FAR = [2.0, -0.4];
const HOME = [0.4, 0.8, 0.6];

const sub = (a: number[], b: number[]) => a.map((x, i) => x - b[i]!);
const norm = (a: number[]) => Math.hypot(...a);

/** The wrist E₂, the hand E₁ and their Jacobians J₂, J₁ (2×3) at Θ, in closed form. */
function arm(t: number[]): { E1: number[]; E2: number[]; J1: Matrix; J2: Matrix } {
  const p = [t[0]!, t[0]! + t[1]!, t[0]! + t[1]! + t[2]!];
  const L = [L1, L2, L3];
  const E2 = [
    L1 * Math.cos(p[0]!) + L2 * Math.cos(p[1]!),
    L1 * Math.sin(p[0]!) + L2 * Math.sin(p[1]!),
  ];
  const E1 = [E2[0]! + L3 * Math.cos(p[2]!), E2[1]! + L3 * Math.sin(p[2]!)];
  const J1 = new Matrix(2, 3),
    J2 = new Matrix(2, 3);
  for (let j = 0; j < 3; j++)
    for (let i = j; i < 3; i++) {
      J1.set(0, j, J1.get(0, j) - L[i]! * Math.sin(p[i]!));
      J1.set(1, j, J1.get(1, j) + L[i]! * Math.cos(p[i]!));
      if (i < 2) {
        J2.set(0, j, J2.get(0, j) - L[i]! * Math.sin(p[i]!));
        J2.set(1, j, J2.get(1, j) + L[i]! * Math.cos(p[i]!));
      }
    }
  return { E1, E2, J1, J2 };
}

/**
 * With the hand on G₁ the wrist is on the circle ‖E₂ − G₁‖ = l₃; its point nearest G₂ is
 * G₁ + l₃ (G₂ − G₁)/D, D = ‖G₂ − G₁‖, at |D − l₃| from G₂.
 */
function wristBest(G2: number[]): { gap: number; at: number[] } {
  const D = norm(sub(G2, G1));
  return { gap: Math.abs(D - L3), at: G1.map((g, i) => g + (L3 * (G2[i]! - g)) / D) };
}

/** A Θ with the wrist at W and link 3 along direction φ (two-link IK for the wrist, elbow up). */
function poseFor(W: number[], phi: number): number[] {
  const r2 = W[0]! ** 2 + W[1]! ** 2;
  const c2 = (r2 - L1 ** 2 - L2 ** 2) / (2 * L1 * L2);
  expect(Math.abs(c2)).toBeLessThanOrEqual(1);
  const t2 = Math.acos(c2);
  const t1 = Math.atan2(W[1]!, W[0]!) - Math.atan2(L2 * Math.sin(t2), L1 + L2 * Math.cos(t2));
  return [t1, t2, phi - t1 - t2];
}

describe('lesson 9, two goals: the numbers from first principles', () => {
  it('the plot is built on planar3: the same lengths and home pose', () => {
    expect([...PRIORITY_LENGTHS]).toEqual([L1, L2, L3]);
    expect([...PRIORITY_G1]).toEqual(G1);
    expect(presetByKey('planar3').home).toEqual(HOME);
  });

  it('priority-wrist: with the hand on G₁ the wrist gets within |‖G₂ − G₁‖ − l₃| = 1.2 m of G₂ = (2.0, −0.4), and no closer; the arm can take that pose', () => {
    const { gap, at } = wristBest(G2_FAR);
    expect(norm(sub(G2_FAR, G1))).toBeCloseTo(1.7, 12); // √(0.8² + 1.5²)
    expect(gap).toBeCloseTo(1.2, 12);
    // no point of the circle is nearer: 100 000 samples
    let best = Infinity;
    for (let i = 0; i < 100_000; i++) {
      const a = (2 * Math.PI * i) / 100_000;
      best = Math.min(
        best,
        norm(sub(G2_FAR, [G1[0]! + L3 * Math.cos(a), G1[1]! + L3 * Math.sin(a)])),
      );
    }
    expect(best).toBeGreaterThanOrEqual(gap - 1e-12);
    expect(best - gap).toBeLessThan(1e-8);
    // that wrist point is within the wrist's reach (the text: ‖E₂‖ = 1.58 m ≤ 1.8 m) ...
    expect(norm(at)).toBeCloseTo(1.58, 2);
    // ... and a pose puts the wrist there with the hand on G₁ (closed-form FK)
    const t = poseFor(at, Math.atan2(G1[1]! - at[1]!, G1[0]! - at[0]!));
    const { E1, E2 } = arm(t);
    expect(norm(sub(E1, G1))).toBeLessThan(1e-12);
    expect(norm(sub(E2, G2_FAR))).toBeCloseTo(1.2, 12);
  });

  it('priority-split: one level, equal weights, minimises ‖G₁ − E₁‖² + ‖G₂ − E₂‖²: each misses by (‖G₂ − G₁‖ − l₃)/2 = 0.6 m, and the arm can take that pose', () => {
    // for a direction d of link 3 the best wrist is the midpoint E₂ = (G₁ − l₃d + G₂)/2, with
    // cost ‖G₁ − l₃d − G₂‖²/2; scan d over the circle (and refine) for the least
    const cost = (phi: number) => {
      const d = [Math.cos(phi), Math.sin(phi)];
      return (
        norm(
          sub(
            sub(
              G1,
              d.map((x) => L3 * x),
            ),
            G2_FAR,
          ),
        ) **
          2 /
        2
      );
    };
    let phiBest = 0;
    for (let i = 0; i < 100_000; i++) {
      const phi = (2 * Math.PI * i) / 100_000;
      if (cost(phi) < cost(phiBest)) phiBest = phi;
    }
    const d = [Math.cos(phiBest), Math.sin(phiBest)];
    const E2 = G1.map((g, i) => (g - L3 * d[i]! + G2_FAR[i]!) / 2),
      E1 = E2.map((e, i) => e + L3 * d[i]!);
    const e1 = norm(sub(G1, E1)),
      e2 = norm(sub(G2_FAR, E2));
    expect(e1).toBeCloseTo(0.6, 6);
    expect(e2).toBeCloseTo(0.6, 6);
    // the wrist midpoint is within reach, so the unconstrained least squares is the arm's
    expect(norm(E2)).toBeCloseTo(1.72, 2); // the solution's 1.72 m
    expect(norm(E2)).toBeLessThan(L1 + L2);
    expect(norm(E2)).toBeGreaterThan(L1 - L2);
    const t = poseFor(E2, phiBest);
    const a = arm(t);
    expect(norm(sub(a.E1, E1))).toBeLessThan(1e-9);
    // at that pose the stacked gradient Jᵀ [G₁ − E₁; G₂ − E₂] vanishes: a least-squares stationary point
    const J = new Matrix([...a.J1.to2DArray(), ...a.J2.to2DArray()]);
    const r = Matrix.columnVector([...sub(G1, a.E1), ...sub(G2_FAR, a.E2)]);
    expect(J.transpose().mmul(r).norm()).toBeLessThan(1e-4);
  });

  it('J₂ has a zero third column, J₁ a one-dimensional null space, so J₂P₁ has rank 1, and J₁(J₂P₁)⁺ = 0 (the second term leaves the hand still)', () => {
    for (const t of [HOME, [0.1, 1.2, -0.7], [-0.5, 0.3, 2]]) {
      const { J1, J2 } = arm(t);
      expect(Math.abs(J2.get(0, 2)) + Math.abs(J2.get(1, 2))).toBe(0);
      const P1 = Matrix.eye(3).sub(pseudoInverse(J1).mmul(J1));
      const sv = new SVD(P1, { autoTranspose: true }).diagonal;
      expect(sv.filter((s) => s > 1e-9).length).toBe(1); // trace of a projector: its rank
      const Jhat = J2.mmul(P1);
      const s = new SVD(Jhat, { autoTranspose: true }).diagonal;
      expect(s.filter((x) => x > 1e-9 * s[0]!).length).toBe(1);
      expect(J1.mmul(pseudoInverse(Jhat, 1e-10)).norm()).toBeLessThan(1e-12);
    }
  });
});

describe('the priority plot’s solves (the solver) against those numbers', () => {
  const chain = createChain(priorityArmSpec());

  it('at the exercises’ G₂ = (2.0, −0.4): hand first, the hand on G₁ and the wrist 1.2 m off; one level, 0.6 m each', () => {
    const prior = solvePriorityArm(chain, [G2_FAR[0]!, G2_FAR[1]!], true),
      flat = solvePriorityArm(chain, [G2_FAR[0]!, G2_FAR[1]!], false);
    expect(prior.handError).toBeLessThan(1e-6);
    expect(prior.wristError).toBeCloseTo(1.2, 6);
    expect(flat.handError).toBeCloseTo(0.6, 4);
    expect(flat.wristError).toBeCloseTo(0.6, 4);
    // the hands' errors, by the test's own FK of the solver's Θ
    expect(norm(sub(arm(prior.theta).E1, G1))).toBeLessThan(1e-6);
  });

  it('at the start G₂ = (0.4, 0.8): one level splits the gap, hand first puts it all on the wrist', () => {
    const g2 = [...PRIORITY_G2_START];
    const gap = norm(sub(g2, G1)) - L3;
    const prior = solvePriorityArm(chain, [g2[0]!, g2[1]!], true),
      flat = solvePriorityArm(chain, [g2[0]!, g2[1]!], false);
    expect(prior.handError).toBeLessThan(1e-6);
    expect(prior.wristError).toBeCloseTo(gap, 6);
    expect(flat.handError).toBeCloseTo(gap / 2, 4);
    expect(flat.wristError).toBeCloseTo(gap / 2, 4);
  });

  it('over a 0.2 m grid of G₂: hand first, the hand ends within 1e-6 of G₁, and the wrist at |‖G₂ − G₁‖ − l₃| where that point is within its reach, a stationary point within P₁', () => {
    let worstHand = 0,
      worstWrist = 0,
      worstGradient = 0,
      count = 0;
    for (let x = -2.2; x <= 2.21; x += 0.2)
      for (let y = -2.2; y <= 2.21; y += 0.2) {
        const g2: [number, number] = [x, y];
        const r = solvePriorityArm(chain, g2, true);
        const { E1, E2, J1, J2 } = arm(r.theta);
        worstHand = Math.max(worstHand, norm(sub(E1, G1)));
        const { gap, at } = wristBest(g2);
        if (norm(at) < L1 + L2 - 0.05 && norm(at) > L1 - L2 + 0.05) {
          worstWrist = Math.max(worstWrist, Math.abs(norm(sub(g2, E2)) - gap));
          const P1 = Matrix.eye(3).sub(pseudoInverse(J1).mmul(J1));
          const g = J2.mmul(P1)
            .transpose()
            .mmul(Matrix.columnVector(sub(g2, E2)));
          worstGradient = Math.max(worstGradient, g.norm());
          count++;
        }
      }
    console.log(
      `priority plot, ${count} grid G₂ with the wrist's best point in reach: hand ≤ ${worstHand.toExponential(2)} m off G₁, wrist ≤ ${worstWrist.toExponential(2)} m from |D − l₃|, ‖(J₂P₁)ᵀ(G₂ − E₂)‖ ≤ ${worstGradient.toExponential(2)}`,
    );
    expect(count).toBeGreaterThan(300);
    expect(worstHand).toBeLessThan(1e-6);
    expect(worstWrist).toBeLessThan(1e-6);
    expect(worstGradient).toBeLessThan(1e-6);
  }, 60_000);

  it('the defaults the text quotes: maxstep = the chain’s scale 3.1 m (1 + 0.8 + 0.5, and 0.8 to the wrist), λ = 0.05 × 3.1', () => {
    const spec = priorityArmSpec();
    const offsets = [
      ...spec.joints.map((j) => j.origin?.xyz ?? [0, 0, 0]),
      ...spec.effectors!.map((e) => e.origin!.xyz!),
    ];
    const sum = offsets.reduce((t, o) => t + norm([...o]), 0);
    expect(sum).toBeCloseTo(3.1, 12);
    expect(chain.scale).toBeCloseTo(sum, 12);
    const o = resolveOptions(chain, {}, 'several');
    expect(o.maxStep).toBeCloseTo(3.1, 12);
    expect(o.lambda).toBeCloseTo(0.155, 12);
    expect(o.priorityJointStep).toBe(0.1);
    expect(o.rcond).toBe(1e-10);
    expect(PRIORITY_NULL_CUTOFF).toBe(1e-9);
  });

  it('the text’s reason for λ = 1: with the default λ, a far G₂ leaves the hand off G₁ by more than 10⁻⁶ m', () => {
    const { lambda: _lambda, ...defaults } = PRIORITY_SOLVE_OPTIONS;
    expect(_lambda).toBe(1);
    let worst = 0;
    for (const g2 of [G2_FAR, [0.2, 1.5], [1.6, -0.6], [-0.5, 1.5]]) {
      const r = new IKSolver(chain, HOME, defaults)
        .setGoals([
          { effector: 'hand', position: [G1[0]!, G1[1]!, 0], priority: 1 },
          { effector: 'wrist', position: [g2[0]!, g2[1]!, 0], priority: 2 },
        ])
        .solve();
      worst = Math.max(worst, norm(sub(arm(Array.from(r.theta)).E1, G1)));
    }
    console.log(`default λ: the hand ends up to ${worst.toExponential(2)} m off G₁`);
    expect(worst).toBeGreaterThan(1e-4);
  });
});

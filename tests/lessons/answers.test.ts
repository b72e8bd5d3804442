/**
 * Every numeric answer in the lessons, recomputed from first principles: the lecture's formulas
 * in closed form (the two-link arm's x = l₁cos θ₁ + l₂cos(θ₁ + θ₂), its 2×2 Jacobian), a
 * forward kinematics written for the tests (tests/helpers/referenceFK.ts, ml-matrix products of
 * the chain's spec) with its finite-difference Jacobian, and ml-matrix's SVD and pseudoinverse.
 * None of it calls the solver, the lesson model or the claims that check the prose.
 *
 * The table must cover every numeric answer: a new exercise with `answer=` and no recomputation
 * here fails the first test. The answers are read from the built pages' sealed keys, as a
 * student's page reads them.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { Matrix, SVD, pseudoInverse } from 'ml-matrix';
import { compileLessons } from '../../build/lessons/site.ts';
import { unsealAnswerKey } from '../../src/model/lesson/answerKey.ts';
import { parseNumberOption } from '../../src/model/lesson/numberOption.ts';
import { createChain } from '../../src/solver/chain.ts';
import { presetByKey } from '../../src/solver/presets.ts';
import {
  Rx,
  Ry,
  Rz,
  finiteDifferenceJacobian,
  position,
  referenceFK,
  rotationVector,
} from '../helpers/referenceFK.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const lessons = compileLessons(`${ROOT}lessons`, ROOT);

/** lesson slug/exercise id → the answer and its tolerance, as the page will mark it. */
function numericAnswers(): Map<string, { answer: number; tol: number | null }> {
  const out = new Map<string, { answer: number; tol: number | null }>();
  for (const l of lessons) {
    for (const m of l.body.matchAll(/<section class="ik-exercise" id="ex-([^"]+)"([^>]*)>/g)) {
      const attrs = m[2];
      const key = unsealAnswerKey(/data-key="([^"]*)"/.exec(attrs)![1], m[1]);
      if (key.answer === undefined) continue;
      const tol = /data-opt-tol="([^"]*)"/.exec(attrs);
      out.set(`${l.slug}/${m[1]}`, {
        answer: parseNumberOption(key.answer),
        tol: tol ? parseNumberOption(tol[1]) : null,
      });
    }
  }
  return out;
}

// ------------------------------------------------------------------ the lecture's two-link arm
const L1 = 1,
  L2 = 0.7;
/** E = (l₁cos θ₁ + l₂cos(θ₁+θ₂), l₁sin θ₁ + l₂sin(θ₁+θ₂)) (slide 14). */
const fk2 = (t: number[]) => [
  L1 * Math.cos(t[0]) + L2 * Math.cos(t[0] + t[1]),
  L1 * Math.sin(t[0]) + L2 * Math.sin(t[0] + t[1]),
];
/** Its Jacobian, ∂E/∂θ, in closed form. */
const jac2 = (t: number[]) =>
  new Matrix([
    [-L1 * Math.sin(t[0]) - L2 * Math.sin(t[0] + t[1]), -L2 * Math.sin(t[0] + t[1])],
    [L1 * Math.cos(t[0]) + L2 * Math.cos(t[0] + t[1]), L2 * Math.cos(t[0] + t[1])],
  ]);
const sub = (a: number[], b: number[]) => a.map((x, i) => x - b[i]);
const norm = (a: number[]) => Math.hypot(...a);
/** The inverse of a 2×2 by its adjugate. */
const inv2 = (J: Matrix) => {
  const [a, b, c, d] = [J.get(0, 0), J.get(0, 1), J.get(1, 0), J.get(1, 1)],
    det = a * d - b * c;
  return new Matrix([
    [d / det, -b / det],
    [-c / det, a / det],
  ]);
};
const times = (M: Matrix, v: number[]) => M.mmul(Matrix.columnVector(v)).getColumn(0);
/** DLS: dΘ = Jᵀ(JJᵀ + λ²I)⁻¹ dX (slide 44). */
const dls2 = (J: Matrix, dX: number[], lambda: number) =>
  times(J.transpose().mmul(inv2(J.mmul(J.transpose()).add(Matrix.eye(2).mul(lambda ** 2)))), dX);

/** Full row rank of the finite-difference Jacobian's first `rows` rows at random poses (ml-matrix SVD). */
function nullity(preset: string, rows: number, seed: number): number[] {
  const p = presetByKey(preset),
    chain = createChain(p.spec),
    rand = mulberry32(seed);
  return Array.from({ length: 5 }, () => {
    const theta = randomTheta(rand, chain.lower, chain.upper);
    const fd = finiteDifferenceJacobian(chain, theta); // columns [v; ω]
    const J = new Matrix(Array.from({ length: rows }, (_, r) => fd.map((col) => col[r])));
    const s = new SVD(J, { autoTranspose: true }).diagonal;
    const rank = s.filter((x) => x > 1e-8 * s[0]).length;
    return chain.n - rank;
  });
}

// ------------------------------------------------------------ lesson 7.5: forces (τ = Jᵀ F)
/** τ = Jᵀ F on the two-link arm, from the closed-form J. */
const torques2 = (t: number[], F: number[]) => times(jac2(t).transpose(), F);
/** The σ of the two-link arm with links l₁, l₂ (ml-matrix SVD of its closed-form J). */
const sigmas2 = (t: number[], l1 = L1, l2 = L2) =>
  new SVD(
    new Matrix([
      [-l1 * Math.sin(t[0]) - l2 * Math.sin(t[0] + t[1]), -l2 * Math.sin(t[0] + t[1])],
      [l1 * Math.cos(t[0]) + l2 * Math.cos(t[0] + t[1]), l2 * Math.cos(t[0] + t[1])],
    ]),
  ).diagonal;
const FORCES: Record<string, () => number> = {
  // τ₁ holding 10 N up at θ = (0, 60°); the same from virtual work alone (central differences
  // of F·E(Θ), no Jacobian) and from the lever arm (the hand's x times the weight)
  '07-5-forces/hold': () => {
    const t = [0, Math.PI / 3],
      F = [0, 10],
      tau = torques2(t, F);
    const h = 1e-6,
      work = (th: number[]) => F[0] * fk2(th)[0] + F[1] * fk2(th)[1];
    expect((work([h, t[1]]) - work([-h, t[1]])) / (2 * h)).toBeCloseTo(tau[0], 8);
    expect(fk2(t)[0] * F[1]).toBeCloseTo(tau[0], 12);
    return tau[0];
  },
  // the product of the force ellipse's semi-axes at θ₂ = 30°: (1/σ₁)(1/σ₂)
  '07-5-forces/area': () => {
    const s = sigmas2([0.5, Math.PI / 6]);
    return 1 / (s[0] * s[1]);
  },
  // ∂ ln w/∂θ₂ at θ₂ = 60°, by central differences of ln σ₁σ₂ (the SVD, not the closed form
  // l₁l₂|sin θ₂|), checked against cot θ₂, and the same for doubled links
  '07-5-forces/dlogw': () => {
    const h = 1e-6,
      lnW = (t2: number, l = 1) => {
        const s = sigmas2([0.5, t2], l * L1, l * L2);
        return Math.log(s[0] * s[1]);
      };
    const d = (lnW(Math.PI / 3 + h) - lnW(Math.PI / 3 - h)) / (2 * h);
    expect(d).toBeCloseTo(1 / Math.tan(Math.PI / 3), 8);
    expect((lnW(Math.PI / 3 + h, 2) - lnW(Math.PI / 3 - h, 2)) / (2 * h)).toBeCloseTo(d, 8);
    return d;
  },
};

/** The leading flop terms of DLS's two forms for J of m rows and k = n − 1 columns (lesson 8). */
const leadingFlops = (m: number, k: number) => ({
  joint: m * k * k + k ** 3 / 3,
  task: k * m * m + m ** 3 / 3,
});

// ------------------------------------------------------------------ lesson 10.5: the Puma's solutions
/** The Puma's DH table as the lesson uses it (Corke's mdl_puma560): the shoulder offset d₃. */
const PUMA_D3 = 0.15005;
/** The roots of f on [a, b): a scan of `steps` cells, each sign change refined by bisection. */
function roots(f: (x: number) => number, a: number, b: number, steps = 3600): number[] {
  const out: number[] = [];
  const h = (b - a) / steps;
  for (let i = 0; i < steps; i++) {
    let lo = a + i * h,
      hi = lo + h;
    if (Math.sign(f(lo)) === Math.sign(f(hi))) continue;
    for (let k = 0; k < 80; k++) {
      const mid = (lo + hi) / 2;
      if (Math.sign(f(mid)) === Math.sign(f(lo))) lo = mid;
      else hi = mid;
    }
    out.push((lo + hi) / 2);
  }
  return out;
}
/** The wrist's three DH transforms, Rz(θ₄)Rx(π/2) · Rz(θ₅)Rx(−π/2) · Rz(θ₆) (α₄ = π/2, α₅ = −π/2). */
const wristR = (t4: number, t5: number, t6: number) =>
  Rz(t4)
    .mmul(Rx(Math.PI / 2))
    .mmul(Rz(t5))
    .mmul(Rx(-Math.PI / 2))
    .mmul(Rz(t6))
    .subMatrix(0, 2, 0, 2);
const maxGap = (A: Matrix, B: Matrix) => Math.max(...A.sub(B).abs().to1DArray());

const recompute: Record<string, () => number> = {
  // lesson 1: the lamp, by the test's own FK of its spec
  '01-keyframes/upright': () =>
    position(referenceFK(createChain(presetByKey('lamp').spec), [0, 0, 0, 0]).end)[2],
  // lesson 1: the angle of the naive Euler halfway R_y(90°)R_x(90°), from tr R = 1 + 2 cos α
  '01-keyframes/euler-half': () => {
    const R = Ry(Math.PI / 2)
      .mmul(Rx(Math.PI / 2))
      .subMatrix(0, 2, 0, 2);
    return (Math.acos((R.trace() - 1) / 2) * 180) / Math.PI;
  },
  '01-keyframes/spin': () => {
    const p = presetByKey('lamp');
    return position(referenceFK(createChain(p.spec), [Math.PI / 2, ...p.home.slice(1)]).end)[1];
  },
  // lesson 2: slide 14's formula
  '02-forward-kinematics/ninety': () => fk2([Math.PI / 2, -Math.PI / 2])[0],
  '02-forward-kinematics/elbow': () => L1 * Math.cos(Math.PI / 3),
  // lesson 3: cos θ₂ = (x² + y² − l₁² − l₂²)/(2 l₁ l₂) at G = (1, 1)
  '03-two-link-arm/bend': () => Math.acos((2 - L1 ** 2 - L2 ** 2) / (2 * L1 * L2)),
  // lesson 4: v₁ = z × (P_n − P₁) at Θ = (0, π/2): x component −y_E
  '04-jacobian/column': () => jac2([0, Math.PI / 2]).get(0, 0),
  // lesson 4: the telescope's slide column, ∂E_x/∂θ₂ at Θ = (60°, 0.8, −45°), a central difference
  // of the test's own FK of its spec (slide: a translation θ₂ along the local x-axis), which must
  // also be the closed form's: E = θ₂(cos θ₁, sin θ₁) + l₃(cos(θ₁ + θ₃), sin(θ₁ + θ₃)), ∂E/∂θ₂ = (cos θ₁, sin θ₁)
  '04-jacobian/slide-column': () => {
    const t = [Math.PI / 3, 0.8, -Math.PI / 4];
    const fd = finiteDifferenceJacobian(createChain(presetByKey('telescope').spec), t);
    expect(fd[1][1]).toBeCloseTo(Math.sin(t[0]), 8);
    // no z velocity and no rotation: the column is (a, 0)
    for (const x of fd[1].slice(2)) expect(Math.abs(x)).toBeLessThan(1e-8);
    return fd[1][0];
  },
  // lesson 5: x = Aᵀ(AAᵀ)⁻¹B for A = [1 2], B = 5
  '05-inverting/minnorm': () =>
    pseudoInverse(new Matrix([[1, 2]]))
      .mmul(new Matrix([[5]]))
      .get(1, 0),
  // lesson 5: κ(JJᵀ) for a J with κ(J) = 10⁴ (ml-matrix SVD of JJᵀ, J = R·diag(1, 10⁻⁴), R a rotation)
  '05-inverting/kappa-squared': () => {
    const c = Math.cos(0.3),
      s = Math.sin(0.3);
    const J = new Matrix([
      [c, -s],
      [s, c],
    ]).mmul(
      new Matrix([
        [1, 0],
        [0, 1e-4],
      ]),
    );
    const d = new SVD(J.mmul(J.transpose())).diagonal;
    return d[0] / d[1];
  },
  // lesson 6: one pseudoinverse step from (0.5, 1) toward G = (1.2, 0.6), half of G − E: ‖f(Θ + dΘ) − (E + dX)‖
  '06-iterating/half': () => {
    const t = [0.5, 1],
      E = fk2(t),
      dX = sub([1.2, 0.6], E).map((x) => 0.5 * x);
    const t2 = sub(
      t,
      times(inv2(jac2(t)), dX).map((x) => -x),
    );
    return norm(
      sub(
        fk2(t2),
        E.map((e, i) => e + dX[i]),
      ),
    );
  },
  // lesson 6: the same step limited to ‖dX‖ = 0.15 along G − E; ‖G − E‖ after it
  '06-iterating/clamped': () => {
    const t = [0.5, 1],
      G = [1.2, 0.6],
      E = fk2(t),
      d = sub(G, E),
      dX = d.map((x) => (0.15 * x) / norm(d));
    const t2 = t.map((x, i) => x + times(inv2(jac2(t)), dX)[i]);
    return norm(sub(G, fk2(t2)));
  },
  // lesson 7: κ = σ_max/σ_min of the right-angle J; σ₁σ₂ = |det J| at 30°; ‖dΘ‖ = 0.01/σ_min at θ₂ = 0.01
  '07-singularities/kappa90': () => {
    const s = new SVD(
      new Matrix([
        [-0.7, -0.7],
        [1, 0],
      ]),
    ).diagonal;
    return s[0] / s[1];
  },
  '07-singularities/manip': () => {
    const s = new SVD(jac2([0.3, Math.PI / 6])).diagonal;
    return s[0] * s[1];
  },
  // Eckart–Young: ΔJ = −σ_min u_min v_minᵀ makes J singular, and has 2-norm σ_min
  '07-singularities/nearest': () => {
    const J = new Matrix([
        [2, 0],
        [0, 0.01],
      ]),
      f = new SVD(J);
    const s = f.diagonal[1],
      u = f.leftSingularVectors.getColumnVector(1),
      v = f.rightSingularVectors.getColumnVector(1);
    const singular = J.sub(u.mmul(v.transpose()).mul(s));
    expect(
      Math.abs(singular.get(0, 0) * singular.get(1, 1) - singular.get(0, 1) * singular.get(1, 0)),
    ).toBeLessThan(1e-15);
    return new SVD(u.mmul(v.transpose()).mul(s)).diagonal[0];
  },
  '07-singularities/blowup': () => {
    const s = new SVD(jac2([0.5, 0.01])).diagonal;
    return 0.01 / s[1];
  },
  // lesson 8: φ = σ/(σ² + λ²), and its maximum 1/(2λ) found numerically over σ
  '08-damped-least-squares/gain': () => 0.01 / (0.01 ** 2 + 0.1 ** 2),
  '08-damped-least-squares/maxgain': () => {
    let best = 0;
    for (let s = 1e-4; s < 1; s *= 1.0001) best = Math.max(best, s / (s * s + 0.05 ** 2));
    return best;
  },
  // lesson 8: DLS by (JᵀJ + λ²I)⁻¹Jᵀ dX against Jᵀ(JJᵀ + λ²I)⁻¹ dX for 20 joints and 2 rows, by
  // the leading flop terms m(n−1)² + (n−1)³/3 and (n−1)m² + m³/3 (checked against counted
  // loops in the describe block below)
  '08-damped-least-squares/dls-cost': () => leadingFlops(2, 20).joint / leadingFlops(2, 20).task,
  // lesson 11: fixed-λ DLS near the goal shrinks direction i by λ²/(σ_i² + λ²) per iteration;
  // measured here on a 1×1 J = [σ] from first principles: e ← e − J φ e with φ = σ/(σ² + λ²)
  '11-other-methods/dls-rate': () => {
    const sigma = 0.3,
      lambda = 0.1,
      e = 1;
    return e - sigma * (sigma / (sigma ** 2 + lambda ** 2)) * e;
  },
  // lesson 12: the stiff lamp swaying on its base hinge from θ₂ = −0.5 to 0.5: the shade at the
  // middle frame (θ₂ = 0, the angles' midpoint) from the chord between its key positions, by the
  // test's own FK; and the circle’s sagitta d(1 − cos ½Δ) it must equal
  '12-posing-luxo/sag': () => {
    const chain = createChain(presetByKey('lamp').spec);
    const tip = (t2: number) => position(referenceFK(chain, [0, t2, 0, 0]).end);
    const a = tip(-0.5),
      b = tip(0.5),
      m = tip(0);
    const ab = sub(b, a),
      am = sub(m, a),
      u = am.reduce((x, v, i) => x + v * ab[i], 0) / norm(ab) ** 2;
    const d = norm(am.map((v, i) => v - u * ab[i]));
    expect(d).toBeCloseTo(Math.hypot(0.9, 0.18) * (1 - Math.cos(0.5)), 12);
    return d;
  },
  // lesson 9: dim null J = n − rank for arm7's three linear rows; (I − J⁺J)₁₁ for J = [1 1 1]
  '09-redundancy/arm7-null': () => {
    const d = nullity('arm7', 3, 9001);
    expect(new Set(d).size).toBe(1);
    return d[0];
  },
  // lesson 10.7: the Panda's stretched elbow, from its URDF's origins read here: joint 4 sits
  // (x₄, |y₃|) = (0.0825, 0.316) from joint 2 across and along the upper arm, the wrist (joint 5's
  // origin) (|x₅|, y₅) = (0.0825, 0.384) from joint 4; the two offset links line up, and
  // |P₂ − P₅| is largest, at |θ₄| = atan(x₄/|y₃|) + atan(|x₅|/y₅). The bend that maximises the
  // distance is found on a 0.001° grid of the planar triangle too, as a check of the closed form.
  '10-7-real-arm/panda-stretch': () => {
    const urdf = readFileSync(`${ROOT}/public/robots/panda/panda_arm_hand.urdf`, 'utf8');
    const xyz = (joint: string) =>
      new RegExp(`<joint name="${joint}"[\\s\\S]*?<origin[^>]*xyz="([^"]+)"`)
        .exec(urdf)![1]!
        .split(/\s+/)
        .map(Number);
    const [, y3] = xyz('panda_joint3'),
      [x4] = xyz('panda_joint4'),
      [x5, y5] = xyz('panda_joint5');
    const closed =
      (Math.atan(x4! / Math.abs(y3!)) + Math.atan(Math.abs(x5!) / y5!)) * (180 / Math.PI);
    // in the arm's plane: P₄ = (x₄, |y₃|), P₅ = P₄ + R(−θ₄)·(x₅, y₅)
    let best = 0,
      at = 0;
    for (let d = 0; d <= 90; d += 0.001) {
      const t = (d * Math.PI) / 180;
      const px = x4! + Math.cos(t) * x5! + Math.sin(t) * y5!,
        py = Math.abs(y3!) - Math.sin(t) * x5! + Math.cos(t) * y5!;
      if (Math.hypot(px, py) > best) [best, at] = [Math.hypot(px, py), d];
    }
    expect(Math.abs(at - closed)).toBeLessThan(0.002);
    return closed;
  },
  // planar3 with joint 2 held: the two columns left, rank 2 at random poses, null space 2 − 2
  '09-redundancy/held': () => {
    const chain = createChain(presetByKey('planar3').spec),
      rand = mulberry32(9003);
    const d = Array.from({ length: 5 }, () => {
      const fd = finiteDifferenceJacobian(chain, randomTheta(rand, chain.lower, chain.upper));
      const J = new Matrix([0, 1].map((r) => [fd[0][r], fd[2][r]]));
      const s = new SVD(J).diagonal;
      return 2 - s.filter((x) => x > 1e-8 * s[0]).length;
    });
    expect(new Set(d).size).toBe(1);
    return d[0];
  },
  '09-redundancy/projector': () => {
    const J = new Matrix([[1, 1, 1]]);
    return Matrix.eye(3).sub(pseudoInverse(J).mmul(J)).get(0, 0);
  },
  // lesson 9, two goals (planar3, l₃ = 0.5, the hand's G₁ = (1.2, 1.1), the wrist's G₂ = (2, −0.4);
  // tests/lessons/priority.test.ts checks that the arm can take both poses): hand first, the
  // hand on G₁ puts the wrist on the circle ‖E₂ − G₁‖ = l₃, whose nearest point to G₂ is sought
  '09-redundancy/priority-wrist': () => {
    let best = Infinity;
    for (let i = 0; i < 100_000; i++) {
      const a = (2 * Math.PI * i) / 100_000;
      best = Math.min(
        best,
        norm(sub([2, -0.4], [1.2 + 0.5 * Math.cos(a), 1.1 + 0.5 * Math.sin(a)])),
      );
    }
    return best;
  },
  // one level: least ‖G₁ − E₁‖² + ‖G₂ − E₂‖² with ‖E₁ − E₂‖ = l₃; for link 3's direction d the
  // best wrist is the midpoint E₂ = (G₁ − l₃d + G₂)/2, and the hand's error at the best d
  '09-redundancy/priority-split': () => {
    const G1 = [1.2, 1.1],
      G2 = [2, -0.4];
    let best = { cost: Infinity, hand: NaN };
    for (let i = 0; i < 100_000; i++) {
      const a = (2 * Math.PI * i) / 100_000,
        d = [0.5 * Math.cos(a), 0.5 * Math.sin(a)];
      const E2 = G1.map((g, k) => (g - d[k] + G2[k]) / 2),
        E1 = E2.map((e, k) => e + d[k]);
      const cost = norm(sub(G1, E1)) ** 2 + norm(sub(G2, E2)) ** 2;
      if (cost < best.cost) best = { cost, hand: norm(sub(G1, E1)) };
    }
    return best.hand;
  },
  // lesson 10: the rotation vector of a quarter turn about z (from its matrix); puma6's six rows
  '10-orientation/rotvec': () => norm(rotationVector(Rz(Math.PI / 2).subMatrix(0, 2, 0, 2))),
  // lesson 10.5: θ₁ of the right arm for the wrist centre C = (0.3, 0.4, 0.2): the roots of
  // s₁C_x − c₁C_y = d₃ (the offset, checked on the test's FK of puma6 below) with u = c₁C_x + s₁C_y > 0
  '10-5-many-solutions/shoulder': () => {
    const chain = createChain(presetByKey('puma6').spec);
    // the offset equation holds for the chain: the tool origin (the wrist centre) at any pose
    const rand = mulberry32(10501);
    for (let k = 0; k < 5; k++) {
      const t = randomTheta(rand, chain.lower, chain.upper);
      const [x, y] = position(referenceFK(chain, t).end);
      expect(Math.sin(t[0]) * x - Math.cos(t[0]) * y).toBeCloseTo(PUMA_D3, 12);
    }
    const [cx, cy] = [0.3, 0.4];
    const right = roots(
      (t) => Math.sin(t) * cx - Math.cos(t) * cy - PUMA_D3,
      -Math.PI,
      Math.PI,
    ).filter((t) => Math.cos(t) * cx + Math.sin(t) * cy > 0);
    expect(right).toHaveLength(1);
    return (right[0] * 180) / Math.PI;
  },
  // the flipped twin of the wrist (30°, 40°, −50°): the other root of cos θ₅ = W₃₃, then θ₄ from
  // the third column (−c₄s₅, −s₄s₅) and θ₆ from what is left, each checked on the DH product
  '10-5-many-solutions/flip': () => {
    const d = Math.PI / 180;
    const W = wristR(30 * d, 40 * d, -50 * d);
    const t5 = -Math.acos(W.get(2, 2));
    const t4 = Math.atan2(-W.get(1, 2) / Math.sin(t5), -W.get(0, 2) / Math.sin(t5));
    const rest = wristR(t4, t5, 0).transpose().mmul(W);
    const t6 = Math.atan2(rest.get(1, 0), rest.get(0, 0));
    expect(maxGap(wristR(t4, t5, t6), W)).toBeLessThan(1e-12);
    expect(Math.abs(t5 - 40 * d)).toBeGreaterThan(1); // the twin, not the pose itself
    return t6 / d;
  },
  // planar3 with a goal for (x, y, φ): for random goals made by the test's FK, the elbow angles
  // θ₁ that put the second joint l₂ from W = G − l₃(cos φ, sin φ), counted by a scan; each root
  // completed to (θ₁, θ₂, θ₃) reaches (x, y, φ) by the same FK
  '10-5-many-solutions/planar-pose': () => {
    const chain = createChain(presetByKey('planar3').spec);
    const [l1, l2, l3] = [1, 0.8, 0.5];
    const rand = mulberry32(10502);
    const counts = Array.from({ length: 8 }, () => {
      const t = [0, 1, 2].map(() => (2 * rand() - 1) * Math.PI);
      const E = referenceFK(chain, t).end;
      const [x, y] = position(E);
      const phi = Math.atan2(E.get(1, 0), E.get(0, 0));
      const w = [x - l3 * Math.cos(phi), y - l3 * Math.sin(phi)];
      const found = roots(
        (a) => Math.hypot(w[0] - l1 * Math.cos(a), w[1] - l1 * Math.sin(a)) - l2,
        -Math.PI,
        Math.PI,
      );
      for (const a of found) {
        const b = Math.atan2(w[1] - l1 * Math.sin(a), w[0] - l1 * Math.cos(a)) - a;
        const F = referenceFK(chain, [a, b, phi - a - b]).end;
        expect(norm(sub(position(F).slice(0, 2), [x, y]))).toBeLessThan(1e-9);
        expect(Math.abs(Math.atan2(F.get(1, 0), F.get(0, 0)) - phi)).toBeLessThan(1e-9);
      }
      return found.length;
    });
    expect(new Set(counts).size).toBe(1);
    return counts[0];
  },
  '10-orientation/puma-null': () => {
    const d = nullity('puma6', 6, 9002);
    expect(new Set(d).size).toBe(1);
    return d[0];
  },
  ...FORCES,
};

describe('every numeric answer, recomputed from first principles', () => {
  const answers = numericAnswers();

  it('each numeric answer in the lessons has a recomputation here, and each recomputation an answer', () => {
    expect([...answers.keys()].sort()).toEqual(Object.keys(recompute).sort());
  });

  for (const [where, f] of Object.entries(recompute)) {
    it(`${where}: the lesson's answer is the recomputed value, within the exercise's tolerance`, () => {
      const a = answers.get(where);
      expect(a, `${where} is not a numeric exercise of the lessons`).toBeDefined();
      const v = f();
      expect(Number.isFinite(v)).toBe(true);
      // the page's default tolerance is 0.5% of the answer (answer.ts); tol=0 is exact (a count)
      const tol = a!.tol ?? Math.max(1e-9, 0.005 * Math.abs(a!.answer));
      expect(
        Math.abs(v - a!.answer),
        `${where}: recomputed ${v}, the lesson says ${a!.answer}`,
      ).toBeLessThanOrEqual(tol + 1e-12);
    });
  }
});

describe('lesson 8 probe-land: λ = 0.2 lands closer to G than λ = 0.085, with the larger linear residual', () => {
  it('one DLS step from (0.4, 0.25) toward G = (1.2, 1.0), in closed form', () => {
    const t = [0.4, 0.25],
      G = [1.2, 1.0],
      E = fk2(t),
      dX = sub(G, E),
      J = jac2(t);
    // the figure's largest step is the reach, 1.7, longer than ‖G − E‖: dX is all of G − E
    expect(norm(dX)).toBeLessThan(1.7);
    const land = (lambda: number) => {
      const dT = dls2(J, dX, lambda);
      return {
        miss: norm(sub(G, fk2(t.map((x, i) => x + dT[i])))),
        track: norm(sub(times(J, dT), dX)),
        dtheta: norm(dT),
      };
    };
    const a = land(0.085),
      b = land(0.2);
    expect(b.track).toBeGreaterThan(a.track);
    expect(b.miss).toBeLessThan(a.miss);
    // the numbers the exercise quotes
    expect(a.miss).toBeCloseTo(0.115, 3);
    expect(b.miss).toBeCloseTo(0.075, 3);
    expect(a.track).toBeCloseTo(0.066, 3);
    expect(b.track).toBeCloseTo(0.12, 3);
    expect(a.dtheta).toBeCloseTo(0.877, 3);
    expect(b.dtheta).toBeCloseTo(0.329, 3);
  });
});

describe('lesson 7.5: the numbers its text and feedback state plainly', () => {
  const deg = Math.PI / 180;
  it('the hold exercise: J at (0, 60°), τ = (13.5, 3.5), and the foreseen wrong numbers', () => {
    const t = [0, 60 * deg],
      J = jac2(t);
    expect([J.get(0, 0), J.get(0, 1), J.get(1, 0), J.get(1, 1)].map((x) => +x.toFixed(3))).toEqual([
      -0.606, -0.606, 1.35, 0.35,
    ]);
    const tau = torques2(t, [0, 10]);
    expect(tau[0]).toBeCloseTo(13.5, 12);
    // "wrong 3.5": the elbow's τ₂, the forearm's horizontal lever arm 0.35 × 10
    expect(tau[1]).toBeCloseTo(3.5, 12);
    expect(fk2(t)[0] - L1 * Math.cos(t[0])).toBeCloseTo(0.35, 12);
    // "wrong -6.06": F dotted with the top row of J instead of a column
    expect(J.get(0, 0) * 0 + J.get(0, 1) * 10).toBeCloseTo(-6.06, 2);
  });

  it('the start pose (0.5, 1): u₁ roughly across the line from the shoulder to E, u₂ roughly along it', () => {
    const t = [0.5, 1],
      E = fk2(t),
      u = new SVD(jac2(t)).leftSingularVectors;
    const along = (i: number) => Math.abs(u.get(0, i) * E[0] + u.get(1, i) * E[1]) / norm(E);
    // within 10° of across (cos 80°) and of along (cos 10°)
    expect(along(0)).toBeLessThan(Math.cos(80 * deg));
    expect(along(1)).toBeGreaterThan(Math.cos(10 * deg));
  });

  it('the stretched arm: G = (1.62, 0.5) is 1.695 from the shoulder, at 17.2°', () => {
    expect(Math.hypot(1.62, 0.5)).toBeCloseTo(1.695, 3);
    expect(Math.hypot(1.62, 0.5)).toBeLessThan(L1 + L2);
    expect(Math.atan2(0.5, 1.62) / deg).toBeCloseTo(17.2, 1);
  });

  it('the bones task: σ₂ < 0.1 for θ₂ up to 15°, not at 16°; 10 N along the arm at 10° costs 0.66 N·m', () => {
    for (let d = 0.5; d <= 15; d += 0.5) expect(sigmas2([0.5, d * deg])[1]).toBeLessThan(0.1);
    expect(sigmas2([0.5, 16 * deg])[1]).toBeGreaterThan(0.1);
    // along u₂ a force of size f costs torques of length σ₂ f: ‖Jᵀ(f u₂)‖
    const f = new SVD(jac2([0.5, 10 * deg]));
    const u2 = f.leftSingularVectors.getColumn(1);
    expect(
      norm(
        torques2(
          [0.5, 10 * deg],
          u2.map((x) => 10 * x),
        ),
      ),
    ).toBeCloseTo(0.66, 2);
    // at θ₂ = 0.1 rad one N·m holds 1/σ₂ ≈ 26 N along the arm
    expect(Math.round(1 / sigmas2([0.5, 0.1])[1])).toBe(26);
  });

  it('the measures: w largest at 90°, 1/κ largest near 135° (0.986); isotropy exactly when l₁ = √2 l₂', () => {
    let bestW = 0,
      atW = 0,
      bestR = 0,
      atR = 0;
    for (let d = 0.1; d < 180; d += 0.1) {
      const s = sigmas2([0.5, d * deg]);
      if (s[0] * s[1] > bestW) [bestW, atW] = [s[0] * s[1], d];
      if (s[1] / s[0] > bestR) [bestR, atR] = [s[1] / s[0], d];
    }
    expect(atW).toBeCloseTo(90, 0);
    expect(bestW).toBeCloseTo(0.7, 6);
    expect(Math.abs(atR - 135)).toBeLessThan(2);
    expect(bestR).toBeCloseTo(0.986, 3);
    // never quite isotropic (κ > 1 everywhere), while l₁ = √2·l₂ is, at 135°, and at no other l₁
    expect(bestR).toBeLessThan(0.99);
    const iso = sigmas2([0.5, 135 * deg], Math.SQRT2 * L2, L2);
    expect(iso[1] / iso[0]).toBeCloseTo(1, 12);
    for (const l1 of [1.3 * L2, 1.5 * L2]) {
      let best = 0;
      for (let d = 0.1; d < 180; d += 0.1) {
        const s = sigmas2([0.5, d * deg], l1, L2);
        best = Math.max(best, s[1] / s[0]);
      }
      expect(best).toBeLessThan(0.999);
    }
    expect(Math.SQRT2 * L2).toBeCloseTo(0.99, 2);
  });

  it('the scale exercise: doubling the links makes w four times as large and leaves 1/κ', () => {
    for (const t of [
      [0.5, 1],
      [0, 60 * deg],
      [-1, 2.5],
    ]) {
      const a = sigmas2(t),
        b = sigmas2(t, 2 * L1, 2 * L2);
      expect((b[0] * b[1]) / (a[0] * a[1])).toBeCloseTo(4, 12);
      expect(b[1] / b[0]).toBeCloseTo(a[1] / a[0], 12);
    }
  });
});

describe('lesson 1: Euler angles are not unique, and the naive in-between depends on the triple', () => {
  // R = R_z(yaw) R_y(pitch) R_x(roll); the angle of a rotation from tr R = 1 + 2 cos α, its tilt
  // from R₃₃ = cos(angle between the body's z-axis and the world's)
  const rpy = (roll: number, pitch: number, yaw: number) =>
    Rz(yaw).mmul(Ry(pitch)).mmul(Rx(roll)).subMatrix(0, 2, 0, 2);
  const deg = 180 / Math.PI;
  const angle = (R: Matrix) => Math.acos(Math.min(1, Math.max(-1, (R.trace() - 1) / 2))) * deg;
  const tilt = (R: Matrix) => Math.acos(Math.min(1, Math.max(-1, R.get(2, 2)))) * deg;

  it('(180°, 180°, 0°) and (0°, 0°, 180°) are the same orientation, key B', () => {
    const a = rpy(Math.PI, Math.PI, 0),
      b = rpy(0, 0, Math.PI);
    for (let r = 0; r < 3; r++)
      for (let c = 0; c < 3; c++) expect(a.get(r, c)).toBeCloseTo(b.get(r, c), 12);
  });

  it('from (0°, 0°, 180°) the naive in-between is a steady turn about z; from (180°, 180°, 0°) it tips over', () => {
    for (const t of [0.25, 0.5, 0.75]) {
      const yawOnly = rpy(0, 0, Math.PI * t);
      expect(angle(yawOnly)).toBeCloseTo(180 * t, 9); // slerp's angle, about z
      expect(tilt(yawOnly)).toBeCloseTo(0, 9);
    }
    const half = rpy(Math.PI / 2, Math.PI / 2, 0);
    expect(angle(half)).toBeCloseTo(120, 9);
    expect(tilt(half)).toBeCloseTo(90, 9);
  });
});

describe('lesson 10 weigh-first: at w = 0.1 one DLS step serves the position first, at w = 1 the rotation', () => {
  // arm7 from its home pose toward G = (0, 0, 1.05) with the tool tilted 45° about y, by the test's
  // own FK and finite-difference Jacobian: dΘ = (WJ)ᵀ(WJ (WJ)ᵀ + λ²I)⁻¹ W dX (slide 44 on the
  // weighted rows), dX = (G − E; rotation vector of R_G R_Eᵀ), λ = 0.05 × the sum of the link lengths
  const spec = presetByKey('arm7').spec,
    chain = createChain(spec),
    theta0 = presetByKey('arm7').home;
  const reach =
    spec.joints.slice(1).reduce((s, j) => s + Math.hypot(...(j.origin?.xyz ?? [0, 0, 0])), 0) +
    Math.hypot(...(spec.tool?.xyz ?? [0, 0, 0]));
  const lambda = 0.05 * reach;
  const errors = (t: number[], G: number[], RG: Matrix) => {
    const T = referenceFK(chain, t).end;
    const dp = sub(G, position(T)),
      rv = rotationVector(RG.mmul(T.subMatrix(0, 2, 0, 2).transpose()));
    return { dX: [...dp, ...rv], pos: norm(dp), rot: norm(rv) };
  };
  const weighted = (t: number[], w: number) => {
    const fd = finiteDifferenceJacobian(chain, t);
    return new Matrix([0, 1, 2, 3, 4, 5].map((r) => fd.map((c) => c[r] * (r < 3 ? 1 : w))));
  };
  const step = (t: number[], G: number[], RG: Matrix, w: number) => {
    const J = weighted(t, w),
      e = errors(t, G, RG),
      WdX = e.dX.map((x, r) => x * (r < 3 ? 1 : w));
    // the figure's largest step is the chain's scale: ‖W dX‖ must be within it for dX to be whole
    expect(norm(WdX)).toBeLessThan(reach);
    const A = J.mmul(J.transpose()).add(Matrix.eye(6).mul(lambda ** 2));
    const dTheta = times(J.transpose().mmul(pseudoInverse(A)), WdX);
    return { dTheta, after: t.map((x, i) => x + dTheta[i]) };
  };
  const G = [0, 0, 1.05],
    RG = Ry(Math.PI / 4).subMatrix(0, 2, 0, 2);

  it('the quoted start errors, and a step short of every joint limit', () => {
    const e = errors(theta0, G, RG);
    expect(e.pos).toBeCloseTo(0.078, 3);
    expect(e.rot).toBeCloseTo(0.585, 3);
    const { dTheta, after } = step(theta0, G, RG, 0.1);
    expect(norm(dTheta)).toBeCloseTo(0.67, 2);
    after.forEach((x, j) => {
      expect(x).toBeGreaterThan(chain.lower[j]);
      expect(x).toBeLessThan(chain.upper[j]);
    });
  });

  it('w = 0.1: position 0.078 → 0.012, rotation 0.585 → 0.20; w = 1: 0.022 and 0.003, the other way round', () => {
    const e0 = errors(theta0, G, RG);
    const a = errors(step(theta0, G, RG, 0.1).after, G, RG),
      b = errors(step(theta0, G, RG, 1).after, G, RG);
    step(theta0, G, RG, 1).after.forEach((x, j) => {
      expect(x).toBeGreaterThan(chain.lower[j]);
      expect(x).toBeLessThan(chain.upper[j]);
    });
    expect(a.pos).toBeCloseTo(0.012, 3);
    expect(a.rot).toBeCloseTo(0.2, 2);
    expect(b.pos).toBeCloseTo(0.022, 3);
    expect(b.rot).toBeCloseTo(0.003, 3);
    expect(1 - a.pos / e0.pos).toBeGreaterThan(1 - a.rot / e0.rot);
    expect(1 - b.rot / e0.rot).toBeGreaterThan(1 - b.pos / e0.pos);
  });

  it('w = 0.1: the three smallest σ of WJ (0.17, 0.084, 0.046, against λ = 0.055) are the directions that turn the hand', () => {
    expect(lambda).toBeCloseTo(0.055, 3);
    const f = new SVD(weighted(theta0, 0.1), { autoTranspose: true }),
      U = f.leftSingularVectors;
    expect(f.diagonal.slice(3).map((s) => +s.toFixed(3))).toEqual([0.172, 0.084, 0.046]);
    for (const i of [3, 4, 5])
      expect(Math.hypot(U.get(3, i), U.get(4, i), U.get(5, i))).toBeGreaterThan(0.95);
    for (const i of [0, 1, 2])
      expect(Math.hypot(U.get(3, i), U.get(4, i), U.get(5, i))).toBeLessThan(0.3);
  });

  it('toward the first figure’s far goal the same step would carry two joints (4 and 6) past their limits', () => {
    // G = (0.5, 0.2, 0.6), the tool straight down: R_G = R_y(π)
    const far = step(theta0, [0.5, 0.2, 0.6], Ry(Math.PI).subMatrix(0, 2, 0, 2), 0.1);
    expect(norm(far.dTheta)).toBeGreaterThan(3);
    const past = far.after.flatMap((x, j) =>
      x > chain.upper[j] || x < chain.lower[j] ? [j + 1] : [],
    );
    expect(past).toEqual([4, 6]);
  });
});

describe('lesson 8, two forms of DLS: the same step, and the flops the lesson counts', () => {
  /** Flops of the upper triangle of the Gram matrix of the c columns of an r × c matrix, counted. */
  const gramFlops = (r: number, c: number) => {
    let f = 0;
    for (let i = 0; i < c; i++)
      for (let j = i; j < c; j++) for (let t = 0; t < r; t++) f += t === 0 ? 1 : 2; // a product, and an addition after the first
    return f;
  };
  /** Flops of a p × p Cholesky factorization (the loops of a textbook L Lᵀ), counted. */
  const choleskyFlops = (p: number) => {
    let f = 0;
    for (let j = 0; j < p; j++) {
      f += 2 * j + 1; // d −= Σ l_jk², then √d
      for (let i = j + 1; i < p; i++) f += 2 * j + 1; // v −= Σ l_ik l_jk, then v / l_jj
    }
    return f;
  };

  it('the leading terms are what the loops count, for large sizes (within 2 %)', () => {
    for (const [m, k] of [
      [60, 400],
      [400, 60],
    ]) {
      const joint = gramFlops(m, k) + choleskyFlops(k),
        task = gramFlops(k, m) + choleskyFlops(m),
        lead = leadingFlops(m, k);
      expect(joint / lead.joint).toBeGreaterThan(0.98);
      expect(joint / lead.joint).toBeLessThan(1.02);
      expect(task / lead.task).toBeGreaterThan(0.98);
      expect(task / lead.task).toBeLessThan(1.02);
    }
  });

  it('arm7 with an orientation goal: about 408 flops against 324; the 20-joint chain’s m×m form is the cheaper by the counted loops too', () => {
    const a = leadingFlops(6, 7);
    expect(Math.round(a.joint)).toBe(408);
    expect(Math.round(a.task)).toBe(324);
    // counted exactly (lower-order terms and all), the 2×2 system still wins by more than 20×
    expect(
      (gramFlops(2, 20) + choleskyFlops(20)) / (gramFlops(20, 2) + choleskyFlops(2)),
    ).toBeGreaterThan(20);
  });

  it('the push-through identity: (JᵀJ + λ²I)⁻¹Jᵀ = Jᵀ(JJᵀ + λ²I)⁻¹, on random fat and tall J (ml-matrix)', () => {
    const rand = mulberry32(8008);
    for (const [m, k] of [
      [2, 20],
      [6, 7],
      [6, 4],
    ]) {
      const J = new Matrix(
        Array.from({ length: m }, () => Array.from({ length: k }, () => rand() * 2 - 1)),
      );
      const l2 = 0.085 ** 2;
      const left = pseudoInverse(J.transpose().mmul(J).add(Matrix.eye(k).mul(l2))).mmul(
        J.transpose(),
      );
      const right = J.transpose().mmul(
        pseudoInverse(J.mmul(J.transpose()).add(Matrix.eye(m).mul(l2))),
      );
      expect(left.sub(right).norm('max')).toBeLessThan(1e-9);
    }
  });
});

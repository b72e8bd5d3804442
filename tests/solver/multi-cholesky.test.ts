/**
 * IKSolver's DLS step by the damped normal equations (Cholesky of J Jᵀ + λ² I) against the
 * lecture's formula computed here with ml-matrix's SVD, dΘ = Σ σ_i/(σ_i² + λ²) v_i u_iᵀ dX (which
 * equals Jᵀ (J Jᵀ + λ² I)⁻¹ dX), within Cholesky's accuracy, a small multiple of ε·κ(J Jᵀ + λ² I),
 * on the stacked J and dX the solver used (the columns of joints the step held at a limit removed,
 * their motion taken out of dX); and the record's σ and κ, computed when read, against
 * ml-matrix's SVD of that J. Matrix: presets × position/pose goals × λ (seed 81).
 */
import { describe, expect, it } from 'vitest';
import { Matrix, SVD } from 'ml-matrix';
import { createChain, forwardKinematics, TREE_PRESETS } from '../../src/solver/index.ts';
import { IKSolver, CHOLESKY_MIN_DAMPING } from '../../src/solver/ik/index.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';

/** dΘ = Σ σ_i/(σ_i² + λ²) v_i u_iᵀ dX from ml-matrix's SVD J = U Σ Vᵀ (m × n, either shape). */
function svdFormula(J: Matrix, dX: number[], lambda: number): number[] {
  const svd = new SVD(J, { autoTranspose: true }),
    U = svd.leftSingularVectors,
    V = svd.rightSingularVectors;
  const out = new Array(J.columns).fill(0);
  svd.diagonal.forEach((sg, i) => {
    const c = (dX.reduce((a, x, r) => a + U.get(r, i) * x, 0) * sg) / (sg * sg + lambda * lambda);
    for (let j = 0; j < J.columns; j++) out[j] += c * V.get(j, i);
  });
  return out;
}

const CASES: ['ytree' | 'doubley' | 'humanoid', boolean, number][] = [];
for (const p of ['ytree', 'doubley', 'humanoid'] as const)
  for (const pose of [false, true])
    for (const lambda of [0.3, 0.05, 1e-3]) CASES.push([p, pose, lambda]);

describe('IKSolver: DLS by Cholesky equals the SVD formula (seed 81)', () => {
  it.each(CASES)(
    '%s, pose goals %s, λ = %f: 30 steps, dΘ within 64·ε·κ of the system solved (at least 1e-10) relative, σ to 1e-12',
    (name, pose, lambda) => {
      const p = TREE_PRESETS[name](),
        chain = createChain(p.spec),
        n = chain.n;
      const rand = mulberry32(81);
      const goals = forwardKinematics(
        chain,
        randomTheta(rand, chain.lower, chain.upper),
      ).effectors.map((e) => ({
        effector: e.name,
        position: e.position,
        ...(pose ? { orientation: e.orientation } : {}),
      }));
      // the lecture's fixed λ, no limits' clamping in the way: check the step before Θ moves
      const s = new IKSolver(chain, p.home, {
        lambda,
        errorScaledDamping: false,
        restarts: 0,
      }).setGoals(goals);
      // steps as solve() takes them (options.normalEquations: DLS by Cholesky)
      s.leanSteps = true;
      let worst = 0,
        worstSigma = 0,
        bound = 0,
        compared = 0;
      for (let t = 0; t < 30; t++) {
        const before = Float64Array.from(s.theta);
        // σ and κ of the pose the step starts from (a lean step does not take the SVD)
        const pre = s.evaluate();
        const sigma = Array.from(pre.sigma),
          kappa = pre.kappa;
        const rec = s.step();
        if (rec.status !== 'running') break;
        const m = rec.m;
        const J = new Matrix(
          Array.from({ length: m }, (_, i) =>
            Array.from(s.stackedJacobian.subarray(i * n, i * n + n)),
          ),
        );
        const got = Array.from(s.theta, (x, j) => x - before[j]);
        // the joints held at a limit by the step (lesson 9's rule, limitedSolve): those it left
        // on a limit; the others solve the reduced system J_F dΘ_F = dX − Σ_held J_j dΘ_j
        const held = got.map(
          (_, j) => s.theta[j] === chain.lower[j] || s.theta[j] === chain.upper[j],
        );
        const dX = Array.from(s.stackedError, (x, r) =>
          held.reduce((a, h, j) => (h ? a - J.get(r, j) * got[j] : a), x),
        );
        const Jf = J.clone();
        held.forEach((h, j) => {
          if (h) for (let r = 0; r < m; r++) Jf.set(r, j, 0);
        });
        // the reference: the lecture's formula through ml-matrix's SVD of the free columns,
        // dΘ = Σ σ_i/(σ_i² + λ²) v_i u_iᵀ dX, stable at any λ
        const ref = svdFormula(Jf, dX, lambda);
        const svd = new SVD(J, { autoTranspose: true });
        // Cholesky's accuracy: a small multiple of ε·κ of the system solved (the smaller of J Jᵀ + λ² I
        // and Jᵀ J + λ² I), κ = (σ_1² + λ²)/(σ_min(m,n)² + λ²); at least 10⁻¹⁰, the two sides' rounding
        const sg = new SVD(Jf, { autoTranspose: true }).diagonal, // of the system solved (the free columns)
          l2 = lambda * lambda;
        const kA = (sg[0] ** 2 + l2) / (sg[Math.min(m, n) - 1] ** 2 + l2);
        bound = Math.max(bound, 1e-10, 64 * Number.EPSILON * kA);
        const free = held.map((h) => !h);
        const scale = Math.max(...ref.map(Math.abs));
        ref.forEach((r, j) => {
          if (free[j]) {
            worst = Math.max(worst, Math.abs(r - got[j]) / scale);
            compared++;
          }
        });
        // σ and κ of this J, by evaluate() at the pose before the step
        const sv = svd.diagonal;
        sv.forEach((x, i) => {
          worstSigma = Math.max(worstSigma, Math.abs(x - sigma[i]) / sv[0]);
        });
        // κ where J has full rank numerically (at a rank deficiency σ_min is rounding noise on both sides)
        if (sv[sv.length - 1] > 1e-8 * sv[0])
          expect(Math.abs(kappa / (sv[0] / sv[sv.length - 1]) - 1)).toBeLessThan(1e-9);
      }
      console.log(
        `cholesky ${name} pose=${pose} λ=${lambda}: worst relative dΘ difference ${worst.toExponential(2)} (bound ${bound.toExponential(2)}), σ ${worstSigma.toExponential(2)}`,
      );
      // enough joints compared: 5 steps' worth (the humanoid's limits hold some joints, and with
      // them held inside the step its solves end in fewer than 30 steps: 214 of 33 × 30 at λ = 10⁻³)
      expect(compared).toBeGreaterThan(5 * n);
      expect(worst).toBeLessThan(bound);
      expect(worstSigma).toBeLessThan(1e-12);
    },
  );

  it('a λ set below the damping bound (λ² < CHOLESKY_MIN_DAMPING · tr(JJᵀ)/m) is the SVD’s, and still the formula', () => {
    const p = TREE_PRESETS.ytree(),
      chain = createChain(p.spec),
      n = chain.n;
    const goals = forwardKinematics(
      chain,
      randomTheta(mulberry32(82), chain.lower, chain.upper),
    ).effectors.map((e) => ({ effector: e.name, position: e.position }));
    const lambda = 1e-7; // λ² = 1e-14, far under 1e-8 × tr/m (of the order of 0.1 here)
    expect(lambda * lambda).toBeLessThan(CHOLESKY_MIN_DAMPING * 1e-2);
    const s = new IKSolver(chain, p.home, {
      lambda,
      errorScaledDamping: false,
      restarts: 0,
    }).setGoals(goals);
    s.leanSteps = true;
    const before = Float64Array.from(s.theta);
    const rec = s.step();
    const m = rec.m;
    const J = new Matrix(
      Array.from({ length: m }, (_, i) => Array.from(s.stackedJacobian.subarray(i * n, i * n + n))),
    );
    const ref = svdFormula(J, Array.from(s.stackedError), lambda);
    const got = Array.from(s.theta, (x, j) => x - before[j]);
    const scale = Math.max(...ref.map(Math.abs));
    expect(Math.max(...ref.map((r, j) => Math.abs(r - got[j]))) / scale).toBeLessThan(1e-9);
  });
});

describe('IKSolver: error-scaled damping fades λ down to the Cholesky floor, not onto the SVD (seed 83)', () => {
  it('ytree near its goals: λ used = √(CHOLESKY_MIN_DAMPING · tr(JJᵀ)/m), the step that formula’s', () => {
    const p = TREE_PRESETS.ytree(),
      chain = createChain(p.spec),
      n = chain.n;
    // goals of a pose near home (reached from home in one attempt)
    const rand = mulberry32(83);
    const near = p.home.map((x) => x + 0.6 * (rand() - 0.5));
    const goals = forwardKinematics(chain, near).effectors.map((e) => ({
      effector: e.name,
      position: e.position,
    }));
    const s = new IKSolver(chain, p.home, { restarts: 0, tolerance: 1e-12 }).setGoals(goals);
    s.leanSteps = true;
    // step until ‖dX‖ is small enough that λ² · ‖dX‖/maxStep falls under the floor
    let rec = s.step(),
      floored = 0;
    for (let t = 0; t < 200 && rec.status === 'running'; t++) {
      const before = Float64Array.from(s.theta);
      rec = s.step();
      if (rec.status !== 'running') break;
      const m = rec.m;
      const J = new Matrix(
        Array.from({ length: m }, (_, i) =>
          Array.from(s.stackedJacobian.subarray(i * n, i * n + n)),
        ),
      );
      const floor = Math.sqrt((CHOLESKY_MIN_DAMPING * J.norm('frobenius') ** 2) / Math.min(m, n));
      const dxn = Math.hypot(...s.stackedError);
      const faded = s.options.lambda * Math.sqrt(Math.min(1, dxn / s.options.maxStep));
      if (faded >= floor) continue;
      floored++;
      expect(rec.lambda / floor - 1).toBeLessThan(1e-12);
      expect(rec.lambda / floor - 1).toBeGreaterThan(-1e-12);
      const ref = svdFormula(J, Array.from(s.stackedError), rec.lambda);
      const got = Array.from(s.theta, (x, j) => x - before[j]);
      const scale = Math.max(...ref.map(Math.abs));
      if (scale > 0)
        expect(Math.max(...ref.map((r, j) => Math.abs(r - got[j]))) / scale).toBeLessThan(1e-6);
    }
    console.log(`cholesky floor ytree: ${floored} steps at the floor, final ${rec.status}`);
    expect(floored).toBeGreaterThan(0);
  });
});

/**
 * nullSpace 'manipulability' (src/solver/ik): z = k ∇ ln w, w = Π σ_i of the task J.
 * (a) jacobianDerivative, ∂(v_j, ω_j)/∂θ_k from J itself, equals central differences of the Jacobian, for
 *     revolute and prismatic joints, a serial chain and a tree;
 * (b) the solver's step is the step without it plus exactly (I − J⁺J) k ∇ ln w, with ∇ ln w from
 *     central differences of ln Π σ_i (ml-matrix's SVD) and the projector from ml-matrix;
 * (c) on arm7 reaching goals, the hand gets there and w at the end is larger than without it.
 * Random poses come from mulberry32 with the seed in the test's name.
 */
import { describe, expect, it } from 'vitest';
import { Matrix, SingularValueDecomposition, pseudoInverse } from 'ml-matrix';
import {
  type Chain,
  IKSolver,
  LECTURE_ITERATION,
  createChain,
  forwardKinematics,
  jacobian,
  jacobianDerivative,
  jointAncestry,
  presets,
  solveIK,
  taskJacobian,
  taskRows,
} from '../../src/solver/index.ts';
import { TREE_PRESETS } from '../../src/solver/treePresets.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';
import { toMatrix } from '../helpers/matrix.ts';

/** Central-difference step (rad or length): truncation O(h²) ≈ 1e-10 against roundoff 1e-16/h. */
const H = 1e-5;

describe('jacobianDerivative: ∂J/∂θ_k against central differences', () => {
  const cases: [string, () => Chain][] = [
    ['arm7 (revolute)', () => createChain(presets.arm7().spec)],
    ['puma6 (revolute)', () => createChain(presets.puma6().spec)],
    ['telescope (revolute, prismatic, revolute)', () => createChain(presets.telescope().spec)],
    ['humanoid (a tree on a floating root)', () => createChain(TREE_PRESETS.humanoid().spec)],
  ];
  it.each(cases)(
    '%s: every effector, column and joint to 1e-8, on 5 random poses (seed 71)',
    (_name, make) => {
      const chain = make(),
        n = chain.n,
        E = chain.effectors.count;
      const rand = mulberry32(71);
      const anc = jointAncestry(chain);
      const d6 = new Float64Array(6),
        E6 = 6 * E;
      let checked = 0;
      for (let t = 0; t < 5; t++) {
        const theta = randomTheta(rand, chain.lower, chain.upper);
        const J0 = jacobian(chain, theta);
        expect(J0.length).toBe(E6 * n);
        for (let q = 0; q < n; q++) {
          const plus = Float64Array.from(theta),
            minus = Float64Array.from(theta);
          plus[q] += H;
          minus[q] -= H;
          // the stacked 6E×n Jacobian of every effector
          const Jp = jacobian(chain, plus),
            Jm = jacobian(chain, minus);
          for (let e = 0; e < E; e++)
            for (let j = 0; j < n; j++) {
              jacobianDerivative(d6, J0, 6 * e * n, n, anc, j, q);
              for (let c = 0; c < 6; c++) {
                const idx = (6 * e + c) * n + j;
                const fd = (Jp[idx] - Jm[idx]) / (2 * H);
                expect(Math.abs(d6[c] - fd), `e ${e} row ${c} column ${j} joint ${q}`).toBeLessThan(
                  1e-8,
                );
              }
              checked++;
            }
        }
      }
      expect(checked).toBe(5 * n * n * E);
    },
  );
});

/** ln Π σ_i of the task J at θ (ml-matrix's SVD), the σ_i > 1e-12 σ_max. */
function logW(chain: Chain, theta: ArrayLike<number>, orientation: boolean, weight = 1): number {
  const m = taskRows(chain, orientation);
  const J = toMatrix(
    taskJacobian(chain, jacobian(chain, theta), m, new Float64Array(m * chain.n)),
    m,
    chain.n,
  );
  // the angular rows weighted as the solver's orientationWeight does (spatial: rows 3 to 5)
  for (let r = 3; r < m; r++) for (let c = 0; c < chain.n; c++) J.set(r, c, weight * J.get(r, c));
  const s = new SingularValueDecomposition(J, { autoTranspose: true }).diagonal;
  return s.filter((x) => x > 1e-12 * s[0]!).reduce((t, x) => t + Math.log(x), 0);
}

/** A pose in the middle half of every joint's range (±1 rad for a joint without limits). */
function inner(rand: () => number, chain: Chain): Float64Array {
  return Float64Array.from({ length: chain.n }, (_, j) => {
    const lo = Math.max(chain.lower[j]!, -1),
      hi = Math.min(chain.upper[j]!, 1);
    return lo + (hi - lo) * (0.25 + 0.5 * rand());
  });
}

describe("nullSpace 'manipulability': the step", () => {
  const cases: [string, () => Chain, boolean, number][] = [
    ['planar3, position', () => createChain(presets.planar3().spec), false, 1],
    ['arm7, position', () => createChain(presets.arm7().spec), false, 1],
    ['arm7, position and orientation', () => createChain(presets.arm7().spec), true, 1],
    ['arm7, orientation weighted 0.3', () => createChain(presets.arm7().spec), true, 0.3],
    ['snake-8, position', () => createChain(presets.snake(8).spec), false, 1],
  ];
  it.each(cases)(
    '%s: the step without it plus exactly (I − J⁺J) k ∇ln w, ∇ln w by central differences (10 poses, seed 73)',
    (_name, make, orientation, weight) => {
      const chain = make(),
        n = chain.n;
      const rand = mulberry32(73);
      const k = 0.05;
      for (let t = 0; t < 10; t++) {
        // away from the joint limits and a short step, so that no limit clamps the sum
        const theta = inner(rand, chain);
        const fk = forwardKinematics(
          chain,
          theta.map((x) => x + 0.2 * (rand() - 0.5)),
        );
        const goal = orientation
          ? { position: fk.position, orientation: fk.orientation }
          : { position: fk.position };
        const base = { ...LECTURE_ITERATION, method: 'pinv' as const, orientationWeight: weight };
        const off = new IKSolver(chain, theta, base).setGoal(goal).step();
        const dOff = off.dTheta.slice();
        const on = new IKSolver(chain, theta, {
          ...base,
          nullSpace: 'manipulability',
          nullSpaceGain: k,
        })
          .setGoal(goal)
          .step();
        // ∇ ln w by central differences, and the projector from ml-matrix on the iteration's J
        const grad = Array.from({ length: n }, (_, q) => {
          const p = Float64Array.from(theta),
            mnus = Float64Array.from(theta);
          p[q] += H;
          mnus[q] -= H;
          return (
            (logW(chain, p, orientation, weight) - logW(chain, mnus, orientation, weight)) / (2 * H)
          );
        });
        const Jm = toMatrix(on.J, on.m, n);
        const P = Matrix.eye(n, n).sub(pseudoInverse(Jm).mmul(Jm));
        const Pz = P.mmul(Matrix.columnVector(grad.map((g) => k * g)));
        for (let j = 0; j < n; j++)
          expect(
            Math.abs(on.dTheta[j] - dOff[j] - Pz.get(j, 0)),
            `pose ${t} joint ${j}`,
          ).toBeLessThan(1e-6);
        expect(on.nullSpaceStep).toBeCloseTo(Pz.norm('frobenius'), 6);
      }
    },
  );

  it('arm7 at k = 1: 40 goals reached with it as without it, and w at the end larger on average (seed 79)', () => {
    const chain = createChain(presets.arm7().spec);
    const rand = mulberry32(79);
    const start = presets.arm7().home;
    let reachedOff = 0,
      reachedOn = 0,
      larger = 0,
      itOff = 0,
      itOn = 0;
    const ratios: number[] = [];
    for (let t = 0; t < 40; t++) {
      const goal = {
        position: forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position,
      };
      const off = solveIK(chain, start, goal, { method: 'dls' });
      const on = solveIK(chain, start, goal, {
        method: 'dls',
        nullSpace: 'manipulability',
        nullSpaceGain: 1,
      });
      itOff += off.iterations;
      itOn += on.iterations;
      if (off.status === 'converged') reachedOff++;
      if (on.status === 'converged') reachedOn++;
      if (off.status !== 'converged' || on.status !== 'converged') continue;
      const wOff = Math.exp(logW(chain, off.theta, false)),
        wOn = Math.exp(logW(chain, on.theta, false));
      ratios.push(wOn / wOff);
      if (wOn > wOff) larger++;
    }
    const meanLogRatio = ratios.reduce((s, r) => s + Math.log(r), 0) / ratios.length;
    console.log(
      `[manipulability] arm7, 40 goals: reached ${reachedOn} with, ${reachedOff} without; w larger with it for ${larger} of ${ratios.length}; geometric mean of w_on/w_off ${Math.exp(meanLogRatio).toFixed(3)}; iterations ${itOn} with, ${itOff} without`,
    );
    expect(reachedOn).toBeGreaterThanOrEqual(reachedOff);
    expect(larger).toBeGreaterThan(ratios.length / 2);
    expect(meanLogRatio).toBeGreaterThan(0);
  });
});

/**
 * options.orientationWeight: with an orientation goal the solve uses W J dΘ = W dX with
 * W = diag(1, 1, 1, w, w, w) (planar: diag(1, 1, w)). The σ and κ the solver reports are those
 * of the weighted task Jacobian, checked against ml-matrix's SVD of jacobian() with its angular
 * rows scaled; w changes κ; solves converge for w = 0.1, 1 and 10; the stopping tests stay
 * unweighted. Random poses come from mulberry32 with the seed in the test's name.
 */
import { describe, expect, it } from 'vitest';
import { SVD } from 'ml-matrix';
import {
  type Chain,
  IKSolver,
  createChain,
  forwardKinematics,
  jacobian,
  presets,
  resolveOptions,
  solveIK,
  taskJacobian,
  taskRows,
} from '../../src/solver/index.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';
import { toMatrix } from '../helpers/matrix.ts';

type Name = 'arm7' | 'puma6' | 'planar3';

/** W J: the task Jacobian of a pose goal from jacobian(), its angular rows × w, m×n. */
function weightedJ(
  chain: Chain,
  theta: ArrayLike<number>,
  w: number,
): { J: Float64Array; m: number } {
  const m = taskRows(chain, true),
    n = chain.n;
  const J = taskJacobian(chain, jacobian(chain, theta), m, new Float64Array(m * n));
  const first = chain.planar ? 2 : 3;
  for (let i = first * n; i < m * n; i++) J[i] *= w;
  return { J, m };
}

/** σ of W J by ml-matrix, descending. */
function referenceSigma(chain: Chain, theta: ArrayLike<number>, w: number): number[] {
  const { J, m } = weightedJ(chain, theta, w);
  const s = new SVD(toMatrix(J, m, chain.n), { autoTranspose: true }).diagonal;
  return [...s].sort((a, b) => b - a).slice(0, Math.min(m, chain.n));
}

function angleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let d = 0;
  for (let i = 0; i < 4; i++) d += a[i] * b[i];
  return 2 * Math.acos(Math.min(1, Math.abs(d)));
}

describe('orientationWeight: the reported σ and κ are those of the weighted J', () => {
  const NAMES: Name[] = ['arm7', 'puma6', 'planar3'];
  it.each(NAMES)(
    '%s: σ, κ and J of evaluate() and step() equal ml-matrix’s SVD of W·J, w = 0.1, 0.5, 2, 10, 10 random poses (seed 31)',
    (name) => {
      const chain = createChain(presets[name]().spec),
        n = chain.n;
      const rand = mulberry32(31);
      let worst = 0;
      for (let t = 0; t < 10; t++) {
        const theta = randomTheta(rand, chain.lower, chain.upper);
        const fk = forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper));
        for (const w of [0.1, 0.5, 2, 10]) {
          const ref = referenceSigma(chain, theta, w);
          const { J } = weightedJ(chain, theta, w);
          const solver = new IKSolver(chain, theta, { orientationWeight: w }).setGoal({
            position: fk.position,
            orientation: fk.orientation,
          });
          for (const rec of [solver.evaluate(), solver.step()]) {
            expect(rec.m).toBe(taskRows(chain, true));
            for (let i = 0; i < ref.length; i++)
              worst = Math.max(worst, Math.abs(rec.sigma[i] - ref[i]) / ref[0]);
            expect(rec.kappa).toBeCloseTo(ref[0] / ref[ref.length - 1], 6);
            for (let i = 0; i < rec.m * n; i++) expect(rec.J[i]).toBeCloseTo(J[i], 14);
          }
        }
      }
      console.log(`${name}: max |σ_i − σ_i(ml-matrix, W·J)| / σ_max = ${worst.toExponential(1)}`);
      expect(worst).toBeLessThan(1e-12);
    },
  );

  it.each(['arm7', 'puma6'] as Name[])('%s at its home pose: κ of W·J changes with w', (name) => {
    const p = presets[name](),
      chain = createChain(p.spec);
    const fk = forwardKinematics(chain, p.home);
    const kappa = (w: number) =>
      new IKSolver(chain, p.home, { orientationWeight: w })
        .setGoal({ position: fk.position, orientation: fk.orientation })
        .evaluate().kappa;
    const ws = [0.1, 0.3, 1, 3, 10];
    const ks = ws.map(kappa);
    console.log(
      `${name} home: ` + ws.map((w, i) => `w = ${w}: κ = ${ks[i].toFixed(2)}`).join(', '),
    );
    const unweighted = referenceSigma(chain, p.home, 1);
    expect(ks[2]).toBeCloseTo(unweighted[0] / unweighted[unweighted.length - 1], 8);
    expect(new Set(ks.map((k) => k.toFixed(6))).size).toBe(ws.length);
    // large w: the angular rows dominate σ_max, so κ grows about in proportion to w
    expect(ks[4]).toBeGreaterThan(3 * ks[2]);
  });

  it('dX is weighted too: ‖dX_ω‖ = w · the rotation error, while ‖G − E‖ and the angle are reported unweighted (arm7, seed 37)', () => {
    const chain = createChain(presets.arm7().spec);
    const rand = mulberry32(37);
    const theta = randomTheta(rand, chain.lower, chain.upper);
    const fk = forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper));
    const goal = { position: fk.position, orientation: fk.orientation };
    const plain = new IKSolver(chain, theta, { maxStep: Infinity }).setGoal(goal).step();
    const [e, a] = [plain.positionError, plain.orientationError];
    for (const w of [0.1, 10]) {
      const rec = new IKSolver(chain, theta, { orientationWeight: w, maxStep: Infinity })
        .setGoal(goal)
        .step();
      expect(rec.positionError).toBe(e);
      expect(rec.orientationError).toBe(a);
      expect(Math.hypot(rec.dX[0], rec.dX[1], rec.dX[2])).toBeCloseTo(e, 14);
      expect(Math.hypot(rec.dX[3], rec.dX[4], rec.dX[5])).toBeCloseTo(w * a, 12);
    }
  });

  it('without an orientation goal the weight changes nothing, bit for bit (arm7, 10 goals, seed 39)', () => {
    const p = presets.arm7(),
      chain = createChain(p.spec);
    const rand = mulberry32(39);
    for (let t = 0; t < 10; t++) {
      const goal = {
        position: forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position,
      };
      const a = solveIK(chain, p.home, goal),
        b = solveIK(chain, p.home, goal, { orientationWeight: 10 });
      expect(Array.from(b.theta)).toEqual(Array.from(a.theta));
    }
  });
});

describe('orientationWeight: solves converge, and the stopping tests stay unweighted', () => {
  it.each([
    ['pinv (with the default safeguards)', { method: 'pinv' as const }, 1],
    ['defaults (DLS)', {}, 0.95],
  ])(
    'arm7, %s: w = 0.1, 1, 10 on 60 pose goals from forward kinematics of random poses (seed 53)',
    (label, extra, atLeast) => {
      const p = presets.arm7(),
        chain = createChain(p.spec);
      const o = resolveOptions(chain);
      const line: string[] = [];
      for (const w of [0.1, 1, 10]) {
        const rand = mulberry32(53);
        let converged = 0,
          iterations = 0;
        for (let t = 0; t < 60; t++) {
          const fk = forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper));
          const res = solveIK(
            chain,
            p.home,
            { position: fk.position, orientation: fk.orientation },
            { ...extra, orientationWeight: w },
          );
          iterations += res.iterations;
          if (res.status !== 'converged') continue;
          converged++;
          // the tolerances hold unweighted, recomputed from the returned Θ
          const end = forwardKinematics(chain, res.theta);
          expect(res.positionError).toBeLessThan(o.tolerance);
          expect(res.orientationError).toBeLessThan(o.orientationTolerance);
          expect(Math.hypot(...end.position.map((x, i) => x - fk.position[i]))).toBeLessThan(
            o.tolerance,
          );
          expect(angleBetween(end.orientation, fk.orientation)).toBeLessThan(1e-7); // (acos resolves ~1e-8)
        }
        line.push(
          `w = ${w}: ${converged}/60 converged, mean ${(iterations / 60).toFixed(1)} iterations`,
        );
        expect(converged).toBeGreaterThanOrEqual(Math.ceil(atLeast * 60));
      }
      console.log(`arm7, ${label}: ${line.join('; ')}`);
    },
  );
});

describe('orientationWeight: bad values throw a RangeError naming options.orientationWeight', () => {
  const chain = createChain(presets.arm7().spec);
  it.each([0, -1, NaN, Infinity, -Infinity, '2' as unknown as number])('%s', (w) => {
    expect(() => resolveOptions(chain, { orientationWeight: w })).toThrow(RangeError);
    expect(() => resolveOptions(chain, { orientationWeight: w })).toThrow(
      /options\.orientationWeight/,
    );
    expect(() =>
      new IKSolver(chain, presets.arm7().home).setOptions({ orientationWeight: w }),
    ).toThrow(/options\.orientationWeight/);
  });
  it('the default is 1 (unweighted)', () => {
    expect(resolveOptions(chain).orientationWeight).toBe(1);
  });
});

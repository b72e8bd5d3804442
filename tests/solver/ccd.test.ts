/**
 * Cyclic coordinate descent (src/solver/ik/ccd.ts): monotone descent, convergence on reachable
 * goals, the exact 1-D minimizer (limits included), agreement with three.js's CCDIKSolver where
 * the two rules coincide (and a model of three's rule where they do not), allocation, and input
 * checks.
 *
 * Goals are reachable by construction: the forward kinematics of a random pose within the
 * limits (mulberry32, seeds in the test names).
 */
import { describe, expect, it } from 'vitest';
import {
  type Chain,
  type ChainSpec,
  computeFrames,
  createChain,
  forwardKinematics,
  fromPlanarLengths,
  presetByKey,
} from '../../src/solver/index.ts';
import { mulberry32, randomPose } from '../../src/solver/random.ts';
import { JOINT_PRISMATIC } from '../../src/solver/chain.ts';
import { goalLimit } from '../../src/solver/task.ts';
import {
  CCD_DEGENERATE_RELATIVE,
  ccdSolve,
  ccdSweep,
  ccdWorkspaceSize,
} from '../../src/solver/ik/ccd.ts';
import { buildCCD } from '../../bench/peers/ccdThree.ts';
import { countLabel } from '../helpers/budget.ts';
import { moduleURL, probeCount, runProbe } from '../helpers/heapProbe.ts';

const deg = Math.PI / 180;
const TWO_PI = 2 * Math.PI;
/** x wrapped into [−π, π]. */
const wrap = (x: number): number => x - TWO_PI * Math.round(x / TWO_PI);

/** planar3 with limits on every hinge (z axes, which three's Euler limits handle over the full range). */
function planar3Limits(): ChainSpec {
  const spec = fromPlanarLengths([1, 0.8, 0.5], { name: 'planar3-limits' });
  spec.joints[0].limits = [-120 * deg, 120 * deg];
  spec.joints[1].limits = [-30 * deg, 150 * deg];
  spec.joints[2].limits = [-90 * deg, 45 * deg];
  return spec;
}

/** A spatial arm with prismatic joints: a limited slide along x, a yaw, an unlimited telescoping link, a pitch. */
function slider(): ChainSpec {
  return {
    name: 'slider',
    joints: [
      { name: 'rail', type: 'prismatic', axis: [1, 0, 0], limits: [-0.5, 0.5] },
      { name: 'yaw', axis: [0, 0, 1], origin: { xyz: [0, 0, 0.2] } },
      { name: 'boom', type: 'prismatic', axis: [1, 0, 0], origin: { xyz: [0.3, 0, 0] } },
      {
        name: 'pitch',
        axis: [0, 1, 0],
        origin: { xyz: [0.4, 0, 0], rpy: [0.3, 0, 0.2] },
        limits: [-1, 1.5],
      },
    ],
    tool: { xyz: [0.25, 0, 0.05] },
  };
}

function specOf(key: string): ChainSpec {
  if (key === 'planar3-limits') return planar3Limits();
  if (key === 'slider') return slider();
  return presetByKey(key).spec;
}

/** A random pose within the limits ([−π, π) where none; prismatic joints without limits within ±0.5). */
function randomFeasible(chain: Chain, rand: () => number): number[] {
  const th = randomPose(new Array<number>(chain.n), rand, chain.lower, chain.upper) as number[];
  for (let j = 0; j < chain.n; j++) {
    if (chain.types[j] === JOINT_PRISMATIC && !Number.isFinite(chain.lower[j]))
      th[j] = rand() - 0.5;
  }
  return th;
}

function endPoint(
  chain: Chain,
  theta: ArrayLike<number>,
  frames = new Float64Array(ccdWorkspaceSize(chain.n)),
): [number, number, number] {
  computeFrames(chain, theta, frames);
  const o = 16 * chain.n;
  return [frames[o + 12], frames[o + 13], frames[o + 14]];
}

function distance(chain: Chain, theta: ArrayLike<number>, g: ArrayLike<number>): number {
  const e = endPoint(chain, theta);
  return Math.hypot(g[0] - e[0], g[1] - e[1], g[2] - e[2]);
}

/** Cases of (start, goal): random feasible starts, reachable goals. */
function cases(
  chain: Chain,
  seed: number,
  count: number,
): { start: number[]; goal: [number, number, number] }[] {
  const rand = mulberry32(seed);
  return Array.from({ length: count }, () => {
    const start = randomFeasible(chain, rand);
    const goal = forwardKinematics(chain, randomFeasible(chain, rand)).position;
    return { start, goal };
  });
}

/** Within the limits (a few ulps of slack). */
function feasible(chain: Chain, theta: ArrayLike<number>): boolean {
  for (let j = 0; j < chain.n; j++) {
    const slack = 4 * Number.EPSILON * Math.max(1, Math.abs(theta[j]));
    if (!(theta[j] >= chain.lower[j] - slack && theta[j] <= chain.upper[j] + slack)) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// (1) Monotone descent
// ---------------------------------------------------------------------------------------------

describe('ccdSweep: ‖G − E‖ never increases', () => {
  const SEED = 20240601;
  it.each(['planar2', 'planar3', 'arm7', 'lamp', 'planar3-limits', 'slider', 'puma6'])(
    `%s: non-increasing per sweep over 60 sweeps, 100 random reachable goals from random feasible starts (mulberry32 seed ${SEED}); θ stays within the limits`,
    (key) => {
      const chain = createChain(specOf(key));
      const slack = 16 * Number.EPSILON * Math.max(1, chain.extent);
      let worstRise = -Infinity;
      for (const { start, goal } of cases(chain, SEED, 100)) {
        const theta = Float64Array.from(start);
        let prev = distance(chain, theta, goal);
        for (let k = 0; k < 60; k++) {
          ccdSweep(chain, theta, goal, theta);
          const e = distance(chain, theta, goal);
          worstRise = Math.max(worstRise, e - prev);
          expect(e).toBeLessThanOrEqual(prev + slack);
          prev = e;
        }
        expect(feasible(chain, theta)).toBe(true);
      }
      console.log(
        `${key}: largest rise of ‖G − E‖ over a sweep: ${worstRise.toExponential(2)} (slack ${slack.toExponential(2)})`,
      );
    },
  );

  it('ccdSolve’s trace is non-increasing and ends at the reported error', () => {
    const chain = createChain(specOf('arm7'));
    for (const { start, goal } of cases(chain, 77, 20)) {
      const r = ccdSolve(chain, start, goal, { tolerance: 0, maxSweeps: 50, trace: true });
      const tr = r.trace!;
      expect(tr).toHaveLength(r.sweeps);
      expect(tr[0]).toBeLessThanOrEqual(r.initialError + 1e-15);
      for (let k = 1; k < tr.length; k++) expect(tr[k]).toBeLessThanOrEqual(tr[k - 1] + 1e-15);
      expect(tr[tr.length - 1]).toBe(r.error);
      expect(r.error).toBeCloseTo(distance(chain, r.theta, goal), 15);
    }
  });
});

// ---------------------------------------------------------------------------------------------
// (2) The exact 1-D minimizer, limits and the wrap included
// ---------------------------------------------------------------------------------------------

describe('ccdSweep: each visit is the exact minimizer over its joint alone', () => {
  it.each(['planar3', 'planar3-limits', 'arm7', 'lamp', 'slider'])(
    '%s: after a sweep (joint 0 visited last), no value of joint 0 in its limits on a grid of 2001 does better (30 cases, seed 5)',
    (key) => {
      const chain = createChain(specOf(key));
      const isSlide = chain.types[0] === JOINT_PRISMATIC;
      const lo = Number.isFinite(chain.lower[0]) ? chain.lower[0] : isSlide ? -3 : -Math.PI;
      const hi = Number.isFinite(chain.upper[0]) ? chain.upper[0] : isSlide ? 3 : Math.PI;
      for (const { start, goal } of cases(chain, 5, 30)) {
        const theta = ccdSweep(chain, start, goal, new Float64Array(chain.n));
        const best = distance(chain, theta, goal);
        const probe = Float64Array.from(theta);
        for (let i = 0; i <= 2000; i++) {
          probe[0] = lo + ((hi - lo) * i) / 2000;
          expect(distance(chain, probe, goal)).toBeGreaterThanOrEqual(best - 1e-12);
        }
      }
    },
  );

  it('a limited hinge goes to the end nearer the optimum around the circle, not to the plain clamp of θ + Δ', () => {
    // one hinge about z, limits [−1, 1], θ = 0.9, the goal at angle 3.9 (≡ −2.383): θ + Δ = 3.9,
    // whose clamp 1 is 2.9 rad from it; −1 is 2π − 4.9 = 1.38 rad from it, and nearer the goal
    const chain = createChain({
      joints: [{ axis: [0, 0, 1], limits: [-1, 1] }],
      tool: { xyz: [1, 0, 0] },
    });
    const goal = [Math.cos(3.9), Math.sin(3.9), 0];
    const out = ccdSweep(chain, [0.9], goal, new Float64Array(1));
    expect(out[0]).toBe(-1);
    expect(distance(chain, [-1], goal)).toBeLessThan(distance(chain, [1], goal));
    // a full-turn range [−π, π]: θ + Δ past π is wrapped back into it, at the goal
    const turntable = createChain({
      joints: [{ axis: [0, 0, 1], limits: [-Math.PI, Math.PI] }],
      tool: { xyz: [1, 0, 0] },
    });
    const t = ccdSweep(turntable, [3], [Math.cos(3.5), Math.sin(3.5), 0], new Float64Array(1));
    expect(t[0]).toBeCloseTo(3.5 - TWO_PI, 14);
    // no limits: θ + Δ as is, continuous (not wrapped)
    const free = createChain({ joints: [{ axis: [0, 0, 1] }], tool: { xyz: [1, 0, 0] } });
    expect(
      ccdSweep(free, [3], [Math.cos(3.5), Math.sin(3.5), 0], new Float64Array(1))[0],
    ).toBeCloseTo(3.5, 14);
  });

  it('a planar chain with the goal off its plane goes to the goal’s projection', () => {
    const chain = createChain(specOf('planar3'));
    for (const { start, goal } of cases(chain, 8, 10)) {
      const r = ccdSolve(chain, start, [goal[0], goal[1], 0.3], { tolerance: 0, maxSweeps: 3000 });
      expect(r.error).toBeCloseTo(0.3, 6);
      const e = endPoint(chain, r.theta);
      expect(Math.hypot(e[0] - goal[0], e[1] - goal[1])).toBeLessThan(1e-6);
    }
  });
});

// ---------------------------------------------------------------------------------------------
// (3) Convergence on reachable goals
// ---------------------------------------------------------------------------------------------

describe('ccdSolve: convergence to 10⁻⁶ on reachable goals from the preset’s home pose', () => {
  const SEED = 12345,
    GOALS = 200,
    MAX_SWEEPS = 2000;
  // measured with this seed (see the log): planar2 195/200, planar3 200, arm7 200, lamp 141 (of
  // which 33 stuck at a fixed point);
  // the floors sit just under them (the figures are deterministic)
  const FLOOR: Record<string, number> = { planar2: 0.97, planar3: 1, arm7: 1, lamp: 0.7 };
  it.each(Object.keys(FLOOR))(
    `%s: converged fraction of ${GOALS} goals within ${MAX_SWEEPS} sweeps (mulberry32 seed ${SEED}); every miss explained`,
    (key) => {
      const preset = presetByKey(key),
        chain = createChain(preset.spec);
      const rand = mulberry32(SEED);
      const sweeps: number[] = [];
      const misses: { goalTheta: number[]; theta: Float64Array; error: number; stuck: boolean }[] =
        [];
      for (let i = 0; i < GOALS; i++) {
        const goalTheta = randomFeasible(chain, rand);
        const goal = forwardKinematics(chain, goalTheta).position;
        const r = ccdSolve(chain, preset.home, goal, { tolerance: 1e-6, maxSweeps: MAX_SWEEPS });
        expect(Number.isFinite(r.error)).toBe(true);
        if (r.converged) sweeps.push(r.sweeps);
        else misses.push({ goalTheta, theta: r.theta, error: r.error, stuck: r.stuck });
      }
      sweeps.sort((a, b) => a - b);
      const q = (f: number): number =>
        sweeps[Math.min(sweeps.length - 1, Math.floor(f * sweeps.length))];
      console.log(
        `${key}: ${sweeps.length}/${GOALS} converged to 1e-6 within ${MAX_SWEEPS} sweeps; sweeps median ${q(0.5)}, ` +
          `90th percentile ${q(0.9)}, max ${sweeps[sweeps.length - 1]}; misses: ${misses.length} ` +
          `(stuck at a fixed point: ${misses.filter((m) => m.stuck).length}; errors ${misses.map((m) => m.error.toExponential(1)).join(' ')})`,
      );
      expect(sweeps.length / GOALS).toBeGreaterThanOrEqual(FLOOR[key]);
      for (const m of misses) {
        if (key === 'planar2') {
          // the two-link arm misses only goals next to its singular poses (nearly straight or
          // folded, |sin θ₂| small: ‖G‖ at the rim of its annulus), where CCD's linear rate
          // tends to 1: still closing in, slowly (measured: |sin θ₂| 0.005–0.10, errors ≤ 1.3e-4)
          expect(Math.abs(Math.sin(m.goalTheta[1]))).toBeLessThan(0.15);
          expect(m.error).toBeLessThan(1e-3);
        } else {
          // the lamp misses only where a joint ends at a limit (a fixed point of the clamped
          // coordinate minimizations short of the goal: typically the turntable half a turn
          // from the goal's and the base hinge at its limit, reaching back over the base)
          expect(key).toBe('lamp');
          let atLimit = false;
          for (let j = 0; j < chain.n; j++) {
            if (
              Math.abs(m.theta[j] - chain.lower[j]) < 1e-6 ||
              Math.abs(m.theta[j] - chain.upper[j]) < 1e-6
            )
              atLimit = true;
          }
          expect(atLimit).toBe(true);
        }
      }
    },
    60_000,
  );
});

// ---------------------------------------------------------------------------------------------
// (4) three.js's CCDIKSolver
// ---------------------------------------------------------------------------------------------

/**
 * three's rule, per link from the effector to the root (CCDIKSolver.updateOne, r187), in plain
 * terms: e = (E − P)/‖E − P‖, t = (G − P)/‖G − P‖ (three's normalize() leaves a zero vector zero),
 * α = acos(e·t), skipped when α < 1e-5; n = (e × t)/‖e × t‖; the bone quaternion
 * Q = Rot(ℓ, θ)·Rot(n, α) (a ball-joint turn) is then projected onto the hinge axis ℓ keeping its
 * w: θ' = 2·atan2(±√(1 − w²), w), the sign that of Q's vector part along ℓ, with
 *   w = cos(θ/2) cos(α/2) − sin(θ/2) sin(α/2) (ℓ·n),
 *   vector·ℓ = cos(θ/2) sin(α/2) (ℓ·n) + cos(α/2) sin(θ/2).
 * ℓ·n is frame-free (the bone turns about ℓ), so u·n with u the world axis. Limits: the Euler
 * angle about ℓ wrapped to within π of the limits' centre, then clamped.
 *
 * When E and G lie in the hinge's plane, n = ±ℓ and this is the turn by the signed angle
 * between them, θ' = θ + Δ: ccdSweep's rule (up to acos's rounding and the 1e-5 skip). Otherwise
 * it differs: the turn depends on θ itself (not only on the geometry), uses the unprojected
 * angle α, and turns a joint that cannot move E (the axis through E, ℓ·n = 0: w = cos(θ/2)·
 * cos(α/2) ≠ cos(θ/2)), or whose origin is E (e = 0: α = π/2, n = 0).
 */
function threeRuleSweep(
  chain: Chain,
  theta: ArrayLike<number>,
  g: ArrayLike<number>,
): Float64Array {
  const n = chain.n,
    th = Float64Array.from(theta),
    f = new Float64Array(ccdWorkspaceSize(n)),
    a = chain.axes;
  for (let j = n - 1; j >= 0; j--) {
    computeFrames(chain, th, f);
    const o = 16 * j,
      eo = 16 * n;
    const u = [0, 1, 2].map(
      (r) => f[o + r] * a[3 * j] + f[o + 4 + r] * a[3 * j + 1] + f[o + 8 + r] * a[3 * j + 2],
    );
    const e = [0, 1, 2].map((r) => f[eo + 12 + r] - f[o + 12 + r]);
    const t = [0, 1, 2].map((r) => g[r] - f[o + 12 + r]);
    const ne = Math.hypot(e[0], e[1], e[2]) || 1,
      nt = Math.hypot(t[0], t[1], t[2]) || 1;
    for (let r = 0; r < 3; r++) {
      e[r] /= ne;
      t[r] /= nt;
    }
    const alpha = Math.acos(Math.min(1, Math.max(-1, e[0] * t[0] + e[1] * t[1] + e[2] * t[2])));
    if (alpha < 1e-5) continue;
    const nv = [e[1] * t[2] - e[2] * t[1], e[2] * t[0] - e[0] * t[2], e[0] * t[1] - e[1] * t[0]];
    const ln =
      (u[0] * nv[0] + u[1] * nv[1] + u[2] * nv[2]) / (Math.hypot(nv[0], nv[1], nv[2]) || 1);
    const h = th[j] / 2;
    const w = Math.min(
      1,
      Math.cos(h) * Math.cos(alpha / 2) - Math.sin(h) * Math.sin(alpha / 2) * ln,
    );
    const along = Math.cos(h) * Math.sin(alpha / 2) * ln + Math.cos(alpha / 2) * Math.sin(h);
    let phi = 2 * Math.atan2((along < 0 ? -1 : 1) * Math.sqrt(1 - w * w), w);
    const lo = chain.lower[j],
      hi = chain.upper[j];
    if (hi - lo < TWO_PI) {
      const c = 0.5 * (lo + hi);
      phi = Math.min(hi, Math.max(lo, c + wrap(phi - c)));
    }
    th[j] = phi;
  }
  return th;
}

describe('ccdSweep against three.js CCDIKSolver (bench/peers/ccdThree.ts, one iteration)', () => {
  const SEED = 99,
    CASES = 200;
  /** Angles compared modulo 2π: three's bones hold quaternions, and the adapter reads them back in (−π, π] (or into the limits). */
  const angleGap = (x: ArrayLike<number>, y: ArrayLike<number>): number => {
    let worst = 0;
    for (let j = 0; j < x.length; j++) worst = Math.max(worst, Math.abs(wrap(x[j] - y[j])));
    return worst;
  };

  it.each(['planar2', 'planar3', 'planar3-limits'])(
    `%s: the same θ after one sweep to 1e-9 on ${CASES} random starts and reachable goals (mulberry32 seed ${SEED})`,
    (key) => {
      const spec = specOf(key),
        chain = createChain(spec);
      const model = buildCCD(spec, 1);
      expect(model.fixedBones).toBe(0);
      let worst = 0,
        excluded = 0;
      for (const { start, goal } of cases(chain, SEED, CASES)) {
        const ours = ccdSweep(chain, start, goal, new Float64Array(chain.n));
        model.setTheta(start);
        model.setTarget(goal);
        model.solver.update();
        const theirs = model.getTheta();
        // three skips a link whose turn would be under 1e-5 rad ("to prevent vibration"); ours
        // does not. Such a case (a turn under 1e-5 in our sweep) is not compared; none occur here.
        const tiny = Array.from(ours).some((t, j) => Math.abs(wrap(t - start[j])) < 1e-5);
        if (tiny) {
          excluded++;
          continue;
        }
        worst = Math.max(worst, angleGap(ours, theirs));
      }
      console.log(
        `${key}: largest |Δθ| between ccdSweep and CCDIKSolver after one sweep: ${worst.toExponential(2)} (${excluded} cases not compared)`,
      );
      expect(excluded).toBeLessThanOrEqual(2);
      // acos of a dot product of unit vectors (three) against atan2 (ours): acos loses digits at
      // small angles, ~ε/α; the measured gap is ~1e-12
      expect(worst).toBeLessThan(1e-9);
    },
  );

  it.each(['lamp', 'arm7', 'puma6'])(
    `%s (spatial): three differs from ccdSweep, and matches the model of its own rule to 1e-9 (${CASES} cases, seed ${SEED})`,
    (key) => {
      const spec = specOf(key),
        chain = createChain(spec);
      const model = buildCCD(spec, 1);
      let worstModel = 0,
        worstOurs = 0,
        oursError = 0,
        threeError = 0,
        threeRises = 0;
      for (const { start, goal } of cases(chain, SEED, CASES)) {
        const ours = ccdSweep(chain, start, goal, new Float64Array(chain.n));
        model.setTheta(start);
        model.setTarget(goal);
        model.solver.update();
        const theirs = model.getTheta();
        worstModel = Math.max(worstModel, angleGap(threeRuleSweep(chain, start, goal), theirs));
        worstOurs = Math.max(worstOurs, angleGap(ours, theirs));
        const e0 = distance(chain, start, goal),
          e3 = distance(chain, theirs, goal);
        oursError += distance(chain, ours, goal) / CASES;
        threeError += e3 / CASES;
        if (e3 > e0 + 1e-12) threeRises++;
      }
      console.log(
        `${key}: |Δθ| three vs the model of its rule ≤ ${worstModel.toExponential(2)}; three vs ccdSweep up to ${worstOurs.toFixed(3)} rad; ` +
          `mean ‖G − E‖ after one sweep: ccdSweep ${oursError.toFixed(4)}, three ${threeError.toFixed(4)}; three raised the error in ${threeRises}/${CASES} sweeps`,
      );
      expect(worstModel).toBeLessThan(1e-9);
      expect(worstOurs).toBeGreaterThan(0.1);
    },
  );
});

// ---------------------------------------------------------------------------------------------
// (5) Allocation
// ---------------------------------------------------------------------------------------------

/**
 * The probe, run as a process of its own by the method of tests/helpers/heapProbe.ts: ccdSweep in
 * place on a moving goal, three warm-up passes, then three measured passes. argv: preset,
 * 'work' | 'scratch'.
 */
const PROBE = `
import { Session } from 'node:inspector/promises';
const { createChain, forwardKinematics, presetByKey, mulberry32, randomPose } = await import(${JSON.stringify(moduleURL('src/solver/index.ts'))});
const { ccdSweep, ccdWorkspaceSize } = await import(${JSON.stringify(moduleURL('src/solver/ik/ccd.ts'))});
const [key, mode] = process.argv.slice(1);
const preset = presetByKey(key), chain = createChain(preset.spec);
const rand = mulberry32(7);
const goals = Array.from({ length: 50 }, () => forwardKinematics(chain, randomPose(new Array(chain.n), rand, chain.lower, chain.upper)).position);
const CYCLE = 50 * 40, seq = new Float64Array(3 * CYCLE);
for (let i = 0; i < CYCLE; i++) {
  const g = goals[Math.floor(i / 40)], w = 0.01 * Math.sin(i * 0.3);
  seq[3 * i] = g[0] + w; seq[3 * i + 1] = g[1]; seq[3 * i + 2] = g[2] - w;
}
const theta = Float64Array.from(preset.home), goal = new Float64Array(3);
const work = mode === 'work' ? new Float64Array(ccdWorkspaceSize(chain.n)) : undefined;
function run(steps) {
  for (let i = 0, k = 0; i < steps; i++, k = k + 3 === 3 * CYCLE ? 0 : k + 3) {
    goal[0] = seq[k]; goal[1] = seq[k + 1]; goal[2] = seq[k + 2];
    ccdSweep(chain, theta, goal, theta, work);
  }
}
const { measurePass, probeSteps } = await import(${JSON.stringify(moduleURL('tests/helpers/heapProbe.ts'))});
const STEPS = probeSteps(200000, CYCLE);
const session = new Session();
session.connect();
const measure = (f) => measurePass(session, f);
for (let i = 0; i < 3; i++) run(STEPS);
const passes = [];
for (let i = 0; i < 3; i++) { theta.set(preset.home); passes.push(await measure(() => run(STEPS))); }
session.disconnect();
console.log(JSON.stringify({ passes }));
`;

/** Sweeps a pass: 2·10⁵ under test:full, 2·10⁴ by default (heapProbe.ts). */
const SWEEPS_A_PASS = probeCount(200_000);

describe('allocation: ccdSweep after warm-up', () => {
  it.each([
    ['arm7', 'work'],
    ['arm7', 'scratch'],
    ['planar3', 'scratch'],
    ['lamp', 'work'],
    ['puma6', 'scratch'],
  ])(
    `%s, %s: no byte allocated in src/solver over ${countLabel(SWEEPS_A_PASS)} sweeps on a moving goal (seed 7)`,
    (key, mode) => {
      const { passes } = runProbe(
        `${key}, ${mode}`,
        ['--input-type=module', '-e', PROBE, key, mode],
        SWEEPS_A_PASS,
      );
      expect(passes).toHaveLength(3);
      expect(passes[2].sites).toEqual({});
      expect(passes[2].gc).toBe(0);
    },
    160_000,
  );
});

// ---------------------------------------------------------------------------------------------
// (6) Input checks, aliasing, degenerate geometry
// ---------------------------------------------------------------------------------------------

describe('ccdSweep and ccdSolve: arguments', () => {
  const chain = createChain(specOf('arm7'));
  const home = presetByKey('arm7').home;
  const goal = [0.3, 0.2, 0.6];

  it('throws a RangeError naming the argument', () => {
    const out = new Float64Array(7);
    expect(() => ccdSweep(chain, [0, 1], goal, out)).toThrow(RangeError);
    expect(() => ccdSweep(chain, [0, 1], goal, out)).toThrow(/^theta has 2 entries/);
    expect(() => ccdSweep(chain, [...home.slice(0, 6), NaN], goal, out)).toThrow(/^theta\[6\]/);
    expect(() => ccdSweep(chain, home, [0, NaN, 0], out)).toThrow(/^goal\[1\] is NaN/);
    expect(() => ccdSweep(chain, home, [Infinity, 0, 0], out)).toThrow(/^goal\[0\] is Infinity/);
    expect(() => ccdSweep(chain, home, [1e200, 0, 0], out)).toThrow(/^goal\[0\]/);
    expect(() => ccdSweep(chain, home, [0, 0], out)).toThrow(/^goal must be a 3-vector/);
    expect(() => ccdSweep(chain, home, null as unknown as number[], out)).toThrow(
      /^goal must be a 3-vector/,
    );
    expect(() => ccdSweep(chain, home, goal, new Float64Array(6))).toThrow(/^out must be/);
    expect(() =>
      ccdSweep(chain, home, goal, [0, 0, 0, 0, 0, 0, 0] as unknown as Float64Array),
    ).toThrow(/^out must be/);
    expect(() =>
      ccdSweep(chain, home, goal, out, new Float64Array(ccdWorkspaceSize(7) - 1)),
    ).toThrow(/^work must be/);
    expect(() => ccdSolve(chain, [1, 2, 3], goal)).toThrow(/^theta0 has 3 entries/);
    expect(() => ccdSolve(chain, home, [0, 0, -Infinity])).toThrow(/^goal\[2\]/);
    expect(() => ccdSolve(chain, home, goal, { tolerance: NaN })).toThrow(/^options\.tolerance/);
    expect(() => ccdSolve(chain, home, goal, { tolerance: -1 })).toThrow(/^options\.tolerance/);
    expect(() => ccdSolve(chain, home, goal, { maxSweeps: 1.5 })).toThrow(/^options\.maxSweeps/);
    for (const f of [
      () => ccdSweep(chain, [0], goal, out),
      () => ccdSolve(chain, home, [NaN, 0, 0]),
    ]) {
      expect(f).toThrow(RangeError);
    }
  });

  it('theta and out may alias; work and the module scratch give the same θ; θ is not written when out differs', () => {
    for (const { start, goal: g } of cases(chain, 3, 20)) {
      const given = Float64Array.from(start);
      const a = ccdSweep(chain, given, g, new Float64Array(7));
      expect(Array.from(given)).toEqual(start);
      const b = ccdSweep(
        chain,
        start,
        g,
        new Float64Array(7),
        new Float64Array(ccdWorkspaceSize(7) + 5),
      );
      const c = Float64Array.from(start);
      expect(ccdSweep(chain, c, g, c)).toBe(c);
      expect(Array.from(b)).toEqual(Array.from(a));
      expect(Array.from(c)).toEqual(Array.from(a));
    }
  });

  it('never returns NaN: goals on joint axes, at joint origins, at E, far away; E on an axis (arm7’s flange roll)', () => {
    const keys = ['planar2', 'planar3', 'arm7', 'lamp', 'puma6', 'slider', 'planar3-limits'];
    for (const key of keys) {
      const c = createChain(specOf(key));
      const start =
        key === 'slider' || key === 'planar3-limits'
          ? new Array(c.n).fill(0.1)
          : presetByKey(key).home;
      const frames = new Float64Array(ccdWorkspaceSize(c.n));
      computeFrames(c, start, frames);
      const far = goalLimit(c);
      const goals: number[][] = [
        [0, 0, 0],
        [0, 0, 5],
        [far, -far, far],
        [1e-300, 0, 0],
        endPoint(c, start),
      ];
      for (let j = 0; j < c.n; j++)
        goals.push([frames[16 * j + 12], frames[16 * j + 13], frames[16 * j + 14]]);
      for (const g of goals) {
        const out = ccdSweep(c, start, g, new Float64Array(c.n));
        for (const t of out) expect(Number.isFinite(t)).toBe(true);
        const r = ccdSolve(c, start, g, { maxSweeps: 30 });
        for (const t of r.theta) expect(Number.isFinite(t)).toBe(true);
        expect(Number.isFinite(r.error)).toBe(true);
        expect(feasible(c, r.theta)).toBe(true);
      }
    }
    // the flange roll's axis runs through the tool point: ‖a⊥‖ is rounding, and the joint stays
    const arm = createChain(specOf('arm7'));
    for (const { start, goal: g } of cases(arm, 11, 20)) {
      expect(ccdSweep(arm, start, g, new Float64Array(7))[6]).toBe(start[6]);
    }
    expect(CCD_DEGENERATE_RELATIVE).toBeGreaterThan(0);
  });

  it('a goal at E: converged at once with no sweep; a start outside the limits is brought inside', () => {
    const r = ccdSolve(chain, home, forwardKinematics(chain, home).position);
    expect(r.sweeps).toBe(0);
    expect(r.converged).toBe(true);
    const lamp = createChain(specOf('lamp'));
    const out = ccdSweep(lamp, [0, 3, -1, 0], [0.2, 0.1, 0.5], new Float64Array(4));
    expect(feasible(lamp, out)).toBe(true);
  });
});

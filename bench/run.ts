/**
 * npm run bench: figures, not tests. Every figure is printed next to a peer measured in the
 * same run on the same inputs, as a ratio, because absolute times on a shared 2-core machine
 * move from run to run.
 *
 *   1. SVD (full thin U, S, V) against ml-matrix's Golub–Kahan SVD, on the Jacobians the solver
 *      factors (3×7 and 6×7 from arm7, 6×20 from snake(20), 6×100 from snake(100)) and on
 *      random matrices of the same sizes.
 *   2. IK on arm7: 300 reachable position goals (forward kinematics of random poses within the
 *      limits, mulberry32 seed 12345) from one bent start pose, against closed-chain-ik and
 *      three.js CCDIKSolver. Success within 1e-6, median and p90 µs per solve, where each
 *      goal's time is the fastest of TIMED_PASSES passes, for every solver alike.
 *   3. Allocation: garbage-collection events over 10⁵ IKSolver.step() calls after warm-up.
 */
import os from 'node:os';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { PerformanceObserver } from 'node:perf_hooks';
import {
  IKSolver, SVDWorkspace, createChain, forwardKinematics, jacobian, mulberry32, presets, randomPose, svdInto,
} from '../src/solver/index.ts';
import { forwardPositionThree } from './peers/fkThree.ts';

const quick = process.argv.includes('--quick');
/** IK timing: per goal, the fastest of this many timed passes (filters out the machine's noise). */
const TIMED_PASSES = 3;
/** IK timing: each solver in this many fresh processes. */
const PROCESSES = 3;

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}
function quantile(xs: ArrayLike<number>, q: number): number {
  const s = Array.from(xs).sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
}
const fmt = (x: number, d = 1) => x.toFixed(d).padStart(8);

/** µs per call of f over the inputs, repeated for at least `ms` milliseconds. */
function timePerCall(f: (i: number) => void, count: number, ms: number): number {
  let calls = 0;
  const t0 = performance.now();
  let t = t0;
  while (t - t0 < ms) {
    for (let i = 0; i < count; i++) f(i);
    calls += count;
    t = performance.now();
  }
  return ((t - t0) * 1000) / calls;
}

/** The SVD cases: the Jacobians the solver factors, and uniform random matrices (seed 2026). */
function svdCases(): [string, number, number, Float64Array[]][] {
  const rand = mulberry32(2026);
  const arm = createChain(presets.arm7().spec);
  const s20 = createChain(presets.snake(20).spec), s100 = createChain(presets.snake(100).spec);
  const pose = (c: typeof arm) => randomPose(new Float64Array(c.n), rand, c.lower, c.upper);
  const jac = (c: typeof arm, rows: number) => () => jacobian(c, pose(c)).slice(0, rows * c.n);
  const uniform = (m: number, n: number) => () => Float64Array.from({ length: m * n }, () => rand() * 2 - 1);
  const cases: [string, number, number, () => Float64Array][] = [
    ['3×7   arm7 J (position rows)', 3, 7, jac(arm, 3)],
    ['6×7   arm7 J', 6, 7, jac(arm, 6)],
    ['6×20  snake(20) J', 6, 20, jac(s20, 6)],
    ['6×100 snake(100) J', 6, 100, jac(s100, 6)],
    ['3×7   uniform [−1, 1)', 3, 7, uniform(3, 7)],
    ['6×7   uniform', 6, 7, uniform(6, 7)],
    ['6×20  uniform', 6, 20, uniform(6, 20)],
    ['6×100 uniform', 6, 100, uniform(6, 100)],
  ];
  return cases.map(([name, m, n, gen]) => [name, m, n, Array.from({ length: 64 }, gen)]);
}

interface SVDFigures { micros: number[]; sweeps: number[] }

/** µs per SVD for each case, the fastest of several rounds: ours, or ml-matrix's. */
async function svdTimes(who: 'ours' | 'ml'): Promise<SVDFigures> {
  const rounds = quick ? 3 : 7, ms = quick ? 60 : 150;
  const out: SVDFigures = { micros: [], sweeps: [] };
  // ml-matrix is imported only in its own process: merely loading it made our code that ran
  // after it 20% slower (measured on the IK solve), as loading gl-matrix did.
  const ml = who === 'ml' ? await import('ml-matrix') : null;
  const ws = new SVDWorkspace();
  for (const [, m, n, mats] of svdCases()) {
    let f: (i: number) => void;
    if (ml) {
      const mlMats = mats.map((a) => ml.Matrix.from1DArray(m, n, Array.from(a)));
      f = (i) => { new ml.SVD(mlMats[i], { autoTranspose: true }); };
    } else f = (i) => { svdInto(ws, mats[i], m, n); };
    let sweeps = 0;
    if (!ml) for (const a of mats) sweeps += svdInto(ws, a, m, n).sweeps;
    const t: number[] = [];
    for (let r = 0; r < rounds; r++) t.push(timePerCall(f, mats.length, ms));
    out.micros.push(Math.min(...t));
    out.sweeps.push(sweeps / mats.length);
  }
  return out;
}

function printSVD(ours: SVDFigures, ml: SVDFigures): void {
  console.log('\n## SVD: one-sided Jacobi (this project) vs ml-matrix 6.15 SVD, full thin U, S, V');
  console.log('   (ours: svdInto with a reused workspace, no warm start; ml-matrix: new SVD(M, { autoTranspose: true }) on a');
  console.log('    prebuilt Matrix; each in processes of its own, on the same 64 matrices per case; the fastest of 7 rounds)');
  console.log(`   ${'matrices'.padEnd(30)} ${'ours µs'.padStart(8)} ${'ml µs'.padStart(8)} ${'ratio'.padStart(8)}  sweeps`);
  svdCases().forEach(([name], i) => {
    const o = ours.micros[i], t = ml.micros[i];
    console.log(`   ${name.padEnd(30)} ${fmt(o, 2)} ${fmt(t, 2)} ${fmt(t / o, 2)}×  ${ours.sweeps[i].toFixed(1)}`);
  });
}

/** The shared IK problem: arm7, 300 reachable goals (mulberry32 seed 12345), one start pose. */
function ikProblem() {
  const { spec, home } = presets.arm7();
  const chain = createChain(spec);
  const rand = mulberry32(12345);
  const goals = Array.from({ length: 300 }, () => {
    const p = forwardKinematics(chain, randomPose(new Float64Array(chain.n), rand, chain.lower, chain.upper)).position;
    return [p[0], p[1], p[2]] as [number, number, number];
  });
  return { spec, home, chain, goals };
}

interface IKFigures { name: string; errors: number[]; micros: number[]; iterations?: number[]; restarts?: number }

/** Ours: one IKSolver reused; per goal, Θ and the goal are set (untimed), then solve() is timed. */
function ikOurs(): IKFigures {
  const { spec, home, chain, goals } = ikProblem();
  const solver = new IKSolver(chain, home);
  const start = Float64Array.from(home);
  const goal = { position: new Float64Array(3) };
  const micros = new Float64Array(goals.length);
  const iters: number[] = [], restarts: number[] = [];
  const thetas: Float64Array[] = [];
  const runOurs = () => {
    for (let i = 0; i < goals.length; i++) {
      solver.setTheta(start);
      goal.position.set(goals[i]);
      solver.setGoal(goal);
      const t0 = performance.now();
      const res = solver.solve();
      const t1 = performance.now();
      micros[i] = (t1 - t0) * 1000;
      thetas[i] = res.theta;
      iters[i] = res.iterations;
      restarts[i] = res.restarts;
    }
  };
  // warm-up passes over the same goals (as the peer adapters warm up on theirs), then the timed
  // ones: per goal, the fastest of TIMED_PASSES passes (the same for every solver). The warm-up
  // runs the very same code as the timed passes, so nothing is compiled anew in between.
  for (let pass = 0; pass < 5; pass++) runOurs();
  const best = new Array<number>(goals.length).fill(Infinity);
  for (let pass = 0; pass < TIMED_PASSES; pass++) {
    runOurs();
    for (let i = 0; i < goals.length; i++) best[i] = Math.min(best[i], micros[i]);
  }
  // the error measured the same way as the peers': an independent FK (three.js) of the final angles
  const errors = thetas.map((th, i) => {
    const e = forwardPositionThree(spec, th);
    return Math.hypot(e[0] - goals[i][0], e[1] - goals[i][1], e[2] - goals[i][2]);
  });
  return { name: 'this project (DLS, defaults)', errors, micros: best, iterations: iters, restarts: restarts.reduce((a, b) => a + b, 0) };
}

async function ikPeer(which: 'ccik' | 'ccd'): Promise<IKFigures> {
  const { spec, home, goals } = ikProblem();
  // imported here, in the peer's own process: importing a peer can slow the code around it
  // (measured: importing gl-matrix, a dependency of closed-chain-ik, slowed our solve by 20%)
  const run = which === 'ccik'
    ? (await import('./peers/closedChainIK.ts')).solveWithClosedChainIK
    : (spec0: typeof spec, h: number[], g: typeof goals) => ccdModule.solveWithCCD(spec0, h, g, 200);
  const ccdModule = which === 'ccd' ? await import('./peers/ccdThree.ts') : (null as never);
  const runs = Array.from({ length: TIMED_PASSES }, () => run(spec, home, goals));
  const micros = Array.from(runs[0].micros);
  for (const r of runs.slice(1)) r.micros.forEach((t, i) => { micros[i] = Math.min(micros[i], t); });
  return { name: runs[0].name, errors: Array.from(runs[0].positionError), micros };
}

function printIK(rows: IKFigures[]): void {
  console.log('\n## IK on arm7: 300 reachable position goals (mulberry32 seed 12345), one bent start pose');
  console.log(`   (each solver in ${PROCESSES} processes of its own; per goal, the fastest of ${TIMED_PASSES} timed passes in each, after warm-up)`);
  const ourMedian = quantile(rows[0].micros, 0.5);
  console.log(`   ${'solver'.padEnd(44)} ${'≤1e-6'.padStart(7)} ${'≤1e-3'.padStart(7)} ${'median µs'.padStart(10)} ${'p90 µs'.padStart(9)} ${'median vs ours'.padStart(15)}`);
  for (const r of rows) {
    const ok6 = r.errors.filter((x) => x <= 1e-6).length, ok3 = r.errors.filter((x) => x <= 1e-3).length;
    const med = quantile(r.micros, 0.5);
    console.log(`   ${r.name.slice(0, 44).padEnd(44)} ${`${ok6}/300`.padStart(7)} ${`${ok3}/300`.padStart(7)} ${fmt(med, 1).padStart(10)} ${fmt(quantile(r.micros, 0.9), 1).padStart(9)} ${`${(med / ourMedian).toFixed(1)}×`.padStart(15)}`);
  }
  const o = rows[0];
  console.log(`   ours: median ${median(o.iterations!)} iterations per solve (p90 ${quantile(o.iterations!, 0.9)}), ${o.restarts} restarts in all`);
}

async function allocationBench(): Promise<void> {
  console.log('\n## Allocation: GC events over 10⁵ IKSolver.step() calls after warm-up (arm7, moving goal)');
  const chain = createChain(presets.arm7().spec);
  const rand = mulberry32(7);
  const goals = Array.from({ length: 50 }, () => forwardKinematics(chain, randomPose(new Float64Array(chain.n), rand, chain.lower, chain.upper)).position);
  const solver = new IKSolver(chain, presets.arm7().home);
  const goal = { position: new Float64Array(3) };
  const run = () => {
    solver.setTheta(presets.arm7().home);
    for (let i = 0; i < 100_000; i++) {
      const g = goals[Math.floor(i / 40) % goals.length];
      goal.position[0] = g[0]; goal.position[1] = g[1] + 0.01 * Math.sin(i * 0.3); goal.position[2] = g[2];
      solver.setGoal(goal);
      solver.step();
    }
  };
  run();
  run();
  let events = 0;
  const obs = new PerformanceObserver((list) => { events += list.getEntries().length; });
  await new Promise((r) => setTimeout(r, 50));
  obs.observe({ entryTypes: ['gc'] });
  const t0 = performance.now();
  run();
  const t = performance.now() - t0;
  await new Promise((r) => setTimeout(r, 50));
  obs.disconnect();
  console.log(`   GC events: ${events}   (${((t * 1000) / 100_000).toFixed(2)} µs per step)`);
}

// Each section runs in a fresh process, so that the JIT's work on one section's code paths
// (e.g. the SVD's preconditioned path on 6×100), or a peer's module, cannot tilt another's figures.
const sectionArg = process.argv.indexOf('--section');
if (sectionArg >= 0) {
  const name = process.argv[sectionArg + 1];
  if (name === 'alloc') await allocationBench();
  else if (name === 'browser') await (await import('./browser.ts')).browserBench();
  else {
    const figures = name === 'svd-ours' ? await svdTimes('ours') : name === 'svd-ml' ? await svdTimes('ml')
      : name === 'ik-ours' ? ikOurs() : await ikPeer(name === 'ik-ccik' ? 'ccik' : 'ccd');
    process.stdout.write(`${JSON.stringify(figures)}\n`);
  }
} else {
  console.log(`# npm run bench — ${new Date().toISOString().slice(0, 10)}, Node ${process.version}, ${os.cpus().length} cores (${os.cpus()[0]?.model ?? 'unknown CPU'})`);
  const section = (name: string, capture: boolean) => {
    // --single-threaded: V8's background threads (concurrent compilation, GC helpers) otherwise
    // share this 2-core machine with the timed code, and a run's figures came out 1.5× slower
    // at random. It applies to every solver measured alike.
    const args = ['--single-threaded', ...process.execArgv, fileURLToPath(import.meta.url), '--section', name, ...(quick ? ['--quick'] : [])];
    const r = spawnSync(process.execPath, args, { stdio: capture ? ['ignore', 'pipe', 'inherit'] : 'inherit', encoding: 'utf8' });
    if (r.status !== 0) process.exit(r.status ?? 1);
    return capture ? JSON.parse(r.stdout.trim().split('\n').pop() as string) : null;
  };
  // per case, the fastest over PROCESSES processes
  const svd = (name: string): SVDFigures => {
    const runs: SVDFigures[] = Array.from({ length: quick ? 1 : PROCESSES }, () => section(name, true));
    return { micros: runs[0].micros.map((_, i) => Math.min(...runs.map((r) => r.micros[i]))), sweeps: runs[0].sweeps };
  };
  printSVD(svd('svd-ours'), svd('svd-ml'));
  // Each IK solver runs in PROCESSES fresh processes (a whole process sometimes runs 1.5× slower
  // on this machine, whatever it runs); per goal, the fastest time over all of them counts.
  const ik = (name: string): IKFigures => {
    const runs: IKFigures[] = Array.from({ length: quick ? 1 : PROCESSES }, () => section(name, true));
    const r = runs[0];
    for (const other of runs.slice(1)) other.micros.forEach((t, i) => { r.micros[i] = Math.min(r.micros[i], t); });
    return r;
  };
  printIK([ik('ik-ours'), ik('ik-ccik'), ik('ik-ccd')]);
  section('alloc', false);
  section('browser', false);
}

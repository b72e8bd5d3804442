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
 *   3. Side by side in one process (ml-matrix and closed-chain-ik loaded beside our code, as an
 *      application would have them): svd() one-shot and svdInto reused against ml-matrix, and
 *      solveIK() one-shot and a reused IKSolver against closed-chain-ik, with the goals of issue 9
 *      (svd() ≥ 2×, svdInto ≥ 3×, solveIK() ≥ 10×, IKSolver ≥ 20× faster).
 *   4. Allocation: bytes allocated in src/solver by setGoal() + step() after warm-up, counted by
 *      V8's sampling heap profiler (the probe of tests/solver/alloc.test.ts).
 *   5. IKSolver.step() on the humanoid with 5 dragged goals (bench/multi.ts; issue 12, item 3:
 *      median ≤ 50 µs), against the serial IKSolver's step() on snake(33) and arm7 and the textbook
 *      step with ml-matrix (pseudoInverse(J)·dX on the same stacked J's), with our step in parts.
 *
 * `--only multi` runs section 5 alone, `--only trees` the tree section (and `--quick` shortens
 * every section).
 */
import { timePerCall } from './timing.ts';
import os from 'node:os';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import {
  IKSolver,
  LECTURE_ITERATION,
  SVDWorkspace,
  createChain,
  forwardKinematics,
  jacobian,
  mulberry32,
  presets,
  randomPose,
  solveIK,
  svd,
  svdInto,
} from '../src/solver/index.ts';
import { forwardPositionThree } from './peers/fkThree.ts';
import {
  type MultiFigures,
  type SerialFigures,
  multiML,
  multiOurs,
  printMulti,
  serialOurs,
} from './multi.ts';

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

/** The SVD cases: the Jacobians the solver factors, and uniform random matrices (seed 2026). */
function svdCases(): [string, number, number, Float64Array[]][] {
  const rand = mulberry32(2026);
  const arm = createChain(presets.arm7().spec);
  const s20 = createChain(presets.snake(20).spec),
    s100 = createChain(presets.snake(100).spec);
  const pose = (c: typeof arm) => randomPose(new Float64Array(c.n), rand, c.lower, c.upper);
  const jac = (c: typeof arm, rows: number) => () => jacobian(c, pose(c)).slice(0, rows * c.n);
  const uniform = (m: number, n: number) => () =>
    Float64Array.from({ length: m * n }, () => rand() * 2 - 1);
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

interface SVDFigures {
  micros: number[];
  sweeps: number[];
}

/** µs per SVD for each case, the fastest of several rounds: ours, or ml-matrix's. */
async function svdTimes(who: 'ours' | 'ml'): Promise<SVDFigures> {
  const rounds = quick ? 3 : 7,
    ms = quick ? 60 : 150;
  const out: SVDFigures = { micros: [], sweeps: [] };
  // ml-matrix is imported only in its own process: merely loading it made our code that ran
  // after it 20% slower (measured on the IK solve), as loading gl-matrix did.
  const ml = who === 'ml' ? await import('ml-matrix') : null;
  const ws = new SVDWorkspace();
  for (const [, m, n, mats] of svdCases()) {
    let f: (i: number) => void;
    if (ml) {
      const mlMats = mats.map((a) => ml.Matrix.from1DArray(m, n, Array.from(a)));
      f = (i) => {
        new ml.SVD(mlMats[i], { autoTranspose: true });
      };
    } else
      f = (i) => {
        svdInto(ws, mats[i], m, n);
      };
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
  console.log(
    '   (ours: svdInto with a reused workspace, no warm start; ml-matrix: new SVD(M, { autoTranspose: true }) on a',
  );
  console.log(
    '    prebuilt Matrix; each in processes of its own, on the same 64 matrices per case; the fastest of 7 rounds)',
  );
  console.log(
    `   ${'matrices'.padEnd(30)} ${'ours µs'.padStart(8)} ${'ml µs'.padStart(8)} ${'ratio'.padStart(8)}  sweeps`,
  );
  svdCases().forEach(([name], i) => {
    const o = ours.micros[i],
      t = ml.micros[i];
    console.log(
      `   ${name.padEnd(30)} ${fmt(o, 2)} ${fmt(t, 2)} ${fmt(t / o, 2)}×  ${ours.sweeps[i].toFixed(1)}`,
    );
  });
}

/** The shared IK problem: arm7, 300 reachable goals (mulberry32 seed 12345), one start pose. */
function ikProblem() {
  const { spec, home } = presets.arm7();
  const chain = createChain(spec);
  const rand = mulberry32(12345);
  const goals = Array.from({ length: 300 }, () => {
    const p = forwardKinematics(
      chain,
      randomPose(new Float64Array(chain.n), rand, chain.lower, chain.upper),
    ).position;
    return [p[0], p[1], p[2]] as [number, number, number];
  });
  return { spec, home, chain, goals };
}

interface IKFigures {
  name: string;
  errors: number[];
  micros: number[];
  iterations?: number[];
  restarts?: number;
}

/** Ours: one IKSolver reused; per goal, Θ and the goal are set (untimed), then solve() is timed. */
function ikOurs(): IKFigures {
  const { spec, home, chain, goals } = ikProblem();
  const solver = new IKSolver(chain, home);
  const start = Float64Array.from(home);
  const goal = { position: new Float64Array(3) };
  const micros = new Float64Array(goals.length);
  const iters: number[] = [],
    restarts: number[] = [];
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
  return {
    name: 'this project (DLS, defaults)',
    errors,
    micros: best,
    iterations: iters,
    restarts: restarts.reduce((a, b) => a + b, 0),
  };
}

async function ikPeer(which: 'ccik' | 'ccd'): Promise<IKFigures> {
  const { spec, home, goals } = ikProblem();
  // imported here, in the peer's own process: importing a peer can slow the code around it
  // (measured: importing gl-matrix, a dependency of closed-chain-ik, slowed our solve by 20%)
  const run =
    which === 'ccik'
      ? (await import('./peers/closedChainIK.ts')).solveWithClosedChainIK
      : (spec0: typeof spec, h: number[], g: typeof goals) =>
          ccdModule.solveWithCCD(spec0, h, g, 200);
  const ccdModule = which === 'ccd' ? await import('./peers/ccdThree.ts') : (null as never);
  const runs = Array.from({ length: TIMED_PASSES }, () => run(spec, home, goals));
  const micros = Array.from(runs[0].micros);
  for (const r of runs.slice(1))
    r.micros.forEach((t, i) => {
      micros[i] = Math.min(micros[i], t);
    });
  return { name: runs[0].name, errors: Array.from(runs[0].positionError), micros };
}

function printIK(rows: IKFigures[]): void {
  console.log(
    '\n## IK on arm7: 300 reachable position goals (mulberry32 seed 12345), one bent start pose',
  );
  console.log(
    `   (each solver in ${PROCESSES} processes of its own; per goal, the fastest of ${TIMED_PASSES} timed passes in each, after warm-up)`,
  );
  const ourMedian = quantile(rows[0].micros, 0.5);
  console.log(
    `   ${'solver'.padEnd(44)} ${'≤1e-6'.padStart(7)} ${'≤1e-3'.padStart(7)} ${'median µs'.padStart(10)} ${'p90 µs'.padStart(9)} ${'median vs ours'.padStart(15)}`,
  );
  for (const r of rows) {
    const ok6 = r.errors.filter((x) => x <= 1e-6).length,
      ok3 = r.errors.filter((x) => x <= 1e-3).length;
    const med = quantile(r.micros, 0.5);
    console.log(
      `   ${r.name.slice(0, 44).padEnd(44)} ${`${ok6}/300`.padStart(7)} ${`${ok3}/300`.padStart(7)} ${fmt(med, 1).padStart(10)} ${fmt(quantile(r.micros, 0.9), 1).padStart(9)} ${`${(med / ourMedian).toFixed(1)}×`.padStart(15)}`,
    );
  }
  const o = rows[0];
  console.log(
    `   ours: median ${median(o.iterations!)} iterations per solve (p90 ${quantile(o.iterations!, 0.9)}), ${o.restarts} restarts in all`,
  );
}

/** µs per call of each of fs, the fastest of `rounds` rounds, the functions taking turns in each. */
function interleaved(
  fs: ((i: number) => void)[],
  count: number,
  rounds: number,
  ms: number,
): number[] {
  const best = fs.map(() => Infinity);
  for (let r = 0; r < rounds; r++)
    fs.forEach((f, j) => {
      best[j] = Math.min(best[j], timePerCall(f, count, ms));
    });
  return best;
}

/** Per goal, the fastest of `passes` timed passes of solveOne(i) (µs), after `warm` untimed passes. */
function perGoalTimes(
  count: number,
  solveOne: (i: number) => void,
  warm: number,
  passes: number,
): number[] {
  for (let p = 0; p < warm; p++) for (let i = 0; i < count; i++) solveOne(i);
  const best = new Array<number>(count).fill(Infinity);
  for (let p = 0; p < passes; p++) {
    for (let i = 0; i < count; i++) {
      const t0 = performance.now();
      solveOne(i);
      best[i] = Math.min(best[i], (performance.now() - t0) * 1000);
    }
  }
  return best;
}

async function sameProcessBench(): Promise<void> {
  const ml = await import('ml-matrix');
  const { solveWithClosedChainIK } = await import('./peers/closedChainIK.ts');
  const rounds = quick ? 3 : 9,
    ms = quick ? 40 : 100;
  console.log(
    '\n## Side by side in one process (ml-matrix and closed-chain-ik loaded beside our code)',
  );
  console.log(
    '   SVD, full thin U, S, V: svd() one-shot (fresh result arrays), svdInto (a reused workspace), ml-matrix new SVD();',
  );
  console.log(
    `   the three take turns, the fastest of ${rounds} rounds each. Goals: svd() ≥ 2×, svdInto ≥ 3× faster than ml-matrix`,
  );
  console.log(
    `   ${'matrices'.padEnd(30)} ${'svd() µs'.padStart(9)} ${'svdInto µs'.padStart(11)} ${'ml µs'.padStart(8)} ${'ml/svd()'.padStart(9)} ${'ml/svdInto'.padStart(11)}`,
  );
  for (const [name, m, n, mats] of svdCases()) {
    const ws = new SVDWorkspace();
    const mlMats = mats.map((a) => ml.Matrix.from1DArray(m, n, Array.from(a)));
    const [one, into, theirs] = interleaved(
      [
        (i) => {
          svd(mats[i], m, n);
        },
        (i) => {
          svdInto(ws, mats[i], m, n);
        },
        (i) => {
          new ml.SVD(mlMats[i], { autoTranspose: true });
        },
      ],
      mats.length,
      rounds,
      ms,
    );
    console.log(
      `   ${name.padEnd(30)} ${fmt(one, 2).padStart(9)} ${fmt(into, 2).padStart(11)} ${fmt(theirs, 2)} ${`${(theirs / one).toFixed(2)}×`.padStart(9)} ${`${(theirs / into).toFixed(2)}×`.padStart(11)}`,
    );
  }
  const { spec, home, chain, goals } = ikProblem();
  const start = Float64Array.from(home);
  const solver = new IKSolver(chain, home);
  const goal = { position: new Float64Array(3) };
  const passes = quick ? 1 : TIMED_PASSES;
  const reused = perGoalTimes(
    goals.length,
    (i) => {
      solver.setTheta(start);
      goal.position.set(goals[i]);
      solver.setGoal(goal);
      solver.solve();
    },
    5,
    passes,
  );
  const oneShot = perGoalTimes(
    goals.length,
    (i) => {
      solveIK(chain, start, { position: goals[i] });
    },
    5,
    passes,
  );
  const runs = Array.from({ length: passes }, () => solveWithClosedChainIK(spec, home, goals));
  const ccik = Array.from(runs[0].micros);
  for (const r of runs.slice(1))
    r.micros.forEach((t, i) => {
      ccik[i] = Math.min(ccik[i], t);
    });
  const med = (xs: ArrayLike<number>) => quantile(xs, 0.5);
  console.log(
    `\n   IK on arm7, the 300 goals of the IK section, from one start pose; per goal the fastest of ${passes} timed passes`,
  );
  console.log(
    '   Goals: solveIK() ≥ 10×, a reused IKSolver ≥ 20× faster than closed-chain-ik (median µs per solve)',
  );
  console.log(
    `   ${'solver'.padEnd(44)} ${'median µs'.padStart(10)} ${'closed-chain-ik / it'.padStart(21)}`,
  );
  console.log(
    `   ${'solveIK(chain, Θ₀, goal), one-shot'.padEnd(44)} ${fmt(med(oneShot), 1).padStart(10)} ${`${(med(ccik) / med(oneShot)).toFixed(1)}×`.padStart(21)}`,
  );
  console.log(
    `   ${'IKSolver reused (setTheta, setGoal, solve)'.padEnd(44)} ${fmt(med(reused), 1).padStart(10)} ${`${(med(ccik) / med(reused)).toFixed(1)}×`.padStart(21)}`,
  );
  console.log(`   ${runs[0].name.slice(0, 44).padEnd(44)} ${fmt(med(ccik), 1).padStart(10)}`);
}

async function allocationBench(): Promise<void> {
  console.log(
    '\n## Allocation: bytes allocated in src/solver per pass of 2·10⁵ setGoal() + step() after warm-up',
  );
  console.log(
    "   (tests/helpers/allocProbe.ts: V8's sampling heap profiler at a fixed 8-byte interval, --single-threaded; moving goal)",
  );
  const probe = fileURLToPath(new URL('../tests/helpers/allocProbe.ts', import.meta.url));
  const cases: [string, string, object][] = [
    ['arm7', 'DLS, the library defaults', {}],
    ['arm7', "DLS, the lecture's iteration", { ...LECTURE_ITERATION, maxJointStep: 1e300 }],
    ['puma6 pose', 'DLS, defaults, orientation goals', {}],
  ];
  for (const [preset, name, options] of cases) {
    const r = spawnSync(
      process.execPath,
      [
        '--single-threaded',
        '--sampling-heap-profiler-suppress-randomness',
        '--import',
        'tsx',
        probe,
        JSON.stringify(options),
        ...preset.split(' '),
      ],
      { encoding: 'utf8' },
    );
    if (r.status !== 0) {
      console.log(`   ${preset}, ${name}: the probe failed: ${r.stderr.slice(-400)}`);
      continue;
    }
    const { passes } = JSON.parse(r.stdout.trim().split('\n').pop()!) as {
      passes: { gc: number; sites: Record<string, number> }[];
    };
    const bytes = passes.map((p) => Object.values(p.sites).reduce((x, y) => x + y, 0));
    console.log(
      `   ${`${preset}, ${name}`.padEnd(48)} bytes per measured pass: ${bytes.join(', ').padEnd(16)} GC events: ${passes.map((p) => p.gc).join(', ')}`,
    );
  }
}

// Each section runs in a fresh process, so that the JIT's work on one section's code paths
// (e.g. the SVD's preconditioned path on 6×100), or a peer's module, cannot tilt another's figures.
const sectionArg = process.argv.indexOf('--section');
if (sectionArg >= 0) {
  const name = process.argv[sectionArg + 1];
  if (name === 'alloc') await allocationBench();
  else if (name === 'same-process') await sameProcessBench();
  else if (name === 'browser') await (await import('./browser.ts')).browserBench();
  else if (name === 'multi')
    process.stdout.write(
      `${JSON.stringify({ ours: multiOurs(quick), serial: serialOurs(quick) })}\n`,
    );
  else if (name === 'multi-ml') process.stdout.write(`${JSON.stringify(await multiML(quick))}\n`);
  else if (name === 'trees') (await import('./trees.ts')).treeBench(quick);
  else {
    const figures =
      name === 'svd-ours'
        ? await svdTimes('ours')
        : name === 'svd-ml'
          ? await svdTimes('ml')
          : name === 'ik-ours'
            ? ikOurs()
            : await ikPeer(name === 'ik-ccik' ? 'ccik' : 'ccd');
    process.stdout.write(`${JSON.stringify(figures)}\n`);
  }
} else {
  console.log(
    `# npm run bench — ${new Date().toISOString().slice(0, 10)}, Node ${process.version}, ${os.cpus().length} cores (${os.cpus()[0]?.model ?? 'unknown CPU'})`,
  );
  const section = (name: string, capture: boolean) => {
    // --single-threaded: V8's background threads (concurrent compilation, GC helpers) otherwise
    // share this 2-core machine with the timed code, and a run's figures came out 1.5× slower
    // at random. It applies to every solver measured alike.
    const args = [
      '--single-threaded',
      ...process.execArgv,
      fileURLToPath(import.meta.url),
      '--section',
      name,
      ...(quick ? ['--quick'] : []),
    ];
    const r = spawnSync(process.execPath, args, {
      stdio: capture ? ['ignore', 'pipe', 'inherit'] : 'inherit',
      encoding: 'utf8',
    });
    if (r.status !== 0) process.exit(r.status ?? 1);
    return capture ? JSON.parse(r.stdout.trim().split('\n').pop() as string) : null;
  };
  // per case, the fastest over PROCESSES processes
  const svd = (name: string): SVDFigures => {
    const runs: SVDFigures[] = Array.from({ length: quick ? 1 : PROCESSES }, () =>
      section(name, true),
    );
    return {
      micros: runs[0].micros.map((_, i) => Math.min(...runs.map((r) => r.micros[i]))),
      sweeps: runs[0].sweeps,
    };
  };
  // section 5: per step, the fastest over PROCESSES processes (the ml-matrix peer: the fastest process)
  const multi = () => {
    const runs: { ours: MultiFigures[]; serial: SerialFigures[] }[] = Array.from(
      { length: quick ? 1 : PROCESSES },
      () => section('multi', true),
    );
    const r = runs[0];
    for (const other of runs.slice(1)) {
      other.ours.forEach((c, k) =>
        c.micros.forEach((t, i) => {
          r.ours[k].micros[i] = Math.min(r.ours[k].micros[i], t);
        }),
      );
      other.serial.forEach((c, k) =>
        c.micros.forEach((t, i) => {
          r.serial[k].micros[i] = Math.min(r.serial[k].micros[i], t);
        }),
      );
      // the breakdown: the fastest process's parts, part by part
      const p = r.ours[0].parts!,
        o = other.ours[0].parts!;
      p.frames = Math.min(p.frames, o.frames);
      p.jacobian = Math.min(p.jacobian, o.jacobian);
      p.svd = Math.min(p.svd, o.svd);
      p.gains = Math.min(p.gains, o.gains);
    }
    const mls: { svd: number; pinvStep: number }[] = Array.from(
      { length: quick ? 1 : PROCESSES },
      () => section('multi-ml', true),
    );
    printMulti(
      r.ours,
      r.serial,
      {
        svd: Math.min(...mls.map((x) => x.svd)),
        pinvStep: Math.min(...mls.map((x) => x.pinvStep)),
      },
      quick ? 1 : PROCESSES,
    );
  };
  const only = process.argv.indexOf('--only');
  if (only >= 0) {
    const what = process.argv[only + 1];
    if (what !== 'multi' && what !== 'trees') {
      console.error(`--only: the sections that run alone: multi, trees (got ${what})`);
      process.exit(2);
    }
    if (what === 'multi') multi();
    else section('trees', false);
    process.exit(0);
  }
  printSVD(svd('svd-ours'), svd('svd-ml'));
  // Each IK solver runs in PROCESSES fresh processes (a whole process sometimes runs 1.5× slower
  // on this machine, whatever it runs); per goal, the fastest time over all of them counts.
  const ik = (name: string): IKFigures => {
    const runs: IKFigures[] = Array.from({ length: quick ? 1 : PROCESSES }, () =>
      section(name, true),
    );
    const r = runs[0];
    for (const other of runs.slice(1))
      other.micros.forEach((t, i) => {
        r.micros[i] = Math.min(r.micros[i], t);
      });
    return r;
  };
  printIK([ik('ik-ours'), ik('ik-ccik'), ik('ik-ccd')]);
  section('same-process', false);
  section('alloc', false);
  section('browser', false);
  multi();
  section('trees', false);
}

/**
 * The allocation probe of tests/solver/alloc.test.ts, run as a process of its own:
 *     node --single-threaded --sampling-heap-profiler-suppress-randomness --import tsx \
 *       tests/helpers/allocProbe.ts '<options JSON>' [preset key] [pose]
 * so that nothing but the solver and this driver runs in its heap. The chain is arm7 or the
 * preset named; the goal moves (50 reachable goals in turn, nudged every step as in a drag, and
 * with 'pose' each with its orientation too), and setGoal() and step() run once per step.
 *
 * Three warm-up passes of 2·10⁵ steps (see the third below), then three measured passes. Each measured pass runs under
 * V8's sampling heap profiler at a fixed interval of SAMPLING_INTERVAL bytes (the flag above
 * suppresses its randomness), objects later collected by either GC included, so that every
 * allocation of 8 bytes or more is recorded with its stack. The bytes recorded in frames of
 * src/solver (or called from them) are summed per function. `--single-threaded` compiles on the
 * main thread, so when each function is optimized depends on the steps run, not on the
 * machine's load. Counted, not timed. Prints {"passes":[{ gc, sites }…]} as JSON.
 * The goal sequence is computed before the warm-up, so the driver itself allocates nothing.
 */
import { Session } from 'node:inspector/promises';
import { PerformanceObserver } from 'node:perf_hooks';
import {
  IKSolver,
  type IterationRecord,
  SVDWorkspace,
  createChain,
  forwardKinematics,
  presetByKey,
  svdInto,
} from '../../src/solver/index.ts';
import { mulberry32, randomTheta } from './random.ts';

/** The sampling heap profiler's interval (bytes), at or below the smallest heap object (a HeapNumber, 16 bytes): every allocation is recorded. */
const SAMPLING_INTERVAL = 8;
const options = JSON.parse(process.argv[2] ?? '{}');
// the chain: a preset key (arm7 by default; planar3's task Jacobian has two rows, so its SVD runs
// the reference kernel, k = 2)
const presetKey = process.argv[3] ?? 'arm7';
const preset = presetByKey(presetKey);
const chain = createChain(preset.spec);
const rand = mulberry32(7);
const fks = Array.from({ length: 50 }, () =>
  forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)),
);
const goals = fks.map((f) => f.position);
// 'pose' as the third argument: each goal also has the orientation of its pose, so the task
// Jacobian has six rows (the k = 6 kernel); the orientation of the current goal, set per step
const withOrientation = process.argv[4] === 'pose';
const quats = new Float64Array(4 * fks.length);
fks.forEach((f, i) => quats.set(f.orientation, 4 * i));
// one cycle of the drag: 50 goals × 40 steps, each nudged by a wobble of 1 cm
const CYCLE = 50 * 40;
const seq = new Float64Array(3 * CYCLE);
for (let i = 0; i < CYCLE; i++) {
  const g = goals[Math.floor(i / 40)],
    w = 0.01 * Math.sin(i * 0.3);
  seq[3 * i] = g[0] + w;
  seq[3 * i + 1] = g[1];
  seq[3 * i + 2] = g[2] - w;
}
const solver = new IKSolver(chain, preset.home, options);
const goal: { position: Float64Array; orientation?: Float64Array } = {
  position: new Float64Array(3),
};
if (withOrientation) goal.orientation = new Float64Array(4);
const home = preset.home;
function run(steps: number, after?: (rec: IterationRecord) => void): void {
  const p = goal.position,
    q = goal.orientation;
  for (let i = 0, k = 0; i < steps; i++, k = k + 3 === 3 * CYCLE ? 0 : k + 3) {
    p[0] = seq[k];
    p[1] = seq[k + 1];
    p[2] = seq[k + 2];
    if (q) {
      const o = 4 * Math.floor(k / 120); // 40 steps of 3 entries per goal
      q[0] = quats[o];
      q[1] = quats[o + 1];
      q[2] = quats[o + 2];
      q[3] = quats[o + 3];
    }
    solver.setGoal(goal);
    const rec = solver.step();
    if (after) after(rec);
  }
}
const settle = () => new Promise((resolve) => setTimeout(resolve, 50));
const session = new Session();
session.connect();
interface ProfileNode {
  callFrame: { functionName: string; url: string; lineNumber: number };
  selfSize: number;
  children: ProfileNode[];
}
/** One measured pass: GC events (perf_hooks) and, from V8's sampling heap profiler, the bytes sampled per allocating frame. */
async function measure(f: () => void): Promise<{ gc: number; sites: Record<string, number> }> {
  let gc = 0;
  const obs = new PerformanceObserver((list) => {
    gc += list.getEntries().length;
  });
  await settle();
  await session.post('HeapProfiler.startSampling', {
    samplingInterval: SAMPLING_INTERVAL,
    includeObjectsCollectedByMajorGC: true,
    includeObjectsCollectedByMinorGC: true,
  });
  obs.observe({ entryTypes: ['gc'] });
  f();
  obs.disconnect();
  const { profile } = (await session.post('HeapProfiler.stopSampling')) as unknown as {
    profile: { head: ProfileNode };
  };
  await settle();
  const sites: Record<string, number> = {};
  const walk = (node: ProfileNode, inSolver: boolean): void => {
    const here = inSolver || node.callFrame.url.includes('/src/solver/');
    if (node.selfSize > 0 && here) {
      const key = `${node.callFrame.functionName || '(anonymous)'} ${node.callFrame.url.replace(/^.*\/src\//, 'src/')}:${node.callFrame.lineNumber + 1}`;
      sites[key] = (sites[key] ?? 0) + node.selfSize;
    }
    for (const c of node.children) walk(c, here);
  };
  walk(profile.head, false);
  return { gc, sites };
}
// warm-up: every path of step() reaches the optimizing compiler, the same steps as measured
for (let i = 0; i < 2; i++) {
  solver.setTheta(home);
  run(200_000);
}
// The SVD's reference kernel runs in step() only when a specialised kernel hands over (a row
// collapses at a singular pose: a few dozen times a pass), too rarely for the drag alone to get
// it optimized. So a third warm-up pass also factors every step's Jacobian with the reference
// kernel, the same matrices the drag meets, those that are handed over included.
{
  const ws = new SVDWorkspace(),
    reference = { kernel: 'reference' } as const;
  solver.setTheta(home);
  run(200_000, (rec) => {
    svdInto(ws, rec.J, rec.m, chain.n, reference);
  });
}
const passes: { gc: number; sites: Record<string, number> }[] = [];
for (let i = 0; i < 3; i++) {
  solver.setTheta(home);
  passes.push(await measure(() => run(200_000)));
}
session.disconnect();
console.log(JSON.stringify({ passes }));

/**
 * The allocation probe of tests/solver/alloc.test.ts, run as a process of its own (runProbe of
 * heapProbe.ts, which states the method):
 *     node --single-threaded --sampling-heap-profiler-suppress-randomness --import tsx \
 *       tests/helpers/allocProbe.ts '<options JSON>' [preset key] [pose]
 * with ALLOC_PROBE_STEPS steps a pass (default 2·10⁵). The chain is arm7 or the preset named; the
 * goal moves (50 reachable goals in turn, nudged every step as in a drag, and with 'pose' each
 * with its orientation too), and setGoal() and step() run once per step. Three warm-up passes
 * (see the third below), then three measured passes, all of the same length. Prints
 * {"passes":[{ gc, sites }…]} as JSON. The goal sequence is computed before the warm-up, so the
 * driver itself allocates nothing.
 */
import { Session } from 'node:inspector/promises';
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
import { measurePass, probeSteps } from './heapProbe.ts';

/** Steps a pass: whole cycles of the drag below (2000 steps each), so every goal is visited. */
const PASS = probeSteps(200_000, 2000);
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
const session = new Session();
session.connect();
const measure = (f: () => void) => measurePass(session, f);
// warm-up: every path of step() reaches the optimizing compiler, the same steps as measured
for (let i = 0; i < 2; i++) {
  solver.setTheta(home);
  run(PASS);
}
// The SVD's reference kernel runs in step() only when a specialised kernel hands over (a row
// collapses at a singular pose: a few dozen times a pass), too rarely for the drag alone to get
// it optimized. So a third warm-up pass also factors every step's Jacobian with the reference
// kernel, the same matrices the drag meets, those that are handed over included.
{
  const ws = new SVDWorkspace(),
    reference = { kernel: 'reference' } as const;
  solver.setTheta(home);
  run(PASS, (rec) => {
    svdInto(ws, rec.J, rec.m, chain.n, reference);
  });
}
const passes: { gc: number; sites: Record<string, number> }[] = [];
for (let i = 0; i < 3; i++) {
  solver.setTheta(home);
  passes.push(await measure(() => run(PASS)));
}
session.disconnect();
console.log(JSON.stringify({ passes }));

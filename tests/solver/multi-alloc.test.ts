/**
 * IKSolver.step() allocates nothing after warm-up, on trees and on serial chains (a tree
 * with one effector): over passes of 2·10⁴ steps (6000 by default) with goals that move (setGoalPosition, allocation-free too), V8's sampling heap
 * profiler records no byte allocated in src/solver beyond V8's occasional re-optimisation (at
 * most 2 KB a pass: see the test), by the method of tests/helpers/heapProbe.ts, as
 * tests/solver/tree-alloc.test.ts does for the tree kinematics.
 */
import { describe, expect, it } from 'vitest';
import { count, countLabel } from '../helpers/budget.ts';
import { moduleURL, runProbe } from '../helpers/heapProbe.ts';

const SOLVER = moduleURL('src/solver/index.ts');
/**
 * Steps a pass: 2·10⁴ under test:full, 6000 by default (heapProbe.ts). At 2000 the pseudoinverse
 * on the double Y still left 6224 bytes of a late re-optimisation in the last pass; from 4000 on
 * the last pass is clean in every case.
 */
const STEPS_A_PASS = count(6_000, 20_000);

const PROBE = `
import { Session } from 'node:inspector/promises';
const S = await import(${JSON.stringify(SOLVER)});
const [key, method, orientation, priorities] = process.argv.slice(1);
const preset = key in S.TREE_PRESETS ? S.TREE_PRESETS[key]() : S.presetByKey(key);
const chain = S.createChain(preset.spec);
const fk = S.forwardKinematics(chain, preset.home);
const restarting = priorities === 'restarts';
// 'restarts': attempts of 3 iterations, too short for a moved goal: a restart every few steps
const goals = fk.effectors.map((e, g) => ({ effector: e.name, position: e.position, ...(orientation === 'pose' && g === 0 ? { orientation: e.orientation } : {}), ...(priorities === 'levels' ? { priority: 1 + (g % 3) } : {}) }));
const base = goals.map((g) => [...g.position]);
const solver = new S.IKSolver(chain, preset.home, restarting ? { method, restarts: 1000, maxIterations: 3 } : { method });
solver.setGoals(goals);
let sink = 0, t = 0, restarts = 0;
function run(count) {
  for (let i = 0; i < count; i++) {
    // (restarting: goals moved every 600 steps, a move starts afresh)
    if (i % (restarting ? 600 : 10) === 0) {
      t++;
      for (let g = 0; g < base.length; g++) solver.setGoalPosition(g, base[g][0] + 0.05 * Math.sin(0.01 * t + g), base[g][1] + 0.05 * Math.cos(0.013 * t), base[g][2]);
    }
    const rec = solver.step();
    if (rec.restarted) restarts++;
    sink += rec.dThetaNorm + rec.positionErrors[0] + rec.kappa;
  }
}
const { measurePass, probeSteps } = await import(${JSON.stringify(moduleURL('tests/helpers/heapProbe.ts'))});
const STEPS = probeSteps(20000);
const session = new Session();
session.connect();
const measure = (f) => measurePass(session, f);
for (let i = 0; i < 2; i++) run(STEPS);
const passes = [];
for (let i = 0; i < 3; i++) passes.push(await measure(() => run(STEPS)));
session.disconnect();
console.log(JSON.stringify({ passes, sink: Number.isFinite(sink), restarts }));
`;

const MATRIX: [string, string, string, string][] = [
  ['ytree', 'dls', 'position', 'one level'],
  ['doubley', 'pinv', 'position', 'one level'],
  ['humanoid', 'dls', 'position', 'one level'],
  ['humanoid', 'dls', 'pose', 'one level'],
  // the task-priority solve: goal g at priority 1 + (g mod 3)
  ['doubley', 'pinv', 'position', 'levels'],
  ['humanoid', 'dls', 'pose', 'levels'],
  // serial chains, a tree with one effector: a planar chain's task rows (S·J₆) and the serial
  // reach test (task.ts outOfReach) in setGoalPosition
  ['planar3', 'dls', 'position', 'one level'],
  ['arm7', 'dls', 'pose', 'one level'],
  // the restarts safeguard inside step() (a review of issue 20's one solver: 37 B a restart)
  ['ytree', 'dls', 'position', 'restarts'],
];

describe('allocation: IKSolver.step() after warm-up', () => {
  it.each(MATRIX)(
    `%s, %s, %s goals, %s: step() allocates no byte in src/solver over ${countLabel(STEPS_A_PASS)} steps`,
    (key, method, orientation, priorities) => {
      const { passes, bytes, extra } = runProbe(
        `multi ${key}, ${method}, ${orientation}, ${priorities}`,
        ['--input-type=module', '-e', PROBE, key, method, orientation, priorities],
        STEPS_A_PASS,
      );
      const sink = extra.sink;
      // the restarts case restarts (its attempts are 3 iterations long)
      if (priorities === 'restarts') expect(extra.restarts).toBeGreaterThan(1000);
      else expect(extra.restarts).toBe(0);
      expect(sink).toBe(true);
      expect(passes).toHaveLength(3);
      // no allocation per step (one would be a pass's worth of allocations, ≥ 16 bytes each), but V8
      // re-optimises the solver's longer code now and then, which leaves a kilobyte or so in some
      // passes (measured over seven passes of the humanoid: 1856, 0, 0, 1216, 0 bytes; the task-priority
      // solve 1056, 0, 1344, 0): under 0.1 byte a step, and no collection
      expect(bytes[2]).toBeLessThanOrEqual(2048);
      expect(passes[2].gc).toBe(0);
    },
    130_000,
  );
});

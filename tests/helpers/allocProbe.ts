/**
 * The allocation probe of tests/solver/alloc.test.ts, run as a process of its own
 * (`node --import tsx tests/helpers/allocProbe.ts '<options JSON>'`), so that nothing but the
 * solver and this driver runs in its heap: arm7, a moving goal (50 reachable goals in turn, nudged
 * every step as in a drag), warm-up passes, then measured passes of 2·10⁵ steps each, counting
 * garbage-collection events with a perf_hooks 'gc' observer. Prints {"passes":[…]} as JSON.
 * The goal sequence is computed before the warm-up, so the driver itself allocates nothing.
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { IKSolver, createChain, forwardKinematics, presets } from '../../src/solver/index.ts';
import { mulberry32, randomTheta } from './random.ts';

const options = JSON.parse(process.argv[2] ?? '{}');
const chain = createChain(presets.arm7().spec);
const rand = mulberry32(7);
const goals = Array.from({ length: 50 }, () => forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position);
// one cycle of the drag: 50 goals × 40 steps, each nudged by a wobble of 1 cm
const CYCLE = 50 * 40;
const seq = new Float64Array(3 * CYCLE);
for (let i = 0; i < CYCLE; i++) {
  const g = goals[Math.floor(i / 40)], w = 0.01 * Math.sin(i * 0.3);
  seq[3 * i] = g[0] + w; seq[3 * i + 1] = g[1]; seq[3 * i + 2] = g[2] - w;
}
const solver = new IKSolver(chain, presets.arm7().home, options);
const goal = { position: new Float64Array(3) };
const home = presets.arm7().home;
function run(steps: number): void {
  solver.setTheta(home);
  const p = goal.position;
  for (let i = 0, k = 0; i < steps; i++, k = k + 3 === 3 * CYCLE ? 0 : k + 3) {
    p[0] = seq[k]; p[1] = seq[k + 1]; p[2] = seq[k + 2];
    solver.setGoal(goal);
    solver.step();
  }
}
const settle = () => new Promise((resolve) => setTimeout(resolve, 50));
async function gcEventsDuring(f: () => void): Promise<number> {
  let events = 0;
  const obs = new PerformanceObserver((list) => { events += list.getEntries().length; });
  await settle();
  obs.observe({ entryTypes: ['gc'] });
  f();
  await settle(); // observer callbacks are delivered asynchronously
  obs.disconnect();
  return events;
}
// warm-up: every path of step() reaches the optimizing compiler, the same steps as measured
run(200_000);
run(200_000);
const passes: number[] = [];
for (let i = 0; i < 3; i++) passes.push(await gcEventsDuring(() => run(200_000)));
console.log(JSON.stringify({ passes }));

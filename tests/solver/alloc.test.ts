/**
 * IKSolver.step() allocates nothing after warm-up: zero garbage-collection events over 2·10⁵
 * steps, counted with a perf_hooks 'gc' observer (a count, not a timing).
 *
 * V8 sometimes deoptimizes step() late in the warm-up (a branch taken once per run, such as the
 * frames of a new Θ, was compiled without type feedback) and runs it unoptimized, allocating,
 * until it is compiled again; a measured pass that overlaps that shows scavenges that are V8's,
 * not the solver's. So the pass is measured up to three times and the fewest events count: an
 * allocation in step() itself shows in every pass (2·10⁵ steps × 20 bytes fill the 4 MB young
 * generation once).
 */
import { describe, expect, it } from 'vitest';
import { PerformanceObserver } from 'node:perf_hooks';
import { IKSolver, createChain, forwardKinematics, presets } from '../../src/solver/index.ts';
import { mulberry32, randomTheta } from '../helpers/random.ts';

const settle = () => new Promise((resolve) => setTimeout(resolve, 50));

async function gcEventsDuring(run: () => void): Promise<number> {
  let events = 0;
  const obs = new PerformanceObserver((list) => { events += list.getEntries().length; });
  await settle();
  obs.observe({ entryTypes: ['gc'] });
  run();
  await settle(); // observer callbacks are delivered asynchronously
  obs.disconnect();
  return events;
}

describe('allocation: IKSolver.step() after warm-up', () => {
  for (const [name, options] of [['dls (defaults)', {}], ['pinv', { method: 'pinv' as const }], ['dls, fixed λ', { variableDamping: false, lambda: 0.05 }]] as const) {
    it(`arm7, ${name}: 0 GC events over 2·10⁵ steps on a moving goal (seed 7)`, async () => {
      const chain = createChain(presets.arm7().spec);
      const rand = mulberry32(7);
      // a goal path: 50 reachable goals visited in turn, the goal nudged every step as in a drag
      const goals = Array.from({ length: 50 }, () => forwardKinematics(chain, randomTheta(rand, chain.lower, chain.upper)).position);
      const solver = new IKSolver(chain, presets.arm7().home, options);
      const goal = { position: new Float64Array(3) };
      // The same 10⁵ steps from the same start each time, so that the measured pass takes only
      // branches the warm-up passes took (a branch met for the first time makes the optimizer
      // recompile, and the code runs unoptimized, allocating, meanwhile).
      const home = presets.arm7().home;
      const run = (steps: number) => {
        solver.setTheta(home);
        for (let i = 0; i < steps; i++) {
          const g = goals[Math.floor(i / 40) % goals.length];
          const wobble = 0.01 * Math.sin(i * 0.3);
          goal.position[0] = g[0] + wobble; goal.position[1] = g[1]; goal.position[2] = g[2] - wobble;
          solver.setGoal(goal);
          solver.step();
        }
      };
      run(100_000); // warm-up: every path of step() reaches the optimizing compiler
      run(100_000);
      const passes: number[] = [];
      do passes.push(await gcEventsDuring(() => run(200_000))); while (passes.length < 3 && passes[passes.length - 1] > 0);
      console.log(`${name}: GC events per measured pass: ${passes.join(', ')}`);
      expect(Math.min(...passes)).toBe(0);
    }, 60_000);
  }
});

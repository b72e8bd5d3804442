/**
 * The tree paths allocate nothing after warm-up: computeFrames and
 * stackedJacobianFromFrames, over passes of 10⁵ evaluations (10⁴ by default) at moving poses,
 * record no byte allocated in src/solver, by the method of tests/helpers/heapProbe.ts, as
 * tests/solver/alloc.test.ts does for IKSolver.step().
 */
import { describe, expect, it } from 'vitest';
import { countLabel } from '../helpers/budget.ts';
import { moduleURL, probeCount, runProbe } from '../helpers/heapProbe.ts';

const SOLVER = moduleURL('src/solver/index.ts');
/** Evaluations a pass: 10⁵ under test:full, 10⁴ by default (heapProbe.ts). */
const STEPS_A_PASS = probeCount(100_000);

/** The probe: warm-up passes, then three measured passes; prints {"passes":[{ gc, sites }…]}. */
const PROBE = `
import { Session } from 'node:inspector/promises';
const S = await import(${JSON.stringify(SOLVER)});
const [key, rows, which] = process.argv.slice(1);
const preset = S.TREE_PRESETS[key] ? S.TREE_PRESETS[key]() : S.presetByKey(key);
const chain = S.createChain(preset.spec);
const n = chain.n;
const selection = which === 'all' ? null : S.effectorIndices(chain, [...chain.effectors.names].reverse());
const frames = new Float64Array(16 * chain.frameCount);
const J = new Float64Array(S.rowsPerEffector(rows) * chain.effectors.count * n);
const theta = Float64Array.from(preset.home);
const home = Float64Array.from(preset.home);
let sink = 0;
function run(count) {
  for (let i = 0; i < count; i++) {
    for (let j = 0; j < n; j++) theta[j] = home[j] + 0.3 * Math.sin(0.001 * i + j);
    S.computeFrames(chain, theta, frames);
    S.stackedJacobianFromFrames(chain, frames, J, rows, selection);
    sink += J[i % J.length];
  }
}
const { measurePass, probeSteps } = await import(${JSON.stringify(moduleURL('tests/helpers/heapProbe.ts'))});
const STEPS = probeSteps(100000);
const session = new Session();
session.connect();
const measure = (f) => measurePass(session, f);
for (let i = 0; i < 2; i++) run(STEPS);
const passes = [];
for (let i = 0; i < 3; i++) passes.push(await measure(() => run(STEPS)));
session.disconnect();
console.log(JSON.stringify({ passes, sink: Number.isFinite(sink) }));
`;

const MATRIX: [string, string, string][] = [
  ['ytree', 'pose', 'all'],
  ['ytree', 'position', 'reversed'],
  ['doubley', 'pose', 'reversed'],
  ['humanoid', 'position', 'all'],
  ['arm7', 'pose', 'all'],
];

describe('allocation: the tree paths after warm-up', () => {
  it.each(MATRIX)(
    `%s, %s rows, %s effectors: computeFrames and stackedJacobianFromFrames allocate no byte in src/solver over ${countLabel(STEPS_A_PASS)} evaluations`,
    (key, rows, which) => {
      const { passes, extra } = runProbe(
        `${key}, ${rows}, ${which}`,
        ['--input-type=module', '-e', PROBE, key, rows, which],
        STEPS_A_PASS,
      );
      const sink = extra.sink;
      expect(sink).toBe(true);
      expect(passes).toHaveLength(3);
      expect(passes[2].sites).toEqual({});
      expect(passes[2].gc).toBe(0);
    },
    130_000,
  );
});

/**
 * The tree paths allocate nothing after warm-up: computeFrames (computeTreeFrames) and
 * stackedJacobianFromFrames, over passes of 10⁵ evaluations at moving poses, record no byte
 * allocated in src/solver under V8's sampling heap profiler (8-byte interval, randomness
 * suppressed, --single-threaded), as tests/solver/alloc.test.ts does for IKSolver.step(). The
 * probe runs in a process of its own (node -e, with tsx), so that nothing else runs in its heap.
 */
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '../..');
const SOLVER = pathToFileURL(join(ROOT, 'src/solver/index.ts')).href;

/** The probe: warm-up passes, then three measured passes; prints {"passes":[{ gc, sites }…]}. */
const PROBE = `
import { Session } from 'node:inspector/promises';
import { PerformanceObserver } from 'node:perf_hooks';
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
const settle = () => new Promise((resolve) => setTimeout(resolve, 50));
const session = new Session();
session.connect();
async function measure(f) {
  let gc = 0;
  const obs = new PerformanceObserver((list) => { gc += list.getEntries().length; });
  await settle();
  await session.post('HeapProfiler.startSampling', { samplingInterval: 8, includeObjectsCollectedByMajorGC: true, includeObjectsCollectedByMinorGC: true });
  obs.observe({ entryTypes: ['gc'] });
  f();
  obs.disconnect();
  const { profile } = await session.post('HeapProfiler.stopSampling');
  await settle();
  const sites = {};
  const walk = (node, inSolver) => {
    const here = inSolver || node.callFrame.url.includes('/src/solver/');
    if (node.selfSize > 0 && here) {
      const k = (node.callFrame.functionName || '(anonymous)') + ' ' + node.callFrame.url.replace(/^.*\\/src\\//, 'src/') + ':' + (node.callFrame.lineNumber + 1);
      sites[k] = (sites[k] ?? 0) + node.selfSize;
    }
    for (const c of node.children) walk(c, here);
  };
  walk(profile.head, false);
  return { gc, sites };
}
for (let i = 0; i < 2; i++) run(100000);
const passes = [];
for (let i = 0; i < 3; i++) passes.push(await measure(() => run(100000)));
session.disconnect();
console.log(JSON.stringify({ passes, sink: Number.isFinite(sink) }));
`;

const FLAGS = [
  '--single-threaded',
  '--sampling-heap-profiler-suppress-randomness',
  '--import',
  'tsx',
  '--input-type=module',
];
const MATRIX: [string, string, string][] = [
  ['ytree', 'pose', 'all'],
  ['ytree', 'position', 'reversed'],
  ['doubley', 'pose', 'reversed'],
  ['humanoid', 'position', 'all'],
  ['arm7', 'pose', 'all'],
];

describe('allocation: the tree paths after warm-up', () => {
  it.each(MATRIX)(
    '%s, %s rows, %s effectors: computeFrames and stackedJacobianFromFrames allocate no byte in src/solver over 10⁵ evaluations',
    (key, rows, which) => {
      const r = spawnSync(process.execPath, [...FLAGS, '-e', PROBE, key, rows, which], {
        cwd: ROOT,
        encoding: 'utf8',
        timeout: 120_000,
      });
      expect(r.status, r.stderr).toBe(0);
      const { passes, sink } = JSON.parse(r.stdout.trim().split('\n').pop()!) as {
        passes: { gc: number; sites: Record<string, number> }[];
        sink: boolean;
      };
      const bytes = passes.map((p) => Object.values(p.sites).reduce((a, b) => a + b, 0));
      console.log(
        `${key}, ${rows}, ${which}: bytes allocated in src/solver per measured pass: ${bytes.join(', ')}; GC events: ${passes.map((p) => p.gc).join(', ')}`,
      );
      expect(sink).toBe(true);
      expect(passes).toHaveLength(3);
      expect(passes[2].sites).toEqual({});
      expect(passes[2].gc).toBe(0);
    },
    130_000,
  );
});

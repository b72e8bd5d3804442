/**
 * The allocation probes' one method, shared by tests/solver/alloc.test.ts (whose driver is
 * tests/helpers/allocProbe.ts), multi-alloc, tree-alloc and ccd.test.ts.
 *
 * A probe is a Node process of its own, so that nothing but the solver and its driver runs in its
 * heap. It warms the code up, then measures passes of the same length under V8's sampling heap
 * profiler (measurePass): the profiler samples at a fixed interval of 8 bytes, at or below the
 * smallest heap object (a HeapNumber, 16 bytes), with its randomness suppressed, and counts the
 * objects either GC later collected, so every allocation is recorded with its stack; the bytes
 * recorded in frames of src/solver, or called from them, are summed per site. `--single-threaded`
 * compiles on the main thread, so when each function is optimized depends on the steps run, not
 * on the machine's load. Counted, not timed.
 *
 * The test side (runProbe) passes the pass length, ALLOC_PROBE_STEPS, from the run's budget
 * (tests/helpers/budget.ts): the full count under `npm run test:full`, a tenth of it by default
 * (probeCount; multi-alloc takes 6000 of 2·10⁴). The shorter passes revisit the same poses and
 * goals; so that the rarely taken paths still reach V8's optimizing compiler within the shorter
 * warm-up, the default run also tells V8 to tier functions up after less bytecode
 * (--interrupt-budget=2048, against its default 67584). Code optimized that early has less type
 * feedback behind it, and what is inlined or kept off the heap can differ: the default run
 * catches an allocation in the paths a drag takes every step, and the full run, at V8's own
 * tiering, is the one that speaks for the page. CI runs both (.ci/run).
 */
import { spawnSync } from 'node:child_process';
import type { Session } from 'node:inspector/promises';
import { dirname, join } from 'node:path';
import { PerformanceObserver } from 'node:perf_hooks';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { FULL, count } from './budget.ts';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '../..');

/** The file URL of a module of the repository, for a probe's `await import(…)`. */
export const moduleURL = (path: string): string => pathToFileURL(join(ROOT, path)).href;

/** One measured pass: GC events (perf_hooks) and the bytes sampled per allocating site. */
export interface Pass {
  gc: number;
  sites: Record<string, number>;
}

/** The sampling interval (bytes): every allocation of 8 bytes or more is recorded. */
const SAMPLING_INTERVAL = 8;

const settle = () => new Promise((resolve) => setTimeout(resolve, 50));

interface ProfileNode {
  callFrame: { functionName: string; url: string; lineNumber: number };
  selfSize: number;
  children: ProfileNode[];
}

/**
 * Run f under the sampling heap profiler of `session` (connected to this process) and return
 * the GC events and the bytes allocated in frames of src/solver or called from them, per site.
 */
export async function measurePass(session: Session, f: () => void): Promise<Pass> {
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
      const fn = node.callFrame.functionName || '(anonymous)';
      const at = `${node.callFrame.url.replace(/^.*\/src\//, 'src/')}:${node.callFrame.lineNumber + 1}`;
      sites[`${fn} ${at}`] = (sites[`${fn} ${at}`] ?? 0) + node.selfSize;
    }
    for (const c of node.children) walk(c, here);
  };
  walk(profile.head, false);
  return { gc, sites };
}

/** The pass length a probe reads (ALLOC_PROBE_STEPS), checked: a positive whole multiple of `unit`. */
export function probeSteps(fallback: number, unit = 1): number {
  const raw = process.env.ALLOC_PROBE_STEPS;
  const steps = raw === undefined ? fallback : Number(raw);
  if (!Number.isInteger(steps) || steps < unit || steps % unit) {
    throw new Error(`ALLOC_PROBE_STEPS: a whole number of ${unit}-step cycles, not ${raw}`);
  }
  return steps;
}

export interface ProbeRun {
  passes: Pass[];
  /** bytes recorded per measured pass */
  bytes: number[];
  /** the rest of the probe's JSON line (e.g. a finite `sink`) */
  extra: Record<string, unknown>;
}

/**
 * Run a probe with `args` after node's flags (a script, or `-e` and its text, then its argv), with
 * passes of count(fast, full) steps, and parse the JSON of its last line. Fails the test when the
 * process fails; logs the bytes and GC events of every measured pass under `label`.
 */
export function runProbe(
  label: string,
  args: string[],
  steps: number,
  timeout = 150_000,
): ProbeRun {
  const flags = [
    '--single-threaded',
    '--sampling-heap-profiler-suppress-randomness',
    ...(FULL ? [] : ['--interrupt-budget=2048']),
    '--import',
    'tsx',
  ];
  const r = spawnSync(process.execPath, [...flags, ...args], {
    cwd: ROOT,
    encoding: 'utf8',
    timeout,
    env: { ...process.env, ALLOC_PROBE_STEPS: String(steps) },
  });
  if (r.status !== 0) throw new Error(`${label}: the probe failed (${r.status}):\n${r.stderr}`);
  const { passes, ...extra } = JSON.parse(r.stdout.trim().split('\n').pop()!) as {
    passes: Pass[];
  };
  const bytes = passes.map((p) => Object.values(p.sites).reduce((a, b) => a + b, 0));
  console.log(
    `${label}: bytes allocated in src/solver per measured pass (${steps} steps): ${bytes.join(', ')}; ` +
      `GC events: ${passes.map((p) => p.gc).join(', ')}`,
  );
  return { passes, bytes, extra };
}

/** A probe's pass length in this run: the full count under test:full, a tenth by default. */
export const probeCount = (full: number): number => count(full / 10, full);

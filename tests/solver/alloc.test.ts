/**
 * IKSolver.step() allocates nothing after warm-up: zero garbage-collection events over 2·10⁵
 * steps of arm7 on a moving goal, counted with a perf_hooks 'gc' observer (a count, not a timing).
 *
 * Each configuration runs in a process of its own (tests/helpers/allocProbe.ts), so that nothing
 * but the solver and its driver runs in the heap: a test runner's own work would fill the young
 * generation too. Three measured passes follow the warm-up; an allocation in step() shows in every
 * one of them (2·10⁵ steps × 20 bytes fill the 4 MB young generation once), and one pass with no
 * event proves there is none. The options run as a matrix: the library's robust defaults, and the
 * lecture's iteration (every safeguard off) that the pages run.
 */
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { LECTURE_ITERATION } from '../../src/solver/index.ts';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '../..');
// JSON has no Infinity: the lecture's unlimited joint step goes over as 1e300
const lecture = { ...LECTURE_ITERATION, maxJointStep: 1e300 };
const MATRIX: [string, object][] = [
  ['dls (defaults)', {}],
  ['pinv (defaults)', { method: 'pinv' }],
  ['dls, fixed λ', { variableDamping: false, lambda: 0.05 }],
  ['dls, the lecture’s iteration', lecture],
  ['pinv, the lecture’s iteration', { ...lecture, method: 'pinv' }],
];

describe('allocation: IKSolver.step() after warm-up', () => {
  it.each(MATRIX)('arm7, %s: 0 GC events over 2·10⁵ steps on a moving goal (seed 7)', (name, options) => {
    const r = spawnSync(process.execPath, ['--import', 'tsx', join(ROOT, 'tests/helpers/allocProbe.ts'), JSON.stringify(options)], { cwd: ROOT, encoding: 'utf8', timeout: 120_000 });
    expect(r.status, r.stderr).toBe(0);
    const { passes } = JSON.parse(r.stdout.trim().split('\n').pop()!) as { passes: number[] };
    console.log(`${name}: GC events per measured pass: ${passes.join(', ')}`);
    expect(passes).toHaveLength(3);
    expect(Math.min(...passes)).toBe(0);
  }, 130_000);
});

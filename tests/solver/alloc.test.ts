/**
 * IKSolver.setGoal() and step() allocate nothing after warm-up: over a pass of 2·10⁵ steps on a
 * moving goal (2·10⁴ in the default run: see STEPS), V8's sampling heap profiler records no byte
 * allocated in src/solver.
 *
 * Each configuration runs in a process of its own (tests/helpers/allocProbe.ts, by the method of
 * tests/helpers/heapProbe.ts: V8's sampling heap profiler at 8 bytes, --single-threaded, so a
 * count that does not depend on the machine's speed or load). The last of three measured passes
 * must record nothing (a rarely taken path, such as the basis completion at a singular pose, may
 * still run unoptimized, and allocate, in the first); the earlier passes are printed. (It
 * replaces a count of garbage collections, which missed allocations of under 20 bytes a step and
 * was flaky under load.) The options run as a matrix: the library's robust defaults and the
 * lecture's iteration (every safeguard off) that the pages run, on chains whose Jacobians take
 * each of the SVD's kernels, and with the null-space task and the orientation weight on.
 */
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { LECTURE_ITERATION } from '../../src/solver/index.ts';
import { countLabel } from '../helpers/budget.ts';
import { ROOT, probeCount, runProbe } from '../helpers/heapProbe.ts';

// JSON has no Infinity: the lecture's unlimited joint step goes over as 1e300
const lecture = { ...LECTURE_ITERATION, maxJointStep: 1e300 };
const MATRIX: [string, string, object][] = [
  ['arm7', 'dls (defaults)', {}],
  ['arm7', 'pinv (defaults)', { method: 'pinv' }],
  ['arm7', 'dls, fixed λ', { variableDamping: false, lambda: 0.05 }],
  ['arm7', 'dls, the lecture’s iteration', lecture],
  ['arm7', 'pinv, the lecture’s iteration', { ...lecture, method: 'pinv' }],
  // the SVD's other kernels: planar3's 2-row task Jacobian runs the reference kernel (k = 2),
  // snake-20's 3×20 the k = 3 kernel on long rows, puma6 with orientation goals (its full 6×6
  // Jacobian) the k = 6 kernel
  ['planar3', 'dls (defaults)', {}],
  ['planar3', 'pinv, the lecture’s iteration', { ...lecture, method: 'pinv' }],
  ['snake-20', 'dls (defaults)', {}],
  ['puma6 pose', 'dls (defaults)', {}],
  ['puma6 pose', 'dls, the lecture’s iteration', lecture],
  // the null-space task (dΘ = J⁺dX + (I − J⁺J) z) and the weighted angular rows
  [
    'arm7',
    'dls (defaults), nullSpace home',
    { nullSpace: 'home', nullSpaceTarget: [0, 0.6, 0, 1.2, 0, 0.8, 0] },
  ],
  [
    'arm7',
    'pinv, the lecture’s iteration, nullSpace limits',
    { ...lecture, method: 'pinv', nullSpace: 'limits' },
  ],
  [
    'arm7 pose',
    'dls (defaults), nullSpace limits, orientationWeight 0.3',
    { nullSpace: 'limits', orientationWeight: 0.3 },
  ],
  ['arm7 pose', 'dls (defaults), nullSpace manipulability', { nullSpace: 'manipulability' }],
  // cyclic coordinate descent, one sweep per step (ccd.ts)
  ['arm7', 'ccd, the lecture’s iteration', { ...lecture, method: 'ccd' }],
];
/**
 * Steps a pass: 2·10⁴ in the default run, 2·10⁵ under test:full (heapProbe.ts says how the
 * shorter run reaches the same optimized code). The last pass is clean in every configuration
 * at 2·10⁴; one (arm7, the defaults) leaves 6352 and 11264 bytes of svdInto's re-optimisation in
 * the first two measured passes, the same at 2·10⁴ and 3·10⁴ steps and with environments of 1
 * to 20,000 more bytes: the re-optimisation follows the passes, not the step count.
 */
const STEPS = probeCount(200_000);

describe('allocation: IKSolver.setGoal() and step() after warm-up', () => {
  it.each(MATRIX)(
    `%s, %s: no byte allocated in src/solver over ${countLabel(STEPS)} steps on a moving goal (seed 7)`,
    (preset, name, options) => {
      const { passes } = runProbe(
        `${preset}, ${name}`,
        [join(ROOT, 'tests/helpers/allocProbe.ts'), JSON.stringify(options), ...preset.split(' ')],
        STEPS,
      );
      expect(passes).toHaveLength(3);
      // the sites, so that a failure names the function that allocates
      expect(passes[2].sites).toEqual({});
      expect(passes[2].gc).toBe(0);
    },
    160_000,
  );
});

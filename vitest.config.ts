/**
 * The tests: `npm test` runs both projects (unit, and e2e in Chromium) side by side, `npm run test:full`
 * the same with the long statistical runs at their full counts (tests/helpers/budget.ts);
 * `vitest run --project unit` (or `vitest run tests/solver`) runs a part. The site's own
 * configuration (vite.config.ts: the plugins, the build) is the base, so tests and pages build
 * the same way.
 */
import { defineConfig, mergeConfig } from 'vitest/config';
import { BaseSequencer, type TestSpecification } from 'vitest/node';
import site from './vite.config.ts';

/** Test files run at once (both projects together): TEST_WORKERS, or 3 on this 2-core machine. */
const TEST_WORKERS = Number(process.env.TEST_WORKERS ?? 3);

/**
 * The files that take longest, longest first (seconds measured in a whole run on this machine,
 * three files at a time). Vitest would run e2e before unit and, on a fresh clone with no timings
 * cached, larger files first: the lessons' two exercise files (six lines each) then started
 * last and ran a minute after everything else. Starting the longest first lets the short ones
 * fill in around them. Files not named keep Vitest's order.
 */
const LONGEST_FIRST = [
  'tests/e2e/lessons-exercises-2.e2e.test.ts', // 127
  'tests/e2e/lessons-exercises-1.e2e.test.ts', // 112
  'tests/e2e/class-follow.e2e.test.ts', // 90 (alone)
  'tests/e2e/accessibility.e2e.test.ts', // 62
  'tests/e2e/present-projector.e2e.test.ts', // 61
  'tests/e2e/playground.e2e.test.ts', // 57
  'tests/e2e/playground-modes.e2e.test.ts', // 57
  'tests/solver/alloc.test.ts', // 54
  'tests/e2e/class-student.e2e.test.ts', // 50 (measured beside one other file)
  'tests/e2e/class-teacher.e2e.test.ts', // 44 (alone)
  'tests/e2e/lessons.e2e.test.ts', // 42
  'tests/solver/multi-alloc.test.ts', // 37
  'tests/e2e/links.e2e.test.ts', // 36
  'tests/e2e/image-embed.e2e.test.ts', // 36
  'tests/e2e/playground-truth.e2e.test.ts', // 33
];

class LongestFirst extends BaseSequencer {
  override async sort(files: TestSpecification[]): Promise<TestSpecification[]> {
    const rank = (f: TestSpecification) => {
      const i = LONGEST_FIRST.findIndex((name) => f.moduleId.endsWith(name));
      return i < 0 ? LONGEST_FIRST.length : i;
    };
    // a stable sort: the files not named stay in the order Vitest gives them
    return (await super.sort(files)).sort((a, b) => rank(a) - rank(b));
  }
}

export default mergeConfig(
  site,
  defineConfig({
    test: {
      // The two projects run side by side in one pool of TEST_WORKERS workers (Vitest runs
      // projects with the same maxWorkers together): the numerics keep the cores busy while a
      // page in the browser waits for its frames, and an e2e file waits mostly on its page.
      maxWorkers: TEST_WORKERS,
      sequence: { sequencer: LongestFirst },
      projects: [
        {
          extends: true,
          test: {
            name: 'unit',
            include: ['tests/**/*.test.ts'],
            exclude: ['tests/e2e/**', 'node_modules/**'],
            // a time-out is for a hang, not for speed: on a 2-core machine shared with other
            // runs, whole-site builds and sweeps took over 5 s (Vitest's default) in one run
            testTimeout: 60_000,
          },
        },
        {
          extends: true,
          test: {
            name: 'e2e',
            include: ['tests/e2e/**/*.e2e.test.ts'],
            // builds the site once and serves it; only runs when e2e files are selected
            globalSetup: ['tests/e2e/global-setup.ts'],
            // one browser per file, closed after it (tests/e2e/setup.ts)
            setupFiles: ['tests/e2e/setup.ts'],
            // WebGL in software (SwiftShader) is slow: time-outs for a hang, not for speed
            testTimeout: 60_000,
            hookTimeout: 120_000,
          },
        },
      ],
    },
  }),
);

import { defineConfig } from 'vitest/config';
import { lessonsPlugin } from './build/lessons/plugin.ts';
import { bundleReport } from './build/bundleReport.ts';
import { serviceWorker } from './build/serviceWorker.ts';
import { fileProtocolNotice } from './build/fileProtocol.ts';

// Relative base: the built site works from any static host, any sub-path, or a file share.
export default defineConfig({
  base: './',
  // a multi-page site: an unknown address is a 404, not the playground
  appType: 'mpa',
  // lessons/*.md → lessons/<name>.html, and the lesson index (see lessons/README.md)
  plugins: [lessonsPlugin(), bundleReport(), serviceWorker(), fileProtocolNotice()],
  build: {
    target: 'es2022',
    sourcemap: false,
    rolldownOptions: {
      output: {
        // three.js in two chunks of its own, by its own files: the math and scene graph
        // (three.core.js) and the WebGL renderer (three.module.js). With our scene code they were
        // one 583 kB chunk; apart, each is under the 500 kB Vite warns about, and our code can
        // change without invalidating the browser's copy of three. (The add-ons stay with the
        // code that imports them: the gizmo is still loaded only when first needed.)
        codeSplitting: {
          groups: [
            { name: 'three-core', test: /node_modules[\\/]three[\\/]build[\\/]three\.core/ },
            { name: 'three-webgl', test: /node_modules[\\/]three[\\/]build[\\/]three\.module/ },
          ],
        },
      },
    },
  },
  test: {
    // `npm test` runs both projects; `vitest run --project unit` (or `tests/solver`) runs one.
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts'],
          exclude: ['tests/e2e/**', 'node_modules/**'],
          // Numerics tests are CPU-bound; two workers match this 2-core machine.
          maxWorkers: 2,
        },
      },
      {
        extends: true,
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.e2e.test.ts'],
          // Builds the site once and serves it; only runs when e2e files are selected.
          globalSetup: ['tests/e2e/global-setup.ts'],
          // one browser per file, closed after it (tests/e2e/setup.ts)
          setupFiles: ['tests/e2e/setup.ts'],
          // WebGL in software (SwiftShader) is slow; one browser at a time.
          testTimeout: 60_000,
          hookTimeout: 120_000,
          fileParallelism: false,
        },
      },
    ],
  },
});

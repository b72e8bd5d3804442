import { defineConfig } from 'vite';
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
    // every browser the site runs in (es2022, WebGL 2) has <link rel=modulepreload>: the
    // polyfill only cost each page's first load
    modulePreload: { polyfill: false },
    rolldownOptions: {
      // The closed forms (the two-link arm's, the Puma's) have no side effects: a page that uses
      // neither does not load them, although the solver's entry re-exports the first. The Puma's is
      // used only by a lesson's solutions table, loaded on demand (build/bundleReport.ts
      // ON_DEMAND: solutionsTable); without this, sharing twoLinkIK with that table put both into
      // the solver's chunk of every page (+0.4 KB gzipped on the playground).
      treeshake: {
        moduleSideEffects: (id: string) =>
          !/src[\\/]solver[\\/](analytic|wristPartitioned)\.ts$/.test(id),
      },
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
            // the solver and eight small modules every page loads, in one chunk: chunks of 0.1 to
            // 1 KB each carry their own wrapper and gzip stream (lessons 250.3 → 249.0 KB at first
            // load before lesson 10.5, with the polyfill off). The filter-factor plot too: the
            // playground and the character page import it, a lesson loads it with its plots
            // (src/plots/index.ts); in a chunk of its own it cost the playground 0.3 KB. A group
            // takes in its members' dependencies, the solver's index among them, and with it every
            // module the index re-exports: so the index does not re-export the Puma's closed form
            // (wristPartitioned.ts), which only a lesson's solutions table loads (ON_DEMAND:
            // solutionsTable); re-exported, it was 2.2 KB of every page's first load
            {
              name: 'core',
              test: /(preload-helper|src[\\/](solver[\\/](?!analytic\.ts|wristPartitioned\.ts|index\.ts)|scene[\\/]webgl\.ts|pages[\\/](serviceWorker|classroom)\.ts|widgets[\\/]storage\.ts|model[\\/]format\.ts|theme[\\/]palette\.ts|widgets[\\/](statusLive|dom)\.ts|model[\\/]animation[\\/]interpolations\.ts|plots[\\/]filterFactor\.ts))/,
            },
          ],
        },
      },
    },
  },
});

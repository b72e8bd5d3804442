/**
 * After `vite build`: each page's JavaScript at first load, gzipped, against the budget, and what
 * it loads later; a page over the budget fails the build (and so `npm test`, whose e2e setup
 * builds, and CI).
 *
 * First load is the page's entry script, everything it imports statically, and every dynamic
 * import the page makes by itself as it opens (the playground's app, once WebGL is found; a
 * lesson's scene and plots), with what those import in turn. Later is what a page loads only on
 * a user's action or for one element, named in ON_DEMAND with the reason; each of them is
 * checked to exist, and tests/e2e/bundle-budget.e2e.test.ts checks in the browser that a page
 * opening requests none of them and no more JavaScript than the budget. A lesson's plots are
 * counted by page: a lesson loads the code of the plot kinds it has (its HTML's data-plot), not
 * every kind, so each lesson is measured with its own; a lesson with a `robot=` figure counts the
 * reader of its robots' chains (ROBOT_FIGURES_CHUNK) in its first load too.
 */
import { gzipSync } from 'node:zlib';
import { relative } from 'node:path';
import type { Plugin } from 'vite';
import { PLOT_KINDS } from '../src/model/lesson/schema.ts';

type Chunk = {
  type: 'chunk';
  fileName: string;
  code: string;
  isEntry: boolean;
  imports: string[];
  dynamicImports: string[];
  facadeModuleId: string | null;
};

/**
 * The largest chunk a build may have, minified (Vite's own warning threshold, 500 kB): a larger
 * one fails the build. A projector's laptop parses every byte before the scene shows; split a
 * chunk that grows past it (vite.config.ts).
 */
export const MAX_CHUNK_BYTES = 500_000;

/** A page's JavaScript at first load, gzipped (gzip -9), at most: KB of 1024 bytes. */
export const PAGE_BUDGET_KB = 250;

/**
 * The dynamic imports loaded later, not at first load: the chunk's name (its file name without
 * the hash) and why it is later.
 */
export const ON_DEMAND: readonly { chunk: string; why: string }[] = [
  {
    chunk: 'TransformControls',
    why: 'the goal gizmo, when a spatial chain is shown (the playground opens on planar3)',
  },
  { chunk: 'imageExport', why: 'Save image (and ik.exportPNG()): the image painter' },
  { chunk: 'saveImage', why: 'Save image on the playground: its layout of the scene and panels' },
  {
    chunk: 'challenges',
    why: "the playground's challenges, when the panel's Challenges is opened",
  },
  {
    chunk: 'treeParts',
    why: 'a tree in the playground (it opens on planar3): its drawing and its goals (the character page loads them at once)',
  },
  { chunk: 'exportGLB', why: 'Export .glb on the character page' },
  { chunk: 'GLTFExporter', why: 'Export .glb on the character page' },
  {
    chunk: 'inbetweens',
    why: "a lesson figure's key in-betweens (and the animation model), when it first plays its keys",
  },
  {
    chunk: 'matrix',
    why: "ml-matrix, the textbook SVD, for lesson 5's svd-accuracy table when it is reached",
  },
  {
    chunk: 'forceEllipse',
    why: "a lesson figure's force ellipse (overlays=force), when that figure's scene starts",
  },
  {
    chunk: 'sleeves',
    why: 'the sleeves of sliding joints, when a chain with one is drawn (no page opens on one)',
  },
  {
    chunk: 'solutionsTable',
    why: "the Puma's closed-form solutions (a solutions table in a lesson), when the table is reached",
  },
  {
    chunk: 'realRobot',
    why: 'a real robot from URDF in the playground (?urdf=, or its Real robot box opened): the URDF reader',
  },
  {
    chunk: 'urdfBox',
    why: "a real robot from URDF on the character page (?urdf=, or its Real robot box opened): the URDF reader and the robot's tips",
  },
  {
    chunk: 'urdfFetch',
    why: "the URDF reader (src/robots) and the fetch of a file of this site, the code the playground's realRobot and the character page's urdfBox share (the bundler names it after urdfFetch.ts)",
  },
  {
    chunk: 'joinClass',
    why: 'the live class client (src/class/classClient.ts), when a page is opened with ?class=',
  },
  {
    chunk: 'lead',
    why: "Follow me: the teacher's own page opened from the class dashboard with ?class=…&lead",
  },
  {
    chunk: 'present',
    why: 'present mode (the playground’s lecture console, the character page’s readouts), when its button is pressed or the page opens with ?present (the playground embedded too)',
  },
  {
    chunk: 'updateNotice',
    why: '"Reload for the new version", when a new deployment\'s service worker waits',
  },
];

/**
 * The chunk of a plot kind's code: src/plots/<kind in camelCase>.ts, loaded by a lesson page
 * that has a plot of that kind (src/plots/index.ts; tests/build/plotModules.test.ts checks it).
 */
export const plotChunk = (kind: string): string =>
  kind.replace(/-([a-z])/g, (_m, c: string) => c.toUpperCase());

/**
 * The chunk a lesson loads as it opens when it has a `robot=` figure (src/pages/lesson/
 * robotFigures.ts: the bundled robots' chains read from the JSON the build wrote into the page).
 */
export const ROBOT_FIGURES_CHUNK = 'robotFigures';

/** The chunks a page loads as it opens only when its content asks: the plot kinds' code, the robots' reader. */
const BY_PAGE: ReadonlySet<string> = new Set([...PLOT_KINDS.map(plotChunk), ROBOT_FIGURES_CHUNK]);

/** The plot kinds' chunks a built page loads as it opens: one per data-plot kind in its HTML. */
export const plotChunksOf = (html: string): string[] => [
  ...new Set([...html.matchAll(/\bdata-plot="([a-z-]+)"/g)].map((m) => plotChunk(m[1]!))),
];

/** Every chunk a built page's content makes it load as it opens: its plot kinds', and the robots' reader with a robot= figure. */
export const contentChunksOf = (html: string): string[] => [
  ...plotChunksOf(html),
  ...(/\bdata-opt-robot="/.test(html) ? [ROBOT_FIGURES_CHUNK] : []),
];

/** A chunk's name: its file name without the folder, the hash and the extension. */
export const chunkName = (fileName: string): string =>
  fileName.replace(/^.*\//, '').replace(/-[\w-]{8}\.js$/, '');

export interface PageLoad {
  /** the pages (HTML files) that load the same scripts */
  pages: string[];
  /** KB at first load, gzipped */
  first: number;
  /** the chunks loaded later, with their KB (what each adds) */
  later: { name: string; kb: number }[];
}

/** Each entry's first load and later chunks, pages that load the same scripts together. */
export function pageLoads(
  chunks: ReadonlyMap<string, Chunk>,
  root: string,
  gzipKB: (file: string) => number,
  pageChunks: (page: string) => string[] = () => [],
): PageLoad[] {
  const onDemand = (f: string) => ON_DEMAND.some((d) => d.chunk === chunkName(f));
  const byPage = (f: string) => BY_PAGE.has(chunkName(f));
  const fileOf = new Map([...chunks.keys()].map((f) => [chunkName(f), f]));
  const closure = (roots: string[], seen: Set<string>, follow: (c: Chunk) => string[]) => {
    const stack = [...roots],
      added: string[] = [];
    while (stack.length) {
      const f = stack.pop()!;
      if (seen.has(f) || !chunks.has(f)) continue;
      seen.add(f);
      added.push(f);
      stack.push(...follow(chunks.get(f)!));
    }
    return added;
  };
  const kb = (files: Iterable<string>) => [...files].reduce((t, f) => t + gzipKB(f), 0);
  const byLine = new Map<string, PageLoad>();
  for (const c of chunks.values()) {
    if (!c.isEntry || !c.facadeModuleId) continue;
    const page = relative(root, c.facadeModuleId);
    // first load: the static imports, the dynamic ones made as every such page opens, and
    // those this page's content asks for (its plot kinds, its robots' reader)
    const seen = new Set<string>();
    const follow = (x: Chunk) => [
      ...x.imports,
      ...x.dynamicImports.filter((d) => !onDemand(d) && !byPage(d)),
    ];
    const first = closure([c.fileName], seen, follow);
    const own = pageChunks(page).map((n) => fileOf.get(n) ?? n);
    first.push(...closure(own, seen, follow));
    const later: { name: string; kb: number }[] = [];
    for (const f of first)
      for (const d of chunks.get(f)!.dynamicImports) {
        // another page's plot kinds are not this page's later
        if (seen.has(d) || byPage(d)) continue;
        const added = closure([d], seen, (x) => [...x.imports, ...x.dynamicImports]);
        later.push({ name: chunkName(d), kb: kb(added) });
      }
    const load = { pages: [page], first: kb(first), later };
    const key = `${load.first.toFixed(1)}|${later.map((l) => `${l.name}:${l.kb}`).join(',')}`;
    const same = byLine.get(key);
    if (same) same.pages.push(...load.pages);
    else byLine.set(key, load);
  }
  return [...byLine.values()];
}

export function bundleReport(): Plugin {
  let root = process.cwd();
  const pageHtml = new Map<string, string>();
  /** The bundle's chunks as generateBundle saw them: the same objects, whose code Vite finishes later. */
  let chunks = new Map<string, Chunk>();
  return {
    name: 'ik-bundle-report',
    apply: 'build',
    configResolved(config) {
      root = config.root;
    },
    // each page's HTML source, to see which plot kinds it has (Vite drops a lesson's own entry
    // chunk, and writes its HTML only after this plugin's generateBundle)
    transform: {
      order: 'pre',
      handler(code, id) {
        if (id.endsWith('.html')) pageHtml.set(relative(root, id), code);
      },
    },
    generateBundle(_options, bundle) {
      chunks = new Map<string, Chunk>();
      for (const [name, c] of Object.entries(bundle))
        if (c.type === 'chunk') chunks.set(name, c as unknown as Chunk);
      const big = [...chunks.values()].filter((c) => c.code.length > MAX_CHUNK_BYTES);
      if (big.length) {
        this.error(
          `chunks over ${MAX_CHUNK_BYTES / 1000} kB minified: ${big.map((c) => `${c.fileName} (${(c.code.length / 1000).toFixed(1)} kB)`).join(', ')}; ` +
            'split them with build.rolldownOptions.output.codeSplitting in vite.config.ts',
        );
      }
      const names = new Set([...chunks.keys()].map(chunkName));
      const stale = ON_DEMAND.filter((d) => !names.has(d.chunk));
      if (stale.length)
        this.error(
          `build/bundleReport.ts ON_DEMAND names chunks the build does not have: ${stale.map((d) => d.chunk).join(', ')}`,
        );
    },
    // The sizes once the files are written: Vite writes each chunk's preload lists into its code
    // after this plugin's generateBundle (+0.3 KB on the playground, which the browser counted
    // and the report did not). A chunk Vite dropped since (a lesson's empty entry) counts 0.
    writeBundle(_options, bundle) {
      const gz = new Map<string, number>();
      const gzipKB = (f: string) => {
        const c = bundle[f];
        if (!gz.has(f))
          gz.set(f, c?.type === 'chunk' ? gzipSync(c.code, { level: 9 }).length / 1024 : 0);
        return gz.get(f)!;
      };
      const loads = pageLoads(chunks, root, gzipKB, (page) => {
        const html = pageHtml.get(page);
        if (html === undefined) this.error(`bundleReport: no HTML seen for the page ${page}`);
        return contentChunksOf(html);
      });
      const label = (p: string[]) =>
        (p.length > 1 ? `${p.sort()[0]} and ${p.length - 1} more` : p[0]).padEnd(38);
      const lines = loads.map(
        (l) =>
          `  ${label(l.pages)} first load ${l.first.toFixed(1).padStart(5)} KB` +
          (l.later.length
            ? `   later: ${l.later.map((x) => `${x.name} ${x.kb.toFixed(1)} KB`).join(', ')}`
            : ''),
      );
      console.log(
        `\nJavaScript per page, gzipped (gzip -9), against the budget of ${PAGE_BUDGET_KB} KB at first load:\n${lines.sort().join('\n')}\n`,
      );
      const over = loads.filter((l) => l.first > PAGE_BUDGET_KB);
      if (over.length)
        this.error(
          `over the budget of ${PAGE_BUDGET_KB} KB of JavaScript at first load (gzipped): ` +
            over.map((l) => `${l.pages.sort()[0]} ${l.first.toFixed(1)} KB`).join(', ') +
            '. Make it smaller, or load what the page needs only later with import() and name it in ON_DEMAND (build/bundleReport.ts) with the reason.',
        );
    },
  };
}

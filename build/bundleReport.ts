/**
 * After `vite build`, print what each page's first view costs: the gzipped size of its entry
 * script and everything that script imports statically (what the browser must load before the
 * page runs), and apart from it what is loaded later (dynamic imports: three.js on lesson pages,
 * uPlot and the gizmo on the playground).
 */
import { gzipSync } from 'node:zlib';
import { relative } from 'node:path';
import type { Plugin } from 'vite';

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
 * one fails the build, and so `npm test` (whose e2e setup builds). A projector's laptop parses
 * every byte before the scene shows; split a chunk that grows past it (vite.config.ts).
 */
export const MAX_CHUNK_BYTES = 500_000;

export function bundleReport(): Plugin {
  let root = process.cwd();
  return {
    name: 'ik-bundle-report',
    apply: 'build',
    configResolved(config) {
      root = config.root;
    },
    generateBundle(_options, bundle) {
      const chunks = new Map<string, Chunk>();
      for (const [name, c] of Object.entries(bundle))
        if (c.type === 'chunk') chunks.set(name, c as unknown as Chunk);
      const big = [...chunks.values()].filter((c) => c.code.length > MAX_CHUNK_BYTES);
      if (big.length) {
        this.error(
          `chunks over ${MAX_CHUNK_BYTES / 1000} kB minified: ${big.map((c) => `${c.fileName} (${(c.code.length / 1000).toFixed(1)} kB)`).join(', ')}; ` +
            'split them with build.rolldownOptions.output.codeSplitting in vite.config.ts',
        );
      }
      const gz = new Map<string, number>();
      const size = (f: string) => {
        if (!gz.has(f)) gz.set(f, gzipSync(chunks.get(f)!.code, { level: 9 }).length);
        return gz.get(f)!;
      };
      const closure = (roots: string[], follow: (c: Chunk) => string[]) => {
        const seen = new Set<string>(),
          stack = [...roots];
        while (stack.length) {
          const f = stack.pop()!;
          if (seen.has(f) || !chunks.has(f)) continue;
          seen.add(f);
          stack.push(...follow(chunks.get(f)!));
        }
        return seen;
      };
      // for each page: the static closure of its entry, then each dynamic import with what it
      // adds (for the playground the app itself is a dynamic import, made at start once WebGL is
      // found; for a lesson, three.js comes with the first figure in view); lesson pages share
      // their scripts and are reported once
      const kb = (files: Iterable<string>) =>
        ([...files].reduce((t, f) => t + size(f), 0) / 1024).toFixed(1);
      const groups = new Map<string, string[]>();
      for (const c of chunks.values()) {
        if (!c.isEntry || !c.facadeModuleId) continue;
        const first = closure([c.fileName], (x) => x.imports);
        const parts = [`entry ${kb(first)} KB`];
        const seen = new Set(first);
        const dyn = [...new Set([...first].flatMap((f) => chunks.get(f)!.dynamicImports))];
        for (let i = 0; i < dyn.length; i++) {
          const d = dyn[i];
          if (seen.has(d)) continue;
          const add = [...closure([d], (x) => x.imports)].filter((f) => !seen.has(f));
          add.forEach((f) => seen.add(f));
          parts.push(`+ ${d.replace(/^assets\//, '').replace(/-[\w-]{8}\.js$/, '')} ${kb(add)} KB`);
          for (const f of add)
            for (const x of chunks.get(f)!.dynamicImports) if (!dyn.includes(x)) dyn.push(x);
        }
        const line = parts.join(', ');
        const page = relative(root, c.facadeModuleId);
        groups.set(line, [...(groups.get(line) ?? []), page]);
      }
      const lines = [...groups].map(
        ([line, pages]) =>
          `  ${(pages.length > 1 ? `${pages.sort()[0]} and ${pages.length - 1} more` : pages[0]).padEnd(34)} ${line}`,
      );
      if (lines.length)
        console.log(`\nJavaScript per page, gzipped (gzip -9):\n${lines.sort().join('\n')}\n`);
    },
  };
}

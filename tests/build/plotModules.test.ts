/**
 * A lesson loads the code of its own plot kinds only (src/plots/index.ts), and the build's report
 * counts them in that lesson's first load by name (build/bundleReport.ts plotChunk): the module of
 * kind `a-b` is src/plots/aB.ts. Both sides follow the rule, or a lesson's first load is
 * under-counted against the budget.
 */
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { pageLoads, plotChunk, plotChunksOf } from '../../build/bundleReport.ts';
import { PLOT_KINDS } from '../../src/model/lesson/schema.ts';

const index = readFileSync(new URL('../../src/plots/index.ts', import.meta.url), 'utf8');

describe('the plot kinds’ modules', () => {
  it.each(PLOT_KINDS.map((k) => [k]))('%s is loaded from src/plots/<its camelCase>.ts', (kind) => {
    const file = `${plotChunk(kind)}.ts`;
    expect(existsSync(new URL(`../../src/plots/${file}`, import.meta.url)), file).toBe(true);
    const key = /^[a-z]+$/.test(kind) ? kind : `'${kind}'`;
    const line = index.split('\n').find((l) => l.trimStart().startsWith(`${key}:`));
    expect(line, `src/plots/index.ts has a loader for ${kind}`).toBeDefined();
    expect(line).toContain(`import('./${file}')`);
  });

  it('a page’s plot chunks are read from its HTML, once each', () => {
    const html =
      '<figure class="ik-plot" data-plot="filter-factor"></figure>' +
      '<figure class="ik-plot" data-plot="atlas"></figure><figure data-plot="filter-factor">';
    expect(plotChunksOf(html)).toEqual(['filterFactor', 'atlas']);
    expect(plotChunksOf('<p>no plots</p>')).toEqual([]);
  });
});

describe('pageLoads counts a plot kind only on the pages that have it', () => {
  // two pages share one entry script, which imports the plots' index, which imports two kinds
  type C = Parameters<typeof pageLoads>[0] extends ReadonlyMap<string, infer X> ? X : never;
  const chunk = (fileName: string, o: Partial<C> = {}): [string, C] => [
    fileName,
    {
      type: 'chunk',
      fileName,
      code: '',
      isEntry: false,
      imports: [],
      dynamicImports: [],
      facadeModuleId: null,
      ...o,
    },
  ];
  const chunks = new Map([
    chunk('assets/a-AAAAAAAA.js', {
      isEntry: true,
      facadeModuleId: '/r/lessons/a.html',
      imports: ['assets/main-MMMMMMMM.js'],
    }),
    chunk('assets/b-BBBBBBBB.js', {
      isEntry: true,
      facadeModuleId: '/r/lessons/b.html',
      imports: ['assets/main-MMMMMMMM.js'],
    }),
    chunk('assets/main-MMMMMMMM.js', { dynamicImports: ['assets/index-IIIIIIII.js'] }),
    chunk('assets/index-IIIIIIII.js', {
      dynamicImports: ['assets/atlas-TTTTTTTT.js', 'assets/sweeps-SSSSSSSS.js'],
    }),
    chunk('assets/atlas-TTTTTTTT.js'),
    chunk('assets/sweeps-SSSSSSSS.js', { imports: ['assets/scales-CCCCCCCC.js'] }),
    chunk('assets/scales-CCCCCCCC.js'),
  ]);
  // sizes in KB by chunk name, so each sum says which chunks it counted
  const size: Record<string, number> = { a: 1, b: 1, main: 10, index: 2, atlas: 100, sweeps: 1000 };
  size.scales = 10_000;
  const kb = (f: string) => size[f.replace(/^assets\/|-\w{8}\.js$/g, '')]!;
  const own: Record<string, string[]> = {
    'lessons/a.html': ['atlas'],
    'lessons/b.html': ['sweeps'],
  };

  it('each page counts its own kind, and not the other page’s', () => {
    const loads = pageLoads(chunks, '/r', kb, (p) => own[p]!);
    const first = Object.fromEntries(loads.flatMap((l) => l.pages.map((p) => [p, l.first])));
    expect(first).toEqual({
      'lessons/a.html': 1 + 10 + 2 + 100,
      'lessons/b.html': 1 + 10 + 2 + 11_000,
    });
    for (const l of loads) expect(l.later).toEqual([]);
  });

  it('with no plots named, a page loads none of them', () => {
    const loads = pageLoads(chunks, '/r', kb);
    expect(loads.map((l) => [l.pages.sort(), l.first])).toEqual([
      [['lessons/a.html', 'lessons/b.html'], 13],
    ]);
  });
});

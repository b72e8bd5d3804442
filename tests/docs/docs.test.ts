/**
 * The README, CONTRIBUTING.md and docs/ against what they describe: the two commands on the
 * README's first screen, every relative link to a file that exists, every `npm run` script named
 * in package.json, and the facts they quote from the code (the safeguards, the presets, the
 * layers, the budget, the Prettier width) equal to the code's own.
 */
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  PRESET_NAMES,
  SAFEGUARDS,
  SAFEGUARD_INFO,
  TREE_PRESET_NAMES,
} from '../../src/solver/index.ts';
import { LAYERS } from '../../build/lint/layers.js';
import { PAGE_BUDGET_KB } from '../../build/bundleReport.ts';

const ROOT = join(import.meta.dirname, '../..');
const read = (f: string) => readFileSync(join(ROOT, f), 'utf8');
const DOCS = [
  'README.md',
  'CONTRIBUTING.md',
  ...readdirSync(join(ROOT, 'docs'))
    .filter((f) => f.endsWith('.md'))
    .map((f) => `docs/${f}`),
];

describe('the docs', () => {
  it("the README's two commands are on its first screen (its first 25 lines)", () => {
    const first = read('README.md').split('\n').slice(0, 25).join('\n');
    expect(first).toMatch(/^npm install && npm run dev\b/m);
    expect(first).toMatch(/^npm test\b/m);
  });

  it('the README links every guide in docs/', () => {
    const readme = read('README.md');
    for (const f of DOCS.filter((d) => d.startsWith('docs/'))) expect(readme).toContain(`](${f})`);
  });

  it.each(DOCS)('%s: every relative link is to a file that exists', (doc) => {
    const text = read(doc);
    // inline links [text](path "title"), and reference definitions [name]: path
    const links = [
      ...[...text.matchAll(/\]\(([^)\s#]+)(#[^)\s]*)?(\s+"[^"]*")?\)/g)].map((m) => m[1]),
      ...[...text.matchAll(/^\s*\[[^\]]+\]:\s*(\S+)/gm)].map((m) => m[1].replace(/#.*$/, '')),
    ];
    for (const l of links.filter((x) => !/^[a-z]+:/.test(x)))
      expect(existsSync(join(ROOT, dirname(doc), l)), `${doc} links ${l}`).toBe(true);
  });

  it.each(DOCS)('%s: every `npm run` script it names is in package.json', (doc) => {
    const scripts = Object.keys(
      (JSON.parse(read('package.json')) as { scripts: Record<string, string> }).scripts,
    );
    for (const m of read(doc).matchAll(/npm run ([\w:-]+)/g))
      expect(scripts, `${doc}: npm run ${m[1]}`).toContain(m[1]);
  });

  it("the teacher's guide names each safeguard by the label the pages show, and the presets", () => {
    const guide = read('docs/teaching.md');
    const table = [...guide.matchAll(/^\| ([a-z-][a-z -]+?) \|/gm)]
      .map((m) => m[1])
      .filter((x) => x !== 'safeguard');
    expect(table).toEqual(SAFEGUARDS.map((s) => SAFEGUARD_INFO[s].label));
    const presets = /Presets are\s+([^.]*)\./.exec(guide.replace(/\n\s*/g, ' '))![1];
    expect([...presets.matchAll(/`([a-z0-9]+)(?:-N)?`/g)].map((m) => m[1])).toEqual(PRESET_NAMES);
  });

  it('the chain format names the tree presets', () => {
    const doc = read('docs/chain-format.md');
    for (const p of TREE_PRESET_NAMES) expect(doc).toContain(`\`${p}\``);
  });

  it('the layers, the budget and the line width are the code’s', () => {
    const order = LAYERS.join(' < ');
    for (const f of ['CONTRIBUTING.md', 'docs/layout.md'])
      expect(read(f).replace(/\n\s*/g, ' '), f).toContain(order);
    const budget = `${PAGE_BUDGET_KB} KB`;
    for (const f of ['CONTRIBUTING.md', 'docs/bench.md']) expect(read(f), f).toContain(budget);
    const width = (JSON.parse(read('.prettierrc.json')) as { printWidth: number }).printWidth;
    expect(read('CONTRIBUTING.md')).toContain(`Prettier at width ${width}`);
  });
});

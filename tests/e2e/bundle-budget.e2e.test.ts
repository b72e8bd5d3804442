/**
 * The JavaScript budget in the browser: the build (build/bundleReport.ts) counts each page's first
 * load and fails past PAGE_BUDGET_KB; here each page opens in Chromium and the scripts it requests
 * are summed, gzipped as the build counts them, from the built files: at most the budget, and none
 * of the chunks the build says load later (ON_DEMAND). Then each of those is made to load, by
 * what its reason says loads it, so that the list stays true.
 */
import { gzipSync } from 'node:zlib';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import {
  ON_DEMAND,
  PAGE_BUDGET_KB,
  chunkName,
  plotChunk,
  plotChunksOf,
} from '../../build/bundleReport.ts';
import { PLOT_KINDS } from '../../src/model/lesson/schema.ts';
import { nextFrames, withPage } from './harness.ts';
import { waitForIk } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');
const distDir = inject('e2eDistDir');

/** Record the scripts the page requests from now on: their chunk names and gzipped KB. */
function scriptsOf(page: Page): { name: string; kb: number }[] {
  const seen: { name: string; kb: number }[] = [],
    paths = new Set<string>();
  page.on('request', (r) => {
    if (r.resourceType() !== 'script') return;
    const path = new URL(r.url()).pathname.replace(/^.*?\/assets\//, 'assets/');
    // by path: two chunks may share a name (two modules called main.ts)
    if (!path.startsWith('assets/') || paths.has(path)) return;
    paths.add(path);
    const kb = gzipSync(readFileSync(join(distDir, path)), { level: 9 }).length / 1024;
    seen.push({ name: chunkName(path), kb });
  });
  return seen;
}

const total = (s: { kb: number }[]) => s.reduce((t, x) => t + x.kb, 0);
const later = new Set(ON_DEMAND.map((d) => d.chunk));
const plotChunks = new Set(PLOT_KINDS.map(plotChunk));

/** Open `path` in a page that records its scripts from the first request, wait for `ready`. */
async function openRecorded(
  path: string,
  ready: (page: Page) => Promise<void>,
  then: (page: Page, scripts: { name: string; kb: number }[]) => Promise<void>,
): Promise<void> {
  await withPage('about:blank', async ({ page }) => {
    const scripts = scriptsOf(page);
    await page.goto(`${baseURL}${path}`, { waitUntil: 'load' });
    await ready(page);
    await nextFrames(page, 10);
    const first = total(scripts);
    console.log(
      `[e2e] ${path}: ${first.toFixed(1)} KB of JavaScript at first load, gzipped: ${scripts.map((s) => `${s.name} ${s.kb.toFixed(1)}`).join(', ')}`,
    );
    expect(first, `${path}: JavaScript at first load`).toBeLessThanOrEqual(PAGE_BUDGET_KB);
    expect(
      scripts.filter((s) => later.has(s.name)).map((s) => s.name),
      `${path}: chunks the build counts as later`,
    ).toEqual([]);
    // the plot kinds' code: this page's kinds, as the build counted them, and no other's
    const html = readFileSync(join(distDir, path), 'utf8');
    expect(
      scripts
        .filter((s) => plotChunks.has(s.name))
        .map((s) => s.name)
        .sort(),
      `${path}: the plot kinds' chunks`,
    ).toEqual(plotChunksOf(html).sort());
    await then(page, scripts);
  });
}

const loaded = (scripts: { name: string }[], name: string) =>
  expect.poll(() => scripts.some((s) => s.name === name), { timeout: 20_000 }).toBe(true);

describe.skipIf(!baseURL || !distDir)('the JavaScript budget, in the browser', () => {
  it('the playground opens within the budget; the gizmo loads with a spatial chain, the tree parts with a tree, the challenges and the Real robot box when opened', async () => {
    await openRecorded('index.html', waitForIk, async (page, scripts) => {
      type P = { ik: { setPreset(k: string): void } };
      await page.evaluate(() => (window as unknown as P).ik.setPreset('arm7'));
      await loaded(scripts, 'TransformControls');
      expect(scripts.map((s) => s.name)).not.toContain('treeParts');
      await page.evaluate(() => (window as unknown as P).ik.setPreset('humanoid'));
      await loaded(scripts, 'treeParts');
      expect(scripts.map((s) => s.name)).not.toContain('challenges');
      await page.locator('#challenges > summary').click();
      await loaded(scripts, 'challenges');
      expect(scripts.map((s) => s.name)).not.toContain('realRobot');
      await page.locator('#urdf-box > summary').click();
      await loaded(scripts, 'realRobot');
    });
  });

  it('the character page opens within the budget; Export .glb loads the exporter', async () => {
    await openRecorded(
      'character.html',
      async (page) => {
        await page.waitForFunction(
          () => 'ik' in window && document.querySelector('#scene canvas') !== null,
        );
      },
      async (page, scripts) => {
        // a key to export (the .glb holds the keyed animation)
        await page.evaluate(() => {
          const k = (
            window as unknown as {
              ik: { addKey(t?: number): void; exportGLTF(): Promise<unknown> };
            }
          ).ik;
          k.addKey(0);
          return k.exportGLTF();
        });
        await loaded(scripts, 'exportGLB');
        await loaded(scripts, 'GLTFExporter');
      },
    );
  });

  it('lesson 1 opens within the budget; a figure playing its keys loads the in-betweens', async () => {
    type L = {
      lesson: {
        ready: Promise<unknown>;
        figures: Record<string, { framesDrawn(): number; run(a: string): Promise<void> }>;
      };
    };
    await openRecorded(
      'lessons/01-keyframes.html',
      async (page) => {
        await page.waitForFunction(() => 'lesson' in window);
        await page.evaluate(() => (window as unknown as L).lesson.ready);
      },
      async (page, scripts) => {
        await page.locator('#figure-lerp').scrollIntoViewIfNeeded();
        await page.waitForFunction(
          () => (window as unknown as L).lesson.figures.lerp.framesDrawn() > 0,
          undefined,
          { timeout: 30_000 },
        );
        expect(scripts.map((s) => s.name)).not.toContain('inbetweens');
        // a figure without the force ellipse does not load its code
        expect(scripts.map((s) => s.name)).not.toContain('forceEllipse');
        await page.evaluate(() => (window as unknown as L).lesson.figures.lerp.run('play'));
        await loaded(scripts, 'inbetweens');
      },
    );
  });

  it('lesson 5 opens within the budget, its first figure drawn; its svd-accuracy table, reached, loads ml-matrix', async () => {
    await openRecorded(
      'lessons/05-inverting.html',
      async (page) => {
        type L = {
          lesson: { ready: Promise<unknown>; figures: Record<string, { framesDrawn(): number }> };
        };
        await page.waitForFunction(() => 'lesson' in window);
        await page.evaluate(() => (window as unknown as L).lesson.ready);
        // the first figure in view: three.js and the scene load with it
        const first = page.locator('[id^="figure-"]').first();
        const id = (await first.getAttribute('id'))!.replace(/^figure-/, '');
        await first.scrollIntoViewIfNeeded();
        await page.waitForFunction(
          (f) => (window as unknown as L).lesson.figures[f].framesDrawn() > 0,
          id,
          { timeout: 30_000 },
        );
      },
      async (page, scripts) => {
        expect(scripts.map((s) => s.name)).toContain('three-webgl');
        await page.locator('.plot-widget-svd-accuracy').scrollIntoViewIfNeeded();
        await loaded(scripts, 'matrix');
      },
    );
  });

  it('lesson 7.5 opens within the budget; its force ellipse, drawn, loads forceEllipse', async () => {
    type L = {
      lesson: { ready: Promise<unknown>; figures: Record<string, { framesDrawn(): number }> };
    };
    await openRecorded(
      'lessons/07-5-forces.html',
      async (page) => {
        await page.waitForFunction(() => 'lesson' in window);
        await page.evaluate(() => (window as unknown as L).lesson.ready);
      },
      async (page, scripts) => {
        await page.locator('#figure-duo').scrollIntoViewIfNeeded();
        await page.waitForFunction(
          () => (window as unknown as L).lesson.figures.duo.framesDrawn() > 0,
          undefined,
          { timeout: 30_000 },
        );
        await loaded(scripts, 'forceEllipse');
      },
    );
  });

  it('lesson 10.5 opens within the budget; its solutions table, reached, loads the closed form', async () => {
    await openRecorded(
      'lessons/10-5-many-solutions.html',
      async (page) => {
        await page.waitForFunction(() => 'lesson' in window);
        await page.evaluate(
          () => (window as unknown as { lesson: { ready: Promise<unknown> } }).lesson.ready,
        );
      },
      async (page, scripts) => {
        expect(scripts.map((s) => s.name)).not.toContain('solutionsTable');
        await page.locator('.plot-widget-solutions').first().scrollIntoViewIfNeeded();
        await loaded(scripts, 'solutionsTable');
      },
    );
  });
});

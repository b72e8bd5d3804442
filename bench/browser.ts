/**
 * The playground's frame figures in headless Chromium (software WebGL): the solver time per
 * frame (p95, from the page's own counters) and the frame rate while the goal is dragged, on
 * arm7 and snake(100). Run by `npm run bench` (section "browser") when a Chromium is found.
 * Each chain runs twice: as the page draws on this software renderer (no multisampling: see
 * src/scene/webgl.ts), and with 4× multisampling forced on, as a graphics card would draw it.
 */
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { buildSite, serveStatic } from '../tests/e2e/global-setup.ts';
import { CHROMIUM_ARGS, findChromium } from '../tests/e2e/harness.ts';

interface FrameStats {
  frames: number;
  solverMsP95: number;
  fps: number;
}
type Ik = {
  ready: Promise<void>;
  endEffector(): number[];
  setGoal(p: number[]): void;
  frameStats(): FrameStats;
  rendererInfo(): Record<string, number>;
  chain: { n: number };
};

export async function browserBench(): Promise<void> {
  const exe = findChromium();
  console.log(
    '\n## The playground in headless Chromium (software WebGL), goal dragged along a circle for 4 s',
  );
  if (!exe) {
    console.log('   (skipped: no Chromium found)');
    return;
  }
  const out = await mkdtemp(join(tmpdir(), 'ik-bench-site-'));
  await buildSite(out);
  const site = await serveStatic(out);
  const browser = await chromium.launch({ executablePath: exe, args: CHROMIUM_ARGS });
  try {
    for (const [label, query, msaa] of [
      ['arm7', 'preset=arm7', false],
      ['arm7', 'preset=arm7', true],
      ['snake(100)', 'preset=snake&links=100', false],
      ['snake(100)', 'preset=snake&links=100', true],
    ] as const) {
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      // multisampling forced on: every WebGL context the page asks for gets antialias: true
      if (msaa) {
        await page.addInitScript(() => {
          const get = HTMLCanvasElement.prototype.getContext;
          (
            HTMLCanvasElement.prototype as unknown as {
              getContext: (t: string, a?: object) => unknown;
            }
          ).getContext = function (this: HTMLCanvasElement, t: string, a?: object) {
            return get.call(this, t as '2d', t.startsWith('webgl') ? { ...a, antialias: true } : a);
          };
        });
      }
      await page.goto(`${site.origin}/?${query}`);
      await page.waitForFunction(() => (window as unknown as { ik?: Ik }).ik !== undefined);
      await page.evaluate(() => (window as unknown as { ik: Ik }).ik.ready);
      const stats = await page.evaluate(async () => {
        const ik = (window as unknown as { ik: Ik }).ik;
        const E = ik.endEffector();
        const r = 0.08;
        const t0 = performance.now();
        const f0 = ik.frameStats().frames;
        // one goal move per animation frame, as a drag does
        while (performance.now() - t0 < 4000) {
          const a = (performance.now() - t0) / 600;
          ik.setGoal([E[0] + r * Math.cos(a) - r, E[1] + r * Math.sin(a), E[2]]);
          await new Promise((res) => requestAnimationFrame(res));
        }
        const s = ik.frameStats();
        const info = ik.rendererInfo();
        return {
          p95: s.solverMsP95,
          fps: (s.frames - f0) / ((performance.now() - t0) / 1000),
          n: ik.chain.n,
          calls: info.calls,
          triangles: info.triangles,
        };
      });
      console.log(
        `   ${label.padEnd(12)} ${String(stats.n).padStart(4)} joints   ${msaa ? '4× MSAA forced' : 'as the page draws'}   solver per frame p95 ${stats.p95.toFixed(2).padStart(6)} ms   ${stats.fps.toFixed(1).padStart(5)} fps   ${String(stats.calls).padStart(3)} draw calls, ${stats.triangles} triangles per frame`,
      );
      await page.close();
    }
  } finally {
    await browser.close();
    await site.close();
    await rm(out, { recursive: true, force: true });
  }
}

/**
 * Images and embedding (issue 10, item 7):
 * - the playground's Save image writes a PNG of the scene and its panels at twice the device's
 *   pixels (here device scale 1, so 2 image px per CSS px), and ik.exportPNG() returns the same
 *   image as a data URL; the scene in it is the scene on screen (compared block by block);
 * - each lesson figure has its own Save image, of the same kind;
 * - "Copy embed code" (a lesson figure) and "Embed" (the playground) hand out an iframe's HTML;
 *   that very HTML, put into a slide deck served from another origin (localhost against the
 *   site's 127.0.0.1: another site, as a slide deck on its own host is), shows the one figure
 *   alone, or the playground without its chrome, live and driven from inside the frame;
 * - an unknown figure id says which ids the lesson has; the embedded pages pass axe.
 */
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { readFile } from 'node:fs/promises';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Frame, Page } from 'playwright-core';
import {
  axeSerious,
  canvasImage,
  decodePNG,
  nextFrames,
  pixelStats,
  screenshot,
  waitForStableCanvas,
  withPage,
  type RGBAImage,
} from './harness.ts';
import { share, waitForIk, type IkWindow } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');
/** The image's pixels per CSS pixel at device scale 1 (src/widgets/imageExport.ts exportScale). */
const SCALE = 2;

type ImageApi = { exportPNG(): Promise<string>; embedCode(): Promise<string> };
type LessonApi = {
  embed: string | null;
  figures: Record<
    string,
    { state(): { theta: number[] }; framesDrawn(): number; exportPNG(): Promise<string> }
  >;
};

// ------------------------------------------------------------------ a slide deck on another origin
let deckServer: Server;
let deckHTML = '';
let deckOrigin = '';
beforeAll(async () => {
  deckServer = createServer((_req, res) => {
    res.writeHead(200, { 'content-type': 'text/html; charset=utf-8', 'cache-control': 'no-store' });
    res.end(deckHTML);
  });
  await new Promise<void>((ok) => deckServer.listen(0, '127.0.0.1', () => ok()));
  deckOrigin = `http://localhost:${(deckServer.address() as AddressInfo).port}`;
});
afterAll(async () => {
  deckServer.closeAllConnections();
  await new Promise<void>((ok) => deckServer.close(() => ok()));
});

/** A slide with a title and `embed` (the HTML a page handed out), opened in `page`; the iframe's frame. */
async function openDeck(page: Page, embed: string): Promise<Frame> {
  expect(new URL(deckOrigin).origin).not.toBe(new URL(baseURL).origin);
  deckHTML = `<!doctype html><html lang="en"><head><title>Lecture 18, slide 7</title></head>
<body style="margin:0;padding:24px;background:#2b2f36;color:#fff;font:20px sans-serif"><h1 style="margin:0 0 12px">Slide 7: a singular pose</h1>${embed}</body></html>`;
  await page.goto(`${deckOrigin}/deck-${Date.now()}.html`, { waitUntil: 'load' });
  const handle = await page.waitForSelector('iframe');
  const frame = await handle.contentFrame();
  if (!frame) throw new Error('the iframe has no frame');
  await frame.waitForLoadState('load');
  return frame;
}

/** The iframe's src as the HTML gives it (attribute-escaped). */
function srcOf(code: string): string {
  const m = /^<iframe src="([^"]+)" title="[^"]+" width="\d+" height="\d+"/.exec(code);
  if (!m) throw new Error(`not an iframe's HTML: ${code}`);
  return m[1]
    .replace(/&amp;/g, '&')
    .replace(/&quot;/g, '"')
    .replace(/&lt;/g, '<')
    .replace(/&gt;/g, '>');
}

// ------------------------------------------------------------------ comparing images
/** Mean RGB of an nx × ny grid of blocks over a region of an image. */
function blocks(
  img: RGBAImage,
  x0: number,
  y0: number,
  w: number,
  h: number,
  nx = 24,
  ny = 16,
): number[] {
  const out: number[] = [];
  for (let by = 0; by < ny; by++) {
    for (let bx = 0; bx < nx; bx++) {
      const xa = Math.floor(x0 + (bx * w) / nx),
        xb = Math.floor(x0 + ((bx + 1) * w) / nx);
      const ya = Math.floor(y0 + (by * h) / ny),
        yb = Math.floor(y0 + ((by + 1) * h) / ny);
      const sum = [0, 0, 0];
      let n = 0;
      for (let y = ya; y < yb; y++) {
        for (let x = xa; x < xb; x++) {
          const o = (y * img.width + x) * 4;
          sum[0] += img.data[o];
          sum[1] += img.data[o + 1];
          sum[2] += img.data[o + 2];
          n++;
        }
      }
      out.push(...sum.map((s) => s / Math.max(1, n)));
    }
  }
  return out;
}

/** Mean absolute difference of two block lists (0–255). */
const meanDiff = (a: number[], b: number[]) =>
  a.reduce((s, x, i) => s + Math.abs(x - b[i]), 0) / a.length;

function pngFromDataURL(url: string): RGBAImage {
  expect(url.startsWith('data:image/png;base64,')).toBe(true);
  return decodePNG(Buffer.from(url.slice('data:image/png;base64,'.length), 'base64'));
}

async function noticeText(page: Page): Promise<string> {
  await page.waitForFunction(
    () =>
      !document.getElementById('notice')!.hidden &&
      !!document.getElementById('notice')!.textContent,
  );
  return (await page.locator('#notice').textContent()) ?? '';
}

describe.skipIf(!baseURL)('images and embedding', () => {
  it('the playground: Save image writes the scene and its panels at 2× (the same image as ik.exportPNG()), and the scene in it is the one on screen', async () => {
    await withPage(`${baseURL}?preset=planar3&mode=pause`, async ({ page }) => {
      await waitForIk(page);
      await waitForStableCanvas(page);
      await nextFrames(page, 3);
      const measure = () =>
        page.evaluate(() =>
          Object.fromEntries(
            ['stage', 'below', 'panel'].map((id) => {
              const e =
                id === 'panel'
                  ? document.querySelector('#panel .diagnostics')!
                  : document.getElementById(id)!;
              const r = e.getBoundingClientRect();
              return [id, { w: r.width, h: r.height }];
            }),
          ),
        );
      const rects = await measure();
      /** The image's size in px for the layout `r`: the scene and the plots under it, the diagnostics beside them, a 12 px margin, all × 2. */
      const gap = 12;
      const expected = (r: typeof rects) => [
        SCALE * (gap + r.stage.w + gap + r.panel.w + gap),
        SCALE * (gap + Math.max(r.stage.h + gap + r.below.h, r.panel.h) + gap),
      ];
      // (to 2 CSS px: the footer's stats line rewraps now and then, and the stage's height follows it)
      const near = (img: RGBAImage, r: typeof rects) => {
        const [w, h] = expected(r);
        expect(Math.abs(img.width - w)).toBeLessThanOrEqual(2 * SCALE);
        expect(Math.abs(img.height - h)).toBeLessThanOrEqual(2 * SCALE);
      };
      const screen = await canvasImage(page, '#stage', 'image-export-screen');
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        share(page, 'btn-image'),
      ]);
      expect(download.suggestedFilename()).toMatch(/^ik-planar3-\d{8}-\d{6}\.png$/);
      const img = decodePNG(await readFile((await download.path())!));
      near(img, rects);
      expect(await noticeText(page)).toContain(
        `Image saved: ${img.width} × ${img.height} pixels (2 per CSS pixel), the scene and its panels as shown.`,
      );

      // the scene in the image (drawn again at 2×, with its axes' labels and legend) against the
      // screen's, block by block; a control: the same blocks a quarter of the scene to the side differ
      const a = blocks(screen, 0, 0, screen.width, screen.height);
      const b = blocks(img, SCALE * gap, SCALE * gap, SCALE * rects.stage.w, SCALE * rects.stage.h);
      const shifted = blocks(
        img,
        SCALE * (gap + rects.stage.w / 4),
        SCALE * gap,
        SCALE * rects.stage.w,
        SCALE * rects.stage.h,
      );
      expect(meanDiff(a, b)).toBeLessThan(6);
      expect(meanDiff(a, shifted)).toBeGreaterThan(2 * meanDiff(a, b));
      // the panels are painted: the diagnostics' text and bars, the plots' curves
      const panelX = SCALE * (gap + rects.stage.w + gap);
      const crop = (x: number, y: number, w: number, h: number): RGBAImage => {
        const data = new Uint8Array(w * h * 4);
        for (let r = 0; r < h; r++)
          data.set(
            img.data.subarray(((y + r) * img.width + x) * 4, ((y + r) * img.width + x + w) * 4),
            r * w * 4,
          );
        return { width: w, height: h, data };
      };
      expect(
        pixelStats(
          crop(
            Math.round(panelX),
            SCALE * gap,
            Math.round(SCALE * rects.panel.w),
            Math.round(SCALE * rects.panel.h),
          ),
        ).fraction,
      ).toBeGreaterThan(0.04);
      expect(
        pixelStats(
          crop(
            SCALE * gap,
            Math.round(SCALE * (gap + rects.stage.h + gap)),
            Math.round(SCALE * rects.below.w),
            Math.round(SCALE * rects.below.h),
          ),
        ).fraction,
      ).toBeGreaterThan(0.04);

      // the API's image, of the page as it is now (the notice above lies over the layout since
      // issue 21: the scene keeps its size, where it used to be pushed down and made shorter)
      const now = await measure();
      const viaApi = pngFromDataURL(
        await page.evaluate(() => (window as unknown as { ik: ImageApi }).ik.exportPNG()),
      );
      near(viaApi, now);
      expect(Math.abs(now.stage.h - rects.stage.h)).toBeLessThanOrEqual(2);

      // present mode: the panels are hidden, so the image is the scene (the window) with its readouts
      await page.locator('#btn-present').click();
      // (present mode's code loads on the first press, then it turns on)
      await page.waitForSelector('#btn-present[aria-pressed="true"]', { timeout: 20_000 });
      await waitForStableCanvas(page);
      const present = pngFromDataURL(
        await page.evaluate(() => (window as unknown as { ik: ImageApi }).ik.exportPNG()),
      );
      const vp = page.viewportSize()!;
      expect([present.width, present.height]).toEqual([
        SCALE * (vp.width + 2 * gap),
        SCALE * (vp.height + 2 * gap),
      ]);
    });
  });

  it('a lesson figure: its own Save image (2×, the scene as on screen, without the buttons), and Copy embed code', async () => {
    await withPage(`${baseURL}lessons/07-singularities.html`, async ({ page, context }) => {
      await context.grantPermissions(['clipboard-read', 'clipboard-write'], {
        origin: new URL(baseURL).origin,
      });
      const fig = page.locator('figure[data-figure="pose"]');
      await fig.scrollIntoViewIfNeeded();
      await page.waitForFunction(
        () =>
          ((window as unknown as { lesson?: LessonApi }).lesson?.figures.pose.framesDrawn() ?? 0) >
          0,
      );
      await waitForStableCanvas(page, 'figure[data-figure="pose"] canvas');
      await nextFrames(page, 3);
      const [figRect, stageRect] = await page.evaluate(() =>
        ['figure[data-figure="pose"]', 'figure[data-figure="pose"] .figure-stage'].map((s) => {
          const r = document.querySelector(s)!.getBoundingClientRect();
          return { x: r.x, y: r.y, w: r.width, h: r.height };
        }),
      );
      const screen = await canvasImage(
        page,
        'figure[data-figure="pose"] .figure-stage',
        'image-export-lesson-screen',
      );
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        fig.locator('button.figure-image').click(),
      ]);
      expect(download.suggestedFilename()).toMatch(/^07-singularities-pose-\d{8}-\d{6}\.png$/);
      const img = decodePNG(await readFile((await download.path())!));
      expect([img.width, img.height]).toEqual([
        Math.round(SCALE * figRect.w),
        Math.round(SCALE * figRect.h),
      ]);
      const sx = SCALE * (stageRect.x - figRect.x),
        sy = SCALE * (stageRect.y - figRect.y);
      expect(
        meanDiff(
          blocks(screen, 0, 0, screen.width, screen.height),
          blocks(img, sx, sy, SCALE * stageRect.w, SCALE * stageRect.h),
        ),
      ).toBeLessThan(6);

      await fig.locator('button.figure-embed').click();
      const box = fig.locator('.figure-embed-code');
      await box.waitFor({ state: 'visible' });
      expect(await box.locator('[role=status]').textContent()).toBe(
        'Copied: paste it into a slide or web page as HTML.',
      );
      const code = await box.locator('input').inputValue();
      expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(code);
      expect(srcOf(code)).toBe(`${baseURL}lessons/07-singularities.html?embed=pose`);
      expect(code).toContain('title="Singularities: figure pose"');
      // the image is of the figure as it is now (taller by the box), and the box is left out of it:
      // the rows it takes are the page's background
      const grown = await fig.evaluate((e) => e.getBoundingClientRect().height);
      const boxRect = await box.evaluate((e) => e.getBoundingClientRect().toJSON() as DOMRect);
      const again = pngFromDataURL(
        await page.evaluate(() =>
          (window as unknown as { lesson: LessonApi }).lesson.figures.pose.exportPNG(),
        ),
      );
      expect([again.width, again.height]).toEqual([img.width, Math.round(SCALE * grown)]);
      const y0 = Math.round(SCALE * (boxRect.y - figRect.y)),
        h = Math.round(SCALE * boxRect.height);
      const rows = {
        width: again.width,
        height: h,
        data: again.data.subarray(y0 * again.width * 4, (y0 + h) * again.width * 4),
      };
      expect(pixelStats(rows).fraction).toBe(0);
      await screenshot(page, 'image-export-lesson-embed-code');
    });
  });

  it('the embed code of a lesson figure, in a slide deck on another origin: the figure alone, live, driven from inside the frame', async () => {
    await withPage(`${baseURL}lessons/07-singularities.html`, async ({ page }) => {
      await page.waitForFunction(() => !!(window as unknown as { lesson?: LessonApi }).lesson);
      const fig = page.locator('figure[data-figure="pose"]');
      await fig.scrollIntoViewIfNeeded();
      await fig.locator('button.figure-embed').click();
      const code = await fig.locator('.figure-embed-code input').inputValue();

      const frame = await openDeck(page, code);
      expect(
        await frame.evaluate(() => {
          try {
            return window.parent.document ? 'same origin' : 'none';
          } catch {
            return 'cross-origin';
          }
        }),
      ).toBe('cross-origin');
      await frame.waitForFunction(
        () =>
          ((window as unknown as { lesson?: LessonApi }).lesson?.figures.pose?.framesDrawn() ?? 0) >
          0,
        null,
        { timeout: 30_000 },
      );
      const inside = await frame.evaluate(() => {
        const l = (window as unknown as { lesson: LessonApi }).lesson;
        const c = document.querySelector('figure canvas')!.getBoundingClientRect();
        return {
          embed: l.embed,
          figures: Object.keys(l.figures),
          figureElements: document.querySelectorAll('figure').length,
          header: document.querySelector('.site-header') !== null,
          exercises: document.querySelectorAll('.ik-exercise').length,
          canvas: { w: c.width, h: c.height },
          viewport: { w: innerWidth, h: innerHeight },
          source: (document.querySelector('.embed-source a') as HTMLAnchorElement).href,
        };
      });
      expect(inside).toMatchObject({
        embed: 'pose',
        figures: ['pose'],
        figureElements: 1,
        header: false,
        exercises: 0,
      });
      // the scene takes most of the frame (960 × 540): the sliders and the settings line under it
      expect(inside.viewport).toEqual({ w: 960, h: 540 });
      expect(inside.canvas.w).toBeGreaterThan(0.9 * 960);
      expect(inside.canvas.h).toBeGreaterThan(0.5 * 540);
      expect(inside.source).toBe(`${baseURL}lessons/07-singularities.html#figure-pose`);

      // drawn: the arm on the stage
      const before = await frame.locator('figure canvas').screenshot();
      expect(pixelStats(decodePNG(before)).fraction).toBeGreaterThan(0.02);
      // driven from the keyboard inside the frame: θ₁'s slider moves the arm
      const theta0 = await frame.evaluate(
        () => (window as unknown as { lesson: LessonApi }).lesson.figures.pose.state().theta[0],
      );
      await frame.locator('.figure-sliders input[type=range]').first().focus();
      for (let i = 0; i < 20; i++) await page.keyboard.press('ArrowRight');
      await frame.waitForFunction(
        (t0) =>
          Math.abs(
            (window as unknown as { lesson: LessonApi }).lesson.figures.pose.state().theta[0] - t0,
          ) > 0.01,
        theta0,
      );
      // the arm has the slider's value (its 0.1° grid: the first press snaps to it)
      const [theta1, slider] = await frame.evaluate(() => [
        (window as unknown as { lesson: LessonApi }).lesson.figures.pose.state().theta[0],
        Number(
          document.querySelector<HTMLInputElement>('.figure-sliders input[type=range]')!.value,
        ),
      ]);
      expect(theta1).toBeCloseTo((slider * Math.PI) / 180, 12);
      expect(((theta1 - theta0) * 180) / Math.PI).toBeGreaterThan(1.9);
      expect(((theta1 - theta0) * 180) / Math.PI).toBeLessThan(2.05);
      await frame.evaluate(
        () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
      );
      const after = await frame.locator('figure canvas').screenshot();
      expect(Buffer.compare(before, after)).not.toBe(0);
      await screenshot(page, 'embed-lesson-figure-in-iframe');
    });
  });

  it('the playground’s Embed code, in a slide deck on another origin: the scene without the chrome, with its readouts, a link out, and the goal dragged inside the frame', async () => {
    await withPage(`${baseURL}?preset=planar3`, async ({ page, context }) => {
      await context.grantPermissions(['clipboard-read', 'clipboard-write'], {
        origin: new URL(baseURL).origin,
      });
      await waitForIk(page);
      await share(page, 'btn-embed');
      const said = await noticeText(page);
      expect(said).toMatch(/^Embed code copied: paste it into a slide or web page \(as HTML\)/);
      const code = await page.evaluate(() => navigator.clipboard.readText());
      expect(said).toContain(code);
      expect(
        await page.evaluate(() => (window as unknown as { ik: ImageApi }).ik.embedCode()),
      ).toBe(code);
      const src = srcOf(code);
      expect(src).toMatch(
        new RegExp(`^${baseURL.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}\\?z=[A-Za-z0-9_-]+&embed$`),
      );

      const frame = await openDeck(page, code);
      await frame.waitForFunction(() => typeof (window as unknown as IkWindow).ik === 'object');
      await frame.evaluate(() => (window as unknown as IkWindow).ik.ready);
      await frame.waitForFunction(
        () => (window as unknown as IkWindow).ik.state().record.status === 'converged',
        null,
        { timeout: 30_000 },
      );
      const inside = await frame.evaluate(() => {
        const shown = (s: string) => {
          const e = document.querySelector(s);
          return (
            !!e && getComputedStyle(e).display !== 'none' && e.getBoundingClientRect().width > 0
          );
        };
        const c = document.querySelector('#stage canvas')!.getBoundingClientRect();
        return {
          preset: (window as unknown as IkWindow).ik.preset,
          header: shown('.bar'),
          panel: shown('#panel'),
          below: shown('#below'),
          readouts: shown('#present-readouts'),
          link: shown('#embed-open'),
          // closed at first (it covered the axis labels), though the frame is wide
          legendOpen: document.querySelector<HTMLDetailsElement>('details.scene-legend')?.open,
          canvas: { w: Math.round(c.width), h: Math.round(c.height) },
        };
      });
      expect(inside).toEqual({
        preset: 'planar3',
        header: false,
        panel: false,
        below: false,
        readouts: true,
        link: true,
        legendOpen: false,
        canvas: { w: 960, h: 540 },
      });
      expect(await frame.locator('#present-readouts [data-key=status]').textContent()).toBe(
        'converged',
      );
      // the link out opens the full playground at the state shown (no embed)
      await frame.locator('#embed-open').focus();
      const href = await frame.locator('#embed-open').getAttribute('href');
      expect(href).toMatch(/[?&]preset=planar3(&|$)/);
      expect(href).not.toContain('embed');
      expect(await frame.locator('#embed-open').getAttribute('target')).toBe('_blank');

      // drag the goal inside the frame: ik.toScreen is in the frame's coordinates, the mouse in the deck's
      const box = (await (await page.$('iframe'))!.boundingBox())!;
      const goal = await frame.evaluate(() => (window as unknown as IkWindow).ik.goal().position);
      const at = await frame.evaluate((g) => (window as unknown as IkWindow).ik.toScreen(g), goal);
      await page.mouse.move(box.x + at.x, box.y + at.y);
      await page.mouse.down();
      await page.mouse.move(box.x + at.x - 80, box.y + at.y + 60, { steps: 8 });
      await page.mouse.up();
      await frame.waitForFunction((g0) => {
        const g = (window as unknown as IkWindow).ik.goal().position;
        return Math.hypot(g[0] - g0[0], g[1] - g0[1]) > 0.2;
      }, goal);
      await frame.waitForFunction(
        () => (window as unknown as IkWindow).ik.state().record.status !== 'running',
        null,
        { timeout: 30_000 },
      );
      await nextFrames(page, 3);
      await screenshot(page, 'embed-playground-in-iframe');
    });
  });

  it('an unknown figure id says which figures the lesson has; the embedded pages have no serious axe violations', async () => {
    await withPage(`${baseURL}lessons/07-singularities.html?embed=nope`, async ({ page, open }) => {
      await page.waitForFunction(() => !!(window as unknown as { lesson?: LessonApi }).lesson);
      expect(await page.locator('.embed-main .figure-error').textContent()).toBe(
        'This lesson has no figure “nope”. Its figures are: pose, reach.',
      );
      expect(await page.locator('figure').count()).toBe(0);
      expect(await axeSerious(page)).toEqual([]);
      const lesson = await open(`${baseURL}lessons/07-singularities.html?embed=reach`);
      await lesson.waitForFunction(
        () =>
          ((window as unknown as { lesson?: LessonApi }).lesson?.figures.reach?.framesDrawn() ??
            0) > 0,
        null,
        { timeout: 30_000 },
      );
      expect(await axeSerious(lesson)).toEqual([]);
      await screenshot(lesson, 'embed-lesson-figure-alone');
      const pg = await open(`${baseURL}?preset=arm7&embed`);
      await waitForIk(pg);
      expect(await axeSerious(pg)).toEqual([]);
      await screenshot(pg, 'embed-playground-alone');
    });
  });
});

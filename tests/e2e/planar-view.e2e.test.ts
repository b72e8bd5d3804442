/**
 * The planar view (issue 10, item 4): a planar chain is seen square to its plane through an
 * orthographic camera, with no orbit; the plane's axes carry labelled ticks at their true
 * places; the reachable workspace r ≤ ‖E − P₁‖ ≤ R is shaded; a legend names what is drawn.
 * Pixels are read from the canvas as shown, positions from the page's own projection.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import {
  axeSerious,
  canvasImage,
  dragOnCanvas,
  nextFrames,
  screenshot,
  waitForStableCanvas,
  withPage,
  type RGBAImage,
} from './harness.ts';
import { toScreen, waitForIk, type Vec3 } from './ik-contract.ts';
import { LEGEND_OPEN_MIN_WIDTH } from '../../src/widgets/sceneOverlay.ts';

const baseURL = inject('e2eBaseURL');
const url = (q = '') => (q ? `${baseURL}?${q}` : baseURL);

/** The tick labels over the scene: text and centre, in page pixels. */
async function tickLabels(
  page: Page,
): Promise<{ text: string; x: number; y: number; axisName: boolean }[]> {
  return page.$$eval('#stage .scene-label:not([hidden])', (els) =>
    els.map((e) => {
      const r = e.getBoundingClientRect();
      return {
        text: e.textContent ?? '',
        x: r.left + r.width / 2,
        y: r.top + r.height / 2,
        axisName: e.classList.contains('axis-name'),
      };
    }),
  );
}

/** The canvas pixel (RGB) under a world point. */
async function pixelAt(page: Page, img: RGBAImage, p: Vec3): Promise<[number, number, number]> {
  const s = await toScreen(page, p);
  const box = (await page.locator('#stage canvas').boundingBox())!;
  const x = Math.round(((s.x - box.x) / box.width) * img.width),
    y = Math.round(((s.y - box.y) / box.height) * img.height);
  const i = 4 * (y * img.width + x);
  return [img.data[i], img.data[i + 1], img.data[i + 2]];
}
const differs = (a: number[], b: number[]) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));

describe.skipIf(!baseURL)('the planar view', () => {
  it('planar2: orthographic and square to the plane, labelled ticks at their places, the reach disc shaded, a legend', async () => {
    await withPage(url('preset=planar2&mode=pause'), async ({ page }) => {
      await waitForIk(page);
      await nextFrames(page, 3);
      expect(await page.locator('#stage').getAttribute('data-view')).toBe('planar');
      // square to the plane: world x runs along the screen's x, world y up it, at one scale
      // (once the layout has settled; the three points projected in one task)
      await waitForStableCanvas(page);
      await nextFrames(page, 2);
      const { o, ex, ey } = await page.evaluate(() => {
        const ik = (
          window as unknown as { ik: { toScreen(p: number[]): { x: number; y: number } } }
        ).ik;
        return {
          o: ik.toScreen([0, 0, 0]),
          ex: ik.toScreen([1, 0, 0]),
          ey: ik.toScreen([0, 1, 0]),
        };
      });
      // one scale on both axes, to the rounding of the canvas' size to whole pixels
      expect(Math.abs((o.y - ey.y) / (ex.x - o.x) - 1)).toBeLessThan(2e-3);
      expect(ex.x - o.x).toBeGreaterThan(20);
      expect(Math.abs(ex.y - o.y)).toBeLessThan(0.5);
      expect(Math.abs(ey.x - o.x)).toBeLessThan(0.5);
      // ticks: round values, each label at its value on its axis (the labels follow a change
      // of the canvas' size one frame later: polled)
      await expect
        .poll(
          async () => {
            const e = await toScreen(page, [1, 0, 0]);
            return (await tickLabels(page)).some((l) => l.text === '1' && Math.abs(l.x - e.x) < 2);
          },
          { timeout: 10_000 },
        )
        .toBe(true);
      const labels = await tickLabels(page);
      const ticks = labels.filter((l) => !l.axisName);
      expect(ticks.length).toBeGreaterThanOrEqual(6);
      const one = ticks.find((l) => l.text === '1' && Math.abs(l.x - ex.x) < 2);
      expect(one, `a tick label "1" under x = 1 (labels: ${JSON.stringify(ticks)})`).toBeDefined();
      expect(one!.y).toBeGreaterThan(o.y);
      const upOne = ticks.find((l) => l.text === '1' && Math.abs(l.y - ey.y) < 2);
      expect(upOne, 'a tick label "1" beside y = 1').toBeDefined();
      expect(upOne!.x).toBeLessThan(o.x);
      expect(
        labels
          .filter((l) => l.axisName)
          .map((l) => l.text)
          .sort(),
      ).toEqual(['x', 'y']);
      // the reachable workspace: planar2's links are 1 and 0.7 (presets.ts), so the annulus
      // 0.3 ≤ ‖E − P₁‖ ≤ 1.7 about P₁ = 0; the points are off the grid lines (every 0.2), the
      // axes and the arm
      const img = await canvasImage(page, '#stage canvas', 'planar-view-planar2');
      const inside = await pixelAt(page, img, [-0.5, -0.9, 0]); // r = 1.03
      const outside = await pixelAt(page, img, [-1.3, -1.3, 0]); // r = 1.84
      const hole = await pixelAt(page, img, [0.1, -0.15, 0]); // r = 0.18
      expect(
        differs(inside, outside),
        `inside ${inside} against outside ${outside}`,
      ).toBeGreaterThan(8);
      expect(differs(inside, hole), `inside ${inside} against the hole ${hole}`).toBeGreaterThan(8);
      expect(
        differs(hole, outside),
        `the hole ${hole} is not shaded (outside: ${outside})`,
      ).toBeLessThan(4);
      // the legend names what is drawn, the workspace included
      const keys = await page.$$eval('#stage .scene-legend li', (els) =>
        els.map((e) => (e as HTMLElement).dataset.key),
      );
      expect(keys).toEqual(
        expect.arrayContaining([
          'goal',
          'effector',
          'joints',
          'links',
          'ellipse',
          'trail',
          'workspace',
        ]),
      );
      expect(
        await page.locator('#stage .scene-legend li[data-key="workspace"]').textContent(),
      ).toContain('r ≤ ‖E − P₁‖ ≤ R');
      // every entry shows its glyph, here and in present mode (whose rules hide the header, .bar)
      const glyphSizes = () =>
        page.$$eval('#stage .scene-legend .legend-glyph', (els) =>
          els.map((e) => {
            const r = e.getBoundingClientRect(),
              b = getComputedStyle(e, '::before');
            return {
              w: r.width,
              h: r.height,
              before: b.content !== 'none' && b.display !== 'none',
            };
          }),
        );
      for (const g of await glyphSizes())
        expect(g.w > 0 && g.h > 0 && g.before, JSON.stringify(g)).toBe(true);
      await page.locator('#btn-present').click();
      // (present mode's code loads on the first press, then it turns on)
      await page.waitForSelector('#btn-present[aria-pressed="true"]', { timeout: 20_000 });
      await nextFrames(page, 2);
      for (const g of await glyphSizes())
        expect(g.w > 0 && g.h > 0 && g.before, `present mode: ${JSON.stringify(g)}`).toBe(true);
      await page.keyboard.press('Escape');
      await nextFrames(page, 2);
      // no orbit: a drag on empty canvas leaves the view as it was
      await nextFrames(page, 2);
      const before = await toScreen(page, [1, 0, 0]);
      await dragOnCanvas(page, [0.85, 0.2], [0.6, 0.5]);
      const after = await toScreen(page, [1, 0, 0]);
      expect(after.x).toBeCloseTo(before.x, 3);
      expect(after.y).toBeCloseTo(before.y, 3);
      await screenshot(page, 'planar-view-planar2-page');
      expect(await axeSerious(page)).toEqual([]);
    });
  });

  it('planar3 and a resize: the ticks follow the canvas; the toggle leaves for the orbiting 3-D view and comes back', async () => {
    await withPage(url('preset=planar3&mode=pause'), async ({ page }) => {
      await waitForIk(page);
      await nextFrames(page, 3);
      expect(await page.locator('#stage').getAttribute('data-view')).toBe('planar');
      const before = await toScreen(page, [1, 0, 0]);
      await page.setViewportSize({ width: 1024, height: 768 });
      // the "1" label sits under x = 1 again once the resized canvas is drawn
      const offset = async () => {
        const ex = await toScreen(page, [1, 0, 0]);
        const one = (await tickLabels(page)).find(
          (l) => l.text === '1' && !l.axisName && l.y > ex.y,
        );
        return one ? Math.abs(one.x - ex.x) : Infinity;
      };
      await expect.poll(offset, { timeout: 10_000 }).toBeLessThan(2);
      expect((await toScreen(page, [1, 0, 0])).x).not.toBeCloseTo(before.x, 0);
      await screenshot(page, 'planar-view-planar3-1024');
      // the Display folder's toggle: off is the 3-D view (perspective, orbit), and no tick labels
      await page.locator('.lil-gui button.lil-title', { hasText: 'Display' }).click();
      const toggle = page
        .locator('.lil-controller', { has: page.locator('.lil-name', { hasText: /^planar view/ }) })
        .locator('input');
      await toggle.uncheck();
      await nextFrames(page, 3);
      expect(await page.locator('#stage').getAttribute('data-view')).toBe('3d');
      expect((await tickLabels(page)).length).toBe(0);
      await toggle.check();
      await nextFrames(page, 3);
      expect(await page.locator('#stage').getAttribute('data-view')).toBe('planar');
      expect((await tickLabels(page)).length).toBeGreaterThan(0);
    });
  });

  it('on a narrow scene (1024×768 in projector mode) the legend starts closed, off the axes, and opens on a click', async () => {
    await withPage(url('preset=planar3&mode=pause&projector'), async ({ page }) => {
      await page.setViewportSize({ width: 1024, height: 768 });
      await page.reload({ waitUntil: 'load' });
      await waitForIk(page);
      await nextFrames(page, 3);
      const width = await page.locator('#stage').evaluate((e) => e.clientWidth);
      expect(width).toBeLessThan(LEGEND_OPEN_MIN_WIDTH);
      const legend = page.locator('#stage .scene-legend');
      expect(await legend.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(false);
      // closed, it is its summary line only: below the x-axis and its tick labels
      const box = (await legend.boundingBox())!;
      const axis = await toScreen(page, [0, 0, 0]);
      expect(box.y).toBeGreaterThan(axis.y + 30);
      await screenshot(page, 'planar-view-legend-closed-1024');
      await legend.locator('summary').click();
      expect(await legend.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(true);
      expect(await legend.locator('li').count()).toBeGreaterThan(5);
    });
  });

  it('a spatial chain keeps the orbiting perspective view, with a legend and no workspace disc', async () => {
    await withPage(url('preset=arm7&mode=pause'), async ({ page }) => {
      await waitForIk(page);
      await nextFrames(page, 3);
      expect(await page.locator('#stage').getAttribute('data-view')).toBe('3d');
      expect((await tickLabels(page)).length).toBe(0);
      const keys = await page.$$eval('#stage .scene-legend li', (els) =>
        els.map((e) => (e as HTMLElement).dataset.key),
      );
      expect(keys).toContain('goal');
      expect(keys).not.toContain('workspace');
    });
  });
});

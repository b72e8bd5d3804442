/**
 * Reset view and Reset all in the header (issue 10, item 3): Reset view frames the chain again
 * and touches nothing else; Reset all leaves the chain and returns everything else to what a
 * fresh page of that chain has (the start goal, DLS at its default λ, live, no safeguards, no
 * compare arm, no orientation goal, the default view and display, no trail or charts).
 */
import { describe, expect, inject, it } from 'vitest';
import {
  axeSerious,
  dragOnCanvas,
  nextFrames,
  screenshot,
  waitForStableCanvas,
  withPage,
} from './harness.ts';
import { toScreen, waitForIk, type IkWindow, type Vec3 } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');
const url = (q = '') => (q ? `${baseURL}?${q}` : baseURL);
type W = IkWindow & { ik: IkWindow['ik'] & { compareState(): { on: boolean } } };

describe.skipIf(!baseURL)('Reset view and Reset all', () => {
  it('arm7: an orbit moves the camera, Reset view puts it back, and the state is untouched', async () => {
    await withPage(url('preset=arm7&mode=pause'), async ({ page }) => {
      await waitForIk(page);
      // one Reset view first: a click on the header settles the layout below the scene (the
      // plots' rows), so that the canvas has the same size at both readings
      await page.locator('#btn-reset-view').click();
      await waitForStableCanvas(page);
      const p: Vec3 = [0.3, 0.2, 0.5];
      const home = await toScreen(page, p);
      const before = await page.evaluate(() => (window as unknown as W).ik.state());
      // orbit: a drag on empty canvas, far from the goal
      await dragOnCanvas(page, [0.1, 0.15], [0.4, 0.35], 10);
      const moved = await toScreen(page, p);
      expect(Math.hypot(moved.x - home.x, moved.y - home.y)).toBeGreaterThan(20);
      await page.locator('#btn-reset-view').click();
      await waitForStableCanvas(page);
      const back = await toScreen(page, p);
      expect(back.x).toBeCloseTo(home.x, 1);
      expect(back.y).toBeCloseTo(home.y, 1);
      const after = await page.evaluate(() => (window as unknown as W).ik.state());
      expect({ ...after, version: 0 }).toEqual({ ...before, version: 0 });
    });
  });

  it('planar3: Reset all after pinv, step mode, safeguards, compare and a moved goal gives a fresh page’s settings', async () => {
    let fresh!: Awaited<ReturnType<W['ik']['state']>>;
    await withPage(url('preset=planar3&mode=pause'), async ({ page }) => {
      await waitForIk(page);
      fresh = await page.evaluate(() => (window as unknown as W).ik.state());
    });
    await withPage(
      url('preset=planar3&method=pinv&safeguards=restarts,step-rejection&mode=step&compare'),
      async ({ page }) => {
        await waitForIk(page);
        await page.evaluate(() => {
          const ik = (window as unknown as W).ik;
          ik.setGoal([0.4, 1.6, 0]);
          for (let i = 0; i < 5; i++) ik.step();
        });
        // the planar view toggled off, so that Reset all must bring it back
        await page.locator('.lil-gui button.lil-title', { hasText: 'Display' }).click();
        await page
          .locator('.lil-controller', {
            has: page.locator('.lil-name', { hasText: /^planar view/ }),
          })
          .locator('input')
          .uncheck();
        await nextFrames(page, 2);
        expect(await page.locator('#stage').getAttribute('data-view')).toBe('3d');
        await page.locator('#btn-reset-all').click();
        await nextFrames(page, 3);
        const s = await page.evaluate(() => (window as unknown as W).ik.state());
        expect(s.preset).toBe('planar3');
        expect(s.method).toBe('dls');
        expect(s.mode).toBe('live');
        expect(s.safeguards).toEqual([]);
        expect(s.ghostMethod).toBeNull();
        expect(await page.evaluate(() => (window as unknown as W).ik.compareState().on)).toBe(
          false,
        );
        expect(s.lambdaMax).toBe(fresh.lambdaMax);
        expect(s.tolerance).toBe(fresh.tolerance);
        expect(s.goal).toEqual(fresh.goal);
        expect(await page.locator('#stage').getAttribute('data-view')).toBe('planar');
        expect(await page.locator('#notice').textContent()).toContain('Reset all');
        await screenshot(page, 'reset-all-planar3');
        expect(await axeSerious(page)).toEqual([]);
      },
    );
  });
});

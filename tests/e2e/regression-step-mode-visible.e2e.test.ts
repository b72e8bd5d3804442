/**
 * Regression (issue 21, items 3 and 5 in part): step mode you can see, and a layout that holds.
 * - the next step's arrow dX was about 4 px long, under the effector's sphere: now at least
 *   DX_MIN_PX (24) CSS px on screen, drawn over everything, and the legend says it may be
 *   lengthened;
 * - after the goal moved, the panel showed "iterations 0" beside the old goal's last ‖dΘ‖;
 * - the trail of a pseudoinverse drag stayed under the DLS path drawn after it;
 * - the filter-factor plot said "damping off" for SDLS, a damped method;
 * - a notice pushed the scene down until it was closed; on a phone the Lessons menu opened off
 *   the screen (its items spanned x = −336 to 98 at 390 px), and κ and the status sat about
 *   1,300 px below the scene: now they lie over it.
 * Screenshot: screenshots/step-mode-two-presses.png.
 */
import { describe, expect, inject, it } from 'vitest';
import { nextFrames, screenshot, waitForStableCanvas, withPage } from './harness.ts';
import { type IkWindow, waitForIk } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');

type Display = {
  stepArrow: {
    from: { x: number; y: number };
    to: { x: number; y: number };
    lengthened: boolean;
  } | null;
  trailPoints: number;
  filterLabel: string | null;
  version: number;
};
const display = () => (window as unknown as { ik: { display(): Display } }).ik.display();

describe.skipIf(!baseURL)('regression: step mode you can see (issue 21)', () => {
  it('planar2, step mode, two presses of n: the dX arrow is ≥ 24 px on screen; a new goal clears the last step', async () => {
    await withPage(`${baseURL}?preset=planar2&mode=step&goal=-0.6,1.2,0`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await waitForIk(page);
      await waitForStableCanvas(page);
      await page.locator('#stage canvas').focus();
      await page.keyboard.press('n');
      await page.keyboard.press('n');
      await nextFrames(page, 3);
      const d = await page.evaluate(display);
      expect(d.stepArrow).not.toBeNull();
      const a = d.stepArrow!;
      const px = Math.hypot(a.to.x - a.from.x, a.to.y - a.from.y);
      // the step is ‖dX‖ ≈ 0.05 here, a few px at this zoom: drawn at the floor, and said so
      expect(px).toBeGreaterThanOrEqual(24 - 0.5);
      expect(a.lengthened).toBe(true);
      const legend = (await page.locator('.scene-legend').textContent()) ?? '';
      expect(legend).toContain('next step dX (≥ 24 px long)');
      await screenshot(page, 'step-mode-two-presses');
      // the last step is shown; a new goal clears it (it was toward the old goal)
      const lastDTheta = () =>
        page.locator('.readouts dd[data-key="dtheta"]').first().textContent();
      expect(await lastDTheta()).not.toBe('—');
      await page.evaluate(() => (window as unknown as IkWindow).ik.setGoal([0.5, 0.9, 0]));
      await nextFrames(page, 4);
      expect(await lastDTheta()).toBe('—');
    });
  });

  it('the trail starts afresh when the method changes; SDLS is named as damped in the filter-factor plot', async () => {
    await withPage(`${baseURL}?preset=planar2&method=pinv`, async ({ page }) => {
      await waitForIk(page);
      await page.evaluate(() => (window as unknown as IkWindow).ik.setGoal([1.5, 0.6, 0]));
      await page.waitForFunction(
        () =>
          (window as unknown as { ik: { display(): { trailPoints: number } } }).ik.display()
            .trailPoints > 1,
      );
      await page.evaluate(() => (window as unknown as IkWindow).ik.setMethod('dls'));
      await nextFrames(page, 3);
      const after = await page.evaluate(display);
      // the frames drawn since the switch at most (the goal is reached within them)
      expect(after.trailPoints).toBeLessThanOrEqual(4);
      await page.evaluate(() => (window as unknown as IkWindow).ik.setMethod('sdls'));
      await page.waitForFunction(
        () =>
          (window as unknown as { ik: { display(): { filterLabel: string | null } } }).ik
            .display()
            .filterLabel?.startsWith('SDLS') ?? false,
      );
      const label = (await page.evaluate(display)).filterLabel!;
      expect(label).toMatch(/^SDLS( damps|: own clamps)/);
      expect(label).not.toContain('damping off');
    });
  });

  it('a notice lies over the layout (the scene does not move), and on a phone the Lessons menu stays on screen', async () => {
    await withPage(`${baseURL}?preset=planar2`, async ({ page }) => {
      await page.setViewportSize({ width: 390, height: 844 });
      await waitForIk(page);
      const top = async () => (await page.locator('#stage').boundingBox())!.y;
      const before = await top();
      await page.goto(`${baseURL}?preset=planar2&method=nope`);
      await waitForIk(page);
      await expect.poll(() => page.locator('#notice').isVisible()).toBe(true);
      expect(await top()).toBe(before);
      // κ, ‖G − E‖ and the status over the scene, as the panel (1,300 px below) says them
      const phone = page.locator('.phone-readouts');
      expect(await phone.isVisible()).toBe(true);
      const pb = (await phone.boundingBox())!,
        sb = (await page.locator('#stage').boundingBox())!;
      expect(pb.y).toBeGreaterThanOrEqual(sb.y);
      expect(pb.y + pb.height).toBeLessThanOrEqual(sb.y + sb.height);
      await expect
        .poll(async () => page.locator('.phone-readouts dd[data-key="kappa"]').textContent())
        .toBe(await page.locator('#kappa').textContent());
      // the scene: at least 40 % of the phone's height
      expect(sb.height).toBeGreaterThanOrEqual(0.4 * 844);
      await page.locator('.lessons-menu summary').click();
      const boxes = await page
        .locator('.lessons-menu li a')
        .evaluateAll((as) => as.map((a) => a.getBoundingClientRect().toJSON()));
      expect(boxes.length).toBeGreaterThan(3);
      for (const b of boxes) {
        expect(b.left).toBeGreaterThanOrEqual(0);
        expect(b.right).toBeLessThanOrEqual(390);
      }
    });
  });
});

/**
 * The first minute (issue 21, item 2 in part): a "drag me" cue beside the goal until the goal is
 * first dragged, then it fades; and joint sliders for Θ in the playground's panel: moving one
 * pauses the solver (live mode would pull the arm back to the goal) and sets θⱼ, so that FK, J,
 * σ and κ follow at once. κ is recomputed here in Node from Θ with the solver's Jacobian and SVD.
 * Screenshot: screenshots/first-minute.png.
 */
import { describe, expect, inject, it } from 'vitest';
import { nextFrames, screenshot, waitForStableCanvas, withPage } from './harness.ts';
import { type IkWindow, taskKappa, waitForIk } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');

describe.skipIf(!baseURL)('the first minute', () => {
  it('planar3: the cue beside the goal fades after the first drag; a joint slider sets θ₂, pauses the solver, and κ follows', async () => {
    await withPage(`${baseURL}?preset=planar3`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await waitForIk(page);
      await waitForStableCanvas(page);
      await nextFrames(page, 4);
      const cue = page.locator('.drag-cue');
      expect(await cue.isVisible()).toBe(true);
      expect(await cue.textContent()).toContain('drag me');
      const goal = await page.evaluate(() => {
        const k = (window as unknown as IkWindow).ik;
        return k.toScreen(k.goal().position);
      });
      const box = (await cue.boundingBox())!;
      // beside the goal: its left edge 18 px right of it, centred on it vertically
      expect(Math.abs(box.x - (goal.x + 18))).toBeLessThan(3);
      expect(Math.abs(box.y + box.height / 2 - goal.y)).toBeLessThan(3);
      await screenshot(page, 'first-minute');
      await page.mouse.move(goal.x, goal.y);
      await page.mouse.down();
      await page.mouse.move(goal.x + 40, goal.y - 30, { steps: 6 });
      await page.mouse.up();
      await expect.poll(() => cue.getAttribute('class')).toContain('gone');

      // the joint sliders: θ₂ to 0.4 by its text box
      await page.locator('.lil-title', { hasText: 'Joint angles Θ' }).click();
      const row = page.locator('.lil-controller[data-joint="1"]');
      expect(await row.isVisible()).toBe(true);
      const input = row.locator('input').first();
      await input.fill('0.4');
      await input.press('Enter');
      await nextFrames(page, 3);
      const s = await page.evaluate(() => (window as unknown as IkWindow).ik.state());
      expect(s.mode).toBe('pause');
      // to the slider's step, 0.001 rad from its low end −π
      expect(Math.abs(s.theta[1] - 0.4)).toBeLessThanOrEqual(5e-4);
      // κ shown is κ(Θ) recomputed here
      const k = taskKappa('planar3', s.theta);
      await expect
        .poll(
          async () =>
            (await page.evaluate(() => (window as unknown as IkWindow).ik.display())).kappa,
        )
        .toBeCloseTo(k, 9);
      const notice = (await page.locator('#notice').textContent()) ?? '';
      expect(notice).toContain('paused the solver');
    });
  });
});

/**
 * Regression (issue 20): on the character page a click on an effector did not pin it whenever its
 * goal sat on it (at load, and whenever a goal was reached): the press grabbed the goal's marker,
 * and a grab alone cancelled the click. A press and release within 5 px is a click now, whatever
 * it grabbed; moving farther is a drag, which pins nothing.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { nextFrames, withPage } from './harness.ts';

import { characterIk, characterReady } from './characterDriver.ts';

const baseURL = inject('e2eBaseURL');

interface Effector {
  name: string;
  position: number[];
  goal: number[];
  pinned: boolean;
}
interface Ik {
  effectors(): Effector[];
  screenPosition(name: string, what: 'effector' | 'goal'): [number, number];
}
const ik = <R>(page: Page, f: (k: Ik) => R) => characterIk<R>(page, f);
const ready = (page: Page) => characterReady(page, 4);

describe.skipIf(!baseURL)('regression: a click pins an effector whose goal covers it', () => {
  it('humanoid at load: a click on the left hand (its goal on it) pins it, a second unpins it, a drag pins nothing', async () => {
    await withPage(`${baseURL}character.html?preset=humanoid`, async ({ page }) => {
      await ready(page);
      const before = await page.evaluate(() =>
        (window as unknown as { ik: Ik }).ik.effectors().find((e) => e.name === 'left hand')!,
      );
      // the goal covers the effector: they are at the same place
      expect(Math.hypot(...before.goal.map((g, c) => g - before.position[c]))).toBeLessThan(1e-6);
      expect(before.pinned).toBe(false);
      const at = await page.evaluate(() =>
        (window as unknown as { ik: Ik }).ik.screenPosition('left hand', 'effector'),
      );
      const pinned = () =>
        page.evaluate(
          () =>
            (window as unknown as { ik: Ik }).ik.effectors().find((e) => e.name === 'left hand')!
              .pinned,
        );
      await page.mouse.click(at[0], at[1]);
      await nextFrames(page, 2);
      expect(await pinned(), 'the first click pins it').toBe(true);
      await page.mouse.click(at[0], at[1]);
      await nextFrames(page, 2);
      expect(await pinned(), 'the second unpins it').toBe(false);
      // a drag from the same spot moves the goal and pins nothing
      await page.mouse.move(at[0], at[1]);
      await page.mouse.down();
      await page.mouse.move(at[0] + 40, at[1] - 30, { steps: 8 });
      await page.mouse.up();
      await nextFrames(page, 2);
      expect(await pinned(), 'a drag pins nothing').toBe(false);
      const after = await ik(page, (k) => k.effectors().find((e) => e.name === 'left hand')!);
      expect(Math.hypot(...after.goal.map((g, c) => g - before.goal[c]))).toBeGreaterThan(0.01);
    });
  });
});

/**
 * Regression (issue 20): the character page drew its 3-D scene only when the model changed, so at
 * desktop size the scene was blank at load (the first draw came before the canvas had its size),
 * after any window resize, and while orbiting. Now the frame loop draws whenever the view changed
 * (Stage.renderIfChanged). Screenshots: screenshots/character-<preset>-<size>.png.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { canvasImage, nextFrames, screenshot, waitForStableCanvas, withPage } from './harness.ts';
import { pixelStats } from './png.ts';

const baseURL = inject('e2eBaseURL');
const SIZES = [
  ['1366x768', 1366, 768],
  ['phone', 390, 844],
] as const;

/** The fraction of the scene's pixels that are not its background colour. */
async function drawn(page: Page, name: string): Promise<number> {
  await waitForStableCanvas(page, '#scene canvas', 10);
  return pixelStats(await canvasImage(page, '#scene canvas', name), undefined, 12).fraction;
}

describe.skipIf(!baseURL)(
  'regression: the character page draws its scene at load and after a resize',
  () => {
    it.each(['humanoid', 'luxo'])(
      '%s: drawn at load at 1366×768 and on a phone, and after each resize',
      async (preset) => {
        await withPage(`${baseURL}character.html?preset=${preset}`, async ({ page }) => {
          for (const [label, width, height] of SIZES) {
            await page.setViewportSize({ width, height });
            await page.goto(`${baseURL}character.html?preset=${preset}`, { waitUntil: 'load' });
            await page.waitForFunction(
              () => 'ik' in window && document.querySelector('#scene canvas'),
            );
            await nextFrames(page, 4);
            const atLoad = await drawn(page, `character-${preset}-${label}`);
            expect(atLoad, `${preset} at load, ${label}`).toBeGreaterThan(0.01);
            await screenshot(page, `character-${preset}-${label}-page`);
          }
          // and a resize of the open page draws the scene at its new size
          await page.setViewportSize({ width: 1024, height: 700 });
          await nextFrames(page, 4);
          expect(await drawn(page, `character-${preset}-resized-1024`)).toBeGreaterThan(0.01);
        });
      },
    );
  },
);

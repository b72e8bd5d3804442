/**
 * Regression: the playground drew its scene at every animation frame, also when nothing moved.
 * On this machine's software renderer an idle playground kept 1.2 cores busy (Chromium's CPU
 * time over 15 s of an idle page), and every e2e test of the playground paid for it. Now the
 * scene is drawn when the state, a display toggle, the camera or the canvas changed
 * (Stage.renderIfChanged): at rest the page keeps the last frame and draws nothing (0.07 cores).
 * This file holds both halves: at rest nothing is drawn and the picture stays on screen; each
 * kind of change draws again, and the picture follows it.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import {
  canvasImage,
  canvasPixelStats,
  dragOnCanvas,
  nextFrames,
  waitForStableCanvas,
  withPage,
} from './harness.ts';
import { waitForIk, waitForSettled } from './ik-contract.ts';
import type { RGBAImage } from './png.ts';

const baseURL = inject('e2eBaseURL');

interface Stats {
  frames: number;
  drawn: number;
}
const stats = (page: Page) =>
  page.evaluate(() => {
    const s = (window as unknown as { ik: { frameStats(): Stats } }).ik.frameStats();
    return { frames: s.frames, drawn: s.drawn };
  });

/** Pixels of the scene's canvas that differ clearly between two pictures. */
function changedPixels(a: RGBAImage, b: RGBAImage): number {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d =
      Math.abs(a.data[i] - b.data[i]) +
      Math.abs(a.data[i + 1] - b.data[i + 1]) +
      Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (d > 60) n++;
  }
  return n;
}

/** Wait (frame by frame) until the scene has been drawn again after `before` draws. */
async function drawnAgain(page: Page, before: number): Promise<void> {
  await page.waitForFunction(
    (d) => (window as unknown as { ik: { frameStats(): Stats } }).ik.frameStats().drawn > d,
    before,
    { timeout: 10_000, polling: 'raf' },
  );
  await nextFrames(page, 2);
}

describe.skipIf(!baseURL)('regression: the playground draws its scene only when it changes', () => {
  it('at rest nothing is drawn, frame after frame, and the scene stays on screen', async () => {
    await withPage(`${baseURL}?preset=planar2`, async ({ page }) => {
      await waitForIk(page);
      await waitForSettled(page);
      // the panel and the plots settle the layout in the first frames (the canvas lost a pixel
      // of height about ten frames after ik.ready here, and a new size draws): half a second of
      // the same size first
      await waitForStableCanvas(page, '#stage canvas', 30);
      const a = await stats(page);
      await nextFrames(page, 30);
      const b = await stats(page);
      expect(b.frames - a.frames, 'the page loop runs on').toBeGreaterThanOrEqual(30);
      expect(b.drawn, 'no frame drawn at rest').toBe(a.drawn);
      // what the screen shows is still the scene: the arm, the goal, the grid
      expect((await canvasPixelStats(page, '#stage canvas')).fraction).toBeGreaterThan(0.02);
    });
  });

  it('a new goal, an orbit of the camera and a new canvas size each draw again', async () => {
    await withPage(`${baseURL}?preset=arm7`, async ({ page }) => {
      await waitForIk(page);
      await waitForSettled(page);
      await waitForStableCanvas(page);
      await nextFrames(page, 5);
      // the goal moves: the arm follows on screen
      let before = await canvasImage(page, '#stage canvas');
      let d = (await stats(page)).drawn;
      await page.evaluate(() =>
        (window as unknown as { ik: { setGoal(g: number[]): void } }).ik.setGoal([0.3, -0.4, 0.5]),
      );
      await drawnAgain(page, d);
      await waitForSettled(page);
      await nextFrames(page, 3);
      let after = await canvasImage(page, '#stage canvas');
      expect(changedPixels(before, after), 'a new goal').toBeGreaterThan(200);
      // an orbit, by a drag on empty sky (no state changes; the legend sits at the bottom left):
      // the view turns
      before = after;
      d = (await stats(page)).drawn;
      await dragOnCanvas(page, [0.85, 0.3], [0.6, 0.35], 10);
      await drawnAgain(page, d);
      after = await canvasImage(page, '#stage canvas');
      expect(changedPixels(before, after), 'an orbit').toBeGreaterThan(200);
      // a new size: the canvas is drawn at it, not left blank
      d = (await stats(page)).drawn;
      await page.setViewportSize({ width: 1100, height: 760 });
      await drawnAgain(page, d);
      expect((await canvasPixelStats(page, '#stage canvas')).fraction).toBeGreaterThan(0.02);
    });
  });
});

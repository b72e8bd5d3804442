/**
 * Lesson 9's priority plot in Chromium: it draws both arms, hand first (solid, blue) and one level
 * (dashed, purple), in their colours (pixels of each, read from the canvas as the compositor shows
 * it); the arrow keys and a pointer drag move G₂ and the readout under the plot follows; with the
 * hand first the hand's error stays below 10⁻⁶ m even with G₂ out of reach, and at the exercises'
 * G₂ = (2.0, −0.4) the readout shows the closed-form errors, |‖G₂ − G₁‖ − l₃| = 1.2 m for the wrist
 * (hand first) and half of it for each (one level). Screenshots at 1366×768, 390×844 and in
 * projector mode go to screenshots/lesson-priority-*.png, and axe finds nothing serious.
 */
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, canvasImage, nextFrames, screenshot, withPage } from './harness.ts';
import type { RGBAImage } from './png.ts';
import { baseURL, openLesson } from './lessonDriver.ts';
import { LESSON_COLORS } from '../../src/theme/palette.ts';

const SLUG = '09-redundancy';
const PLOT = '#plot-priority';
const CANVAS = `${PLOT} canvas`;
/** Per-channel distance from an arm's colour that still counts as it (antialiasing). */
const TOLERANCE = 40;
/** The lesson's geometry: G₁ and l₃ (lessons/09-redundancy.md). */
const G1 = [1.2, 1.1],
  L3 = 0.5;

const rgb = (c: number): [number, number, number] => [(c >> 16) & 255, (c >> 8) & 255, c & 255];

function countOf(img: RGBAImage, colour: number): number {
  const [r, g, b] = rgb(colour);
  let n = 0;
  for (let o = 0; o < img.data.length; o += 4)
    if (
      Math.abs(img.data[o] - r) <= TOLERANCE &&
      Math.abs(img.data[o + 1] - g) <= TOLERANCE &&
      Math.abs(img.data[o + 2] - b) <= TOLERANCE
    )
      n++;
  return n;
}

const SUPER: Record<string, string> = {
  '⁰': '0',
  '¹': '1',
  '²': '2',
  '³': '3',
  '⁴': '4',
  '⁵': '5',
  '⁶': '6',
  '⁷': '7',
  '⁸': '8',
  '⁹': '9',
  '⁻': '-',
};
/** A number as the readout prints it: 0.354, −0.40 or 1.50·10⁻⁹. */
function parseShown(s: string): number {
  const [mant, exp] = s.replace(/−/g, '-').split('·10');
  const e = exp ? Number([...exp].map((c) => SUPER[c] ?? c).join('')) : 0;
  return Number(mant) * 10 ** e;
}

interface Readout {
  g2: [number, number];
  prior: [number, number];
  flat: [number, number];
  text: string;
}

async function readout(page: Page): Promise<Readout> {
  const lines = await page.locator(`${PLOT} .ik-plot-readout`).allTextContents();
  const text = lines.join('\n');
  const num = '([−\\d.]+(?:·10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)?)';
  const g = new RegExp(`G₂ = \\(${num}, ${num}\\) m`).exec(lines[0] ?? '');
  const err = (line: string | undefined) => {
    const m = new RegExp(`‖G₁ − E₁‖ = ${num} m, ‖G₂ − E₂‖ = ${num} m`).exec(line ?? '');
    expect(m, `errors in "${line}"`).not.toBeNull();
    return [parseShown(m![1]), parseShown(m![2])] as [number, number];
  };
  expect(g, `G₂ in "${lines[0]}"`).not.toBeNull();
  expect(lines[1]).toMatch(/^Hand first: /);
  expect(lines[2]).toMatch(/^One level: /);
  return {
    g2: [parseShown(g![1]), parseShown(g![2])],
    prior: err(lines[1]),
    flat: err(lines[2]),
    text,
  };
}

async function showPlot(page: Page): Promise<void> {
  await page.locator(PLOT).scrollIntoViewIfNeeded();
  await expect
    .poll(() => page.locator(`${PLOT} .ik-plot-readout`).first().textContent(), {
      timeout: 30_000,
    })
    .toContain('G₂ = ');
  await nextFrames(page, 3);
}

describe.skipIf(!baseURL)('lesson 9: the priority plot', () => {
  it('draws both arms; keys and a drag move G₂, the readout follows, and the hand stays on G₁ with priorities', async () => {
    await withPage(`${baseURL}lessons/${SLUG}.html`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await openLesson(page, SLUG);
      await showPlot(page);
      const img = await canvasImage(page, CANVAS, 'lesson-priority-canvas-1366');
      expect(countOf(img, LESSON_COLORS.u), 'hand-first arm (blue) pixels').toBeGreaterThan(300);
      expect(countOf(img, LESSON_COLORS.v), 'one-level arm (purple) pixels').toBeGreaterThan(200);
      await screenshot(page, 'lesson-priority-1366');

      const start = await readout(page);
      expect(start.g2).toEqual([0.4, 0.8]);
      expect(start.prior[0]).toBeLessThan(1e-6);
      // the canvas names what it shows, with the same numbers
      expect(await page.locator(CANVAS).getAttribute('aria-label')).toContain(
        start.text.split('\n')[1],
      );

      // the keyboard: from (0.4, 0.8) to the exercises' (2.0, −0.4), beyond the wrist's reach
      await page.locator(CANVAS).focus();
      for (let i = 0; i < 16; i++) await page.keyboard.press('Shift+ArrowRight');
      for (let i = 0; i < 12; i++) await page.keyboard.press('Shift+ArrowDown');
      await nextFrames(page, 3);
      const far = await readout(page);
      expect(far.g2).toEqual([2, -0.4]);
      const gap = Math.hypot(far.g2[0] - G1[0], far.g2[1] - G1[1]) - L3;
      expect(far.prior[0], 'hand first: the hand on G₁').toBeLessThan(1e-6);
      expect(far.prior[1]).toBeCloseTo(gap, 3); // the readout's three decimals
      expect(far.flat[0]).toBeCloseTo(gap / 2, 3);
      expect(far.flat[1]).toBeCloseTo(gap / 2, 3);
      const moved = await canvasImage(page, CANVAS, 'lesson-priority-canvas-far');
      expect(countOf(moved, LESSON_COLORS.u)).toBeGreaterThan(300);

      // a drag to the lower left, far out of the wrist's reach: the readout follows the pointer
      const box = (await page.locator(CANVAS).boundingBox())!;
      await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width * 0.12, box.y + box.height * 0.95, { steps: 6 });
      await page.mouse.up();
      await nextFrames(page, 3);
      const dragged = await readout(page);
      expect(dragged.g2[0]).toBeLessThan(-1);
      expect(dragged.g2[1]).toBeLessThan(-1);
      expect(Math.hypot(...dragged.g2)).toBeGreaterThan(1.8);
      expect(dragged.prior[0], 'hand first, G₂ out of reach: the hand on G₁').toBeLessThan(1e-6);
      expect(dragged.flat[0], 'one level: the hand pulled off G₁').toBeGreaterThan(0.1);
      await screenshot(page, 'lesson-priority-dragged');
    });
  });

  it('looks right on a phone and on a projector, and axe finds nothing serious in either mode', async () => {
    await withPage(`${baseURL}lessons/${SLUG}.html`, async ({ page }) => {
      await page.setViewportSize({ width: 390, height: 844 });
      await openLesson(page, SLUG);
      await showPlot(page);
      const img = await canvasImage(page, CANVAS, 'lesson-priority-canvas-390');
      expect(countOf(img, LESSON_COLORS.u)).toBeGreaterThan(150);
      expect(countOf(img, LESSON_COLORS.v)).toBeGreaterThan(100);
      await screenshot(page, 'lesson-priority-390');
      expect(await axeSerious(page)).toEqual([]);
    });
    await withPage(`${baseURL}lessons/${SLUG}.html?projector`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await openLesson(page, SLUG);
      await showPlot(page);
      const img = await canvasImage(page, CANVAS, 'lesson-priority-canvas-projector');
      expect(countOf(img, LESSON_COLORS.u)).toBeGreaterThan(300);
      await screenshot(page, 'lesson-priority-projector');
      expect(await axeSerious(page)).toEqual([]);
    });
  });
});

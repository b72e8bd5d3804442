/**
 * Lesson 7.5 (forces and manipulability) in Chromium: its first figure draws both ellipses at E,
 * the manipulability ellipse's solid green outline and the force ellipse's dashed blue one, each
 * in its own colour (pixels of each, read from the canvas as the compositor shows it); the blue
 * one lies along the solver's u₂ and the green one along u₁, as far as the pixels' second moments
 * can tell; the blue one stretches as the arm straightens. Screenshots at 1366×768, 390×844 and
 * in projector mode go to screenshots/lesson-forces-*.png, and axe finds nothing serious in
 * either mode. The climbing figure (nullspace=manipulability) solves in the page to the numbers the
 * text quotes (w from the page's own σ, recomputed in tests/lessons/climb.test.ts), and its line
 * under the figure names the secondary task. (lessons-exercises-2 marks the lesson's exercises, as for every lesson.)
 */
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, canvasImage, nextFrames, screenshot, withPage } from './harness.ts';
import type { RGBAImage } from './png.ts';
import { baseURL, openLesson } from './lessonDriver.ts';
import { LESSON_COLORS } from '../../src/theme/palette.ts';

const SLUG = '07-5-forces';
/** Per-channel distance from an outline's colour that still counts as it (antialiasing, dithering). */
const TOLERANCE = 40;

type State = {
  iterations: number;
  status: string;
  theta: Float64Array;
  frames: Float64Array;
  record: { sigma: Float64Array; U: Float64Array };
};
type LessonApi = {
  lesson: {
    figures: Record<
      string,
      {
        state(): State;
        run(a: 'solve' | 'play' | 'step'): Promise<void>;
        setTheta(t: number[]): void;
        toScreen(p: number[]): { x: number; y: number } | null;
        framesDrawn(): number;
      }
    >;
  };
};

const rgb = (c: number): [number, number, number] => [(c >> 16) & 255, (c >> 8) & 255, c & 255];

/** The canvas pixels within TOLERANCE of `colour` in every channel, as (x, y) in canvas CSS px. */
function pixelsOf(img: RGBAImage, colour: number): { x: number; y: number }[] {
  const [r, g, b] = rgb(colour),
    out: { x: number; y: number }[] = [];
  for (let y = 0; y < img.height; y++)
    for (let x = 0; x < img.width; x++) {
      const o = 4 * (y * img.width + x);
      if (
        Math.abs(img.data[o] - r) <= TOLERANCE &&
        Math.abs(img.data[o + 1] - g) <= TOLERANCE &&
        Math.abs(img.data[o + 2] - b) <= TOLERANCE
      )
        out.push({ x, y });
    }
  return out;
}

/**
 * The direction (radians, on screen, y down, in (−π/2, π/2]) of the principal axis of a point
 * set's second moments: for the outline of an ellipse centred at the mean, its long axis.
 */
function principalAngle(ps: { x: number; y: number }[]): number {
  const n = ps.length;
  const mx = ps.reduce((t, p) => t + p.x, 0) / n,
    my = ps.reduce((t, p) => t + p.y, 0) / n;
  let sxx = 0,
    syy = 0,
    sxy = 0;
  for (const p of ps) {
    sxx += (p.x - mx) ** 2;
    syy += (p.y - my) ** 2;
    sxy += (p.x - mx) * (p.y - my);
  }
  return 0.5 * Math.atan2(2 * sxy, sxx - syy);
}

/** The smallest angle between two axes (directions modulo π), in degrees. */
function axisGap(a: number, b: number): number {
  const d = Math.abs(a - b) % Math.PI;
  return (Math.min(d, Math.PI - d) * 180) / Math.PI;
}

async function showDuo(page: Page): Promise<void> {
  await page.locator('#figure-duo').scrollIntoViewIfNeeded();
  await page.waitForFunction(
    () => (window as unknown as LessonApi).lesson.figures.duo.framesDrawn() > 0,
    undefined,
    { timeout: 30_000 },
  );
  await nextFrames(page, 3);
}

/** The screen direction of singular vector u_i (i from 0) at E, from the page's own projection. */
async function screenAxis(page: Page, i: number): Promise<number> {
  return page.evaluate((i) => {
    const F = (window as unknown as LessonApi).lesson.figures.duo;
    const s = F.state(),
      n = s.theta.length,
      k = s.record.sigma.length;
    const e = [s.frames[16 * n + 12], s.frames[16 * n + 13], s.frames[16 * n + 14]];
    const u = [s.record.U[i], s.record.U[k + i]];
    const a = F.toScreen(e)!,
      b = F.toScreen([e[0] + 0.1 * u[0], e[1] + 0.1 * u[1], e[2]])!;
    return Math.atan2(b.y - a.y, b.x - a.x);
  }, i);
}

describe.skipIf(!baseURL)('lesson 7.5: forces and manipulability', () => {
  it('the first figure draws the green manipulability ellipse and the blue force ellipse, along u₁ and u₂; the blue one stretches as the arm straightens', async () => {
    await withPage(`${baseURL}lessons/${SLUG}.html`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await openLesson(page, SLUG);
      await showDuo(page);
      // the force ellipse's module loads with the figure: wait for its first blue pixels
      let img = await canvasImage(page, '#figure-duo canvas');
      for (let i = 0; i < 50 && pixelsOf(img, LESSON_COLORS.force).length === 0; i++) {
        await nextFrames(page, 5);
        img = await canvasImage(page, '#figure-duo canvas');
      }
      img = await canvasImage(page, '#figure-duo canvas', 'lesson-forces-duo-1366');
      const green = pixelsOf(img, LESSON_COLORS.ellipsoid),
        blue = pixelsOf(img, LESSON_COLORS.force);
      expect(green.length, 'green outline pixels').toBeGreaterThan(300);
      expect(blue.length, 'blue outline pixels').toBeGreaterThan(300);
      // at the start pose σ₁ = 1.61, σ₂ = 0.37: green long along u₁, blue long along u₂
      expect(axisGap(principalAngle(green), await screenAxis(page, 0))).toBeLessThan(4);
      expect(axisGap(principalAngle(blue), await screenAxis(page, 1))).toBeLessThan(4);
      await screenshot(page, 'lesson-forces-1366');

      // nearly straight (θ₂ = 0.1 rad: 1/σ₂ = 26): the blue ellipse runs along the arm, far longer
      await page.evaluate(() =>
        (window as unknown as LessonApi).lesson.figures.duo.setTheta([0.5, 0.1]),
      );
      await nextFrames(page, 3);
      const straight = await canvasImage(page, '#figure-duo canvas', 'lesson-forces-duo-straight');
      const blue2 = pixelsOf(straight, LESSON_COLORS.force);
      expect(blue2.length, 'blue pixels, nearly straight').toBeGreaterThan(1.5 * blue.length);
      expect(axisGap(principalAngle(blue2), await screenAxis(page, 1))).toBeLessThan(4);
      expect(pixelsOf(straight, LESSON_COLORS.ellipsoid).length).toBeGreaterThan(100);
    });
  });

  it('looks right on a phone and on a projector, and axe finds nothing serious in either mode', async () => {
    await withPage(`${baseURL}lessons/${SLUG}.html`, async ({ page }) => {
      await page.setViewportSize({ width: 390, height: 844 });
      await openLesson(page, SLUG);
      await showDuo(page);
      await nextFrames(page, 10);
      await screenshot(page, 'lesson-forces-390');
      expect(await axeSerious(page)).toEqual([]);
    });
    await withPage(`${baseURL}lessons/${SLUG}.html?projector`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await openLesson(page, SLUG);
      await showDuo(page);
      await nextFrames(page, 10);
      const img = await canvasImage(page, '#figure-duo canvas', 'lesson-forces-duo-projector');
      expect(pixelsOf(img, LESSON_COLORS.force).length).toBeGreaterThan(300);
      await screenshot(page, 'lesson-forces-projector');
      expect(await axeSerious(page)).toEqual([]);
    });
  });

  it('the climbing figure: w from 1.04 to 1.441 in 36 iterations, and the line under it names the task', async () => {
    await withPage(`${baseURL}lessons/${SLUG}.html`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await openLesson(page, SLUG);
      const fig = page.locator('#figure-climb');
      await fig.scrollIntoViewIfNeeded();
      await page.waitForFunction(
        () => (window as unknown as LessonApi).lesson.figures.climb.framesDrawn() > 0,
        undefined,
        { timeout: 30_000 },
      );
      await expect
        .poll(() => fig.textContent())
        .toContain('toward a larger manipulability w = σ₁⋯σₘ, with k = 1');
      const w = () =>
        page.evaluate(() => {
          const s = (window as unknown as LessonApi).lesson.figures.climb.state();
          return {
            w: Array.from(s.record.sigma).reduce((a, b) => a * b, 1),
            iterations: s.iterations,
            status: s.status,
          };
        });
      expect((await w()).w.toFixed(2)).toBe('1.04');
      await page.evaluate(() => (window as unknown as LessonApi).lesson.figures.climb.run('solve'));
      await expect.poll(async () => (await w()).status, { timeout: 30_000 }).toBe('converged');
      const end = await w();
      expect(end.iterations).toBe(36);
      expect(end.w.toFixed(3)).toBe('1.441');
      await nextFrames(page, 5);
      await fig.screenshot({ path: 'screenshots/lesson-forces-climb.png' });
    });
  });
});

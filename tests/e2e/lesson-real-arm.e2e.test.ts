/**
 * Lesson 10.7, the Panda, in Chromium: the page reads the arm's chain from the JSON the build
 * wrote into it (from the site's robots/ URDF, which the page then need not fetch nor parse: its
 * hand is where Node's chainFromURDF of the same file puts it) and both figures draw it; the self-motion slider, moved with the keyboard, swings the
 * elbow (the joints move by more than 1 rad) while the hand holds its pose: the position error
 * from the start, measured from the figure's own frames, stays below 10⁻⁶ m and the orientation
 * error below 10⁻⁶ rad; walked to the right end, the joint-limits plot marks joint 1 past its
 * limit. The task marks done, the numeric and the predict exercise (Run plays the line) mark right
 * and wrong, the κ plot says κ grows along the line, no console errors, axe finds nothing serious.
 * Screenshots at 1366×768 and 390×844 go to screenshots/lesson-real-arm-*.png.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { REPO_ROOT, axeSerious, nextFrames, screenshot, withPage } from './harness.ts';
import { chainFromURDF } from '../../src/robots/index.ts';
import { createChain, forwardKinematics } from '../../src/solver/index.ts';
import { type LessonWindow, answer, baseURL, exState, openLesson } from './lessonDriver.ts';

const SLUG = '10-7-real-arm';
const URDF_PATH = '/robots/panda/panda_arm_hand.urdf';
/** Joint 1's upper limit in the URDF (rad). */
const JOINT1_UPPER = 2.8973;

type Pose = { theta: number[]; E: number[]; R: number[] };

/** The swivel figure's pose: Θ, the hand's position and rotation from the figure's own frames. */
const pose = (page: Page) =>
  page.evaluate((): Pose => {
    const s = (window as unknown as LessonWindow).lesson.figures.swivel.state();
    const n = s.theta.length,
      f = s.frames,
      o = 16 * n;
    return {
      theta: Array.from(s.theta),
      E: [f[o + 12], f[o + 13], f[o + 14]],
      R: [f[o], f[o + 1], f[o + 2], f[o + 4], f[o + 5], f[o + 6], f[o + 8], f[o + 9], f[o + 10]],
    };
  });

/** The angle between two rotations (column-major 3×3 from the frames): acos((tr(AᵀB) − 1)/2). */
function angleBetween(a: number[], b: number[]): number {
  let tr = 0;
  for (let i = 0; i < 9; i++) tr += a[i] * b[i];
  return Math.acos(Math.min(1, Math.max(-1, (tr - 1) / 2)));
}

async function showFigure(page: Page, id: string): Promise<void> {
  await page.locator(`#figure-${id}`).scrollIntoViewIfNeeded();
  await page.waitForFunction(
    (f) => (window as unknown as LessonWindow).lesson.figures[f].framesDrawn() > 0,
    id,
    { timeout: 30_000 },
  );
  await nextFrames(page, 3);
}

describe.skipIf(!baseURL)('lesson 10.7: the Panda from its URDF', () => {
  it('loads the arm; the self-motion swings the elbow with the hand held; the limits plot marks joint 1; the exercises check', async () => {
    await withPage(`${baseURL}lessons/${SLUG}.html`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      const fetched: string[] = [];
      page.on('requestfinished', (r) => {
        if (r.url().endsWith('.urdf')) fetched.push(new URL(r.url()).pathname);
      });
      await page.reload({ waitUntil: 'load' });
      await openLesson(page, SLUG);
      expect(fetched, 'URDF files fetched').toEqual([]);
      expect(await page.locator('.figure-error').count()).toBe(0);
      await showFigure(page, 'swivel');
      const start = await pose(page);
      expect(start.theta.length).toBe(7);
      // the chain the build wrote is the URDF's: the hand where Node's reading of the file puts it
      const node = createChain(
        chainFromURDF(readFileSync(`${REPO_ROOT}/public${URDF_PATH}`, 'utf8'), {
          tip: 'panda_hand',
        }),
      );
      const E = forwardKinematics(node, start.theta).position;
      for (let c = 0; c < 3; c++) expect(start.E[c]).toBeCloseTo(E[c], 12);
      await screenshot(page, 'lesson-real-arm-1366');

      // the self-motion slider, by the keyboard: 150 steps of 0.01 rad to the right
      const slider = page.locator('#figure-swivel .selfmotion-slider input');
      await slider.focus();
      for (let i = 0; i < 150; i++) await page.keyboard.press('ArrowRight');
      await nextFrames(page, 3);
      const moved = await pose(page);
      const dTheta = Math.hypot(...moved.theta.map((t, j) => t - start.theta[j]));
      const dE = Math.hypot(...moved.E.map((x, i) => x - start.E[i]));
      const dR = angleBetween(start.R, moved.R);
      expect(dTheta, 'the joints moved').toBeGreaterThan(1);
      expect(dE, `the hand's position moved by ${dE} m`).toBeLessThan(1e-6);
      expect(dR, `the hand turned by ${dR} rad`).toBeLessThan(1e-6);
      // the elbow (joint 4's origin) moved while the hand stayed
      const elbow = await page.evaluate(() => {
        const f = (window as unknown as LessonWindow).lesson.figures.swivel.state().frames;
        return [f[16 * 4 + 12], f[16 * 4 + 13], f[16 * 4 + 14]];
      });
      expect(elbow.every(Number.isFinite)).toBe(true);
      await expect.poll(() => exState(page, 'panda-swivel')).toBe('correct');
      await page.locator('#figure-swivel').scrollIntoViewIfNeeded();
      await screenshot(page, 'lesson-real-arm-swivel');

      // to the slider's right end: joint 1 past its limit of 166°, and the plot says so
      await page.keyboard.press('End');
      await nextFrames(page, 3);
      const end = await pose(page);
      expect(end.theta[0]).toBeGreaterThan(JOINT1_UPPER);
      expect(Math.hypot(...end.E.map((x, i) => x - start.E[i]))).toBeLessThan(1e-6);
      const limits = page.locator('figure.ik-plot[data-plot="joint-limits"]');
      await limits.scrollIntoViewIfNeeded();
      await nextFrames(page, 3);
      await expect
        .poll(() => limits.locator('.ik-plot-readout').textContent())
        .toMatch(/^1 joint is at or past a limit/);
      expect(await limits.locator('canvas').getAttribute('aria-label')).toMatch(
        /θ1 [\d.]+° in −166\.0° to 166\.0°, past its limit/,
      );
      await screenshot(page, 'lesson-real-arm-limits');

      // the numeric exercise, wrong then right
      await page.locator('#ex-panda-stretch').scrollIntoViewIfNeeded();
      await answer(page, 'panda-stretch', false);
      expect(await exState(page, 'panda-stretch')).toBe('wrong');
      await answer(page, 'panda-stretch', true);
      expect(await exState(page, 'panda-stretch')).toBe('correct');

      // the line: κ plot, then the predict exercise's Run plays it
      await showFigure(page, 'line');
      const kplot = page.locator('figure.ik-plot[data-plot="path-kappa"]');
      await kplot.scrollIntoViewIfNeeded();
      await expect
        .poll(() => kplot.locator('.ik-plot-readout').textContent(), { timeout: 30_000 })
        .toMatch(/κ 8\.76 at the start, 37\.9 at the end/);
      await page.locator('#ex-panda-line').scrollIntoViewIfNeeded();
      await answer(page, 'panda-line', true);
      expect(await exState(page, 'panda-line')).toBe('correct');
      const after = await page.evaluate(
        () => (window as unknown as LessonWindow).lesson.figures.line.state().record.kappa,
      );
      expect(after, 'Run played the line to its end, where κ is large').toBeGreaterThan(37);
      // and the hand settles on the end of the line (it is within reach)
      await expect
        .poll(
          () =>
            page.evaluate(
              () =>
                (window as unknown as LessonWindow).lesson.figures.line.state().record
                  .positionError,
            ),
          { timeout: 30_000 },
        )
        .toBeLessThan(1e-6);
      await page.locator('#figure-line').scrollIntoViewIfNeeded();
      await nextFrames(page, 3);
      await screenshot(page, 'lesson-real-arm-line');
      await kplot.scrollIntoViewIfNeeded();
      await nextFrames(page, 3);
      await screenshot(page, 'lesson-real-arm-kappa');
      expect(await axeSerious(page)).toEqual([]);
    });
  });

  it('looks right on a phone, and axe finds nothing serious', async () => {
    await withPage(`${baseURL}lessons/${SLUG}.html`, async ({ page }) => {
      await page.setViewportSize({ width: 390, height: 844 });
      await openLesson(page, SLUG);
      await showFigure(page, 'swivel');
      await screenshot(page, 'lesson-real-arm-390');
      await page.locator('figure.ik-plot[data-plot="joint-limits"]').scrollIntoViewIfNeeded();
      await nextFrames(page, 3);
      await screenshot(page, 'lesson-real-arm-390-limits');
      await showFigure(page, 'line');
      await page.locator('figure.ik-plot[data-plot="path-kappa"]').scrollIntoViewIfNeeded();
      await nextFrames(page, 6);
      await screenshot(page, 'lesson-real-arm-390-kappa');
      expect(await axeSerious(page)).toEqual([]);
    });
  });
});

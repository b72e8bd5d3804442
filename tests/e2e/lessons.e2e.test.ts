/**
 * The lessons in Chromium, from the built site, beyond their exercises (lessons-exercises-1 and
 * -2 mark every exercise of every lesson): their order and make-up, the index and the menus,
 * Play in lesson 12, "Open in the playground", the keyboard, reduced motion, the teacher view
 * and a phone's width.
 */
import { describe, expect, it } from 'vitest';
import { canvasImage, nextFrames, pixelStats, screenshot, withPage } from './harness.ts';
import { waitForIk } from './ik-contract.ts';
import {
  type LessonWindow,
  answer,
  baseURL,
  exState,
  lessons,
  openLesson,
} from './lessonDriver.ts';

describe.skipIf(!baseURL)('lessons', () => {
  it('there are at least ten lessons, in lecture order (the lecture’s eight, then redundancy, orientation, …), each with a figure and two exercises', () => {
    expect(lessons.length).toBeGreaterThanOrEqual(10);
    // listed by order, strictly increasing (any numbers: order 4.5 slots a lesson between 4 and 5)
    const orders = lessons.map((l) => l.meta.order);
    orders.slice(1).forEach((o, i) => expect(o, lessons[i + 1].slug).toBeGreaterThan(orders[i]));
    const at = (slug: string) => lessons.findIndex((l) => l.slug === slug);
    expect(at('09-redundancy')).toBe(at('08-damped-least-squares') + 1);
    expect(at('10-orientation')).toBe(at('09-redundancy') + 1);
    for (const l of lessons) {
      expect(l.figures.length, l.slug).toBeGreaterThanOrEqual(1);
      expect(l.exercises.length, l.slug).toBeGreaterThanOrEqual(2);
      expect(l.body, l.slug).toContain('ik-formula');
    }
    // exercises that test understanding: a predict-then-run or a scene task in every lesson, and
    // at least 35 % of all of them
    const kinds = lessons.map((l) =>
      [...l.body.matchAll(/class="ik-exercise"[^>]*data-kind="([a-z]+)"/g)].map((m) => m[1]),
    );
    lessons.forEach((l, i) =>
      expect(
        kinds[i].some((k) => k === 'predict' || k === 'task'),
        `${l.slug} has a predict or task exercise`,
      ).toBe(true),
    );
    const all = kinds.flat(),
      active = all.filter((k) => k === 'predict' || k === 'task').length;
    expect(active / all.length).toBeGreaterThanOrEqual(0.35);
  });

  it('the index lists every lesson, links the playground, and the playground links the index', async () => {
    await withPage(`${baseURL}lessons/index.html`, async ({ page }) => {
      await openLesson(page, 'index');
      const hrefs = await page
        .locator('.lesson-card a')
        .evaluateAll((as) => as.map((a) => a.getAttribute('href')));
      expect(hrefs).toEqual(lessons.map((l) => `./${l.slug}.html`));
      await screenshot(page, 'lessons-index');
      await page.locator('.site-header a', { hasText: 'Playground' }).click();
      await page.waitForURL(/\/index\.html$/);
      // the playground's Lessons menu lists every lesson, in order, the index, and the character page
      await page.locator('.lessons-menu summary').click();
      const menu = await page
        .locator('.lessons-menu li a')
        .evaluateAll((as) => as.map((a) => a.getAttribute('href')));
      expect(menu).toEqual([
        ...lessons.map((l) => `lessons/${l.slug}.html`),
        'lessons/index.html',
        'character.html',
      ]);
      await page.locator('.lessons-menu li.all a').first().click();
      await page.waitForURL(/lessons\/index\.html$/);
    });
  });

  it('lesson 12: Play in-betweens the same keys three ways, and each trail is drawn to the last key', async () => {
    await withPage(`${baseURL}lessons/12-posing-luxo.html`, async ({ page }) => {
      await openLesson(page, '12-posing-luxo');
      for (const id of ['lin', 'cr', 'ik', 'sway']) {
        await page.locator(`#figure-${id}`).scrollIntoViewIfNeeded();
        await page.waitForFunction(
          (f) => (window as unknown as LessonWindow).lesson.figures[f].framesDrawn() > 0,
          id,
          { timeout: 30_000 },
        );
        await nextFrames(page, 2);
        const before = pixelStats(await canvasImage(page, `#figure-${id} canvas`)).fraction;
        await page.locator(`#figure-${id} .figure-play`).click();
        // 24 frames a second: the in-betweens take one or two seconds
        await page.waitForFunction(
          (f) => {
            const F = (window as unknown as LessonWindow).lesson.figures[f];
            const t = F.state().theta,
              key = [
                [0, 0.5, 0.3, -0.3],
                [0, 0.5, 0, 0],
              ][f === 'sway' ? 1 : 0];
            return key.every((v, j) => Math.abs(t[j] - v) < 1e-9);
          },
          id,
          { timeout: 20_000 },
        );
        await nextFrames(page, 3);
        const after = pixelStats(
          await canvasImage(page, `#figure-${id} canvas`, `lesson-12-posing-luxo-played-${id}`),
        ).fraction;
        expect(after, `figure ${id}: the trail adds ink`).toBeGreaterThan(before);
      }
    });
  });

  it('"Open in the playground" carries a figure\'s chain, pose, goal, method, λ and safeguards to the playground', async () => {
    const l = lessons.find((x) => x.figures.length > 0)!;
    const id = l.figures[0];
    await withPage(`${baseURL}lessons/${l.slug}.html`, async ({ page }) => {
      await openLesson(page, l.slug);
      const theta = [0.3, -0.8];
      const n = await page.evaluate(
        (f) => (window as unknown as LessonWindow).lesson.figures[f].state().theta.length,
        id,
      );
      const t = Array.from({ length: n }, (_, j) => theta[j % 2]);
      await page.evaluate(
        ({ f, t: th }) => (window as unknown as LessonWindow).lesson.figures[f].setTheta(th),
        { f: id, t },
      );
      const preset = await page.locator(`#figure-${id}`).getAttribute('data-opt-preset');
      const fig = await page.evaluate((f) => {
        const st = (window as unknown as LessonWindow).lesson.figures[f].state() as unknown as {
          method: string;
          lambda: number;
          safeguards: string[];
        };
        return { method: st.method, lambda: st.lambda, safeguards: [...st.safeguards] };
      }, id);
      const link = page.locator(`#figure-${id} a.figure-open`);
      await link.click();
      await waitForIk(page);
      const got = await page.evaluate(() =>
        (window as unknown as { ik: { theta(): number[] } }).ik.theta(),
      );
      // the playground starts from θ and then iterates toward the goal: compare the URL it was given
      expect(new URL(page.url()).searchParams.get('theta')!.split(',').map(Number)).toEqual(t);
      expect(got.length).toBe(n);
      expect(
        await page.evaluate(() => (window as unknown as { ik: { preset: string } }).ik.preset),
      ).toBe(preset);
      const pg = await page.evaluate(() =>
        (
          window as unknown as {
            ik: { state(): { method: string; lambdaMax: number; safeguards: string[] } };
          }
        ).ik.state(),
      );
      expect({ method: pg.method, lambda: pg.lambdaMax, safeguards: pg.safeguards }).toEqual(fig);
      expect(
        await page.locator('#notice').isVisible(),
        'the playground took the state without a fallback notice',
      ).toBe(false);
    });
  });

  it('keyboard only: Tab reaches a figure, arrows move its goal, and a joint slider moves its joint', async () => {
    await withPage(`${baseURL}lessons/02-forward-kinematics.html`, async ({ page }) => {
      await openLesson(page, '02-forward-kinematics');
      const fig = Object.keys(
        await page.evaluate(() => (window as unknown as LessonWindow).lesson.figures),
      )[0];
      // Tab until a joint slider of the figure has the focus
      let onSlider = false;
      for (let i = 0; i < 80 && !onSlider; i++) {
        await page.keyboard.press('Tab');
        onSlider = await page.evaluate(() => !!document.activeElement?.closest('.figure-sliders'));
      }
      expect(onSlider, 'Tab reaches a joint slider').toBe(true);
      // the first press lands the slider on its 0.1° grid (the start pose need not be on it)
      await page.keyboard.press('ArrowRight');
      const t0 = await page.evaluate(
        (f) => Array.from((window as unknown as LessonWindow).lesson.figures[f].state().theta),
        fig,
      );
      for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
      const t1 = await page.evaluate(
        (f) => Array.from((window as unknown as LessonWindow).lesson.figures[f].state().theta),
        fig,
      );
      // ten steps of 0.1° on the first joint, exactly
      expect(t1[0] - t0[0]).toBeCloseTo((10 * 0.1 * Math.PI) / 180, 9);
      expect(t1[1]).toBe(t0[1]);
    });
    await withPage(`${baseURL}lessons/03-two-link-arm.html`, async ({ page }) => {
      await openLesson(page, '03-two-link-arm');
      await page.locator('#figure-arm').scrollIntoViewIfNeeded();
      await page.waitForFunction(
        () => (window as unknown as LessonWindow).lesson.figures.arm.framesDrawn() > 0,
        null,
        { timeout: 30_000 },
      );
      let onCanvas = false;
      for (let i = 0; i < 80 && !onCanvas; i++) {
        await page.keyboard.press('Tab');
        onCanvas = await page.evaluate(
          () =>
            document.activeElement?.tagName === 'CANVAS' &&
            !!document.activeElement.closest('#figure-arm'),
        );
      }
      expect(onCanvas, 'Tab reaches the figure').toBe(true);
      const g0 = await page.evaluate(() =>
        Array.from((window as unknown as LessonWindow).lesson.figures.arm.state().goal!),
      );
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowLeft');
      const g1 = await page.evaluate(() =>
        Array.from((window as unknown as LessonWindow).lesson.figures.arm.state().goal!),
      );
      expect(g1[0]).toBeLessThan(g0[0] - 0.01);
      await screenshot(page, 'lesson-keyboard-focus');
    });
  });

  it('a wrong prediction run in real time is marked wrong, and can be predicted again', async () => {
    // the exercise files give their wrong answers with reduced motion (Run ends at once); here
    // one is given as a student gives it, the figure playing its path in real time
    await withPage(`${baseURL}lessons/01-keyframes.html`, async ({ page }) => {
      await openLesson(page, '01-keyframes');
      expect(
        await page.evaluate(
          () => (window as unknown as { lesson: { reducedMotion: boolean } }).lesson.reducedMotion,
        ),
      ).toBe(false);
      await page.locator('#ex-lerp-path').scrollIntoViewIfNeeded();
      await answer(page, 'lerp-path', false);
      expect(await exState(page, 'lerp-path')).toBe('wrong');
      expect(await page.locator('#ex-lerp-path .ex-feedback').textContent()).not.toBe('');
      expect(await page.locator('#ex-lerp-path .ex-again').isVisible()).toBe(true);
    });
  });

  it('with reduced motion, Play and the sweeps show their end at once', async () => {
    await withPage(`${baseURL}lessons/08-damped-least-squares.html`, async ({ page }) => {
      await page.emulateMedia({ reducedMotion: 'reduce' });
      await page.reload({ waitUntil: 'load' });
      await openLesson(page, '08-damped-least-squares');
      expect(
        await page.evaluate(
          () => (window as unknown as { lesson: { reducedMotion: boolean } }).lesson.reducedMotion,
        ),
      ).toBe(true);
      // the whole path is played before the promise resolves, without waiting for frames
      const frames = await page.evaluate(async () => {
        const F = (window as unknown as LessonWindow).lesson.figures.side;
        const before = F.framesDrawn();
        await F.run('play');
        return F.framesDrawn() - before;
      });
      expect(frames).toBeLessThanOrEqual(1);
    });
  });

  it('the teacher view shows an answer for every exercise; ?teacher=0 shows none (issue 24)', async () => {
    const l = lessons[2] ?? lessons[0];
    await withPage(`${baseURL}lessons/${l.slug}.html?teacher`, async ({ page, open }) => {
      await openLesson(page, l.slug);
      expect(await page.locator('.teacher-badge').isVisible()).toBe(true);
      expect(await page.locator('.ex-answer').count()).toBe(l.exercises.length);
      for (const t of await page.locator('.ex-answer').allTextContents())
        expect(t.length).toBeGreaterThan(10);
      await screenshot(page, `lesson-${l.slug}-teacher`);
      // ?teacher=0 is off, as ?projector=0 is (only the parameter's presence was checked)
      const off = await open(`${baseURL}lessons/${l.slug}.html?teacher=0`);
      await openLesson(off, l.slug);
      expect(await off.locator('.teacher-badge').isVisible()).toBe(false);
      expect(await off.locator('.ex-answer').count()).toBe(0);
    });
  });

  it('on a phone, a lesson fits the width and its figure still draws', async () => {
    const l = lessons[3] ?? lessons[0];
    await withPage(`${baseURL}lessons/${l.slug}.html`, async ({ page }) => {
      await page.setViewportSize({ width: 390, height: 800 });
      await openLesson(page, l.slug);
      const overflow = await page.evaluate(
        () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
      );
      expect(overflow).toBeLessThanOrEqual(1);
      const id = l.figures[0];
      await page.locator(`#figure-${id}`).scrollIntoViewIfNeeded();
      await page.waitForFunction(
        (f) => (window as unknown as LessonWindow).lesson.figures[f].framesDrawn() > 0,
        id,
        { timeout: 30_000 },
      );
      await screenshot(page, `lesson-${l.slug}-phone`);
    });
  });
});

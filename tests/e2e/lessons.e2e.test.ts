/**
 * Every lesson, in Chromium, from the built site: no console errors and no KaTeX error markup;
 * every figure and plot draws non-blank pixels; every exercise marks a right answer right and a
 * wrong one wrong (the answers are read from the page, as the teacher view shows them); every
 * scene task is detected when it is met, and not before; progress survives a reload and resets.
 * A full-page screenshot of each lesson goes to screenshots/lesson-<name>.png.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { compileLessons } from '../../build/lessons/site.ts';
import { REPO_ROOT, canvasImage, nextFrames, pixelStats, screenshot, withPage } from './harness.ts';
import { waitForIk } from './ik-contract.ts';
import { type AnswerKey, unsealAnswerKey } from '../../src/model/lesson/answerKey.ts';
import { parseNumberOption } from '../../src/model/lesson/numberOption.ts';

const baseURL = inject('e2eBaseURL');
const lessons = compileLessons(`${REPO_ROOT}/lessons`, REPO_ROOT);

interface FigureApi {
  state(): {
    theta: Float64Array;
    frames: Float64Array;
    record: { kappa: number; positionError: number };
    goal: Float64Array | null;
  };
  setGoal(g: number[]): void;
  setTheta(t: number[]): void;
  setLambda(l: number): void;
  keysSet(): number[][];
  toScreen(p: number[]): { x: number; y: number } | null;
  run(a: string): Promise<void>;
  status(): string;
  framesDrawn(): number;
}
interface LessonWindow {
  lesson: {
    ready: Promise<boolean>;
    figures: Record<string, FigureApi>;
    exercises(): { id: string; kind: string; state: string }[];
    plots(): string[];
  };
}

async function openLesson(page: Page, slug: string): Promise<void> {
  await page.waitForFunction(() => !!(window as unknown as LessonWindow).lesson, null, {
    timeout: 30_000,
  });
  await page.evaluate(() => (window as unknown as LessonWindow).lesson.ready);
  void slug;
}

/** An exercise's answer key, unsealed from its data-key as the page does (the markup holds no plain answer). */
async function keyOf(page: Page, id: string): Promise<AnswerKey> {
  const sealed = await page.locator(`#ex-${id}`).getAttribute('data-key');
  expect(sealed, `${id}: the exercise has a sealed answer key`).toBeTruthy();
  return unsealAnswerKey(sealed!, id);
}

const exState = (page: Page, id: string) => page.locator(`#ex-${id}`).getAttribute('data-state');

/** Answer a numeric or choice exercise through the page, rightly or wrongly. */
async function answer(page: Page, id: string, right: boolean): Promise<void> {
  const ex = page.locator(`#ex-${id}`);
  const kind = await ex.getAttribute('data-kind');
  const input = ex.locator('.ex-numeric input');
  if (await input.count()) {
    const a = parseNumberOption((await keyOf(page, id)).answer!);
    const tol = Number(
      (await ex.getAttribute('data-opt-tol')) ?? Math.max(1e-9, 0.005 * Math.abs(a)),
    );
    await input.fill(right ? String(a) : String(a + 100 * tol + 1));
  } else {
    const choices = ex.locator('.ex-choice input');
    const n = await choices.count();
    const rightOnes = (await keyOf(page, id)).correct ?? [];
    let picked = false;
    for (let i = 0; i < n; i++) {
      const c = choices.nth(i);
      const correct = rightOnes.includes(Number(await c.getAttribute('value')));
      const type = await c.getAttribute('type');
      if (right ? correct : !correct && !picked) {
        await c.check();
        picked = type === 'radio' || !right;
      } else if (type === 'checkbox') await c.uncheck();
    }
  }
  if (kind === 'predict') {
    await ex.locator('.ex-lock').click();
    await ex.locator('.ex-run').click();
    await page.waitForFunction(
      (i) => {
        const s = document.querySelector(`#ex-${i}`)?.getAttribute('data-state');
        return s === 'correct' || s === 'wrong';
      },
      id,
      { timeout: 30_000 },
    );
  } else {
    await ex.locator('.ex-check').click();
  }
}

/** Reset the lesson's answers: the button asks for a second press. */
async function resetLesson(page: Page): Promise<void> {
  const b = page.locator('.progress-reset');
  await b.click();
  expect(await b.textContent()).toContain('Press again');
  await b.click();
}

/** Drive a figure so that a task's check holds; returns a description of what was done. */
async function meetTask(page: Page, id: string): Promise<string> {
  const ex = page.locator(`#ex-${id}`);
  const fig = (await ex.getAttribute('data-opt-figure'))!;
  const check = (await ex.getAttribute('data-opt-check'))!;
  const done = () => exState(page, id).then((s) => s === 'correct');
  const call = (code: string) =>
    page.evaluate(
      ({ fig: f, code: c }) => {
        const F = (window as unknown as LessonWindow).lesson.figures[f];
        return new Function('F', `return (async () => { ${c} })()`)(F);
      },
      { fig, code },
    );
  switch (check) {
    case 'kappa-above':
    case 'sigma-min-below':
      // every hinge at 0 straightens a chain built the lecture's way: a singular pose
      await call('F.setTheta(Array.from(F.state().theta, () => 0));');
      break;
    case 'error-below':
      await call(
        'const s = F.state(), n = s.theta.length, f = s.frames; F.setTheta(Array.from(s.theta)); if (s.goal) { await F.run("solve"); }',
      );
      break;
    case 'unreachable':
      await call(
        'const s = F.state(), n = s.theta.length; const e = [s.frames[16*n+12], s.frames[16*n+13], s.frames[16*n+14]]; const r = Math.hypot(...e) || 1; F.setGoal(e.map((v) => v / r * 10)); await F.run("solve");',
      );
      break;
    case 'self-motion': {
      // the figure's self-motion slider, moved as a student drags it: in steps of its grid
      const value = Number(await ex.getAttribute('data-opt-value'));
      const slider = page.locator(`#figure-${fig} .selfmotion-slider input`);
      await slider.focus();
      for (let i = 0; i < Math.ceil(value / 0.01) + 10 && !(await done()); i++)
        await page.keyboard.press('ArrowRight');
      break;
    }
    case 'keys-set': {
      // as a student does it: drag the goal with the mouse to a new place, let the IK pose the
      // lamp, press Set key; again, until enough keys count
      const value = Number(await ex.getAttribute('data-opt-value'));
      const figure = page.locator(`#figure-${fig}`);
      await figure.scrollIntoViewIfNeeded();
      await page.waitForFunction(
        (f) => (window as unknown as LessonWindow).lesson.figures[f].framesDrawn() > 0,
        fig,
        { timeout: 30_000 },
      );
      const api = <T>(code: string, arg?: unknown) =>
        page.evaluate(
          ({ f, c, a }) =>
            new Function('F', 'a', c)((window as unknown as LessonWindow).lesson.figures[f], a),
          { f: fig, c: code, a: arg },
        ) as Promise<T>;
      // the shade's new places: up and back over the base, up in front, low in front (the lamp's x–z plane)
      const targets = [
        [0.15, 0, 0.9],
        [0.62, 0, 0.62],
        [0.35, 0, 0.3],
        [0.45, 0, 0.85],
      ];
      for (let i = 0; i < targets.length && !(await done()); i++) {
        const goal = await api<number[]>('return Array.from(F.state().goal)');
        const from = (await api<{ x: number; y: number } | null>('return F.toScreen(a)', goal))!;
        const to = (await api<{ x: number; y: number } | null>(
          'return F.toScreen(a)',
          targets[i],
        ))!;
        expect(from, 'the figure has a scene to drag in').not.toBeNull();
        await page.mouse.move(from.x, from.y);
        await page.mouse.down();
        await page.mouse.move(to.x, to.y, { steps: 12 });
        await page.mouse.up();
        const moved = await api<number[]>('return Array.from(F.state().goal)');
        expect(
          Math.hypot(...moved.map((v, c) => v - goal[c])),
          `drag ${i + 1} moved the goal`,
        ).toBeGreaterThan(0.1);
        // the IK poses the lamp (live), then Set key
        await page.waitForFunction(
          (f) => {
            const F = (window as unknown as LessonWindow).lesson.figures[f];
            return F.status() !== 'running' || F.state().record.positionError < 1e-4;
          },
          fig,
          { timeout: 20_000 },
        );
        await figure.locator('.figure-setkey').click();
        expect(await figure.locator('.figure-keys').textContent()).toBe(
          `${i + 1} key${i ? 's' : ''} set`,
        );
      }
      expect((await api<number[][]>('return F.keysSet()')).length).toBeGreaterThanOrEqual(value);
      // and the keys play: the in-betweens end on the last key set
      await api<void>('return F.run("play")');
      const last = await api<number[][]>('return F.keysSet()');
      const theta = await api<number[]>('return Array.from(F.state().theta)');
      theta.forEach((t, j) => expect(t).toBeCloseTo(last[last.length - 1][j], 6));
      break;
    }
    case 'lambda-path':
      for (const l of [0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 1]) {
        await call(`F.setLambda(${l});`);
        await nextFrames(page, 2);
        if (await done()) return `λ = ${l}`;
      }
      break;
    default:
      throw new Error(`the test does not know how to meet check=${check}`);
  }
  await page.waitForFunction(
    (i) => document.querySelector(`#ex-${i}`)?.getAttribute('data-state') === 'correct',
    id,
    { timeout: 20_000 },
  );
  return check;
}

describe.skipIf(!baseURL)('lessons', () => {
  it('there are at least ten lessons, in lecture order (the lecture’s eight, then redundancy, orientation, …), each with a figure and two exercises', () => {
    expect(lessons.length).toBeGreaterThanOrEqual(10);
    expect(lessons.map((l) => l.meta.order)).toEqual(lessons.map((_, i) => i + 1));
    expect(lessons.slice(8, 10).map((l) => l.slug)).toEqual(['09-redundancy', '10-orientation']);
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

  for (const l of lessons) {
    it(`lesson ${l.meta.order} (${l.slug}): renders, draws, and marks every exercise`, async () => {
      await withPage(`${baseURL}lessons/${l.slug}.html`, async ({ page }) => {
        await openLesson(page, l.slug);
        expect(await page.locator('.katex-error').count()).toBe(0);
        expect(await page.locator('.katex').count()).toBeGreaterThan(0);
        // figures: each draws when scrolled into view
        for (const id of l.figures) {
          const fig = page.locator(`#figure-${id}`);
          await fig.scrollIntoViewIfNeeded();
          await page.waitForFunction(
            (f) => (window as unknown as LessonWindow).lesson.figures[f].framesDrawn() > 0,
            id,
            { timeout: 30_000 },
          );
          await nextFrames(page, 2);
          const stats = pixelStats(
            await canvasImage(page, `#figure-${id} canvas`, `lesson-${l.slug}-figure-${id}`),
          );
          expect(stats.fraction, `figure ${id} draws the arm`).toBeGreaterThan(0.002);
        }
        // plots: canvases with ink, or tables with numbers
        for (const plot of await page.locator('figure.ik-plot').all()) {
          await plot.scrollIntoViewIfNeeded();
          await nextFrames(page, 3);
          const canvases = plot.locator('canvas');
          if (await canvases.count()) {
            const png = await canvases.first().screenshot();
            const { decodePNG } = await import('./png.ts');
            expect(
              pixelStats(decodePNG(png)).fraction,
              `plot ${await plot.getAttribute('data-plot')}`,
            ).toBeGreaterThan(0.005);
          } else {
            expect(
              await plot.locator('td').count(),
              `plot ${await plot.getAttribute('data-plot')} has a table`,
            ).toBeGreaterThan(3);
          }
        }
        // live formulas show finite numbers
        const live = await page.locator('.ik-formula [data-live]').allTextContents();
        expect(live.length).toBeGreaterThan(0);
        for (const t of live) expect(t).not.toMatch(/NaN|undefined|—/);

        // exercises: first every wrong answer is marked wrong (with feedback), then, after a reset,
        // every right answer right, and every task done once the figure meets it
        const all = await page.evaluate(() =>
          (window as unknown as LessonWindow).lesson.exercises(),
        );
        for (const ex of all) {
          if (ex.kind === 'task') continue;
          const key = await keyOf(page, ex.id);
          const hasWrong =
            (await page.locator(`#ex-${ex.id} .ex-choice input`).count()) >
              (key.correct?.length ?? 0) ||
            (await page.locator(`#ex-${ex.id} .ex-numeric input`).count()) > 0;
          if (!hasWrong) continue;
          await page.locator(`#ex-${ex.id}`).scrollIntoViewIfNeeded();
          await answer(page, ex.id, false);
          expect(await exState(page, ex.id), `${ex.id}: a wrong answer is marked wrong`).toBe(
            'wrong',
          );
          const said = (await page.locator(`#ex-${ex.id} .ex-feedback`).textContent()) ?? '';
          expect(said).not.toBe('');
          // a wrong answer's feedback leads, and never holds the answer (as written, or as the page formats it)
          const a = key.answer;
          if (a !== undefined) {
            for (const form of new Set([a, String(parseNumberOption(a))])) {
              const token = new RegExp(
                `(^|[^0-9.])${form.replace('.', '\\.').replace('-', '[-−]')}(?![0-9]|\\.[0-9])`,
              );
              expect(
                said,
                `${ex.id}: the feedback on a wrong answer gives the answer ${form}`,
              ).not.toMatch(token);
            }
          }
          // a wrong prediction does not lock the exercise: Predict again, from the figure's start
          if (ex.kind === 'predict') {
            const again = page.locator(`#ex-${ex.id} .ex-again`);
            expect(
              await again.isVisible(),
              `${ex.id}: Predict again after a wrong prediction`,
            ).toBe(true);
            await again.click();
            expect(await page.locator(`#ex-${ex.id} .ex-lock`).isEnabled()).toBe(true);
            expect(await page.locator(`#ex-${ex.id} .ex-run`).isDisabled()).toBe(true);
            const inputs = page.locator(
              `#ex-${ex.id} .ex-choice input, #ex-${ex.id} .ex-numeric input`,
            );
            for (let i = 0; i < (await inputs.count()); i++)
              expect(await inputs.nth(i).isEditable(), `${ex.id}: input ${i} editable again`).toBe(
                true,
              );
          }
          // after a second wrong answer the student may ask for it: Show answer
          if (ex.kind === 'numeric' || ex.kind === 'choice') {
            await answer(page, ex.id, false);
            const show = page.locator(`#ex-${ex.id} .ex-show-answer`);
            expect(await show.isVisible(), `${ex.id}: Show answer after two wrong answers`).toBe(
              true,
            );
            await show.click();
            const shown =
              (await page.locator(`#ex-${ex.id} .ex-feedback .ex-shown-answer`).textContent()) ??
              '';
            expect(shown.startsWith('The answer: '), `${ex.id}: ${shown}`).toBe(true);
            if (a !== undefined)
              expect(
                shown
                  .replace(/^The answer: /, '')
                  .split(' ')[0]
                  .replace(/\.$/, ''),
                `${ex.id}: Show answer gives it as the lesson writes it`,
              ).toBe(a);
            expect(
              await exState(page, ex.id),
              `${ex.id}: showing the answer does not mark it done`,
            ).toBe('wrong');
          }
        }
        await resetLesson(page);
        for (const ex of all) {
          await page.locator(`#ex-${ex.id}`).scrollIntoViewIfNeeded();
          if (ex.kind === 'task') {
            expect(
              await exState(page, ex.id),
              `task ${ex.id} is not done before it is met`,
            ).not.toBe('correct');
            await meetTask(page, ex.id);
            expect(await exState(page, ex.id)).toBe('correct');
            continue;
          }
          await answer(page, ex.id, true);
          expect(await exState(page, ex.id), `${ex.id}: the right answer is marked right`).toBe(
            'correct',
          );
          // the feedback repeats the picked options as markup, never as the text of their TeX
          const raw = await page.locator(`#ex-${ex.id} .ex-feedback`).evaluate((f) => {
            const walk = document.createTreeWalker(f, NodeFilter.SHOW_TEXT);
            const out: string[] = [];
            for (let n = walk.nextNode(); n; n = walk.nextNode())
              if (!n.parentElement?.closest('.katex-mathml')) out.push(n.textContent ?? '');
            return out.join('');
          });
          expect(raw, `${ex.id}: feedback text`).not.toMatch(/\\[a-zA-Z]+/);
        }
        const progress = await page.locator('.progress-text').textContent();
        expect(progress).toBe(
          `${l.exercises.length} of ${l.exercises.length} exercises done in this lesson.`,
        );
        await page.evaluate(() => window.scrollTo(0, 0));
        await page.screenshot({
          path: `${REPO_ROOT}/screenshots/lesson-${l.slug}.png`,
          fullPage: true,
          timeout: 60_000,
        });
        // progress is saved, and can be reset
        await page.reload({ waitUntil: 'load' });
        await openLesson(page, l.slug);
        expect(await page.locator('.progress-text').textContent()).toBe(
          `${l.exercises.length} of ${l.exercises.length} exercises done in this lesson.`,
        );
        await resetLesson(page);
        expect(await page.locator('.progress-text').textContent()).toBe(
          `0 of ${l.exercises.length} exercises done in this lesson.`,
        );
      });
      // a whole lesson in software WebGL: lesson 8 (four live figures, every exercise) took 27 s
      // on an idle 2-core machine and over 60 s beside other work; the timeout is for a hang,
      // not a speed test
    }, 180_000);
  }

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

  it('the teacher view shows an answer for every exercise', async () => {
    const l = lessons[2] ?? lessons[0];
    await withPage(`${baseURL}lessons/${l.slug}.html?teacher`, async ({ page }) => {
      await openLesson(page, l.slug);
      expect(await page.locator('.teacher-badge').isVisible()).toBe(true);
      expect(await page.locator('.ex-answer').count()).toBe(l.exercises.length);
      for (const t of await page.locator('.ex-answer').allTextContents())
        expect(t.length).toBeGreaterThan(10);
      await screenshot(page, `lesson-${l.slug}-teacher`);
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

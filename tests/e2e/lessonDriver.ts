/**
 * The lessons' e2e driver: the compiled lessons, the page helpers (open a lesson, read an
 * exercise's sealed answer key, answer rightly or wrongly through the page, meet a scene task,
 * reset), and the test of a whole lesson (exerciseTests), which lessons-exercises-1 and -2 run
 * for lessons 1–7 and 8 on, so that the two halves run side by side.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { type CompiledLesson } from '../../build/lessons/compile.ts';
import { compileLessons } from '../../build/lessons/site.ts';
import { REPO_ROOT, canvasImage, nextFrames, pixelStats, withPage } from './harness.ts';
import { FULL } from '../helpers/budget.ts';
import { type AnswerKey, unsealAnswerKey } from '../../src/model/lesson/answerKey.ts';
import { answerForms, parseNumberOption } from '../../src/model/lesson/numberOption.ts';

export const baseURL = inject('e2eBaseURL');
export const lessons = compileLessons(`${REPO_ROOT}/lessons`, REPO_ROOT);

export interface FigureApi {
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
export interface LessonWindow {
  lesson: {
    ready: Promise<boolean>;
    figures: Record<string, FigureApi>;
    exercises(): { id: string; kind: string; state: string }[];
    plots(): string[];
  };
}

export async function openLesson(page: Page, slug: string): Promise<void> {
  await page.waitForFunction(() => !!(window as unknown as LessonWindow).lesson, null, {
    timeout: 30_000,
  });
  await page.evaluate(() => (window as unknown as LessonWindow).lesson.ready);
  void slug;
}

/** An exercise's answer key, unsealed from its data-key as the page does (the markup holds no plain answer). */
export async function keyOf(page: Page, id: string): Promise<AnswerKey> {
  const sealed = await page.locator(`#ex-${id}`).getAttribute('data-key');
  expect(sealed, `${id}: the exercise has a sealed answer key`).toBeTruthy();
  return unsealAnswerKey(sealed!, id);
}

export const exState = (page: Page, id: string) =>
  page.locator(`#ex-${id}`).getAttribute('data-state');

/** Answer a numeric or choice exercise through the page, rightly or wrongly. */
export async function answer(page: Page, id: string, right: boolean): Promise<void> {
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

/** Load the lesson again with prefers-reduced-motion as given (the page reads it at load). */
export async function reloadWithMotion(
  page: Page,
  slug: string,
  reducedMotion: 'reduce' | 'no-preference',
): Promise<void> {
  await page.emulateMedia({ reducedMotion });
  await page.reload({ waitUntil: 'load' });
  await openLesson(page, slug);
  expect(
    await page.evaluate(
      () => (window as unknown as { lesson: { reducedMotion: boolean } }).lesson.reducedMotion,
    ),
  ).toBe(reducedMotion === 'reduce');
}

/** Reset the lesson's answers: the button asks for a second press. */
export async function resetLesson(page: Page): Promise<void> {
  const b = page.locator('.progress-reset');
  await b.click();
  expect(await b.textContent()).toContain('Press again');
  await b.click();
}

/** Drive a figure so that a task's check holds; returns a description of what was done. */
export async function meetTask(page: Page, id: string): Promise<string> {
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

/**
 * For every lesson that `which` chooses, in Chromium from the built site: no KaTeX error markup;
 * every figure and plot draws non-blank pixels; live formulas show finite numbers; every wrong
 * answer is marked wrong (with feedback that never holds the answer, Predict again, Show answer
 * after two), then every right answer right and every task done once the figure meets it (not
 * before); progress survives a reload and resets. A full-page screenshot of each lesson goes to
 * screenshots/lesson-<name>.png.
 */
export function exerciseTests(which: (l: CompiledLesson) => boolean): void {
  const chosen = lessons.filter(which);
  describe.skipIf(!baseURL)('lessons: every exercise', () => {
    for (const l of chosen) {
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
          // every right answer right, and every task done once the figure meets it. In the default
          // run the wrong answers are given with reduced motion (a predict exercise's Run shows its
          // end at once; the marking is the same), and the right ones as a student sees them, Run
          // playing in real time; under test:full both are given in real time.
          if (!FULL) await reloadWithMotion(page, l.slug, 'reduce');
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
            // numbers as the page formats them: an integer as an integer ("7.0000 is not it", issue 21)
            expect(said, `${ex.id}: "${said}"`).not.toMatch(/(^|[^0-9.])\d+\.0{2,}(?![0-9])/);
            // a wrong answer's feedback leads, and never holds the answer (as written, or as the page formats it)
            const a = key.answer;
            if (a !== undefined) {
              for (const { form, token } of answerForms(a)) {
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
                expect(
                  await inputs.nth(i).isEditable(),
                  `${ex.id}: input ${i} editable again`,
                ).toBe(true);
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
          if (!FULL) await reloadWithMotion(page, l.slug, 'no-preference');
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
  });
}

/**
 * Accessibility in Chromium: axe-core (serious and critical violations) on the playground, on the
 * lessons' index and on every lesson page; the λ slider reached with Tab and moved with the arrow
 * keys (lil-gui hides its input: the slider itself is a focusable role="slider" with a name and
 * aria-valuetext); the status's polite live region, written once per change of status.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { compileLessons } from '../../build/lessons/site.ts';
import {
  REPO_ROOT,
  axeSerious,
  nextFrames,
  screenshot,
  waitForStableCanvas,
  withPage,
} from './harness.ts';
import { waitForIk, type IkWindow } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');
const lessons = compileLessons(`${REPO_ROOT}/lessons`, REPO_ROOT);

async function openLesson(page: Page): Promise<void> {
  await page.waitForFunction(() => !!(window as unknown as { lesson?: unknown }).lesson, null, {
    timeout: 30_000,
  });
  await page.evaluate(
    () => (window as unknown as { lesson: { ready: Promise<unknown> } }).lesson.ready,
  );
}

const lambdaMax = (page: Page) =>
  page.evaluate(() => (window as unknown as IkWindow).ik.state().lambdaMax);

/** Press Tab until the focused element matches `test` (evaluated in the page); the presses it took. */
async function tabTo(page: Page, selector: string, maxPresses = 120): Promise<number> {
  for (let i = 1; i <= maxPresses; i++) {
    await page.keyboard.press('Tab');
    if (await page.evaluate((sel) => !!document.activeElement?.matches(sel), selector)) return i;
  }
  throw new Error(`${selector} was not reached after ${maxPresses} Tab presses`);
}

describe.skipIf(!baseURL)('accessibility', () => {
  it('axe: no serious or critical violations on the playground (also with compare on, and the panel folders open)', async () => {
    await withPage(baseURL, async ({ page }) => {
      await waitForIk(page);
      await waitForStableCanvas(page);
      expect(await axeSerious(page)).toEqual([]);
      await page.evaluate(() => (window as unknown as IkWindow).ik.setCompare('pinv'));
      for (const t of await page.locator('.lil-gui .lil-title, .lil-gui .title').all()) {
        if ((await t.getAttribute('aria-expanded')) === 'false') await t.click();
      }
      await nextFrames(page, 4);
      expect(await axeSerious(page)).toEqual([]);
    });
  });

  it('axe: no serious or critical violations on the lessons’ index and on every lesson page', async () => {
    await withPage(`${baseURL}lessons/index.html`, async ({ page, open }) => {
      const found = (await axeSerious(page)).map((v) => `lessons/index.html: ${v}`);
      for (const l of lessons) {
        const p = await open(`${baseURL}lessons/${l.slug}.html`);
        await openLesson(p);
        await nextFrames(p, 3);
        found.push(...(await axeSerious(p)).map((v) => `lessons/${l.slug}.html: ${v}`));
        await p.close();
      }
      expect(found).toEqual([]);
      expect(lessons.length).toBeGreaterThanOrEqual(8);
    });
  }, 240_000);

  it('Tab reaches the λ slider; it has a name and says λ; ArrowRight and ArrowLeft change ik.state().lambdaMax', async () => {
    await withPage(`${baseURL}?preset=planar3`, async ({ page }) => {
      await waitForIk(page);
      await waitForStableCanvas(page);
      const slider = '[role="slider"][aria-label^="λ"]';
      expect(await page.locator(slider).count()).toBe(1);
      const presses = await tabTo(page, slider);
      const before = await lambdaMax(page);
      const el = page.locator(slider);
      expect(await el.getAttribute('aria-valuetext')).toMatch(/^λ = /);
      const nowBefore = Number(await el.getAttribute('aria-valuenow'));
      await page.keyboard.press('ArrowRight');
      await nextFrames(page, 2);
      const up = await lambdaMax(page);
      expect(up, 'ArrowRight raises λ').toBeGreaterThan(before);
      expect(Number(await el.getAttribute('aria-valuenow'))).toBe(nowBefore + 1);
      const text = await el.getAttribute('aria-valuetext');
      expect(text).toMatch(/^λ = /);
      expect(await page.locator('#settings-line').textContent()).toContain(
        text!.replace(/^λ = /, ''),
      );
      for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowLeft');
      await nextFrames(page, 2);
      expect(await lambdaMax(page), 'ArrowLeft lowers λ').toBeLessThan(before);
      await page.keyboard.press('End');
      await nextFrames(page, 2);
      expect(await lambdaMax(page)).toBeGreaterThan(up);
      // the keys stay in the slider: the goal did not move with the arrows
      await page.keyboard.press('Home');
      await nextFrames(page, 2);
      expect(await lambdaMax(page)).toBe(0);
      expect(
        await page.evaluate(() =>
          document.activeElement?.matches('[role="slider"][aria-label^="λ"]'),
        ),
      ).toBe(true);
      await screenshot(page, 'accessibility-lambda-focused');
      console.log(
        `[a11y] λ slider reached after ${presses} Tab presses; λ ${before} → ${up} with ArrowRight`,
      );
    });
  });

  it('every panel control takes the keyboard focus (no lil-gui control is mouse-only)', async () => {
    await withPage(`${baseURL}?preset=planar3`, async ({ page }) => {
      await waitForIk(page);
      const unreachable = await page.evaluate(() => {
        const out: string[] = [];
        for (const c of document.querySelectorAll('#controls .lil-controller')) {
          if ((c as HTMLElement).offsetParent === null) continue;
          const focusable = c.querySelector(
            'input:not([type=hidden]), select, button, [tabindex="0"]',
          );
          const visible = focusable && (focusable as HTMLElement).offsetParent !== null;
          if (!visible) out.push(c.querySelector('.lil-name, .name')?.textContent ?? c.className);
        }
        return out;
      });
      expect(unreachable).toEqual([]);
    });
  });

  it('the live region announces “converged” and “unreachable: …” once per change, not every frame', async () => {
    await withPage(`${baseURL}?preset=planar3`, async ({ page }) => {
      await waitForIk(page);
      const live = page.locator('#status-live');
      expect(await live.getAttribute('aria-live')).toBe('polite');
      const writes = async () => Number((await live.getAttribute('data-writes')) ?? 0);
      // a reachable goal, solved
      await page.evaluate(() => (window as unknown as IkWindow).ik.setGoal([1.2, 0.9, 0]));
      await page.waitForFunction(
        () => (window as unknown as IkWindow).ik.diagnostics().status === 'converged',
        null,
        { timeout: 30_000, polling: 'raf' },
      );
      await nextFrames(page, 3);
      expect(await live.textContent()).toMatch(/^converged: /);
      const w1 = await writes();
      await nextFrames(page, 30);
      expect(await writes(), 'no writes while the status stays the same').toBe(w1);
      // an unreachable goal
      await page.evaluate(() => (window as unknown as IkWindow).ik.setGoal([4, 3, 0]));
      await page.waitForFunction(
        () => (window as unknown as IkWindow).ik.diagnostics().status === 'unreachable',
        null,
        { timeout: 30_000, polling: 'raf' },
      );
      await nextFrames(page, 3);
      const text = await live.textContent();
      expect(text).toMatch(/^unreachable: /);
      const w2 = await writes();
      // converged → iterating (cleared) → unreachable: at most two writes, however many frames it iterated
      expect(w2 - w1).toBeGreaterThanOrEqual(1);
      expect(w2 - w1).toBeLessThanOrEqual(2);
      await nextFrames(page, 30);
      expect(await writes()).toBe(w2);
      expect(await live.textContent()).toBe(text);
      console.log(`[a11y] live region: “${text}”`);
    });
  });

  it('a lesson figure announces its status once in a live region; its per-frame status line is not live', async () => {
    await withPage(`${baseURL}lessons/03-two-link-arm.html`, async ({ page }) => {
      await openLesson(page);
      type F = { setGoal(g: number[]): void; run(a: string): Promise<void>; status(): string };
      const fig = page.locator('#figure-arm');
      await fig.scrollIntoViewIfNeeded();
      expect(await fig.locator('.figure-status').getAttribute('aria-live')).toBeNull();
      const live = fig.locator('.status-live');
      expect(await live.getAttribute('aria-live')).toBe('polite');
      await page.evaluate(async () => {
        const f = (window as unknown as { lesson: { figures: Record<string, F> } }).lesson.figures
          .arm;
        f.setGoal([1.1, 0.8, 0]);
        await f.run('solve');
      });
      await page.waitForFunction(
        () =>
          document.querySelector('#figure-arm .status-live')?.textContent?.startsWith('converged'),
        null,
        { timeout: 20_000, polling: 'raf' },
      );
      const w = await live.getAttribute('data-writes');
      await nextFrames(page, 20);
      expect(await live.getAttribute('data-writes')).toBe(w);
    });
  });
});

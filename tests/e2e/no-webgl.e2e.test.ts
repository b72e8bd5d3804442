/**
 * Without WebGL the playground says so, plainly, instead of showing a blank page (and logs no
 * error). Chromium is started with WebGL turned off.
 */
import { describe, expect, inject, it } from 'vitest';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type Page } from 'playwright-core';
import {
  CHROMIUM_ARGS,
  VIEWPORT,
  collectErrors,
  expectNoConsoleErrors,
  findChromium,
  screenshot,
} from './harness.ts';

const baseURL = inject('e2eBaseURL');

/** A fresh Chromium profile with WebGL turned off, one page collecting errors; closed afterwards. */
async function withoutWebGL(fn: (page: Page, errors: string[]) => Promise<void>): Promise<void> {
  const dir = await mkdtemp(join(tmpdir(), 'ik-e2e-nowebgl-'));
  const context = await chromium.launchPersistentContext(dir, {
    executablePath: findChromium()!,
    headless: true,
    viewport: VIEWPORT,
    args: [
      ...CHROMIUM_ARGS.filter((a) => !a.includes('swiftshader')),
      '--disable-webgl',
      '--disable-3d-apis',
    ],
  });
  try {
    const page = await context.newPage();
    await fn(page, collectErrors(page));
  } finally {
    await context.close();
    await rm(dir, { recursive: true, force: true });
  }
}

describe.skipIf(!baseURL)('no WebGL', () => {
  it('shows a message that says what to do, and no console error', async () => {
    await withoutWebGL(async (page, errors) => {
      await page.goto(baseURL);
      const box = page.locator('#stage .fallback');
      await expect.poll(() => box.isVisible(), { timeout: 15_000 }).toBe(true);
      const text = await box.textContent();
      expect(text).toContain('needs WebGL');
      expect(text).toMatch(/another browser|hardware acceleration/);
      expect(await page.locator('#stage canvas').count()).toBe(0);
      await screenshot(page, 'playground-no-webgl');
      expectNoConsoleErrors(errors, 'the page without WebGL');
    });
  });

  it('a lesson says so in each figure, and its sliders, formulas and exercises still work', async () => {
    await withoutWebGL(async (page, errors) => {
      await page.goto(`${baseURL}lessons/02-forward-kinematics.html`);
      const fig = page.locator('figure.ik-figure').first();
      await fig.scrollIntoViewIfNeeded();
      await expect
        .poll(() => fig.locator('.figure-error').isVisible(), { timeout: 15_000 })
        .toBe(true);
      expect(await fig.locator('.figure-error').textContent()).toContain('needs WebGL');
      expect(await fig.locator('canvas').count()).toBe(0);
      // a slider still moves the live numbers
      const x = page.locator('.ik-formula [data-live="x"]').first();
      const before = await x.textContent();
      const slider = fig.locator('.figure-sliders input[type=range]').first();
      await slider.focus();
      for (let i = 0; i < 20; i++) await page.keyboard.press('ArrowRight');
      await expect.poll(() => x.textContent(), { timeout: 5_000 }).not.toBe(before);
      await screenshot(page, 'lesson-no-webgl');
      expectNoConsoleErrors(errors, 'the lesson without WebGL');
    });
  });
});

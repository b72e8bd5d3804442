/**
 * Without WebGL the playground says so, plainly, instead of showing a blank page (and logs no
 * error). Chromium is started with WebGL turned off.
 */
import { describe, expect, inject, it } from 'vitest';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, VIEWPORT, collectErrors, expectNoConsoleErrors, findChromium, screenshot } from './harness.ts';

const baseURL = inject('e2eBaseURL');

describe.skipIf(!baseURL)('no WebGL', () => {
  it('shows a message that says what to do, and no console error', async () => {
    const dir = await mkdtemp(join(tmpdir(), 'ik-e2e-nowebgl-'));
    const context = await chromium.launchPersistentContext(dir, {
      executablePath: findChromium()!, headless: true, viewport: VIEWPORT,
      args: [...CHROMIUM_ARGS.filter((a) => !a.includes('swiftshader')), '--disable-webgl', '--disable-3d-apis'],
    });
    try {
      const page = await context.newPage();
      const errors = collectErrors(page);
      await page.goto(baseURL);
      const box = page.locator('#stage .fallback');
      await expect.poll(() => box.isVisible(), { timeout: 15_000 }).toBe(true);
      const text = await box.textContent();
      expect(text).toContain('needs WebGL');
      expect(text).toMatch(/another browser|hardware acceleration/);
      expect(await page.locator('#stage canvas').count()).toBe(0);
      await screenshot(page, 'playground-no-webgl');
      expectNoConsoleErrors(errors, 'the page without WebGL');
    } finally {
      await context.close();
      await rm(dir, { recursive: true, force: true });
    }
  });
});

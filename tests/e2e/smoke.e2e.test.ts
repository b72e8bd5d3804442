/**
 * Smoke tests valid for any version of the home page: it loads, from the root and from a
 * sub-path (the build's relative `base`), without console errors or failed requests.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { screenshot, withPage } from './harness.ts';
import type { IkWindow } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');
const subpathURL = inject('e2eSubpathURL');

/** Track responses with HTTP status >= 400 (Chromium also logs them as console errors). */
function failedResponses(page: Page): string[] {
  const failed: string[] = [];
  page.on('response', (r) => {
    if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`);
  });
  page.on('requestfailed', (r) => failed.push(`failed ${r.url()}: ${r.failure()?.errorText}`));
  return failed;
}

async function settle(page: Page): Promise<void> {
  await page.waitForLoadState('networkidle', { timeout: 30_000 });
  // The playground exposes window.ik; wait for its first frame when it is there.
  await page.evaluate(async () => {
    const ik = (window as unknown as Partial<IkWindow>).ik;
    if (ik && typeof ik === 'object') await ik.ready;
  });
}

describe.skipIf(!baseURL)('home page smoke', () => {
  it('index loads with no console errors', async () => {
    await withPage('about:blank', async ({ page }) => {
      const failed = failedResponses(page);
      const res = await page.goto(baseURL, { waitUntil: 'load' });
      expect(res?.status()).toBe(200);
      await settle(page);
      expect(await page.title()).not.toBe('');
      expect(failed).toEqual([]);
      await screenshot(page, 'index');
    });
  });

  it('index loads from a sub-path (relative asset URLs) with no console errors', async () => {
    await withPage('about:blank', async ({ page }) => {
      const failed = failedResponses(page);
      const res = await page.goto(subpathURL, { waitUntil: 'load' });
      expect(res?.status()).toBe(200);
      await settle(page);
      expect(failed).toEqual([]);
      const scripts = await page.evaluate(() =>
        Array.from(document.scripts, (s) => s.src).filter(Boolean),
      );
      for (const src of scripts)
        expect(src.startsWith(subpathURL), `script ${src} outside ${subpathURL}`).toBe(true);
    });
  });
});

/**
 * Offline (issue 10, item 8): after one visit the site works with no network. The build's
 * service worker (build/serviceWorker.ts) precaches every file; with the browser context set
 * offline, the playground reloads and runs (its own link state included), and a lesson page that
 * was never opened online opens too, from the cache.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { nextFrames, screenshot, withPage } from './harness.ts';
import { waitForIk, type IkWindow } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');
const subpathURL = inject('e2eSubpathURL');

/** Wait until the service worker controls the page and its cache holds the whole build. */
async function waitForOfflineCopy(page: Page): Promise<number> {
  await page.evaluate(() => navigator.serviceWorker.ready);
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, {
    timeout: 30_000,
  });
  return page.evaluate(async () => {
    const keys = (await caches.keys()).filter((k) => k.startsWith('ik-'));
    if (keys.length !== 1) throw new Error(`expected one ik- cache, got ${JSON.stringify(keys)}`);
    return (await (await caches.open(keys[0])).keys()).length;
  });
}

describe.skipIf(!baseURL)('offline after one visit', () => {
  for (const [where, root] of [
    ['the site root', baseURL],
    ['a sub-path', subpathURL],
  ] as const) {
    it(`${where}: the playground reloads offline, and a lesson never opened online opens from the cache`, async () => {
      await withPage(`${root}?preset=planar3&mode=pause`, async ({ page, context }) => {
        await waitForIk(page);
        const cached = await waitForOfflineCopy(page);
        // the pages, the scripts, the styles and KaTeX's fonts: dozens of files
        expect(cached).toBeGreaterThan(20);
        await context.setOffline(true);
        try {
          expect(await page.evaluate(() => navigator.onLine)).toBe(false);
          await page.reload({ waitUntil: 'load' });
          await waitForIk(page);
          await nextFrames(page, 3);
          expect(await page.evaluate(() => (window as unknown as IkWindow).ik.preset)).toBe(
            'planar3',
          );
          await screenshot(
            page,
            `offline-playground-${where === 'a sub-path' ? 'subpath' : 'root'}`,
          );
          await page.goto(`${root}lessons/04-jacobian.html`, { waitUntil: 'load' });
          await page.waitForFunction(
            () => !!(window as unknown as { lesson?: unknown }).lesson,
            null,
            { timeout: 30_000 },
          );
          await page.evaluate(
            () => (window as unknown as { lesson: { ready: Promise<unknown> } }).lesson.ready,
          );
          expect(await page.locator('h1').first().textContent()).toBeTruthy();
        } finally {
          await context.setOffline(false);
        }
      });
    });
  }
});

describe.skipIf(!inject('e2eDistDir'))('opened from a file', () => {
  for (const page of ['index.html', 'lessons/05-inverting.html']) {
    it(`${page} from file:// says in plain words how to serve it`, async () => {
      const file = `file://${inject('e2eDistDir')}/${page}`;
      // the browser refuses the page's modules from file://: those console errors are the
      // situation under test, not a fault of the page
      await withPage(
        file,
        async ({ page: p }) => {
          const box = p.locator('#file-protocol');
          await box.waitFor({ state: 'visible', timeout: 15_000 });
          const text = (await box.textContent()) ?? '';
          expect(text).toContain('npx vite preview');
          expect(text).toContain('static server');
          expect(await box.getAttribute('role')).toBe('alert');
          await screenshot(p, `file-protocol-${page.replace(/\W+/g, '-')}`);
        },
        { allowConsoleErrors: true },
      );
    });
  }
});

/**
 * Helpers of the character page's e2e files: run a function on window.ik in the page, and wait
 * for the page to be ready (window.ik there, the scene's canvas made, a few frames drawn).
 */
import type { Page } from 'playwright-core';
import { nextFrames } from './harness.ts';

/**
 * Run f(window.ik) in the page: f's source is sent (a function, or its text), so it may use
 * nothing from the test's scope.
 */
export function characterIk<T>(page: Page, f: string | ((ik: never) => unknown)): Promise<T> {
  const source = typeof f === 'string' ? f : f.toString();
  return page.evaluate(`(${source})(window.ik)`) as Promise<T>;
}

/** window.ik and the scene's canvas are there, and `frames` frames drawn since. */
export async function characterReady(page: Page, frames = 3): Promise<void> {
  await page.waitForFunction(
    () => 'ik' in window && document.querySelector('#scene canvas') !== null,
  );
  await nextFrames(page, frames);
}

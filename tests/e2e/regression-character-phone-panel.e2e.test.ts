/**
 * Regression (issue 20, found trying the page as a student on a phone): at 390×844 the
 * character page's panel was a box of about 190 px scrolling on its own (the body was 100vh
 * high), over empty space, so the goals table, κ, J and the plots were reachable only by
 * scrolling inside it. On a narrow screen the page now scrolls as one column: the panel is as
 * high as its content, and the page is taller than the screen.
 */
import { describe, expect, inject, it } from 'vitest';
import { withPage } from './harness.ts';
import { characterReady } from './characterDriver.ts';

const baseURL = inject('e2eBaseURL');

describe.skipIf(!baseURL)('regression: the character panel on a phone', () => {
  it.each(['humanoid', 'arm7'])(
    '%s at 390×844: the panel does not scroll on its own; the page does',
    async (preset) => {
      await withPage(`${baseURL}character.html?preset=${preset}`, async ({ page }) => {
        await page.setViewportSize({ width: 390, height: 844 });
        await characterReady(page, 3);
        const m = await page.evaluate(() => {
          const p = document.querySelector('.panel') as HTMLElement;
          return {
            client: p.clientHeight,
            scroll: p.scrollHeight,
            doc: document.documentElement.scrollHeight,
            screen: window.innerHeight,
          };
        });
        expect(m.scroll - m.client, JSON.stringify(m)).toBeLessThanOrEqual(2);
        expect(m.client).toBeGreaterThan(600);
        expect(m.doc).toBeGreaterThan(m.screen + 400);
      });
    },
  );
});

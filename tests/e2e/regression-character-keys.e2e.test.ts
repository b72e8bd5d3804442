/**
 * Regression (issue 20): the character page lost keys silently. Choosing another character, or
 * Reset, dropped every key with no notice and no undo; keys were never saved, and leaving the page
 * lost them. Now: Reset keeps the keys; another character sets them aside with a notice and Undo;
 * each character's keys are kept in this browser (localStorage) and restored when it is shown
 * again, after a reload too. Screenshot: screenshots/character-keys-set-aside.png.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, nextFrames, screenshot, withPage } from './harness.ts';

import { characterIk, characterReady } from './characterDriver.ts';

const baseURL = inject('e2eBaseURL');
const ik = <T>(page: Page, f: string) => characterIk<T>(page, f);
const ready = (page: Page) => characterReady(page);
const keyCount = (page: Page) => ik<number>(page, '(k) => k.keys().length');

describe.skipIf(!baseURL)('regression: the character page keeps its keys', () => {
  it('Reset keeps them; another character sets them aside with Undo; a reload restores them', async () => {
    await withPage(`${baseURL}character.html?preset=humanoid`, async ({ page }) => {
      await ready(page);
      await ik(
        page,
        `(k) => {
          k.seek(0); k.addKey();
          const h = k.effectors().find((e) => e.name === 'left hand').position;
          k.seek(1); k.setGoal('left hand', [h[0] + 0.2, h[1], h[2] + 0.2]); k.settle(); k.addKey();
        }`,
      );
      expect(await keyCount(page)).toBe(2);
      await page.click('#btn-reset');
      await nextFrames(page, 2);
      expect(await keyCount(page), 'Reset keeps the keys').toBe(2);

      // another character: the keys are set aside, with a notice and Undo
      await page.selectOption('#preset', 'luxo');
      await nextFrames(page, 3);
      expect(await keyCount(page)).toBe(0);
      const text = await page.textContent('#keys-notice');
      expect(text).toContain('The 2 keys of humanoid were set aside');
      expect(await page.isVisible('#btn-undo-preset')).toBe(true);
      expect(await axeSerious(page)).toEqual([]);
      await screenshot(page, 'character-keys-set-aside');
      await page.click('#btn-undo-preset');
      await nextFrames(page, 3);
      expect(await ik<string>(page, '(k) => k.state().preset')).toBe('humanoid');
      expect(await keyCount(page)).toBe(2);
      expect(await page.isVisible('#keys-notice')).toBe(false);

      // a reload: restored from this browser, and said so
      await page.reload({ waitUntil: 'load' });
      await ready(page);
      expect(await keyCount(page)).toBe(2);
      expect(await page.textContent('#status')).toContain(
        'Restored the 2 keys of humanoid kept in this browser',
      );
      // and luxo, keyed once, keeps its own key beside them
      await page.selectOption('#preset', 'luxo');
      await nextFrames(page, 2);
      await ik(page, '(k) => { k.seek(0); k.addKey(); }');
      await page.selectOption('#preset', 'humanoid');
      await nextFrames(page, 2);
      expect(await keyCount(page)).toBe(2);
      await page.selectOption('#preset', 'luxo');
      await nextFrames(page, 2);
      expect(await keyCount(page)).toBe(1);
    });
  });
});

/**
 * Projector mode and Reset view on the character page (issue 20, item 4: "Projector … and Reset
 * view as on the playground"): the toggle switches live (no reload: the pose, the goals and the
 * keys stay), the page turns light with text at WCAG contrast ≥ 4.5:1 and the scene's background
 * white; the choice is remembered; Reset view frames the character again after an orbit.
 * Screenshot: screenshots/character-projector.png.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, canvasPixelStats, nextFrames, screenshot, withPage } from './harness.ts';

import { characterIk, characterReady } from './characterDriver.ts';

const baseURL = inject('e2eBaseURL');
const ik = <T>(page: Page, f: string) => characterIk<T>(page, f);
const ready = (page: Page) => characterReady(page);

describe.skipIf(!baseURL)('character page: projector mode and Reset view', () => {
  it('the toggle switches live, keeps the pose, the goals and the keys, and is remembered', async () => {
    await withPage(`${baseURL}character.html?preset=luxo`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await ready(page);
      await ik(
        page,
        `(k) => { k.seek(0); k.addKey(); const e = k.effectors()[0]; k.setGoal(e.name, [e.position[0] + 0.1, e.position[1], e.position[2]]); k.settle(); }`,
      );
      const before = await ik<{ theta: number[]; goals: number[][] }>(
        page,
        '(k) => ({ theta: k.state().theta, goals: k.effectors().map((e) => e.goal) })',
      );
      await page.click('#btn-projector');
      await nextFrames(page, 4);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      expect(await page.getAttribute('#btn-projector', 'aria-pressed')).toBe('true');
      const after = await ik<{ theta: number[]; goals: number[][] }>(
        page,
        '(k) => ({ theta: k.state().theta, goals: k.effectors().map((e) => e.goal) })',
      );
      expect(after).toEqual(before);
      expect(await ik<number>(page, '(k) => k.keys().length')).toBe(1);
      // the scene's background is white now, and the character is drawn on it
      const stats = await canvasPixelStats(page, '#scene canvas');
      expect(stats.background.every((c) => c > 240)).toBe(true);
      expect(stats.fraction).toBeGreaterThan(0.01);
      expect(await axeSerious(page)).toEqual([]);
      await screenshot(page, 'character-projector');
      // remembered: a reload opens in projector mode
      await page.reload({ waitUntil: 'load' });
      await ready(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
    });
  });

  it('Reset view frames the character again after an orbit', async () => {
    await withPage(`${baseURL}character.html?preset=humanoid`, async ({ page }) => {
      await ready(page);
      const box = (await page.locator('#scene canvas').boundingBox())!;
      const home = await ik<number[]>(page, `(k) => k.screenPosition('left hand', 'effector')`);
      // orbit: a drag on the empty sky at the top right of the scene (the legend is bottom left)
      await page.mouse.move(box.x + box.width - 40, box.y + 40);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width - 240, box.y + 70, { steps: 10 });
      await page.mouse.up();
      await nextFrames(page, 3);
      const orbited = await ik<number[]>(page, `(k) => k.screenPosition('left hand', 'effector')`);
      expect(Math.hypot(orbited[0] - home[0], orbited[1] - home[1])).toBeGreaterThan(20);
      await page.click('#btn-reset-view');
      await nextFrames(page, 3);
      const back = await ik<number[]>(page, `(k) => k.screenPosition('left hand', 'effector')`);
      expect(Math.hypot(back[0] - home[0], back[1] - home[1])).toBeLessThan(2);
    });
  });
});

describe.skipIf(!baseURL)('character page: present mode', () => {
  it('Present fills the window with the scene and large readouts of the state; Esc leaves; ?present starts in it', async () => {
    await withPage(`${baseURL}character.html?preset=humanoid`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await ready(page);
      await page.click('#btn-present');
      // (present mode's code loads on the first press, then it turns on)
      await page.waitForSelector('#btn-present[aria-pressed="true"]', { timeout: 20_000 });
      await nextFrames(page, 4);
      expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(true);
      expect(await page.isVisible('.panel')).toBe(false);
      const box = (await page.locator('#scene canvas').boundingBox())!;
      expect(box.width).toBeGreaterThanOrEqual(1360);
      expect(box.height).toBeGreaterThanOrEqual(760);
      const s = await ik<{ effectors: { status: string }[]; record: { status: string } }>(
        page,
        '(k) => k.state()',
      );
      const reached = s.effectors.filter((e) => e.status === 'reached').length;
      const read = (key: string) => page.textContent(`#present-readouts dd[data-key='${key}']`);
      expect(await read('goals')).toBe(`${reached} of ${s.effectors.length}`);
      expect(await read('status')).toBe(
        s.record.status === 'converged' ? 'converged' : 'iterating',
      );
      expect((await read('kappa'))!.length).toBeGreaterThan(0);
      // the readouts are large: 28 px labels at least
      const size = await page.evaluate(() =>
        parseFloat(getComputedStyle(document.querySelector('#present-readouts dt')!).fontSize),
      );
      expect(size).toBeGreaterThanOrEqual(28);
      expect(new URL(page.url()).searchParams.has('present')).toBe(true);
      expect(await axeSerious(page)).toEqual([]);
      await screenshot(page, 'character-present');
      await page.keyboard.press('Escape');
      await nextFrames(page, 2);
      expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(false);
      expect(await page.isVisible('.panel')).toBe(true);
      await page.goto(`${baseURL}character.html?preset=luxo&present`, { waitUntil: 'load' });
      await ready(page);
      expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(true);
    });
  });
});

/**
 * Present mode as a lecture console (issue 21, item 1): the readouts name the method and λ, and
 * large controls change them without leaving present mode: damping (DLS ↔ the pseudoinverse),
 * λ ÷ 2 and × 2, Step, Play/Pause, compare, Reset, the singularity path and the keys. Each
 * button does what the model's state then says; the buttons are at least 44 px tall; axe finds
 * nothing serious. Screenshots: screenshots/present-console-<width>.png (1366×768 and 1024×768,
 * the second in projector mode).
 */
import { describe, expect, inject, it } from 'vitest';
import { axeSerious, nextFrames, screenshot, withPage } from './harness.ts';
import { type IkWindow, waitForIk } from './ik-contract.ts';
import { formatNumber } from '../../src/model/format.ts';

const baseURL = inject('e2eBaseURL');
const state = () => (window as unknown as IkWindow).ik.state();

describe.skipIf(!baseURL)('present mode, a lecture console', () => {
  it.each([
    [1366, 768, ''],
    [1024, 768, '&projector'],
  ] as const)('%i×%i: every control does what the state then says', async (w, h, extra) => {
    await withPage(`${baseURL}?preset=planar2&present${extra}`, async ({ page }) => {
      await page.setViewportSize({ width: w, height: h });
      await waitForIk(page);
      const bar = page.locator('.present-controls');
      await expect.poll(() => bar.isVisible()).toBe(true);
      const button = (key: string) => bar.locator(`button[data-key="${key}"]`);
      const read = (key: string) => page.textContent(`#present-readouts dd[data-key='${key}']`);
      // every button large enough for the back of the hall and a finger
      for (const b of await bar.locator('button').all()) {
        const box = (await b.boundingBox())!;
        expect(box.height).toBeGreaterThanOrEqual(44);
        expect(box.x).toBeGreaterThanOrEqual(0);
        expect(box.x + box.width).toBeLessThanOrEqual(w);
      }
      const lambda0 = (await page.evaluate(state)).lambdaMax;
      await expect
        .poll(() => read('method'))
        .toBe(`DLS, λ = ${formatNumber(lambda0, { digits: 3 })}`);
      // damping off: the pseudoinverse, and the readout says so
      await button('damping').click();
      await expect.poll(async () => (await page.evaluate(state)).method).toBe('pinv');
      await expect.poll(() => read('method')).toBe('pseudoinverse');
      expect(await button('damping').getAttribute('aria-pressed')).toBe('false');
      await button('damping').click();
      await expect.poll(async () => (await page.evaluate(state)).method).toBe('dls');
      // λ halves and doubles
      await button('lambda-down').click();
      await expect
        .poll(async () => (await page.evaluate(state)).lambdaMax)
        .toBeCloseTo(lambda0 / 2, 12);
      await button('lambda-up').click();
      await expect
        .poll(async () => (await page.evaluate(state)).lambdaMax)
        .toBeCloseTo(lambda0, 12);
      // compare on, then off
      await button('compare').click();
      await expect.poll(async () => (await page.evaluate(state)).ghostMethod).toBe('pinv');
      await button('compare').click();
      await expect.poll(async () => (await page.evaluate(state)).ghostMethod).toBeNull();
      // the singularity path plays: the goal leaves the reach (1.7) on the way
      await button('singularity').click();
      let farthest = 0;
      for (let i = 0; i < 40; i++) {
        const g = (await page.evaluate(state)).goal!;
        farthest = Math.max(farthest, Math.hypot(g[0], g[1], g[2]));
        await nextFrames(page, 2);
      }
      expect(farthest).toBeGreaterThan(1.7);
      // pause, step, play, reset: the mode and the iterations as the buttons say
      await button('play').click();
      await expect.poll(async () => (await page.evaluate(state)).mode).toBe('pause');
      await expect.poll(() => button('play').textContent()).toBe('Play');
      // a goal to iterate toward, then one press of Step: one iteration, in step mode
      await page.evaluate(() => (window as unknown as IkWindow).ik.setGoal([-0.5, 1.1, 0]));
      const before = await page.evaluate(() => (window as unknown as IkWindow).ik.diagnostics());
      expect(before.status).toBe('running');
      await button('step').click();
      const after = await page.evaluate(() => (window as unknown as IkWindow).ik.diagnostics());
      expect((await page.evaluate(state)).mode).toBe('step');
      expect(after.iteration).toBe(before.iteration + 1);
      // Reset: the start pose
      await button('reset').click();
      const [theta, start] = await page.evaluate(() => {
        const m = (
          window as unknown as {
            ik: { model: { state(): { theta: Float64Array; start: Float64Array } } };
          }
        ).ik.model.state();
        return [Array.from(m.theta), Array.from(m.start)];
      });
      expect(theta).toEqual(start);
      // the keys' help opens from the console
      await button('help').click();
      await expect.poll(() => page.locator('#help').isVisible()).toBe(true);
      await page.keyboard.press('Escape');
      // still in present mode
      expect(await page.evaluate(() => document.body.classList.contains('present'))).toBe(true);
      expect(await axeSerious(page)).toEqual([]);
      await screenshot(page, `present-console-${w}`);
    });
  });
});

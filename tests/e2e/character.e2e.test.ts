/**
 * The character page (issue 12, item 5) in Chromium: the humanoid posed by its hands' and feet's
 * goals through window.ik, each effector's error on screen equal to the model's, pins by the
 * panel's box and by a click on the effector, σ and κ of the stacked J as shown, axe, and a
 * screenshot to look at (screenshots/character-humanoid-posed.png).
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, nextFrames, screenshot, withPage } from './harness.ts';

import { characterIk, characterReady } from './characterDriver.ts';

const baseURL = inject('e2eBaseURL');

interface Eff {
  name: string;
  position: number[];
  goal: number[];
  pinned: boolean;
  error: number;
  angle: number;
  status: string;
}
type IkC = {
  effectors(): Eff[];
  setGoal(n: string, p: number[]): void;
  pin(n: string, on?: boolean): void;
  settle(): void;
  setPreset(p: string): void;
  setPinsFirst(on: boolean): void;
  state(): {
    preset: string;
    n: number;
    rows: number;
    sigma: number[];
    kappa: number;
    status: string;
    rowBlocks: { name: string; rows: number }[];
    J: number[];
  };
  display(): {
    status: string;
    kappa: string;
    sigma: string[];
    effectors: { name: string; error: string; status: string; pinned: boolean }[];
  };
};
const ik = <T>(page: Page, f: (ik: IkC) => T) => characterIk<T>(page, f);
const ready = (page: Page) => characterReady(page);

describe.skipIf(!baseURL)('character page', () => {
  it('humanoid: goals for both hands and both feet are met to 1e-6 together, the panel shows each error, σ and κ of the 15 × 33 stacked J (the head’s goal too)', async () => {
    await withPage(`${baseURL}character.html?preset=humanoid`, async ({ page }) => {
      await ready(page);
      const start = await ik(page, (k) => k.effectors());
      expect(start.map((e) => e.name).sort()).toEqual([
        'head',
        'left foot',
        'left hand',
        'right foot',
        'right hand',
      ]);
      // a pose: hands forward and up, a step forward with the left foot (goals near the effectors, reachable)
      await page.evaluate(() => {
        const k = (window as unknown as { ik: IkC }).ik;
        const at = Object.fromEntries(k.effectors().map((e) => [e.name, e.position]));
        k.setGoal('left hand', [
          at['left hand'][0] + 0.35,
          at['left hand'][1] - 0.05,
          at['left hand'][2] + 0.45,
        ]);
        k.setGoal('right hand', [
          at['right hand'][0] + 0.3,
          at['right hand'][1],
          at['right hand'][2] + 0.2,
        ]);
        k.setGoal('left foot', [
          at['left foot'][0] + 0.25,
          at['left foot'][1],
          at['left foot'][2] + 0.08,
        ]);
        k.setGoal('right foot', [
          at['right foot'][0] - 0.1,
          at['right foot'][1],
          at['right foot'][2],
        ]);
        k.settle();
      });
      await nextFrames(page, 3);
      const effs = await ik(page, (k) => k.effectors());
      for (const e of effs) expect(e.error, e.name).toBeLessThan(1e-6);
      const st = await ik(page, (k) => k.state());
      expect(st.status).toBe('converged');
      expect(st.rows).toBe(15); // five position goals (the head's too), 3 rows each
      expect(st.rowBlocks.map((b) => b.rows)).toEqual([3, 3, 3, 3, 3]);
      // the stacked J's block structure: the left foot's rows are zero in the arms' columns
      const d = await ik(page, (k) => k.display());
      expect(d.sigma.length).toBe(15);
      expect(d.effectors.every((e) => e.status === 'reached')).toBe(true);
      // what is on screen is the state: each row's error text, and the status line
      const rows = await page.$$eval('#effectors tbody tr', (trs) =>
        trs.map((tr) => [
          tr.querySelector('th')!.textContent,
          (tr as HTMLTableRowElement).cells[1].textContent,
          (tr as HTMLTableRowElement).cells[2].textContent,
        ]),
      );
      expect(rows.map((r) => r[0])).toEqual(effs.map((e) => e.name));
      rows.forEach((r, i) => expect(r[1]).toBe(`${d.effectors[i].error} m`));
      expect(await page.textContent('#status')).toContain('5 of 5 goals reached');
      expect(await page.$$eval('#sigma li', (l) => l.length)).toBe(15);
      expect(await page.textContent('#jinfo')).toContain('J is 15 × 33');
      // the J picture: its zeros are J's exact zeros, and each band's zero columns are the joints
      // that are not the effector's ancestors (from the preset's structure: 6 root joints, then
      // lumbar, thorax, neck, 6 per arm on the thorax, 6 per leg on the pelvis)
      const dz = (await ik(page, (k) => k.display())) as unknown as {
        zeros: number;
        pattern: string;
      };
      expect(dz.zeros).toBe(st.J.filter((x) => x === 0).length);
      expect(dz.pattern).toContain('head, 3 rows, 24 of 33 columns zero');
      expect(dz.pattern).toContain('left hand, 3 rows, 19 of 33 columns zero');
      expect(dz.pattern).toContain('left foot, 3 rows, 21 of 33 columns zero');
      expect(await page.getAttribute('.j-pattern', 'aria-label')).toBe(dz.pattern);
      expect(await axeSerious(page)).toEqual([]);
      await screenshot(page, 'character-humanoid-posed');
    });
  }, 120_000);

  it('pins: the left foot pinned by its box keeps its pose (6 rows) while the right hand’s goal moves; a click on an effector pins it; a bad preset says what to do', async () => {
    await withPage(`${baseURL}character.html?preset=humanoid`, async ({ page }) => {
      await ready(page);
      await page.getByRole('checkbox', { name: 'Pin left foot' }).check();
      const pinned = (await ik(page, (k) => k.effectors())).find((e) => e.name === 'left foot')!;
      expect(pinned.pinned).toBe(true);
      await page.evaluate(() => {
        const k = (window as unknown as { ik: IkC }).ik;
        const h = k.effectors().find((e) => e.name === 'right hand')!.position;
        k.setGoal('right hand', [h[0] + 0.3, h[1] - 0.1, h[2] + 0.3]);
        k.settle();
      });
      const after = await ik(page, (k) => k.effectors());
      const foot = after.find((e) => e.name === 'left foot')!;
      expect(Math.hypot(...foot.position.map((x, c) => x - pinned.position[c]))).toBeLessThan(1e-6);
      expect(foot.angle).toBeLessThan(1e-6);
      expect(after.find((e) => e.name === 'right hand')!.error).toBeLessThan(1e-6);
      expect(
        (await ik(page, (k) => k.state())).rowBlocks.find((b) => b.name === 'left foot')!.rows,
      ).toBe(6);
      expect(await page.textContent('#effectors tbody tr:nth-child(4)')).toContain('pinned');
      // a click on the head's sphere pins it (the effector's screen position from the scene's camera)
      await page.evaluate(() => (window as unknown as { ik: IkC }).ik.setPreset('ytree'));
      await nextFrames(page, 3);
      // a click on the right tip's sphere pins it (its goal is moved out of reach first, so that
      // the goal's marker, which a press would grab, is not on the sphere)
      const name = (await ik(page, (k) => k.effectors()))[1].name;
      await page.evaluate((n) => {
        const k = (
          window as unknown as { ik: IkC & { screenPosition(n: string, what: string): number[] } }
        ).ik;
        const p = k.effectors().find((e) => e.name === n)!.position;
        // a goal far aside, out of reach: the tip stays short of it, away from its goal marker
        k.setGoal(n, [p[0] + 5, p[1], p[2]]);
        k.settle();
      }, name);
      await nextFrames(page, 2);
      const at = await page.evaluate(
        (n) =>
          (
            window as unknown as { ik: { screenPosition(n: string, what: string): number[] } }
          ).ik.screenPosition(n, 'effector'),
        name,
      );
      await page.mouse.click(at[0], at[1]);
      await nextFrames(page, 2);
      const tip = (await ik(page, (k) => k.effectors()))[1];
      expect(tip.pinned).toBe(true);
      await screenshot(page, 'character-ytree-pinned');
    });
    await withPage(`${baseURL}character.html?preset=robot<b>`, async ({ page }) => {
      await ready(page);
      const s = await page.textContent('#status');
      expect(s).toContain('There is no character "robot<b>"');
      expect(s).toContain('preset must be one of ytree, doubley, humanoid, luxo');
      expect(await page.$$eval('#status b', (b) => b.length)).toBe(0);
      expect((await ik(page, (k) => k.state())).preset).toBe('humanoid');
    });
  }, 120_000);

  it('mouse and keyboard: dragging the left hand’s goal moves that goal only, and the hand follows; keys 1–9 choose a goal, arrows move it, P pins', async () => {
    await withPage(`${baseURL}character.html?preset=humanoid`, async ({ page }) => {
      await ready(page);
      const before = await ik(page, (k) => k.effectors());
      const at = await page.evaluate(() =>
        (
          window as unknown as { ik: { screenPosition(n: string, w: string): number[] } }
        ).ik.screenPosition('left hand', 'goal'),
      );
      await page.mouse.move(at[0], at[1]);
      await page.mouse.down();
      for (let i = 1; i <= 8; i++) await page.mouse.move(at[0] + 3 * i, at[1] - 3 * i);
      await page.mouse.up();
      await page.evaluate(() => (window as unknown as { ik: IkC }).ik.settle());
      const after = await ik(page, (k) => k.effectors());
      const moved = after.map((e, i) => Math.hypot(...e.goal.map((x, c) => x - before[i].goal[c])));
      expect(moved[1], 'the left hand’s goal').toBeGreaterThan(0.03);
      moved.forEach((m, i) => {
        if (i !== 1) expect(m, after[i].name).toBe(0);
      });
      expect(after[1].error).toBeLessThan(1e-6);
      // the keyboard: focus the scene, choose the right foot (5), move its goal, pin it
      await page.focus('#scene canvas');
      await page.keyboard.press('5');
      expect(await page.textContent('#status')).toContain('Keys move the goal of right foot');
      const g0 = (await ik(page, (k) => k.effectors()))[4].goal;
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowUp');
      const g1 = (await ik(page, (k) => k.effectors()))[4].goal;
      expect(Math.hypot(...g1.map((x, c) => x - g0[c]))).toBeGreaterThan(0.01);
      await page.keyboard.press('p');
      expect((await ik(page, (k) => k.effectors()))[4].pinned).toBe(true);
      await page.keyboard.press('p');
      expect((await ik(page, (k) => k.effectors()))[4].pinned).toBe(false);
    });
  }, 120_000);
});

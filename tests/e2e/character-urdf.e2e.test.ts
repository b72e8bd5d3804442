/**
 * A real robot from URDF on the character page (issue 23): `?urdf=` opens the bundled Solo 12
 * quadruped with its four feet as goals (on its floating base), the page's chain is the one Node
 * reads from the same file (the feet at the page's θ), a drag of one foot's goal moves that foot
 * onto it while the other goals stay, and the panels show J, σ, κ of the right size. The Real
 * robot box opens it from the keyboard, on a fixed base with two tips; bad input shows its error
 * in the box and the character on screen stays; Copy link's address opens the robot in its pose
 * again. Screenshots: screenshots/character-urdf-solo12.png
 * and character-urdf-solo12-dragged.png (1366×768).
 */
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { axeSerious, nextFrames, REPO_ROOT, screenshot, withPage } from './harness.ts';
import { characterIk, characterReady } from './characterDriver.ts';
import { SOLO12, urdfCharacter, type URDFBase } from '../../src/robots/character.ts';
import { forwardKinematics } from '../../src/solver/index.ts';

const baseURL = inject('e2eBaseURL');
const TEXT = readFileSync(`${REPO_ROOT}/public/${SOLO12.address}`, 'utf8');

interface Eff {
  name: string;
  position: number[];
  goal: number[];
  error: number;
  status: string;
}
interface State {
  preset: string;
  custom: boolean;
  n: number;
  theta: number[];
  rows: number;
  sigma: number[];
  kappa: number;
  status: string;
  tolerance: number;
  rowBlocks: { name: string; rows: number }[];
  J: number[];
  effectors: Eff[];
}
interface Display {
  sigma: string[];
  sigmaValues: number[];
  kappaValue: number;
  effectors: { name: string; error: string }[];
}
type Ik = {
  floor(): number | null;
  state(): State;
  display(): Display;
  settle(): void;
  screenPosition(n: string, w: string): number[];
  link(): string | null;
};
const ik = <T>(page: Page, f: (k: Ik) => T) => characterIk<T>(page, f as (k: never) => T);
const text = (page: Page, id: string) => page.locator(`#${id}`).innerText();

/** Wait until the page shows the character `key` with n joints. */
async function characterIs(page: Page, key: string, n: number): Promise<void> {
  await page.waitForFunction(
    ([key, n]) => {
      const s = (window as unknown as { ik: Ik }).ik.state();
      return s.preset === key && s.n === n;
    },
    [key, n] as const,
    { timeout: 20_000, polling: 'raf' },
  );
}

/** The page's feet are Node's FK of the same file (tips, base) at the page's θ. */
function feetMatch(s: State, tips: readonly string[], base: URDFBase): void {
  const chain = urdfCharacter(TEXT, { tips, base }).custom.chain;
  const fk = forwardKinematics(chain, s.theta).effectors;
  expect(s.effectors.map((e) => e.name)).toEqual([...tips]);
  s.effectors.forEach((e, i) => {
    for (let c = 0; c < 3; c++) expect(e.position[c]).toBeCloseTo(fk[i].position[c], 12);
  });
}

/** The panels against the state: J m × n, its σ bars, the table's rows, the J sentence. */
async function panelsMatch(page: Page, s: State, tips: readonly string[]): Promise<void> {
  const d = await ik(page, (k) => k.display());
  expect(s.rows).toBe(3 * tips.length);
  expect(s.J.length).toBe(s.rows * s.n);
  expect(s.rowBlocks).toEqual(tips.map((name) => ({ name, rows: 3 })));
  // σ: min(m, n) values, each bar's number as the state's σ rounded
  expect(d.sigmaValues).toEqual(s.sigma);
  expect(d.sigma.length).toBe(Math.min(s.rows, s.n));
  expect(d.kappaValue).toBe(s.kappa);
  expect(Number.isFinite(s.kappa) && s.kappa >= 1).toBe(true);
  expect(await page.locator('#effectors tbody tr').count()).toBe(tips.length);
  expect(await text(page, 'jinfo')).toMatch(
    new RegExp(
      `^J is ${s.rows} × ${s.n}: ${tips.map((t) => `3 rows for ${t}`).join(', ')}\\. κ = σ_max/σ_min = `,
    ),
  );
}

describe.skipIf(!baseURL)('a real robot from URDF on the character page', () => {
  it('?urdf= opens the Solo 12: four feet as goals, a drag moves one foot onto its goal, the panels live', async () => {
    await withPage(`${baseURL}character.html?urdf=${SOLO12.address}`, async ({ page, open }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await characterReady(page);
      await characterIs(page, 'urdf-solo', 18);
      const s0 = await ik(page, (k) => k.state());
      expect(s0.custom).toBe(true);
      feetMatch(s0, SOLO12.tips, 'floating');
      await panelsMatch(page, s0, SOLO12.tips);
      expect(await text(page, 'urdf-status')).toBe(
        `solo: 18 joints (6 of them the floating base), 4 goals (FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT), read from ${SOLO12.address}. Links drawn as tubes between the joint origins (no meshes).`,
      );
      expect(await page.locator('#preset').inputValue()).toBe('urdf-solo');
      expect(await page.locator('#urdf-base').inputValue()).toBe('floating');
      expect(await axeSerious(page)).toEqual([]);
      // the floor grid under the feet (their soles are the lowest points), not through the body
      const floor = await ik(page, (k) => k.floor());
      const soles = Math.min(...s0.effectors.map((e) => e.position[2]));
      expect(floor).toBeCloseTo(soles, 9);
      await nextFrames(page, 4);
      await screenshot(page, 'character-urdf-solo12');
      // drag the front-left foot's goal up and to the right on screen
      const at = await ik(page, (k) => k.screenPosition('FL_FOOT', 'goal'));
      await page.mouse.move(at[0], at[1]);
      await page.mouse.down();
      for (let i = 1; i <= 10; i++) await page.mouse.move(at[0] + 4 * i, at[1] - 4 * i);
      await page.mouse.up();
      await ik(page, (k) => k.settle());
      const s1 = await ik(page, (k) => k.state());
      const moved = s1.effectors.map((e, i) =>
        Math.hypot(...e.goal.map((x, c) => x - s0.effectors[i].goal[c])),
      );
      expect(moved[0], 'FL_FOOT’s goal').toBeGreaterThan(0.02);
      for (let e = 1; e < 4; e++) expect(moved[e], s1.effectors[e].name).toBe(0);
      // the foot followed: on its goal to the model's tolerance, and it moved
      expect(s1.effectors[0].error).toBeLessThan(s1.tolerance);
      const footMoved = Math.hypot(
        ...s1.effectors[0].position.map((x, c) => x - s0.effectors[0].position[c]),
      );
      expect(footMoved).toBeGreaterThan(0.02);
      for (const e of s1.effectors) expect(e.status, e.name).toBe('reached');
      feetMatch(s1, SOLO12.tips, 'floating');
      await nextFrames(page, 4);
      await panelsMatch(page, await ik(page, (k) => k.state()), SOLO12.tips);
      await screenshot(page, 'character-urdf-solo12-dragged');
      // Copy link's address: the file, its tips and base, and the pose, which a new page opens
      const href = (await ik(page, (k) => k.link()))!;
      const q = new URL(href).searchParams;
      expect([q.get('urdf'), q.get('tips'), q.get('base'), q.has('preset')]).toEqual([
        SOLO12.address,
        SOLO12.tips.join(','),
        'floating',
        false,
      ]);
      const again = await open(href);
      await characterReady(again);
      await characterIs(again, 'urdf-solo', 18);
      await again.waitForFunction(
        (theta) =>
          (window as unknown as { ik: Ik }).ik
            .state()
            .theta.every((x, j) => Math.abs(x - theta[j]) < 1e-12),
        s1.theta,
        { timeout: 20_000, polling: 'raf' },
      );
      const s2 = await ik(again, (k) => k.state());
      s2.effectors.forEach((e, i) => expect(e.goal).toEqual(s1.effectors[i].goal));
    });
  }, 120_000);

  it('the Real robot box from the keyboard: the Solo 12, then two feet on a fixed base (J 6 × 6)', async () => {
    await withPage(`${baseURL}character.html?preset=humanoid`, async ({ page }) => {
      await characterReady(page);
      await page.focus('#urdf-box > summary');
      await page.keyboard.press('Enter');
      await page.focus('#urdf-open-bundled');
      await page.keyboard.press('Enter');
      await characterIs(page, 'urdf-solo', 18);
      // the address, tips and base fields say what is shown; a fixed base and two tips
      expect(await page.locator('#urdf-tips').inputValue()).toBe(SOLO12.tips.join(', '));
      await page.fill('#urdf-tips', 'FL_FOOT, HR_FOOT');
      await page.selectOption('#urdf-base', 'fixed');
      await page.focus('#urdf-open');
      await page.keyboard.press('Enter');
      await characterIs(page, 'urdf-solo', 6);
      const s = await ik(page, (k) => k.state());
      feetMatch(s, ['FL_FOOT', 'HR_FOOT'], 'fixed');
      await panelsMatch(page, s, ['FL_FOOT', 'HR_FOOT']);
      // a fixed base: each leg moves only its own foot, so J is block-diagonal (the FL rows are
      // 0 in the HR leg's columns and back)
      for (let r = 0; r < 6; r++)
        for (let c = 0; c < 6; c++)
          if (r < 3 !== c < 3) expect(s.J[r * 6 + c], `J[${r}][${c}]`).toBe(0);
      // back to a preset and to the robot from the select
      await page.selectOption('#preset', 'ytree');
      await characterIs(page, 'ytree', (await ik(page, (k) => k.state())).n);
      expect((await ik(page, (k) => k.state())).preset).toBe('ytree');
      await page.selectOption('#preset', 'urdf-solo');
      await characterIs(page, 'urdf-solo', 6);
      expect(await axeSerious(page)).toEqual([]);
    });
  }, 120_000);

  it('bad input: an address that is not http(s), a file that is not URDF, an unknown tip; each error in the box, the character stays', async () => {
    await withPage(
      `${baseURL}character.html?preset=ytree&urdf=${SOLO12.address}&tips=FL_FOOT,TAIL`,
      async ({ page }) => {
        await characterReady(page);
        await expect
          .poll(() => text(page, 'urdf-error'), { timeout: 20_000 })
          .toMatch(
            /^Not opened: line 6: <robot name="solo"> has no <link name="TAIL"> to be the tip .*\. The character on screen stays\.$/,
          );
        expect(await page.locator('#urdf-box').getAttribute('open')).not.toBeNull();
        expect((await ik(page, (k) => k.state())).preset).toBe('ytree');
        // (another site opens when its server sends CORS: the fetch is the playground's, tested in urdf.e2e)
        await page.fill('#urdf-url', 'ftp://example.com/robot.urdf');
        await page.fill('#urdf-tips', '');
        await page.click('#urdf-open');
        await expect
          .poll(() => text(page, 'urdf-error'))
          .toMatch(
            /^Not opened: “ftp:\/\/example\.com\/robot\.urdf” is not an http\(s\) address\. The character on screen stays\.$/,
          );
        await page.fill('#urdf-url', 'robots/solo12/NOTICE.txt');
        await page.click('#urdf-open');
        await expect
          .poll(() => text(page, 'urdf-error'))
          .toMatch(/^Not opened: line 1: the file is not well-formed XML: /);
        expect((await ik(page, (k) => k.state())).preset).toBe('ytree');
        await screenshot(page, 'character-urdf-bad-input');
      },
    );
  }, 120_000);
});

/**
 * A real robot from URDF in the playground (issue 23): `?urdf=` opens a bundled file, the Real
 * robot box opens a bundled robot and changes its tip, and bad addresses or files show their
 * error in the box while the chain on screen stays. The page's chain is checked against the same
 * file read here in Node (its end effector at the page's θ), and its panels against its state.
 */
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import {
  axeSerious,
  nextFrames,
  REPO_ROOT,
  screenshot,
  waitForStableCanvas,
  withPage,
} from './harness.ts';
import {
  dist,
  type IkWindow,
  ikState,
  toScreen,
  waitForArmOnGoal,
  waitForIk,
  waitForSettled,
} from './ik-contract.ts';
import { chainFromURDF } from '../../src/robots/index.ts';
import { createChain, forwardKinematics } from '../../src/solver/index.ts';

const baseURL = inject('e2eBaseURL');
type W = IkWindow;

const PANDA = 'robots/panda/panda_arm_hand.urdf';
const IIWA = 'robots/iiwa14/iiwa14_no_collision.urdf';

/** The chain the Node side reads from the same file. */
const nodeChain = (file: string, tip: string) =>
  createChain(chainFromURDF(readFileSync(`${REPO_ROOT}/public/${file}`, 'utf8'), { tip }));

/** Wait until the page's chain is `name` with n joints. */
async function chainIs(page: Page, name: string, n: number): Promise<void> {
  await page.waitForFunction(
    ([name, n]) => {
      const c = (window as unknown as W).ik.chain;
      return c.name === name && c.n === n;
    },
    [name, n] as const,
    { timeout: 20_000, polling: 'raf' },
  );
}

/** The page's end effector is the Node chain's FK at the page's θ. */
async function endEffectorMatches(page: Page, file: string, tip: string): Promise<void> {
  const s = await ikState(page);
  const E = forwardKinematics(nodeChain(file, tip), s.theta).position;
  for (let c = 0; c < 3; c++) expect(s.endEffector[c]).toBeCloseTo(E[c], 12);
}

const text = (page: Page, id: string) => page.locator(`#${id}`).innerText();

describe.skipIf(!baseURL)('a real robot from URDF in the playground', () => {
  it('?urdf= opens the Panda: its joints from the file, the goal reached by dragging, the panels live', async () => {
    await withPage(`${baseURL}?urdf=${PANDA}&tip=panda_hand`, async ({ page }) => {
      await waitForIk(page);
      await chainIs(page, 'panda', 7);
      expect(await page.evaluate(() => (window as unknown as W).ik.preset)).toBe('custom');
      await endEffectorMatches(page, PANDA, 'panda_hand');
      expect(await text(page, 'urdf-status')).toMatch(
        /^panda: 7 joints \(panda_joint1 … panda_joint7\) from the root link panda_link0 to the tip panda_hand/,
      );
      // the tip list offers the links a chain can end on (not the root, panda_link0)
      const tips = await page.locator('#urdf-tip option').allInnerTexts();
      expect(tips).toContain('panda_rightfinger');
      expect(tips).not.toContain('panda_link0');
      expect(await page.locator('#urdf-tip').inputValue()).toBe('panda_hand');
      // pose it by dragging the goal G toward the hand of a nearby pose (the drag moves G in the
      // view's plane through it, so G lands near that point, not on it)
      const s0 = await waitForSettled(page);
      const target = forwardKinematics(
        nodeChain(PANDA, 'panda_hand'),
        s0.theta.map((t, j) => t + (j % 2 === 0 ? 0.25 : -0.2)),
      ).position;
      const from = await toScreen(page, s0.goal);
      const to = await toScreen(page, target);
      expect(Math.hypot(to.x - from.x, to.y - from.y), 'drag length in px').toBeGreaterThan(30);
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      await page.mouse.move(from.x + (to.x - from.x) * 0.1, from.y + (to.y - from.y) * 0.1, {
        steps: 3,
      });
      await page.mouse.move(to.x, to.y, { steps: 12 });
      await nextFrames(page, 2);
      await page.mouse.up();
      await waitForArmOnGoal(page, 1e-3);
      const s1 = await ikState(page);
      expect(dist(s1.goal, s0.goal), 'the goal moved').toBeGreaterThan(0.05);
      await endEffectorMatches(page, PANDA, 'panda_hand');
      // the panels show the state: σ and κ as the record has them
      const both = await page.waitForFunction(
        () => {
          const ik = (window as unknown as W).ik;
          const s = ik.state(),
            d = ik.display();
          return d.version === s.version ? JSON.stringify({ s, d }) : false;
        },
        undefined,
        { timeout: 20_000, polling: 'raf' },
      );
      const { s, d } = JSON.parse((await both.jsonValue()) as string);
      expect(d.sigma).toEqual(s.record.sigma);
      expect(d.kappa).toBe(s.record.kappa);
      expect(s.record.sigma.length).toBe(3);
      await waitForStableCanvas(page);
      await screenshot(page, 'urdf-panda');
    });
  });

  it('the Real robot box: a bundled robot opens, its tip list changes the tip, and the box passes axe', async () => {
    await withPage(`${baseURL}?preset=arm7`, async ({ page }) => {
      await waitForIk(page);
      await page.locator('#urdf-box > summary').click();
      await page.selectOption('#urdf-bundled', IIWA);
      await page.click('#urdf-open-bundled');
      await chainIs(page, 'iiwa14', 7);
      await endEffectorMatches(page, IIWA, 'iiwa_link_ee');
      const tips = await page.locator('#urdf-tip option').allInnerTexts();
      expect(tips).toContain('iiwa_link_ee_kuka');
      expect(tips).not.toContain('base');
      expect(await page.locator('#urdf-tip').inputValue()).toBe('iiwa_link_ee');
      await page.selectOption('#urdf-tip', 'iiwa_link_7');
      await page.waitForFunction(
        () =>
          document.querySelector('#urdf-status')!.textContent!.includes('to the tip iiwa_link_7'),
        undefined,
        { timeout: 10_000 },
      );
      await endEffectorMatches(page, IIWA, 'iiwa_link_7');
      expect(await axeSerious(page)).toEqual([]);
      await waitForStableCanvas(page);
      await screenshot(page, 'urdf-iiwa-box');
    });
  });

  it('bad input shows its error in the box, and the chain on screen stays', async () => {
    await withPage(`${baseURL}?preset=arm7`, async ({ page }) => {
      await waitForIk(page);
      await page.locator('#urdf-box > summary').click();
      // another site: refused before any request
      await page.fill('#urdf-url', 'https://example.com/robot.urdf');
      await page.click('#urdf-open');
      await expect
        .poll(() => text(page, 'urdf-error'))
        .toMatch(
          /^Not opened: only files on this site are opened .* is on https:\/\/example\.com\. The chain on screen stays\.$/,
        );
      expect((await ikState(page)).chain.name).toBe('arm7');
      // a file of this site that is not URDF (the Panda's licence): the line and what is wrong
      await page.fill('#urdf-url', 'robots/panda/LICENSE');
      await page.click('#urdf-open');
      await expect
        .poll(() => text(page, 'urdf-error'))
        .toMatch(
          /^Not opened: line 1: the file is not well-formed XML: text "Apache License" outside the root element\. The chain on screen stays\.$/,
        );
      expect((await ikState(page)).chain.name).toBe('arm7');
      await screenshot(page, 'urdf-bad-input');
    });
  });

  it('?urdf= with a bad tip: the error names the robot element and line, and the preset stays', async () => {
    await withPage(`${baseURL}?preset=puma6&urdf=${PANDA}&tip=nowhere`, async ({ page }) => {
      await waitForIk(page);
      await expect
        .poll(() => text(page, 'urdf-error'))
        .toMatch(
          /^Not opened: line 7: <robot name="panda"> has no <link name="nowhere"> to be the tip/,
        );
      expect(await page.locator('#urdf-box').getAttribute('open')).not.toBeNull();
      expect((await ikState(page)).chain.name).toBe('puma6');
    });
  });
});

/**
 * URDF robots with mimic joints in the pages (issue 23): a joint that follows another (q = a·θ + b)
 * has no slider and no column of its own, and moves with its leader. The playground opens
 * tests/data/urdf/mimic-arm.urdf (6 joints, 3 coordinates) through Open URDF…; the character page
 * opens tests/data/urdf/mimic-gripper.urdf with both fingertips as goals (8 joints, 4 coordinates)
 * through `?urdf=`, served to the page by a route (the test robots are not part of the site). Both
 * pages' chains are checked against the same file read here in Node, and their panels against
 * their state. Screenshots: screenshots/urdf-mimic-arm.png, character-urdf-mimic-gripper.png.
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
import { characterIk, characterReady } from './characterDriver.ts';
import { type IkWindow, ikState, waitForArmOnGoal, waitForIk } from './ik-contract.ts';
import { chainFromURDF } from '../../src/robots/index.ts';
import { createChain, forwardKinematics } from '../../src/solver/index.ts';

const baseURL = inject('e2eBaseURL');
const ARM = `${REPO_ROOT}/tests/data/urdf/mimic-arm.urdf`;
const GRIPPER = `${REPO_ROOT}/tests/data/urdf/mimic-gripper.urdf`;
const GRIPPER_TIPS = ['left_tip', 'right_tip'];

const text = (page: Page, id: string) => page.locator(`#${id}`).innerText();

describe.skipIf(!baseURL)('URDF robots with mimic joints', () => {
  it('the playground: 6 joints, 3 sliders (a follower moves with its leader), J 3 columns wide, the goal reached', async () => {
    const node = createChain(chainFromURDF(readFileSync(ARM, 'utf8'), { tip: 'tool' }));
    expect([node.jointCount, node.n]).toEqual([6, 3]);
    await withPage(`${baseURL}?preset=arm7`, async ({ page }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await waitForIk(page);
      await page.locator('#urdf-box > summary').click();
      await page.setInputFiles('#urdf-file', ARM);
      await page.waitForFunction(
        () => {
          const c = (window as unknown as IkWindow).ik.chain;
          return c.name === 'mimic-arm' && c.n === 3;
        },
        undefined,
        { timeout: 20_000, polling: 'raf' },
      );
      expect(await text(page, 'urdf-status')).toMatch(
        /^mimic-arm: 6 joints \(swivel … wrist, 3 of them following another \(mimic\): 3 coordinates\) from the root link world to the tip tool/,
      );
      // one slider per coordinate, named for its leader and the joints that follow it
      const sliders = await page.locator('[data-joint]').allInnerTexts();
      expect(sliders).toHaveLength(3);
      expect(sliders.join('\n')).toMatch(/θ1 shoulder \+ slide \(rad\)/);
      expect(sliders.join('\n')).toMatch(/θ3 wrist \+ swivel \(rad\)/);
      // the page's end effector is Node's FK at the page's θ (the followers at a·θ + b)
      const s0 = await ikState(page);
      expect(s0.theta).toHaveLength(3);
      const E = forwardKinematics(node, s0.theta).position;
      for (let c = 0; c < 3; c++) expect(s0.endEffector[c]).toBeCloseTo(E[c], 12);
      // a goal the arm can reach: Node's FK of a pose within the coordinates' ranges
      const target = forwardKinematics(node, [0.6, -0.8, 0.9]).position;
      await page.evaluate((g) => (window as unknown as IkWindow).ik.setGoal(g), target);
      await waitForArmOnGoal(page, 1e-6);
      const s1 = await ikState(page);
      const E1 = forwardKinematics(node, s1.theta).position;
      for (let c = 0; c < 3; c++) expect(E1[c]).toBeCloseTo(target[c], 6);
      s1.theta.forEach((t, j) => {
        expect(t).toBeGreaterThanOrEqual(node.lower[j]);
        expect(t).toBeLessThanOrEqual(node.upper[j]);
      });
      // J and σ as the record has them: 3 rows, 3 columns
      const sigmas = await page.evaluate(
        () => (window as unknown as IkWindow).ik.state().record.sigma.length,
      );
      expect(sigmas).toBe(3);
      // the J table: a header cell per coordinate (and the row labels' column)
      await page.waitForFunction(
        () => document.querySelectorAll('table.jacobian tbody tr').length > 0,
        undefined,
        { timeout: 20_000 },
      );
      const heads = await page.locator('table.jacobian thead th').allInnerTexts();
      expect(heads.filter((h) => /θ|^\d|shoulder|elbow|wrist/.test(h)).length).toBe(3);
      // the footer counts the joints and the coordinates
      await page.waitForFunction(
        () =>
          /^mimic-arm: 6 joints \(3 coordinates\) · /.test(
            document.getElementById('stats')!.textContent ?? '',
          ),
        undefined,
        { timeout: 20_000 },
      );
      await waitForStableCanvas(page);
      expect(await axeSerious(page)).toEqual([]);
      await screenshot(page, 'urdf-mimic-arm');
    });
  });

  it('the character page: a gripper whose fingers follow one joint, both fingertips as goals, J 6 × 4', async () => {
    const node = createChain(chainFromURDF(readFileSync(GRIPPER, 'utf8'), { tips: GRIPPER_TIPS }));
    expect([node.jointCount, node.n]).toEqual([8, 4]);
    await withPage(`${baseURL}character.html`, async ({ context, open }) => {
      await context.route('**/test-robots/mimic-gripper.urdf', (route) =>
        route.fulfill({ body: readFileSync(GRIPPER, 'utf8'), contentType: 'application/xml' }),
      );
      const page = await open(
        `${baseURL}character.html?urdf=test-robots/mimic-gripper.urdf&tips=${GRIPPER_TIPS.join(',')}&base=fixed`,
      );
      await page.setViewportSize({ width: 1366, height: 768 });
      await characterReady(page);
      type S = {
        custom: boolean;
        n: number;
        theta: number[];
        rows: number;
        sigma: number[];
        kappa: number;
        effectors: { name: string; position: number[] }[];
      };
      await page.waitForFunction(
        () => {
          const s = (window as unknown as { ik: { state(): S } }).ik.state();
          return s.custom && s.n === 4;
        },
        undefined,
        { timeout: 20_000, polling: 'raf' },
      );
      expect(await text(page, 'urdf-status')).toMatch(
        /^mimic-gripper: 8 joints, 4 of them following another \(mimic\): 4 coordinates, 2 goals \(left_tip, right_tip\)/,
      );
      const s = await characterIk<S>(page, ((k: { state(): S }) => k.state()) as (k: never) => S);
      const fk = forwardKinematics(node, s.theta).effectors;
      expect(s.effectors.map((e) => e.name)).toEqual(GRIPPER_TIPS);
      s.effectors.forEach((e, i) => {
        for (let c = 0; c < 3; c++) expect(e.position[c]).toBeCloseTo(fk[i].position[c], 12);
      });
      expect([s.rows, s.sigma.length]).toEqual([6, 4]);
      expect(await text(page, 'jinfo')).toMatch(
        /^J is 6 × 4: 3 rows for left_tip, 3 rows for right_tip\./,
      );
      expect(await axeSerious(page)).toEqual([]);
      await nextFrames(page, 4);
      await screenshot(page, 'character-urdf-mimic-gripper');
    });
  });
});

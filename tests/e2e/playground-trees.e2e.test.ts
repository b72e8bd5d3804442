/**
 * The playground opens a tree (issue 20: one model for every page): ?preset=humanoid shows every
 * goal, each draggable with the mouse, an effector clicked is pinned, the panel tells the truth
 * about the stacked J (κ recomputed here in Node from Θ with the solver's Jacobian and ml-matrix's
 * SVD), and the page's link reopens the pose, goals and pins exactly.
 * Screenshots: screenshots/playground-tree-<preset>-<width>.png.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { Matrix, SingularValueDecomposition } from 'ml-matrix';
import { axeSerious, nextFrames, screenshot, waitForStableCanvas, withPage } from './harness.ts';
import { waitForIk } from './ik-contract.ts';
import { characterIk } from './characterDriver.ts';
import { anyPresetByKey, createChain, jacobian } from '../../src/solver/index.ts';

const baseURL = inject('e2eBaseURL');

interface TreeState {
  version: number;
  theta: number[];
  goal: number[] | null;
  form: string;
  pinsFirst: boolean;
  record: { status: string; kappa: number | null; sigma: number[] };
  effectors: {
    name: string;
    position: number[];
    goal: number[];
    error: number;
    status: string;
    pinned: boolean;
  }[];
}
type TreeIk = {
  state(): TreeState;
  display(): { version: number; kappa: number | null; sigma: number[]; statusText: string };
  toScreen(p: number[]): { x: number; y: number };
  stateURL(): string;
  pin(name: string, on: boolean): void;
  solve(): unknown;
};
/** f(window.ik) in the page (the character driver's, typed for the playground's tree). */
const ik = <T>(page: Page, f: (k: TreeIk) => T): Promise<T> =>
  characterIk<T>(page, f as (ik: never) => unknown);

/** The state once the panel has drawn it. */
async function settled(page: Page): Promise<{ s: TreeState; d: ReturnType<TreeIk['display']> }> {
  const h = await page.waitForFunction(
    () => {
      const k = (window as unknown as { ik: TreeIk }).ik,
        s = k.state(),
        d = k.display();
      return s.record.status !== 'running' && d.version === s.version
        ? JSON.stringify({ s, d })
        : false;
    },
    undefined,
    { timeout: 30_000, polling: 'raf' },
  );
  return JSON.parse((await h.jsonValue()) as string);
}

/** κ of the stacked position rows of every effector at Θ, from scratch, by ml-matrix's SVD. */
function kappaOf(preset: string, theta: number[], pinned: boolean[]): number {
  const chain = createChain(anyPresetByKey(preset).spec),
    n = chain.n;
  const J6 = jacobian(chain, theta); // every effector's 6 rows
  const rows: number[][] = [];
  chain.effectors.names.forEach((_, e) => {
    for (let r = 0; r < (pinned[e] ? 6 : 3); r++)
      rows.push(Array.from(J6.subarray((6 * e + r) * n, (6 * e + r + 1) * n)));
  });
  const sv = new SingularValueDecomposition(new Matrix(rows), { autoTranspose: true }).diagonal;
  return sv[0] / sv[sv.length - 1];
}

describe.skipIf(!baseURL)('the playground with a tree', () => {
  it('humanoid: every goal shown on its effector, a goal dragged by the mouse is reached, an effector clicked is pinned, κ is κ(Θ), the link reopens it', async () => {
    await withPage(`${baseURL}?preset=humanoid`, async ({ page, open }) => {
      await page.setViewportSize({ width: 1366, height: 768 });
      await waitForIk(page);
      await waitForStableCanvas(page);
      let { s, d } = await settled(page);
      expect(s.form).toBe('several');
      expect(s.goal).toBeNull();
      expect(s.effectors.map((e) => e.name)).toEqual([
        'head',
        'left hand',
        'right hand',
        'left foot',
        'right foot',
      ]);
      for (const e of s.effectors) {
        expect(Math.hypot(...e.goal.map((g, c) => g - e.position[c]))).toBeLessThan(1e-12);
        expect(e.status).toBe('reached');
      }
      expect(d.statusText).toMatch(/^converged: 5 of 5 goals reached/);
      await screenshot(page, 'playground-tree-humanoid-1366');

      // drag the left hand's goal with the mouse, 60 px right and 40 px up
      const hand = s.effectors[1],
        before = s.effectors.map((e) => e.goal);
      const at = await ik(page, (k) => k.toScreen(k.state().effectors[1].goal));
      await page.mouse.move(at.x, at.y);
      await page.mouse.down();
      await page.mouse.move(at.x + 60, at.y - 40, { steps: 10 });
      await page.mouse.up();
      await nextFrames(page, 2);
      ({ s, d } = await settled(page));
      const moved = s.effectors[1];
      expect(Math.hypot(...moved.goal.map((g, c) => g - hand.goal[c]))).toBeGreaterThan(0.05);
      expect(s.record.status).toBe('converged');
      expect(d.statusText).toMatch(/^converged: 5 of 5 goals reached/);
      for (const e of s.effectors) expect(e.error, e.name).toBeLessThan(1e-6);
      // the others kept their goals
      for (const i of [0, 2, 3, 4]) expect(s.effectors[i].goal).toEqual(before[i]);

      // click the left foot (its goal ring covers it): it is pinned
      const foot = await ik(page, (k) => k.toScreen(k.state().effectors[3].position));
      await page.mouse.click(foot.x, foot.y);
      await nextFrames(page, 2);
      ({ s, d } = await settled(page));
      expect(s.effectors[3].pinned).toBe(true);

      // the panel: κ and σ as the state says, and κ recomputed from Θ here
      expect(d.kappa).toBe(s.record.kappa);
      expect(d.sigma).toEqual(s.record.sigma);
      const k = kappaOf(
        'humanoid',
        s.theta,
        s.effectors.map((e) => e.pinned),
      );
      expect(Math.abs(s.record.kappa! - k) / k).toBeLessThan(1e-9);
      expect(await axeSerious(page)).toEqual([]);

      // the link: the same Θ, goals and pins, bit for bit
      const url = await ik(page, (k2) => k2.stateURL());
      const again = await open(url);
      await waitForIk(again);
      const s2 = (await settled(again)).s;
      expect(s2.theta).toEqual(s.theta);
      expect(s2.effectors.map((e) => [e.goal, e.pinned])).toEqual(
        s.effectors.map((e) => [e.goal, e.pinned]),
      );
    });
  });

  it.each([
    ['humanoid', 390, 844],
    ['luxo', 1366, 768],
  ] as const)('%s at %i px: drawn, the legend names every effector', async (preset, w, h) => {
    await withPage(`${baseURL}?preset=${preset}`, async ({ page }) => {
      await page.setViewportSize({ width: w, height: h });
      await waitForIk(page);
      await waitForStableCanvas(page);
      const { s } = await settled(page);
      const legend = (await page.locator('.scene-legend').textContent()) ?? '';
      for (const e of s.effectors) expect(legend).toContain(e.name);
      await screenshot(page, `playground-tree-${preset}-${w}`);
    });
  });

  it('a tree link’s bad goals are refused, naming goals, and the goals stay on the effectors', async () => {
    await withPage(`${baseURL}?preset=ytree&goals=1,2,3&method=ccd`, async ({ page }) => {
      await waitForIk(page);
      const { s } = await settled(page);
      expect(s.form).toBe('several');
      for (const e of s.effectors) expect(e.error).toBeLessThan(1e-12);
      const text = await page.locator('#notice').innerText();
      expect(text).toContain('“goals”');
      expect(text).toContain('“method”');
    });
  });
});

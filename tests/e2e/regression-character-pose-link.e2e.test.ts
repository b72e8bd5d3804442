/**
 * Regression (issue 20: every link a page makes reopens what it was made from), in Chromium: the
 * character page's Copy link opened a posed humanoid at its home pose. The link now carries the
 * pose (?pose=, CharacterModel.poseLink): a goal dragged, a foot pinned, pins first on, the link
 * opened in another page shows the same θ, goals, pins and toggles; a tampered pose is refused
 * with a notice naming “pose”, and the page shows the home pose.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { withPage } from './harness.ts';
import { characterIk, characterReady } from './characterDriver.ts';

const baseURL = inject('e2eBaseURL');
const ik = <T>(page: Page, f: string) => characterIk<T>(page, f);

interface Shown {
  theta: number[];
  effectors: { name: string; goal: number[]; pinned: boolean }[];
  safeguards: string[];
}
const shown = (page: Page) =>
  ik<Shown>(
    page,
    `(k) => { const s = k.state(); return { theta: Array.from(s.theta), effectors: s.effectors.map((e) => ({ name: e.name, goal: e.goal, pinned: e.pinned })), safeguards: s.safeguards }; }`,
  );

describe.skipIf(!baseURL)(
  'regression: the character page’s link reopens its pose (issue 20)',
  () => {
    it('humanoid: goal dragged, a foot pinned, pins first: the link opens the same θ, goals, pins and toggles; a tampered pose is named', async () => {
      await withPage(`${baseURL}character.html?preset=humanoid`, async ({ page, open }) => {
        await characterReady(page);
        await ik(
          page,
          `(k) => {
          const h = k.effectors().find((e) => e.name === 'left hand');
          k.pin('left foot', true);
          k.setPinsFirst(true);
          k.setGoal('left hand', [h.position[0] + 0.15, h.position[1] - 0.1, h.position[2] + 0.2]);
          k.settle();
        }`,
        );
        const before = await shown(page);
        expect(before.effectors.find((e) => e.name === 'left foot')!.pinned).toBe(true);
        const link = await ik<string>(page, '(k) => k.link()');
        expect(link).toContain('pose=');
        const p2 = await open(link);
        await characterReady(p2);
        expect(await shown(p2)).toEqual(before);
        // a tampered pose: named in the notice, and the home pose shown
        const p3 = await open(link.replace(/pose=1/, 'pose=7'));
        await characterReady(p3);
        expect(await p3.textContent('#status')).toMatch(/pose was not loaded \(pose: /);
        const home = await shown(p3);
        expect(home.effectors.every((e) => !e.pinned)).toBe(true);
        expect(home.theta).not.toEqual(before.theta);
        console.log(
          `character pose link: ${link.length} characters; reopened θ equal in all ${before.theta.length} joints`,
        );
      });
    }, 120_000);
  },
);

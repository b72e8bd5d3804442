/**
 * Regression (issue 20): the character page now opens serial presets, and a planar chain's goal
 * was dragged in the plane facing the camera, as a spatial chain's: the camera looks down on the
 * plane at an angle, so any drag with a vertical component took the goal off the chain's plane
 * z = 0 and the goal became unreachable ('off-plane'). The goal is dragged in the chain's plane
 * now, as on the playground.
 */
import { describe, expect, inject, it } from 'vitest';
import { nextFrames, withPage } from './harness.ts';
import { characterIk, characterReady } from './characterDriver.ts';

const baseURL = inject('e2eBaseURL');

interface Ik {
  effectors(): { name: string; goal: number[]; status: string }[];
  screenPosition(name: string, what: 'effector' | 'goal'): [number, number];
  state(): { record: { status: string } };
}

describe.skipIf(!baseURL)('regression: a planar chain’s goal is dragged in its plane', () => {
  it('planar3 on the character page: a drag up and to the side keeps the goal at z = 0, and it is reached', async () => {
    await withPage(`${baseURL}character.html?preset=planar3`, async ({ page }) => {
      await characterReady(page, 4);
      const at = await characterIk<[number, number]>(page, (k: Ik) =>
        k.screenPosition('tool', 'goal'),
      );
      await page.mouse.move(at[0], at[1]);
      await page.mouse.down();
      await page.mouse.move(at[0] - 30, at[1] + 40, { steps: 8 });
      await page.mouse.up();
      await nextFrames(page, 30);
      const after = await characterIk<{ goal: number[]; status: string; run: string }>(
        page,
        (k: Ik) => ({
          goal: k.effectors()[0].goal,
          status: k.effectors()[0].status,
          run: k.state().record.status,
        }),
      );
      expect(Math.abs(after.goal[2])).toBeLessThan(1e-12);
      expect(Math.hypot(after.goal[0], after.goal[1])).toBeGreaterThan(0.1);
      expect(after.run).not.toBe('unreachable');
    });
  });
});

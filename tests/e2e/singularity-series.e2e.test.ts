/**
 * The lecture's central demonstration, on screen: the two-link arm (l₁ = 1, l₂ = 0.7, reach 1.7),
 * its goal dragged out across the boundary of the workspace in small steps. With damping off
 * (the pseudoinverse, the lecture's iteration), the joints jump by radians in single iterations
 * near the straight pose and the arm visibly jerks; with DLS the same drag is held, and every
 * iteration is a small step. A screenshot of each position goes to screenshots/series-*.png.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { nextFrames, screenshot, withPage } from './harness.ts';
import { type IkWindow, waitForIk } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');
/** Goal distances from the base, across the reach 1.7, along the direction θ = 0.3. */
const RADII = [1.55, 1.62, 1.66, 1.69, 1.71, 1.74, 1.8, 1.9, 2.05, 2.2];
const ANGLE = 0.3;

interface Series {
  largestStep: number;
  poses: number[][];
  statuses: string[];
}

/** Drag the goal along RADII (one ik.setGoal per position, iterated until the solve stops). */
async function drag(page: Page, name: string): Promise<Series> {
  await page.evaluate(() => {
    const w = window as unknown as IkWindow & {
      __largest: number;
      ik: {
        model: {
          subscribeIterations(cb: (a: { dThetaNorm: number; status: string }) => void): void;
        };
      };
    };
    w.__largest = 0;
    w.ik.model.subscribeIterations((a) => {
      if (a.status === 'running') w.__largest = Math.max(w.__largest, a.dThetaNorm);
    });
  });
  const poses: number[][] = [],
    statuses: string[] = [];
  for (const [i, r] of RADII.entries()) {
    await page.evaluate((g) => (window as unknown as IkWindow).ik.setGoal(g), [
      r * Math.cos(ANGLE),
      r * Math.sin(ANGLE),
      0,
    ] as [number, number, number]);
    await page.waitForFunction(
      () => (window as unknown as IkWindow).ik.state().record.status !== 'running',
      undefined,
      { timeout: 20_000, polling: 'raf' },
    );
    await nextFrames(page, 3);
    await screenshot(page, `series-${name}-${String(i).padStart(2, '0')}-r${r}`);
    const s = await page.evaluate(() => (window as unknown as IkWindow).ik.state());
    poses.push(s.theta);
    statuses.push(s.record.status);
  }
  const largestStep = await page.evaluate(
    () => (window as unknown as { __largest: number }).__largest,
  );
  return { largestStep, poses, statuses };
}

/** The largest change of a joint between two consecutive positions of the drag (rad). */
function largestJump(poses: number[][]): number {
  let m = 0;
  for (let i = 1; i < poses.length; i++)
    for (let j = 0; j < poses[i].length; j++)
      m = Math.max(m, Math.abs(poses[i][j] - poses[i - 1][j]));
  return m;
}

describe.skipIf(!baseURL)('the singularity, dragged across (planar2)', () => {
  it('damping off: single pseudoinverse steps of radians, and the arm jerks between positions', async () => {
    await withPage(
      `${baseURL}?preset=planar2&method=pinv&theta=0.3,0.9&goal=1.4,0.43,0`,
      async ({ page }) => {
        await waitForIk(page);
        const s = await drag(page, 'pinv');
        console.log(
          `pinv: largest iteration ‖dΘ‖ ${s.largestStep.toFixed(3)} rad, largest jump between positions ${largestJump(s.poses).toFixed(3)} rad, statuses ${s.statuses.join(', ')}`,
        );
        expect(s.largestStep).toBeGreaterThan(2);
        expect(largestJump(s.poses)).toBeGreaterThan(1);
        expect(s.statuses.slice(-3)).toEqual(['unreachable', 'unreachable', 'unreachable']);
      },
    );
  });

  it('DLS: the same drag is held, every iteration small, the arm stretched toward the goal', async () => {
    await withPage(
      `${baseURL}?preset=planar2&method=dls&theta=0.3,0.9&goal=1.4,0.43,0`,
      async ({ page }) => {
        await waitForIk(page);
        const s = await drag(page, 'dls');
        console.log(
          `dls: largest iteration ‖dΘ‖ ${s.largestStep.toFixed(3)} rad, largest jump between positions ${largestJump(s.poses).toFixed(3)} rad, statuses ${s.statuses.join(', ')}`,
        );
        expect(s.largestStep).toBeLessThan(0.6);
        expect(largestJump(s.poses)).toBeLessThan(0.6);
        // out past the reach the arm is straight (θ₂ ≈ 0) and points at the goal (θ₁ ≈ 0.3)
        const last = s.poses[s.poses.length - 1];
        expect(Math.abs(last[1])).toBeLessThan(0.05);
        expect(Math.abs(last[0] - ANGLE)).toBeLessThan(0.05);
        expect(s.statuses[s.statuses.length - 1]).toBe('unreachable');
      },
    );
  });
});

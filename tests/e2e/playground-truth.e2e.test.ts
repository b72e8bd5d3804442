/**
 * Regressions: what the playground showed that was not true for the state on screen. Each test
 * is one defect seen in the first version (each page kept its own copy of the rules), checked
 * through ik.display() (what the widgets rendered) against ik.state() and against numbers
 * recomputed here with the solver.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { nextFrames, withPage } from './harness.ts';
import {
  type ContractDisplay,
  type ContractState,
  type IkWindow,
  taskKappa,
  waitForIk,
} from './ik-contract.ts';
import { createChain, defaultLambda, presetByKey } from '../../src/solver/index.ts';

const baseURL = inject('e2eBaseURL');
type W = IkWindow;

async function settled(page: Page): Promise<{ s: ContractState; d: ContractDisplay }> {
  const h = await page.waitForFunction(
    () => {
      const ik = (window as unknown as W).ik;
      const s = ik.state(),
        d = ik.display();
      return d.version === s.version && d.filterVersion === s.version && d.chartLabels.length > 0
        ? JSON.stringify({ s, d })
        : false;
    },
    undefined,
    { timeout: 20_000, polling: 'raf' },
  );
  return JSON.parse((await h.jsonValue()) as string);
}

/** Settled, and the solve over (live mode). */
async function solved(page: Page): Promise<{ s: ContractState; d: ContractDisplay }> {
  await page.waitForFunction(
    () => (window as unknown as W).ik.state().record.status !== 'running',
    undefined,
    { timeout: 20_000, polling: 'raf' },
  );
  return settled(page);
}

const key = async (page: Page, k: string) => {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press(k);
};

describe.skipIf(!baseURL)('the playground shows what is true', () => {
  it('damping off (d) is the lecture’s step: no safeguard is on, and the panel says so', async () => {
    await withPage(`${baseURL}?preset=planar2`, async ({ page }) => {
      await waitForIk(page);
      await key(page, 'd');
      const { s, d } = await settled(page);
      expect(s.method).toBe('pinv');
      expect(s.safeguards).toEqual([]);
      expect(d.safeguards).toContain('pseudoinverse');
      expect(d.safeguards).toContain('the lecture’s iteration (no safeguards)');
      // the Safeguards group lists the five, all off
      const boxes = page.locator('[data-safeguard] input');
      expect(await boxes.count()).toBe(5);
      for (let i = 0; i < 5; i++) expect(await boxes.nth(i).isChecked()).toBe(false);
    });
  });

  it('after a chain switch, the λ label is that chain’s λ (it kept the old chain’s, 0.115 for planar3)', async () => {
    await withPage(`${baseURL}?preset=planar3`, async ({ page }) => {
      await waitForIk(page);
      await page.evaluate(() => (window as unknown as W).ik.setPreset('arm7'));
      const { s, d } = await settled(page);
      const arm7 = createChain(presetByKey('arm7').spec);
      expect(s.lambdaMax).toBeCloseTo(defaultLambda(arm7), 14);
      expect(d.lambdaMax).toBe(s.lambdaMax);
      // arm7 reaches 1.096 from its first joint: λ = 0.05 × 1.096
      expect(d.lambdaLabel).toBe('λ = 0.0548');
    });
  });

  it('after d, the strip-chart legend names the pseudoinverse (it kept saying "‖dΘ‖ dls")', async () => {
    await withPage(`${baseURL}?preset=planar2`, async ({ page }) => {
      await waitForIk(page);
      expect((await settled(page)).d.chartLabels).toContain('‖dΘ‖ DLS');
      await key(page, 'd');
      const { d } = await settled(page);
      expect(d.chartLabels).toContain('‖dΘ‖ pinv');
      expect(d.chartLabels.join(' ')).not.toContain('DLS');
    });
  });

  it('step mode: when the goal moves 1.36 away from a converged solve, the panel no longer says converged', async () => {
    await withPage(
      `${baseURL}?preset=planar2&mode=step&maxstep=1&goal=1.2,0.6,0`,
      async ({ page }) => {
        await waitForIk(page);
        for (let i = 0; i < 12; i++) await key(page, 'n');
        expect((await settled(page)).d.status).toBe('converged');
        await page.evaluate(() => (window as unknown as W).ik.setGoal([0.2, 1.5, 0]));
        const { s, d } = await settled(page);
        expect(s.record.positionError).toBeGreaterThan(1.3);
        expect(d.status).toBe('running');
        expect(d.statusText).toMatch(/^iterating: ‖G − E‖ = 1\.\d\d/);
      },
    );
  });

  it('after each n, κ and σ describe the pose shown, and the dX arrow points from E toward G', async () => {
    await withPage(`${baseURL}?preset=planar3&mode=step&goal=1.6,1.2,0`, async ({ page }) => {
      await waitForIk(page);
      for (let i = 0; i < 4; i++) {
        await key(page, 'n');
        const { s, d } = await settled(page);
        expect(Math.abs(d.kappa - taskKappa('planar3', s.theta)) / d.kappa).toBeLessThan(1e-9);
        // the pending step's dX (drawn as the arrow) is along G − E at the pose shown
        const r = await page.evaluate(() => {
          const st = (
            window as unknown as {
              ik: {
                model: {
                  state(): {
                    record: { dX: Float64Array };
                    goal: Float64Array;
                    frames: Float64Array;
                    chain: { n: number };
                  };
                };
              };
            }
          ).ik.model.state();
          const e = 16 * st.chain.n;
          return {
            dx: Array.from(st.record.dX),
            g: Array.from(st.goal),
            e: [st.frames[e + 12], st.frames[e + 13]],
          };
        });
        const gx = r.g[0] - r.e[0],
          gy = r.g[1] - r.e[1];
        if (Math.hypot(gx, gy) < 1e-9) break;
        const cos =
          (r.dx[0] * gx + r.dx[1] * gy) / (Math.hypot(r.dx[0], r.dx[1]) * Math.hypot(gx, gy));
        expect(cos).toBeGreaterThan(1 - 1e-12);
      }
    });
  });

  it('compare follows the method: with pinv chosen the dashed compare arm runs DLS, and the panel names it', async () => {
    await withPage(`${baseURL}?preset=planar2&compare`, async ({ page }) => {
      await waitForIk(page);
      let { s, d } = await settled(page);
      expect(s.ghostMethod).toBe('pinv');
      expect(d.ghostMethod).toBe('pinv');
      expect(await page.locator('.ghost-line').textContent()).toMatch(
        /^dashed compare arm, pseudoinverse/,
      );
      await key(page, 'd');
      ({ s, d } = await settled(page));
      expect(s.method).toBe('pinv');
      expect(s.ghostMethod).toBe('dls');
      expect(d.ghostMethod).toBe('dls');
      expect(await page.locator('.ghost-line').textContent()).toMatch(
        /^dashed compare arm, damped least squares/,
      );
    });
  });

  it('the filter plot draws the λ the step used, the one the slider reads when no safeguard moves it', async () => {
    await withPage(`${baseURL}?preset=planar2&goal=1.0,1.0,0`, async ({ page }) => {
      await waitForIk(page);
      const { s, d } = await solved(page);
      expect(d.filterLambda).toBe(s.record.lambda);
      expect(d.filterLambda).toBe(d.lambdaMax);
      // with the joint-step limit on and a far goal, the step's λ is raised, and the plot says so
      await page.evaluate(() => {
        const ik = (window as unknown as W).ik;
        ik.setSafeguards(['trust-region']);
        ik.setMode('step');
        ik.setGoal([1.69, 0.05, 0]);
        ik.setTheta([0, 2.8]);
        ik.step();
      });
      const after = await settled(page);
      expect(after.d.filterLambda).toBe(after.s.record.lambda);
      expect(after.d.lambdaUsed).toBe(after.s.record.lambda);
    });
  });

  it('DLS at a near-singular converged pose shows the λ it used, not "λ = 0 (last step)"', async () => {
    await withPage(`${baseURL}?preset=planar2&goal=1.6999,0.0,0`, async ({ page }) => {
      await waitForIk(page);
      const { s, d } = await solved(page);
      expect(s.record.status).toBe('converged');
      expect(d.kappa).toBeGreaterThan(10);
      expect(d.lambdaUsed).toBeCloseTo(s.lambdaMax, 12);
      expect(d.lambdaUsed).toBeGreaterThan(0);
      const text = await page.locator('.readouts dd[data-key="lambda"]').first().textContent();
      expect(text).not.toMatch(/^0(\s|$)/);
    });
  });

  it('a reachable goal at a folded singularity is stalled, not unreachable; a goal out of reach is unreachable', async () => {
    await withPage(
      `${baseURL}?preset=planar2&method=pinv&theta=0,3.141592653589793&goal=1,0,0`,
      async ({ page }) => {
        await waitForIk(page);
        let { s, d } = await solved(page);
        expect(s.record.status).toBe('stalled');
        expect(d.statusText).toMatch(/^stalled at a singularity/);
        await page.evaluate(() => (window as unknown as W).ik.setGoal([2.2, 0.4, 0]));
        ({ s, d } = await solved(page));
        expect(s.record.status).toBe('unreachable');
        expect(d.statusText).toMatch(
          /^unreachable: ‖G − P₁‖ = 2\.24 is more than the chain’s greatest reach 1\.70/,
        );
        await nextFrames(page, 2);
      },
    );
  });
});

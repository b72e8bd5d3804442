/**
 * Regression: a robot opened from a URDF converged with its iteration charts empty. The charts
 * were rebuilt for a new chain at the panel's next refresh (at most 10 a second), and the Panda
 * converges in fewer iterations than fit before it: they went into the old charts, which the
 * rebuild threw away. The page said "converged … (11 iterations)" above two empty plots. Now
 * the charts are rebuilt before the new chain's first iteration is pushed.
 * Checked here: after the Panda converges, the error chart holds one sample per iteration the
 * status counts, starting at 0, and so does the step chart.
 */
import { describe, expect, inject, it } from 'vitest';
import { withPage } from './harness.ts';
import { type IkWindow, waitForIk, waitForSettled } from './ik-contract.ts';

const baseURL = inject('e2eBaseURL');

describe.skipIf(!baseURL)('regression: a URDF robot’s iteration charts', () => {
  it('the Panda from ?urdf=: one chart sample per iteration of its first solve', async () => {
    await withPage(
      `${baseURL}?urdf=robots/panda/panda_arm_hand.urdf&tip=panda_hand`,
      async ({ page }) => {
        await waitForIk(page);
        await page.waitForFunction(
          () => (window as unknown as IkWindow).ik.chain.name === 'panda',
          {
            timeout: 20_000,
          },
        );
        await waitForSettled(page);
        const iterations = await page.evaluate(
          () => (window as unknown as IkWindow).ik.diagnostics().iteration,
        );
        expect(iterations, 'the Panda needs a few iterations from its start').toBeGreaterThan(2);
        // the charts' labels are written when they are drawn, at the panel's refresh; before the
        // fix both read "no iterations yet"
        for (const title of ['errors per iteration', 'joint step ‖dΘ‖ asked for']) {
          const label = await page.waitForFunction(
            (title) => {
              const l =
                document
                  .querySelector(`canvas[aria-label^="${title}"]`)
                  ?.getAttribute('aria-label') ?? '';
              return l.includes('no iterations yet') ? false : l;
            },
            title,
            { timeout: 10_000 },
          );
          const m = /iterations (\d+) to (\d+),/.exec(String(await label.jsonValue()));
          expect(m, `${title}: its label names the iterations shown`).not.toBeNull();
          expect([Number(m![1]), Number(m![2])], title).toEqual([0, iterations - 1]);
        }
      },
    );
  });
});

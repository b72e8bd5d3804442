/**
 * The display contract, as a property (fast-check; the seed is in the test name): random
 * sequences of chain switches, method toggles (d), mode changes, goal moves, steps (n), compare
 * toggles (c), safeguards and λ. After every action, what the widgets show (ik.display(), read
 * back from what each last rendered) agrees with the model's state (ik.state()), and κ agrees
 * with κ recomputed here, in Node, from Θ with the solver's Jacobian and SVD.
 */
import fc from 'fast-check';
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { withPage } from './harness.ts';
import {
  type ContractDisplay,
  type ContractState,
  type IkWindow,
  taskKappa,
  waitForIk,
} from './ik-contract.ts';
import { createChain, presetByKey } from '../../src/solver/index.ts';

const baseURL = inject('e2eBaseURL');
const SEED = 8088;
const CHAINS = ['planar2', 'planar3', 'lamp', 'arm7', 'puma6', 'snake-6'] as const;
const SHORT: Record<string, string> = { dls: 'DLS', pinv: 'pinv', sdls: 'SDLS', transpose: 'Jᵀ' };

type Action =
  | { kind: 'chain'; key: (typeof CHAINS)[number] }
  | { kind: 'key'; key: 'd' | 'n' | 'c' | ' ' }
  | { kind: 'mode'; mode: 'live' | 'step' | 'pause' }
  | { kind: 'goal'; u: [number, number, number]; r: number }
  | { kind: 'safeguards'; on: string[] }
  | { kind: 'lambda'; f: number };

const action: fc.Arbitrary<Action> = fc.oneof(
  fc.record({ kind: fc.constant('chain' as const), key: fc.constantFrom(...CHAINS) }),
  fc.record({
    kind: fc.constant('key' as const),
    key: fc.constantFrom('d' as const, 'n' as const, 'c' as const, ' ' as const),
  }),
  fc.record({
    kind: fc.constant('mode' as const),
    mode: fc.constantFrom('live' as const, 'step' as const, 'pause' as const),
  }),
  fc.record({
    kind: fc.constant('goal' as const),
    u: fc.tuple(
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
      fc.double({ min: -1, max: 1, noNaN: true }),
    ),
    r: fc.double({ min: 0.1, max: 1.6, noNaN: true }),
  }),
  fc.record({
    kind: fc.constant('safeguards' as const),
    on: fc.subarray([
      'trust-region',
      'step-rejection',
      'restarts',
      'variable-damping',
      'error-scaled-damping',
    ]),
  }),
  fc.record({
    kind: fc.constant('lambda' as const),
    f: fc.double({ min: 0, max: 0.5, noNaN: true }),
  }),
);

async function act(page: Page, a: Action): Promise<void> {
  switch (a.kind) {
    case 'chain':
      await page.evaluate((k) => (window as unknown as IkWindow).ik.setPreset(k), a.key);
      break;
    case 'key':
      // the page's keys, with the focus on nothing in particular (not in a control)
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
      await page.keyboard.press(a.key === ' ' ? 'Space' : a.key);
      break;
    case 'mode':
      await page.evaluate((m) => (window as unknown as IkWindow).ik.setMode(m), a.mode);
      break;
    case 'goal': {
      // a goal r × the reach from the base, in any direction (a planar chain keeps it in its plane)
      const preset = await page.evaluate(() => (window as unknown as IkWindow).ik.state().preset);
      const reach = createChain(presetByKey(preset).spec).scale;
      const l = Math.hypot(a.u[0], a.u[1], a.u[2]) || 1;
      const g = [
        (a.u[0] / l) * a.r * reach,
        (a.u[1] / l) * a.r * reach,
        Math.abs(a.u[2] / l) * a.r * reach,
      ];
      await page.evaluate(
        (p) => (window as unknown as IkWindow).ik.setGoal(p as [number, number, number]),
        g,
      );
      break;
    }
    case 'safeguards':
      await page.evaluate((on) => (window as unknown as IkWindow).ik.setSafeguards(on), a.on);
      break;
    case 'lambda':
      await page.evaluate((f) => (window as unknown as IkWindow).ik.setLambda(f), a.f);
      break;
  }
}

/** The state and the display once the widgets have drawn the latest state. */
async function settled(page: Page): Promise<{ s: ContractState; d: ContractDisplay }> {
  const h = await page.waitForFunction(
    () => {
      const ik = (window as unknown as IkWindow).ik;
      const s = ik.state(),
        d = ik.display();
      return d.version === s.version && d.filterVersion === s.version
        ? JSON.stringify({ s, d })
        : false;
    },
    undefined,
    { timeout: 20_000, polling: 'raf' },
  );
  return JSON.parse((await h.jsonValue()) as string);
}

/** JSON writes ∞ as null. */
const num = (x: number | null) => (x === null ? Infinity : x);

function check(s: ContractState, d: ContractDisplay, where: string): void {
  expect(d.status, where).toBe(s.record.status);
  expect(
    d.statusText.startsWith(
      {
        running: 'iterating',
        converged: 'converged',
        unreachable: 'unreachable',
        stalled: 'stalled',
        'max-iterations': 'stopped',
      }[s.record.status],
    ),
    `${where}: "${d.statusText}"`,
  ).toBe(true);
  expect(num(d.kappa), where).toBe(num(s.record.kappa));
  expect(d.sigma, where).toEqual(s.record.sigma);
  expect(d.lambdaMax, where).toBe(s.lambdaMax);
  expect(d.lambdaUsed, where).toBe(s.record.lambda);
  expect(d.method, where).toBe(s.method);
  expect(d.ghostMethod, where).toBe(s.ghostMethod);
  expect(d.filterLambda, where).toBe(s.method === 'dls' ? s.record.lambda : 0);
  expect(d.chartLabels, where).toContain(`‖dΘ‖ ${SHORT[s.method]}`);
  if (s.ghostMethod) expect(d.chartLabels, where).toContain(`‖dΘ‖ ${SHORT[s.ghostMethod]}`);
  // κ from Θ, recomputed here
  const k = taskKappa(s.preset, s.theta),
    kd = num(d.kappa);
  if (k > 1e12 || kd > 1e12) expect(Math.min(k, kd), where).toBeGreaterThan(1e10);
  else expect(Math.abs(kd - k) / k, `${where}: κ shown ${kd}, κ(Θ) ${k}`).toBeLessThan(1e-9);
}

describe.skipIf(!baseURL)('the display contract', () => {
  it(`property: after random actions, display() agrees with state() and κ with κ(Θ) (fast-check, seed ${SEED})`, async () => {
    console.log(`fast-check seed ${SEED}`);
    await withPage(`${baseURL}?preset=planar2`, async ({ page }) => {
      await waitForIk(page);
      await page.waitForFunction(
        () => (window as unknown as IkWindow).ik.display().chartLabels.length > 0,
        undefined,
        { timeout: 20_000 },
      );
      let run = 0;
      await fc.assert(
        fc.asyncProperty(fc.array(action, { minLength: 4, maxLength: 9 }), async (actions) => {
          run++;
          await page.evaluate(() => {
            const ik = (window as unknown as IkWindow).ik;
            ik.setPreset('planar2');
            ik.setMode('live');
            ik.setSafeguards([]);
          });
          for (const [i, a] of actions.entries()) {
            await act(page, a);
            const { s, d } = await settled(page);
            check(s, d, `run ${run}, action ${i + 1} of ${JSON.stringify(actions)}`);
          }
        }),
        { seed: SEED, numRuns: 12, endOnFailure: true },
      );
    });
  }, 240_000);
});

/**
 * The display contract on the character page, as on the playground (display-contract.e2e.test.ts),
 * as a property (fast-check; the seed is in the test name): random sequences of character
 * switches, goal moves, pins, Pins first and error-scaled damping. After every action, what the
 * panel shows (ik.display(), read back from what it last rendered) agrees with the model's state
 * (ik.state(), the playground's contract plus the effectors), and κ agrees with κ recomputed here,
 * in Node, from Θ: the stacked J of the goals (3 rows for a free goal, 6 for a pinned one; a
 * planar chain's task rows) with the solver's Jacobian and SVD. The presets: the trees, and the
 * serial arm7 and planar3 (a tree with one effector).
 */
import fc from 'fast-check';
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { nextFrames, withPage } from './harness.ts';
import {
  anyPresetByKey,
  computeFrames,
  conditionNumber,
  createChain,
  stackedJacobianFromFrames,
  svd,
} from '../../src/solver/index.ts';

const baseURL = inject('e2eBaseURL');
const SEED = 2012;
// the trees, and serial chains (a tree with one effector; planar3's goals have the plane's rows)
const PRESETS = ['ytree', 'doubley', 'humanoid', 'luxo', 'arm7', 'planar3'] as const;

interface State {
  version: number;
  preset: (typeof PRESETS)[number];
  theta: number[];
  method: string;
  lambdaMax: number;
  tolerance: number;
  safeguards: string[];
  record: {
    status: string;
    kappa: number | null;
    sigma: number[];
    lambda: number;
    positionError: number;
    trackingError: number;
    dThetaNorm: number;
  };
  effectors: {
    name: string;
    position: number[];
    goal: number[];
    error: number;
    status: string;
    pinned: boolean;
  }[];
  pinsFirst: boolean;
}
interface Display {
  version: number;
  status: string;
  statusCode: string;
  kappaValue: number | null;
  sigmaValues: number[];
  lambdaShown: number;
  lambdaIs: 'set' | 'used';
  method: string;
  effectors: { name: string; status: string; pinned: boolean }[];
}
type Ik = {
  state(): State;
  display(): Display;
  setPreset(p: string): void;
  setGoal(name: string, p: number[]): void;
  pin(name: string, on: boolean): void;
  setPinsFirst(on: boolean): void;
  setErrorScaledDamping(on: boolean): void;
  effectors(): { name: string; position: number[] }[];
};

type Action =
  | { kind: 'preset'; preset: (typeof PRESETS)[number] }
  | { kind: 'goal'; e: number; d: [number, number, number] }
  | { kind: 'pin'; e: number }
  | { kind: 'pinsFirst'; on: boolean }
  | { kind: 'errorScaled'; on: boolean }
  | { kind: 'frames'; n: number };

// offsets in centimetres (fast-check's doubles lean to tiny values, which would not move a goal)
const d = fc.integer({ min: -40, max: 40 }).map((c) => c / 100);
const action: fc.Arbitrary<Action> = fc.oneof(
  fc.record({ kind: fc.constant('preset' as const), preset: fc.constantFrom(...PRESETS) }),
  fc.record({ kind: fc.constant('goal' as const), e: fc.nat(4), d: fc.tuple(d, d, d) }),
  fc.record({ kind: fc.constant('pin' as const), e: fc.nat(4) }),
  fc.record({ kind: fc.constant('pinsFirst' as const), on: fc.boolean() }),
  fc.record({ kind: fc.constant('errorScaled' as const), on: fc.boolean() }),
  fc.record({ kind: fc.constant('frames' as const), n: fc.integer({ min: 1, max: 6 }) }),
);

async function act(page: Page, a: Action): Promise<void> {
  if (a.kind === 'frames') return nextFrames(page, a.n);
  await page.evaluate((x) => {
    const ik = (window as unknown as { ik: Ik }).ik;
    const names = ik.effectors().map((e) => e.name);
    if (x.kind === 'preset') ik.setPreset(x.preset);
    else if (x.kind === 'goal') {
      const e = ik.effectors()[x.e % names.length];
      ik.setGoal(
        e.name,
        e.position.map((v, c) => v + x.d[c]),
      );
    } else if (x.kind === 'pin') {
      const name = names[x.e % names.length];
      const now = ik.state().effectors.find((f) => f.name === name)!.pinned;
      ik.pin(name, !now);
    } else if (x.kind === 'pinsFirst') ik.setPinsFirst(x.on);
    else if (x.kind === 'errorScaled') ik.setErrorScaledDamping(x.on);
  }, a);
}

/** The state and the display once the panel has drawn the latest state. */
async function settled(page: Page): Promise<{ s: State; d: Display }> {
  const h = await page.waitForFunction(
    () => {
      const ik = (window as unknown as { ik: Ik }).ik;
      const s = ik.state(),
        d = ik.display();
      return d.version === s.version ? JSON.stringify({ s, d }) : false;
    },
    undefined,
    { timeout: 20_000, polling: 'raf' },
  );
  return JSON.parse((await h.jsonValue()) as string);
}

/**
 * κ of the goals' stacked J at Θ, from scratch: 3 rows per free goal, 6 per pinned one (planar3's
 * plane rows instead: 2 and 3).
 */
function kappaOf(s: State): number {
  const chain = createChain(anyPresetByKey(s.preset).spec),
    n = chain.n,
    m = chain.effectors.count;
  const frames = computeFrames(chain, s.theta, new Float64Array(16 * chain.frameCount));
  const J6 = stackedJacobianFromFrames(chain, frames, new Float64Array(6 * m * n), 'pose');
  const rows: number[] = [];
  s.effectors.forEach((f, e) => {
    // planar3 moves in the plane z = 0 (every axis is z): its rows are v_x, v_y (and ω_z when
    // pinned); σ does not depend on which orthonormal basis of the plane the solver takes
    const take =
      s.preset === 'planar3'
        ? f.pinned
          ? [0, 1, 5]
          : [0, 1]
        : f.pinned
          ? [0, 1, 2, 3, 4, 5]
          : [0, 1, 2];
    for (const r of take) for (let j = 0; j < n; j++) rows.push(J6[(6 * e + r) * n + j]);
  });
  const k = rows.length / n;
  const f = svd(Float64Array.from(rows), k, n);
  return conditionNumber(f.S, f.k);
}

const num = (x: number | null) => (x === null ? Infinity : x);
const WORD: Record<string, string> = {
  running: 'Iterating',
  converged: 'Converged',
  unreachable: 'Unreachable',
  stalled: 'Stalled',
  'max-iterations': 'Stopped',
};

function check(s: State, d: Display, where: string): void {
  expect(d.statusCode, where).toBe(s.record.status);
  expect(d.status.startsWith(WORD[s.record.status]), `${where}: "${d.status}"`).toBe(true);
  expect(num(d.kappaValue), where).toBe(num(s.record.kappa));
  expect(d.sigmaValues, where).toEqual(s.record.sigma);
  expect(d.method, where).toBe(s.method);
  expect(d.lambdaShown, where).toBe(d.lambdaIs === 'used' ? s.record.lambda : s.lambdaMax);
  expect(
    d.effectors.map((e) => [e.name, e.status, e.pinned]),
    where,
  ).toEqual(s.effectors.map((e) => [e.name, e.status, e.pinned]));
  expect(s.safeguards.includes('pins-first'), where).toBe(s.pinsFirst);
  // κ from Θ, recomputed here
  const k = kappaOf(s),
    kd = num(d.kappaValue);
  if (k > 1e12 || kd > 1e12) expect(Math.min(k, kd), where).toBeGreaterThan(1e10);
  else expect(Math.abs(kd - k) / k, `${where}: κ shown ${kd}, κ(Θ) ${k}`).toBeLessThan(1e-9);
}

describe.skipIf(!baseURL)('the display contract on the character page', () => {
  it(`property: after random actions, display() agrees with state() and κ with κ(Θ) (fast-check, seed ${SEED})`, async () => {
    console.log(`fast-check seed ${SEED}`);
    await withPage(`${baseURL}character.html?preset=ytree`, async ({ page }) => {
      await page.waitForFunction(
        () => 'ik' in window && document.querySelector('#scene canvas') !== null,
      );
      await nextFrames(page, 3);
      let run = 0;
      const visited = new Set<string>();
      await fc.assert(
        fc.asyncProperty(fc.array(action, { minLength: 3, maxLength: 8 }), async (actions) => {
          run++;
          await page.evaluate(() => {
            const ik = (window as unknown as { ik: Ik }).ik;
            ik.setPreset('ytree');
            ik.setPinsFirst(false);
            ik.setErrorScaledDamping(false);
          });
          for (const [i, a] of actions.entries()) {
            await act(page, a);
            const { s, d } = await settled(page);
            check(s, d, `run ${run}, action ${i + 1} of ${JSON.stringify(actions)}`);
            visited.add(s.preset);
          }
        }),
        { seed: SEED, numRuns: 10, endOnFailure: true },
      );
      console.log(`presets checked: ${[...visited].join(', ')}`);
      // the runs reach a serial chain too (planar3's task rows are the ones worth checking)
      expect(visited.has('planar3') || visited.has('arm7')).toBe(true);
    });
  }, 240_000);
});

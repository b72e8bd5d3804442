/**
 * Bad input in the page (issue 10, item 11), in Chromium:
 * - the console API (window.ik) refuses every bad argument with a RangeError whose message starts
 *   with the argument's name and says what is expected, and ik.state() is exactly as it was;
 * - a lesson page whose localStorage is blocked (the getter throws) or full (setItem throws
 *   QuotaExceededError) says once, in a notice, that progress will not be kept after a reload,
 *   and the exercises still work; no console errors, and no serious or critical axe violations.
 */
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, screenshot, withPage } from './harness.ts';
import { waitForIk } from './ik-contract.ts';
import { PROGRESS_NOT_KEPT } from '../../src/widgets/lesson/progress.ts';
import { unsealAnswerKey } from '../../src/model/lesson/answerKey.ts';
import { parseNumberOption } from '../../src/model/lesson/numberOption.ts';

const baseURL = inject('e2eBaseURL');

interface Refusal {
  call: string;
  /** what was thrown: constructor name, RangeError or not, message; null when nothing was */
  thrown: { name: string; range: boolean; message: string } | null;
  /** ik.state() before and after, as JSON */
  before: string;
  after: string;
}

/** Run `ik.<call>` in the page for each call, each between two reads of ik.state(). */
function tryCalls(page: Page, calls: string[]): Promise<Refusal[]> {
  return page.evaluate((cs) => {
    const ik = (window as unknown as { ik: { state(): unknown } }).ik;
    return cs.map((call) => {
      const before = JSON.stringify(ik.state());
      let thrown: Refusal['thrown'] = null;
      try {
        // the calls are this file's own literals: new Function only builds them in the page
        new Function('ik', `return ik.${call};`)(ik);
      } catch (e) {
        thrown = {
          name: (e as Error).name,
          range: e instanceof RangeError,
          message: String((e as Error).message),
        };
      }
      return { call, thrown, before, after: JSON.stringify(ik.state()) };
    });
  }, calls);
}

/** Each call throws a RangeError whose message starts with `field:` and matches `says`, and nothing changes. */
async function expectRefused(
  page: Page,
  cases: [call: string, field: string, says: RegExp][],
): Promise<void> {
  const results = await tryCalls(
    page,
    cases.map((c) => c[0]),
  );
  results.forEach((r, i) => {
    const [, field, says] = cases[i];
    expect(r.thrown, `ik.${r.call} throws`).not.toBeNull();
    expect(
      r.thrown!.range,
      `ik.${r.call} throws a RangeError (threw ${r.thrown!.name}: ${r.thrown!.message})`,
    ).toBe(true);
    expect(
      r.thrown!.message.startsWith(`${field}: `),
      `ik.${r.call}: "${r.thrown!.message}" names ${field}`,
    ).toBe(true);
    expect(r.thrown!.message, `ik.${r.call} says what is expected`).toMatch(says);
    expect(r.after, `ik.${r.call} changes nothing`).toBe(r.before);
  });
}

describe.skipIf(!baseURL)('bad input in the page: the console API', () => {
  it('planar2, then arm7: every bad argument is a RangeError naming it, and ik.state() is unchanged', async () => {
    await withPage(`${baseURL}?preset=planar2`, async ({ page }) => {
      await waitForIk(page);
      // paused, so that no frame steps the arm between the reads (each case runs in one task anyway)
      await page.evaluate(() =>
        (window as unknown as { ik: { setMode(m: string): void } }).ik.setMode('pause'),
      );
      await expectRefused(page, [
        // the three: null, a string of digits, an unknown replay format
        [
          'setGoal(null)',
          'goal',
          /expected 2 or 3 numbers in an array or a typed array.*\(got null\)/,
        ],
        ['setGoal("123")', 'goal', /expected 2 or 3 numbers.*the string "123"/],
        ["replay('xml')", 'format', /'csv'.*'json'.*"xml"/],
        // goals: wrong lengths, not an array, NaN, ±∞, subnormal, absurd
        ['setGoal("12")', 'goal', /the string "12"/],
        ['setGoal({ 0: 1, 1: 2, 2: 3, length: 3 })', 'goal', /in an array or a typed array/],
        ['setGoal([1, 2, 3, 4])', 'goal', /expected 2 or 3 numbers.*got 4 entries/],
        ['setGoal([1])', 'goal', /got 1 entry/],
        ['setGoal([])', 'goal', /got 0 entries/],
        ['setGoal([NaN, 0.5, 0])', 'goal[0]', /expected a finite number \(got NaN\)/],
        ['setGoal(new Float64Array([0.5, Infinity]))', 'goal[1]', /finite/],
        ['setGoal([1e-320, 0.5, 0])', 'goal[0]', /normal double.*1e-320, a subnormal/],
        ['setGoal([1e300, 0, 0])', 'goal[0]', /within ±/],
        ['setGoal([0.5, "0.5"])', 'goal[1]', /finite number \(got "0.5"\)/],
        ['setGoal(0.5, 0.5, 0)', 'ik.setGoal', /one argument, goal \(got 3\)/],
        // joint values
        ['setTheta(null)', 'theta', /expected 2 numbers/],
        ['setTheta("00")', 'theta', /the string "00"/],
        ['setTheta([0])', 'theta', /got 1 entry/],
        ['setTheta([0, NaN])', 'theta[1]', /finite/],
        ['setTheta([1e-320, 0])', 'theta[0]', /subnormal/],
        ['setTheta([1e300, 0])', 'theta[0]', /within ±1000/],
        // numbers and names
        ['setLambda(NaN)', 'lambda', /finite number \(got NaN\)/],
        ['setLambda("0.1")', 'lambda', /finite number \(got "0.1"\)/],
        ['setLambda(1e-320)', 'lambda', /subnormal/],
        ['setLambda(1e300)', 'lambda', /from 0 to/],
        ['setLambda(-1)', 'lambda', /from 0 to/],
        ['setLambda()', 'lambda', /got undefined/],
        ['setMethod("newton")', 'method', /one of dls, pinv, sdls, transpose/],
        ['setMethod(null)', 'method', /got null/],
        ['setMode("run")', 'mode', /one of live, step, pause/],
        ['setSafeguards(null)', 'safeguards', /an array of names from trust-region/],
        ['setSafeguards("trust-region")', 'safeguards', /an array/],
        ['setSafeguards(["trust-regoin"])', 'safeguards', /"trust-regoin" is not one of/],
        ['setCompare("yes")', 'compare', /true, false or one of off, auto/],
        ['setCompare(1)', 'compare', /got 1/],
        ['setPreset(null)', 'preset', /planar2.*snake-N.*'custom'/],
        ['setPreset("snake-500")', 'preset', /from 2 to 100/],
        ['setOrientationGoal("yes")', 'orientationGoal', /true or false \(got "yes"\)/],
        ['setOrientationGoal(true)', 'orientationGoal', /spatial chains/],
        ['replay(null)', 'format', /'csv', 'json'/],
        ['loadChainJSON({ joints: [] })', 'text', /ChainSpec JSON as a string/],
        ['loadChainJSON(\'{"joints": "x"}\')', 'text', /joints must be an array/],
        ['toScreen(null)', 'point', /3 numbers/],
        // methods that take nothing say so, rather than ignore what they are given
        ['step(10)', 'ik.step', /takes no arguments \(got 1\)/],
        ['solve(1e300)', 'ik.solve', /takes no arguments/],
        ['stateURL("x")', 'ik.stateURL', /takes no arguments/],
        ['state(1)', 'ik.state', /takes no arguments/],
      ]);
      // good input still works: x, y for a planar chain, and a typed array
      const ok = await page.evaluate(() => {
        const ik = (
          window as unknown as { ik: { setGoal(g: unknown): void; state(): { goal: number[] } } }
        ).ik;
        ik.setGoal([0.5, 0.6]);
        const a = ik.state().goal;
        ik.setGoal(new Float64Array([0.4, 0.7, 0]));
        return [a, ik.state().goal];
      });
      [
        [0.5, 0.6, 0],
        [0.4, 0.7, 0],
      ].forEach((g, i) => g.forEach((x, k) => expect(ok[i][k]).toBeCloseTo(x, 12)));

      // a spatial chain: two numbers are not a goal there, and orientation goals take a boolean
      await page.evaluate(() =>
        (
          window as unknown as { ik: { setPreset(k: string): void; setMode(m: string): void } }
        ).ik.setPreset('arm7'),
      );
      await page.evaluate(() =>
        (window as unknown as { ik: { setMode(m: string): void } }).ik.setMode('pause'),
      );
      await expectRefused(page, [
        ['setGoal([0.5, 0.5])', 'goal', /expected 3 numbers.*got 2 entries/],
        ['setGoal(new Int8Array(4))', 'goal', /expected 3 numbers/],
        ['setTheta([0, 0, 0])', 'theta', /expected 7 numbers/],
        ['setOrientationGoal(1)', 'orientationGoal', /true or false \(got 1\)/],
      ]);
    });
  });
});

/** Make localStorage's getter throw, as a browser that blocks storage for the site does. */
const BLOCK_STORAGE = `Object.defineProperty(window, 'localStorage', { configurable: true, get() { throw new DOMException('The operation is insecure.', 'SecurityError'); } });`;
/** Make every write to storage fail as a full one does. */
const FULL_STORAGE = `Storage.prototype.setItem = function () { throw new DOMException('The quota has been exceeded.', 'QuotaExceededError'); };`;

const LESSON = 'lessons/01-keyframes.html';

/** Answer a numeric exercise rightly through the page, and wait for its ✓. */
async function solve(page: Page, id: string): Promise<void> {
  const ex = page.locator(`#ex-${id}`);
  await ex.scrollIntoViewIfNeeded();
  await ex
    .locator('.ex-numeric input')
    .fill(
      String(parseNumberOption(unsealAnswerKey((await ex.getAttribute('data-key'))!, id).answer!)),
    );
  await ex.locator('.ex-check').click();
  await expect.poll(() => ex.getAttribute('data-state')).toBe('correct');
  expect(await ex.locator('.ex-state').textContent()).toBe('✓ done');
}

async function lessonReady(page: Page): Promise<void> {
  await page.waitForFunction(() => !!(window as unknown as { lesson?: unknown }).lesson, null, {
    timeout: 30_000,
  });
  await page.evaluate(
    () => (window as unknown as { lesson: { ready: Promise<unknown> } }).lesson.ready,
  );
}

describe.skipIf(!baseURL)('bad input in the page: storage a lesson cannot use', () => {
  it('localStorage blocked (its getter throws): one notice says progress will not be kept; exercises still work', async () => {
    await withPage('about:blank', async ({ page }) => {
      await page.addInitScript(BLOCK_STORAGE);
      await page.goto(`${baseURL}${LESSON}`, { waitUntil: 'load' });
      await lessonReady(page);
      expect(
        await page.evaluate(() => {
          try {
            void window.localStorage;
            return 'reachable';
          } catch (e) {
            return (e as Error).name;
          }
        }),
      ).toBe('SecurityError');
      await solve(page, 'upright');
      const notice = page.locator('.lesson-notice');
      await expect.poll(() => notice.isVisible()).toBe(true);
      expect(await notice.locator('span').textContent()).toBe(PROGRESS_NOT_KEPT.blocked);
      expect(await notice.getAttribute('role')).toBe('status');
      // the page's progress line still counts it
      expect(await page.locator('.lesson-progress .progress-text').textContent()).toMatch(
        /^1 of \d+ exercises done/,
      );
      await screenshot(page, 'lesson-storage-blocked');
      expect(await axeSerious(page)).toEqual([]);
    });
  });

  it('localStorage full (setItem throws QuotaExceededError): the notice comes with the first ✓, once; nothing survives a reload', async () => {
    await withPage('about:blank', async ({ page }) => {
      await page.addInitScript(FULL_STORAGE);
      await page.goto(`${baseURL}${LESSON}`, { waitUntil: 'load' });
      await lessonReady(page);
      const notice = page.locator('.lesson-notice');
      // reading works, so nothing is known to be wrong until a save fails
      expect(await notice.isVisible()).toBe(false);
      await solve(page, 'upright');
      await expect.poll(() => notice.isVisible()).toBe(true);
      expect(await notice.locator('span').textContent()).toBe(PROGRESS_NOT_KEPT.full);
      expect(await axeSerious(page)).toEqual([]);
      // dismissed, it stays away: it is said once, not at every save
      await notice.locator('.notice-close').click();
      await solve(page, 'spin');
      expect(await notice.isVisible()).toBe(false);
      expect(await page.locator('.lesson-notice').count()).toBe(1);
      expect(await page.locator('.lesson-progress .progress-text').textContent()).toMatch(
        /^2 of \d+ exercises done/,
      );
      // what the notice said: after a reload the answers are gone
      await page.reload({ waitUntil: 'load' });
      await lessonReady(page);
      expect(await page.locator('#ex-upright').getAttribute('data-state')).not.toBe('correct');
      expect(await page.locator('#ex-upright .ex-state').textContent()).toBe('');
    });
  });

  it('a tampered answer key: that exercise says it cannot be marked, and the others still work', async () => {
    await withPage('about:blank', async ({ page }) => {
      // serve the lesson with exercise upright's sealed key cut short, as a hand edit would
      await page.route(`${baseURL}${LESSON}`, async (route) => {
        const res = await route.fetch();
        const html = (await res.text()).replace(
          /(id="ex-upright"[^>]*data-key=")([^"]{8})[^"]*"/,
          '$1$2"',
        );
        await route.fulfill({ response: res, body: html });
      });
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      await page.goto(`${baseURL}${LESSON}`, { waitUntil: 'load' });
      await lessonReady(page);
      expect(await page.locator('#ex-upright .ex-feedback').textContent()).toMatch(
        /This exercise cannot be marked: the answer key of exercise upright cannot be read: rebuild the lesson/,
      );
      expect(await page.locator('#ex-upright .ex-check').count()).toBe(0);
      await solve(page, 'spin');
      expect(errors).toEqual([]);
    });
  });

  it('storage that works: no notice, and the ✓ survives a reload', async () => {
    await withPage(`${baseURL}${LESSON}`, async ({ page }) => {
      await lessonReady(page);
      await solve(page, 'upright');
      expect(await page.locator('.lesson-notice').isVisible()).toBe(false);
      await page.reload({ waitUntil: 'load' });
      await lessonReady(page);
      expect(await page.locator('#ex-upright').getAttribute('data-state')).toBe('correct');
    });
  });
});

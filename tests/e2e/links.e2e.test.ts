/**
 * Links in Chromium (issue 10, items 9 and 11):
 * - Copy link of a 60-joint custom chain writes the compact link z= (the state ik.stateURL()
 *   writes plain, deflated and base64url), and the link opens in a new page on exactly that state:
 *   ik.state() (θ, goal, method, λ, tolerance, safeguards, mode, compare, the record) and
 *   ik.chainJSON() are the same. Before, the link passed the reader's 4,000 characters and opened
 *   on the default preset;
 * - ?maxstep=1e-320 and a tampered compact link are refused with a notice naming the parameter,
 *   the defaults are used and the arm moves; HTML inside a compact link stays text;
 * - a state too large even compact is refused at copy time with a message saying so, and the
 *   notice's button downloads the state as a .json file that holds the chain and every parameter;
 * - no console errors, and no serious or critical axe violations with the notices up.
 */
import { readFile } from 'node:fs/promises';
import { describe, expect, inject, it } from 'vitest';
import type { Page } from 'playwright-core';
import { axeSerious, screenshot, withPage } from './harness.ts';
import { type IkWindow, type Vec3, share, waitForIk, waitForSettled } from './ik-contract.ts';
import {
  COMPACT_PARAM,
  MAX_INFLATED_BYTES,
  decodeCompact,
  deflateRaw,
  readLink,
  toBase64url,
  writeLink,
} from '../../src/model/link.ts';
import { DEFAULT_STATE, MAX_VALUE_LENGTH, parseState } from '../../src/model/urlState.ts';
import { mulberry32 } from '../../src/solver/random.ts';

const baseURL = inject('e2eBaseURL');

interface More {
  loadChainJSON(text: string): void;
  chainJSON(): string;
}
type W = IkWindow & { ik: IkWindow['ik'] & More };

/** A chain spec of n joints, axes cycling z, y, x, origins with `digits` decimals. */
function chainText(n: number, seed: number, digits: number): string {
  const rand = mulberry32(seed);
  const r = (s: number) => Number((s * rand()).toFixed(digits));
  const axes = [
    [0, 0, 1],
    [0, 1, 0],
    [1, 0, 0],
  ];
  return JSON.stringify({
    name: `links test, ${n} joints`,
    joints: Array.from({ length: n }, (_, j) => ({
      name: `j${j + 1}`,
      axis: axes[j % 3],
      origin: { xyz: j === 0 ? [0, 0, 0] : [r(0.08), r(0.02), r(0.02)] },
      limits: [-2.5, 2.5],
    })),
    tool: { xyz: [0.05, 0, 0] },
  });
}

/** ik.state() without its version (a count of changes, which differs from page to page). */
async function stateOf(page: Page): Promise<Record<string, unknown>> {
  const s = (await page.evaluate(() => (window as unknown as W).ik.state())) as unknown as Record<
    string,
    unknown
  >;
  const { version: _, ...rest } = s;
  return rest;
}

async function noticeText(page: Page): Promise<string> {
  const notice = page.locator('#notice');
  await notice.waitFor({ state: 'visible', timeout: 10_000 });
  return (await notice.innerText()).trim();
}

describe.skipIf(!baseURL)('links', () => {
  it('Copy link of a 60-joint custom chain: the compact link reopens exactly that state and chain', async () => {
    await withPage(`${baseURL}?mode=step`, async ({ page, context, open }) => {
      await context.grantPermissions(['clipboard-read', 'clipboard-write'], {
        origin: new URL(baseURL).origin,
      });
      await waitForIk(page);
      const text = chainText(60, 10, 3);
      const rand = mulberry32(3);
      const theta = Array.from({ length: 60 }, () => 4 * rand() - 2);
      await page.evaluate(
        ({ t, th }) => {
          const ik = (window as unknown as W).ik;
          ik.loadChainJSON(t);
          ik.setMode('step');
          ik.setMethod('sdls');
          ik.setLambda(0.0123456789);
          ik.setSafeguards(['trust-region', 'step-rejection']);
          ik.setTheta(th);
        },
        { t: text, th: theta },
      );
      // a goal a little way from E, at full precision
      const goal = await page.evaluate(() => {
        const ik = (window as unknown as W).ik;
        const e = ik.endEffector();
        const g: [number, number, number] = [
          e[0] + Math.PI / 70,
          e[1] - 1 / 30,
          e[2] + Math.E / 100,
        ];
        ik.setGoal(g);
        return g;
      });
      const before = await stateOf(page);
      expect(before).toMatchObject({
        preset: 'custom',
        method: 'sdls',
        lambdaMax: 0.0123456789,
        mode: 'step',
        safeguards: ['trust-region', 'step-rejection'],
      });
      expect(before.goal).toEqual(goal);
      const chainBefore = await page.evaluate(() => (window as unknown as W).ik.chainJSON());
      const plain = await page.evaluate(() => (window as unknown as W).ik.stateURL());
      // the plain link: its chain= alone is past the other parameters' limit (read up to
      // MAX_CHAIN_VALUE_LENGTH); Copy link writes the compact form, under MAX_VALUE_LENGTH
      expect(new URL(plain).searchParams.get('chain')!.length).toBeGreaterThan(MAX_VALUE_LENGTH);

      await share(page, 'btn-link');
      expect(await noticeText(page)).toMatch(/^Link copied \(\d+ characters\)/);
      const link = await page.evaluate(() => navigator.clipboard.readText());
      const u = new URL(link);
      expect(`${u.origin}${u.pathname}`).toBe(new URL(plain).origin + new URL(plain).pathname);
      expect([...u.searchParams.keys()]).toEqual([COMPACT_PARAM]);
      const z = u.searchParams.get(COMPACT_PARAM)!;
      expect(z.length).toBeLessThanOrEqual(MAX_VALUE_LENGTH);
      // Copy link and ik.stateURL() write the same state: z= inflates to the plain query
      expect(await decodeCompact(z)).toBe(new URL(plain).search.slice(1));
      console.log(`60 joints: plain link ${plain.length} characters, compact ${link.length}`);
      expect(await axeSerious(page)).toEqual([]);

      const page2 = await open(link);
      await waitForIk(page2);
      expect(await page2.locator('#notice').isVisible(), 'no notice: nothing was refused').toBe(
        false,
      );
      expect(await stateOf(page2)).toEqual(before);
      expect(await page2.evaluate(() => (window as unknown as W).ik.chainJSON())).toBe(chainBefore);
      expect(await page2.evaluate(() => (window as unknown as W).ik.stateURL())).toBe(plain);
      expect(await axeSerious(page2)).toEqual([]);
      await screenshot(page2, 'links-60-joints');

      // the page's own plain links reopen it too (issue 20: ik.stateURL() gave a link the page
      // refused, and the projector toggle, which reloads through it, turned the chain into planar3)
      const page3 = await open(plain);
      await waitForIk(page3);
      expect(await page3.locator('#notice').isVisible(), 'the plain link: nothing refused').toBe(
        false,
      );
      expect(await stateOf(page3)).toEqual(before);
      await Promise.all([page3.waitForEvent('load'), page3.locator('#btn-projector').click()]);
      await waitForIk(page3);
      expect(await page3.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      expect(await page3.evaluate(() => (window as unknown as W).ik.chainJSON())).toBe(chainBefore);
      expect(await stateOf(page3)).toEqual(before);
    });
  });

  it('?maxstep=1e-320 is refused with a notice naming it and its range; the default is used and the arm moves', async () => {
    await withPage(baseURL, async ({ page, open }) => {
      await waitForIk(page);
      // the link holds the pose, which moves while the arm iterates: compare both pages settled
      await waitForSettled(page);
      const defaults = await page.evaluate(() => (window as unknown as W).ik.stateURL());
      const bad = await open(`${baseURL}?maxstep=1e-320`);
      await waitForIk(bad);
      const text = await noticeText(bad);
      expect(text).toContain('“maxstep”');
      expect(text).toContain('from 0.001 to 1');
      expect(text).toContain('Using the default');
      const s = await waitForSettled(bad);
      expect(s.diagnostics.status, 'the arm reached the default goal').toBe('converged');
      // the link of the page holds no maxstep: the default is in use (and the defaults all through)
      expect(await bad.evaluate(() => (window as unknown as W).ik.stateURL())).toBe(defaults);
      expect(await axeSerious(bad)).toEqual([]);
    });
  });

  it('a tampered compact link is refused with a notice naming “z”, on the defaults; HTML inside z stays text', async () => {
    const w = await writeLink({
      ...DEFAULT_STATE,
      preset: 'arm7',
      method: 'pinv',
      mode: 'pause',
      theta: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7],
      goal: [0.3, 0.2, 0.5],
    });
    if (!w.ok) throw new Error(w.message);
    const z = w.query.slice(COMPACT_PARAM.length + 1);
    // one character changed in the middle (checked here to be refused as a whole, as the page must)
    const mid = Math.floor(z.length / 2);
    const tampered = z.slice(0, mid) + (z[mid] === 'A' ? 'B' : 'A') + z.slice(mid + 1);
    const expected = await readLink(`?z=${tampered}`);
    expect(expected.notices).toHaveLength(1);
    expect(expected.notices[0]).toContain('“z”');
    const html = toBase64url(
      await deflateRaw(
        new TextEncoder().encode('preset=<img src=x onerror="window.__xss=1">&method=pinv'),
      ),
    );

    await withPage(baseURL, async ({ page, open }) => {
      await waitForIk(page);
      const defaults = await stateOf(page);
      const bad = await open(`${baseURL}?z=${tampered}`);
      await waitForIk(bad);
      const text = await noticeText(bad);
      expect(text).toMatch(
        /^Ignored the URL parameter “z” \(the compact link\): .+ Using the defaults\./,
      );
      const s = await stateOf(bad);
      expect({ preset: s.preset, method: s.method, mode: s.mode, lambdaMax: s.lambdaMax }).toEqual({
        preset: defaults.preset,
        method: defaults.method,
        mode: defaults.mode,
        lambdaMax: defaults.lambdaMax,
      });
      expect(await axeSerious(bad)).toEqual([]);

      const xss = await open(`${baseURL}?z=${html}`);
      await waitForIk(xss);
      expect(await noticeText(xss)).toContain('“preset” in the compact link “z”');
      const r = await xss.evaluate(() => ({
        xss: typeof (window as unknown as IkWindow).__xss,
        method: (window as unknown as W).ik.state().method,
        imgs: Array.from(document.images, (i) => i.getAttribute('src')),
      }));
      expect(r).toEqual({ xss: 'undefined', method: 'pinv', imgs: [] });
    });
  });

  it('a state too large for a link is refused at copy time, saying so; the state downloads as JSON instead', async () => {
    await withPage(`${baseURL}?mode=pause`, async ({ page }) => {
      await waitForIk(page);
      // 17-digit origins compress poorly: 200 joints are about 12,000 characters compact
      await page.evaluate(
        (t) => (window as unknown as W).ik.loadChainJSON(t),
        chainText(200, 4, 17),
      );
      const chain = await page.evaluate(() => (window as unknown as W).ik.chainJSON());
      const plain = await page.evaluate(() => (window as unknown as W).ik.stateURL());
      await share(page, 'btn-link');
      const text = await noticeText(page);
      expect(text).toMatch(/^This state is too large for a link: compressed it is \d+ characters/);
      expect(text).toContain(`a link is read up to ${MAX_VALUE_LENGTH} characters`);
      expect(text).toContain('Download it as JSON instead');
      const button = page.locator('#notice button', { hasText: 'Download the state as JSON' });
      expect(await button.isVisible()).toBe(true);
      expect(await axeSerious(page)).toEqual([]);
      await screenshot(page, 'links-too-large');

      const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
      expect(download.suggestedFilename()).toMatch(/^ik-state-links-test-200-joints\.json$/);
      const doc = JSON.parse(await readFile(await download.path(), 'utf8')) as {
        format: string;
        chain: unknown;
        query: string;
        state: Record<string, unknown>;
      };
      expect(doc.format).toBe('ik-playground-state');
      expect(doc.chain).toEqual(JSON.parse(chain));
      expect(doc.query).toBe(new URL(plain).search.slice(1));
      const back = parseState(doc.query, { maxValueLength: MAX_INFLATED_BYTES });
      expect(back.notices).toEqual([]);
      expect(back.state.theta).toHaveLength(200);
      expect(doc.state).toMatchObject({
        theta: back.state.theta,
        goal: back.state.goal as Vec3,
        mode: 'pause',
      });
    });
  });
});

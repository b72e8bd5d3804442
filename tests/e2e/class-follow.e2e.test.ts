/**
 * Follow me and Snapshot on the teacher's dashboard (class/teacher.html, issue 22) in Chromium,
 * against the real class server (a process on port 0 serving this run's build) and a real
 * student page: Follow me opens the teacher's own playground in a new tab (?class=…&lead=1),
 * which says it leads the class and pushes its state as the teacher changes it: the student's
 * page follows to the teacher's goal, and the dashboard says Follow me is on with the state last
 * pushed. Snapshot asks the student's page for its state and shows that page, at the student's
 * own goal, in the dashboard; a student whose page is gone gets a message saying it did not
 * answer. Stop on the dashboard ends Follow me. On a lesson, Follow me pushes the lesson once, and
 * never the teacher's view of it (?teacher).
 */
import type { BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { api, startServer, tempDir, type Running } from '../server/harness.ts';
import {
  axeSerious,
  collectErrors,
  expectNoConsoleErrors,
  newContext,
  screenshot,
} from './harness.ts';

const baseURL = inject('e2eBaseURL');
const distDir = inject('e2eDistDir');
/**
 * How long a page may take to open, connect or show what it was sent (SwiftShader, a shared
 * machine): a bound for a hang, not a speed. 30 s was passed once with two suites running.
 */
const CONNECT_MS = 60_000;
/** expect.poll's limit for what the pages show next (its default, 1 s, is short on 2 shared cores). */
const WAIT = { timeout: CONNECT_MS };
/** The whole flow: four pages (one in an iframe) in one shared browser. A limit for a hang. */
const FLOW_MS = 240_000;
const PROJECTOR = { width: 1366, height: 768 };
const LESSON = 'lessons/02-forward-kinematics.html';

type Vec3 = [number, number, number];
interface IkWindow {
  ik: {
    ready?: Promise<void>;
    state?: () => { goal: Vec3 | null };
    setGoal?: (g: Vec3) => void;
    classroom?: { connected: boolean; pushes: number };
    teacher?: { code: string | null; students: number; connected: boolean };
  };
}

let srv: Running;
const contexts: BrowserContext[] = [];

async function openPage(url: string, errors: string[], label: string) {
  const ctx = await newContext();
  contexts.push(ctx);
  const page = await ctx.newPage();
  await page.setViewportSize(PROJECTOR);
  collectErrors(page, errors, label);
  await page.goto(url, { waitUntil: 'load', timeout: 60_000 });
  return page;
}

/** The playground's goal, once its app is ready (window.ik.ready). */
const goalOf = (page: Page) =>
  page.evaluate(async () => {
    const ik = (window as unknown as IkWindow).ik;
    await ik.ready;
    return ik.state!().goal!;
  });

const close = (a: Vec3, b: Vec3) => a.every((x, i) => Math.abs(x - b[i]!) < 1e-3);

describe.skipIf(!baseURL)('a live class: Follow me and Snapshot', () => {
  beforeAll(async () => {
    srv = await startServer({ data: tempDir(), args: ['--site', distDir, '--no-build'] });
  });
  afterAll(async () => {
    await Promise.all(contexts.map((c) => c.close().catch(() => {})));
    await srv?.stop();
  });

  it(
    "pushes the teacher's own playground as it changes, and shows a student's arm and goal",
    async () => {
      const errors: string[] = [];
      const t = await openPage(`${srv.url}/class/teacher.html`, errors, 'teacher');
      await t.locator('#btn-start').click();
      await t.waitForFunction(() => (window as unknown as IkWindow).ik.teacher?.connected, null, {
        timeout: CONNECT_MS,
      });
      const code = (await t.locator('#code').textContent())!;
      const key = (await t.evaluate(() => JSON.parse(localStorage.getItem('ik-class-teacher')!)))
        .key as string;

      const ada = await openPage(`${srv.url}/?class=${code}&name=Ada`, errors, 'Ada');
      await ada.waitForFunction(
        () => (window as unknown as IkWindow).ik?.classroom?.connected === true,
        null,
        { timeout: CONNECT_MS },
      );
      await t.locator('#students li[data-student]').first().waitFor();

      // Follow me: the playground opens in a tab of the teacher's, leading the class
      const popup = t.waitForEvent('popup');
      await t.locator('#btn-follow').click();
      const lead = await popup;
      collectErrors(lead, errors, 'lead');
      await lead.setViewportSize(PROJECTOR);
      const leadURL = new URL(lead.url());
      expect([
        leadURL.pathname,
        leadURL.searchParams.get('class'),
        leadURL.searchParams.get('lead'),
      ]).toEqual(['/index.html', code, '1']);
      const badge = lead.locator('.ik-lead-badge .what');
      await expect
        .poll(() => badge.textContent(), { timeout: CONNECT_MS })
        .toMatch(new RegExp(`^Leading class ${code}: push \\d+ sent`));
      // the lead page did not join as a student: the roster has Ada alone
      expect(await t.locator('#students li[data-student]').count()).toBe(1);

      // the teacher moves the goal in the lead tab: Ada's page follows to that goal
      const start = await goalOf(lead);
      const moved: Vec3 = [start[0] * 0.8, start[1] * 0.8 + 0.1, start[2]];
      await lead.evaluate((g) => (window as unknown as IkWindow).ik.setGoal!(g), moved);
      const shown = await goalOf(lead);
      await expect
        .poll(async () => close(await goalOf(ada).catch(() => [NaN, NaN, NaN] as Vec3), shown), {
          timeout: CONNECT_MS,
        })
        .toBe(true);

      // the dashboard: Follow me is on, and the state it names is the server's last push
      const leadText = t.locator('#lead');
      await expect.poll(() => leadText.getAttribute('data-on'), WAIT).toBe('true');
      const pushed = (await t.locator('#pushed').textContent())!;
      const state = / with (\?\S+)$/.exec(pushed)?.[1];
      expect(state).toBeTruthy();
      await expect.poll(() => t.locator('#lead .state').textContent(), WAIT).toBe(state);
      expect(await t.locator('#lead-pill').textContent()).toMatch(
        /^Follow me is on: push \d+ from your tab on the playground$/,
      );
      expect(await leadText.textContent()).toMatch(
        /^Follow me is on: your tab on the playground leads the class\. Last push \(\d+\): /,
      );

      // Ada moves her own goal; Snapshot shows her page at it, in the dashboard
      const hers: Vec3 = [shown[0] * 0.7, shown[1] * 0.7 - 0.15, shown[2]];
      await ada.evaluate((g) => (window as unknown as IkWindow).ik.setGoal!(g), hers);
      const adaGoal = await goalOf(ada);
      await t.locator('#students li[data-student] button.snap').first().click();
      await expect
        .poll(() => t.locator('#snapshot-status').textContent(), { timeout: CONNECT_MS })
        .toMatch(/^the playground as Student 1’s page showed it at /);
      expect(await t.locator('#snapshot-h').textContent()).toBe('Snapshot: Student 1');
      const frameEl = t.locator('#snapshot-frame');
      const src = new URL((await frameEl.getAttribute('src'))!);
      expect(src.pathname).toBe('/index.html');
      expect(src.searchParams.has('embed')).toBe(true);
      expect(src.searchParams.has('class')).toBe(false);
      const frame = (await (await frameEl.elementHandle())!.contentFrame())!;
      await frame.waitForFunction(() => (window as unknown as IkWindow).ik?.state, null, {
        timeout: CONNECT_MS,
      });
      const framed = await frame.evaluate(async () => {
        const ik = (window as unknown as IkWindow).ik;
        await ik.ready;
        return ik.state!().goal!;
      });
      expect(close(framed, adaGoal)).toBe(true);
      expect(close(framed, shown)).toBe(false); // hers, not the teacher's
      // the names toggle names her in the snapshot too (text, as in the roster)
      await t.locator('#show-names').check();
      expect(await t.locator('#snapshot-h').textContent()).toBe('Snapshot: Ada');
      await t.locator('#show-names').uncheck();
      await t.evaluate(() => scrollTo(0, 0));
      await t.waitForTimeout(1500); // the framed scene draws (SwiftShader)
      await screenshot(t, 'class-teacher-follow-snapshot');
      await screenshot(lead, 'class-lead-badge');
      expect(await axeSerious(t)).toEqual([]);

      // a student whose page is gone: the dashboard says it did not answer
      const bo = await openPage(`${srv.url}/?class=${code}&name=Bo`, errors, 'Bo');
      await bo.waitForFunction(
        () => (window as unknown as IkWindow).ik?.classroom?.connected === true,
        null,
        { timeout: CONNECT_MS },
      );
      await expect.poll(() => t.locator('#students li[data-student]').count(), WAIT).toBe(2);
      await bo.close();
      await expect.poll(() => t.locator('#students li[data-left="true"]').count(), WAIT).toBe(1);
      await t.locator('#students li[data-left="true"] button.snap').click();
      await expect
        .poll(() => t.locator('#snapshot-status').textContent(), { timeout: CONNECT_MS })
        .toBe(
          'Student 2’s page did not answer within 5 s: it may be closed, asleep (a locked phone) or offline. Ask again once it is back.',
        );
      expect(await t.locator('#snapshot-status').getAttribute('data-bad')).toBe('true');
      expect(await frameEl.isHidden()).toBe(true);

      // Stop on the dashboard ends Follow me: the lead tab says so, and pushes no more
      await t.locator('#btn-follow-stop').click();
      await expect
        .poll(() => badge.textContent(), WAIT)
        .toBe('Follow me stopped from the dashboard');
      expect(await lead.locator('.ik-lead-badge button').isHidden()).toBe(true);
      await expect.poll(() => t.locator('#lead-pill').isHidden(), WAIT).toBe(true);
      await expect.poll(() => leadText.getAttribute('data-on'), WAIT).toBe('false');
      expect(await leadText.textContent()).toBe(
        'Follow me is off: Follow me stopped from the dashboard.',
      );
      const before = (await api(srv.url, 'GET', `/api/sessions/${code}/summary`, { key })).status;
      expect(before).toBe(200);
      const seqBefore = await t.locator('#pushed').textContent();
      await lead.evaluate((g) => (window as unknown as IkWindow).ik.setGoal!(g), start);
      await lead.waitForTimeout(1200); // four of its polls: none may push
      expect(await t.locator('#pushed').textContent()).toBe(seqBefore);

      expectNoConsoleErrors(errors, 'the dashboard, the lead tab and the student pages');
    },
    FLOW_MS,
  );

  it(
    'Follow me on a lesson pushes that lesson once, without the teacher’s answers',
    async () => {
      const errors: string[] = [];
      const t = await openPage(`${srv.url}/class/teacher.html`, errors, 'teacher');
      await t.locator('#btn-start').click();
      await t.waitForFunction(() => (window as unknown as IkWindow).ik.teacher?.connected, null, {
        timeout: CONNECT_MS,
      });
      const code = (await t.locator('#code').textContent())!;
      const bo = await openPage(`${srv.url}/?class=${code}&name=Bo`, errors, 'Bo');
      await bo.waitForFunction(
        () => (window as unknown as IkWindow).ik?.classroom?.connected === true,
        null,
        { timeout: CONNECT_MS },
      );
      // the teacher's own lesson view (?teacher: its answers shown) is the one opened to lead
      await t.locator('#link').fill(`${srv.url}/${LESSON}?teacher`);
      const popup = t.waitForEvent('popup');
      await t.locator('#btn-follow').click();
      const lead = await popup;
      collectErrors(lead, errors, 'lead');
      expect(new URL(lead.url()).pathname).toBe(`/${LESSON}`);
      await expect
        .poll(() => lead.locator('.ik-lead-badge .what').textContent(), { timeout: CONNECT_MS })
        .toBe(`Leading class ${code}: push 1 sent`);
      // Bo's page opens the lesson, and not its teacher's view
      await bo.waitForURL((u) => u.pathname === `/${LESSON}`, { timeout: CONNECT_MS });
      expect(new URL(bo.url()).searchParams.has('teacher')).toBe(false);
      expect(await t.locator('#pushed').textContent()).toBe(`Last push (1): ${LESSON}`);
      // nothing changes in the lead tab's address: no second push
      await lead.waitForTimeout(1200);
      expect(await lead.locator('.ik-lead-badge .what').textContent()).toBe(
        `Leading class ${code}: push 1 sent`,
      );
      expectNoConsoleErrors(errors, 'the dashboard, the lead lesson and the student page');
    },
    FLOW_MS,
  );
});

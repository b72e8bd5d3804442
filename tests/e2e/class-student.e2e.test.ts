/**
 * The student's side of a live class (issue 22) in Chromium, against the real class server
 * (server/, started as a process on port 0 serving this run's build): pages opened with
 * ?class=&name= join and show a badge, follow a teacher's push, send their answers, cannot push
 * themselves, and after a server restart reconnect by themselves and send the answer given
 * while the server was down. The teacher is a WebSocket client and the API (the dashboard is
 * not built yet).
 */
import type { BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { api, newSession, startServer, teacher, tempDir, type Running } from '../server/harness.ts';
import { collectErrors, expectNoConsoleErrors, newContext, screenshot } from './harness.ts';

const baseURL = inject('e2eBaseURL');
const distDir = inject('e2eDistDir');
const LESSON = 'lessons/02-forward-kinematics.html';
const SLUG = '02-forward-kinematics';
/** How long a page may take to open and connect (SwiftShader, a shared machine): a hang, not speed. */
const CONNECT_MS = 30_000;

interface ClassWindow {
  ik: {
    classroom: {
      code: string;
      name: string;
      connected: boolean;
      following: boolean;
      pushes: number;
    };
  };
}

/** Chromium reports a refused WebSocket as a console error: expected while the server is down, and only then. */
const WS_REFUSED = /WebSocket connection to 'ws:\/\/127\.0\.0\.1:\d+\/ws' failed/;

let srv: Running;
let data: string;
const contexts: BrowserContext[] = [];

async function studentPage(url: string, errors: string[], phone = false): Promise<Page> {
  const ctx = await newContext();
  contexts.push(ctx);
  const page = await ctx.newPage();
  if (phone) await page.setViewportSize({ width: 390, height: 844 });
  collectErrors(page, errors, `student ${contexts.length}`);
  await page.goto(url, { waitUntil: 'load', timeout: 60_000 });
  return page;
}

const connected = (page: Page) =>
  page.waitForFunction(
    () => (window as unknown as ClassWindow).ik?.classroom?.connected === true,
    null,
    { timeout: CONNECT_MS },
  );

const classroom = (page: Page) =>
  page.evaluate(() => ({ ...(window as unknown as ClassWindow).ik.classroom }));

/** Type a number into an exercise and press Check; the state the widget marked ('correct' or 'wrong'). */
async function answerNumber(page: Page, id: string, text: string): Promise<string> {
  const section = page.locator(`section[data-exercise="${id}"]`);
  await section.locator('.ex-numeric input').fill(text);
  await section.locator('button.ex-check').click();
  await page.waitForFunction(
    (i) =>
      /correct|wrong/.test(
        document.querySelector<HTMLElement>(`section[data-exercise="${i}"]`)!.dataset.state ?? '',
      ),
    id,
  );
  return (await section.getAttribute('data-state'))!;
}

/**
 * Three student pages and a teacher's socket in one test: 35 s on an idle machine, past the
 * e2e default of 60 s in a full run on the shared 2 cores. A limit for a hang, not for speed.
 */
const FLOW_MS = 240_000;

describe.skipIf(!baseURL)('a live class: the student side', () => {
  beforeAll(async () => {
    data = tempDir();
    srv = await startServer({ data, args: ['--site', distDir, '--no-build'] });
  });
  afterAll(async () => {
    await Promise.all(contexts.map((c) => c.close().catch(() => {})));
    await srv?.stop();
  });

  it(
    'three students follow a push, their answers reach the teacher and the summary, and none can push',
    async () => {
      const s = await newSession(srv.url);
      const { c: t } = await teacher(srv.url, s.code, s.teacherKey);
      const errors: string[] = [];
      const xss = '<img src=x onerror=alert(1)>';
      const join = (page: string, name: string) =>
        `${srv.url}/${page}?class=${s.code}&name=${encodeURIComponent(name)}`;
      const pages = [
        await studentPage(join('', 'Ada'), errors, true),
        await studentPage(join(LESSON, 'Bo'), errors),
        await studentPage(join('lessons/04-jacobian.html', xss), errors),
      ];
      for (const p of pages) await connected(p);
      expect(await classroom(pages[0])).toEqual({
        code: s.code,
        name: 'Ada',
        connected: true,
        following: true,
        pushes: 0,
      });
      // the badge, as a phone shows it; the XSS name is text on the third page
      await expect
        .poll(() => pages[0].locator('.ik-class-badge').textContent())
        .toContain(`Class ${s.code} · Ada`);
      // the page has room below its last line for the fixed badge: scrolled to the end, it covers nothing
      const room = await pages[0].evaluate(() => {
        const b = document.querySelector('.ik-class-badge')!.getBoundingClientRect();
        return {
          padding: parseFloat(getComputedStyle(document.body).paddingBottom),
          needed: innerHeight - b.top,
        };
      });
      expect(room.padding).toBeGreaterThanOrEqual(room.needed);
      await pages[0].evaluate(() => scrollTo(0, document.documentElement.scrollHeight));
      await screenshot(pages[0], 'class-student-badge-phone');
      expect(await pages[2].locator('.ik-class-badge .who').textContent()).toBe(
        `Class ${s.code} · ${xss}`,
      );
      expect(await pages[2].locator('.ik-class-badge img').count()).toBe(0);

      const r = await api(srv.url, 'POST', `/api/sessions/${s.code}/push`, {
        key: s.teacherKey,
        body: { page: LESSON, state: '?teacher=0' },
      });
      expect(r.json.delivered).toBe(3);
      for (const p of pages) {
        await p.waitForURL(
          (u) => u.pathname === `/${LESSON}` && u.searchParams.get('teacher') === '0',
          { timeout: CONNECT_MS },
        );
        await connected(p);
        expect((await classroom(p)).pushes).toBe(1);
      }

      const marked = [];
      for (const [i, p] of pages.entries())
        marked.push(await answerNumber(p, 'ninety', ['1.5', '2', 'π/2'][i]));
      const seen = [await t.next('answer'), await t.next('answer'), await t.next('answer')];
      expect(seen.map((a) => a.student.name).sort()).toEqual(['Ada', 'Bo', xss].sort());
      const sum = await api(srv.url, 'GET', `/api/sessions/${s.code}/summary`, {
        key: s.teacherKey,
      });
      const ex = sum.json.exercises[`${SLUG}:ninety`];
      expect(ex.answered).toBe(3);
      expect(ex.correct).toBe(marked.filter((m) => m === 'correct').length);
      // the numbers as the widget read them: π/2 is 1.5707…
      expect([...ex.values].sort()).toEqual([1.5, Math.PI / 2, 2].sort());

      // a student's page has the code and its own token, and neither opens a teacher route
      const statuses = await pages[1].evaluate(async (code) => {
        const post = (headers: Record<string, string>) =>
          fetch(`/api/sessions/${code}/push`, {
            method: 'POST',
            headers: { 'content-type': 'application/json', ...headers },
            body: '{"page":"playground","state":""}',
          }).then((x) => x.status);
        const token = JSON.parse(localStorage.getItem(`ik-class:${code}`)!).resume as string;
        return [await post({}), await post({ authorization: `Bearer ${token}` })];
      }, s.code);
      expect(statuses).toEqual([401, 401]);
      t.close();
      // Chromium reports each of those two 401s as a console error: the ones asked for, and only they
      const refused = (e: string) =>
        e.includes(`status of 401 (Unauthorized) (${srv.url}/api/sessions/${s.code}/push)`);
      expect(errors.filter(refused)).toHaveLength(2);
      expectNoConsoleErrors(
        errors.filter((e) => !refused(e)),
        'student pages',
      );
    },
    FLOW_MS,
  );

  it('pace: pause covers the screen, release uncovers it, lock opens the locked page', async () => {
    const s = await newSession(srv.url);
    const errors: string[] = [];
    const page = await studentPage(`${srv.url}/${LESSON}?class=${s.code}&name=Di`, errors);
    await connected(page);
    const pace = (body: object) =>
      api(srv.url, 'POST', `/api/sessions/${s.code}/pace`, { key: s.teacherKey, body });
    await pace({ mode: 'pause' });
    await expect
      .poll(() => page.locator('.ik-class-pause').textContent())
      .toContain('paused the class');
    await screenshot(page, 'class-student-paused');
    await pace({ mode: 'release' });
    await expect.poll(() => page.locator('.ik-class-pause').count()).toBe(0);
    await pace({ mode: 'lock', page: 'lessons/04-jacobian.html' });
    await page.waitForURL(
      (u) => u.pathname === '/lessons/04-jacobian.html' && u.searchParams.get('class') === s.code,
      { timeout: CONNECT_MS },
    );
    await connected(page);
    expect(await classroom(page)).toMatchObject({ name: 'Di', connected: true });
    expectNoConsoleErrors(errors, 'student page');
  });

  it('after a server restart the student reconnects by itself, and the answer given meanwhile arrives', async () => {
    const s = await newSession(srv.url);
    const errors: string[] = [];
    const page = await studentPage(`${srv.url}/${LESSON}?class=${s.code}&name=Cy`, errors);
    await connected(page);
    await answerNumber(page, 'ninety', '1.5');
    await expect.poll(() => page.locator('.ik-class-badge .state').textContent()).toBe('connected');

    const port = srv.port;
    expect(await srv.stop()).toBe(0);
    await page.waitForFunction(
      () => !(window as unknown as ClassWindow).ik.classroom.connected,
      null,
      { timeout: CONNECT_MS },
    );
    await answerNumber(page, 'elbow', '0.5');
    await expect
      .poll(() => page.locator('.ik-class-badge .state').textContent())
      .toContain('1 answer to send');
    await screenshot(page, 'class-student-offline');

    srv = await startServer({
      data,
      args: ['--site', distDir, '--no-build', '--port', String(port)],
    });
    await connected(page);
    await expect
      .poll(() => page.locator('.ik-class-badge .state').textContent(), { timeout: CONNECT_MS })
      .toBe('connected');
    const sum = await api(srv.url, 'GET', `/api/sessions/${s.code}/summary`, { key: s.teacherKey });
    expect(sum.json.students).toBe(1); // the same student, not a second one
    expect(Object.keys(sum.json.exercises).sort()).toEqual([`${SLUG}:elbow`, `${SLUG}:ninety`]);
    expect(sum.json.exercises[`${SLUG}:elbow`].values).toEqual([0.5]);
    expectNoConsoleErrors(
      errors.filter((e) => !WS_REFUSED.test(e)),
      'student page',
    );
  });
});

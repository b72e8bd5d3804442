/**
 * The teacher's dashboard of a live class (class/teacher.html, issue 22) in Chromium, against
 * the real class server (server/, a process on port 0 serving this run's build) and real student
 * pages: a session is started with one button, its key kept in the browser and a recovery link;
 * the QR code is the join address; students join (one through the join page the QR code opens)
 * and appear anonymised, then named with the toggle, a name of markup shown as text; a push and
 * a lock reach them, pause and release cover and uncover their screens; their answers make the
 * histogram, which Reveal to class shows on their pages; answers.csv downloads. And the errors: a rejected key, no class server.
 */
import { readFile } from 'node:fs/promises';
import type { BrowserContext, Page } from 'playwright-core';
import { encode } from 'uqr';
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
const LESSON = 'lessons/02-forward-kinematics.html';
const SLUG = '02-forward-kinematics';
/** How long a page may take to open and connect (SwiftShader, a shared machine): a hang, not speed. */
const CONNECT_MS = 30_000;
/** The whole class flow: four pages in one shared browser, each page load seconds under load. */
const FLOW_MS = 240_000;
const PROJECTOR = { width: 1366, height: 768 };
const PHONE = { width: 390, height: 844 };
const XSS = '<img src=x onerror=alert(1)>';

interface IkWindow {
  ik: {
    classroom?: { connected: boolean; pushes: number };
    teacher?: { code: string | null; students: number; connected: boolean };
  };
}

let srv: Running;
const contexts: BrowserContext[] = [];

async function openPage(url: string, errors: string[], label: string, size = PROJECTOR) {
  const ctx = await newContext();
  contexts.push(ctx);
  const page = await ctx.newPage();
  await page.setViewportSize(size);
  collectErrors(page, errors, label);
  // a dialog (alert(1) from a name run as markup) would be a failure: record it
  page.on('dialog', (d) => {
    errors.push(`[${label}] dialog: ${d.message()}`);
    void d.dismiss();
  });
  await page.goto(url, { waitUntil: 'load', timeout: 60_000 });
  return page;
}

const studentConnected = (page: Page) =>
  page.waitForFunction(
    () => (window as unknown as IkWindow).ik?.classroom?.connected === true,
    null,
    { timeout: CONNECT_MS },
  );

const teacherConnected = (page: Page) =>
  page.waitForFunction(
    () => (window as unknown as IkWindow).ik?.teacher?.connected === true,
    null,
    { timeout: CONNECT_MS },
  );

const studentLabels = (page: Page) => page.locator('#students li .who').allTextContents();

/** The QR code's modules as the page drew them: the SVG path's unit squares, less the quiet zone. */
async function drawnModules(page: Page): Promise<boolean[][]> {
  return page.evaluate(() => {
    const svg = document.querySelector('#qr svg')!;
    const n = Number(svg.getAttribute('data-modules'));
    const quiet = (Number(svg.getAttribute('viewBox')!.split(' ')[2]) - n) / 2;
    const grid = Array.from({ length: n }, () => new Array<boolean>(n).fill(false));
    const d = svg.querySelector('path')!.getAttribute('d')!;
    for (const m of d.matchAll(/M(\d+) (\d+)h1v1h-1z/g))
      grid[Number(m[2]) - quiet]![Number(m[1]) - quiet] = true;
    return grid;
  });
}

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

describe.skipIf(!baseURL)('a live class: the teacher’s dashboard', () => {
  beforeAll(async () => {
    srv = await startServer({ data: tempDir(), args: ['--site', distDir, '--no-build'] });
  });
  afterAll(async () => {
    await Promise.all(contexts.map((c) => c.close().catch(() => {})));
    await srv?.stop();
  });

  it(
    'starts a session, sees students join and answer, pushes, paces, and exports',
    async () => {
      const errors: string[] = [];
      const t = await openPage(`${srv.url}/class/teacher.html`, errors, 'teacher');
      await screenshot(t, 'class-teacher-start');
      expect(await axeSerious(t)).toEqual([]);
      // by keyboard: Tab reaches Start (after the header's two links and theme button), Enter presses it
      for (let i = 0; i < 4; i++) await t.keyboard.press('Tab');
      expect(await t.evaluate(() => document.activeElement?.id)).toBe('btn-start');
      await t.keyboard.press('Enter');
      await teacherConnected(t);
      const code = (await t.locator('#code').textContent())!;
      expect(code).toMatch(/^[23456789ABCDEFGHJKLMNPQRSTUVWXYZ]{6}$/);

      // the key: in this browser's storage and in the recovery link's fragment, and it is the
      // session's (the summary route opens with it); the page's own address carries none
      const kept = await t.evaluate(() => JSON.parse(localStorage.getItem('ik-class-teacher')!));
      expect(kept.code).toBe(code);
      const recovery = new URL((await t.locator('#recovery').getAttribute('href'))!);
      expect(recovery.search).toBe('');
      expect(new URLSearchParams(recovery.hash.slice(1)).get('key')).toBe(kept.key);
      expect(new URL(t.url()).hash + new URL(t.url()).search).toBe('');
      expect(
        (await api(srv.url, 'GET', `/api/sessions/${code}/summary`, { key: kept.key })).status,
      ).toBe(200);

      // the QR code is the join address: the modules drawn are uqr's for that text (level M)
      const join = `${srv.url}/class/join.html?class=${code}`;
      await t.locator('#qr svg').waitFor();
      expect(await drawnModules(t)).toEqual(encode(join, { ecc: 'M', border: 0 }).data);
      await screenshot(t, 'class-teacher-code-projector');

      // students: one through the join page on a phone, two opening a lesson's address
      const phone = await openPage(join, errors, 'student Ada', PHONE);
      expect(await phone.locator('#class').inputValue()).toBe(code);
      await phone.locator('#name').fill('Ada');
      await phone.getByRole('button', { name: 'Join' }).click();
      await phone.waitForURL((u) => u.pathname === '/lessons/index.html', { timeout: CONNECT_MS });
      await studentConnected(phone);
      const at = (name: string) =>
        `${srv.url}/${LESSON}?class=${code}&name=${encodeURIComponent(name)}`;
      const bo = await openPage(at('Bo'), errors, 'student Bo');
      const x = await openPage(at(XSS), errors, 'student XSS');
      for (const p of [bo, x]) await studentConnected(p);

      // anonymised by default: three students, no name on the page
      await expect.poll(() => studentLabels(t)).toEqual(['Student 1', 'Student 2', 'Student 3']);
      const roster = (await t.locator('.roster').textContent())!;
      for (const n of ['Ada', 'Bo', '<img']) expect(roster).not.toContain(n);
      // names on the toggle, the XSS name as text: no element made of it
      await t.getByLabel('Show names').focus();
      await t.keyboard.press('Space'); // a keyboard's toggle
      expect(await studentLabels(t)).toEqual(['Ada', 'Bo', XSS]);
      expect(await t.locator('#students img, #students [onerror]').count()).toBe(0);

      // a push of a pasted link reaches every following student
      await t.locator('#link').fill(`${srv.url}/${LESSON}?teacher=0`);
      await t.getByRole('button', { name: 'Push' }).click();
      for (const p of [phone, bo, x]) {
        await p.waitForURL(
          (u) => u.pathname === `/${LESSON}` && u.searchParams.get('teacher') === '0',
          { timeout: CONNECT_MS },
        );
        await studentConnected(p);
      }
      await expect
        .poll(() => t.locator('#pushed').textContent())
        .toContain(`${LESSON} with ?teacher=0`);

      // their answers make the histogram: the bars are the summary's numbers
      const marked = [
        await answerNumber(phone, 'ninety', '1.5'),
        await answerNumber(bo, 'ninety', '2'),
        await answerNumber(x, 'ninety', '1.5'),
      ];
      const fig = t.locator(`figure[data-exercise="${SLUG}:ninety"]`);
      const right = marked.filter((m) => m === 'correct').length;
      await expect
        .poll(() => fig.locator('.counts').textContent())
        .toBe(` 3 answered, ${right} correct`);
      const sum = await api(srv.url, 'GET', `/api/sessions/${code}/summary`, { key: kept.key });
      const values: number[] = sum.json.exercises[`${SLUG}:ninety`].values;
      const bars = await fig
        .locator('.bars li')
        .evaluateAll((lis) =>
          lis.map((li) => [
            li.querySelector('.label')!.textContent,
            Number(li.querySelector('.n')!.textContent),
          ]),
        );
      const byValue = [...new Set(values)].sort((a, b) => a - b);
      expect(bars).toEqual(byValue.map((v) => [String(v), values.filter((w) => w === v).length]));
      expect(bars).toEqual([
        ['1.5', 2],
        ['2', 1],
      ]);
      await t.getByLabel('Show names').uncheck();
      await screenshot(t, 'class-teacher-histogram-projector');

      // Reveal to class: every student sees the same bars, with no names and no marks
      await fig.getByRole('button', { name: 'Reveal to class' }).click();
      for (const p of [phone, bo, x]) {
        const panel = p.locator('.ik-class-reveal');
        await expect.poll(() => panel.count()).toBe(1);
        expect(await panel.locator('.count').textContent()).toContain('3 answers');
        // the lesson's own title of the exercise
        const own = await p.evaluate(() =>
          document.querySelector('#ex-ninety .ex-title')!.firstChild!.textContent!.trim(),
        );
        expect(await panel.locator('h2').textContent()).toBe(`How the class answered: ${own}`);
        const shown = await panel
          .locator('li')
          .evaluateAll((lis) =>
            lis.map((li) => [
              li.querySelector('.label')!.textContent,
              Number(li.querySelector('.n')!.textContent),
            ]),
          );
        expect(shown).toEqual(bars);
        const text = (await panel.textContent())!;
        for (const n of ['Ada', 'Bo', '<img', 'correct']) expect(text).not.toContain(n);
      }
      await screenshot(phone, 'class-student-reveal-phone');
      await fig.getByRole('button', { name: 'Hide from class' }).click();
      for (const p of [phone, bo, x])
        await expect.poll(() => p.locator('.ik-class-reveal').count()).toBe(0);

      // pace from the dashboard: pause covers each screen, release uncovers it
      await t.getByRole('button', { name: 'Pause all' }).click();
      for (const p of [phone, bo, x])
        await expect.poll(() => p.locator('.ik-class-pause').count()).toBe(1);
      expect(await t.locator('#pace').textContent()).toContain('paused');
      await t.getByRole('button', { name: 'Release' }).click();
      for (const p of [phone, bo, x])
        await expect.poll(() => p.locator('.ik-class-pause').count()).toBe(0);
      expect(await t.locator('#pace').textContent()).toContain('free');
      // lock to a pasted lesson: every page opens it
      await t.locator('#link').fill(`${srv.url}/lessons/04-jacobian.html`);
      await t.getByRole('button', { name: 'Lock to this page' }).click();
      for (const p of [phone, bo])
        await p.waitForURL((u) => u.pathname === '/lessons/04-jacobian.html', {
          timeout: CONNECT_MS,
        });
      expect(await t.locator('#pace').textContent()).toContain(
        'locked to lessons/04-jacobian.html',
      );
      await t.getByRole('button', { name: 'Release' }).click();

      // answers.csv: every answer, the XSS name as a cell of text
      const [download] = await Promise.all([
        t.waitForEvent('download'),
        t.getByRole('button', { name: 'Download answers.csv' }).click(),
      ]);
      expect(download.suggestedFilename()).toBe(`answers-${code}.csv`);
      const csv = await readFile((await download.path())!, 'utf8');
      const rows = csv.trim().split(/\r?\n/);
      expect(rows[0]).toBe('time,student,exercise,kind,value,correct');
      expect(rows.slice(1)).toHaveLength(3);
      expect(csv).toContain(XSS);
      expect(csv).toContain(`${SLUG}:ninety`);

      expect(await axeSerious(t)).toEqual([]);
      // the light theme, for a projector
      await t.getByRole('button', { name: 'Light (projector)' }).click();
      expect(await axeSerious(t)).toEqual([]);
      await screenshot(t, 'class-teacher-light-projector');
      // the dashboard on a phone: one column, the code first
      await t.setViewportSize(PHONE);
      await screenshot(t, 'class-teacher-phone');
      const overflow = await t.evaluate(() => document.documentElement.scrollWidth - innerWidth);
      expect(overflow).toBeLessThanOrEqual(0);

      // the dashboard opened again (a reload) comes back to the same session from storage
      await t.reload();
      await teacherConnected(t);
      expect(await t.locator('#code').textContent()).toBe(code);
      await expect.poll(() => studentLabels(t)).toHaveLength(3);
      expectNoConsoleErrors(errors, 'teacher and student pages');
    },
    FLOW_MS,
  );

  it('the recovery link opens the session in another browser; a wrong key is said to be rejected', async () => {
    const s = await api(srv.url, 'POST', '/api/sessions');
    const { code, teacherKey } = s.json as { code: string; teacherKey: string };
    const errors: string[] = [];
    const ok = await openPage(
      `${srv.url}/class/teacher.html#code=${code}&key=${teacherKey}`,
      errors,
      'teacher by link',
    );
    await teacherConnected(ok);
    expect(await ok.locator('#code').textContent()).toBe(code);
    // the key left the address bar (kept in storage), so a screen share does not show it
    expect(new URL(ok.url()).hash).toBe('');

    const bad = await openPage(
      `${srv.url}/class/teacher.html#code=${code}&key=${'x'.repeat(43)}`,
      errors,
      'teacher with a wrong key',
    );
    await expect
      .poll(() => bad.locator('#error').textContent(), { timeout: CONNECT_MS })
      .toContain('rejected this browser’s teacher key');
    expect(await bad.locator('#error').textContent()).toContain('recovery link');
    expect(await bad.locator('#conn').textContent()).toContain('rejected');
    expectNoConsoleErrors(errors, 'teacher pages');
  });

  it('without a class server, Start says how to run one', async () => {
    const errors: string[] = [];
    // the static site of the e2e run: no /api/ behind it
    const page = await openPage(new URL('class/teacher.html', baseURL).href, errors, 'static');
    await page.getByRole('button', { name: 'Start a session' }).click();
    await expect
      .poll(() => page.locator('#error').textContent())
      .toContain('The class server cannot be reached');
    expect(await page.locator('#error').textContent()).toContain('npm run class');
    await screenshot(page, 'class-teacher-no-server');
    // Chromium logs the static server's refusal of the POST; that one only
    const refused = (e: string) => /Failed to load resource.*\/api\/sessions/.test(e);
    expect(errors.filter(refused)).toHaveLength(1);
    expectNoConsoleErrors(
      errors.filter((e) => !refused(e)),
      'the static teacher page',
    );
  });
});

/**
 * Past one machine (issue 22), in Chromium: Debian's redis-server on a free loopback port, two
 * class server processes sharing it (REDIS_URL) and one data folder, both serving this run's
 * build. The teacher is on process 1 (the API and a watching socket), a student's lesson page in
 * Chromium is on process 2: a push made on 1 reaches the page on 2, which opens the pushed state
 * within the second; the answer the student gives on 2 reaches the teacher's socket on 1
 * and is in the summary process 1 answers. Without redis-server the test is skipped with a
 * message (under CI=true it fails: .ci/run installs it).
 */
import type { ChildProcess } from 'node:child_process';
import type { BrowserContext } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { api, newSession, startServer, teacher, tempDir, type Running } from '../server/harness.ts';
import { ci, freePort, haveRedis, MISSING, MISSING_CI, startRedis } from '../server/redisServer.ts';
import { collectErrors, expectNoConsoleErrors, newContext } from './harness.ts';

const baseURL = inject('e2eBaseURL');
const distDir = inject('e2eDistDir');
const LESSON = 'lessons/02-forward-kinematics.html';
const SLUG = '02-forward-kinematics';
/** The promise: every following student's page takes a push within a second. */
const PUSH_DEADLINE_MS = 1000;
/** How long a page may take to open and connect (SwiftShader, a shared machine): a hang, not speed. */
const CONNECT_MS = 30_000;
const FLOW_MS = 180_000;

if (!haveRedis && !ci) console.warn(MISSING.replace('[server]', '[e2e]'));

describe.skipIf(!baseURL || (!haveRedis && !ci))(
  'a live class on two processes through Redis',
  () => {
    let redis: ChildProcess | null = null;
    let one: Running | undefined, two: Running | undefined;
    let ctx: BrowserContext | undefined;

    beforeAll(async () => {
      if (!haveRedis) throw new Error(MISSING_CI);
      const port = await freePort();
      redis = await startRedis(port);
      const data = tempDir();
      const opts = {
        data,
        args: ['--site', distDir, '--no-build'],
        env: { REDIS_URL: `redis://127.0.0.1:${port}` },
      };
      [one, two] = await Promise.all([startServer(opts), startServer(opts)]);
    });
    afterAll(async () => {
      await ctx?.close().catch(() => {});
      await Promise.all([one?.stop(), two?.stop()]);
      if (redis && redis.exitCode === null) {
        const gone = new Promise((ok) => redis!.once('exit', ok));
        redis.kill('SIGTERM');
        await gone;
      }
    });

    it(
      'a push on process 1 reaches a page on process 2; its answer is in the summary of 1',
      async () => {
        const s = await newSession(one!.url);
        const { c: t } = await teacher(one!.url, s.code, s.teacherKey);
        const errors: string[] = [];
        ctx = await newContext();
        const page = await ctx.newPage();
        collectErrors(page, errors, 'student on process 2');
        await page.goto(`${two!.url}/${LESSON}?class=${s.code}&name=Ada`, {
          waitUntil: 'load',
          timeout: 60_000,
        });
        await page.waitForFunction(
          () =>
            (window as unknown as { ik?: { classroom?: { connected: boolean } } }).ik?.classroom
              ?.connected === true,
          null,
          { timeout: CONNECT_MS },
        );
        expect((await t.next('joined')).student.name).toBe('Ada'); // through Redis

        // the page asks for the pushed address as soon as the push reaches it
        const opened = page.waitForRequest(
          (r) => {
            const u = new URL(r.url());
            return u.pathname === `/${LESSON}` && u.searchParams.get('teacher') === '0';
          },
          { timeout: PUSH_DEADLINE_MS },
        );
        const sent = Date.now();
        const r = await api(one!.url, 'POST', `/api/sessions/${s.code}/push`, {
          key: s.teacherKey,
          body: { page: LESSON, state: '?teacher=0' },
        });
        expect([r.status, r.json.delivered]).toEqual([200, 0]); // no student on process 1
        const req = await opened;
        console.log(
          `[e2e] push on process 1 → the page on process 2 asks for it: ${Date.now() - sent} ms`,
        );
        expect(new URL(req.url()).origin).toBe(two!.url);
        await page.waitForURL((u) => u.searchParams.get('teacher') === '0', {
          timeout: CONNECT_MS,
        });
        await page.waitForFunction(
          () =>
            (window as unknown as { ik?: { classroom?: { connected: boolean; pushes: number } } })
              .ik?.classroom?.pushes === 1,
          null,
          { timeout: CONNECT_MS },
        );

        // the answer, given on process 2
        const section = page.locator('section[data-exercise="ninety"]');
        await section.locator('.ex-numeric input').fill('π/2');
        await section.locator('button.ex-check').click();
        const seen = await t.next('answer', CONNECT_MS);
        expect(seen).toMatchObject({
          student: { name: 'Ada' },
          exercise: `${SLUG}:ninety`,
          kind: 'numeric',
          value: Math.PI / 2,
        });
        const marked = (await section.getAttribute('data-state')) === 'correct';
        const sum = await api(one!.url, 'GET', `/api/sessions/${s.code}/summary`, {
          key: s.teacherKey,
        });
        expect(sum.json.students).toBe(1);
        expect(sum.json.exercises[`${SLUG}:ninety`]).toEqual({
          answered: 1,
          correct: marked ? 1 : 0,
          values: [Math.PI / 2],
        });
        t.close();
        expectNoConsoleErrors(errors, 'the student page on process 2');
      },
      FLOW_MS,
    );
  },
);

/**
 * Two class server processes sharing sessions through Redis (REDIS_URL) and one SQLite file: a
 * teacher's push on one reaches a student on the other, the student's answer reaches the
 * teacher, and either process's summary has it; a Snapshot asked on one reaches the student on
 * the other, and its answer the teacher back. Debian's redis-server is started on a free
 * loopback port for the test (`apt-get install redis-server`; .ci/run installs it); without it
 * the test is skipped with a message, and under CI=true it fails.
 */
import type { ChildProcess } from 'node:child_process';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import {
  api,
  newSession,
  startServer,
  student,
  teacher,
  tempDir,
  type Running,
} from './harness.ts';
import { ci, freePort, haveRedis, MISSING, MISSING_CI, startRedis } from './redisServer.ts';

if (!haveRedis && !ci) console.warn(MISSING);

describe.runIf(haveRedis || ci)('two processes through Redis', () => {
  let redis: ChildProcess | null = null;
  let a: Running, b: Running;

  beforeAll(async () => {
    if (!haveRedis) throw new Error(MISSING_CI);
    const port = await freePort();
    redis = await startRedis(port);
    const data = tempDir();
    const env = { REDIS_URL: `redis://127.0.0.1:${port}` };
    [a, b] = await Promise.all([startServer({ data, env }), startServer({ data, env })]);
  });
  afterAll(async () => {
    await Promise.all([a?.stop(), b?.stop()]);
    redis?.kill('SIGTERM');
  });

  it('a push on one reaches a student on the other; the answer reaches the teacher back', async () => {
    expect(a.port).not.toBe(b.port);
    const s = await newSession(a.url);
    const { c: t } = await teacher(a.url, s.code, s.teacherKey);
    const { c } = await student(b.url, s.code, 'Ada'); // the session is found in the shared file
    const joined = await t.next('joined');
    expect(joined.student.name).toBe('Ada');

    const got = c.next('push', 1000);
    const r = await api(a.url, 'POST', `/api/sessions/${s.code}/push`, {
      key: s.teacherKey,
      body: { page: 'lessons/03-jacobian.html', state: '?preset=arm3' },
    });
    expect(r.json.delivered).toBe(0); // no student on process a: the push went through Redis
    expect(await got).toMatchObject({
      type: 'push',
      seq: 1,
      page: 'lessons/03-jacobian.html',
      state: '?preset=arm3',
    });

    c.send({ type: 'answer', id: 'r1', exercise: 'e1', kind: 'choice', value: 'b', correct: true });
    await c.next('ack');
    expect(await t.next('answer')).toMatchObject({
      student: { name: 'Ada' },
      exercise: 'e1',
      value: 'b',
    });
    for (const srv of [a, b]) {
      const sum = await api(srv.url, 'GET', `/api/sessions/${s.code}/summary`, {
        key: s.teacherKey,
      });
      expect(sum.json.exercises.e1).toEqual({ answered: 1, correct: 1, choices: { b: 1 } });
    }
    // a Snapshot asked on a reaches the one student on b, and its answer reaches the teacher on a
    const ask = await api(a.url, 'POST', `/api/sessions/${s.code}/snapshot`, {
      key: s.teacherKey,
      body: { student: joined.student.id },
    });
    expect([ask.status, ask.json.delivered]).toEqual([202, 0]);
    expect(await c.next('snapshot', 1000)).toEqual({ type: 'snapshot', request: ask.json.request });
    c.send({ type: 'snapshot', request: ask.json.request, page: 'playground', state: '?z=AB' });
    expect(await t.next('snapshot')).toMatchObject({
      request: ask.json.request,
      student: { name: 'Ada' },
      page: 'playground',
      state: '?z=AB',
    });

    // and the other way: a pace set on b reaches a student on a
    const { c: c2 } = await student(a.url, s.code, 'Bo');
    const paced = c2.next('pace', 1000);
    expect(
      (
        await api(b.url, 'POST', `/api/sessions/${s.code}/pace`, {
          key: s.teacherKey,
          body: { mode: 'pause' },
        })
      ).status,
    ).toBe(200);
    expect(await paced).toEqual({ type: 'pace', mode: 'pause' });
    c2.close();
    c.close();
    t.close();
  });
});

/**
 * The class server as a process (tests/server/harness.ts): every route and its auth cases, the
 * WebSocket protocol and its refusals, pushes reaching students, answers in the summary and the
 * CSV, the wrong-code limit, expiry, the static site, a clean stop, a restart that keeps
 * everything, and the backup command.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import Database from 'better-sqlite3';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CLOSE_RATE_LIMITED, CLOSE_REFUSED } from '../../server/app.ts';
import { WRONG_JOIN_LIMIT } from '../../server/limits.ts';
import { MAX_MESSAGE_BYTES } from '../../server/schema.ts';
import { DB_FILE } from '../../server/store.ts';
import {
  api,
  Client,
  newSession,
  ROOT,
  startServer,
  student,
  teacher,
  tempDir,
  type Running,
} from './harness.ts';

/** The spec's promise (issue 22): a push is on every following student's page within a second. */
const PUSH_DEADLINE_MS = 1000;

let srv: Running;
let data: string;

beforeAll(async () => {
  data = tempDir();
  srv = await startServer({ data });
});
afterAll(async () => {
  await srv?.stop();
});

describe('POST /api/sessions', () => {
  it('answers 201 with a join code and a secret key, and stores only the key’s digest', async () => {
    const r = await api(srv.url, 'POST', '/api/sessions');
    expect(r.status).toBe(201);
    expect(Object.keys(r.json).sort()).toEqual(['code', 'teacherKey']);
    expect(r.json.code).toMatch(/^[23456789ABCDEFGHJKLMNPQRSTUVWXYZ]{6}$/);
    expect(r.json.teacherKey.length).toBeGreaterThanOrEqual(43); // 32 random bytes, base64url
    const db = new Database(join(data, DB_FILE), { readonly: true });
    const row = db.prepare('SELECT * FROM sessions WHERE code = ?').get(r.json.code) as Record<
      string,
      unknown
    >;
    db.close();
    expect(JSON.stringify(row)).not.toContain(r.json.teacherKey);
    expect(row.key_hash).toMatch(/^[0-9a-f]{64}$/);
  });

  it('refuses a body with fields', async () => {
    const r = await api(srv.url, 'POST', '/api/sessions', { body: { code: 'AAAAAA' } });
    expect(r.status).toBe(400);
    expect(r.json.error).toContain('code: is not a known field');
  });
});

describe('the teacher routes', () => {
  let a: { code: string; teacherKey: string }, b: { code: string; teacherKey: string };
  beforeAll(async () => {
    a = await newSession(srv.url);
    b = await newSession(srv.url);
  });
  const routes: [string, string, unknown][] = [
    ['POST', 'push', { page: 'playground', state: '?preset=arm3' }],
    ['POST', 'pace', { mode: 'pause' }],
    ['POST', 'reveal', {}],
    ['GET', 'summary', undefined],
    ['GET', 'answers.csv', undefined],
  ];

  it.each(routes)(
    '%s %s: 401 without a key or with a key of no session, 403 with another session’s, 200 with its own',
    async (method, route, body) => {
      const path = `/api/sessions/${a.code}/${route}`;
      const none = await api(srv.url, method, path, { body });
      expect(none.status).toBe(401);
      expect(none.headers.get('www-authenticate')).toContain('Bearer');
      expect((await api(srv.url, method, path, { body, key: 'x'.repeat(43) })).status).toBe(401);
      expect((await api(srv.url, method, path, { body, key: b.teacherKey })).status).toBe(403);
      expect((await api(srv.url, method, path, { body, key: a.teacherKey })).status).toBe(200);
    },
  );

  it('a push body is checked, field by field', async () => {
    const path = `/api/sessions/${a.code}/push`;
    const cases: [unknown, string][] = [
      [{ page: 'playground' }, 'state: is required'],
      [{ page: 'admin', state: '' }, 'page: must be'],
      [{ page: 'playground', state: '', extra: 1 }, 'extra: is not a known field'],
      [{ page: 'playground', state: 5 }, 'state: must be a string'],
    ];
    for (const [body, error] of cases) {
      const r = await api(srv.url, 'POST', path, { key: a.teacherKey, body });
      expect(r.status).toBe(400);
      expect(r.json.error).toContain(error);
    }
    const bad = await api(srv.url, 'POST', path, { key: a.teacherKey, raw: '{"page":' });
    expect([bad.status, bad.json.error]).toEqual([400, 'body: must be JSON']);
    const big = await api(srv.url, 'POST', path, {
      key: a.teacherKey,
      raw: JSON.stringify({ page: 'playground', state: 'a'.repeat(MAX_MESSAGE_BYTES) }),
    });
    expect(big.status).toBe(413);
  });

  it('a wrong method or an unknown route is a 405 or a 404', async () => {
    expect(
      (await api(srv.url, 'GET', `/api/sessions/${a.code}/push`, { key: a.teacherKey })).status,
    ).toBe(405);
    expect(
      (await api(srv.url, 'GET', `/api/sessions/${a.code}/students`, { key: a.teacherKey })).status,
    ).toBe(404);
    expect((await api(srv.url, 'GET', '/api/nothing')).status).toBe(404);
  });

  it('GET /api/sessions/:code says whether a session is open (no key needed)', async () => {
    const r = await api(srv.url, 'GET', `/api/sessions/${a.code}`);
    expect(r.status).toBe(200);
    expect(r.json.code).toBe(a.code);
    expect(Object.keys(r.json).sort()).toEqual(['code', 'expiresAt', 'pace']);
  });
});

describe('the WebSocket protocol', () => {
  it('a push reaches three joined students within a second, in one message each', async () => {
    const s = await newSession(srv.url);
    const students = await Promise.all(['Ada', 'Bo', 'Cy'].map((n) => student(srv.url, s.code, n)));
    const { c: t } = await teacher(srv.url, s.code, s.teacherKey);
    const got = students.map(({ c }) => c.next('push', PUSH_DEADLINE_MS));
    const r = await api(srv.url, 'POST', `/api/sessions/${s.code}/push`, {
      key: s.teacherKey,
      body: { page: 'lessons/03-jacobian.html', state: '?preset=arm3&goal=1.2,0.4,0' },
    });
    expect(r.status).toBe(200);
    expect(r.json.delivered).toBe(3);
    for (const m of await Promise.all(got)) {
      expect(m).toMatchObject({
        type: 'push',
        seq: 1,
        page: 'lessons/03-jacobian.html',
        state: '?preset=arm3&goal=1.2,0.4,0',
      });
    }
    expect((await t.next('pushed')).seq).toBe(1);
    // a student who joins later is welcomed with the last push and the pace
    const late = await student(srv.url, s.code, 'Di');
    expect(late.welcome.push).toMatchObject({ seq: 1, page: 'lessons/03-jacobian.html' });
    expect(late.welcome.pace).toEqual({ mode: 'release' });
    [...students.map((x) => x.c), late.c, t].forEach((c) => c.close());
  });

  it('pace reaches the students, and later joins see it', async () => {
    const s = await newSession(srv.url);
    const { c } = await student(srv.url, s.code, 'Ada');
    const got = c.next('pace');
    const body = { mode: 'lock', page: 'lessons/03-jacobian.html', section: 'predict-1' };
    expect(
      (await api(srv.url, 'POST', `/api/sessions/${s.code}/pace`, { key: s.teacherKey, body }))
        .status,
    ).toBe(200);
    expect(await got).toEqual({ type: 'pace', ...body });
    const late = await student(srv.url, s.code, 'Bo');
    expect(late.welcome.pace).toEqual(body);
    c.close();
    late.c.close();
  });

  it('reveal shows the students an exercise’s answers as the summary counts them, without names or marks', async () => {
    const s = await newSession(srv.url);
    const xss = '<img src=x onerror=alert(1)>';
    const ada = await student(srv.url, s.code, 'Ada');
    const bo = await student(srv.url, s.code, xss);
    const answer = (c: Client, id: string, value: string, correct: boolean) => {
      c.send({ type: 'answer', id, exercise: 'l4:pick', kind: 'choice', value, correct });
      return c.next('ack');
    };
    await answer(ada.c, 'a1', '0', false);
    await answer(ada.c, 'a2', '1', true); // Ada changed her mind: her latest counts
    await answer(bo.c, 'b1', '1', true);
    const reveal = (body: object) =>
      api(srv.url, 'POST', `/api/sessions/${s.code}/reveal`, { key: s.teacherKey, body });
    const got = [ada.c.next('reveal'), bo.c.next('reveal')];
    const r = await reveal({ exercise: 'l4:pick' });
    expect(r.status).toBe(200);
    const sum = await api(srv.url, 'GET', `/api/sessions/${s.code}/summary`, { key: s.teacherKey });
    const { answered, choices } = sum.json.exercises['l4:pick'];
    const shown = { type: 'reveal', exercise: 'l4:pick', answered, choices };
    expect(shown).toEqual({
      type: 'reveal',
      exercise: 'l4:pick',
      answered: 2,
      choices: { '1': 2 },
    });
    expect(r.json).toEqual(shown);
    for (const m of await Promise.all(got)) expect(m).toEqual(shown);
    expect(JSON.stringify(r.json)).not.toMatch(/Ada|img|correct/);
    // an exercise no one answered yet: zero answered; {} takes the reveal away
    expect((await reveal({ exercise: 'l4:other' })).json).toEqual({
      type: 'reveal',
      exercise: 'l4:other',
      answered: 0,
    });
    const hidden = ada.c.next('reveal', 5000, (m) => m.exercise === null);
    expect((await reveal({})).json).toEqual({ type: 'reveal', exercise: null });
    await hidden;
    const bad = await reveal({ exercise: 'no spaces' });
    expect(bad.status).toBe(400);
    expect(bad.json.error).toContain('exercise:');
    ada.c.close();
    bo.c.close();
  });

  it('a teacher sees joins and answers live; answers are acknowledged, and a re-sent one counts once', async () => {
    const s = await newSession(srv.url);
    const { c: t, watching } = await teacher(srv.url, s.code, s.teacherKey);
    expect(watching.students).toEqual([]);
    const xss = '<img src=x onerror=alert(1)>';
    const { c, welcome } = await student(srv.url, s.code, xss);
    expect(welcome.name).toBe(xss); // echoed as the text it is
    const joined = await t.next('joined');
    expect(joined.student.name).toBe(xss);
    const answer = {
      type: 'answer',
      id: 'q1-1',
      exercise: 'l3-predict-1',
      kind: 'predict',
      value: 0.75,
      correct: true,
    };
    c.send(answer);
    expect(await c.next('ack')).toEqual({ type: 'ack', id: 'q1-1', duplicate: false });
    expect(await t.next('answer')).toMatchObject({
      student: { name: xss },
      exercise: 'l3-predict-1',
      value: 0.75,
      correct: true,
    });
    c.send(answer); // the same id again: a page re-sending its queue after a reconnect
    expect(await c.next('ack')).toEqual({ type: 'ack', id: 'q1-1', duplicate: true });
    const sum = await api(srv.url, 'GET', `/api/sessions/${s.code}/summary`, { key: s.teacherKey });
    expect(sum.json.exercises['l3-predict-1'].answered).toBe(1);
    c.close();
    expect((await t.next('left')).student.name).toBe(xss);
    t.close();
  });

  it('refuses bad messages with an error naming the field, and keeps the socket', async () => {
    const s = await newSession(srv.url);
    const c = new Client(srv.url);
    await c.opened;
    c.send('not json');
    expect((await c.next('error')).message).toBe('message: must be JSON');
    c.send({ type: 'join', code: s.code, name: 'Ada', role: 'teacher' });
    expect(await c.next('error')).toMatchObject({
      error: 'invalid',
      message: 'role: is not a known field',
    });
    c.send({ type: 'answer', id: 'a', exercise: 'e', kind: 'choice', value: 'b', correct: true });
    expect((await c.next('error')).message).toContain('join as a student before answering');
    c.send({ type: 'join', code: s.code, name: 'Ada' });
    await c.next('welcome');
    c.send({ type: 'join', code: s.code, name: 'Ada' });
    expect((await c.next('error')).message).toContain('joined already');
    c.send({
      type: 'answer',
      id: 'a',
      exercise: 'e',
      kind: 'numeric',
      value: 'NaN',
      correct: true,
    });
    expect((await c.next('error')).message).toBe('value: must be a finite number');
    c.close();
  });

  it('closes a socket that sends more than the size limit', async () => {
    const c = new Client(srv.url);
    await c.opened;
    c.send('x'.repeat(MAX_MESSAGE_BYTES + 1));
    expect((await c.whenClosed()).code).toBe(1009); // RFC 6455: message too big
  });

  it('a wrong teacher key cannot watch, and a student cannot push', async () => {
    const s = await newSession(srv.url);
    const other = await newSession(srv.url);
    const c = new Client(srv.url);
    await c.opened;
    c.send({ type: 'watch', code: s.code, key: other.teacherKey });
    expect((await c.next('error')).error).toBe('unauthorized');
    expect((await c.whenClosed()).code).toBe(CLOSE_REFUSED);
    const { welcome } = await student(srv.url, s.code, 'Ada');
    // what a student has (the code, its resume token) opens no teacher route
    const push = { page: 'playground', state: '' };
    expect(
      (await api(srv.url, 'POST', `/api/sessions/${s.code}/push`, { body: push })).status,
    ).toBe(401);
    expect(
      (
        await api(srv.url, 'POST', `/api/sessions/${s.code}/push`, {
          body: push,
          key: welcome.resume,
        })
      ).status,
    ).toBe(401);
  });
});

describe('Snapshot', () => {
  it("asks one student's page for its state and relays its answer to the teacher, not stored", async () => {
    const s = await newSession(srv.url);
    const other = await newSession(srv.url);
    const { c: t } = await teacher(srv.url, s.code, s.teacherKey);
    const { c: ada } = await student(srv.url, s.code, 'Ada');
    const { c: bo } = await student(srv.url, s.code, 'Bo');
    const adaId = (await t.next('joined', 5000, (m) => m.student.name === 'Ada')).student.id;
    const path = `/api/sessions/${s.code}/snapshot`;
    const body = { student: adaId };
    expect((await api(srv.url, 'POST', path, { body })).status).toBe(401);
    expect((await api(srv.url, 'POST', path, { body, key: other.teacherKey })).status).toBe(403);
    const bad = await api(srv.url, 'POST', path, { body: { student: 'Ada' }, key: s.teacherKey });
    expect([bad.status, bad.json.error]).toEqual([
      400,
      'student: must be a whole number from 1 to 2147483647',
    ]);
    // a student of another session is no student of this one
    const { c: eve } = await student(srv.url, other.code, 'Eve');
    const { c: t2, watching } = await teacher(srv.url, other.code, other.teacherKey);
    const eveId = (watching.students as { id: number }[])[0]!.id;
    const notHere = await api(srv.url, 'POST', path, {
      body: { student: eveId },
      key: s.teacherKey,
    });
    expect(notHere.status).toBe(404);

    const r = await api(srv.url, 'POST', path, { body, key: s.teacherKey });
    expect(r.status).toBe(202);
    expect(r.json).toMatchObject({ student: adaId, delivered: 1 });
    const asked = await ada.next('snapshot');
    expect(asked).toEqual({ type: 'snapshot', request: r.json.request });
    // only the student asked gets the request
    await expect(bo.next('snapshot', 300)).rejects.toThrow(/no 'snapshot'/);

    // another student cannot answer Ada's request, nor can Ada answer one she was not sent
    const reply = { type: 'snapshot', request: r.json.request, page: 'playground', state: '?z=Q1' };
    bo.send(reply);
    expect((await bo.next('error')).message).toBe(
      'request: no snapshot was asked of this page with it',
    );
    ada.send({ ...reply, request: 'made-up' });
    expect((await ada.next('error')).error).toBe('invalid');

    ada.send(reply);
    const got = await t.next('snapshot');
    expect(got).toMatchObject({
      type: 'snapshot',
      request: r.json.request,
      student: { id: adaId, name: 'Ada' },
      page: 'playground',
      state: '?z=Q1',
    });
    // once: the same request answered again is refused
    ada.send(reply);
    expect((await ada.next('error')).message).toMatch(/^request: /);
    // an unlinkable state is answered without `state`
    const r2 = await api(srv.url, 'POST', path, { body, key: s.teacherKey });
    await ada.next('snapshot');
    ada.send({ type: 'snapshot', request: r2.json.request, page: 'lessons/03-jacobian.html' });
    const got2 = await t.next('snapshot');
    expect(got2.page).toBe('lessons/03-jacobian.html');
    expect('state' in got2).toBe(false);
    // nothing of it is in the database
    const db = new Database(join(data, DB_FILE), { readonly: true });
    const tables = db.prepare("SELECT name FROM sqlite_master WHERE type = 'table'").all() as {
      name: string;
    }[];
    for (const { name } of tables) {
      const rows = JSON.stringify(db.prepare(`SELECT * FROM "${name}"`).all());
      expect(rows).not.toContain('?z=Q1');
    }
    db.close();
    for (const c of [t, t2, ada, bo, eve]) c.close();
  });

  it('a student who has left is asked nowhere: 202 with delivered 0', async () => {
    const s = await newSession(srv.url);
    const { c: t } = await teacher(srv.url, s.code, s.teacherKey);
    const { c: ada } = await student(srv.url, s.code, 'Ada');
    const id = (await t.next('joined')).student.id;
    ada.close();
    await t.next('left');
    const r = await api(srv.url, 'POST', `/api/sessions/${s.code}/snapshot`, {
      body: { student: id },
      key: s.teacherKey,
    });
    expect([r.status, r.json.delivered]).toEqual([202, 0]);
    t.close();
  });
});

describe('answers in the summary and the CSV', () => {
  it('counts each student’s latest answer per exercise, with its choices or values', async () => {
    const s = await newSession(srv.url);
    const names = ['Ada', '=HYPERLINK("http://x","y")', 'Cy, Jr.'];
    const cs = await Promise.all(names.map((n) => student(srv.url, s.code, n)));
    const send = async (
      i: number,
      id: string,
      exercise: string,
      kind: string,
      value: unknown,
      correct: boolean,
    ) => {
      cs[i].c.send({ type: 'answer', id, exercise, kind, value, correct });
      await cs[i].c.next('ack', 5000, (m) => m.id === id);
    };
    await send(0, 'a1', 'choice-1', 'choice', 'b', false);
    await send(0, 'a2', 'choice-1', 'choice', 'c', true); // Ada changes her mind: the latest counts
    await send(1, 'b1', 'choice-1', 'choice', 'c', true);
    await send(2, 'c1', 'choice-1', 'choice', 'a', false);
    await send(0, 'a3', 'num-1', 'numeric', -0.5, false);
    await send(1, 'b2', 'num-1', 'numeric', 2.25, true);
    const sum = await api(srv.url, 'GET', `/api/sessions/${s.code}/summary`, { key: s.teacherKey });
    expect(sum.json).toEqual({
      students: 3,
      exercises: {
        'choice-1': { answered: 3, correct: 2, choices: { c: 2, a: 1 } },
        'num-1': { answered: 2, correct: 1, values: [-0.5, 2.25] },
      },
    });
    const csv = await api(srv.url, 'GET', `/api/sessions/${s.code}/answers.csv`, {
      key: s.teacherKey,
    });
    expect(csv.headers.get('content-type')).toContain('text/csv');
    const lines = csv.text.trimEnd().split('\r\n');
    expect(lines[0]).toBe('time,student,exercise,kind,value,correct');
    expect(lines).toHaveLength(7); // every answer, the changed one too
    expect(lines[1]).toMatch(/^\d{4}-\d\d-\d\dT[\d:.]+Z,Ada,choice-1,choice,b,false$/);
    expect(lines[3]).toContain(`,"'=HYPERLINK(""http://x"",""y"")",choice-1,choice,c,true`);
    expect(lines[4]).toContain(',"Cy, Jr.",choice-1,choice,a,false');
    expect(lines[5]).toContain(',Ada,num-1,numeric,-0.5,false');
    cs.forEach(({ c }) => c.close());
  });
});

describe('the static site', () => {
  let site: Running;
  beforeAll(async () => {
    const dir = tempDir('ik-site-');
    mkdirSync(join(dir, 'lessons'));
    writeFileSync(join(dir, 'index.html'), '<!doctype html><title>playground</title>');
    writeFileSync(join(dir, 'lessons', 'index.html'), '<!doctype html><title>lessons</title>');
    site = await startServer({ data: tempDir(), args: ['--site', dir] });
  });
  afterAll(() => site?.stop());

  it('serves the built pages beside the API, and nothing outside the site folder', async () => {
    const root = await fetch(site.url + '/');
    expect(root.headers.get('content-type')).toContain('text/html');
    expect(await root.text()).toContain('<title>playground</title>');
    expect(await (await fetch(site.url + '/lessons/')).text()).toContain('<title>lessons</title>');
    expect((await fetch(site.url + '/%2e%2e/%2e%2e/etc/passwd')).status).toBe(404);
    expect((await fetch(site.url + '/nothing.html')).status).toBe(404);
    expect((await api(site.url, 'POST', '/api/sessions')).status).toBe(201);
  });
});

describe('wrong join codes', () => {
  it(`are refused ${WRONG_JOIN_LIMIT} times, then every join from that address is limited: a WS error and 429`, async () => {
    const own = await startServer({ data: tempDir() });
    try {
      const s = await newSession(own.url);
      // a code of the right shape that names no session (32⁶ codes; one session)
      const wrong = s.code[0] === 'A' ? 'BBBBBB' : 'AAAAAA';
      for (let i = 0; i < WRONG_JOIN_LIMIT; i++) {
        const c = new Client(own.url);
        await c.opened;
        c.send({ type: 'join', code: wrong, name: 'guesser' });
        expect((await c.next('error')).error).toBe('unknown-code');
        expect((await c.whenClosed()).code).toBe(CLOSE_REFUSED);
      }
      const c = new Client(own.url);
      await c.opened;
      c.send({ type: 'join', code: s.code, name: 'guesser' }); // even the right code, now
      const e = await c.next('error');
      expect(e.error).toBe('rate-limited');
      expect(e.retryAfter).toBeGreaterThan(0);
      expect((await c.whenClosed()).code).toBe(CLOSE_RATE_LIMITED);
      const probe = await api(own.url, 'GET', `/api/sessions/${wrong}`);
      expect(probe.status).toBe(429);
      expect(Number(probe.headers.get('retry-after'))).toBeGreaterThan(0);
      // the teacher is not locked out
      expect(
        (await api(own.url, 'GET', `/api/sessions/${s.code}/summary`, { key: s.teacherKey }))
          .status,
      ).toBe(200);
    } finally {
      await own.stop();
    }
  });
});

describe('expiry', () => {
  it('a session past its time refuses joins and answers 410 to its teacher', async () => {
    const own = await startServer({ data: tempDir(), args: ['--ttl-seconds', '1'] });
    try {
      const s = await newSession(own.url);
      await new Promise((r) => setTimeout(r, 1100));
      const c = new Client(own.url);
      await c.opened;
      c.send({ type: 'join', code: s.code, name: 'late' });
      expect((await c.next('error')).error).toBe('unknown-code');
      expect(
        (await api(own.url, 'GET', `/api/sessions/${s.code}/summary`, { key: s.teacherKey }))
          .status,
      ).toBe(410);
      expect((await api(own.url, 'GET', `/api/sessions/${s.code}`)).status).toBe(404);
    } finally {
      await own.stop();
    }
  });
});

describe('stopping and restarting', () => {
  it('SIGTERM closes the sockets and folds the WAL; a restart keeps sessions, joins and answers', async () => {
    const dir = tempDir();
    let one = await startServer({ data: dir });
    const s = await newSession(one.url);
    const { c, welcome } = await student(one.url, s.code, 'Ada');
    c.send({
      type: 'answer',
      id: 'x1',
      exercise: 'num-1',
      kind: 'numeric',
      value: 1.5,
      correct: true,
    });
    await c.next('ack');
    expect(
      (
        await api(one.url, 'POST', `/api/sessions/${s.code}/push`, {
          key: s.teacherKey,
          body: { page: 'character', state: '?preset=humanoid' },
        })
      ).status,
    ).toBe(200);
    const closed = c.whenClosed();
    expect(await one.stop()).toBe(0);
    expect((await closed).code).toBe(1001); // going away
    expect(one.stderr()).toContain('[class] closed');
    const wal = join(dir, `${DB_FILE}-wal`);
    expect(!existsSync(wal) || statSync(wal).size === 0).toBe(true);

    one = await startServer({ data: dir });
    try {
      const again = await student(one.url, s.code, 'Ada', welcome.resume);
      expect(again.welcome.resumed).toBe(true);
      expect(again.welcome.push).toMatchObject({
        seq: 1,
        page: 'character',
        state: '?preset=humanoid',
      });
      const sum = await api(one.url, 'GET', `/api/sessions/${s.code}/summary`, {
        key: s.teacherKey,
      });
      expect(sum.json).toEqual({
        students: 1,
        exercises: { 'num-1': { answered: 1, correct: 1, values: [1.5] } },
      });
      again.c.close();
    } finally {
      await one.stop();
    }
  });

  it('the backup command copies the database while the server runs', async () => {
    const s = await newSession(srv.url);
    const file = join(tempDir(), 'backup.sqlite');
    const r = spawnSync(
      process.execPath,
      ['--import', 'tsx', 'server/main.ts', 'backup', file, '--data', data],
      { cwd: ROOT, encoding: 'utf8' },
    );
    expect(r.status, r.stderr).toBe(0);
    const db = new Database(file, { readonly: true });
    expect(db.prepare('SELECT code FROM sessions WHERE code = ?').get(s.code)).toEqual({
      code: s.code,
    });
    expect(db.prepare('SELECT version FROM schema_migrations').all()).toEqual([{ version: 1 }]);
    db.close();
  });

  it('bad options are refused with the option named', () => {
    const r = spawnSync(
      process.execPath,
      ['--import', 'tsx', 'server/main.ts', '--port', 'eighty'],
      { cwd: ROOT, encoding: 'utf8' },
    );
    expect(r.status).toBe(1);
    expect(r.stderr).toContain("--port: must be a number from 0 to 65535, not 'eighty'");
  });
});

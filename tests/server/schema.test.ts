/**
 * The class server's schemas, CSV cells, join codes and limiter, in process (the server itself:
 * tests/server/api.test.ts).
 */
import { describe, expect, it } from 'vitest';
import { answersCsv, textCell } from '../../server/csv.ts';
import { JoinLimiter } from '../../server/limits.ts';
import {
  clientMsg,
  CODE_ALPHABET,
  CODE_LENGTH,
  MAX_MESSAGE_BYTES,
  NAME_MAX,
  paceBody,
  parseMessage,
  pushBody,
  REQUEST_MAX,
  SchemaError,
  snapshotBody,
  STATE_MAX,
} from '../../server/schema.ts';
import { hashKey, newCode, sameHash } from '../../server/store.ts';

const refusal = (f: () => unknown): SchemaError => {
  try {
    f();
  } catch (e) {
    if (e instanceof SchemaError) return e;
    throw e;
  }
  throw new Error('accepted');
};

describe('join codes', () => {
  it('use 32 symbols without 0, O, 1 or I, six at a time', () => {
    expect(new Set(CODE_ALPHABET).size).toBe(CODE_ALPHABET.length);
    expect(CODE_ALPHABET.length).toBeGreaterThanOrEqual(30);
    for (const c of '0O1I') expect(CODE_ALPHABET).not.toContain(c);
    const seen = new Set<string>();
    for (let i = 0; i < 2000; i++) {
      const c = newCode();
      expect(c).toMatch(new RegExp(`^[${CODE_ALPHABET}]{${CODE_LENGTH}}$`));
      seen.add(c);
    }
    // 2000 draws from 32⁶ ≈ 1.07·10⁹: a repeat has probability ≈ 2000²/(2·32⁶) ≈ 0.2 %
    expect(seen.size).toBeGreaterThanOrEqual(1998);
  });

  it('keys are compared as digests; a different key never matches', () => {
    expect(sameHash(hashKey('abc'), hashKey('abc'))).toBe(true);
    expect(sameHash(hashKey('abc'), hashKey('abd'))).toBe(false);
    expect(sameHash(hashKey('abc'), 'ab')).toBe(false);
  });
});

describe('messages', () => {
  it('a join is read with its name trimmed', () => {
    expect(clientMsg({ type: 'join', code: 'ABCDEF', name: '  Ada  ' }, '')).toEqual({
      type: 'join',
      code: 'ABCDEF',
      name: 'Ada',
    });
  });

  it.each([
    [{ type: 'join', code: 'ABCDEF', name: 'Ada', admin: true }, 'admin', 'not a known field'],
    [{ type: 'join', code: 'ABCDE0', name: 'Ada' }, 'code', 'characters of'],
    [{ type: 'join', code: 'ABCDEF', name: '   ' }, 'name', 'empty'],
    [
      { type: 'join', code: 'ABCDEF', name: 'x'.repeat(NAME_MAX + 1) },
      'name',
      `at most ${NAME_MAX}`,
    ],
    [{ type: 'join', code: 'ABCDEF', name: 'a\u0000b' }, 'name', 'control'],
    [{ type: 'join', code: 'ABCDEF' }, 'name', 'required'],
    [{ type: 'join', code: 123456, name: 'Ada' }, 'code', 'string'],
    [{ type: 'shout', text: 'hi' }, 'type', 'one of'],
    [
      { type: 'answer', id: 'a1', exercise: 'e1', kind: 'numeric', value: '3', correct: true },
      'value',
      'finite number',
    ],
    [
      { type: 'answer', id: 'a1', exercise: 'e1', kind: 'numeric', value: 1, correct: 'yes' },
      'correct',
      'true or false',
    ],
    [
      { type: 'answer', id: 'a1', exercise: 'e1', kind: 'guess', value: 1, correct: true },
      'kind',
      'one of',
    ],
    [
      { type: 'answer', id: 'a 1', exercise: 'e1', kind: 'choice', value: 'b', correct: true },
      'id',
      'letters',
    ],
    [
      {
        type: 'answer',
        id: 'a1',
        exercise: 'e1',
        kind: 'choice',
        value: 'x'.repeat(65),
        correct: true,
      },
      'value',
      'at most 64',
    ],
    [[1, 2], 'message', 'object'],
  ])('%j is refused at %s', (msg, field, words) => {
    const e = refusal(() => clientMsg(msg, ''));
    expect(e.field).toBe(field);
    expect(e.message).toContain(words);
  });

  it('a prediction is a number or the options picked', () => {
    const base = { type: 'answer', id: 'a', exercise: 'l3:p1', kind: 'predict', correct: true };
    expect(clientMsg({ ...base, value: 0.5 }, '')).toMatchObject({ value: 0.5 });
    expect(clientMsg({ ...base, value: '0,2' }, '')).toMatchObject({ value: '0,2' });
    expect(refusal(() => clientMsg({ ...base, value: [0, 2] }, '')).field).toBe('value');
  });

  it('a typed number is read as the lesson pages read it, units and all', () => {
    const base = {
      type: 'answer',
      id: 'a',
      exercise: 'l2:ninety',
      kind: 'numeric',
      correct: false,
    };
    // the forms of src/model/lesson/answer.ts: π/2 → 1.5707…, a decimal comma, a unit after the number
    expect(clientMsg({ ...base, text: 'π/2' }, '')).toMatchObject({ value: Math.PI / 2 });
    expect(clientMsg({ ...base, text: '0,5' }, '')).toMatchObject({ value: 0.5 });
    expect(clientMsg({ ...base, text: '1.7 m', units: 'm,cm' }, '')).toMatchObject({ value: 1.7 });
    expect(clientMsg({ ...base, text: '1.7 m', units: 'm' }, '')).not.toHaveProperty('text');
    expect(refusal(() => clientMsg({ ...base, text: '1.7 m' }, '')).field).toBe('text');
    expect(refusal(() => clientMsg({ ...base, text: 'two' }, '')).message).toContain(
      'Write a number',
    );
    expect(refusal(() => clientMsg({ ...base, text: '2', value: 2 }, '')).message).toContain(
      'exactly one of value and text',
    );
    expect(refusal(() => clientMsg({ ...base }, '')).message).toContain(
      'exactly one of value and text',
    );
    expect(refusal(() => clientMsg({ ...base, kind: 'choice', text: '2' }, '')).field).toBe('text');
    expect(refusal(() => clientMsg({ ...base, value: 2, units: 'm' }, '')).field).toBe('units');
  });

  it('NaN and Infinity cannot be sent (JSON has neither; a value must be a finite number)', () => {
    expect(
      refusal(() =>
        clientMsg(
          {
            type: 'answer',
            id: 'a',
            exercise: 'e',
            kind: 'predict',
            value: Infinity,
            correct: true,
          },
          '',
        ),
      ).field,
    ).toBe('value');
  });

  it('a message over the size limit or not JSON is refused before it is parsed', () => {
    const big = JSON.stringify({
      type: 'join',
      code: 'ABCDEF',
      name: 'x'.repeat(MAX_MESSAGE_BYTES),
    });
    expect(refusal(() => parseMessage(big, clientMsg)).message).toContain(
      `${MAX_MESSAGE_BYTES} bytes`,
    );
    expect(refusal(() => parseMessage('{type:', clientMsg)).message).toContain('JSON');
  });

  it('pushes name a known page and carry a URL query', () => {
    expect(
      pushBody({ page: 'lessons/03-jacobian.html', state: '?preset=arm3&goal=1,2,0' }, ''),
    ).toBeTruthy();
    expect(refusal(() => pushBody({ page: '../etc/passwd', state: '' }, '')).field).toBe('page');
    expect(refusal(() => pushBody({ page: 'playground', state: '<script>' }, '')).field).toBe(
      'state',
    );
    expect(refusal(() => pushBody({ page: 'playground', state: 'a'.repeat(4001) }, '')).field).toBe(
      'state',
    );
  });

  it('a snapshot request names one student by a whole id', () => {
    expect(snapshotBody({ student: 3 }, '')).toEqual({ student: 3 });
    for (const student of [0, -1, 1.5, '3', 2 ** 31, null])
      expect(refusal(() => snapshotBody({ student }, '')).field).toBe('student');
    expect(refusal(() => snapshotBody({}, '')).field).toBe('student');
    expect(refusal(() => snapshotBody({ student: 1, name: 'x' }, '')).field).toBe('name');
  });

  it("a snapshot's answer is a request id, a known page and a URL query (or no state)", () => {
    const ok = { type: 'snapshot', request: 'abc_-1', page: 'playground', state: '?z=AbC' };
    expect(clientMsg(ok, '')).toEqual(ok);
    const { state: _none, ...unlinkable } = ok;
    expect(clientMsg(unlinkable, '')).toEqual(unlinkable);
    const bad: [Record<string, unknown>, string][] = [
      [{ ...ok, request: '' }, 'request'],
      [{ ...ok, request: 'a'.repeat(REQUEST_MAX + 1) }, 'request'],
      [{ ...ok, request: 'a b' }, 'request'],
      [{ ...ok, page: 'class/teacher.html' }, 'page'],
      [{ ...ok, state: '"><img src=x>' }, 'state'],
      [{ ...ok, state: 'a'.repeat(STATE_MAX + 1) }, 'state'],
      [{ ...ok, name: 'Ada' }, 'name'],
    ];
    for (const [m, field] of bad) expect(refusal(() => clientMsg(m, '')).field).toBe(field);
    // the whole message is size-limited before it is read
    const big = JSON.stringify({ ...ok, state: 'a'.repeat(MAX_MESSAGE_BYTES) });
    expect(refusal(() => parseMessage(big, clientMsg)).field).toBe('message');
  });

  it('pace is lock (a page, maybe a section), pause or release, nothing else', () => {
    expect(paceBody({ mode: 'lock', page: 'playground', section: 'try-it' }, '')).toEqual({
      mode: 'lock',
      page: 'playground',
      section: 'try-it',
    });
    expect(paceBody({ mode: 'pause' }, '')).toEqual({ mode: 'pause' });
    expect(refusal(() => paceBody({ mode: 'pause', page: 'playground' }, '')).field).toBe('page');
    expect(refusal(() => paceBody({ mode: 'lock' }, '')).field).toBe('page');
    expect(refusal(() => paceBody({ mode: 'stop' }, '')).field).toBe('mode');
  });
});

describe('answers.csv', () => {
  it('quotes what RFC 4180 needs quoted and defuses formulas', () => {
    expect(textCell('Ada')).toBe('Ada');
    expect(textCell('a,b')).toBe('"a,b"');
    expect(textCell('say "hi"')).toBe('"say ""hi"""');
    expect(textCell('=HYPERLINK("http://x","y")')).toBe(`"'=HYPERLINK(""http://x"",""y"")"`);
    for (const s of ['+1', '-1+2', '@SUM(A1)', '\tx'])
      expect(textCell(s).replace(/^"/, '')).toMatch(/^'/);
  });

  it('writes numbers as numbers, names as guarded text', () => {
    const csv = answersCsv([
      {
        student: { id: 1, name: '=1+1' },
        clientId: 'a',
        exercise: 'e1',
        kind: 'numeric',
        value: -0.5,
        correct: false,
        at: 0,
      },
    ]);
    expect(csv).toBe(
      "time,student,exercise,kind,value,correct\r\n1970-01-01T00:00:00.000Z,'=1+1,e1,numeric,-0.5,false\r\n",
    );
  });
});

describe('the wrong-code limiter', () => {
  it('lets `limit` misses through in a window, then refuses until the oldest leaves it', () => {
    const l = new JoinLimiter(3, 1000);
    for (let t = 0; t < 3; t++) {
      expect(l.retryAfter('a', t)).toBe(0);
      l.miss('a', t);
    }
    expect(l.retryAfter('a', 10)).toBe(990); // the first miss (t = 0) leaves at t = 1000
    expect(l.retryAfter('b', 10)).toBe(0); // another address is not slowed
    expect(l.retryAfter('a', 1000)).toBe(0);
  });
});

/**
 * The class server's message schemas: every JSON body of the API and every WebSocket message is
 * checked here before anything else reads it. A schema is a plain function from `unknown` to a
 * typed value that throws a SchemaError naming the field that failed; objects refuse fields they
 * do not name, strings and arrays have a maximum length, numbers must be finite. No dependency:
 * the rules are few and the README lists each one (README "Live class sessions").
 */

import { parseAnswer } from '../src/model/lesson/answer.ts';

export class SchemaError extends Error {
  constructor(
    readonly field: string,
    message: string,
  ) {
    super(`${field}: ${message}`);
    this.name = 'SchemaError';
  }
}

export type Schema<T> = (value: unknown, field: string) => T;

/** The largest WebSocket message and HTTP JSON body accepted, in bytes. */
export const MAX_MESSAGE_BYTES = 8 * 1024;

/** A display name: 1 to 40 characters after trimming. */
export const NAME_MAX = 40;
/** A push's state: the page's link query, at most this many characters. */
export const STATE_MAX = 4000;
/** An exercise id (the lesson's exercise anchor). */
export const EXERCISE_MAX = 80;
/** A choice answer's value (the options picked, comma-separated). */
export const CHOICE_MAX = 64;
/** A client's id for one answer (to make a re-sent answer count once). */
export const ANSWER_ID_MAX = 64;
/** A typed number (`text`), and the units it may end with (`units`). */
export const TEXT_MAX = 64;
/** A Snapshot's request id (the server makes it: 16 random bytes, base64url). */
export const REQUEST_MAX = 32;
/** The largest student id (SQLite's rowid of a join; ids start at 1). */
export const STUDENT_ID_MAX = 2 ** 31 - 1;

/** Join codes: no 0/O, no 1/I (README: 32 symbols). */
export const CODE_ALPHABET = '23456789ABCDEFGHJKLMNPQRSTUVWXYZ';
export const CODE_LENGTH = 6;
const CODE_RE = new RegExp(`^[${CODE_ALPHABET}]{${CODE_LENGTH}}$`);

// C0 and C1 control characters, and the Unicode line and paragraph separators
// eslint-disable-next-line no-control-regex
const CONTROL_RE = /[\u0000-\u001f\u007f-\u009f\u2028\u2029]/;

export function str(opts: {
  min?: number;
  max: number;
  re?: RegExp;
  what?: string;
}): Schema<string> {
  return (v, field) => {
    if (typeof v !== 'string') throw new SchemaError(field, 'must be a string');
    if (v.length < (opts.min ?? 0))
      throw new SchemaError(field, `must have at least ${opts.min} characters`);
    if (v.length > opts.max)
      throw new SchemaError(field, `must have at most ${opts.max} characters`);
    if (CONTROL_RE.test(v)) throw new SchemaError(field, 'must not contain control characters');
    if (opts.re && !opts.re.test(v))
      throw new SchemaError(field, `must be ${opts.what ?? opts.re}`);
    return v;
  };
}

export function oneOf<const T extends string>(...values: T[]): Schema<T> {
  return (v, field) => {
    if (typeof v !== 'string' || !(values as string[]).includes(v))
      throw new SchemaError(field, `must be one of ${values.map((x) => `'${x}'`).join(', ')}`);
    return v as T;
  };
}

export const bool: Schema<boolean> = (v, field) => {
  if (typeof v !== 'boolean') throw new SchemaError(field, 'must be true or false');
  return v;
};

/** A whole number from `min` to `max`. */
export function int(min: number, max: number): Schema<number> {
  return (v, field) => {
    if (typeof v !== 'number' || !Number.isInteger(v) || v < min || v > max)
      throw new SchemaError(field, `must be a whole number from ${min} to ${max}`);
    return v;
  };
}

export const finite: Schema<number> = (v, field) => {
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new SchemaError(field, 'must be a finite number');
  return v;
};

type Shape = Record<string, Schema<unknown>>;
type Out<S extends Shape, O extends keyof S> = { [K in Exclude<keyof S, O>]: ReturnType<S[K]> } & {
  [K in O]?: ReturnType<S[K]>;
};

/** An object with exactly these fields (those in `optional` may be absent); any other is refused. */
export function obj<S extends Shape, O extends keyof S = never>(
  shape: S,
  optional: O[] = [],
): Schema<Out<S, O>> {
  return (v, field) => {
    if (typeof v !== 'object' || v === null || Array.isArray(v))
      throw new SchemaError(field, 'must be an object');
    const rec = v as Record<string, unknown>;
    for (const k of Object.keys(rec)) {
      if (!Object.hasOwn(shape, k))
        throw new SchemaError(field ? `${field}.${k}` : k, 'is not a known field');
    }
    const out: Record<string, unknown> = {};
    for (const [k, schema] of Object.entries(shape)) {
      const name = field ? `${field}.${k}` : k;
      if (rec[k] === undefined) {
        if ((optional as string[]).includes(k)) continue;
        throw new SchemaError(name, 'is required');
      }
      out[k] = schema(rec[k], name);
    }
    return out as Out<S, O>;
  };
}

/** One of several object schemas, chosen by the value of their `type` (or `mode`) field. */
export function tagged<T>(tag: string, cases: Record<string, Schema<T>>): Schema<T> {
  return (v, field) => {
    if (typeof v !== 'object' || v === null || Array.isArray(v))
      throw new SchemaError(field || 'message', 'must be an object');
    const t = (v as Record<string, unknown>)[tag];
    const name = field ? `${field}.${tag}` : tag;
    if (typeof t !== 'string' || !Object.hasOwn(cases, t))
      throw new SchemaError(
        name,
        `must be one of ${Object.keys(cases)
          .map((x) => `'${x}'`)
          .join(', ')}`,
      );
    return cases[t](v, field);
  };
}

// ---- the fields ----------------------------------------------------------------------------

export const code = str({
  max: CODE_LENGTH,
  min: CODE_LENGTH,
  re: CODE_RE,
  what: `${CODE_LENGTH} characters of ${CODE_ALPHABET}`,
});

/** A display name, trimmed and in NFC; shown as text everywhere, never as markup. */
export const name: Schema<string> = (v, field) => {
  const s = str({ max: 4 * NAME_MAX })(v, field)
    .normalize('NFC')
    .trim();
  if (s.length < 1) throw new SchemaError(field, 'must not be empty');
  if ([...s].length > NAME_MAX)
    throw new SchemaError(field, `must have at most ${NAME_MAX} characters`);
  return s;
};

/** A page the class can be pushed to or locked on. */
export const page = str({
  max: 120,
  re: /^(playground|character|lessons\/[a-z0-9][a-z0-9._-]*\.html)$/,
  what: "'playground', 'character' or 'lessons/<file>.html'",
});

/** The page's link query, with or without its leading '?'. */
export const state = str({
  max: STATE_MAX,
  re: /^\??[A-Za-z0-9\-._~%!$&'()*+,;=:@/?]*$/,
  what: 'a URL query',
});

const token = (max: number) =>
  str({ min: 1, max, re: /^[A-Za-z0-9_-]+$/, what: 'letters, digits, - and _' });
export const exerciseId = str({
  min: 1,
  max: EXERCISE_MAX,
  re: /^[A-Za-z0-9][A-Za-z0-9._:-]*$/,
  what: 'an exercise id',
});
export const section = str({
  min: 1,
  max: EXERCISE_MAX,
  re: /^[A-Za-z0-9][A-Za-z0-9._:-]*$/,
  what: 'a section id',
});

export const ANSWER_KINDS = ['numeric', 'choice', 'predict', 'scene'] as const;
export type AnswerKind = (typeof ANSWER_KINDS)[number];

// ---- the HTTP bodies -----------------------------------------------------------------------

export const pushBody = obj({ page, state });
export type PushBody = ReturnType<typeof pushBody>;

export type Pace =
  { mode: 'lock'; page: string; section?: string } | { mode: 'pause' } | { mode: 'release' };

export const paceBody: Schema<Pace> = tagged<Pace>('mode', {
  lock: obj({ mode: oneOf('lock'), page, section }, ['section']) as Schema<Pace>,
  pause: obj({ mode: oneOf('pause') }) as Schema<Pace>,
  release: obj({ mode: oneOf('release') }) as Schema<Pace>,
});

/**
 * POST /api/sessions/:code/reveal: `{exercise}` shows the class the answers to that exercise
 * (anonymised: how many answered, the options picked or the numbers, no names and no marks);
 * `{}` takes it away.
 */
export const revealBody = obj({ exercise: exerciseId }, ['exercise']);
export type RevealBody = ReturnType<typeof revealBody>;

/**
 * POST /api/sessions/:code/snapshot: `{student}`, a student's id (as `joined` and `watching` give
 * it): that student's page is asked for its page and link state, which reach the teachers as a
 * `snapshot` message.
 */
export const snapshotBody = obj({ student: int(1, STUDENT_ID_MAX) });
export type SnapshotBody = ReturnType<typeof snapshotBody>;

/** POST /api/sessions takes an empty body or `{}`. */
export const createBody = obj({});

// ---- the WebSocket messages (client → server) ----------------------------------------------

export interface AnswerMsg {
  type: 'answer';
  id: string;
  exercise: string;
  kind: AnswerKind;
  value: number | string;
  correct: boolean;
}

const answerFields = obj(
  {
    type: oneOf('answer'),
    id: token(ANSWER_ID_MAX),
    exercise: exerciseId,
    kind: oneOf(...ANSWER_KINDS),
    value: (v: unknown) => v,
    text: str({ min: 1, max: TEXT_MAX }),
    units: str({ max: TEXT_MAX }),
    correct: bool,
  },
  ['value', 'text', 'units'],
);

/**
 * An answer, with exactly one of `value` and `text`. `value` is a finite number for numeric, a
 * short string for choice (the options picked, comma-separated), either for predict (a number,
 * or the options picked), and a string up to STATE_MAX for a scene task. `text` is a number as
 * the student typed it (numeric and predict): the server reads it as the lesson pages do
 * (src/model/lesson/answer.ts: 1/2, π/2, 5e-1, 50 %, a decimal comma, and the exercise's
 * `units`, comma-separated, after the number) and stores the number.
 */
export const answerMsg: Schema<AnswerMsg> = (v, field) => {
  const { text, units, ...a } = answerFields(v, field);
  if ((a.value === undefined) === (text === undefined))
    throw new SchemaError(
      a.value === undefined ? 'value' : 'text',
      'give exactly one of value and text',
    );
  if (units !== undefined && text === undefined)
    throw new SchemaError('units', 'goes with text only');
  let value: number | string;
  if (text !== undefined) {
    if (a.kind !== 'numeric' && a.kind !== 'predict')
      throw new SchemaError('text', 'is for numeric and predict answers');
    const r = parseAnswer(
      text,
      (units ?? '')
        .split(',')
        .map((u) => u.trim())
        .filter(Boolean),
    );
    if (!r.ok) throw new SchemaError('text', r.message);
    value = r.value;
  } else {
    const choice = str({ min: 1, max: CHOICE_MAX });
    value =
      a.kind === 'numeric'
        ? finite(a.value, 'value')
        : a.kind === 'choice'
          ? choice(a.value, 'value')
          : a.kind === 'predict'
            ? typeof a.value === 'number'
              ? finite(a.value, 'value')
              : choice(a.value, 'value')
            : str({ min: 1, max: STATE_MAX })(a.value, 'value');
  }
  return { ...a, value } as AnswerMsg;
};

/**
 * A student page's answer to a Snapshot request: the request's id, the page it shows and its link
 * query as Copy link writes it; no `state` when the page's state cannot be linked (too large).
 */
export interface SnapshotMsg {
  type: 'snapshot';
  request: string;
  page: string;
  state?: string;
}

export type ClientMsg =
  | { type: 'join'; code: string; name: string; resume?: string }
  | { type: 'watch'; code: string; key: string }
  | AnswerMsg
  | SnapshotMsg;

export const clientMsg: Schema<ClientMsg> = tagged<ClientMsg>('type', {
  join: obj({ type: oneOf('join'), code, name, resume: token(64) }, [
    'resume',
  ]) as Schema<ClientMsg>,
  watch: obj({ type: oneOf('watch'), code, key: token(128) }) as Schema<ClientMsg>,
  answer: answerMsg,
  snapshot: obj({ type: oneOf('snapshot'), request: token(REQUEST_MAX), page, state }, [
    'state',
  ]) as Schema<ClientMsg>,
});

/** Parse and check one message; a SchemaError names the field, a bad JSON text is field 'message'. */
export function parseMessage<T>(text: string, schema: Schema<T>): T {
  if (Buffer.byteLength(text) > MAX_MESSAGE_BYTES)
    throw new SchemaError('message', `must be at most ${MAX_MESSAGE_BYTES} bytes`);
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    throw new SchemaError('message', 'must be JSON');
  }
  return schema(value, '');
}

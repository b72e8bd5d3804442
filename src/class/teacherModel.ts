/**
 * The teacher's dashboard (class/teacher.html, issue 22), its parts without a DOM: reading a
 * pasted link of the site as the push the server takes ({page, state}), the recovery link's
 * fragment, and the students' anonymised labels. (An exercise's bars: histogram.ts, which the
 * students' pages share for Reveal to class.)
 */

/** The page names the server takes (server/schema.ts `page`). */
const LESSON_PATH_RE = /\/lessons\/([a-z0-9][a-z0-9._-]*\.html)$/;
/** A lesson section's id, as the pace route takes it (server/schema.ts `section`). */
const SECTION_RE = /^[A-Za-z0-9][A-Za-z0-9._:-]{0,79}$/;
/** The parameters a class page's own address carries: never part of a pushed state. */
const CLASS_PARAMS = ['class', 'name', 'lead'];

/**
 * A page's query less what is never pushed: the class's own parameters, and `teacher` when it
 * shows a lesson's answers (the teacher's own view; `teacher=0`, answers hidden, may be pushed).
 */
export function dropOwnParams(q: URLSearchParams): URLSearchParams {
  for (const p of CLASS_PARAMS) q.delete(p);
  if (q.has('teacher') && q.get('teacher') !== '0') q.delete('teacher');
  return q;
}

export interface PushTarget {
  page: string;
  /** the link's query without class= and name=, with its '?' ('' for none) */
  state: string;
  /** the link's #fragment when it names a section (for Lock), else undefined */
  section?: string;
}

/**
 * A link of the site (absolute, or relative to `base`) as the page and state to push, or an
 * error that says what is wrong with it. The playground is `/` or `/index.html` (under any
 * sub-path the site is served from), the character page `character.html`, a lesson
 * `lessons/<file>.html`.
 */
export function parseSiteLink(
  text: string,
  base: string,
): { ok: true; target: PushTarget } | { ok: false; message: string } {
  const t = text.trim();
  if (!t)
    return {
      ok: false,
      message: 'paste a link of the site (copy it from a page’s address bar or its Copy link)',
    };
  let url: URL;
  try {
    url = new URL(t, base);
  } catch {
    return { ok: false, message: `“${t.slice(0, 60)}” is not a link` };
  }
  const path = url.pathname;
  const lesson = LESSON_PATH_RE.exec(path);
  const page = lesson
    ? `lessons/${lesson[1]}`
    : /\/character\.html$/.test(path)
      ? 'character'
      : /\/(index\.html)?$/.test(path) && !/\/lessons\/$/.test(path) && !/\/class\//.test(path)
        ? 'playground'
        : null;
  if (!page)
    return {
      ok: false,
      message: `${path} is not a page a class can be sent to: use the playground, the character page or a lesson`,
    };
  if (page === 'lessons/index.html')
    return {
      ok: false,
      message: 'the lessons index is not a lesson: open a lesson and copy its link',
    };
  const query = dropOwnParams(new URLSearchParams(url.search)).toString();
  const hash = decodeURIComponent(url.hash.replace(/^#/, ''));
  return {
    ok: true,
    target: {
      page,
      state: query ? `?${query}` : '',
      ...(SECTION_RE.test(hash) ? { section: hash } : {}),
    },
  };
}

/** Where the dashboard keeps the session it started in this browser (the lead page reads it). */
export const TEACHER_STORE_KEY = 'ik-class-teacher';
/** The BroadcastChannel between the dashboard and its Follow me page (same origin, same browser). */
export const LEAD_CHANNEL = 'ik-class-lead';

/** What the Follow me page tells the dashboard, after each push and when asked. */
export interface LeadNews {
  type: 'lead';
  code: string;
  /** still leading (false once stopped or closed) */
  on: boolean;
  page: string;
  /** the last state it pushed */
  state?: string;
  /** the number of its last push, 0 before any */
  seq: number;
  /** a problem to report ('' when none) */
  note: string;
}

/**
 * Follow me's page: the target (a pasted link, or the playground) opened in the teacher's own
 * tab with `class=` and `lead=1`, its state kept.
 */
export function leadURL(target: PushTarget, code: string, base: string): string {
  const q = new URLSearchParams(target.state.replace(/^\?/, ''));
  q.set('class', code);
  q.set('lead', '1');
  const path =
    target.page === 'playground'
      ? 'index.html'
      : target.page === 'character'
        ? 'character.html'
        : target.page;
  return new URL(`../${path}?${q.toString()}${target.section ? `#${target.section}` : ''}`, base)
    .href;
}

/** The address a student opens to join: the join page with the code filled in. */
export function joinURL(teacherPage: string, code: string): string {
  return new URL(`./join.html?class=${encodeURIComponent(code)}`, teacherPage).href;
}

export interface Credentials {
  code: string;
  key: string;
}
const CODE_RE = /^[23456789ABCDEFGHJKLMNPQRSTUVWXYZ]{6}$/;
const KEY_RE = /^[A-Za-z0-9_-]{1,128}$/;

/** The recovery link's fragment, `#code=…&key=…` (a fragment never reaches a server). */
export function recoveryFragment(c: Credentials): string {
  return `#code=${c.code}&key=${c.key}`;
}

/** Credentials from a `#code=…&key=…` fragment, or null when it has none or a malformed one. */
export function readRecovery(hash: string): Credentials | null {
  const p = new URLSearchParams(hash.replace(/^#/, ''));
  const code = (p.get('code') ?? '').toUpperCase();
  const key = p.get('key') ?? '';
  return CODE_RE.test(code) && KEY_RE.test(key) ? { code, key } : null;
}

/** A student as the projector shows them by default: their place in the order of joining. */
export const anonymousLabel = (index: number): string => `Student ${index + 1}`;

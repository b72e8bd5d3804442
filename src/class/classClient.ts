/**
 * The student's side of a live class (issue 22; the server is server/, its protocol in the
 * README "Live class sessions"). A page opened with `?class=<code>&name=<name>` loads this
 * module (src/pages/classroom.ts, a chunk of its own that no other page load fetches), which
 *  - joins the session over the server's WebSocket (/ws on the page's own origin) and shows a
 *    small badge: the code, the name, connected or not, and a Follow switch;
 *  - follows the teacher's pushes (opens the pushed page with the pushed link state) unless the
 *    student switches Follow off, and the pace (pause covers the page; lock opens the page);
 *  - sends every exercise answer (watchExercises: each mark the exercise widget makes, after the
 *    student's first input on the page) with an id of its own, kept in a queue in localStorage
 *    until the server acknowledges it: answers given offline or while the server restarts are
 *    sent on reconnect, and counted once;
 *  - reconnects by itself after a dropped connection, with back-off (RETRY_MIN_MS doubling to
 *    RETRY_MAX_MS), as the same student (the server's resume token, kept per code);
 *  - shows the class's answers to an exercise when the teacher reveals them (reveal.ts);
 *  - answers a teacher's Snapshot request with its page and link state (pageLinkQuery);
 *  - exposes `window.ik.classroom`: { code, name, connected, following, pushes } (pushes: the
 *    number of the last push this page knows of, 0 before any).
 * Names and server text are set with textContent only.
 */

import { pageLinkSource } from './linkSource.ts';
import { dropOwnParams } from './teacherModel.ts';
import { showReveal, type RevealMsg } from './reveal.ts';

/** The first reconnect waits this long; each failure doubles it, up to RETRY_MAX_MS. */
export const RETRY_MIN_MS = 250;
/** The longest wait between reconnects: a restarted server is found again within it. */
export const RETRY_MAX_MS = 4000;
const CODE_RE = /^[23456789ABCDEFGHJKLMNPQRSTUVWXYZ]{6}$/;
const NAME_MAX = 40;

export interface Classroom {
  readonly code: string;
  readonly name: string;
  readonly connected: boolean;
  readonly following: boolean;
  readonly pushes: number;
}

interface Push {
  seq: number;
  page: string;
  state: string;
}
type Pace =
  { mode: 'lock'; page: string; section?: string } | { mode: 'pause' } | { mode: 'release' };

/** An answer as sent: a typed number goes as `text` (and the exercise's `units`), anything else as `value`. */
export interface AnswerDetail {
  exercise: string;
  kind: 'numeric' | 'choice' | 'predict' | 'scene';
  value?: string;
  text?: string;
  units?: string;
  correct: boolean;
}

interface Saved {
  resume?: string;
  following: boolean;
  /** the last push this tab opened (a reload does not open it again) */
  followed: number;
  queue: ({ type: 'answer'; id: string } & AnswerDetail)[];
}

/** The page a push names, as a path on the class server (which serves the site at its root). */
export function pagePath(page: string): string {
  return page === 'playground' ? '/' : page === 'character' ? '/character.html' : `/${page}`;
}

/** Which page this is, in the server's names ('playground', 'character', 'lessons/<file>.html'). */
export function currentPage(pathname = location.pathname): string {
  if (/\/lessons\/[^/]+\.html$/.test(pathname)) return `lessons/${pathname.split('/').pop()}`;
  if (/\/character\.html$/.test(pathname)) return 'character';
  return 'playground';
}

/** A pushed or snapshot state's largest length (server/schema.ts STATE_MAX). */
export const STATE_MAX = 4000;

/**
 * This page's link query, as its Copy link writes it (the page registered how: setClassLink in
 * linkSource.ts); on a page without one (a lesson, the character page), its address's
 * query without the class's own parameters (teacherModel.ts dropOwnParams). Null when the state cannot be linked (Copy link
 * would refuse it, or it is longer than a push may be), or not yet (the playground's app is
 * still loading: it registers as it starts).
 */
export async function pageLinkQuery(): Promise<string | null> {
  const source = pageLinkSource();
  let q: string | null;
  if (source) q = await source();
  else if (currentPage() === 'playground') q = null;
  else {
    q = dropOwnParams(new URLSearchParams(location.search)).toString();
  }
  return q !== null && q.length <= STATE_MAX ? q : null;
}

/** The address of a pushed state, keeping this page's class and name. */
export function followURL(
  push: { page: string; state: string },
  code: string,
  name: string,
): string {
  const q = new URLSearchParams(push.state.replace(/^\?/, ''));
  q.set('class', code);
  q.set('name', name);
  return `${pagePath(push.page)}?${q.toString()}`;
}

const el = <K extends keyof HTMLElementTagNameMap>(tag: K, cls: string, text = '') => {
  const e = document.createElement(tag);
  e.className = cls;
  e.textContent = text;
  return e;
};

const STYLE = `
.ik-class-badge{position:fixed;left:.5rem;bottom:.5rem;z-index:50;display:flex;gap:.5rem;align-items:center;
 max-width:calc(100vw - 1rem);padding:.3rem .4rem .3rem .7rem;border-radius:1rem;background:#1d2733;color:#f4f7fa;
 font:0.85rem/1.3 system-ui,sans-serif;box-shadow:0 1px 4px #0006}
.ik-class-badge .dot{width:.6rem;height:.6rem;border-radius:50%;background:#c9a227;flex:none}
.ik-class-badge[data-connected=true] .dot{background:#3fb950}
.ik-class-badge .who{overflow:hidden;text-overflow:ellipsis;white-space:nowrap}
.ik-class-badge button{font:inherit;border:1px solid #8aa;border-radius:.8rem;background:transparent;color:inherit;padding:.1rem .6rem;cursor:pointer}
.ik-class-badge button[aria-pressed=true]{background:#2f5d8a;border-color:#2f5d8a}
body.ik-class-on{padding-bottom:4rem}
.ik-class-pause{position:fixed;inset:0;z-index:49;display:grid;place-items:center;background:#0b1118e6;color:#fff;font:1.4rem system-ui,sans-serif;text-align:center;padding:2rem}`;

export function startClass(params = new URLSearchParams(location.search)): Classroom {
  const code = (params.get('class') ?? '').toUpperCase().replace(/[\s-]/g, '');
  const name = (params.get('name') ?? '').trim().slice(0, NAME_MAX);
  const storeKey = `ik-class:${code}`;
  const saved: Saved = { following: true, followed: 0, queue: [] };
  try {
    Object.assign(saved, JSON.parse(localStorage.getItem(storeKey) ?? '{}'));
  } catch {
    /* a damaged entry: start afresh */
  }
  const save = () => {
    try {
      localStorage.setItem(storeKey, JSON.stringify(saved));
    } catch {
      /* storage refused (private mode): the queue lives as long as the page */
    }
  };
  let connected = false,
    pushes = 0,
    ws: WebSocket | null = null,
    retry = RETRY_MIN_MS,
    stopped = false,
    pauseCover: HTMLElement | null = null;

  // the badge
  const style = document.createElement('style');
  style.textContent = STYLE;
  const badge = el('div', 'ik-class-badge');
  badge.setAttribute('role', 'status');
  const dot = el('span', 'dot');
  const who = el('span', 'who');
  const status = el('span', 'state');
  const follow = el('button', 'follow', 'Follow');
  follow.type = 'button';
  badge.append(dot, who, status, follow);
  document.head.append(style);
  document.body.append(badge);
  // room below the page's last line, so that the fixed badge covers nothing once scrolled to
  document.body.classList.add('ik-class-on');
  const render = (note?: string) => {
    badge.dataset.connected = String(connected);
    who.textContent = `Class ${code}${name ? ` · ${name}` : ''}`;
    const waiting = saved.queue.length
      ? ` · ${saved.queue.length} answer${saved.queue.length > 1 ? 's' : ''} to send`
      : '';
    status.textContent = note ?? `${connected ? 'connected' : 'reconnecting…'}${waiting}`;
    follow.setAttribute('aria-pressed', String(saved.following));
    follow.title = saved.following
      ? "Following the teacher's screen: click to stop"
      : "Click to follow the teacher's screen";
  };
  follow.addEventListener('click', () => {
    saved.following = !saved.following;
    save();
    render();
  });

  const send = (msg: object) => {
    if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(msg));
  };

  const openPush = (p: Push) => {
    pushes = Math.max(pushes, p.seq);
    if (!saved.following || p.seq <= saved.followed) return;
    saved.followed = p.seq;
    save();
    location.assign(followURL(p, code, name));
  };

  const applyPace = (pace: Pace) => {
    pauseCover?.remove();
    pauseCover = null;
    if (pace.mode === 'pause') {
      pauseCover = el(
        'div',
        'ik-class-pause',
        'Your teacher has paused the class. Eyes on the front.',
      );
      pauseCover.setAttribute('role', 'alert');
      document.body.append(pauseCover);
    } else if (pace.mode === 'lock') {
      if (currentPage() !== pace.page)
        location.assign(followURL({ page: pace.page, state: '' }, code, name));
      else if (pace.section)
        document.getElementById(pace.section)?.scrollIntoView({ block: 'start' });
    }
  };

  const connect = () => {
    if (stopped) return;
    const url = `${location.protocol === 'https:' ? 'wss:' : 'ws:'}//${location.host}/ws`;
    const sock = (ws = new WebSocket(url));
    sock.onopen = () =>
      sock.send(
        JSON.stringify({
          type: 'join',
          code,
          name,
          ...(saved.resume ? { resume: saved.resume } : {}),
        }),
      );
    sock.onmessage = (e: MessageEvent<string>) => {
      let m: { type: string; [k: string]: unknown };
      try {
        m = JSON.parse(e.data) as typeof m;
      } catch {
        return;
      }
      if (m.type === 'welcome') {
        connected = true;
        retry = RETRY_MIN_MS;
        saved.resume = m.resume as string;
        save();
        for (const a of saved.queue) send(a);
        render();
        if (m.pace) applyPace(m.pace as Pace);
        if (m.push) openPush(m.push as Push);
      } else if (m.type === 'push') openPush(m as unknown as Push);
      else if (m.type === 'pace') applyPace(m as unknown as Pace);
      else if (m.type === 'reveal') showReveal(m as unknown as RevealMsg);
      else if (m.type === 'snapshot' && typeof m.request === 'string') {
        const request = m.request;
        void pageLinkQuery().then((state) =>
          send({
            type: 'snapshot',
            request,
            page: currentPage(),
            ...(state === null ? {} : { state }),
          }),
        );
      } else if (m.type === 'ack') {
        saved.queue = saved.queue.filter((a) => a.id !== m.id);
        save();
        render();
      } else if (m.type === 'error') {
        if (m.error === 'unknown-code') {
          stopped = true;
          render('no open class has this code');
        } else if (m.error === 'rate-limited') {
          retry = Math.max(retry, Number(m.retryAfter) * 1000 || RETRY_MAX_MS);
        } else render(String(m.message));
      }
    };
    sock.onclose = () => {
      connected = false;
      ws = null;
      if (stopped) return;
      render();
      setTimeout(connect, retry);
      retry = Math.min(RETRY_MAX_MS, retry * 2);
    };
  };

  watchExercises((d) => {
    const a = { type: 'answer' as const, id: answerId(), ...d };
    saved.queue.push(a);
    save();
    render();
    send(a);
  });

  const classroom: Classroom = {
    code,
    name,
    get connected() {
      return connected;
    },
    get following() {
      return saved.following;
    },
    get pushes() {
      return pushes;
    },
  };
  attach(classroom);

  if (!CODE_RE.test(code)) {
    render(`“${code}” is not a class code (6 letters and digits)`);
    return classroom;
  }
  if (!name) {
    render('add &name=<your name> to the address to join');
    return classroom;
  }
  render();
  connect();
  return classroom;
}

/**
 * Call `give` with each answer the student gives on this page. The exercise widget
 * (src/widgets/lesson/exercises.ts) marks an answer by setting its section's data-state to
 * 'correct' or 'wrong' (set again on every mark, so each one is seen); a state restored from the
 * student's saved progress is set as the page opens, before any input, and is not an answer.
 * What is sent: a typed number as its text (the server reads it with the lesson's own reader), the
 * options picked ('0,2'), or 'met' for a scene task done.
 */
export function watchExercises(
  give: (a: AnswerDetail) => void,
  root: HTMLElement = document.body,
): MutationObserver {
  let interacted = false;
  for (const t of ['pointerdown', 'keydown'] as const)
    addEventListener(t, () => (interacted = true), { capture: true, passive: true });
  const read = (section: HTMLElement): AnswerDetail | null => {
    const state = section.dataset.state;
    const kind = section.dataset.kind;
    const exercise = `${section.closest<HTMLElement>('main[data-lesson]')?.dataset.lesson ?? 'page'}:${section.dataset.exercise}`;
    if ((state !== 'correct' && state !== 'wrong') || !section.dataset.exercise) return null;
    const correct = state === 'correct';
    if (kind === 'task') return correct ? { exercise, kind: 'scene', value: 'met', correct } : null;
    if (kind !== 'numeric' && kind !== 'choice' && kind !== 'predict') return null;
    // a typed number goes as typed, with the exercise's units: the server reads it as the widget does
    const input = section.querySelector<HTMLInputElement>('.ex-numeric input');
    if (input) {
      const text = input.value.trim().slice(0, 64);
      const units = section.getAttribute('data-opt-unit') ?? '';
      return text
        ? { exercise, kind, text, ...(units ? { units: units.slice(0, 64) } : {}), correct }
        : null;
    }
    const picked = [...section.querySelectorAll<HTMLInputElement>('.ex-choice input')].filter(
      (c) => c.checked,
    );
    return picked.length
      ? {
          exercise,
          kind,
          value: picked
            .map((c) => c.value)
            .join(',')
            .slice(0, 64),
          correct,
        }
      : null;
  };
  const mo = new MutationObserver((records) => {
    if (!interacted) return;
    for (const r of records) {
      const a =
        r.target instanceof HTMLElement && r.target.matches('.ik-exercise') ? read(r.target) : null;
      if (a) give(a);
    }
  });
  mo.observe(root, { subtree: true, attributes: true, attributeFilter: ['data-state'] });
  return mo;
}

/** 16 random bytes as hex: an answer's id (crypto.randomUUID needs a secure context; a class on the room's network may be plain http). */
function answerId(): string {
  return [...crypto.getRandomValues(new Uint8Array(16))]
    .map((b) => b.toString(16).padStart(2, '0'))
    .join('');
}

/** Put `classroom` on window.ik, now and whenever the page sets window.ik (it may do so later). */
function attach(classroom: Classroom): void {
  const w = window as unknown as { ik?: object };
  const put = (ik: object) =>
    Object.defineProperty(ik, 'classroom', {
      value: classroom,
      configurable: true,
      enumerable: true,
    });
  let current: object = w.ik ?? {};
  put(current);
  Object.defineProperty(window, 'ik', {
    configurable: true,
    get: () => current,
    set: (v: object) => {
      current = v;
      put(v);
    },
  });
}

/**
 * The teacher's dashboard of a live class (class/teacher.html, issue 22; the server's routes and
 * messages are in the README "Live class sessions"). It
 *  - starts a session (POST /api/sessions) and keeps its code and teacher key in this browser's
 *    localStorage and in a recovery link (#code=…&key=…: a fragment, never sent to a server);
 *  - shows the join code large, with a QR code of the join address (qr.ts; its encoder is a
 *    worker fetched only then);
 *  - watches the session over /ws (the key in the watch message, never in a URL): who joined,
 *    anonymised as "Student n" in the order of joining unless Show names is on; each answer
 *    refetches the summary, and each exercise gets a histogram of its answers;
 *  - pushes a pasted link of the site, locks the class to a page (and its #section), pauses and
 *    releases (the teacher routes, with the key as a bearer token);
 *  - reveals one exercise's answers to the class (anonymised counts, as of the click), and hides them;
 *  - downloads answers.csv;
 *  - Follow me: opens the pasted link (or the playground) in a new tab of the teacher's with
 *    `?class=<code>&lead=1`, which pushes its own state as it changes (src/class/lead.ts); the two
 *    tabs talk over a BroadcastChannel (LEAD_CHANNEL): this page shows that Follow me is on and
 *    the last state pushed, and its Stop ends it;
 *  - Snapshot, per student: asks that student's page for its state (POST …/snapshot, answered
 *    over /ws) and shows that page at that state, large (the playground in its embed view), with
 *    the student's label; a page that does not answer within SNAPSHOT_WAIT_MS is said so.
 * Names are set with textContent only: a name is text, whatever it contains.
 */
import './teacher.css';
import { histogram, type ExerciseSummary } from '../../class/histogram.ts';
import {
  anonymousLabel,
  joinURL,
  LEAD_CHANNEL,
  leadURL,
  parseSiteLink,
  TEACHER_STORE_KEY,
  type LeadNews,
  readRecovery,
  recoveryFragment,
  type Credentials,
} from '../../class/teacherModel.ts';
import { qrModules, qrSVG } from './qr.ts';

/** Where this browser keeps the session it started (one at a time; Follow me's tab reads it). */
const STORE_KEY = TEACHER_STORE_KEY;
const THEME_KEY = 'ik-class-teacher-theme';
/** Reconnecting the dashboard's socket: the first wait, doubling to the longest. */
const RETRY_MIN_MS = 250;
const RETRY_MAX_MS = 4000;
/** Answers arriving together refetch the summary once. */
const SUMMARY_DELAY_MS = 150;
/** How long a student's page has to answer a Snapshot request (a page answers in milliseconds). */
export const SNAPSHOT_WAIT_MS = 5000;

const $ = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;
const errorBox = $('error');
const showNames = $<HTMLInputElement>('show-names');

interface Student {
  id: number;
  name: string;
  /** false after the server said it left (until it joins again) */
  here: boolean | null;
}
interface Pace {
  mode: 'lock' | 'pause' | 'release';
  page?: string;
  section?: string;
}
interface Summary {
  students: number;
  exercises: Record<string, ExerciseSummary>;
}

let creds: Credentials | null = null;
let ws: WebSocket | null = null;
let retry = RETRY_MIN_MS;
let summaryTimer: ReturnType<typeof setTimeout> | null = null;
const students = new Map<number, Student>();

/** Says what went wrong and what to do; '' clears it. */
function showError(text: string): void {
  errorBox.textContent = text;
  errorBox.hidden = !text;
}

const serverHelp = () =>
  `The class server cannot be reached at ${location.origin}. Start it with “npm run class” and open this page from the address it prints.`;

class ApiError extends Error {
  constructor(
    readonly status: number,
    message: string,
  ) {
    super(message);
  }
}

/** A teacher route (or POST /api/sessions): JSON in and out, errors as sentences saying what to do. */
async function api<T>(method: string, path: string, body?: unknown): Promise<T> {
  let res: Response;
  try {
    res = await fetch(path, {
      method,
      headers: {
        ...(body === undefined ? {} : { 'content-type': 'application/json' }),
        ...(creds ? { authorization: `Bearer ${creds.key}` } : {}),
      },
      body: body === undefined ? undefined : JSON.stringify(body),
    });
  } catch {
    throw new ApiError(0, serverHelp());
  }
  const text = await res.text();
  let json: { error?: string } | undefined;
  try {
    json = JSON.parse(text) as { error?: string };
  } catch {
    json = undefined;
  }
  // the class server answers every /api/ route in JSON: anything else is another server (a
  // static host of the site, a proxy's error page)
  if (json === undefined) throw new ApiError(res.status, serverHelp());
  if (res.ok) return json as T;
  const said = json?.error ? ` (the server says: ${json.error})` : '';
  if (res.status === 401 || res.status === 403)
    throw new ApiError(
      res.status,
      `The server rejected this browser’s teacher key for session ${creds?.code ?? ''}${said}. Open the session’s recovery link, or forget it and start a new session.`,
    );
  if (res.status === 410)
    throw new ApiError(410, `Session ${creds?.code ?? ''} has expired: start a new session.`);
  throw new ApiError(res.status, `The server answered ${res.status}${said}.`);
}

async function run(action: () => Promise<void>): Promise<void> {
  try {
    await action();
  } catch (e) {
    showError(e instanceof Error ? e.message : String(e));
  }
}

// ---- the session ---------------------------------------------------------------------------

function save(c: Credentials | null): void {
  try {
    if (c) localStorage.setItem(STORE_KEY, JSON.stringify(c));
    else localStorage.removeItem(STORE_KEY);
  } catch {
    /* storage refused (private mode): the recovery link still opens the session */
  }
}

function saved(): Credentials | null {
  try {
    const c = JSON.parse(localStorage.getItem(STORE_KEY) ?? 'null') as Credentials | null;
    return c && readRecovery(recoveryFragment(c));
  } catch {
    return null;
  }
}

function recoveryLink(c: Credentials): string {
  return `${location.origin}${location.pathname}${recoveryFragment(c)}`;
}

function open(c: Credentials): void {
  creds = c;
  save(c);
  $('start').hidden = true;
  $('session').hidden = false;
  $('code').textContent = c.code;
  const join = joinURL(location.href, c.code);
  $('join-url').textContent = join.replace(/\?.*$/, '');
  const rec = $<HTMLAnchorElement>('recovery');
  rec.href = recoveryLink(c);
  rec.textContent = rec.href;
  document.title = `Class ${c.code} — the teacher’s dashboard`;
  lead?.postMessage({ type: 'lead-ask', code: c.code });
  qrModules(join).then(
    (m) => $('qr').replaceChildren(qrSVG(m)),
    (e: Error) => ($('qr').textContent = e.message),
  );
  connect();
}

function forget(): void {
  creds = null;
  save(null);
  ws?.close();
  ws = null;
  students.clear();
  $('session').hidden = true;
  $('start').hidden = false;
  history.replaceState(null, '', location.pathname);
}

// ---- the socket ----------------------------------------------------------------------------

function setConn(text: string, ok: boolean): void {
  const conn = $('conn');
  conn.textContent = text;
  conn.dataset.ok = String(ok);
}

function connect(): void {
  const c = creds;
  if (!c) return;
  const sock = new WebSocket(
    `${location.protocol === 'https:' ? 'wss:' : 'ws:'}//${location.host}/ws`,
  );
  ws = sock;
  let refused = false;
  sock.onopen = () => sock.send(JSON.stringify({ type: 'watch', code: c.code, key: c.key }));
  sock.onmessage = (ev: MessageEvent<string>) => {
    let m: Record<string, unknown>;
    try {
      m = JSON.parse(ev.data) as Record<string, unknown>;
    } catch {
      return;
    }
    if (m.type === 'watching') {
      retry = RETRY_MIN_MS;
      showError('');
      setConn('Live: connected to the class server', true);
      students.clear();
      for (const s of m.students as { id: number; name: string }[])
        students.set(s.id, { ...s, here: null });
      renderStudents();
      renderSummary(m.summary as Summary);
      renderPace(m.pace as Pace | null);
      renderPushed(m.push as { seq: number; page: string; state: string } | null);
    } else if (m.type === 'joined') {
      const s = m.student as { id: number; name: string };
      students.set(s.id, { ...s, here: true });
      renderStudents();
    } else if (m.type === 'left') {
      const s = students.get((m.student as { id: number }).id);
      if (s) s.here = false;
      renderStudents();
    } else if (m.type === 'answer') {
      scheduleSummary();
    } else if (m.type === 'pushed') {
      renderPushed(m as unknown as { seq: number; page: string; state: string });
    } else if (m.type === 'snapshot') {
      gotSnapshot(m as unknown as SnapshotMsg);
    } else if (m.type === 'error' && m.error === 'unauthorized') {
      refused = true;
      showError(
        `The server rejected this browser’s teacher key for session ${c.code}: the session may have expired. Open its recovery link, or forget it and start a new session.`,
      );
      setConn('Not watching: the key was rejected', false);
    }
  };
  sock.onclose = () => {
    if (ws !== sock || refused) return;
    setConn(`Connection lost: trying again in ${(retry / 1000).toFixed(1)} s…`, false);
    setTimeout(() => {
      if (ws === sock) connect();
    }, retry);
    retry = Math.min(RETRY_MAX_MS, retry * 2);
  };
}

function scheduleSummary(): void {
  if (summaryTimer) return;
  summaryTimer = setTimeout(() => {
    summaryTimer = null;
    if (creds)
      void run(async () =>
        renderSummary(await api<Summary>('GET', `/api/sessions/${creds!.code}/summary`)),
      );
  }, SUMMARY_DELAY_MS);
}

// ---- rendering -----------------------------------------------------------------------------

function renderStudents(): void {
  const list = $('students');
  const all = [...students.values()].sort((a, b) => a.id - b.id);
  const items = all.map((s, i) => {
    const li = document.createElement('li');
    li.dataset.student = String(s.id);
    if (s.here === false) li.dataset.left = 'true';
    const label = document.createElement('span');
    label.className = 'who';
    // a name is text: textContent, never markup
    label.textContent = showNames.checked ? s.name : anonymousLabel(i);
    li.append(label);
    const snap = document.createElement('button');
    snap.type = 'button';
    snap.className = 'snap';
    snap.textContent = 'Snapshot';
    snap.setAttribute('aria-label', `Snapshot of ${label.textContent}`);
    snap.title = "Show this student's arm and goal, large";
    snap.addEventListener('click', () => void askSnapshot(s.id));
    li.append(snap);
    if (s.here === false) {
      const left = document.createElement('span');
      left.className = 'left';
      left.textContent = ' (left)';
      li.append(left);
    }
    return li;
  });
  list.replaceChildren(...items);
  const here = all.filter((s) => s.here !== false).length;
  $('count').textContent = all.length
    ? here === all.length
      ? `(${all.length})`
      : `(${all.length}, ${all.length - here} left)`
    : '';
  $('no-students').hidden = all.length > 0;
}

/** A student's label as the roster shows it: their name with Show names, else "Student n". */
function labelOf(id: number): string {
  const all = [...students.values()].sort((a, b) => a.id - b.id);
  const i = all.findIndex((s) => s.id === id);
  if (i < 0) return `student ${id}`;
  return showNames.checked ? all[i]!.name : anonymousLabel(i);
}

// ---- Snapshot --------------------------------------------------------------------------------

interface SnapshotMsg {
  type: 'snapshot';
  request: string;
  student: { id: number; name: string };
  page: string;
  state?: string;
}
/** The request shown (waiting or answered), and answers that came before their request's reply. */
let snap: { request: string | null; student: number; got: SnapshotMsg | null } | null = null;
let snapTimer: ReturnType<typeof setTimeout> | null = null;
const early = new Map<string, SnapshotMsg>();

/** The address that shows a snapshot: the page at the state; the playground in its embed view. */
function snapshotURL(m: SnapshotMsg, view: boolean): string {
  const q = new URLSearchParams((m.state ?? '').replace(/^\?/, ''));
  if (view && m.page === 'playground') q.set('embed', '');
  const path =
    m.page === 'playground' ? 'index.html' : m.page === 'character' ? 'character.html' : m.page;
  const query = q.toString().replace(/(^|&)embed=(&|$)/, '$1embed$2');
  return new URL(`../${path}${query ? `?${query}` : ''}`, location.href).href;
}

function renderSnapshot(status: string, bad = false): void {
  if (!snap) return;
  $('snapshot').hidden = false;
  $('snapshot-h').textContent = `Snapshot: ${labelOf(snap.student)}`;
  const st = $('snapshot-status');
  st.textContent = status;
  st.dataset.bad = String(bad);
  const frame = $<HTMLIFrameElement>('snapshot-frame');
  const link = $<HTMLAnchorElement>('snapshot-open');
  const m = snap.got;
  const showable = m !== null && m.state !== undefined;
  frame.hidden = !showable;
  link.hidden = !showable;
  if (showable) {
    const src = snapshotURL(m, true);
    if (frame.src !== src) frame.src = src;
    frame.title = `${labelOf(snap.student)}’s page: ${pageName(m.page)} at their state`;
    link.href = snapshotURL(m, false);
  } else frame.removeAttribute('src');
}

function askSnapshot(id: number): Promise<void> {
  return run(async () => {
    if (snapTimer) clearTimeout(snapTimer);
    snap = { request: null, student: id, got: null };
    renderSnapshot(`Asking ${labelOf(id)}’s page for its state…`);
    const r = await api<{ request: string; delivered: number }>(
      'POST',
      `/api/sessions/${creds!.code}/snapshot`,
      { student: id },
    );
    if (snap?.student !== id || snap.request !== null) return; // another was asked since
    snap.request = r.request;
    const m = early.get(r.request);
    early.clear();
    if (m) return gotSnapshot(m);
    snapTimer = setTimeout(() => {
      if (snap?.request !== r.request || snap.got) return;
      renderSnapshot(
        `${labelOf(id)}’s page did not answer within ${SNAPSHOT_WAIT_MS / 1000} s: it may be closed, asleep (a locked phone) or offline. Ask again once it is back.`,
        true,
      );
    }, SNAPSHOT_WAIT_MS);
  });
}

function gotSnapshot(m: SnapshotMsg): void {
  if (!snap) return;
  if (snap.request === null) {
    early.set(m.request, m);
    return;
  }
  if (m.request !== snap.request) return; // not the one asked for (an old request's late answer)
  if (snapTimer) clearTimeout(snapTimer);
  snap.got = m;
  const when = new Date().toLocaleTimeString();
  renderSnapshot(
    m.state === undefined
      ? `${labelOf(snap.student)}’s page (${pageName(m.page)}) has a state too large for a link: nothing can be shown.`
      : `${pageName(m.page)} as ${labelOf(snap.student)}’s page showed it at ${when}.`,
  );
}

function closeSnapshot(): void {
  if (snapTimer) clearTimeout(snapTimer);
  snap = null;
  $('snapshot').hidden = true;
  $<HTMLIFrameElement>('snapshot-frame').removeAttribute('src');
}

// ---- Follow me -------------------------------------------------------------------------------

const lead = 'BroadcastChannel' in window ? new BroadcastChannel(LEAD_CHANNEL) : null;
let leadNews: LeadNews | null = null;

function renderLead(): void {
  const n = leadNews && creds && leadNews.code === creds.code ? leadNews : null;
  const el = $('lead');
  el.dataset.on = String(!!n?.on);
  $('btn-follow-stop').hidden = !n?.on;
  const pill = $('lead-pill');
  pill.hidden = !n?.on;
  pill.textContent = n?.on
    ? `Follow me is on${n.seq ? `: push ${n.seq} from your tab on ${pageName(n.page)}` : ''}`
    : '';
  const state = document.createElement('span');
  state.className = 'state';
  if (n?.on && n.seq) {
    state.textContent = n.state || '(the page’s defaults)';
    state.title = state.textContent;
  }
  el.replaceChildren(
    n?.on
      ? `Follow me is on: your tab on ${pageName(n.page)} leads the class. ${
          n.seq ? `Last push (${n.seq}): ` : 'No change pushed yet.'
        }${n.note ? ` (${n.note}) ` : ''}`
      : n
        ? `Follow me is off${n.note ? `: ${n.note}` : ' (its tab was closed or stopped)'}.`
        : '',
    ...(state.textContent ? [state] : []),
  );
}

lead?.addEventListener('message', (e: MessageEvent<LeadNews>) => {
  if (e.data?.type !== 'lead') return;
  leadNews = e.data;
  renderLead();
});

function renderSummary(s: Summary): void {
  lastSummary = s;
  const box = $('exercises');
  const ids = Object.keys(s.exercises).sort();
  box.replaceChildren(
    ...ids.map((id) => {
      const e = s.exercises[id]!;
      const fig = document.createElement('figure');
      fig.className = 'exercise';
      fig.dataset.exercise = id;
      const cap = document.createElement('figcaption');
      const title = document.createElement('strong');
      title.textContent = id.replace(/^([^:]+):/, '$1 · ');
      const counts = document.createElement('span');
      counts.className = 'counts';
      counts.textContent = ` ${e.answered} answered, ${e.correct} correct`;
      cap.append(title, counts);
      const bars = histogram(e);
      const max = Math.max(1, ...bars.map((b) => b.count));
      const ol = document.createElement('ol');
      ol.className = 'bars';
      for (const b of bars) {
        const li = document.createElement('li');
        const label = document.createElement('span');
        label.className = 'label';
        label.textContent = b.label;
        const track = document.createElement('span');
        track.className = 'track';
        const bar = document.createElement('span');
        bar.className = 'bar';
        bar.style.width = `${(100 * b.count) / max}%`;
        track.append(bar);
        const n = document.createElement('span');
        n.className = 'n';
        n.textContent = String(b.count);
        li.append(label, track, n);
        li.setAttribute('aria-label', `${b.label}: ${b.count}`);
        ol.append(li);
      }
      const reveal = document.createElement('button');
      reveal.type = 'button';
      reveal.className = 'reveal';
      reveal.textContent = revealed === id ? 'Hide from class' : 'Reveal to class';
      reveal.setAttribute('aria-pressed', String(revealed === id));
      reveal.title =
        'Show every student how the class answered (the counts, no names, no marks), as of now';
      reveal.addEventListener('click', () => void toggleReveal(id));
      fig.append(cap, ol, reveal);
      return fig;
    }),
  );
  $('no-answers').hidden = ids.length > 0;
}

/** The exercise whose answers the class was shown, if any (a reveal shows the counts of its moment). */
let revealed: string | null = null;
let lastSummary: Summary = { students: 0, exercises: {} };

function toggleReveal(id: string): Promise<void> {
  return run(async () => {
    const body = revealed === id ? {} : { exercise: id };
    await api('POST', `/api/sessions/${creds!.code}/reveal`, body);
    revealed = revealed === id ? null : id;
    showError('');
    renderSummary(lastSummary);
  });
}

function pageName(page: string): string {
  return page === 'playground'
    ? 'the playground'
    : page === 'character'
      ? 'the character page'
      : page;
}

function renderPace(p: Pace | null): void {
  const el = $('pace');
  el.dataset.mode = p?.mode ?? 'release';
  el.textContent =
    p?.mode === 'pause'
      ? 'The class is paused: every student’s screen is covered.'
      : p?.mode === 'lock'
        ? `The class is locked to ${pageName(p.page ?? '')}${p.section ? ` #${p.section}` : ''}.`
        : 'The class is free: each student goes where they like.';
}

function renderPushed(p: { seq: number; page: string; state: string } | null): void {
  const el = $('pushed');
  el.textContent = p
    ? `Last push (${p.seq}): ${pageName(p.page)}${p.state ? ` with ${p.state}` : ''}`
    : '';
  // one line on the projector (a compact state is long): the whole of it on hover
  el.title = el.textContent;
}

// ---- the controls --------------------------------------------------------------------------

function target() {
  const r = parseSiteLink($<HTMLInputElement>('link').value, location.href);
  if (!r.ok) throw new Error(`Link: ${r.message}.`);
  return r.target;
}

$('btn-start').addEventListener('click', () =>
  run(async () => {
    creds = null;
    const s = await api<{ code: string; teacherKey: string }>('POST', '/api/sessions');
    showError('');
    open({ code: s.code, key: s.teacherKey });
    history.replaceState(null, '', location.pathname);
  }),
);
$('btn-push').addEventListener('click', () =>
  run(async () => {
    const t = target();
    const r = await api<{ seq: number; page: string; state: string; delivered: number }>(
      'POST',
      `/api/sessions/${creds!.code}/push`,
      { page: t.page, state: t.state },
    );
    showError('');
    renderPushed(r);
  }),
);
const pace = (body: Pace) =>
  run(async () => {
    renderPace(await api<Pace>('POST', `/api/sessions/${creds!.code}/pace`, body));
    showError('');
  });
$('btn-lock').addEventListener('click', () =>
  run(async () => {
    const t = target();
    await pace({ mode: 'lock', page: t.page, ...(t.section ? { section: t.section } : {}) });
  }),
);
$('btn-pause').addEventListener('click', () => pace({ mode: 'pause' }));
$('btn-release').addEventListener('click', () => pace({ mode: 'release' }));
showNames.addEventListener('change', () => {
  renderStudents();
  if (snap) renderSnapshot($('snapshot-status').textContent ?? '');
});
$('btn-snapshot-close').addEventListener('click', closeSnapshot);
$('btn-follow').addEventListener('click', () =>
  run(async () => {
    const link = $<HTMLInputElement>('link').value.trim();
    const t = link ? target() : { page: 'playground', state: '' };
    const url = leadURL(t, creds!.code, location.href);
    if (!window.open(url, '_blank'))
      throw new Error(`The browser blocked the new tab: open ${url}`);
    showError('');
  }),
);
$('btn-follow-stop').addEventListener('click', () => {
  lead?.postMessage({ type: 'lead-stop', code: creds?.code });
});
$('btn-csv').addEventListener('click', () =>
  run(async () => {
    let res: Response;
    try {
      res = await fetch(`/api/sessions/${creds!.code}/answers.csv`, {
        headers: { authorization: `Bearer ${creds!.key}` },
      });
    } catch {
      throw new Error(serverHelp());
    }
    if (!res.ok)
      throw new Error(
        `answers.csv: the server answered ${res.status}. ${res.status === 401 || res.status === 403 ? 'The key was rejected: open the recovery link.' : ''}`,
      );
    const url = URL.createObjectURL(await res.blob());
    const a = document.createElement('a');
    a.href = url;
    a.download = `answers-${creds!.code}.csv`;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  }),
);
$('btn-copy-recovery').addEventListener('click', () =>
  run(async () => {
    if (!creds) return;
    await navigator.clipboard.writeText(recoveryLink(creds));
  }),
);
$('btn-forget').addEventListener('click', forget);

// the theme: dark by default, light for a projector (as the other pages' projector mode)
const themeBtn = $('btn-theme');
const setTheme = (light: boolean) => {
  document.documentElement.classList.toggle('projector', light);
  themeBtn.setAttribute('aria-pressed', String(light));
  try {
    localStorage.setItem(THEME_KEY, light ? 'light' : 'dark');
  } catch {
    /* not kept */
  }
};
themeBtn.addEventListener('click', () =>
  setTheme(!document.documentElement.classList.contains('projector')),
);
try {
  if (localStorage.getItem(THEME_KEY) === 'light') setTheme(true);
} catch {
  /* dark */
}

// a recovery link opens its session (and is then kept here); else the one this browser kept
const fromLink = readRecovery(location.hash);
if (fromLink) {
  history.replaceState(null, '', location.pathname);
  open(fromLink);
} else {
  const c = saved();
  if (c) open(c);
}

/** For tests and the console: the session shown, how many students joined, and the socket's state. */
window.ik = {
  teacher: {
    get code() {
      return creds?.code ?? null;
    },
    get students() {
      return students.size;
    },
    get connected() {
      return $('conn').dataset.ok === 'true';
    },
  },
};

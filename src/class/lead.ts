/**
 * Follow me (issue 22): the teacher's own page, opened by the dashboard with
 * `?class=<code>&lead=1`, pushes its state to the class as it changes. The page reads the teacher
 * key that the dashboard keeps in this browser (same origin), so the key is never in an address;
 * it does not join as a student. Every LEAD_POLL_MS it reads its link query (pageLinkQuery: as its
 * Copy link writes it) and, when that changed, POSTs /api/sessions/:code/push, never more often
 * than every LEAD_MIN_GAP_MS and one push at a time. A badge says it leads the class and what it
 * last pushed; over a BroadcastChannel (LEAD_CHANNEL) it tells the dashboard the same, and the
 * dashboard's Stop ends it. Loaded only on such a page (the chunk `lead`, build/bundleReport.ts).
 */
import { pageLinkSource } from './linkSource.ts';
import { currentPage, pageLinkQuery } from './classClient.ts';
import { LEAD_CHANNEL, TEACHER_STORE_KEY, type LeadNews } from './teacherModel.ts';

/** How often the page's state is read (a string compare when nothing changed). */
export const LEAD_POLL_MS = 300;
/** The shortest time between two pushes: at most about three a second. */
export const LEAD_MIN_GAP_MS = 300;

const STYLE = `
.ik-lead-badge{position:fixed;left:.5rem;bottom:.5rem;z-index:50;display:flex;gap:.5rem;align-items:center;
 max-width:calc(100vw - 1rem);padding:.3rem .4rem .3rem .7rem;border-radius:1rem;background:#5a1d1d;color:#fff;
 font:0.85rem/1.3 system-ui,sans-serif;box-shadow:0 1px 4px #0006}
.ik-lead-badge .what{overflow:hidden;text-overflow:ellipsis;white-space:nowrap}
.ik-lead-badge button{font:inherit;border:1px solid #f0b0b0;border-radius:.8rem;background:transparent;color:inherit;padding:.1rem .6rem;cursor:pointer}
.ik-lead-badge[data-on=false]{background:#1d2733}
body.ik-class-on{padding-bottom:4rem}`;

export function startLead(params = new URLSearchParams(location.search)): void {
  const code = (params.get('class') ?? '').toUpperCase();
  let key: string | null = null;
  try {
    const c = JSON.parse(localStorage.getItem(TEACHER_STORE_KEY) ?? 'null') as {
      code?: string;
      key?: string;
    } | null;
    if (c?.code === code && typeof c.key === 'string') key = c.key;
  } catch {
    /* no key */
  }
  const style = document.createElement('style');
  style.textContent = STYLE;
  const badge = document.createElement('div');
  badge.className = 'ik-lead-badge';
  badge.setAttribute('role', 'status');
  const what = document.createElement('span');
  what.className = 'what';
  const stop = document.createElement('button');
  stop.type = 'button';
  stop.textContent = 'Stop';
  stop.title = 'Stop pushing this page to the class';
  badge.append(what, stop);
  document.head.append(style);
  document.body.append(badge);
  document.body.classList.add('ik-class-on');

  const channel = 'BroadcastChannel' in window ? new BroadcastChannel(LEAD_CHANNEL) : null;
  let on = key !== null;
  let last: string | null = null;
  /** the state as last pushed (with its '?') */
  let pushed = '';
  let lastAt = -Infinity;
  let busy = false;
  let seq = 0;
  let note = '';
  const tell = () => {
    const news: LeadNews = {
      type: 'lead',
      code,
      on,
      page: currentPage(),
      ...(last === null ? {} : { state: pushed }),
      seq,
      note,
    };
    channel?.postMessage(news);
  };
  const render = () => {
    badge.dataset.on = String(on);
    what.textContent = on
      ? `Leading class ${code}: ${seq ? `push ${seq} sent` : 'your changes are pushed to the class'}${note ? ` · ${note}` : ''}`
      : note || `Not leading class ${code}`;
    stop.hidden = !on;
    tell();
  };
  const end = (why: string) => {
    on = false;
    note = why;
    clearInterval(timer);
    render();
  };
  stop.addEventListener('click', () =>
    end('Follow me stopped: close this tab or keep working alone'),
  );
  channel?.addEventListener('message', (e: MessageEvent<{ type?: string; code?: string }>) => {
    if (e.data?.type === 'lead-stop' && e.data.code === code)
      end('Follow me stopped from the dashboard');
    else if (e.data?.type === 'lead-ask' && e.data.code === code) tell();
  });
  addEventListener('pagehide', () => {
    on = false;
    tell();
  });

  const tick = async () => {
    if (!on || busy || performance.now() - lastAt < LEAD_MIN_GAP_MS) return;
    busy = true;
    try {
      const q = await pageLinkQuery();
      if (q === null) {
        const unlinkable = pageLinkSource() !== null;
        note = unlinkable ? 'this state is too large for a link: not pushed' : '';
        if (unlinkable) render();
        return;
      }
      if (q === last) return;
      lastAt = performance.now();
      const state = q ? `?${q.replace(/^\?/, '')}` : '';
      const res = await fetch(`/api/sessions/${code}/push`, {
        method: 'POST',
        headers: { 'content-type': 'application/json', authorization: `Bearer ${key}` },
        body: JSON.stringify({ page: currentPage(), state }),
      });
      const body = (await res.json().catch(() => ({}))) as { seq?: number; error?: string };
      if (!res.ok) {
        if (res.status === 401 || res.status === 403 || res.status === 410)
          return end(
            `The server refused this browser's key for class ${code} (${res.status}): open the dashboard again`,
          );
        note = `the server answered ${res.status}${body.error ? `: ${body.error}` : ''}`;
      } else {
        last = q;
        pushed = state;
        seq = body.seq ?? seq;
        note = '';
      }
      render();
    } catch {
      note = 'the class server cannot be reached: trying again';
      render();
    } finally {
      busy = false;
    }
  };
  const timer = setInterval(() => void tick(), LEAD_POLL_MS);
  if (!on) {
    note = `This browser has no teacher key for class ${code}: start Follow me from the class's dashboard.`;
    clearInterval(timer);
  }
  render();
  void tick();
}

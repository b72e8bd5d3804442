/**
 * Reveal to class (issue 22): the teacher shows every student how the class answered one
 * exercise, anonymised (server/app.ts `reveal`: how many answered, the options picked or the
 * numbers; no names, no marks). A panel at the bottom of the page, with the same bars as the
 * teacher's dashboard (teacherModel.ts histogram), until the teacher takes it away or the
 * student closes it. Text is set with textContent only.
 */
import { histogram, type ExerciseSummary } from './histogram.ts';

export interface RevealMsg {
  exercise: string | null;
  answered?: number;
  choices?: Record<string, number>;
  values?: number[];
}

const STYLE = `
.ik-class-reveal{position:fixed;right:.5rem;bottom:3rem;z-index:51;width:min(22rem,calc(100vw - 1rem));padding:.6rem .8rem;
 border-radius:.6rem;background:#1d2733;color:#f4f7fa;font:0.9rem/1.35 system-ui,sans-serif;box-shadow:0 2px 8px #0008}
.ik-class-reveal h2{font-size:1rem;margin:0 0 .3rem}
.ik-class-reveal ol{list-style:none;margin:.3rem 0;padding:0}
.ik-class-reveal li{display:grid;grid-template-columns:minmax(3rem,7rem) 1fr 2rem;gap:.4rem;align-items:center;margin:.15rem 0}
.ik-class-reveal .label{text-align:right;font-family:ui-monospace,monospace;overflow-wrap:anywhere}
.ik-class-reveal .bar{display:block;height:1rem;min-width:2px;background:#56b4e9;border-radius:2px}
.ik-class-reveal button{font:inherit;border:1px solid #8aa;border-radius:.8rem;background:transparent;color:inherit;padding:.15rem .7rem;cursor:pointer}`;

let panel: HTMLElement | null = null;

/** The exercise's title on this page, if it is on this page; else its id. */
function title(exercise: string): string {
  const id = exercise.replace(/^[^:]*:/, '');
  // the title's own text ("Exercise 1"), without its kind, state and anchor
  const h = document.querySelector(`section[data-exercise="${CSS.escape(id)}"] .ex-title`);
  const own = h?.firstChild?.nodeType === Node.TEXT_NODE ? h.firstChild.textContent?.trim() : '';
  return own || id;
}

export function showReveal(m: RevealMsg): void {
  panel?.remove();
  panel = null;
  if (m.exercise === null) return;
  if (!document.getElementById('ik-class-reveal-style')) {
    const style = document.createElement('style');
    style.id = 'ik-class-reveal-style';
    style.textContent = STYLE;
    document.head.append(style);
  }
  const el = (tag: string, cls: string, text = '') => {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    e.textContent = text;
    return e;
  };
  const box = el('section', 'ik-class-reveal');
  box.setAttribute('role', 'status');
  box.setAttribute('aria-label', 'How the class answered');
  const n = m.answered ?? 0;
  box.append(
    el('h2', '', `How the class answered: ${title(m.exercise)}`),
    el('p', 'count', `${n} ${n === 1 ? 'answer' : 'answers'}, each student’s latest`),
  );
  const bars = histogram({ answered: n, correct: 0, ...m } as ExerciseSummary);
  const max = Math.max(1, ...bars.map((b) => b.count));
  const ol = el('ol', '');
  for (const b of bars) {
    const li = el('li', '');
    const track = el('span', 'track');
    const bar = el('span', 'bar');
    bar.style.width = `${(100 * b.count) / max}%`;
    track.append(bar);
    li.append(el('span', 'label', b.label), track, el('span', 'n', String(b.count)));
    ol.append(li);
  }
  const close = el('button', '', 'Close') as HTMLButtonElement;
  close.type = 'button';
  close.addEventListener('click', () => showReveal({ exercise: null }));
  box.append(ol, close);
  document.body.append(box);
  panel = box;
}

/**
 * The solutions table (plot kind `solutions`, loaded on demand by solutions.ts): for the goal of a
 * `puma6` figure, one row per closed-form solution (src/model/lesson/solutions.ts), with its
 * branch names, θ₁ … θ₆ in degrees, whether it is within the joint limits, a mark on the row the
 * pose shown is, and a Show button that sets the figure's Θ to it. A line under the table says
 * which solution the pose shown is, or why it is none of them. It follows the figure (one render
 * per animation frame); the rows stay in place, so a focused Show button keeps its focus. Text is
 * set with textContent only.
 */
import './solutionsTable.css';
import type { LessonPlot, PlotContext } from './types.ts';
import type { IKState } from '../model/ikModel.ts';
import { checkFigure, frameLoop, textLine } from './common.ts';
import { formatNumber } from '../model/format.ts';
import { type SolutionsView, solutionsView } from '../model/lesson/solutions.ts';
import type { WristSolution } from '../solver/wristPartitioned.ts';

/** At most 2 × 2 × 2 solutions. */
const MAX_ROWS = 8;
const JOINTS = ['θ₁', 'θ₂', 'θ₃', 'θ₄', 'θ₅', 'θ₆'];
const HEAD = ['k', 'arm', 'elbow', 'wrist', ...JOINTS.map((t) => `${t} (°)`), 'limits', ''];

const degrees = (r: number) => formatNumber((r * 180) / Math.PI, { style: 'decimals', digits: 1 });

/** "within", or the joints outside their limits: "θ₂, θ₃ outside". */
function limitsText(s: WristSolution): string {
  return s.withinLimits ? 'within' : `${s.outside.map((j) => JOINTS[j]).join(', ')} outside`;
}

interface Row {
  tr: HTMLTableRowElement;
  k: HTMLTableCellElement;
  cells: HTMLTableCellElement[];
  show: HTMLButtonElement;
}

/** The header row: k, the branches, θ₁ … θ₆, limits, and the Show column (named for a screen reader). */
function headerRow(): HTMLTableRowElement {
  const hr = document.createElement('tr');
  for (const h of HEAD) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = h;
    if (!h) {
      const label = document.createElement('span');
      label.className = 'visually-hidden';
      label.textContent = 'show in the figure';
      th.append(label);
    }
    hr.append(th);
  }
  return hr;
}

/** One row, hidden until it has a solution; its Show button calls onShow. */
function makeRow(onShow: () => void): Row {
  const tr = document.createElement('tr');
  const k = document.createElement('th');
  k.scope = 'row';
  tr.append(k);
  const cells: HTMLTableCellElement[] = [];
  for (let c = 0; c < 3 + JOINTS.length + 1; c++) {
    const td = document.createElement('td');
    tr.append(td);
    cells.push(td);
  }
  const td = document.createElement('td');
  const show = document.createElement('button');
  show.type = 'button';
  show.className = 'ik-solutions-show';
  show.textContent = 'Show';
  show.addEventListener('click', onShow);
  td.append(show);
  tr.append(td);
  tr.hidden = true;
  return { tr, k, cells, show };
}

/** Row i for solution s (or hidden for none), its text set only where it changes. */
function fillRow(r: Row, i: number, s: WristSolution | undefined, shown: boolean): void {
  r.tr.hidden = !s;
  if (!s) return;
  const texts = [
    s.shoulder,
    s.elbow,
    s.wrist === 'noflip' ? 'no flip' : 'flip',
    ...s.theta.map(degrees),
    limitsText(s),
  ];
  texts.forEach((t, c) => {
    if (r.cells[c].textContent !== t) r.cells[c].textContent = t;
  });
  const k = shown ? `${i + 1} ▶` : String(i + 1);
  if (r.k.textContent !== k) r.k.textContent = k;
  r.tr.classList.toggle('is-shown', shown);
  r.tr.classList.toggle('is-outside', !s.withinLimits);
  if (shown) r.tr.setAttribute('aria-current', 'true');
  else r.tr.removeAttribute('aria-current');
  r.show.setAttribute('aria-label', `Show solution ${i + 1}: ${s.name}`);
}

/** The three lines under the table: the count, which one is shown, and the singularities. */
function summaryLines(v: SolutionsView, st: IKState): [string, string, string] {
  const r = v.result,
    sols = r?.solutions ?? [];
  return [
    !r
      ? 'The figure has no orientation goal, so the closed form has no pose to solve.'
      : sols.length === 0
        ? `No solution: ${r.note}`
        : `${sols.length} solution${sols.length === 1 ? '' : 's'}, ${v.inLimits} of them within the joint limits.`,
    statusText(v, st.status, st.record.positionError, st.record.orientationError),
    r && sols.length && r.note ? r.note : '',
  ];
}

/** The table in `root` (solutions.ts made it), or a sentence saying why it cannot be drawn. */
export function solutionsTable(ctx: PlotContext, root: HTMLElement): LessonPlot {
  const c = checkFigure(ctx, 'solutions');
  if ('reason' in c) {
    const p = textLine(root, 'ik-plot-message', c.reason);
    p.setAttribute('role', 'note');
    return { dispose: () => p.remove() };
  }
  const figure = c.figure;
  const table = document.createElement('table');
  table.className = 'ik-plot-table ik-solutions';
  const caption = document.createElement('caption');
  caption.textContent = 'The solutions for the goal shown, θ in degrees.';
  const thead = document.createElement('thead');
  thead.append(headerRow());
  const tbody = document.createElement('tbody');
  table.append(caption, thead, tbody);
  const wrap = document.createElement('div');
  wrap.className = 'ik-solutions-wrap';
  wrap.append(table);
  root.append(wrap);
  const lines = [0, 1, 2].map(() => textLine(root, 'ik-plot-readout'));
  lines[1].setAttribute('aria-live', 'polite');

  let view: SolutionsView | null = null;
  const rows = Array.from({ length: MAX_ROWS }, (_, i) =>
    makeRow(() => {
      const s = view?.result?.solutions[i];
      if (s) figure.model.setTheta(s.theta);
    }),
  );
  tbody.append(...rows.map((r) => r.tr));
  let last = '';
  const render = () => {
    const st = figure.state();
    view = solutionsView(st);
    const v = view;
    rows.forEach((r, i) => fillRow(r, i, v.result?.solutions[i], i === v.shown));
    const text = summaryLines(v, st);
    const key = text.join('\n');
    if (key === last) return;
    last = key;
    text.forEach((t, i) => (lines[i].textContent = t));
    lines[2].hidden = !text[2];
  };
  const loop = frameLoop(render);
  render();
  const off = figure.subscribe(() => loop.request());
  return {
    dispose() {
      off();
      loop.dispose();
      wrap.remove();
      for (const l of lines) l.remove();
    },
  };
}

/** Which solution the pose shown is, or why it is none of them. */
function statusText(v: SolutionsView, status: string, err: number, rot: number): string {
  const sols = v.result?.solutions ?? [];
  if (!sols.length) return '';
  if (v.shown >= 0) {
    const s = sols[v.shown];
    return `The pose shown is solution ${v.shown + 1} (${s.name})${status === 'converged' ? ': the iteration converged there' : ''}.`;
  }
  if (status === 'running')
    return 'The iteration is on its way: the pose shown is none of them yet.';
  return `The iteration has stopped (${status}), ${formatNumber(err, { digits: 3 })} m and ${formatNumber(rot, { digits: 3 })} rad from the goal: the pose shown is none of the solutions.`;
}

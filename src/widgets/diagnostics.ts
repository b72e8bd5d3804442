/**
 * The live diagnostics panel: status, κ with warning bands, singular values as bars on a log
 * scale, the errors of the iteration, and J as a table of numbers. It shows the solver's
 * IterationRecord as it is: it computes no mathematics of its own. All text goes in through
 * textContent.
 */
import type { IterationRecord } from '../solver/ik/index.ts';
import { el } from './dom.ts';

/** κ bands: well conditioned, ill conditioned, (near-)singular. */
export const KAPPA_WARN = 1e2;
export const KAPPA_SINGULAR = 1e4;

export function kappaBand(kappa: number): 'ok' | 'warn' | 'singular' {
  if (!(kappa < KAPPA_SINGULAR)) return 'singular';
  return kappa < KAPPA_WARN ? 'ok' : 'warn';
}

/** Numbers for people: 4 significant digits, exponent form outside [1e-3, 1e4), ∞ for Infinity. */
export function fmt(x: number, digits = 4): string {
  if (x === Infinity) return '∞';
  if (x === -Infinity) return '−∞';
  if (Number.isNaN(x)) return 'NaN';
  if (x === 0) return '0';
  const a = Math.abs(x);
  const s = a >= 1e-3 && a < 1e4 ? x.toPrecision(digits) : x.toExponential(digits - 1).replace('e+', 'e');
  return s.replace(/-/g, '−');
}


const STATUS_TEXT: Record<string, string> = {
  running: 'iterating',
  converged: 'converged: ‖G − E‖ below the tolerance',
  unreachable: 'unreachable: the arm is fully extended toward G',
  stalled: 'stalled: no step lowers the error (a local minimum or a joint limit)',
  'max-iterations': 'stopped at the iteration cap',
};

export class DiagnosticsPanel {
  readonly root: HTMLElement;
  private readonly status = el('p', 'status');
  private readonly kappa = el('output', 'kappa');
  private readonly bars = el('div', 'sigma-bars');
  private readonly readouts = el('dl', 'readouts');
  private readonly table = el('table', 'jacobian');
  private readonly values = new Map<string, HTMLElement>();
  private readonly ghostLine = el('p', 'ghost-line');
  private barEls: HTMLElement[] = [];
  private cells: HTMLTableCellElement[] = [];
  private shape = '';

  constructor(parent: HTMLElement, private readonly onHoverColumn: (j: number) => void) {
    this.root = el('section', 'diagnostics');
    this.root.setAttribute('aria-label', 'Diagnostics of the current iteration');
    this.status.id = 'status';
    this.kappa.id = 'kappa';
    this.bars.id = 'sigma';
    this.table.id = 'jacobian';
    const kappaRow = el('p', 'kappa-row');
    kappaRow.append(el('span', 'label', 'κ = σ_max/σ_min '), this.kappa);
    this.root.append(this.status, kappaRow, el('h3', undefined, 'Singular values σ_i (log scale)'), this.bars);
    for (const [key, label] of [
      ['err', '‖G − E‖'], ['track', 'tracking error ‖J dΘ − dX‖'], ['dtheta', '‖dΘ‖'], ['lambda', 'λ'], ['iter', 'iteration'],
    ] as const) {
      const v = el('dd');
      v.dataset.key = key;
      this.values.set(key, v);
      this.readouts.append(el('dt', undefined, label), v);
    }
    const scroller = el('div', 'table-scroll');
    scroller.append(this.table);
    this.ghostLine.hidden = true;
    this.root.append(el('h3', undefined, 'This iteration'), this.readouts, this.ghostLine, el('h3', undefined, 'The Jacobian J(Θ)'), scroller);
    this.table.addEventListener('pointerover', (e) => {
      const c = (e.target as HTMLElement).closest('[data-col]') as HTMLElement | null;
      this.onHoverColumn(c ? Number(c.dataset.col) : -1);
    });
    this.table.addEventListener('pointerleave', () => this.onHoverColumn(-1));
    parent.append(this.root);
  }

  /**
   * @param lastStep the λ, ‖dΘ‖ and tracking error of the last step actually taken, shown (marked
   *   as such) once the solve has stopped, since the stopping record takes no step
   * @param ghost compare mode: the pseudoinverse arm's record, summarized in one line
   */
  update(rec: IterationRecord, jointNames: readonly string[], rowNames: readonly string[],
    lastStep: { lambda: number; dThetaNorm: number; trackingError: number } | null = null,
    ghost: IterationRecord | null = null, lambdaMax = 0): void {
    this.status.textContent = (STATUS_TEXT[rec.status] ?? rec.status) + (rec.nearSingular ? ' · near-singular (κ large)' : '');
    this.status.dataset.status = rec.status;
    this.kappa.textContent = fmt(rec.kappa);
    this.kappa.dataset.band = kappaBand(rec.kappa);
    this.root.dataset.nearSingular = String(rec.nearSingular);
    this.updateBars(rec.sigma);
    this.values.get('err')!.textContent = fmt(rec.positionError);
    const stopped = rec.status !== 'running' && lastStep !== null;
    const src = stopped ? lastStep : rec;
    const mark = stopped ? ' (last step)' : '';
    this.values.get('track')!.textContent = fmt(src.trackingError) + mark;
    this.values.get('dtheta')!.textContent = fmt(src.dThetaNorm) + mark;
    // λ above λ_max: the trust region ‖dΘ‖ ≤ maxJointStep raised it
    this.values.get('lambda')!.textContent = fmt(src.lambda) + (lambdaMax > 0 && src.lambda > lambdaMax * (1 + 1e-9) ? ' (step limit)' : '') + mark;
    this.ghostLine.hidden = ghost === null;
    if (ghost) {
      this.ghostLine.textContent = `pseudoinverse arm: ${STATUS_TEXT[ghost.status]?.split(':')[0] ?? ghost.status} · ‖G − E‖ ${fmt(ghost.positionError)} · ‖dΘ‖ asked ${fmt(ghost.dThetaRequestedNorm)}`;
    }
    this.values.get('iter')!.textContent = String(rec.iteration);
    this.updateTable(rec, jointNames, rowNames);
  }

  private updateBars(sigma: Float64Array): void {
    if (this.barEls.length !== sigma.length) {
      this.bars.replaceChildren();
      this.barEls = Array.from(sigma, (_, i) => {
        const row = el('div', 'bar-row');
        const bar = el('div', 'bar');
        const label = el('span', 'bar-label');
        row.append(el('span', 'bar-name', `σ${i + 1}`), bar, label);
        this.bars.append(row);
        return row;
      });
    }
    // log scale from 1e-6 to 10 (σ of the presets are O(1) and below)
    const lo = -6, hi = 1;
    sigma.forEach((s, i) => {
      const row = this.barEls[i];
      const t = s > 0 ? (Math.log10(s) - lo) / (hi - lo) : 0;
      (row.children[1] as HTMLElement).style.width = `${Math.max(0, Math.min(1, t)) * 100}%`;
      row.children[2].textContent = fmt(s);
    });
  }

  private updateTable(rec: IterationRecord, jointNames: readonly string[], rowNames: readonly string[]): void {
    const m = rec.m, n = jointNames.length;
    const shape = `${m}x${n}`;
    if (shape !== this.shape) {
      this.shape = shape;
      this.table.replaceChildren();
      const head = el('tr');
      head.append(el('th'));
      jointNames.forEach((name, j) => {
        // θ_j as the header (the lecture's notation), the joint's name on hover
        const th = el('th', undefined, `θ${j + 1}`);
        th.title = name;
        th.dataset.col = String(j);
        th.scope = 'col';
        head.append(th);
      });
      this.table.append(el('thead'), el('tbody'));
      this.table.tHead!.append(head);
      this.cells = [];
      for (let r = 0; r < m; r++) {
        const tr = el('tr');
        const th = el('th', undefined, rowNames[r] ?? `row ${r + 1}`);
        th.scope = 'row';
        tr.append(th);
        for (let j = 0; j < n; j++) {
          const td = el('td');
          td.dataset.col = String(j);
          tr.append(td);
          this.cells.push(td);
        }
        this.table.tBodies[0].append(tr);
      }
    }
    // entries at roundoff level (below 1e-12 of the largest) read as 0
    let big = 0;
    for (let i = 0; i < m * n; i++) big = Math.max(big, Math.abs(rec.J[i]));
    for (let i = 0; i < m * n; i++) this.cells[i].textContent = fmt(Math.abs(rec.J[i]) < 1e-12 * big ? 0 : rec.J[i], 3);
  }
}

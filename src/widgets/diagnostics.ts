/**
 * The live diagnostics panel: the status (the test the solver ran, in words), κ with warning
 * bands, the singular values as bars on a log scale, the last step taken (and, in step mode,
 * the next one), the compare arm, the safeguards that run, and J as a table of numbers. It
 * shows the model's state as it is: it computes no mathematics of its own. All text goes in
 * through textContent. `displayed` keeps what was last rendered, for the page's display().
 */
import type { IKState } from '../model/ikModel.ts';
import { DEFAULT_NEAR_SINGULAR_KAPPA, ILL_CONDITIONED_KAPPA } from '../solver/index.ts';
import { describeSafeguards, describeStatus, lambdaShown } from '../model/describe.ts';
import { describeModelStatus } from '../model/describeTree.ts';
import { formatNumber, subscript } from '../model/format.ts';
import { METHOD_NAMES } from '../model/options.ts';
import { el } from './dom.ts';
import './diagnostics.css';
import { StatusLive } from './statusLive.ts';
import { SigmaBars } from './sigmaBars.ts';

/**
 * κ bands: well conditioned, ill conditioned, near-singular, with the solver's thresholds (the
 * status says near-singular exactly when the band does: between κ = 10³ and 10⁴ the band said
 * "warn" while the status said near-singular).
 */
export const KAPPA_WARN = ILL_CONDITIONED_KAPPA;
export const KAPPA_SINGULAR = DEFAULT_NEAR_SINGULAR_KAPPA;

export function kappaBand(kappa: number): 'ok' | 'warn' | 'singular' {
  // near-singular as the solver's record.nearSingular: κ > nearSingularKappa (NaN too)
  if (!(kappa <= KAPPA_SINGULAR)) return 'singular';
  return kappa < KAPPA_WARN ? 'ok' : 'warn';
}

const f = (x: number, digits = 4) => formatNumber(x, { digits });

/** What the panel last showed, as numbers and codes (read back by ik.display()). */
export interface PanelDisplay {
  version: number;
  status: string;
  statusText: string;
  kappa: number;
  sigma: number[];
  lambdaUsed: number;
  method: string;
  ghostMethod: string | null;
  safeguards: string;
}

/**
 * Task row names in the lecture's notation, as [symbol, subscript]: V_nx … Ω_nz (the end
 * effector Pₙ's linear and angular velocity), or along the plane's axes e₁, e₂ and its normal
 * for a planar chain. The table sets the subscript as a <sub>.
 */
export function rowNames(s: IKState): (readonly [string, string])[] {
  // several goals: each goal's rows, named by its effector (V_x, left hand … Ω_z, left foot)
  if (s.form === 'several') {
    const axes = s.chain.planar ? ['e₁', 'e₂'] : ['x', 'y', 'z'];
    return s.rowBlocks.flatMap((b) =>
      Array.from({ length: b.rows }, (_, r) => {
        const angular = r >= axes.length;
        const axis = angular ? (s.chain.planar ? '' : axes[r - axes.length]) : axes[r];
        return [angular ? 'Ω' : 'V', `${axis}${axis ? ', ' : ''}${b.name}`] as const;
      }),
    );
  }
  const rows: (readonly [string, string])[] = s.chain.planar
    ? [
        ['V', 'n,e₁'],
        ['V', 'n,e₂'],
        ['Ω', 'n'],
      ]
    : [
        ['V', 'nx'],
        ['V', 'ny'],
        ['V', 'nz'],
        ['Ω', 'nx'],
        ['Ω', 'ny'],
        ['Ω', 'nz'],
      ];
  return rows.slice(0, s.record.m);
}

export class DiagnosticsPanel {
  readonly root: HTMLElement;
  private readonly status = el('p', 'status');
  /** A polite live region (visually hidden) that announces each change of status once. */
  private readonly live = new StatusLive();
  private readonly kappa = el('output', 'kappa');
  private readonly bars = new SigmaBars('sigma', 'Singular values of J');
  private readonly readouts = el('dl', 'readouts');
  private readonly table = el('table', 'jacobian');
  private readonly values = new Map<string, HTMLElement>();
  private readonly nextBox = el('div', 'next-step');
  private readonly nextValues = new Map<string, HTMLElement>();
  private readonly ghostLine = el('p', 'ghost-line');
  private readonly settingsLine = el('p', 'settings-line');
  /** Several goals: each effector's error and status (hidden for one goal). */
  private readonly effectorsBox = el('dl', 'readouts effectors');
  private effectorsKey = '';
  private cells: HTMLTableCellElement[] = [];
  private shape = '';
  displayed: PanelDisplay | null = null;

  constructor(
    parent: HTMLElement,
    private readonly onHoverColumn: (j: number) => void,
  ) {
    this.root = el('section', 'diagnostics');
    this.root.setAttribute('aria-label', 'Diagnostics of the current iteration');
    this.status.id = 'status';
    this.live.element.id = 'status-live';
    this.kappa.id = 'kappa';
    this.table.id = 'jacobian';
    this.settingsLine.id = 'settings-line';
    const kappaRow = el('p', 'kappa-row');
    kappaRow.append(el('span', 'label', 'κ = σmax/σmin '), this.kappa);
    this.root.append(
      this.status,
      this.live.element,
      this.settingsLine,
      kappaRow,
      el('h3', undefined, 'Singular values σᵢ (log scale)'),
      this.bars.root,
    );
    const list = (
      box: HTMLElement,
      map: Map<string, HTMLElement>,
      rows: readonly (readonly [string, string])[],
    ) => {
      for (const [key, label] of rows) {
        const v = el('dd');
        v.dataset.key = key;
        map.set(key, v);
        box.append(el('dt', undefined, label), v);
      }
    };
    list(this.readouts, this.values, [
      ['err', '‖G − E‖'],
      ['iter', 'iterations'],
      ['track', 'last step: ‖J dΘ − dX‖'],
      ['dtheta', 'last step: ‖dΘ‖'],
      ['lambda', 'last step: λ used'],
    ]);
    const nextList = el('dl', 'readouts');
    list(nextList, this.nextValues, [
      ['dtheta', 'next step (n): ‖dΘ‖'],
      ['track', 'next step: ‖J dΘ − dX‖'],
      ['lambda', 'next step: λ'],
    ]);
    this.nextBox.append(nextList);
    this.nextBox.hidden = true;
    const scroller = el('div', 'table-scroll');
    // a long chain's J scrolls sideways: a focusable, named region, so that the keyboard scrolls
    // it too (axe: scrollable-region-focusable)
    scroller.tabIndex = 0;
    scroller.setAttribute('role', 'region');
    scroller.setAttribute('aria-label', 'The Jacobian J(Θ), one column per joint');
    scroller.append(this.table);
    this.ghostLine.hidden = true;
    this.effectorsBox.id = 'effector-errors';
    this.effectorsBox.hidden = true;
    this.root.append(
      el('h3', undefined, 'The iteration'),
      this.readouts,
      this.effectorsBox,
      this.nextBox,
      this.ghostLine,
      el('h3', undefined, 'The Jacobian J(Θ)'),
      scroller,
    );
    this.table.addEventListener('pointerover', (e) => {
      const c = (e.target as HTMLElement).closest('[data-col]') as HTMLElement | null;
      this.onHoverColumn(c ? Number(c.dataset.col) : -1);
    });
    this.table.addEventListener('pointerleave', () => this.onHoverColumn(-1));
    parent.append(this.root);
  }

  update(s: IKState): void {
    const rec = s.record;
    const st = describeModelStatus(s);
    this.status.textContent =
      (st.sentence || 'no goal') +
      (rec.nearSingular && s.status === 'running' ? ' · near-singular (κ large)' : '');
    this.status.dataset.status = s.status;
    this.live.update(st.code, st.short, st.sentence);
    const settings = `${METHOD_NAMES[s.method]}${s.method === 'dls' ? ` · λ${s.safeguards.includes('variable-damping') ? 'max' : ''} = ${f(s.lambda, 3)}` : ''} · ${describeSafeguards(s.safeguards, s.method)}`;
    this.settingsLine.textContent = settings;
    this.kappa.textContent = f(rec.kappa);
    this.kappa.dataset.band = kappaBand(rec.kappa);
    this.root.dataset.nearSingular = String(rec.nearSingular);
    this.bars.update(rec.sigma, f);
    this.values.get('err')!.textContent = f(rec.positionError);
    this.values.get('iter')!.textContent =
      String(s.iterations) +
      (s.restarts ? ` (${s.restarts} restart${s.restarts === 1 ? '' : 's'})` : '');
    const last = s.lastStep;
    const shown = lambdaShown(s);
    this.values.get('track')!.textContent = last ? f(last.trackingError) : '— (no step yet)';
    this.values.get('dtheta')!.textContent = last
      ? f(last.dThetaNorm) +
        (last.dThetaRequestedNorm > last.dThetaNorm * (1 + 1e-9)
          ? ` (asked ${f(last.dThetaRequestedNorm)}; cut by the joint-step limit)`
          : '')
      : '—';
    this.values.get('lambda')!.textContent = last
      ? f(last.lambda) + (shown.reason ? ` (${shown.reason})` : '')
      : '—';
    // step mode: the step the next press of n takes, from the pose shown
    const pending = s.mode === 'step' && s.status === 'running';
    this.nextBox.hidden = !pending;
    if (pending) {
      this.nextValues.get('dtheta')!.textContent =
        f(rec.dThetaNorm) +
        (rec.dThetaRequestedNorm > rec.dThetaNorm * (1 + 1e-9)
          ? ` (asked ${f(rec.dThetaRequestedNorm)})`
          : '');
      this.nextValues.get('track')!.textContent = f(rec.trackingError);
      this.nextValues.get('lambda')!.textContent = f(rec.lambda);
    }
    const g = s.ghost;
    this.ghostLine.hidden = g === null;
    if (g) {
      const gs = describeStatus(g, s);
      const gl = g.lastStep;
      this.ghostLine.textContent = `dashed compare arm, ${METHOD_NAMES[g.method]}${g.method === 'dls' ? ` (λ = ${f(g.lambda, 3)})` : ''}: ${gs.short || 'no goal'} · ‖G − E‖ ${f(g.record.positionError)} · last ‖dΘ‖ ${gl ? f(gl.dThetaRequestedNorm) : '—'}`;
      this.ghostLine.dataset.method = g.method;
    }
    // several goals: the error is every goal's together
    const errLabel = this.values.get('err')!.previousElementSibling!;
    const errText = s.form === 'several' ? '√Σ‖Gₑ − Eₑ‖², every goal' : '‖G − E‖';
    if (errLabel.textContent !== errText) errLabel.textContent = errText;
    this.updateEffectors(s);
    this.updateTable(s);
    this.displayed = {
      version: s.version,
      status: s.status,
      statusText: this.status.textContent,
      kappa: rec.kappa,
      sigma: Array.from(rec.sigma),
      lambdaUsed: shown.value,
      method: s.method,
      ghostMethod: g ? g.method : null,
      safeguards: settings,
    };
  }

  /** Several goals: a line per effector, its ‖Gₑ − Eₑ‖ and whether it is reached (pinned: held). */
  private updateEffectors(s: IKState): void {
    const several = s.form === 'several';
    this.effectorsBox.hidden = !several;
    if (!several) return;
    const key = s.effectors.map((e) => e.name).join('|');
    if (key !== this.effectorsKey) {
      this.effectorsKey = key;
      this.effectorsBox.replaceChildren();
      for (const e of s.effectors)
        this.effectorsBox.append(el('dt', undefined, `‖G − E‖, ${e.name}`), el('dd'));
    }
    s.effectors.forEach((e, i) => {
      const dd = this.effectorsBox.children[2 * i + 1] as HTMLElement;
      dd.textContent = `${f(e.error)} · ${e.status}${e.pinned ? ' (pinned)' : ''}`;
    });
  }

  private updateTable(s: IKState): void {
    const rec = s.record,
      m = rec.m,
      jointNames = s.chain.jointNames,
      n = jointNames.length,
      rows = rowNames(s);
    const shape = `${m}x${n}`;
    if (shape !== this.shape) {
      this.shape = shape;
      this.table.replaceChildren();
      const head = el('tr');
      head.append(el('th'));
      jointNames.forEach((name, j) => {
        // θ_j as the header (the lecture's notation), the joint's name on hover
        const th = el('th', undefined, `θ${subscript(j + 1)}`);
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
        const th = el('th');
        const name = rows[r];
        if (name) th.append(name[0], el('sub', undefined, name[1]));
        else th.textContent = `row ${r + 1}`;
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
    for (let i = 0; i < m * n; i++)
      this.cells[i].textContent = formatNumber(Math.abs(rec.J[i]) < 1e-12 * big ? 0 : rec.J[i], {
        digits: 3,
      });
  }
}

/**
 * Present mode, for a lecture hall: the panel, the plots and the footer hide, the scene fills
 * the window (the stage's ResizeObserver sizes the renderer), and large readouts of κ, ‖G − E‖,
 * the last step's ‖dΘ‖ and the status lie over the scene. The readouts are the model's state
 * as it is drawn (update() gets the state the frame loop draws), formatted as the panel
 * formats them. The header's "Present" button (aria-pressed) becomes "Leave present"; Esc
 * leaves too (keys.ts). `?present` in the URL starts in it; the URL follows the mode.
 */
import type { IKState } from '../../model/ikModel.ts';
import { describeStatus } from '../../model/describe.ts';
import { formatNumber } from '../../model/format.ts';

const f = (x: number) => formatNumber(x, { digits: 4 });

/** The readouts' keys (data-key), in the order shown. */
export const PRESENT_READOUTS = [
  ['kappa', 'κ'],
  ['err', '‖G − E‖'],
  ['dtheta', '‖dΘ‖ (last step)'],
  ['status', 'status'],
] as const;

export class PresentMode {
  /** The readouts over the scene: a labelled region. */
  readonly overlay: HTMLElement;
  private readonly values = new Map<string, HTMLElement>();
  private on = false;
  private version = -1;

  constructor(
    private readonly button: HTMLButtonElement,
    stage: HTMLElement,
    private readonly onChange: (on: boolean) => void = () => {},
  ) {
    this.overlay = document.createElement('section');
    this.overlay.id = 'present-readouts';
    this.overlay.className = 'present-readouts';
    this.overlay.setAttribute('aria-label', 'Present mode: the iteration’s numbers');
    this.overlay.hidden = true;
    const dl = document.createElement('dl');
    for (const [key, label] of PRESENT_READOUTS) {
      const row = document.createElement('div');
      row.className = `present-row present-${key}`;
      const dt = document.createElement('dt');
      dt.textContent = label;
      const dd = document.createElement('dd');
      dd.dataset.key = key;
      this.values.set(key, dd);
      row.append(dt, dd);
      dl.append(row);
    }
    this.overlay.append(dl);
    stage.append(this.overlay);
    button.hidden = false;
    button.addEventListener('click', () => this.set(!this.on));
  }

  get active(): boolean {
    return this.on;
  }

  set(on: boolean): void {
    if (on === this.on) return;
    this.on = on;
    document.body.classList.toggle('present', on);
    this.overlay.hidden = !on;
    this.button.setAttribute('aria-pressed', String(on));
    this.button.textContent = on ? 'Leave present' : 'Present';
    this.button.title = on
      ? 'Back to the panel and the plots (Esc)'
      : 'Present: the scene fills the window, with large readouts (Esc leaves)';
    this.version = -1;
    // the URL follows, so that a reload keeps the mode (nothing else of the URL changes)
    const p = new URLSearchParams(location.search);
    if (on !== p.has('present')) {
      if (on) p.set('present', '');
      else p.delete('present');
      const q = p.toString().replace(/(^|&)present=(?=&|$)/, '$1present');
      history.replaceState(
        history.state,
        '',
        `${location.pathname}${q ? `?${q}` : ''}${location.hash}`,
      );
    }
    this.onChange(on);
  }

  /** Show `s` (the state the frame draws); nothing to do when off or unchanged. */
  update(s: IKState): void {
    if (!this.on || s.version === this.version) return;
    this.version = s.version;
    const rec = s.record,
      last = s.lastStep;
    this.values.get('kappa')!.textContent = f(rec.kappa);
    this.values.get('err')!.textContent = f(rec.positionError);
    this.values.get('dtheta')!.textContent = last ? f(last.dThetaNorm) : '—';
    const st = this.values.get('status')!;
    st.textContent =
      (describeStatus(s, s).short || 'no goal') +
      (rec.nearSingular && s.status === 'running' ? ' · near-singular' : '');
    st.dataset.status = s.status;
  }
}

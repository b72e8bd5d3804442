/**
 * Present mode, for a lecture hall, on any page with a scene: the page's CSS hides its panels
 * (body.present), the scene fills the window (the stage's ResizeObserver sizes the renderer), and
 * large readouts lie over the scene. The page gives the readouts' keys and labels, and at each
 * frame their texts (show()): this widget computes nothing. The header's "Present" button
 * (aria-pressed) becomes "Leave present"; Esc leaves too (the page's keys); `?present` in the URL
 * starts in it, and the URL follows the mode.
 */
import './present.css';

/** One readout: its key (data-key, for tests and CSS) and its label. */
export type PresentReadout = readonly [key: string, label: string];

/**
 * One of present mode's controls (a lecture console: what the lecturer changes without leaving
 * it): its key (data-key), its label, its title (the tooltip, with the shortcut), and its action.
 */
export interface PresentControl {
  readonly key: string;
  readonly label: string;
  readonly title: string;
  readonly action: () => void;
}

export class PresentMode {
  /** The readouts over the scene: a labelled region. */
  readonly overlay: HTMLElement;
  private readonly values = new Map<string, HTMLElement>();
  /** The controls' bar (large buttons at the bottom of the scene), and its buttons by key. */
  readonly controlBar: HTMLElement | null = null;
  private readonly buttons = new Map<string, HTMLButtonElement>();
  private on = false;
  private version = -1;

  constructor(
    private readonly button: HTMLButtonElement,
    stage: HTMLElement,
    readouts: readonly PresentReadout[],
    private readonly onChange: (on: boolean) => void = () => {},
    controls: readonly PresentControl[] = [],
  ) {
    this.overlay = document.createElement('section');
    this.overlay.id = 'present-readouts';
    this.overlay.className = 'present-readouts';
    this.overlay.setAttribute('aria-label', 'Present mode: the iteration’s numbers');
    this.overlay.hidden = true;
    const dl = document.createElement('dl');
    for (const [key, label] of readouts) {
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
    if (controls.length) {
      const bar = document.createElement('div');
      bar.className = 'present-controls';
      bar.setAttribute('role', 'toolbar');
      bar.setAttribute('aria-label', 'Present mode: the lecture’s controls');
      bar.hidden = true;
      for (const c of controls) {
        const b = document.createElement('button');
        b.type = 'button';
        b.dataset.key = c.key;
        b.textContent = c.label;
        b.title = c.title;
        b.addEventListener('click', () => c.action());
        this.buttons.set(c.key, b);
        bar.append(b);
      }
      stage.append(bar);
      this.controlBar = bar;
    }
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
    if (this.controlBar) this.controlBar.hidden = !on;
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

  /**
   * Whether the readouts want state `version` (on, and not shown yet): the page then formats
   * them and calls show().
   */
  wants(version: number): boolean {
    return this.on && version !== this.version;
  }

  /** A control's label now (Play ↔ Pause, Damping on ↔ off), and whether it is pressed (aria-pressed). */
  label(key: string, text: string, pressed?: boolean): void {
    const b = this.buttons.get(key);
    if (!b) return;
    if (b.textContent !== text) b.textContent = text;
    if (pressed !== undefined) b.setAttribute('aria-pressed', String(pressed));
  }

  /** The readouts' texts for state `version`, by key; `status` colours the status readout. */
  show(version: number, texts: Readonly<Record<string, string>>, status?: string): void {
    this.version = version;
    for (const [key, text] of Object.entries(texts)) {
      const dd = this.values.get(key);
      if (dd) dd.textContent = text;
    }
    const st = this.values.get('status');
    if (st && status !== undefined) st.dataset.status = status;
  }
}

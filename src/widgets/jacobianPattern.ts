/**
 * The stacked Jacobian as a picture (issue 12, item 2): one cell per entry J_ij, shaded by |J_ij|
 * (relative to the largest), blank where the entry is exactly zero, one band of rows per goal in
 * the goal's colour at the left. The blank blocks are the tree's structure: a joint that is not an
 * ancestor of an effector has a zero column in that effector's rows.
 *
 * It draws what it is given; the numbers come from the model's state. `summary` says in words
 * what the picture shows (its aria-label, and ik.display()).
 */
export interface PatternInput {
  J: Float64Array;
  rows: number;
  n: number;
  /** Row blocks in order: a goal's effector name, its rows, its colour (CSS). */
  blocks: { name: string; rows: number; color: string }[];
}

export class JacobianPattern {
  readonly element: HTMLCanvasElement;
  /** What the picture shows, in words. */
  summary = '';
  /** Entries exactly zero, last drawn. */
  zeros = 0;

  constructor() {
    this.element = document.createElement('canvas');
    this.element.className = 'j-pattern';
    this.element.setAttribute('role', 'img');
  }

  render(p: PatternInput): void {
    const { J, rows: m, n } = p;
    const band = 6,
      cell = Math.max(4, Math.min(10, Math.floor(340 / Math.max(1, n)))),
      gap = 1;
    const w = band + 2 + n * cell,
      h = m * cell + Math.max(0, p.blocks.length - 1) * 2;
    const dpr = Math.min(2, window.devicePixelRatio || 1);
    const c = this.element;
    c.width = Math.round(w * dpr);
    c.height = Math.round(h * dpr);
    c.style.width = `${w}px`;
    c.style.height = `${h}px`;
    const g = c.getContext('2d');
    let max = 0;
    for (let i = 0; i < m * n; i++) max = Math.max(max, Math.abs(J[i]));
    let zeros = 0;
    for (let i = 0; i < m * n; i++) if (J[i] === 0) zeros++;
    this.zeros = zeros;
    const blockZeros = p.blocks.map(() => 0);
    let r0 = 0;
    p.blocks.forEach((b, k) => {
      for (let j = 0; j < n; j++) {
        let allZero = true;
        for (let r = r0; r < r0 + b.rows; r++) if (J[r * n + j] !== 0) allZero = false;
        if (allZero) blockZeros[k]++;
      }
      r0 += b.rows;
    });
    this.summary = `The stacked J, ${m} × ${n}, one band of rows per goal: ${p.blocks.map((b, k) => `${b.name}, ${b.rows} rows, ${blockZeros[k]} of ${n} columns zero`).join('; ')}.`;
    c.setAttribute('aria-label', this.summary);
    if (!g) return;
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    let y = 0;
    r0 = 0;
    for (const b of p.blocks) {
      g.fillStyle = b.color;
      g.fillRect(0, y, band, b.rows * cell - gap);
      for (let r = 0; r < b.rows; r++) {
        for (let j = 0; j < n; j++) {
          const v = J[(r0 + r) * n + j];
          if (v === 0) continue;
          // shade: √(|J_ij| / max), so that small entries still read
          const t = max > 0 ? Math.sqrt(Math.abs(v) / max) : 0;
          const l = Math.round(40 + 55 * t);
          g.fillStyle = `hsl(205 70% ${l}%)`;
          g.fillRect(band + 2 + j * cell, y + r * cell, cell - gap, cell - gap);
        }
      }
      y += b.rows * cell + 2;
      r0 += b.rows;
    }
  }
}

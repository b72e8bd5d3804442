/**
 * The filter factor of damped least squares, φ(σ) = σ/(σ² + λ²), drawn against the
 * pseudoinverse's 1/σ on log–log axes, with the current σ_i as dots on both curves: below
 * σ ≈ λ, DLS bends the gain down instead of letting it blow up. λ and σ_i come from the record.
 */
const SIGMA_MIN = 1e-4, SIGMA_MAX = 10, GAIN_MIN = 1e-2, GAIN_MAX = 1e4;

export class FilterPlot {
  readonly canvas = document.createElement('canvas');
  private readonly ctx: CanvasRenderingContext2D;
  private colors = { pinv: '#e69f00', dls: '#56b4e9', axis: '#a4adba', text: '#e9edf2' };

  constructor(parent: HTMLElement) {
    this.canvas.className = 'filter-plot';
    this.canvas.setAttribute('role', 'img');
    parent.append(this.canvas);
    const ctx = this.canvas.getContext('2d');
    if (!ctx) throw new Error('FilterPlot: no 2D canvas context');
    this.ctx = ctx;
  }

  setColors(c: Partial<FilterPlot['colors']>): void {
    this.colors = { ...this.colors, ...c };
  }

  draw(sigma: ArrayLike<number>, lambda: number): void {
    const cssW = this.canvas.clientWidth || 300, cssH = 140, dpr = Math.min(window.devicePixelRatio || 1, 2);
    if (this.canvas.width !== Math.round(cssW * dpr)) {
      this.canvas.width = Math.round(cssW * dpr);
      this.canvas.height = Math.round(cssH * dpr);
      this.canvas.style.height = `${cssH}px`;
    }
    const ctx = this.ctx, W = cssW, H = cssH, L = 40, B = 22, T = 6, R = 8;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, W, H);
    const x = (s: number) => L + ((Math.log10(s) - Math.log10(SIGMA_MIN)) / (Math.log10(SIGMA_MAX) - Math.log10(SIGMA_MIN))) * (W - L - R);
    const y = (g: number) => T + (1 - (Math.log10(g) - Math.log10(GAIN_MIN)) / (Math.log10(GAIN_MAX) - Math.log10(GAIN_MIN))) * (H - T - B);
    // axes and decade ticks
    ctx.strokeStyle = this.colors.axis;
    ctx.fillStyle = this.colors.axis;
    ctx.lineWidth = 1;
    ctx.font = '10px system-ui, sans-serif';
    ctx.beginPath();
    ctx.moveTo(L, T); ctx.lineTo(L, H - B); ctx.lineTo(W - R, H - B);
    ctx.stroke();
    for (let e = -4; e <= 1; e += 1) { ctx.fillText(`1e${e}`, x(10 ** e) - 10, H - 8); }
    for (let e = -2; e <= 4; e += 2) { ctx.fillText(`1e${e}`, 4, y(10 ** e) + 3); }
    ctx.fillText('σ', W - R - 8, H - B - 4);
    // curves: 1/σ, and σ/(σ²+λ²)
    const curve = (f: (s: number) => number, color: string, dash: number[]) => {
      ctx.strokeStyle = color;
      ctx.lineWidth = 2;
      ctx.setLineDash(dash);
      ctx.beginPath();
      for (let i = 0; i <= 120; i++) {
        const s = 10 ** (Math.log10(SIGMA_MIN) + (i / 120) * (Math.log10(SIGMA_MAX) - Math.log10(SIGMA_MIN)));
        const g = Math.min(Math.max(f(s), GAIN_MIN), GAIN_MAX);
        if (i === 0) ctx.moveTo(x(s), y(g)); else ctx.lineTo(x(s), y(g));
      }
      ctx.stroke();
      ctx.setLineDash([]);
    };
    curve((s) => 1 / s, this.colors.pinv, [5, 4]);
    if (lambda > 0) curve((s) => s / (s * s + lambda * lambda), this.colors.dls, []);
    // the current σ_i on both curves
    for (let i = 0; i < sigma.length; i++) {
      const s = Math.min(Math.max(sigma[i], SIGMA_MIN), SIGMA_MAX);
      for (const [g, color] of [[1 / s, this.colors.pinv], [lambda > 0 ? s / (s * s + lambda * lambda) : 1 / s, this.colors.dls]] as const) {
        ctx.fillStyle = color;
        ctx.beginPath();
        ctx.arc(x(s), y(Math.min(Math.max(g, GAIN_MIN), GAIN_MAX)), 3.5, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    ctx.fillStyle = this.colors.text;
    ctx.fillText(`1/σ (pseudoinverse)`, L + 6, T + 10);
    ctx.fillStyle = this.colors.dls;
    ctx.fillText(lambda > 0 ? `σ/(σ²+λ²), λ = ${lambda.toPrecision(3)}` : 'λ = 0: DLS is the pseudoinverse', L + 6, T + 22);
    this.canvas.setAttribute('aria-label', `Filter factors: λ = ${lambda.toPrecision(3)}; σ = ${Array.from(sigma, (s) => s.toPrecision(3)).join(', ')}`);
  }
}

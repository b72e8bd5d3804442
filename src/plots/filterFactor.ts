/**
 * filter-factor: the DLS gain φ(σ) = σ/(σ² + λ²) against the pseudoinverse's 1/σ on log–log
 * axes, with the figure's σ_i as dots on both curves and the peak 1/(2λ) at σ = λ. (The same
 * picture as the playground's src/ui/filterPlot.ts, redrawn here with the lesson's axes, sizing
 * and colours; that class is left as it is.) The gains come from the solver's pinvGains and
 * dlsGains.
 */
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from '../widgets/lesson/types.ts';
import {
  type Box, checkFigure, dot, drawAxes, drawLegend, drawSeries, frameLoop, messagePlot, plotCanvas, plotRoot,
} from './common.ts';
import { filterFactorCurve } from './data.ts';
import { formatDecade, formatTick, logScale, logTicks } from './scales.ts';

const SIGMA_DOMAIN: [number, number] = [1e-4, 10];
const GAIN_DOMAIN: [number, number] = [1e-2, 1e4];
const SAMPLES = 161;

export function filterFactorPlot(ctx: PlotContext): LessonPlot {
  const kind = 'filter-factor';
  const chk = checkFigure(ctx, kind);
  if ('reason' in chk) return messagePlot(ctx, kind, chk.reason);
  const figure = chk.figure;
  const root = plotRoot(ctx, kind);
  const C = ctx.colors;
  const loop = frameLoop(draw);
  const pc = plotCanvas(root, {
    height: (w) => Math.min(300, Math.max(200, w * 0.5)), colors: C, onResize: () => loop.request(),
    label: 'Filter factors of the pseudoinverse and of damped least squares.',
  });
  if (!pc) { root.remove(); loop.dispose(); return messagePlot(ctx, kind, 'This browser cannot draw the filter-factor plot (no 2D canvas).'); }
  const canvas = pc;

  // the σ grid of the curves (log-spaced over the domain)
  const l0 = Math.log10(SIGMA_DOMAIN[0]), l1 = Math.log10(SIGMA_DOMAIN[1]);
  const grid = Float64Array.from({ length: SAMPLES }, (_, i) => 10 ** (l0 + (i / (SAMPLES - 1)) * (l1 - l0)));

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width, H = canvas.height;
    const box: Box = { left: 58, top: 10, right: W - 12, bottom: H - 44 };
    const x = logScale(SIGMA_DOMAIN[0], SIGMA_DOMAIN[1], box.left, box.right);
    const y = logScale(GAIN_DOMAIN[0], GAIN_DOMAIN[1], box.bottom, box.top);
    const lambda = figure.lambda();
    const sigma = Array.from(figure.state().record.sigma);
    drawAxes(g, box, C,
      { scale: x, ticks: logTicks(...SIGMA_DOMAIN), format: formatDecade, label: 'singular value σ (m/rad)' },
      { scale: y, ticks: logTicks(...GAIN_DOMAIN), format: formatDecade, label: 'gain φ (rad/m)' });
    const curve = filterFactorCurve(lambda, grid);
    const inside = (_: number, v: number) => v >= GAIN_DOMAIN[0] * 0.999 && v <= GAIN_DOMAIN[1] * 1.001;
    g.save();
    g.beginPath(); g.rect(box.left, box.top, box.right - box.left, box.bottom - box.top); g.clip();
    drawSeries(g, grid, curve.pinv, x, y, { color: C.pinv, dash: [6, 4], keep: inside });
    drawSeries(g, grid, curve.dls, x, y, { color: C.dls, keep: inside });
    if (lambda > 0 && lambda >= SIGMA_DOMAIN[0] && lambda <= SIGMA_DOMAIN[1]) {
      // σ = λ, where DLS has its peak gain 1/(2λ)
      g.strokeStyle = C.axis; g.setLineDash([2, 3]); g.lineWidth = 1;
      g.beginPath(); g.moveTo(x(lambda), box.top); g.lineTo(x(lambda), box.bottom); g.stroke(); g.setLineDash([]);
      g.fillStyle = C.text; g.textAlign = 'left'; g.textBaseline = 'bottom';
      g.fillText('σ = λ', x(lambda) + 4, box.bottom - 4);
    }
    // the figure's σ_i on both curves (clamped into the plot; σ = 0 sits at the left edge)
    const gains = filterFactorCurve(lambda, sigma);
    sigma.forEach((s, i) => {
      const px = x(Math.min(Math.max(s, SIGMA_DOMAIN[0]), SIGMA_DOMAIN[1]));
      // 1/σ → ∞ at σ = 0 sits at the top edge; a gain of 0 at the bottom edge
      const clampY = (v: number) => y(Math.min(Math.max(v, GAIN_DOMAIN[0]), GAIN_DOMAIN[1]));
      dot(g, px, clampY(s > 0 ? 1 / s : Infinity), 4, C.pinv, C.background);
      dot(g, px, clampY(gains.dls[i]), 4, C.dls, C.background);
    });
    g.restore();
    drawLegend(g, [
      { label: 'pseudoinverse 1/σ', color: C.pinv, dash: [6, 4] },
      { label: lambda > 0 ? `DLS σ/(σ² + λ²), λ = ${formatTick(lambda)}` : 'DLS with λ = 0 is the pseudoinverse', color: C.dls },
      { label: 'the figure’s σᵢ', color: C.text, marker: true },
    ], box.right - 4, box.top + 4, C, true);

    const parts = sigma.map((s, i) => {
      const p = s > 0 ? 1 / s : Infinity;
      return `σ${i + 1} = ${formatLive(s, 3)} m/rad, pseudoinverse gain ${formatLive(p, 3)}, DLS gain ${formatLive(gains.dls[i], 3)}`;
    });
    canvas.setLabel(`Filter factors, log–log: the pseudoinverse gain 1/σ and the damped gain σ/(σ² + λ²) with λ = ${formatTick(lambda)}` +
      `${lambda > 0 ? `, which peaks at 1/(2λ) = ${formatLive(1 / (2 * lambda), 3)} where σ = λ` : ''}. ${parts.join('; ')}.`);
  }

  const unsubscribe = figure.subscribe(() => loop.request());
  loop.request();
  return {
    dispose() {
      unsubscribe();
      loop.dispose();
      canvas.dispose();
      root.remove();
    },
  };
}

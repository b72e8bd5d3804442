/**
 * normal-equations: the relative error of J⁺b computed two ways, against κ(J), on log axes
 * (plotData.normalEquationsCurve): by our SVD, x = Σ v_i (u_iᵀb)/σ_i, and by the normal
 * equations of slide 35, x = Jᵀ(JJᵀ)⁻¹b (Cholesky). Two grey guides, κε and κ²ε with ε the
 * double's unit roundoff, show the slopes: the SVD loses the digits κ costs, the normal
 * equations those of κ(JJᵀ) = κ². With figure=…, the figure's κ now is marked.
 */
import type { LessonPlot, PlotContext } from './types.ts';
import {
  type Box,
  drawAxes,
  drawLegendRows,
  drawSeries,
  legendRowCount,
  messagePlot,
  plotShell,
  textLine,
} from './common.ts';
import { normalEquationsCurve } from '../model/plotData.ts';
import { formatDecade, logScale, logTicks } from './scales.ts';
import { formatLive } from '../model/lesson/liveValues.ts';

/** The double's unit roundoff, 2⁻⁵³. */
const UNIT_ROUNDOFF = 2 ** -53;
/** Errors below this are drawn at it (an exact result has no logarithm). */
const ERROR_FLOOR = 1e-17;

export function normalEquationsPlot(ctx: PlotContext): LessonPlot {
  const kind = 'normal-equations';
  const C = ctx.colors;
  const figure = ctx.figure;
  const points = normalEquationsCurve();
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(320, Math.max(230, w * 0.5)),
      label:
        'The relative error of the pseudoinverse solution against κ, by the SVD and by the normal equations.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(
      ctx,
      kind,
      'This browser cannot draw the normal-equations plot (no 2D canvas).',
    );
  const { root, canvas } = shell;
  const readout = textLine(root, 'ik-plot-readout');

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    const items = [
      { label: 'SVD: x = Σ vᵢ (uᵢᵀb)/σᵢ', color: C.dls },
      { label: 'normal equations: x = Jᵀ(JJᵀ)⁻¹b', color: C.pinv, dash: [6, 4] },
      { label: 'κε and κ²ε', color: C.axis, dash: [2, 3] },
    ];
    const rows = legendRowCount(g, items, W - 80);
    const box: Box = { left: 64, top: 10 + rows * 18, right: W - 14, bottom: H - 44 };
    const k0 = points[0].kappa,
      k1 = points[points.length - 1].kappa;
    const x = logScale(1, 10 ** Math.ceil(Math.log10(k1)), box.left, box.right);
    const y = logScale(ERROR_FLOOR, 1, box.bottom, box.top);
    drawAxes(
      g,
      box,
      C,
      {
        scale: x,
        ticks: logTicks(1, 10 ** Math.ceil(Math.log10(k1)), 10),
        format: formatDecade,
        label: 'κ(J) = σmax/σmin',
      },
      {
        scale: y,
        ticks: logTicks(ERROR_FLOOR, 1, 6),
        format: formatDecade,
        label: 'relative error of J⁺b',
      },
    );
    // the guides κε and min(1, κ²ε)
    const ks = Array.from(
      { length: 41 },
      (_, i) => 10 ** (Math.log10(k0) + (i / 40) * (Math.log10(k1) - Math.log10(k0))),
    );
    drawSeries(
      g,
      ks,
      ks.map((k) => Math.max(ERROR_FLOOR, k * UNIT_ROUNDOFF)),
      x,
      y,
      { color: C.axis, dash: [2, 3] },
    );
    drawSeries(
      g,
      ks,
      ks.map((k) => Math.min(1, k * k * UNIT_ROUNDOFF)),
      x,
      y,
      { color: C.axis, dash: [2, 3] },
    );
    const kap = points.map((p) => p.kappa);
    drawSeries(
      g,
      kap,
      points.map((p) => Math.max(ERROR_FLOOR, p.svd)),
      x,
      y,
      { color: C.dls },
    );
    drawSeries(
      g,
      kap,
      points.map((p) => Math.max(ERROR_FLOOR, p.normal)),
      x,
      y,
      { color: C.pinv, dash: [6, 4] },
    );
    drawLegendRows(g, items, box.left, 6, W - 80, C);
    // the figure's κ now, if any
    let now = '';
    if (figure) {
      const k = figure.state().record.kappa;
      if (Number.isFinite(k) && k >= 1) {
        const px = x(Math.min(k, 10 ** Math.ceil(Math.log10(k1))));
        g.save();
        g.strokeStyle = C.goal;
        g.lineWidth = 1;
        g.setLineDash([2, 3]);
        g.beginPath();
        g.moveTo(px, box.top);
        g.lineTo(px, box.bottom);
        g.stroke();
        g.restore();
        now = ` The figure’s κ is ${formatLive(k, 1)} (the dotted line): there the SVD keeps about ${Math.max(0, Math.round(-Math.log10(k * UNIT_ROUNDOFF)))} of the double’s 16 digits, the normal equations about ${Math.max(0, Math.round(-Math.log10(Math.min(1, k * k * UNIT_ROUNDOFF))))}.`;
      }
    }
    const worst = points[points.length - 1];
    readout.textContent = `J = [[1, 1], [1, 1 + δ]], two nearly parallel columns. At κ = ${formatLive(worst.kappa, 1)} the SVD’s error is ${formatLive(worst.svd, 2)}, the normal equations’ ${formatLive(worst.normal, 2)}.${now}`;
    canvas.setLabel(
      `Relative error of the pseudoinverse solution against κ, log scales. ${readout.textContent}`,
    );
  }

  return shell.finish({ source: figure });
}

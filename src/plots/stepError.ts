/**
 * step-error: at the figure's Θ and goal G, one step of size dX = α(G − E) for α in (0, 1],
 * dΘ from the figure's method (the solver's own step, with maxStep = α‖G − E‖, no joint-step
 * limit and no step rejection). Two curves against α: the linearization error
 * ‖f(Θ + dΘ) − (E + dX)‖ (true forward kinematics) and the tracking error ‖J dΘ − dX‖ (what
 * the record reports). A marker shows the α the figure itself takes (its maxStep clamp).
 */
import { resolveOptions } from '../solver/index.ts';
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import {
  type Box,
  centredText,
  checkFigure,
  drawAxes,
  drawLegend,
  drawSeries,
  messagePlot,
  plotShell,
  textLine,
} from './common.ts';
import { type StepErrorCurve, stepAlphas, stepErrorCurve } from '../model/plotData.ts';
import { formatTick, linearScale, linearTicks } from './scales.ts';
import { METHOD_NAMES } from '../model/options.ts';

export function stepErrorPlot(ctx: PlotContext): LessonPlot {
  const kind = 'step-error';
  const chk = checkFigure(ctx, kind);
  if ('reason' in chk) return messagePlot(ctx, kind, chk.reason);
  const figure = chk.figure;
  const chain = figure.chain;
  const C = ctx.colors;
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(300, Math.max(210, w * 0.5)),
      label: 'The error of one IK step against its size α.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(ctx, kind, 'This browser cannot draw the step-error plot (no 2D canvas).');
  const { root, canvas } = shell;
  const readout = textLine(root, 'ik-plot-readout');
  // fewer samples for long chains (each is one solver step)
  const alphas = stepAlphas(chain.n > 20 ? 24 : 48);

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    const box: Box = { left: 64, top: 10, right: W - 14, bottom: H - 44 };
    const s = figure.state();
    const method = figure.state().method,
      lambda = figure.state().lambda;
    // within the solver's tolerance E is at G: the solver would take no step
    const curve: StepErrorCurve | null = s.goal
      ? stepErrorCurve(
          chain,
          s.theta,
          s.goal,
          { method, lambda, safeguards: s.safeguards },
          alphas,
          s.tolerance,
        )
      : null;
    const x = linearScale(0, 1, box.left, box.right);
    let ymax = 0;
    if (curve)
      for (let i = 0; i < alphas.length; i++)
        ymax = Math.max(ymax, curve.linearization[i], curve.tracking[i]);
    if (!(ymax > 0) || !Number.isFinite(ymax)) ymax = 1e-3 * chain.scale;
    const yTicks = linearTicks(0, ymax * 1.08, 5);
    const y = linearScale(
      0,
      Math.max(yTicks[yTicks.length - 1] ?? ymax, ymax * 1.08),
      box.bottom,
      box.top,
    );
    drawAxes(
      g,
      box,
      C,
      {
        scale: x,
        ticks: linearTicks(0, 1, 5),
        format: formatTick,
        label: 'step size α (dX = α·(G − E), no unit)',
      },
      { scale: y, ticks: curve ? yTicks : [0], format: formatTick, label: 'error (m)' },
    );
    if (!curve) {
      const err = s.record.positionError;
      centredText(
        g,
        s.goal
          ? [
              'Move the goal: E is already at G',
              `(‖G − E‖ = ${formatLive(err, 3)} m), so there is no step to take.`,
            ]
          : ['Move the goal: this figure has no goal, so there is no step.'],
        (box.left + box.right) / 2,
        (box.top + box.bottom) / 2,
        C.text,
      );
      readout.textContent = '';
      canvas.setLabel(
        'Step error plot: the goal is at the end effector, so there is no step. Move the goal to see the error of one step against its size.',
      );
      return;
    }
    const xs = curve.alpha;
    const linColor = C.effector,
      trackColor = C.v;
    drawSeries(g, [0, ...xs], [0, ...curve.linearization], x, y, { color: linColor });
    drawSeries(g, [0, ...xs], [0, ...curve.tracking], x, y, { color: trackColor, dash: [6, 4] });
    // the α the figure takes: its maxStep clamp, min(1, maxStep/‖G − E‖)
    const maxStep = resolveOptions(
      chain,
      figure.config.maxStep !== undefined ? { maxStep: figure.config.maxStep } : {},
    ).maxStep;
    const own = Math.min(1, maxStep / curve.distance);
    g.save();
    g.strokeStyle = C.goal;
    g.lineWidth = 1;
    g.setLineDash([2, 3]);
    g.beginPath();
    g.moveTo(x(own), box.top);
    g.lineTo(x(own), box.bottom);
    g.stroke();
    g.fillStyle = C.text;
    g.textAlign = own > 0.8 ? 'right' : 'left';
    g.textBaseline = 'top';
    g.fillText(
      own < 1 ? `the figure’s step, α = ${formatLive(own, 2)}` : 'the figure takes the whole step',
      x(own) + (own > 0.8 ? -4 : 4),
      box.top + 2,
    );
    g.restore();
    drawLegend(
      g,
      [
        { label: 'linearization error ‖f(Θ + dΘ) − (E + dX)‖', color: linColor },
        { label: 'tracking error ‖J dΘ − dX‖', color: trackColor, dash: [6, 4] },
      ],
      box.left + 6,
      box.top + 18,
      C,
    );
    const last = xs.length - 1,
      half = Math.max(0, Math.round(xs.length / 2) - 1);
    const mName =
      METHOD_NAMES[method] + (method === 'dls' ? ` with λ = ${formatTick(lambda)}` : '');
    readout.textContent = `‖G − E‖ = ${formatLive(curve.distance, 3)} m. The whole step (α = 1): linearization error ${formatLive(curve.linearization[last], 3)} m, tracking error ${formatLive(curve.tracking[last], 3)} m.`;
    canvas.setLabel(
      `Error of one step toward the goal against its size α, ${mName}; ‖G − E‖ = ${formatLive(curve.distance, 3)} m. ` +
        `At α = 1 the linearization error is ${formatLive(curve.linearization[last], 3)} m and the tracking error ${formatLive(curve.tracking[last], 3)} m; ` +
        `at α = ${formatLive(xs[half], 2)}, ${formatLive(curve.linearization[half], 3)} m and ${formatLive(curve.tracking[half], 3)} m.`,
    );
  }

  return shell.finish({ source: figure });
}

/**
 * convergence: log ‖G − E‖ against the iteration, from the figure's start pose toward its goal
 * (the goal as it is now: drag it and the curves follow), for the pseudoinverse, DLS at the
 * figure's λ, DLS with error-scaled damping, the Jacobian transpose and CCD, each under the
 * lecture's iteration (plotData.convergenceCurves). On a log axis a quadratically convergent
 * method curves down ever more steeply (each error about the square of the last); a linearly
 * convergent one falls along a straight line (each error a fixed fraction of the last).
 */
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import {
  type Box,
  centredText,
  checkFigure,
  drawAxes,
  drawLegendRows,
  drawSeries,
  legendRowCount,
  messagePlot,
  plotShell,
  textLine,
} from './common.ts';
import {
  CONVERGENCE_FLOOR,
  type ConvergenceCurve,
  type ConvergenceMethod,
  convergenceCurves,
} from '../model/plotData.ts';
import {
  formatDecade,
  formatTick,
  linearScale,
  linearTicks,
  logScale,
  logTicks,
} from './scales.ts';
import type { PlotColors } from '../theme/palette.ts';

/** Iterations shown (CCD, the slowest, usually needs more; the plot says where it stands). */
export const CONVERGENCE_ITERATIONS = 40;

const LABELS: Record<ConvergenceMethod, string> = {
  pinv: 'pseudoinverse',
  dls: 'DLS, fixed λ',
  'dls-error-scaled': 'DLS, error-scaled λ',
  transpose: 'Jacobian transpose',
  ccd: 'CCD',
};

function style(m: ConvergenceMethod, C: PlotColors): { color: string; dash?: number[] } {
  switch (m) {
    case 'pinv':
      return { color: C.pinv, dash: [6, 4] };
    case 'dls':
      return { color: C.dls };
    case 'dls-error-scaled':
      return { color: C.dls, dash: [2, 3] };
    case 'transpose':
      return { color: C.goal };
    case 'ccd':
      return { color: C.effector, dash: [10, 3, 2, 3] };
  }
}

/** Iterations until ‖G − E‖ < 10⁻⁶ × the chain's scale, or null. */
function iterationsTo(c: ConvergenceCurve, level: number): number | null {
  const i = Array.from(c.errors).findIndex((e) => e < level);
  return i < 0 ? null : i;
}

export function convergencePlot(ctx: PlotContext): LessonPlot {
  const kind = 'convergence';
  const chk = checkFigure(ctx, kind);
  if ('reason' in chk) return messagePlot(ctx, kind, chk.reason);
  const figure = chk.figure;
  const chain = figure.chain;
  const C = ctx.colors;
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(340, Math.max(240, w * 0.55)),
      label: 'The error ‖G − E‖ against the iteration, for five methods, on a log scale.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(ctx, kind, 'This browser cannot draw the convergence plot (no 2D canvas).');
  const { root, canvas } = shell;
  const readout = textLine(root, 'ik-plot-readout');
  let cacheKey = '';
  let curves: ConvergenceCurve[] = [];

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    const s = figure.state(),
      lambda = figure.state().lambda;
    const goal = s.goal;
    const key = goal ? `${goal[0]},${goal[1]},${goal[2]},${lambda}` : '';
    if (goal && key !== cacheKey) {
      curves = convergenceCurves(chain, figure.config.theta0, goal, {
        lambda,
        maxStep: figure.config.maxStep,
        iterations: CONVERGENCE_ITERATIONS,
      });
      cacheKey = key;
    }
    const items = curves.map((c) => ({
      label:
        LABELS[c.method] +
        (c.method === 'dls'
          ? ` = ${formatTick(lambda)}`
          : c.method === 'dls-error-scaled'
            ? ` from ${formatTick(lambda)}`
            : ''),
      ...style(c.method, C),
    }));
    const rows = legendRowCount(g, items, W - 80);
    const box: Box = { left: 64, top: 10 + rows * 18, right: W - 14, bottom: H - 44 };
    const floor = CONVERGENCE_FLOOR * chain.scale;
    const x = linearScale(0, CONVERGENCE_ITERATIONS, box.left, box.right);
    const y0 = Math.log10(floor),
      y1 = Math.ceil(Math.log10(Math.max(floor * 10, ...curves.map((c) => c.errors[0]))));
    const y = logScale(10 ** Math.floor(y0), 10 ** y1, box.bottom, box.top);
    drawAxes(
      g,
      box,
      C,
      {
        scale: x,
        ticks: linearTicks(0, CONVERGENCE_ITERATIONS, 8),
        format: formatTick,
        label: 'iteration (CCD: sweep)',
      },
      {
        scale: y,
        ticks: logTicks(10 ** Math.floor(y0), 10 ** y1, 6),
        format: formatDecade,
        label: '‖G − E‖ (m)',
      },
    );
    if (!goal) {
      centredText(
        g,
        ['This figure has no goal: there is nothing to converge to.'],
        (box.left + box.right) / 2,
        (box.top + box.bottom) / 2,
        C.text,
      );
      readout.textContent = '';
      return;
    }
    const positive = (_: number, v: number) => v > 0;
    for (const c of curves) {
      const xs = Array.from(c.errors, (_, i) => i);
      // an error at the floor is drawn at the floor
      const ys = Array.from(c.errors, (e) => Math.max(e, floor));
      drawSeries(g, xs, ys, x, y, { ...style(c.method, C), keep: positive });
    }
    drawLegendRows(g, items, box.left, 6, W - 80, C);
    const level = 1e-6 * chain.scale;
    const said = curves.map((c) => {
      const k = iterationsTo(c, level);
      return `${LABELS[c.method]}: ${k === null ? `not within ${CONVERGENCE_ITERATIONS}` : `${k}`}`;
    });
    readout.textContent = `Iterations to ‖G − E‖ < ${formatLive(level, 1)} m from the figure’s start pose: ${said.join('; ')}.`;
    canvas.setLabel(
      `Convergence toward the goal of figure ${figure.id}, log scale, from its start pose. ${readout.textContent}`,
    );
  }

  return shell.finish({ source: figure });
}

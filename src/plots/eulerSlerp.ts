/**
 * euler-slerp: a half turn about the vertical, in-betweened two ways (plotData.eulerSlerpCurves):
 * by interpolating its roll, pitch and yaw, and by quaternion slerp. Two pairs of curves against
 * t: the angle turned from the first key, and how far the body's vertical axis tips over. Slerp
 * turns steadily and never tips; the naive Euler in-between tips the body on its side halfway.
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
import { eulerSlerpCurves } from '../model/plotData.ts';
import { formatTick, linearScale, linearTicks } from './scales.ts';

export function eulerSlerpPlot(ctx: PlotContext): LessonPlot {
  const kind = 'euler-slerp';
  const C = ctx.colors;
  const c = eulerSlerpCurves();
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(300, Math.max(220, w * 0.45)),
      label:
        'A half turn about the vertical, in-betweened by Euler angles and by slerp: the angle turned and the tilt of the vertical axis against t.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(
      ctx,
      kind,
      'This browser cannot draw the Euler-against-slerp plot (no 2D canvas).',
    );
  const { root, canvas } = shell;
  const half = Math.floor(c.t.length / 2);
  textLine(
    root,
    'ik-plot-readout',
    `Halfway (t = 0.5): slerp has turned ${c.slerpAngle[half].toFixed(0)}° about the vertical and the body is upright; the Euler in-between has turned ${c.eulerAngle[half].toFixed(0)}° about a tilted axis, and its vertical axis has tipped ${c.eulerTilt[half].toFixed(0)}°, onto its side.`,
  );

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    const items = [
      { label: 'slerp: angle turned', color: C.dls },
      { label: 'slerp: tilt of the vertical axis', color: C.dls, dash: [2, 3] },
      { label: 'Euler angles: angle turned', color: C.pinv },
      { label: 'Euler angles: tilt', color: C.pinv, dash: [6, 4] },
    ];
    const rows = legendRowCount(g, items, W - 80);
    const box: Box = { left: 56, top: 10 + rows * 18, right: W - 14, bottom: H - 44 };
    const x = linearScale(0, 1, box.left, box.right),
      y = linearScale(0, 180, box.bottom, box.top);
    drawAxes(
      g,
      box,
      C,
      {
        scale: x,
        ticks: linearTicks(0, 1, 5),
        format: formatTick,
        label: 't, from key A (no rotation) to key B (a half turn about the vertical)',
      },
      {
        scale: y,
        ticks: [0, 45, 90, 135, 180],
        format: (v) => `${formatTick(v)}°`,
        label: 'degrees',
      },
    );
    drawSeries(g, c.t, c.slerpAngle, x, y, { color: C.dls });
    drawSeries(g, c.t, c.slerpTilt, x, y, { color: C.dls, dash: [2, 3] });
    drawSeries(g, c.t, c.eulerAngle, x, y, { color: C.pinv });
    drawSeries(g, c.t, c.eulerTilt, x, y, { color: C.pinv, dash: [6, 4] });
    drawLegendRows(g, items, box.left, 6, W - 80, C);
  }

  return shell.finish({});
}

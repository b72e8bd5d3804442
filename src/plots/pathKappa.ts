/**
 * path-kappa: κ = σ_max/σ_min along the figure's path, as its Play plays it (figurePathPlay: the
 * figure's model, orientation goal included, one iteration per goal sample), on a log axis
 * against the distance along the path, with the hand's lag ‖G − E‖ on the right axis in mm. A
 * dot marks the sample the figure's goal is on while it plays.
 */
import { type PathPlay, figurePathPlay } from '../model/lesson/pathPlay.ts';
import { formatNumber } from '../model/format.ts';
import { pathSamples } from '../model/goalPath.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import {
  type Box,
  checkFigure,
  dot,
  drawAxes,
  drawLegend,
  drawSeries,
  messagePlot,
  plotShell,
  textLine,
  workQueue,
} from './common.ts';
import {
  formatDecade,
  formatTick,
  linearScale,
  linearTicks,
  logDomain,
  logScale,
  logTicks,
} from './scales.ts';

/** κ and the lag as the readout says them: three significant digits. */
const say = (v: number) => formatNumber(v, { digits: 3 });
/** The lag is drawn in millimetres. */
const MM = 1000;
/** A goal this close to a sample (m) is on it. */
const ON_SAMPLE = 1e-9;

export function pathKappaPlot(ctx: PlotContext): LessonPlot {
  const kind = 'path-kappa';
  const chk = checkFigure(ctx, kind, { path: true });
  if ('reason' in chk) return messagePlot(ctx, kind, chk.reason);
  const figure = chk.figure;
  const config = figure.config;
  const fresh = figure.freshModel?.bind(figure);
  if (!fresh) return messagePlot(ctx, kind, `Figure “${figure.id}” cannot play its path here.`);
  const C = ctx.colors;
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(320, Math.max(230, w * 0.5)),
      label: 'κ along the path, and the hand’s lag behind the goal.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(ctx, kind, 'This browser cannot draw κ along the path (no 2D canvas).');
  const { root, canvas, loop } = shell;
  const note = textLine(root, 'ik-plot-readout');
  const samples = pathSamples(config, figure.chain);
  // distance along the path to each sample (the samples lie on straight segments)
  const along = new Float64Array(samples.length);
  for (let k = 1; k < samples.length; k++) {
    const a = samples[k - 1],
      b = samples[k];
    along[k] = along[k - 1] + Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }
  let play: PathPlay | null = null;
  const work = workQueue(() => loop.request());
  work.push(() => {
    play = figurePathPlay(config, fresh);
  });

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    const box: Box = { left: 60, top: 12, right: W - 58, bottom: H - 44 };
    const p = play as PathPlay | null;
    const L = Math.max(along[along.length - 1], 1e-9);
    const x = linearScale(0, L, box.left, box.right);
    const [y0, y1] = logDomain(p ? Array.from(p.kappa) : [], [1, 100], 1);
    const y = logScale(y0, y1, box.bottom, box.top);
    const lag = p ? Array.from(p.positionError, (e) => e * MM) : [];
    const lagMax = Math.max(1, ...lag) * 1.1;
    const y2 = linearScale(0, lagMax, box.bottom, box.top);
    drawAxes(
      g,
      box,
      C,
      {
        scale: x,
        ticks: linearTicks(0, L, 6),
        format: formatTick,
        label: 'distance along the path (m)',
      },
      {
        scale: y,
        ticks: logTicks(y0, y1, 6),
        format: formatDecade,
        label: 'κ',
        color: C.ellipsoid,
      },
      {
        scale: y2,
        ticks: linearTicks(0, lagMax, 5),
        format: formatTick,
        label: '‖G − E‖ (mm)',
        color: C.goal,
        grid: false,
      },
    );
    if (p) {
      drawSeries(g, along, lag, x, y2, { color: C.goal, dash: [5, 4], width: 1.5 });
      drawSeries(g, along, p.kappa, x, y, { color: C.ellipsoid });
    }
    // the figure's goal on a sample (while it plays): its κ now
    const s = figure.state();
    const gl = s.goal;
    if (gl) {
      const k = samples.findIndex(
        (q) => Math.hypot(q[0] - gl[0], q[1] - gl[1], q[2] - gl[2]) < ON_SAMPLE,
      );
      if (k >= 0 && Number.isFinite(s.record.kappa)) {
        const kap = s.record.kappa;
        dot(g, x(along[k]), y(Math.min(y1, Math.max(y0, kap))), 4.5, C.effector, C.background);
        // past the axis (the solve's κ at the line's end can be): the dot sits on the edge, so
        // its value is written beside it
        if (kap > y1 || kap < y0) {
          g.save();
          g.fillStyle = C.text;
          g.textAlign = 'right';
          g.textBaseline = kap > y1 ? 'top' : 'bottom';
          g.fillText(
            `κ now ${say(kap)} ${kap > y1 ? '↑' : '↓'}`,
            x(along[k]) - 8,
            y(kap > y1 ? y1 : y0),
          );
          g.restore();
        }
      }
    }
    drawLegend(
      g,
      [
        { label: 'κ (log scale, left)', color: C.ellipsoid },
        { label: '‖G − E‖ after the iteration (right)', color: C.goal, dash: [5, 4] },
      ],
      box.left + 6,
      box.top + 4,
      C,
    );
    if (!p) {
      note.textContent = 'Playing the path…';
      return;
    }
    let peak = 0;
    for (let k = 1; k < p.kappa.length; k++) if (p.kappa[k] > p.kappa[peak]) peak = k;
    const first = p.kappa[0],
      last = p.kappa[p.kappa.length - 1];
    const lagPeak = Math.max(...lag);
    note.textContent = `${samples.length} goal samples ${say((along[1] || 0) * MM)} mm apart, one iteration each, as Play plays them: κ ${say(first)} at the start, ${say(last)} at the end, largest ${say(p.kappa[peak])} at ${say(along[peak])} m; the hand lags the goal by at most ${say(lagPeak)} mm.`;
    canvas.setLabel(
      `κ along the path of figure ${figure.id}, log scale: ${say(first)} at the start, ${say(last)} at the end, largest ${say(p.kappa[peak])} at ${say(along[peak])} m along it. The hand's lag behind the goal, at most ${say(lagPeak)} mm, on the right axis.`,
    );
  }

  return shell.finish({ source: figure, cleanup: [() => work.dispose()] });
}

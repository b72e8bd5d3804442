/**
 * path-compare: ‖dΘ‖ per iteration along the figure's path, for the pseudoinverse and for DLS
 * at the figure's λ, overlaid on a log axis (replayGoalPath from the same start on the path,
 * one iteration per goal sample, no joint-step limit). The DLS replay is cached per λ and
 * recomputed when λ changes; the replays run across animation frames within a time budget.
 */
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import {
  type Box,
  onLambdaChange,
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
import { type ReplayStats, replayMethod, replayStats } from '../model/goalPath.ts';
import { figurePathSetup } from '../model/lesson/checks.ts';
import { describeSettings } from '../model/describe.ts';
import {
  formatDecade,
  formatTick,
  linearScale,
  linearTicks,
  logDomain,
  logScale,
  logTicks,
} from './scales.ts';

const CACHE = 16;

function peakIndex(a: ArrayLike<number>): number {
  let b = 0;
  for (let i = 1; i < a.length; i++) if (a[i] > a[b]) b = i;
  return b;
}

export function pathComparePlot(ctx: PlotContext): LessonPlot {
  const kind = 'path-compare';
  const chk = checkFigure(ctx, kind, { path: true });
  if ('reason' in chk) return messagePlot(ctx, kind, chk.reason);
  const figure = chk.figure;
  const chain = figure.chain;
  const config = figure.config;
  const C = ctx.colors;
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(320, Math.max(220, w * 0.5)),
      label: '‖dΘ‖ per iteration along the path, pseudoinverse and damped least squares.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(ctx, kind, 'This browser cannot draw the path comparison (no 2D canvas).');
  const { root, canvas, loop } = shell;
  const note = textLine(root, 'ik-plot-readout');

  const getSetup = () => figurePathSetup(config);
  let ready = false;
  let pinv: ReplayStats | null = null;
  const dls = new Map<number, ReplayStats>();
  const queued = new Set<number>();
  const work = workQueue(() => loop.request());
  work.push(() => {
    pinv = replayStats(chain, getSetup(), replayMethod(config, 'pinv'));
    ready = true;
  });
  const ensure = (lambda: number) => {
    if (dls.has(lambda) || queued.has(lambda)) return;
    queued.add(lambda);
    work.push(() => {
      queued.delete(lambda);
      dls.set(lambda, replayStats(chain, getSetup(), replayMethod(config, 'dls', lambda)));
      while (dls.size > CACHE) dls.delete(dls.keys().next().value as number);
    });
  };
  let current = figure.state().lambda;
  ensure(current);

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    const box: Box = { left: 64, top: 12, right: W - 14, bottom: H - 44 };
    const d = dls.get(current) ?? null;
    const p = pinv as ReplayStats | null;
    const N = Math.max(p?.dTheta.length ?? 0, d?.dTheta.length ?? 0, 2);
    const x = linearScale(0, N - 1, box.left, box.right);
    const values = [...(p ? p.dTheta : []), ...(d ? d.dTheta : [])];
    const [y0, y1] = logDomain(values, [1e-3, 1], 2);
    const y = logScale(y0, y1, box.bottom, box.top);
    drawAxes(
      g,
      box,
      C,
      {
        scale: x,
        ticks: linearTicks(0, N - 1, 6),
        format: formatTick,
        label: 'iteration along the path (one per goal sample)',
      },
      { scale: y, ticks: logTicks(y0, y1, 6), format: formatDecade, label: '‖dΘ‖ (rad)' },
    );
    const idx = (n: number) => Array.from({ length: n }, (_, i) => i);
    // a step of exactly 0 (the goal was already reached) breaks the line
    const positive = (_: number, v: number) => v > 0;
    if (p)
      drawSeries(g, idx(p.dTheta.length), p.dTheta, x, y, {
        color: C.pinv,
        dash: [6, 4],
        keep: positive,
      });
    if (d) drawSeries(g, idx(d.dTheta.length), d.dTheta, x, y, { color: C.dls, keep: positive });
    for (const [s, color] of [
      [p, C.pinv],
      [d, C.dls],
    ] as const) {
      if (!s || !(s.peakDTheta > 0)) continue;
      const i = peakIndex(s.dTheta);
      dot(g, x(i), y(s.peakDTheta), 4, color, C.background);
    }
    drawLegend(
      g,
      [
        {
          label: p
            ? `pseudoinverse (peak ${formatLive(p.peakDTheta, 3)} rad)`
            : 'pseudoinverse (replaying…)',
          color: C.pinv,
          dash: [6, 4],
        },
        {
          label: d
            ? `DLS, λ = ${formatTick(current)} (peak ${formatLive(d.peakDTheta, 3)} rad)`
            : `DLS, λ = ${formatTick(current)} (replaying…)`,
          color: C.dls,
        },
      ],
      box.right - 4,
      box.top + 4,
      C,
      true,
    );
    const n = ready ? getSetup().samples.length : 0;
    note.textContent = n
      ? `The path replayed from the same start, one iteration per goal sample (${n} samples); ${describeSettings({ safeguards: config.safeguards })}.`
      : 'Replaying the path…';
    const say = (name: string, s: ReplayStats | null) =>
      s
        ? `${name}: peak ‖dΘ‖ ${formatLive(s.peakDTheta, 3)} rad at iteration ${peakIndex(s.dTheta)}, largest tracking error ${formatLive(s.maxTracking, 3)} m`
        : `${name}: still computing`;
    canvas.setLabel(
      `‖dΘ‖ per iteration along the path of figure ${figure.id}, log scale. ${say('Pseudoinverse', p)}; ${say(`DLS with λ = ${formatTick(current)}`, d)}.`,
    );
  }

  const follow = onLambdaChange(figure, current, (l) => {
    current = l;
    ensure(l);
    loop.request();
  });
  return shell.finish({ source: figure, onChange: follow, cleanup: [() => work.dispose()] });
}

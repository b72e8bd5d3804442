/**
 * lambda-tradeoff: for each λ (the `lambdas=` option, or DEFAULT_LAMBDAS), the figure's path
 * replayed with DLS at that fixed λ (replayGoalPath, one iteration per goal sample, from the
 * same start on the path): the peak ‖dΘ‖ (y) against the largest tracking error ‖J dΘ − dX‖ (x),
 * log–log, each point labelled by its λ, and the figure's current λ highlighted. Results are
 * cached per λ; the replays run across animation frames within a time budget, so a long chain
 * never freezes the page.
 */
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import {
  type Box,
  onLambdaChange,
  LabelPlacer,
  SMALL_FONT,
  checkFigure,
  dot,
  drawAxes,
  messagePlot,
  plotShell,
  textLine,
  workQueue,
} from './common.ts';
import { type TradeoffPoint, tradeoffPoint } from '../model/goalPath.ts';
import { figurePathSetup } from '../model/lesson/checks.ts';
import { describeSettings } from '../model/describe.ts';
import { parseLambdas } from '../model/plotData.ts';
import { formatDecade, formatSci, formatTick, logDomain, logScale, logTicks } from './scales.ts';

/** λ values beyond the option's list (from the figure's slider) kept in the cache. */
const EXTRA_CACHE = 32;
/** Decades of the tracking-error axis. */
const SPAN_DECADES = 6;

export function lambdaTradeoffPlot(ctx: PlotContext): LessonPlot {
  const kind = 'lambda-tradeoff';
  const chk = checkFigure(ctx, kind, { path: true });
  if ('reason' in chk) return messagePlot(ctx, kind, chk.reason);
  const figure = chk.figure;
  const chain = figure.chain;
  const config = figure.config;
  const lambdas = parseLambdas(ctx.options.get('lambdas'));
  const C = ctx.colors;
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(340, Math.max(230, w * 0.55)),
      label: 'The trade-off of the damping λ along the figure’s path.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(ctx, kind, 'This browser cannot draw the λ trade-off plot (no 2D canvas).');
  const { root, canvas, loop } = shell;
  const note = textLine(root, 'ik-plot-readout');

  const getSetup = () => figurePathSetup(config);
  let ready = false;
  const cache = new Map<number, TradeoffPoint>();
  const queued = new Set<number>();
  const extras: number[] = [];
  const work = workQueue(() => loop.request());
  const ensure = (lambda: number) => {
    if (cache.has(lambda) || queued.has(lambda)) return;
    queued.add(lambda);
    work.push(() => {
      queued.delete(lambda);
      cache.set(lambda, tradeoffPoint(chain, getSetup(), config, lambda));
      ready = true;
      if (!lambdas.includes(lambda)) {
        extras.push(lambda);
        while (extras.length > EXTRA_CACHE) cache.delete(extras.shift()!);
      }
    });
  };
  let current = figure.state().lambda;
  ensure(current);
  for (const l of lambdas) ensure(l);

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    const box: Box = { left: 64, top: 12, right: W - 16, bottom: H - 44 };
    const pts = lambdas.map((l) => cache.get(l)).filter((p): p is TradeoffPoint => !!p);
    const cur = cache.get(current) ?? null;
    const all = cur ? [...pts, cur] : pts;
    // at most SPAN_DECADES below the largest tracking error: λ = 0 tracks to roundoff (10⁻¹⁵),
    // which would squeeze every other point into the right edge; such points sit on the left edge
    const [xa, x1] = logDomain(
      all.map((p) => p.maxTracking),
      [1e-6, 1],
      2,
    );
    const x0 = Math.max(xa, x1 / 10 ** SPAN_DECADES);
    const [y0, y1] = logDomain(
      all.map((p) => p.peakDTheta),
      [1e-2, 10],
      1,
    );
    const x = logScale(x0, x1, box.left, box.right),
      y = logScale(y0, y1, box.bottom, box.top);
    drawAxes(
      g,
      box,
      C,
      {
        scale: x,
        ticks: logTicks(x0, x1, 7),
        format: formatDecade,
        label: 'largest tracking error ‖J dΘ − dX‖ along the path (m)',
      },
      { scale: y, ticks: logTicks(y0, y1, 6), format: formatDecade, label: 'peak ‖dΘ‖ (rad)' },
    );
    // a tracking error of exactly 0 (or below the axis) sits on the left edge
    const cx = (p: TradeoffPoint) => x(Math.min(Math.max(p.maxTracking, x0), x1));
    const cy = (p: TradeoffPoint) => y(Math.min(Math.max(p.peakDTheta, y0), y1));
    g.save();
    g.strokeStyle = C.dls;
    g.lineWidth = 1;
    g.beginPath();
    pts.forEach((p, i) => (i ? g.lineTo(cx(p), cy(p)) : g.moveTo(cx(p), cy(p))));
    g.stroke();
    g.restore();
    const labels = new LabelPlacer(g, box);
    for (const p of all) labels.point(cx(p), cy(p), p === cur ? 9 : 5);
    g.font = SMALL_FONT;
    if (cur) {
      g.strokeStyle = C.text;
      g.lineWidth = 2;
      g.beginPath();
      g.arc(cx(cur), cy(cur), 8, 0, 2 * Math.PI);
      g.stroke();
      dot(g, cx(cur), cy(cur), 5, C.dls);
      labels.label(`the figure’s λ = ${formatTick(cur.lambda)}`, cx(cur), cy(cur), C.text, 11);
    }
    for (const p of pts) {
      dot(g, cx(p), cy(p), 4, C.dls, C.background);
      const below = p.maxTracking < x0 ? ` (tracking error ${formatSci(p.maxTracking, 2)} m)` : '';
      labels.label(`λ = ${formatTick(p.lambda)}${below}`, cx(p), cy(p), C.text);
    }
    const waiting = queued.size > 0;
    g.fillStyle = C.text;
    g.textAlign = 'right';
    g.textBaseline = 'top';
    if (waiting)
      g.fillText(
        `replaying the path… ${pts.length} of ${lambdas.length}`,
        box.right - 4,
        box.top + 2,
      );
    const n = ready ? getSetup().samples.length : 0;
    note.textContent = n
      ? `Each point: the path replayed from the same start with DLS at that λ, one iteration per goal sample (${n} samples); ${describeSettings({ safeguards: config.safeguards })}.`
      : 'Replaying the path…';
    const say = (p: TradeoffPoint) =>
      `λ = ${formatTick(p.lambda)}: peak ‖dΘ‖ ${formatLive(p.peakDTheta, 3)} rad, largest tracking error ${formatLive(p.maxTracking, 3)} m`;
    canvas.setLabel(
      `Damping trade-off along the path of figure ${figure.id}, log–log: peak ‖dΘ‖ against the largest tracking error, one point per λ. ` +
        `${pts.map(say).join('; ')}.${cur ? ` The figure's λ: ${say(cur)}.` : ''}${waiting ? ' Still computing.' : ''}`,
    );
  }

  const follow = onLambdaChange(figure, current, (l) => {
    current = l;
    ensure(l);
    loop.request();
  });
  return shell.finish({ source: figure, onChange: follow, cleanup: [() => work.dispose()] });
}

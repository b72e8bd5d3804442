/**
 * sigma-theta: for a planar two-link figure, σ₁ and σ₂ of the task Jacobian (left, log axis) and
 * κ = σ₁/σ₂ (right, log axis) against θ₂ ∈ [−π, π] at the figure's θ₁ (the solver's Jacobian and
 * SVD, 401 samples, recomputed when θ₁ changes), with the pose's θ₂ as a cursor. Clicking or
 * dragging sets θ₂; with focus, ←/→ move it by 0.05 rad (Shift: 0.2 rad).
 */
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import {
  type Box,
  arrowStep,
  checkFigure,
  dot,
  drawAxes,
  drawLegend,
  drawSeries,
  messagePlot,
  plotShell,
  pointerDrag,
  textLine,
} from './common.ts';
import { type SigmaThetaCurve, sigmaThetaCurve, wrapAngle } from '../model/plotData.ts';
import { formatAngleTick, formatDecade, linearScale, logScale, logTicks } from './scales.ts';

const SAMPLES = 401;
const KAPPA_DOMAIN: [number, number] = [1, 1e4];
const SMALL = 0.05,
  BIG = 0.2;

export function sigmaThetaPlot(ctx: PlotContext): LessonPlot {
  const kind = 'sigma-theta';
  const chk = checkFigure(ctx, kind, { planar2: true });
  if ('reason' in chk) return messagePlot(ctx, kind, chk.reason);
  const figure = chk.figure;
  const chain = figure.chain;
  const C = ctx.colors;
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(320, Math.max(220, w * 0.5)),
      focusable: true,
      label: 'Singular values and condition number against θ2.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(ctx, kind, 'This browser cannot draw the σ–θ₂ plot (no 2D canvas).');
  const { root, canvas } = shell;
  const readout = textLine(root, 'ik-plot-readout');
  readout.setAttribute('aria-live', 'polite');
  let curve: SigmaThetaCurve | null = null,
    curveTheta1 = NaN;
  let box: Box = { left: 0, top: 0, right: 1, bottom: 1 };
  const xScale = () => linearScale(-Math.PI, Math.PI, box.left, box.right);

  function draw(): void {
    const s = figure.state();
    const theta1 = s.theta[0];
    if (!curve || theta1 !== curveTheta1) {
      curve = sigmaThetaCurve(chain, theta1, SAMPLES);
      curveTheta1 = theta1;
    }
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    box = { left: 62, top: 12, right: W - 62, bottom: H - 44 };
    const x = xScale();
    let smax = 0;
    for (const v of curve.sigma1) smax = Math.max(smax, v);
    const s1 = 10 ** Math.ceil(Math.log10(Math.max(smax, 1e-9) * 1.05));
    const s0 = s1 * 1e-4;
    const yS = logScale(s0, s1, box.bottom, box.top);
    const yK = logScale(KAPPA_DOMAIN[0], KAPPA_DOMAIN[1], box.bottom, box.top);
    const ticks = [-Math.PI, -Math.PI / 2, 0, Math.PI / 2, Math.PI];
    drawAxes(
      g,
      box,
      C,
      {
        scale: x,
        ticks,
        format: formatAngleTick,
        label: `θ₂ (rad), at θ₁ = ${formatLive(theta1, 2)} rad`,
      },
      {
        scale: yS,
        ticks: logTicks(s0, s1, 5),
        format: formatDecade,
        label: 'σᵢ (m/rad)',
        color: C.ellipsoid,
      },
      {
        scale: yK,
        ticks: logTicks(...KAPPA_DOMAIN, 5),
        format: formatDecade,
        label: 'κ = σ₁/σ₂ (no unit)',
        color: C.effector,
        grid: false,
      },
    );
    g.save();
    g.beginPath();
    g.rect(box.left, box.top, box.right - box.left, box.bottom - box.top);
    g.clip();
    drawSeries(g, curve.theta2, curve.sigma1, x, yS, { color: C.ellipsoid });
    drawSeries(g, curve.theta2, curve.sigma2, x, yS, { color: C.ellipsoid, dash: [6, 4] });
    // κ above the axis (and ∞) is drawn at its top edge
    drawSeries(
      g,
      curve.theta2,
      Array.from(curve.kappa, (k) => Math.min(k, KAPPA_DOMAIN[1])),
      x,
      yK,
      { color: C.effector, width: 1.5, dash: [2, 3] },
    );
    // the pose
    const t2 = wrapAngle(s.theta[1]);
    const rs = s.record.sigma;
    const sig1 = rs[0],
      sig2 = rs.length > 1 ? rs[1] : 0,
      kap = s.record.kappa;
    const cx = x(t2);
    g.strokeStyle = C.text;
    g.lineWidth = 1.5;
    g.beginPath();
    g.moveTo(cx, box.top);
    g.lineTo(cx, box.bottom);
    g.stroke();
    dot(g, cx, yS(Math.max(sig1, s0)), 4, C.ellipsoid, C.background);
    dot(g, cx, yS(Math.max(sig2, s0)), 4, C.ellipsoid, C.background);
    dot(g, cx, yK(Math.min(Math.max(kap, 1), KAPPA_DOMAIN[1])), 4, C.effector, C.background);
    g.restore();
    drawLegend(
      g,
      [
        { label: 'σ₁', color: C.ellipsoid },
        { label: 'σ₂', color: C.ellipsoid, dash: [6, 4] },
        { label: 'κ (right axis; ∞ at the top)', color: C.effector, dash: [2, 3] },
      ],
      box.left + 6,
      box.top + 4,
      C,
    );
    const text = `At θ₂ = ${formatLive(s.theta[1], 2)} rad: σ₁ = ${formatLive(sig1, 3)} m/rad, σ₂ = ${formatLive(sig2, 3)} m/rad, κ = ${formatLive(kap, 2)}.`;
    readout.textContent = text;
    canvas.setLabel(
      `σ1 and σ2 of the Jacobian (log scale, m per rad) and κ = σ1/σ2 (log scale) against θ2 from −π to π at θ1 = ${formatLive(theta1, 2)} rad. ` +
        `σ2 falls to 0 and κ grows without bound at θ2 = 0 (the straight arm) and θ2 = ±π (the folded arm). ${text} Click, or use the arrow keys, to set θ2.`,
    );
  }

  const setTheta2 = (t2: number) => {
    const th = figure.state().theta;
    const v = Math.min(Math.max(t2, -Math.PI), Math.PI);
    try {
      figure.model.setTheta([th[0], v]);
    } catch (err) {
      console.error(err);
    }
  };
  const stopDrag = pointerDrag(canvas.canvas, (cx, cy) => {
    if (cx < box.left - 8 || cx > box.right + 8 || cy < box.top || cy > box.bottom + 8) return;
    setTheta2(xScale().invert(cx));
  });
  const onKey = (e: KeyboardEvent) => {
    const d = arrowStep(e, SMALL, BIG);
    if (!d || d[0] === 0) return;
    e.preventDefault();
    const v = wrapAngle(figure.state().theta[1]) + d[0];
    setTheta2(v > Math.PI ? v - 2 * Math.PI : v < -Math.PI ? v + 2 * Math.PI : v);
  };
  canvas.canvas.addEventListener('keydown', onKey);
  return shell.finish({
    source: figure,
    cleanup: [() => stopDrag(), () => canvas.canvas.removeEventListener('keydown', onKey)],
  });
}

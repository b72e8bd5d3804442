/**
 * two-link: the lecture's arm (l₁ = 1, l₂ = 0.7, presets.planar2) in its plane, with a goal the
 * reader drags (mouse, touch, pen; arrow keys when focused: 0.02 m, Shift 0.1 m). It shows the
 * reachable annulus |l₁ − l₂| ≤ r ≤ l₁ + l₂, both analytic solutions (twoLinkIK, elbow up and
 * elbow down) drawn through the solver's forward kinematics, and their θ₁, θ₂; outside the
 * annulus, "no solution" and why. No figure.
 */
import {
  twoLinkAnnulus,
  twoLinkIK,
  type TwoLinkSolution,
  createChain,
  computeFrames,
  presets,
  PLANAR2_LENGTHS,
} from '../solver/index.ts';
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import {
  arrowStep,
  dot,
  messagePlot,
  plotShell,
  pointerDrag,
  textLine,
  SMALL_FONT,
  LABEL_FONT,
} from './common.ts';

/** The lecture's link lengths: presets.planar2's (PLANAR2_LENGTHS, one home for them). */
export const [L1, L2] = PLANAR2_LENGTHS;
const START_GOAL: [number, number] = [1.2, 0.6];
/** Half the width of the view (m). */
const VIEW = 1.95;
const SMALL = 0.02,
  BIG = 0.1;

const deg = (r: number) => `${formatLive((r * 180) / Math.PI, 1)}°`;
const describe = (s: TwoLinkSolution) =>
  `θ₁ = ${formatLive(s.theta1, 3)} rad (${deg(s.theta1)}), θ₂ = ${formatLive(s.theta2, 3)} rad (${deg(s.theta2)})`;

export function twoLinkPlot(ctx: PlotContext): LessonPlot {
  const kind = 'two-link';
  const C = ctx.colors;
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(460, Math.max(260, w * 0.7)),
      focusable: true,
      label: 'The two-link arm with its two analytic solutions.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(ctx, kind, 'This browser cannot draw the two-link plot (no 2D canvas).');
  const { root, canvas, loop } = shell;
  const lines = [
    textLine(root, 'ik-plot-readout'),
    textLine(root, 'ik-plot-readout'),
    textLine(root, 'ik-plot-readout'),
  ];
  lines[0].setAttribute('aria-live', 'polite');

  const chain = createChain(presets.planar2().spec);
  const frames = new Float64Array(16 * chain.frameCount);
  const { inner, outer } = twoLinkAnnulus(L1, L2);
  const goal: [number, number] = [...START_GOAL];
  // world (m) ↔ canvas (CSS px): uniform scale, y up, the base in the middle
  let cx = 0,
    cy = 0,
    k = 1;
  const px = (x: number) => cx + k * x,
    py = (y: number) => cy - k * y;

  /** P1 (base), P2 (elbow) and E through the solver's forward kinematics. */
  const armPoints = (t1: number, t2: number): [number, number][] => {
    computeFrames(chain, [t1, t2], frames);
    return [
      [frames[12], frames[13]],
      [frames[28], frames[29]],
      [frames[32 + 12], frames[32 + 13]],
    ];
  };

  /** Text with a halo of the background colour, readable over the axes and the annulus. */
  function haloText(
    g: CanvasRenderingContext2D,
    text: string,
    x: number,
    y: number,
    color: string,
  ): void {
    g.save();
    g.lineWidth = 3;
    g.lineJoin = 'round';
    g.strokeStyle = C.background;
    g.strokeText(text, x, y);
    g.fillStyle = color;
    g.fillText(text, x, y);
    g.restore();
  }

  function drawArm(
    g: CanvasRenderingContext2D,
    pts: [number, number][],
    color: string,
    dash: number[],
    label: string | null,
  ): void {
    g.save();
    g.strokeStyle = color;
    g.lineWidth = 5;
    g.lineCap = 'round';
    g.lineJoin = 'round';
    g.setLineDash(dash);
    g.beginPath();
    pts.forEach(([x, y], i) => (i ? g.lineTo(px(x), py(y)) : g.moveTo(px(x), py(y))));
    g.stroke();
    g.restore();
    for (const [x, y] of pts.slice(0, 2)) dot(g, px(x), py(y), 4.5, C.background, color);
    if (label) {
      const [ex, ey] = pts[1],
        [bx, by] = pts[0];
      // the label beside the elbow, away from the base
      const dx = ex - bx,
        dy = ey - by,
        len = Math.hypot(dx, dy) || 1;
      g.font = SMALL_FONT;
      g.textAlign = dx >= 0 ? 'left' : 'right';
      g.textBaseline = 'middle';
      haloText(
        g,
        label,
        px(ex) + (12 * dx) / len + (dx >= 0 ? 2 : -2),
        py(ey) - (12 * dy) / len,
        color,
      );
    }
  }

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    k = Math.min(W, H - 30) / (2 * VIEW);
    cx = W / 2;
    cy = (H - 24) / 2 + 4;
    // axes through the base, with metre ticks
    g.save();
    g.strokeStyle = C.grid;
    g.lineWidth = 1;
    g.beginPath();
    g.moveTo(px(-VIEW), py(0));
    g.lineTo(px(VIEW), py(0));
    g.moveTo(px(0), py(-VIEW));
    g.lineTo(px(0), py(VIEW));
    g.stroke();
    g.font = SMALL_FONT;
    g.fillStyle = C.text;
    g.textAlign = 'center';
    g.textBaseline = 'top';
    for (const t of [-1.5, -1, -0.5, 0.5, 1, 1.5]) {
      g.beginPath();
      g.moveTo(px(t), py(0) - 3);
      g.lineTo(px(t), py(0) + 3);
      g.moveTo(px(0) - 3, py(t));
      g.lineTo(px(0) + 3, py(t));
      g.stroke();
      g.fillText(String(t).replace('-', '−'), px(t), py(0) + 5);
      g.textAlign = 'left';
      g.textBaseline = 'middle';
      g.fillText(String(t).replace('-', '−'), px(0) + 6, py(t));
      g.textAlign = 'center';
      g.textBaseline = 'top';
    }
    g.textAlign = 'right';
    g.textBaseline = 'bottom';
    g.fillText('x (m)', px(VIEW), py(0) - 4);
    g.textAlign = 'left';
    g.textBaseline = 'top';
    g.fillText('y (m)', px(0) + 6, py(VIEW));
    g.restore();
    // the reachable annulus
    g.save();
    g.beginPath();
    g.arc(px(0), py(0), k * outer, 0, 2 * Math.PI);
    g.moveTo(px(inner), py(0));
    g.arc(px(0), py(0), k * inner, 0, 2 * Math.PI, true);
    g.globalAlpha = 0.16;
    g.fillStyle = C.ellipsoid;
    g.fill('evenodd');
    g.globalAlpha = 1;
    g.strokeStyle = C.ellipsoid;
    g.lineWidth = 1;
    g.setLineDash([4, 4]);
    g.beginPath();
    g.arc(px(0), py(0), k * outer, 0, 2 * Math.PI);
    g.stroke();
    g.beginPath();
    g.arc(px(0), py(0), k * inner, 0, 2 * Math.PI);
    g.stroke();
    g.setLineDash([]);
    g.font = SMALL_FONT;
    g.fillStyle = C.ellipsoid;
    g.textAlign = 'left';
    g.textBaseline = 'bottom';
    g.fillText(
      `r = l₁ + l₂ = ${formatLive(outer, 1)} m`,
      px(outer * Math.SQRT1_2) + 4,
      py(-outer * Math.SQRT1_2) + 14,
    );
    g.textAlign = 'right';
    g.textBaseline = 'top';
    g.fillText(
      `r = |l₁ − l₂| = ${formatLive(inner, 1)} m`,
      px(-inner * 0.5) - 2,
      py(-inner * 0.87) + 4,
    );
    g.restore();

    const [gx, gy] = goal;
    const sol = twoLinkIK(L1, L2, gx, gy);
    const r = Math.hypot(gx, gy);
    if (sol) {
      const same = sol.boundary !== null;
      drawArm(
        g,
        armPoints(sol.elbowDown.theta1, sol.elbowDown.theta2),
        C.v,
        [8, 5],
        same ? null : 'elbow down',
      );
      drawArm(
        g,
        armPoints(sol.elbowUp.theta1, sol.elbowUp.theta2),
        C.u,
        [],
        same ? 'the one solution' : 'elbow up',
      );
    } else {
      // the nearest the arm gets: straight toward the goal, or folded
      const phi = r > 0 ? Math.atan2(gy, gx) : 0;
      g.save();
      g.globalAlpha = 0.4;
      drawArm(g, armPoints(phi, r > outer ? 0 : Math.PI), C.link, [3, 4], null);
      g.restore();
    }
    dot(g, px(0), py(0), 5, C.axis);
    dot(g, px(gx), py(gy), 7, C.goal, C.background);
    g.font = SMALL_FONT;
    g.textAlign = 'left';
    g.textBaseline = 'bottom';
    haloText(g, 'G', px(gx) + 9, py(gy) - 6, C.goal);
    if (!sol) {
      g.font = LABEL_FONT;
      g.fillStyle = C.text;
      g.textAlign = 'center';
      g.textBaseline = 'top';
      g.fillText('no solution', W / 2, 6);
    }

    const where = `Goal G = (${formatLive(gx, 2)}, ${formatLive(gy, 2)}) m, r = ‖G‖ = ${formatLive(r, 3)} m`;
    if (sol) {
      lines[0].textContent =
        `${where}: inside the reachable annulus ${formatLive(inner, 1)} m ≤ r ≤ ${formatLive(outer, 1)} m` +
        `${sol.boundary === 'outer' ? ', on its outer edge: the straight arm is the one solution' : sol.boundary === 'inner' ? ', on its inner edge: the folded arm is the one solution' : ''}.`;
      lines[1].textContent = sol.boundary
        ? `The one solution: ${describe(sol.elbowUp)}${sol.theta1Free ? ' (any θ₁ works here)' : ''}.`
        : `Elbow up: ${describe(sol.elbowUp)}.`;
      lines[2].textContent = sol.boundary ? '' : `Elbow down: ${describe(sol.elbowDown)}.`;
    } else {
      lines[0].textContent = `${where}: no solution.`;
      lines[1].textContent =
        r > outer
          ? `r > l₁ + l₂ = ${formatLive(outer, 1)} m: the goal is beyond the reach of the straight arm.`
          : `r < |l₁ − l₂| = ${formatLive(inner, 1)} m: even the folded arm cannot bring the end effector this close to the base.`;
      lines[2].textContent = '';
    }
    canvas.setLabel(
      `The two-link arm, l1 = 1 m and l2 = 0.7 m, reaches the annulus from ${formatLive(inner, 1)} m to ${formatLive(outer, 1)} m around its base. ` +
        `${lines
          .map((l) => l.textContent)
          .filter(Boolean)
          .join(' ')} Drag the goal, or use the arrow keys.`,
    );
  }

  const setGoal = (x: number, y: number) => {
    const c = (v: number) => Math.min(Math.max(Number.isFinite(v) ? v : 0, -VIEW), VIEW);
    goal[0] = c(x);
    goal[1] = c(y);
    loop.request();
  };
  const stopDrag = pointerDrag(canvas.canvas, (qx, qy) => setGoal((qx - cx) / k, (cy - qy) / k));
  const onKey = (e: KeyboardEvent) => {
    const d = arrowStep(e, SMALL, BIG);
    if (!d) return;
    e.preventDefault();
    // round to the step so that repeated presses land on the boundary exactly (e.g. r = 1.7)
    const q = (v: number) => Number((Math.round(v / SMALL) * SMALL).toFixed(2));
    setGoal(q(goal[0] + d[0]), q(goal[1] + d[1]));
  };
  canvas.canvas.addEventListener('keydown', onKey);
  return shell.finish({
    cleanup: [() => stopDrag(), () => canvas.canvas.removeEventListener('keydown', onKey)],
  });
}

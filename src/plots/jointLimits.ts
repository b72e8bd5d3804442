/**
 * joint-limits: each joint's value θ_j against its range [θ_j^min, θ_j^max] (the URDF's or the
 * preset's limits), one row per joint on a common axis in degrees (metres for a sliding joint),
 * following the figure. A joint within AT_LIMIT of a limit, or past it, is marked: the solver
 * holds a joint there (its column of J drops out), and a self-motion (which applies no limits)
 * that carries one past it has left the arm's range.
 */
import { JOINT_PRISMATIC } from '../solver/index.ts';
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import { type Box, checkFigure, drawAxes, messagePlot, plotShell, textLine } from './common.ts';
import { formatTick, linearScale, linearTicks } from './scales.ts';

/** A hinge this close to a limit (rad, 0.5°) is at it; a slide, 1 mm. */
const AT_LIMIT_RAD = (0.5 * Math.PI) / 180;
const AT_LIMIT_M = 1e-3;
/** A joint without limits is drawn over ±180° (± the chain's scale for a slide). */
const NO_LIMIT_DEG = 180;
const ROW = 24;
/** The width (CSS px) right of the bars for each joint's value and its mark. */
const VALUE_WIDTH = 128;

export function jointLimitsPlot(ctx: PlotContext): LessonPlot {
  const kind = 'joint-limits';
  const chk = checkFigure(ctx, kind);
  if ('reason' in chk) return messagePlot(ctx, kind, chk.reason);
  const figure = chk.figure;
  const chain = figure.chain;
  const n = chain.n;
  const C = ctx.colors;
  const sliding = (j: number) => chain.coordinateTypes[j] === JOINT_PRISMATIC;
  // display units: degrees for a hinge, metres for a slide
  const unit = (j: number, v: number) => (sliding(j) ? v : (v * 180) / Math.PI);
  const lo = (j: number) =>
    Number.isFinite(chain.lower[j])
      ? unit(j, chain.lower[j])
      : sliding(j)
        ? -chain.scale
        : -NO_LIMIT_DEG;
  const hi = (j: number) =>
    Number.isFinite(chain.upper[j])
      ? unit(j, chain.upper[j])
      : sliding(j)
        ? chain.scale
        : NO_LIMIT_DEG;
  const hinges = Array.from({ length: n }, (_, j) => j).filter((j) => !sliding(j));
  const d0 = Math.min(...hinges.map(lo), 0),
    d1 = Math.max(...hinges.map(hi), 0);
  const shell = plotShell(
    ctx,
    kind,
    {
      height: () => 56 + n * ROW,
      label: 'Each joint’s value against its limits.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(ctx, kind, 'This browser cannot draw the joint limits (no 2D canvas).');
  const { root, canvas, loop } = shell;
  const note = textLine(root, 'ik-plot-readout');

  /** 'at' within AT_LIMIT of a limit, 'past' beyond it, '' inside. */
  function where(j: number, t: number): '' | 'at' | 'past' {
    const tol = sliding(j) ? AT_LIMIT_M : AT_LIMIT_RAD;
    if (t < chain.lower[j] || t > chain.upper[j]) return 'past';
    return t - chain.lower[j] < tol || chain.upper[j] - t < tol ? 'at' : '';
  }

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width;
    // room on the right for the longest readout, "−180.0° past limit"
    const box: Box = { left: 44, top: 8, right: W - VALUE_WIDTH, bottom: 8 + n * ROW };
    const x = linearScale(d0, d1, box.left, box.right);
    const row = linearScale(0, n, box.top, box.bottom);
    drawAxes(
      g,
      box,
      C,
      { scale: x, ticks: linearTicks(d0, d1, 7), format: formatTick, label: 'joint value (°)' },
      { scale: row, ticks: [], format: () => '', label: '', grid: false },
    );
    const theta = figure.state().theta;
    const said: string[] = [];
    let flagged = 0;
    g.save();
    g.font = '12px system-ui, sans-serif';
    g.textBaseline = 'middle';
    for (let j = 0; j < n; j++) {
      const cy = (row(j) + row(j + 1)) / 2;
      const a = lo(j),
        b = hi(j),
        v = unit(j, theta[j]);
      const w = where(j, theta[j]);
      if (w) flagged++;
      // the range, as a bar (a hinge without limits: a thin line)
      const limited = Number.isFinite(chain.lower[j]) || Number.isFinite(chain.upper[j]);
      g.fillStyle = C.grid;
      const s = sliding(j) ? linearScale(a, b, x(d0), x(d1)) : x;
      g.fillRect(s(a), cy - (limited ? 6 : 1), s(b) - s(a), limited ? 12 : 2);
      g.strokeStyle = C.axis;
      g.lineWidth = 1;
      if (limited) g.strokeRect(s(a) + 0.5, cy - 6 + 0.5, s(b) - s(a) - 1, 11);
      // the value: a tick, in the goal's colour at or past a limit
      const px = Math.min(box.right, Math.max(box.left, s(v)));
      g.strokeStyle = w ? C.goal : C.link;
      g.lineWidth = 3;
      g.beginPath();
      g.moveTo(px, cy - 9);
      g.lineTo(px, cy + 9);
      g.stroke();
      g.fillStyle = C.text;
      g.textAlign = 'right';
      g.fillText(`θ${j + 1}`, box.left - 6, cy);
      g.textAlign = 'left';
      g.fillStyle = w ? C.goal : C.text;
      const shown = sliding(j) ? `${formatLive(v, 3)} m` : `${formatLive(v, 1)}°`;
      g.fillText(
        `${shown}${w === 'at' ? ' at limit' : w === 'past' ? ' past limit' : ''}`,
        box.right + 6,
        cy,
      );
      said.push(
        `θ${j + 1} ${shown}${limited ? ` in ${sliding(j) ? `${formatLive(a, 3)} to ${formatLive(b, 3)} m` : `${formatLive(a, 1)}° to ${formatLive(b, 1)}°`}` : ', no limits'}${w === 'at' ? ', at its limit' : w === 'past' ? ', past its limit' : ''}`,
      );
    }
    g.restore();
    note.textContent =
      flagged === 0
        ? 'Every joint is inside its range (grey bars: the limits).'
        : `${flagged} ${flagged === 1 ? 'joint is' : 'joints are'} at or past a limit (marked), within 0.5° of it or beyond.`;
    canvas.setLabel(`The joints of figure ${figure.id} against their limits: ${said.join('; ')}.`);
  }

  return shell.finish({ source: figure, onChange: () => loop.request() });
}

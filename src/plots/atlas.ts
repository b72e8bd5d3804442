/**
 * atlas: the θ₁–θ₂ plane of a planar two-link arm coloured by log₁₀ κ of its 2×2 task
 * Jacobian (the solver's Jacobian, SVD and conditionNumber on a 161×161 grid, computed once per
 * chain into an image), with a colour bar and the figure's pose as a cursor. Clicking or
 * dragging sets the pose; with focus, the arrow keys move it by 0.05 rad (Shift: 0.2 rad):
 * ←/→ θ₁, ↑/↓ θ₂.
 *
 * The colour map is viridis (perceptually uniform, readable with every common colour-vision
 * deficiency and in grey scale): the one colour source besides ctx.colors, because it encodes
 * data, not a part of the scene. κ ≥ 10³, and κ = ∞, take its last colour.
 */
import type { Chain } from '../solver/index.ts';
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import {
  type Box,
  arrowStep,
  checkFigure,
  drawAxes,
  messagePlot,
  plotShell,
  pointerDrag,
  textLine,
} from './common.ts';
import { type AtlasGrid, atlasGrid, wrapAngle } from '../model/plotData.ts';
import { formatAngleTick, linearScale } from './scales.ts';

/** Cells per axis: odd, so that a row of cell centres lies on θ₂ = 0 (the straight arm, κ = ∞). */
export const ATLAS_SIZE = 161;
/** log₁₀ κ from 0 (κ = 1) to 3 (κ = 1000 and above, and ∞). */
const LOG_MAX = 3;
const SMALL = 0.05,
  BIG = 0.2;

/** viridis at t = 0, 0.1, …, 1 (matplotlib's table, sampled). */
const VIRIDIS: readonly (readonly [number, number, number])[] = [
  [68, 1, 84],
  [72, 36, 117],
  [65, 68, 135],
  [53, 95, 141],
  [42, 120, 142],
  [33, 145, 140],
  [34, 168, 132],
  [68, 191, 112],
  [122, 209, 81],
  [189, 223, 38],
  [253, 231, 37],
];

/** The colour for t ∈ [0, 1] (clamped; NaN → 0). */
export function viridis(t: number): [number, number, number] {
  const u = Number.isNaN(t) ? 0 : Math.min(Math.max(t, 0), 1) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(u), VIRIDIS.length - 2),
    f = u - i;
  const a = VIRIDIS[i],
    b = VIRIDIS[i + 1];
  return [
    Math.round(a[0] + f * (b[0] - a[0])),
    Math.round(a[1] + f * (b[1] - a[1])),
    Math.round(a[2] + f * (b[2] - a[2])),
  ];
}

const grids = new WeakMap<Chain, { grid: AtlasGrid; image: HTMLCanvasElement | null }>();

/** The grid and its image for a chain, computed once. */
function atlasFor(chain: Chain): { grid: AtlasGrid; image: HTMLCanvasElement | null } {
  let a = grids.get(chain);
  if (!a) {
    const grid = atlasGrid(chain, ATLAS_SIZE);
    const N = grid.size;
    const image = document.createElement('canvas');
    image.width = N;
    image.height = N;
    const ig = image.getContext('2d');
    if (ig) {
      const data = ig.createImageData(N, N);
      for (let r = 0; r < N; r++) {
        const j = N - 1 - r; // image row 0 is the top: the largest θ₂
        for (let i = 0; i < N; i++) {
          const [R, G, B] = viridis(grid.logKappa[j * N + i] / LOG_MAX);
          const o = 4 * (r * N + i);
          data.data[o] = R;
          data.data[o + 1] = G;
          data.data[o + 2] = B;
          data.data[o + 3] = 255;
        }
      }
      ig.putImageData(data, 0, 0);
    }
    a = { grid, image: ig ? image : null };
    grids.set(chain, a);
  }
  return a;
}

export function atlasPlot(ctx: PlotContext): LessonPlot {
  const kind = 'atlas';
  const chk = checkFigure(ctx, kind, { planar2: true });
  if ('reason' in chk) return messagePlot(ctx, kind, chk.reason);
  const figure = chk.figure;
  const C = ctx.colors;
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(440, Math.max(260, w * 0.62)),
      focusable: true,
      label: 'Condition number atlas of the two-link arm over θ1 and θ2.',
    },
    draw,
  );
  if (!shell) return messagePlot(ctx, kind, 'This browser cannot draw the atlas (no 2D canvas).');
  const { root, canvas } = shell;
  const readout = textLine(root, 'ik-plot-readout');
  readout.setAttribute('aria-live', 'polite');
  let box: Box = { left: 0, top: 0, right: 1, bottom: 1 };

  const scales = () => ({
    x: linearScale(-Math.PI, Math.PI, box.left, box.right),
    y: linearScale(-Math.PI, Math.PI, box.bottom, box.top),
  });

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    const side = Math.max(80, Math.min(H - 58, W - 60 - 96));
    box = { left: 60, top: 12, right: 60 + side, bottom: 12 + side };
    const { x, y } = scales();
    const { grid, image } = atlasFor(figure.chain);
    if (image) {
      g.imageSmoothingEnabled = false;
      g.drawImage(image, box.left, box.top, side, side);
    }
    const ticks = [-Math.PI, -Math.PI / 2, 0, Math.PI / 2, Math.PI];
    drawAxes(
      g,
      box,
      C,
      { scale: x, ticks, format: formatAngleTick, label: 'θ₁ (rad)', grid: false },
      { scale: y, ticks, format: formatAngleTick, label: 'θ₂ (rad)', grid: false },
    );

    // colour bar: κ from 1 to ≥ 10³ (and ∞)
    const bx = box.right + 16,
      bw = 14;
    for (let p = 0; p < side; p++) {
      const [R, G, B] = viridis(1 - p / side);
      g.fillStyle = `rgb(${R}, ${G}, ${B})`;
      g.fillRect(bx, box.top + p, bw, 1.5);
    }
    g.strokeStyle = C.axis;
    g.lineWidth = 1;
    g.strokeRect(bx + 0.5, box.top + 0.5, bw, side);
    g.fillStyle = C.text;
    g.textAlign = 'left';
    g.textBaseline = 'middle';
    const barLabels: [number, string][] = [
      [0, 'κ = 1'],
      [1, '10'],
      [2, '100'],
      [3, '≥ 10³, ∞'],
    ];
    for (const [l, text] of barLabels) {
      const py = box.top + side * (1 - l / LOG_MAX);
      g.beginPath();
      g.moveTo(bx + bw, py);
      g.lineTo(bx + bw + 4, py);
      g.stroke();
      g.fillText(text, bx + bw + 6, Math.min(Math.max(py, box.top + 6), box.bottom - 6));
    }

    // the pose
    const s = figure.state();
    const t1 = wrapAngle(s.theta[0]),
      t2 = wrapAngle(s.theta[1]);
    const px = x(t1),
      py = y(t2);
    g.save();
    g.beginPath();
    g.rect(box.left, box.top, side, side);
    g.clip();
    for (const [color, width] of [
      [C.background, 4],
      [C.text, 1.5],
    ] as const) {
      g.strokeStyle = color;
      g.lineWidth = width;
      g.beginPath();
      g.moveTo(px - 14, py);
      g.lineTo(px - 5, py);
      g.moveTo(px + 5, py);
      g.lineTo(px + 14, py);
      g.moveTo(px, py - 14);
      g.lineTo(px, py - 5);
      g.moveTo(px, py + 5);
      g.lineTo(px, py + 14);
      g.stroke();
      g.beginPath();
      g.arc(px, py, 5, 0, 2 * Math.PI);
      g.stroke();
    }
    g.restore();

    const kappa = s.record.kappa;
    const kText = formatLive(kappa, 2);
    const pose = `θ₁ = ${formatLive(s.theta[0], 2)} rad, θ₂ = ${formatLive(s.theta[1], 2)} rad`;
    readout.textContent = `Pose ${pose}: κ = ${kText}${kappa === Infinity ? ' (singular)' : ''}.`;
    canvas.setLabel(
      `Atlas of the condition number κ over θ1 and θ2 from −π to π, coloured by log10 κ from 1 to 1000 or more ` +
        `(smallest κ on the grid ${formatLive(10 ** grid.min, 3)}). κ grows without bound toward θ2 = 0 (the straight arm) and θ2 = ±π ` +
        `(the folded arm), and does not change with θ1. The pose is at θ1 = ${formatLive(s.theta[0], 2)} rad, θ2 = ${formatLive(s.theta[1], 2)} rad, ` +
        `where κ = ${kText}. Click, or use the arrow keys, to move the pose.`,
    );
  }

  const setPose = (t1: number, t2: number) => {
    const c = (v: number) => Math.min(Math.max(v, -Math.PI), Math.PI);
    try {
      figure.model.setTheta([c(t1), c(t2)]);
    } catch (err) {
      console.error(err);
    }
  };
  const stopDrag = pointerDrag(canvas.canvas, (cx, cy) => {
    if (cx < box.left - 8 || cx > box.right + 8 || cy < box.top - 8 || cy > box.bottom + 8) return;
    const { x, y } = scales();
    setPose(x.invert(cx), y.invert(cy));
  });
  const onKey = (e: KeyboardEvent) => {
    const d = arrowStep(e, SMALL, BIG);
    if (!d) return;
    e.preventDefault();
    const th = figure.state().theta;
    // wrap so that the cursor moves across the edge instead of stopping there
    const w = (v: number) => (v > Math.PI ? v - 2 * Math.PI : v < -Math.PI ? v + 2 * Math.PI : v);
    try {
      figure.model.setTheta([w(wrapAngle(th[0]) + d[0]), w(wrapAngle(th[1]) + d[1])]);
    } catch (err) {
      console.error(err);
    }
  };
  canvas.canvas.addEventListener('keydown', onKey);
  return shell.finish({
    source: figure,
    cleanup: [() => stopDrag(), () => canvas.canvas.removeEventListener('keydown', onKey)],
  });
}

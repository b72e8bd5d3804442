/**
 * priority: the task-priority solve (IKSolver.setGoals with `priority`, as the character page's
 * Pins first runs it) on planar3 (l₁, l₂, l₃ = 1, 0.8, 0.5) built as a tree with two effectors:
 * the hand E₁ at the tip and the wrist E₂ at the end of link 2. The hand's goal G₁ is fixed; the
 * reader moves the wrist's goal G₂ (drag in the canvas; arrow keys when it is focused: 0.02 m,
 * Shift 0.1 m).
 * Each change solves twice from planar3's home pose:
 *   one level:  both goals at priority 1, equal weights: J = [J₁; J₂], dX = [dX₁; dX₂] stacked;
 *   hand first: G₁ at priority 1, G₂ at priority 2: dΘ = J₁⁺dX₁ + (J₂P₁)⁺(dX₂ − J₂J₁⁺dX₁),
 *               P₁ = I − J₁⁺J₁ (the solver's prioritySolve, with its damping and cut-off).
 * It draws both arms, both goals, the wrist's reach l₁ + l₂ and the circle ‖E₂ − G₁‖ = l₃ (where
 * the wrist is whenever the hand is on G₁), and reads ‖G₁ − E₁‖ and ‖G₂ − E₂‖ of each solve
 * under the canvas. No figure.
 */
import {
  IKSolver,
  type IKOptions,
  type ChainSpec,
  type Vec3,
  createChain,
  computeFrames,
  presets,
} from '../solver/index.ts';
import { formatLive } from '../model/lesson/liveValues.ts';
import type { LessonPlot, PlotContext } from './types.ts';
import {
  arrowStep,
  dot,
  drawLegendRows,
  legendRowCount,
  legendRowHeight,
  messagePlot,
  plotShell,
  pointerDrag,
  textLine,
  type LegendItem,
  SMALL_FONT,
} from './common.ts';

/** planar3's link lengths l₁, l₂, l₃ (m). */
export const PRIORITY_LENGTHS: readonly [number, number, number] = [1, 0.8, 0.5];
/** The hand's goal G₁ (m), fixed. */
export const PRIORITY_G1: readonly [number, number] = [1.2, 1.1];
/** The wrist's goal G₂ at the start (m), on the keyboard's 0.02 m grid. */
export const PRIORITY_G2_START: readonly [number, number] = [0.4, 0.8];
/**
 * The solver's options for both solves: no restarts (so that each result is the one iteration
 * from the home pose, a function of G₂ alone) and λ = 1 (the defaults otherwise: DLS with
 * error-scaled damping, maxStep = the chain's scale s = 3.1 m, its link lengths with the wrist's
 * 0.8 m branch counted). With the default λ = 0.05·s = 0.155, a far G₂ makes the wrist's level
 * overshoot its best point and circle it (its Gauss–Newton step ignores the curvature of the
 * wrist's large residual), and those circling steps of up to 0.1 rad
 * move the hand at second order: on a 0.3 m grid of G₂ over [−1.8, 2.3]², 112 of 196 positions
 * left the hand 10⁻⁶ to 2.7·10⁻³ m off G₁. With λ = 1, none of 1 764 (a 0.1 m grid) leaves it more
 * than 2·10⁻⁹ m off, and the wrist ends within 10⁻⁸ m of the best it can do
 * (tests/lessons/priority.test.ts checks a grid). A smaller maxStep (0.25 m with λ = 0.3) met the
 * hand as well but changes the one-level solve: its clamped errors balance, not its errors.
 */
export const PRIORITY_SOLVE_OPTIONS: Readonly<IKOptions> = Object.freeze({
  restarts: 0,
  lambda: 1,
});
/** Half the width of the view (m). */
const VIEW = 2.4;
const SMALL = 0.02,
  BIG = 0.1;
const HAND = 'hand',
  WRIST = 'wrist';

/** planar3 as a tree: three hinges about z, the hand at the tip, the wrist at the end of link 2. */
export function priorityArmSpec(): ChainSpec {
  const [l1, l2, l3] = PRIORITY_LENGTHS;
  const z: Vec3 = [0, 0, 1];
  return {
    name: 'planar3 with a wrist',
    joints: [
      { name: 'θ1', axis: z },
      { name: 'θ2', axis: z, origin: { xyz: [l1, 0, 0] } },
      { name: 'θ3', axis: z, origin: { xyz: [l2, 0, 0] } },
    ],
    effectors: [
      { name: HAND, parent: 2, origin: { xyz: [l3, 0, 0] } },
      { name: WRIST, parent: 1, origin: { xyz: [l2, 0, 0] } },
    ],
  };
}

export interface PrioritySolve {
  theta: number[];
  /** The base P₁, the elbow P₂, the wrist E₂ = P₃ and the hand E₁, in the plane. */
  points: [number, number][];
  /** ‖G₁ − E₁‖ and ‖G₂ − E₂‖ (m). */
  handError: number;
  wristError: number;
  status: string;
}

/** One solve from planar3's home pose: hand first (`levels`), or both goals at one level. */
export function solvePriorityArm(
  chain: ReturnType<typeof createChain>,
  g2: readonly [number, number],
  levels: boolean,
): PrioritySolve {
  const solver = new IKSolver(chain, presets.planar3().home, PRIORITY_SOLVE_OPTIONS).setGoals([
    { effector: HAND, position: [PRIORITY_G1[0], PRIORITY_G1[1], 0], priority: 1 },
    { effector: WRIST, position: [g2[0], g2[1], 0], priority: levels ? 2 : 1 },
  ]);
  const r = solver.solve();
  const frames = computeFrames(chain, r.theta, new Float64Array(16 * chain.frameCount));
  const at = (f: number): [number, number] => [frames[16 * f + 12], frames[16 * f + 13]];
  const n = chain.jointCount;
  const hand = at(n),
    wrist = at(n + 1);
  return {
    theta: Array.from(r.theta),
    points: [at(0), at(1), wrist, hand],
    handError: Math.hypot(hand[0] - PRIORITY_G1[0], hand[1] - PRIORITY_G1[1]),
    wristError: Math.hypot(wrist[0] - g2[0], wrist[1] - g2[1]),
    status: r.status,
  };
}

const m = (v: number) => formatLive(v, 3);

export function priorityPlot(ctx: PlotContext): LessonPlot {
  const kind = 'priority';
  const C = ctx.colors;
  const shell = plotShell(
    ctx,
    kind,
    {
      height: (w) => Math.min(500, Math.max(300, w * 0.8)),
      focusable: true,
      label: 'A three-link arm solved with one priority level and with the hand first.',
    },
    draw,
  );
  if (!shell)
    return messagePlot(ctx, kind, 'This browser cannot draw the priority plot (no 2D canvas).');
  const { root, canvas, loop } = shell;
  const lines = [
    textLine(root, 'ik-plot-readout'),
    textLine(root, 'ik-plot-readout'),
    textLine(root, 'ik-plot-readout'),
  ];
  lines[0].setAttribute('aria-live', 'polite');

  const chain = createChain(priorityArmSpec());
  const g2: [number, number] = [...PRIORITY_G2_START];
  let solved: { key: string; prior: PrioritySolve; flat: PrioritySolve } | null = null;
  const solves = () => {
    const key = `${g2[0]},${g2[1]}`;
    if (solved?.key !== key)
      solved = {
        key,
        prior: solvePriorityArm(chain, g2, true),
        flat: solvePriorityArm(chain, g2, false),
      };
    return solved;
  };

  // world (m) ↔ canvas (CSS px): uniform scale, y up
  let cx = 0,
    cy = 0,
    k = 1;
  const px = (x: number) => cx + k * x,
    py = (y: number) => cy - k * y;

  const legend: LegendItem[] = [
    { label: 'hand first: G₁ at priority 1, G₂ at 2', color: C.u },
    { label: 'one level: both goals stacked', color: C.v, dash: [8, 5] },
    { label: 'the wrist’s circle when the hand is on G₁', color: C.ellipsoid, dash: [4, 4] },
    { label: 'the wrist’s reach, ‖E₂‖ ≤ l₁ + l₂', color: C.axis, dash: [2, 4] },
  ];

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
  ) {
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
    // the joints P₁, P₂, the wrist E₂ (a joint too: P₃), and the hand E₁
    for (const [x, y] of pts.slice(0, 3)) dot(g, px(x), py(y), 4.5, C.background, color);
    dot(g, px(pts[3][0]), py(pts[3][1]), 4.5, color);
  }

  function draw(): void {
    const g = canvas.begin();
    const W = canvas.width,
      H = canvas.height;
    const rows = legendRowCount(g, legend, W - 12);
    const top = 6 + rows * legendRowHeight() + 4;
    k = Math.min(W, H - top - 6) / (2 * VIEW);
    cx = W / 2;
    cy = top + (H - top) / 2;
    drawLegendRows(g, legend, 6, 6, W - 12, C);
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
    for (const t of [-2, -1, 1, 2]) {
      const label = String(t).replace('-', '−');
      g.beginPath();
      g.moveTo(px(t), py(0) - 3);
      g.lineTo(px(t), py(0) + 3);
      g.moveTo(px(0) - 3, py(t));
      g.lineTo(px(0) + 3, py(t));
      g.stroke();
      g.textAlign = 'center';
      g.textBaseline = 'top';
      g.fillText(label, px(t), py(0) + 5);
      g.textAlign = 'left';
      g.textBaseline = 'middle';
      g.fillText(label, px(0) + 6, py(t));
    }
    g.textAlign = 'right';
    g.textBaseline = 'bottom';
    g.fillText('x (m)', px(VIEW), py(0) - 4);
    g.textAlign = 'left';
    g.textBaseline = 'top';
    g.fillText('y (m)', px(0) + 6, py(VIEW));
    g.restore();

    const [l1, l2, l3] = PRIORITY_LENGTHS;
    // the circle ‖E₂ − G₁‖ = l₃, and the wrist's reach ‖E₂‖ ≤ l₁ + l₂ (dotted)
    g.save();
    g.strokeStyle = C.ellipsoid;
    g.lineWidth = 1.5;
    g.setLineDash([4, 4]);
    g.beginPath();
    g.arc(px(PRIORITY_G1[0]), py(PRIORITY_G1[1]), k * l3, 0, 2 * Math.PI);
    g.stroke();
    g.strokeStyle = C.axis;
    g.lineWidth = 1;
    g.setLineDash([2, 4]);
    g.beginPath();
    g.arc(px(0), py(0), k * (l1 + l2), 0, 2 * Math.PI);
    g.stroke();
    g.restore();

    const { prior, flat } = solves();
    drawArm(g, flat.points, C.v, [8, 5]);
    drawArm(g, prior.points, C.u, []);
    dot(g, px(0), py(0), 5, C.axis);
    // the goals: G₁ filled, G₂ a ring (the one that moves)
    dot(g, px(PRIORITY_G1[0]), py(PRIORITY_G1[1]), 6, C.goal);
    dot(g, px(g2[0]), py(g2[1]), 7, C.background, C.goal);
    g.font = SMALL_FONT;
    g.textAlign = 'left';
    g.textBaseline = 'bottom';
    haloText(g, 'G₁ (hand)', px(PRIORITY_G1[0]) + 9, py(PRIORITY_G1[1]) - 6, C.goal);
    haloText(g, 'G₂ (wrist)', px(g2[0]) + 9, py(g2[1]) - 6, C.goal);

    const d = Math.hypot(g2[0] - PRIORITY_G1[0], g2[1] - PRIORITY_G1[1]);
    lines[0].textContent = `G₂ = (${formatLive(g2[0], 2)}, ${formatLive(g2[1], 2)}) m, ‖G₂ − G₁‖ = ${m(d)} m (G₁ = (${formatLive(PRIORITY_G1[0], 1)}, ${formatLive(PRIORITY_G1[1], 1)}) m).`;
    lines[1].textContent = `Hand first: ‖G₁ − E₁‖ = ${m(prior.handError)} m, ‖G₂ − E₂‖ = ${m(prior.wristError)} m.`;
    lines[2].textContent = `One level: ‖G₁ − E₁‖ = ${m(flat.handError)} m, ‖G₂ − E₂‖ = ${m(flat.wristError)} m.`;
    canvas.setLabel(
      `A three-link arm, links 1, 0.8 and 0.5 m, with the hand's goal G1 and the wrist's goal G2, solved twice: with the hand first (solid) and with both goals at one level (dashed). ` +
        `${lines.map((l) => l.textContent).join(' ')} Drag G2, or use the arrow keys.`,
    );
  }

  const setGoal = (x: number, y: number) => {
    const c = (v: number) => Math.min(Math.max(Number.isFinite(v) ? v : 0, -VIEW), VIEW);
    g2[0] = c(x);
    g2[1] = c(y);
    loop.request();
  };
  const stopDrag = pointerDrag(canvas.canvas, (qx, qy) => setGoal((qx - cx) / k, (cy - qy) / k));
  const onKey = (e: KeyboardEvent) => {
    const step = arrowStep(e, SMALL, BIG);
    if (!step) return;
    e.preventDefault();
    // round to the small step, so that presses from the start land on the 0.02 m grid exactly
    const q = (v: number) => Number((Math.round(v / SMALL) * SMALL).toFixed(2));
    setGoal(q(g2[0] + step[0]), q(g2[1] + step[1]));
  };
  canvas.canvas.addEventListener('keydown', onKey);
  return shell.finish({
    cleanup: [() => stopDrag(), () => canvas.canvas.removeEventListener('keydown', onKey)],
  });
}

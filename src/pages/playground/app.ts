/**
 * The playground: drag a goal, watch the chain reach for it, with the lecture's quantities live.
 * Data flows one way: a pointer or key moves the goal, the page hands it to the IKSolver, and
 * the scene and the panel read the IterationRecord that step() returns.
 * Loaded by playground.ts once WebGL is known to be there; it starts when imported.
 */
import GUI from 'lil-gui';
import { AxesHelper, Matrix4, type Object3D, Vector3 } from 'three';
import type { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import {
  type Chain, ChainSpecError, inPlane, IKSolver, type IKMethod, IK_METHODS, type IterationRecord, PRESET_NAMES, type PresetName,
  type Vec3, computeFrames, createChain, forwardKinematics, parseChainJSON, presets, replayGoalPath, replayToCSV,
  replayToJSON, toChainSpec,
} from '../../solver/index.ts';
import { Stage } from '../../scene/stage.ts';
import { ArmView } from '../../scene/armView.ts';
import { GoalDrag } from '../../scene/goalDrag.ts';
import { FrameAxes } from '../../scene/overlays.ts';
import { DARK_THEME, PROJECTOR_THEME } from '../../theme/palette.ts';
import { DiagnosticsPanel, fmt } from '../../widgets/diagnostics.ts';
import { FilterPlot } from '../../widgets/filterPlot.ts';
import type { StripChart } from '../../widgets/stripChart.ts';
import { type Mode, MODES, type PlaygroundState, parseState, serializeState } from '../../model/urlState.ts';

/** Solver time allowed per animation frame in live mode (ms), and a cap on iterations. */
const FRAME_BUDGET_MS = 4;
const MAX_STEPS_PER_FRAME = 60;
/** The ellipsoid's semi-axes are σ_i · this (σ has units of length per radian). */
const ELLIPSOID_SCALE = 0.15;

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const noticeEl = $('notice');
const noticeText = document.createElement('span');
const noticeClose = document.createElement('button');
noticeClose.type = 'button';
noticeClose.className = 'notice-close';
noticeClose.textContent = '×';
noticeClose.setAttribute('aria-label', 'Dismiss');
noticeClose.addEventListener('click', () => { noticeEl.hidden = true; });
noticeEl.append(noticeText, noticeClose);
/** Show messages (as text) in the notice bar. */
function notify(messages: string[]): void {
  if (messages.length === 0) return;
  noticeText.textContent = messages.join('\n');
  noticeEl.hidden = false;
}

const parsed = parseState(location.search);
const state: PlaygroundState = parsed.state;
const notices = [...parsed.notices];
const theme = state.projector ? PROJECTOR_THEME : DARK_THEME;
if (state.projector) {
  document.documentElement.classList.add('projector');
  document.body.classList.add('projector');
}

function presetFor(name: PresetName) {
  return name === 'snake' ? presets.snake(state.links) : presets[name]();
}

/** The compare mode's second arm: the pseudoinverse on the same goal. */
interface Ghost {
  solver: IKSolver;
  view: ArmView;
  frames: Float64Array;
  record: IterationRecord | null;
}

interface World {
  /** The preset's name, or 'custom' for a chain from JSON. */
  name: PresetName | 'custom';
  chain: Chain;
  home: number[];
  start: Float64Array;
  solver: IKSolver;
  view: ArmView;
  drag: GoalDrag;
  frames: Float64Array;
  /** Each joint's local frame T_j as x, y, z rods (the "local frames" toggle). */
  axes: FrameAxes;
  record: IterationRecord | null;
  ghost: Ghost | null;
}

// (WebGL was checked by playground.ts; a failure here is reported there.)
const stage = new Stage($('stage'), theme, 1, {
  onContextLost: () => notify(['The graphics context was lost (sleep, or a display change). It comes back by itself; nothing of the state is lost.']),
  onContextRestored: () => { dirty = true; notify(['The graphics context is back.']); },
});

const panel = new DiagnosticsPanel($('panel'), (j) => world.view.highlight(j));
const plots = document.createElement('section');
plots.className = 'plots';
const plotTitle = document.createElement('h3');
plotTitle.textContent = 'Filter factors: DLS against the pseudoinverse';
plots.append(plotTitle);
$('below').append(plots);
const filterPlot = new FilterPlot(plots);
if (state.projector) filterPlot.setColors({ pinv: '#d55e00', dls: '#0072b2', axis: '#333333', text: '#000000' });
const chartsBox = document.createElement('section');
chartsBox.className = 'charts';
$('below').append(chartsBox);
let errorChart: StripChart | null = null, stepChart: StripChart | null = null;

/** The strip-chart module (uPlot) loads after the first frame: a first view does not need it. */
let StripChartClass: typeof StripChart | null = null;
const chartsLoaded = import('../../widgets/stripChart.ts').then((m) => { StripChartClass = m.StripChart; makeCharts(); });

/** (Re)create the strip charts: one solver's series, or both solvers' in compare mode. */
function makeCharts(): void {
  const StripChart = StripChartClass;
  if (!StripChart) return;
  errorChart?.dispose();
  stepChart?.dispose();
  chartsBox.replaceChildren();
  const a = { color: '#56b4e9' }, b = { color: '#cc79a7', dash: [6, 4] };
  errorChart = new StripChart(chartsBox, 'errors per iteration', [
    { label: '‖G − E‖', ...a }, { label: '‖J dΘ − dX‖', color: '#009e73' },
    ...(state.compare ? [{ label: `‖G − E‖ ${ghostLabel()}`, ...b }, { label: `‖J dΘ − dX‖ ${ghostLabel()}`, color: '#e69f00', dash: [6, 4] }] : []),
  ]);
  stepChart = new StripChart(chartsBox, 'joint step ‖dΘ‖ (asked for)', [
    { label: `‖dΘ‖ ${state.method}`, ...a }, ...(state.compare ? [{ label: `‖dΘ‖ ${ghostLabel()}`, ...b }] : []),
  ]);
}
makeCharts();
let world!: World;
let mode: Mode = state.mode;
let stepsThisSession = 0;
let dirty = true;
const frameMs: number[] = [];

function solverOptions() {
  return {
    method: state.method,
    ...(state.lambda !== null ? { lambda: state.lambda } : {}),
    variableDamping: state.lambda === null,
    maxIterations: 10_000,
  };
}

function rowNames(chain: Chain, m: number): string[] {
  if (chain.planar) return ['v·e₁', 'v·e₂', 'ω·n'].slice(0, m);
  return ['v_x', 'v_y', 'v_z', 'ω_x', 'ω_y', 'ω_z'].slice(0, m);
}

/**
 * The compare arm's method: the pseudoinverse, or, when the main arm already uses it, DLS with a
 * fixed λ = 0.1 × the chain's scale. Either way without the joint-space step limit, as in the
 * lecture, so that the pseudoinverse's blow-up near a singularity is visible.
 */
function ghostOptions(chain: Chain) {
  return state.method === 'pinv'
    ? { method: 'dls' as const, lambda: 0.1 * chain.scale, variableDamping: false, maxIterations: 10_000, maxJointStep: Infinity }
    : { method: 'pinv' as const, maxIterations: 10_000, maxJointStep: Infinity };
}
const ghostLabel = () => (state.method === 'pinv' ? 'DLS' : 'pinv');

function disposeWorld(): void {
  if (!world) return;
  if (guiState.orientation) { goalAxes.visible = effectorAxes.visible = false; guiState.orientation = false; }
  if (goalGizmo) { goalGizmo.controls.detach(); goalGizmo.helper.visible = false; }
  world.drag.dispose();
  world.view.dispose();
  world.axes.dispose();
  world.ghost?.view.dispose();
}

/** Build from a preset, or from a custom chain (with its home pose at zero). */
function build(name: PresetName | 'custom', theta: number[] | null, goal: [number, number, number] | null, custom?: Chain): void {
  const p = name === 'custom' ? null : presetFor(name);
  const chain = custom ?? createChain(p!.spec);
  disposeWorld();
  const home = p ? p.home : Array.from({ length: chain.n }, () => 0.3);
  let start = Float64Array.from(chain.clampToLimits(Float64Array.from(home)));
  if (theta) {
    if (theta.length === chain.n) start = Float64Array.from(chain.clampToLimits(Float64Array.from(theta)));
    else notices.push(`Ignored the URL parameter “theta”: it has ${theta.length} values and ${name} has ${chain.n} joints. Using the start pose.`);
  }
  const solver = new IKSolver(chain, start, { ...solverOptions(), tolerance: 10 ** guiState.toleranceExp * Math.min(1, chain.scale) });
  let g = goal;
  if (!g) {
    // a reachable goal a little way from the start pose
    // (the offset per joint shrinks with n, so that a long snake bends, not coils)
    const k = Math.min(1, 3 / chain.n);
    const t = Float64Array.from(start, (x, j) => x + k * (j % 2 === 0 ? 0.35 : -0.3));
    const pos = forwardKinematics(chain, chain.clampToLimits(t)).position;
    g = [pos[0], pos[1], pos[2]];
  }
  g = inPlane(chain, g);
  solver.setGoal({ position: g });
  const view = new ArmView(chain, theme);
  stage.scene.add(view.group);
  view.setGoal(g);
  const frames = new Float64Array(16 * (chain.n + 1));
  const s = chain.scale;
  const drag = new GoalDrag({
    stage, goal: view.goal, planar: chain.planar, scale: s,
    onMove: (pt) => setGoal([pt.x, pt.y, pt.z]),
    // a press on a handle of the gizmo (spatial chains: move along an axis or in a plane, or
    // turn, with an orientation goal) is the gizmo's; a press on the sphere elsewhere drags it in
    // the camera plane; arrows and Page Up/Down move it too
    blocked: () => goalGizmo !== null && goalGizmo.controls.axis !== null && goalGizmo.controls.object === world.view.goal,
  });
  let ghost: Ghost | null = null;
  if (state.compare) {
    const gs = new IKSolver(chain, start, { ...ghostOptions(chain), tolerance: 10 ** guiState.toleranceExp * Math.min(1, chain.scale) });
    gs.setGoal({ position: g });
    const gv = new ArmView(chain, theme, true);
    stage.scene.add(gv.group);
    ghost = { solver: gs, view: gv, frames: new Float64Array(16 * (chain.n + 1)), record: gs.evaluate() };
  }
  const axes = new FrameAxes(chain, 0.15 * s);
  axes.object.visible = guiState.frames;
  stage.scene.add(axes.object);
  world = { name, chain, home, start, solver, view, drag, frames, axes, record: null, ghost };
  if (name !== 'custom') { state.preset = name; state.chain = null; }
  const center = new Vector3(0, 0, chain.planar ? 0 : 0.35 * s);
  const dir = chain.planar ? new Vector3(chain.planar.normal[0], chain.planar.normal[1], chain.planar.normal[2]).add(new Vector3(0, -0.15, 0)) : new Vector3(1.2, -1.6, 0.9);
  stage.frame(center, dir, s);
  world.record = solver.evaluate();
  if (!chain.planar) void attachGizmo('translate');
  stepsThisSession = 0;
  errorChart?.clear();
  stepChart?.clear();
  guiState.maxStep = 1;
  state.maxStep = null;
  dirty = true;
}

function setGoal(p: [number, number, number]): void {
  const g = inPlane(world.chain, p);
  const q = goalOrientation();
  const goal = q ? { position: g, orientation: q } : { position: g };
  world.solver.setGoal(goal);
  world.ghost?.solver.setGoal(goal);
  world.view.setGoal(g);
  if (recording) goalPath.push([g[0], g[1], g[2]]);
  dirty = true;
}

// ------------------------------------------------------------------------------------------
// Orientation goals (spatial chains): the goal's frame, turned with three.js TransformControls
// in rotate mode (loaded when first needed); the angular rows of J then join the task.
// ------------------------------------------------------------------------------------------
let goalGizmo: { controls: TransformControls; helper: Object3D } | null = null;

/**
 * The goal's gizmo (spatial chains): TransformControls in translate mode moves the goal along
 * an axis or in an axis plane; in rotate mode (orientation goals) it turns the goal's frame.
 * Loaded when first needed.
 */
async function attachGizmo(mode: 'translate' | 'rotate'): Promise<void> {
  if (!goalGizmo) {
    const { TransformControls } = await import('three/examples/jsm/controls/TransformControls.js');
    const controls = new TransformControls(stage.camera, stage.renderer.domElement);
    controls.setSpace('world');
    controls.addEventListener('dragging-changed', (e) => { stage.controls.enabled = !(e as unknown as { value: boolean }).value; });
    controls.addEventListener('objectChange', () => {
      const p = world.view.goal.position;
      // translate: the gizmo moved the goal; rotate: it turned it, and the position stays
      setGoal(controls.mode === 'translate' ? [p.x, p.y, p.z] : world.solver.goal.position);
    });
    const helper = controls.getHelper();
    stage.scene.add(helper);
    goalGizmo = { controls, helper };
  }
  if (world.chain.planar) return;
  goalGizmo.controls.setMode(mode);
  goalGizmo.controls.size = mode === 'rotate' ? 0.7 : 0.6;
  goalGizmo.controls.attach(world.view.goal);
  goalGizmo.helper.visible = true;
}
const goalAxes = new AxesHelper(1);
const effectorAxes = new AxesHelper(1);
goalAxes.visible = effectorAxes.visible = false;
effectorAxes.matrixAutoUpdate = false;
const axesScale = new Vector3();
stage.scene.add(effectorAxes);

/** The goal's orientation [x, y, z, w] when orientation goals are on, else null. */
function goalOrientation(): [number, number, number, number] | null {
  if (!guiState.orientation || world.chain.planar) return null;
  const q = world.view.goal.quaternion;
  return [q.x, q.y, q.z, q.w];
}

async function setOrientationGoal(on: boolean): Promise<void> {
  if (on && world.chain.planar) {
    notify(['Orientation goals are for spatial chains: a planar chain’s orientation is its angle in the plane.']);
    guiState.orientation = false;
    gui.controllersRecursive().forEach((c) => c.updateDisplay());
    return;
  }
  guiState.orientation = on;
  gui.controllersRecursive().forEach((c) => c.updateDisplay());
  if (on) {
    // start from the end effector's orientation, so that nothing jumps
    const f = computeFrames(world.chain, world.solver.theta, new Float64Array(16 * (world.chain.n + 1)));
    world.view.goal.quaternion.setFromRotationMatrix(new Matrix4().fromArray(f, 16 * world.chain.n));
    await attachGizmo('rotate');
  } else if (!world.chain.planar) {
    await attachGizmo('translate');
  }
  goalAxes.visible = effectorAxes.visible = on;
  if (on) {
    world.view.goal.add(goalAxes);
    goalAxes.scale.setScalar(0.12 * world.chain.scale / world.view.goal.scale.x);
  }
  setGoal(world.solver.goal.position);
}

/** λ, ‖dΘ‖ and the tracking error of the last step taken (the stopping record takes none). */
const lastStepValues = { lambda: 0, dThetaNorm: 0, trackingError: 0 };
let lastStep: typeof lastStepValues | null = null;
const errorValues: number[] = [], stepValues: number[] = [];

function stepOnce(): IterationRecord {
  const r = (world.record = world.solver.step());
  if (r.status === 'running') {
    lastStep = lastStepValues;
    lastStep.lambda = r.lambda; lastStep.dThetaNorm = r.dThetaNorm; lastStep.trackingError = r.trackingError;
  }
  const g = world.ghost;
  if (g) g.record = g.solver.step();
  stepsThisSession++;
  if (r.status === 'running' || g?.record?.status === 'running') {
    const b = g?.record;
    // (two reused arrays: this runs up to 60 times a frame)
    errorValues.length = stepValues.length = 0;
    errorValues.push(r.positionError, r.trackingError);
    stepValues.push(r.dThetaRequestedNorm);
    if (b) { errorValues.push(b.positionError, b.trackingError); stepValues.push(b.dThetaRequestedNorm); }
    errorChart?.push(errorValues);
    stepChart?.push(stepValues);
  }
  dirty = true;
  return r;
}

function setMode(m: Mode): void {
  mode = m;
  state.mode = m;
  $('btn-play').textContent = m === 'live' ? 'Pause' : 'Play';
  guiState.mode = m;
  gui.controllersRecursive().forEach((c) => c.updateDisplay());
}

function reset(): void {
  world.solver.setTheta(world.start);
  world.record = world.solver.evaluate();
  if (world.ghost) {
    world.ghost.solver.setTheta(world.start);
    world.ghost.record = world.ghost.solver.evaluate();
  }
  dirty = true;
}

/** Whether either solver still iterates toward the goal (a moved goal restarts it). */
function iterating(): boolean {
  return world.solver.currentStatus === 'running' || world.ghost?.solver.currentStatus === 'running';
}

function setCompare(on: boolean): void {
  state.compare = on;
  guiState.compare = on;
  gui.controllersRecursive().forEach((c) => c.updateDisplay());
  makeCharts();
  const theta = Array.from(world.solver.theta), start = Array.from(world.start);
  build(world.name, start, world.solver.goal.position, world.name === 'custom' ? world.chain : undefined);
  // both arms continue from the pose shown; Reset still returns to the start pose
  api.setTheta(theta);
  notify([on ? `Compare: the translucent arm follows the same goal with ${ghostLabel() === 'pinv' ? 'the pseudoinverse (no damping)' : 'DLS (λ fixed)'}; the solid arm uses ${state.method}.` : 'Compare off.']);
}

// ------------------------------------------------------------------------------------------
// Goal paths: record, replay for every method, export
// ------------------------------------------------------------------------------------------
let recording = false;
let goalPath: Vec3[] = [];
/** A goal path being played: one sample and one iteration per frame. */
let playing: { path: Vec3[]; i: number } | null = null;

/** The lecture's demonstration: the goal slides out past the reach and back in. */
function singularityPath(): Vec3[] {
  const E = api.endEffector(), reach = world.chain.reach;
  const d = Math.hypot(E[0], E[1], E[2]) || 1;
  const u = [E[0] / d, E[1] / d, E[2] / d];
  return Array.from({ length: 60 }, (_, i) => {
    const r = Math.min(d, 0.95 * reach) + 0.1 * reach * Math.sin((Math.PI * i) / 59);
    return [u[0] * r, u[1] * r, u[2] * r] as Vec3;
  });
}

function download(name: string, type: string, text: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/**
 * Replay the recorded path (or the demo path) from the start pose with every method as the
 * lecture has it: no trust region, DLS with a fixed λ (the one set, or the default λ_max).
 */
function replayText(format: 'csv' | 'json'): { text: string; samples: number; labels: string[]; rows: number } {
  const path = goalPath.length > 1 ? goalPath : singularityPath();
  const lambda = state.lambda ?? world.solver.options.lambda;
  const methods = IK_METHODS.map((m) => ({
    label: m === 'dls' ? 'dls' : m,
    options: { method: m, maxJointStep: Infinity, ...(m === 'dls' ? { lambda, variableDamping: false } : {}) },
  }));
  const rows = replayGoalPath(world.chain, world.start, path, methods, 1);
  const text = format === 'csv' ? replayToCSV(rows, world.chain.n) : replayToJSON(rows);
  return { text, samples: path.length, labels: methods.map((m) => (m.label === 'dls' ? `dls (λ = ${fmt(lambda, 3)})` : m.label)), rows: rows.length };
}

function replayAll(format: 'csv' | 'json'): void {
  const r = replayText(format);
  const base = `ik-${world.chain.name}-${r.samples}-samples`;
  download(`${base}.${format}`, format === 'csv' ? 'text/csv' : 'application/json', r.text);
  notify([`Replayed ${r.samples} goal samples with ${r.labels.join(', ')}: ${r.rows} iterations exported as ${format.toUpperCase()}.`]);
}

// ------------------------------------------------------------------------------------------
// Controls (lil-gui): preset, method, λ on a log slider that includes 0, mode
// ------------------------------------------------------------------------------------------
const guiState = {
  /** The chain menu: a preset, or 'custom' while a chain from JSON is loaded. */
  preset: state.preset as PresetName | 'custom',
  method: state.method as IKMethod,
  /** slider position t ∈ [0, 1]: λ = 0 at t = 0, else 10^(4t − 4) · scale */
  lambdaSlider: 0.67,
  variableDamping: state.lambda === null,
  mode: state.mode as Mode,
  ellipsoid: true,
  trail: true,
  frames: false,
  /** log₁₀ of the tolerance on ‖G − E‖, in units of min(1, reach) */
  toleranceExp: -7,
  singular: false,
  orientation: false,
  compare: state.compare,
  maxStep: 1,
  stepsPerFrame: MAX_STEPS_PER_FRAME,
};
const gui = new GUI({ container: $('controls'), title: 'Controls' });
let lastCustom: Chain | null = null;
const chainMenu = gui.add(guiState, 'preset', [...PRESET_NAMES, 'custom']).name('chain').onChange((v: PresetName | 'custom') => {
  if (v !== 'custom') { build(v, null, null); return; }
  if (lastCustom) { build('custom', null, null, lastCustom); return; }
  // nothing to show yet: stay on the chain we have and say where custom chains come from
  guiState.preset = world.name;
  chainMenu.updateDisplay();
  customBox.open = true;
  notify(['A custom chain comes from JSON: paste a ChainSpec under “Custom chain (JSON)” below and press Load.']);
});
gui.add(guiState, 'method', IK_METHODS).name('method').onChange((v: IKMethod) => {
  state.method = v;
  world.solver.setOptions({ method: v });
  dirty = true;
});
const lambdaCtl = gui.add(guiState, 'lambdaSlider', 0, 1, 0.01).name('λ (log; 0 at the left)').onChange((t: number) => {
  const lambda = t === 0 ? 0 : 10 ** (4 * t - 4) * world.chain.scale;
  state.lambda = lambda;
  guiState.variableDamping = false;
  world.solver.setOptions({ lambda, variableDamping: false });
  lambdaCtl.name(`λ = ${fmt(lambda, 3)}`);
  gui.controllersRecursive().forEach((c) => c.updateDisplay());
  dirty = true;
});
lambdaCtl.domElement.classList.add('log-slider');
gui.add(guiState, 'variableDamping').name('variable damping').onChange((v: boolean) => {
  world.solver.setOptions({ variableDamping: v });
  if (v) state.lambda = null;
  dirty = true;
});
gui.add(guiState, 'mode', MODES).name('mode').onChange((m: Mode) => setMode(m));
gui.add(guiState, 'ellipsoid').name('manipulability ellipsoid').onChange(() => { dirty = true; });
gui.add(guiState, 'singular').name('singular directions σᵢuᵢ').onChange(() => { dirty = true; });
gui.add(guiState, 'trail').name('end-effector trail').onChange((v: boolean) => { if (!v) world.view.clearTrail(); dirty = true; });
gui.add(guiState, 'compare').name('compare with pinv (c)').onChange((v: boolean) => setCompare(v));
gui.add(guiState, 'orientation').name('orientation goal (o)').onChange((v: boolean) => { void setOrientationGoal(v); });
gui.add(guiState, 'maxStep', 0.02, 1, 0.01).name('max ‖dX‖ / reach').onChange((v: number) => {
  state.maxStep = v;
  world.solver.setOptions({ maxStep: v * world.chain.scale });
  world.ghost?.solver.setOptions({ maxStep: v * world.chain.scale });
});
gui.add(guiState, 'toleranceExp', -10, -2, 1).name('tolerance 10^').onChange(() => {
  const tolerance = 10 ** guiState.toleranceExp * Math.min(1, world.chain.scale);
  world.solver.setOptions({ tolerance });
  world.ghost?.solver.setOptions({ tolerance });
  world.record = world.solver.evaluate();
  dirty = true;
});
gui.add(guiState, 'stepsPerFrame', 1, MAX_STEPS_PER_FRAME, 1).name('iterations per frame');
gui.add(guiState, 'frames').name('local frames Tⱼ').onChange((v: boolean) => { world.axes.object.visible = v; dirty = true; });
const pathFolder = gui.addFolder('Goal path').close();
const pathActions = {
  record: () => {
    recording = !recording;
    if (recording) goalPath = [];
    recordCtl.name(recording ? '■ stop recording' : '● record the goal path');
    notify([recording ? 'Recording: drag the goal.' : `Recorded ${goalPath.length} goal samples.`]);
  },
  csv: () => replayAll('csv'),
  json: () => replayAll('json'),
  demo: () => { goalPath = singularityPath(); notify(['The demo path is set: out past the reach and back. Play it, or replay it for every method.']); },
  play: () => {
    const path = goalPath.length > 1 ? goalPath : singularityPath();
    reset();
    playing = { path, i: 0 };
    setMode('live');
    notify([`Playing ${path.length} goal samples, one iteration per sample${state.compare ? ' for both arms' : ' (turn on compare to see a second method beside this one)'}.`]);
  },
};
const recordCtl = pathFolder.add(pathActions, 'record').name('● record the goal path');
pathFolder.add(pathActions, 'demo').name('use the singularity demo path');
pathFolder.add(pathActions, 'play').name('▶ play the path on screen');
pathFolder.add(pathActions, 'csv').name('replay every method → CSV');
pathFolder.add(pathActions, 'json').name('replay every method → JSON');

// ------------------------------------------------------------------------------------------
// Buttons and keys
// ------------------------------------------------------------------------------------------
const help = $('help');
function showHelp(open: boolean): void {
  help.hidden = !open;
  if (open) $('help-close').focus();
  else stage.renderer.domElement.focus();
}
$('btn-help').addEventListener('click', () => showHelp(true));
$('help-close').addEventListener('click', () => showHelp(false));
$('btn-step').addEventListener('click', () => { setMode('step'); stepOnce(); });
$('btn-play').addEventListener('click', () => setMode(mode === 'live' ? 'pause' : 'live'));
$('btn-reset').addEventListener('click', reset);
$('btn-link').addEventListener('click', async () => {
  const url = stateURL();
  try {
    await navigator.clipboard.writeText(url);
    notify(['Link copied: it reproduces this chain, pose, goal and method.']);
  } catch {
    notify([`Copy this link: ${url}`]);
  }
});

window.addEventListener('keydown', (e) => {
  if (!help.hidden) {
    if (e.key === 'Escape') { showHelp(false); e.preventDefault(); }
    if (e.key === 'Tab') { $('help-close').focus(); e.preventDefault(); } // the dialog is modal
    return;
  }
  const target = e.target as HTMLElement;
  if (target.closest('input, select, textarea, .lil-gui')) return;
  if (e.key === '?') { showHelp(true); e.preventDefault(); return; }
  if (e.key === 'n') { if (mode !== 'step') setMode('step'); stepOnce(); e.preventDefault(); return; }
  if (e.key === ' ' && target.closest('button, a, summary')) return; // let Space press the focused control
  if (e.key === ' ') { setMode(mode === 'live' ? 'pause' : 'live'); e.preventDefault(); return; }
  if (e.key === 's') { setMode('step'); e.preventDefault(); return; }
  if (e.key === 'r') { reset(); e.preventDefault(); return; }
  if (e.key === 'c') { setCompare(!state.compare); e.preventDefault(); return; }
  if (e.key === 'o') { void setOrientationGoal(!guiState.orientation); e.preventDefault(); return; }
  if (e.key === 'd') {
    const next: IKMethod = state.method === 'dls' ? 'pinv' : 'dls';
    state.method = next;
    guiState.method = next;
    world.solver.setOptions({ method: next });
    gui.controllersRecursive().forEach((c) => c.updateDisplay());
    notify([next === 'dls' ? 'Damping on: damped least squares.' : 'Damping off: the pseudoinverse.']);
    e.preventDefault();
    return;
  }
  if (target === stage.renderer.domElement && world.drag.key(e)) e.preventDefault();
});

// ------------------------------------------------------------------------------------------
// The frame loop
// ------------------------------------------------------------------------------------------
let frames = 0;
let panelDirty = true, lastPanel = -Infinity;
/** Panel, plot and chart refreshes per second. */
const PANEL_HZ = 15;
let resolveReady!: () => void;
const ready = new Promise<void>((r) => { resolveReady = r; });
const fpsWindow: number[] = [];

function frame(now: number): void {
  requestAnimationFrame(frame);
  fpsWindow.push(now);
  while (fpsWindow.length > 0 && now - fpsWindow[0] > 1000) fpsWindow.shift();
  if (playing && mode === 'live') {
    // the lecture's tracking: the goal moves a little, and the arm takes one step toward it
    const t0 = performance.now();
    setGoal(playing.path[playing.i++]);
    stepOnce();
    frameMs.push(performance.now() - t0);
    if (playing.i >= playing.path.length) playing = null;
  } else if (mode === 'live' && iterating() && (StripChartClass !== null || frames > 60)) {
    const t0 = performance.now();
    let steps = 0;
    do {
      stepOnce();
      steps++;
    } while (iterating() && steps < guiState.stepsPerFrame && performance.now() - t0 < FRAME_BUDGET_MS);
    frameMs.push(performance.now() - t0);
    if (frameMs.length > 240) frameMs.shift();
  }
  if (dirty) {
    computeFrames(world.chain, world.solver.theta, world.frames);
    world.view.update(world.frames);
    if (guiState.frames) world.axes.update(world.frames);
    if (guiState.trail) world.view.pushTrail();
    if (effectorAxes.visible) {
      const a = 0.12 * world.chain.scale;
      effectorAxes.matrix.fromArray(world.frames, 16 * world.chain.n).scale(axesScale.set(a, a, a));
      effectorAxes.matrixWorldNeedsUpdate = true;
    }
    world.view.trail.visible = guiState.trail;
    // the iteration's dX at E: in step mode, where each press shows one step
    world.view.showStep(mode === 'step' ? world.record : null);
    world.view.showJointSteps(mode === 'step' ? world.record : null, world.frames);
    if (world.ghost) {
      computeFrames(world.chain, world.ghost.solver.theta, world.ghost.frames);
      world.ghost.view.update(world.ghost.frames);
    }
    if (world.record) {
      world.view.ellipsoid.visible = guiState.ellipsoid;
      if (guiState.ellipsoid) world.view.updateEllipsoid(world.record, ELLIPSOID_SCALE);
      world.view.showSingularDirections(guiState.singular ? world.record : null, ELLIPSOID_SCALE);
    }
    dirty = false;
    panelDirty = true;
  }
  // The panel, the plots and the charts are text and 2D drawing: at most PANEL_HZ times a second
  // (they would otherwise cost as much per frame as the scene).
  if (panelDirty && world.record && now - lastPanel >= 1000 / PANEL_HZ) {
    panel.update(world.record, world.chain.jointNames, rowNames(world.chain, world.record.m), lastStep, world.ghost?.record ?? null,
      state.method === 'dls' ? world.solver.options.lambda : 0);
    filterPlot.draw(world.record.sigma, world.record.lambda > 0 ? world.record.lambda : (state.method === 'dls' ? world.solver.options.lambda : 0));
    errorChart?.redraw();
    stepChart?.redraw();
    panelDirty = false;
    lastPanel = now;
  }
  stage.render();
  frames++;
  if (frames % 15 === 0) {
    $('stats').textContent = `${world.chain.name}: ${world.chain.n} joints · solver per frame p95 ${fmt(p95(frameMs), 3)} ms · ${fpsWindow.length} fps · ${stepsThisSession} iterations`;
  }
  if (frames === 2) chartsLoaded.then(resolveReady, resolveReady);
}

function p95(xs: number[]): number {
  if (xs.length === 0) return 0;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(0.95 * s.length))];
}

function stateURL(): string {
  const s: PlaygroundState = {
    ...state,
    preset: world.name === 'custom' ? state.preset : world.name,
    chain: world.name === 'custom' ? JSON.stringify(toChainSpec(world.chain.spec)) : null,
    orient: (world.solver.goal.orientation as [number, number, number, number] | undefined) ?? null,
    maxStep: guiState.maxStep === 1 ? null : guiState.maxStep,
    theta: Array.from(world.solver.theta),
    goal: world.solver.goal.position,
  };
  return `${location.origin}${location.pathname}?${serializeState(s)}`;
}

function diagnostics() {
  const r = world.record!;
  return {
    iteration: r.iteration, status: r.status, positionError: r.positionError, trackingError: r.trackingError,
    dThetaNorm: r.dThetaNorm, kappa: r.kappa, sigma: Array.from(r.sigma), lambda: r.lambda, nearSingular: r.nearSingular,
  };
}

// ------------------------------------------------------------------------------------------
// The console API: window.ik (documented in the README)
// ------------------------------------------------------------------------------------------
const api = {
  ready,
  get preset() { return world.name; },
  get chain() { return { name: world.chain.name, n: world.chain.n, planar: world.chain.planar !== null }; },
  get mode() { return mode; },
  theta: () => Array.from(world.solver.theta),
  goal: () => world.solver.goal,
  setOrientationGoal: (on: boolean) => setOrientationGoal(Boolean(on)),
  endEffector: () => {
    const f = computeFrames(world.chain, world.solver.theta, new Float64Array(16 * (world.chain.n + 1)));
    const o = 16 * world.chain.n;
    return [f[o + 12], f[o + 13], f[o + 14]] as [number, number, number];
  },
  diagnostics,
  setGoal: (p: [number, number, number]) => setGoal([Number(p[0]), Number(p[1]), Number(p[2])]),
  setTheta: (t: number[]) => {
    world.solver.setTheta(t);
    world.record = world.solver.evaluate();
    if (world.ghost) { world.ghost.solver.setTheta(t); world.ghost.record = world.ghost.solver.evaluate(); }
    dirty = true;
  },
  setPreset: (name: PresetName) => {
    if (!(PRESET_NAMES as readonly string[]).includes(name)) throw new RangeError(`setPreset: unknown preset "${String(name)}"; one of ${PRESET_NAMES.join(', ')}`);
    guiState.preset = name;
    gui.controllersRecursive().forEach((c) => c.updateDisplay());
    build(name, null, null);
  },
  setMode: (m: Mode) => {
    if (!(MODES as readonly string[]).includes(m)) throw new RangeError(`setMode: one of ${MODES.join(', ')}`);
    setMode(m);
  },
  step: () => { stepOnce(); return diagnostics(); },
  solve: () => {
    const r = world.solver.solve();
    world.record = world.solver.record;
    dirty = true;
    return { status: r.status, iterations: r.iterations, positionError: r.positionError };
  },
  toScreen: (p: [number, number, number]) => stage.toScreen(new Vector3(p[0], p[1], p[2])),
  /** The goal's gizmo (spatial chains): its mode, the handle under the pointer, and whether it is attached. */
  gizmo: () => ({
    mode: goalGizmo?.controls.mode ?? null,
    axis: goalGizmo?.controls.axis ?? null,
    attached: !!goalGizmo && goalGizmo.controls.object === world.view.goal,
  }),
  stateURL,
  frameStats: () => ({ frames, solverMsP95: p95(frameMs), fps: fpsWindow.length }),
  /** three.js's counts of live GPU resources (for leak checks). */
  rendererInfo: () => ({ ...stage.renderer.info.memory, programs: stage.renderer.info.programs?.length ?? 0 }),
  /** The current chain as ChainSpec JSON. */
  chainJSON: () => JSON.stringify(toChainSpec(world.chain.spec), null, 2),
  /** Load a chain from JSON text; throws a ChainSpecError naming the field and keeps the chain. */
  loadChainJSON: (text: string) => loadChain(text),
  setCompare: (on: boolean) => setCompare(Boolean(on)),
  /** Compare mode: whether it is on, and the ghost (pseudoinverse) arm's θ and last record. */
  compareState: () => {
    const g = world.ghost;
    return {
      on: g !== null,
      theta: g ? Array.from(g.solver.theta) : null,
      dThetaRequestedNorm: g?.record?.dThetaRequestedNorm ?? null,
      positionError: g?.record?.positionError ?? null,
    };
  },
  /** The replay of the goal path (recorded, or the demo) for every method, as CSV or JSON text. */
  replay: (format: 'csv' | 'json' = 'json') => replayText(format).text,
  /** The solver itself, for experiments from DevTools. */
  get solver() { return world.solver; },
};
(window as unknown as { ik: typeof api }).ik = api;

/** Parse and load a custom chain; on error, the message names the field and the chain stays. */
function loadChain(text: string): void {
  const chain = parseChainJSON(text); // throws ChainSpecError
  if (!(chain.scale > 1e-6)) {
    throw new ChainSpecError('joints', 'give the chain some length: every link offset (origin.xyz) and the tool are zero, so there is nothing to draw or to move');
  }
  state.chain = text;
  lastCustom = chain;
  build('custom', null, null, chain);
  guiState.preset = 'custom';
  chainMenu.updateDisplay();
}

const customBox = document.createElement('details');
customBox.className = 'custom-chain';
const summary = document.createElement('summary');
summary.textContent = 'Custom chain (JSON)';
const area = document.createElement('textarea');
area.rows = 8;
area.spellcheck = false;
area.setAttribute('aria-label', 'Chain JSON');
const load = document.createElement('button');
load.type = 'button';
load.textContent = 'Load';
const exportBtn = document.createElement('button');
exportBtn.type = 'button';
exportBtn.textContent = 'Show the current chain';
const chainError = document.createElement('p');
chainError.className = 'chain-error';
chainError.setAttribute('role', 'alert');
customBox.append(summary, area, load, exportBtn, chainError);
$('controls').append(customBox);
load.addEventListener('click', () => {
  try {
    loadChain(area.value);
    chainError.textContent = '';
  } catch (e) {
    chainError.textContent = e instanceof ChainSpecError ? `Not loaded: ${e.message}. The previous chain stays.` : `Not loaded: ${(e as Error).message}`;
  }
});
exportBtn.addEventListener('click', () => { area.value = api.chainJSON(); });

let initialChain: Chain | undefined;
if (state.chain !== null) {
  try {
    initialChain = parseChainJSON(state.chain);
  } catch (e) {
    notices.push(`Ignored the URL parameter “chain”: ${(e as Error).message}. Using the preset.`);
    state.chain = null;
  }
}
const urlMaxStep = state.maxStep;
build(initialChain ? 'custom' : state.preset, state.theta, state.goal, initialChain);
if (initialChain) { lastCustom = initialChain; guiState.preset = 'custom'; chainMenu.updateDisplay(); }
setMode(mode);
{
  // the slider shows the λ in use: the fixed one, or λ_max of variable damping
  const lambda = state.lambda ?? world.solver.options.lambda;
  guiState.lambdaSlider = lambda === 0 ? 0 : Math.min(1, Math.max(0, (Math.log10(lambda / world.chain.scale) + 4) / 4));
  lambdaCtl.name(state.lambda === null ? `λ_max = ${fmt(lambda, 3)}` : `λ = ${fmt(lambda, 3)}`);
  guiState.variableDamping = state.lambda === null;
  gui.controllersRecursive().forEach((c) => c.updateDisplay());
}
if (urlMaxStep !== null) {
  state.maxStep = guiState.maxStep = urlMaxStep;
  world.solver.setOptions({ maxStep: urlMaxStep * world.chain.scale });
  gui.controllersRecursive().forEach((c) => c.updateDisplay());
}
if (state.orient && !world.chain.planar) {
  const q = state.orient, len = Math.hypot(q[0], q[1], q[2], q[3]);
  void setOrientationGoal(true).then(() => {
    world.view.goal.quaternion.set(q[0] / len, q[1] / len, q[2] / len, q[3] / len);
    setGoal(world.solver.goal.position);
  });
}
notify(notices);
requestAnimationFrame(frame);

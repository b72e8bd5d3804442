/**
 * The playground: drag a goal, watch the chain reach for it, with the lecture's quantities live.
 * This file only wires the parts together. Data flows one way:
 *
 *   pointer, keys, panel, URL, console → IKModel setters → model.step() in the frame loop
 *     → the model's state → the scene (view.ts), the panel (controls.ts, widgets), the charts,
 *       the URL (stateURL) and window.ik (consoleApi.ts)
 *
 * Loaded by main.ts once WebGL is known to be there; it starts when imported.
 */
import {
  type Chain,
  type Quat,
  anyPresetByKey,
  createChain,
  inPlane,
  parseAnyPresetKey,
} from '../../solver/index.ts';
import { IKModel, type IKState } from '../../model/ikModel.ts';
import { defaultStart, startAndGoal } from '../../model/startPose.ts';
import { formatNumber } from '../../model/format.ts';
import {
  DEFAULT_TOLERANCE_EXPONENT,
  LAMBDA_SLIDER_STEPS,
  lambdaFromSlider,
  FRAME_BUDGET_MS,
  MAX_STEPS_PER_FRAME,
  PLAYGROUND_MAX_STEP,
  toleranceFor,
} from '../../model/options.ts';
import { type PlaygroundState, serializeState } from '../../model/urlState.ts';
import { readLink } from '../../model/link.ts';
import {
  DARK_PLOT_COLORS,
  DARK_THEME,
  PANEL_CSS_COLORS,
  PROJECTOR_PLOT_COLORS,
  PROJECTOR_THEME,
} from '../../theme/palette.ts';
import { DiagnosticsPanel } from '../../widgets/diagnostics.ts';
import { Notice } from '../../widgets/notice.ts';
import { IterationCharts } from '../../widgets/iterationCharts.ts';
import { filterFactorPlot } from '../../plots/filterFactor.ts';
import { Controls, type PageSettings } from './controls.ts';
import { CustomChainBox, chainJSON, parseCustomChain } from './customChain.ts';
import { bindCopyLink, embedCodeOf, linkQueryOf, pageURL } from './copyLink.ts';
import { setClassLink } from '../../class/linkSource.ts';
import { downloadURL } from '../../widgets/dom.ts';
import { bindMoreMenu } from '../../widgets/moreMenu.ts';
import { storedView, viewToggle } from '../../widgets/viewToggle.ts';
import { installConsoleApi } from './consoleApi.ts';
import { GoalPaths } from './goalPath.ts';
import { bindKeys } from './keys.ts';
import type { PresentMode } from './present.ts';
import { PhoneReadouts } from './phoneReadouts.ts';
import {
  applyProjectorClass,
  projectorFromQuery,
  projectorToggle,
  storedProjector,
} from '../../widgets/projectorToggle.ts';
import { PlaygroundView } from './view.ts';

/** Panel, plot and chart refreshes per second (text and 2D drawing cost as much as the scene). */
const PANEL_HZ = 15;

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const notice = new Notice($('notice'));
// a compact link (z=) inflates asynchronously (DecompressionStream): the page starts once it is read
const parsed = await readLink(location.search);
const url: PlaygroundState = parsed.state;
const notices = [...parsed.notices];
// projector mode: the link's (?projector, ?projector=0, or inside z=) when it says, else this
// browser's remembered choice. The three.js theme is chosen as the scene is built, so the header's
// toggle reloads the page to apply a change (keeping the state: see switchProjector)
const projector =
  url.projector || (projectorFromQuery(location.search) === null && storedProjector() === true);
applyProjectorClass(projector);
// ?embed: inside a slide's iframe, the scene alone (playground.css hides the header and panels)
const embedded = new URLSearchParams(location.search).has('embed');
document.body.classList.toggle('embed', embedded);
for (const [k, v] of Object.entries(projector ? PANEL_CSS_COLORS.projector : PANEL_CSS_COLORS.dark))
  document.documentElement.style.setProperty(`--${k}`, v);

// ------------------------------------------------------------------ the chain, its start and goal
// chain=, θ and the goal are checked against the chain by readLink (chain= with parseCustomChain, as the JSON box)
let custom: Chain | null = parsed.custom;
const key = custom ? 'custom' : url.preset;
const chain0 = custom ?? createChain(anyPresetByKey(key).spec);
const home0 = custom ? defaultStart(chain0) : anyPresetByKey(key).home;
let { start: start0, goal: goal0 } = startAndGoal(chain0, home0);
if (url.theta) start0 = chain0.clampToLimits(Float64Array.from(url.theta));
if (url.goal) goal0 = inPlane(chain0, url.goal);

/** The page's own settings as a fresh page has them (Reset all returns to these). */
const PAGE_DEFAULTS: Readonly<PageSettings> = Object.freeze({
  ellipsoid: true,
  singular: false,
  trail: true,
  frames: false,
  planarView: true,
  stepsPerFrame: MAX_STEPS_PER_FRAME,
  toleranceExp: DEFAULT_TOLERANCE_EXPONENT,
  maxStep: PLAYGROUND_MAX_STEP,
});
const page: PageSettings = { ...PAGE_DEFAULTS, maxStep: url.maxStep ?? PLAYGROUND_MAX_STEP };
const model = new IKModel({
  chain: chain0,
  chainKey: key,
  theta: start0,
  goal: goal0,
  method: url.method,
  ...(url.lambda !== null ? { lambda: Math.min(url.lambda, 10 * chain0.scale) } : {}),
  maxStep: page.maxStep * chain0.scale,
  orientation: url.orient && !chain0.planar ? url.orient : null,
  safeguards: url.safeguards,
  compare: url.compare,
  mode: url.mode,
});
// a tree's goals from the link (readLink checked their count and bounds against the chain)
if (chain0.isTree) {
  if (url.pinsFirst) model.setPinsFirst(true);
  if (url.goals)
    try {
      model.setEffectorGoals(
        url.goals.map((g) => ({
          position: g.position,
          orientation: g.orientation,
          pinned: g.orientation !== null,
        })),
      );
    } catch (e) {
      notices.push(
        `Ignored the URL parameter “goals”: ${(e as Error).message}. Using goals on the effectors.`,
      );
    }
}

// ------------------------------------------------------------------ the scene, the panel, the plots
const view = new PlaygroundView($('stage'), projector ? PROJECTOR_THEME : DARK_THEME, model, page, {
  onContextLost: () =>
    notice.show([
      'The graphics context was lost (sleep, or a display change). It comes back by itself; nothing of the state is lost.',
    ]),
  onContextRestored: () => notice.show(['The graphics context is back.']),
  onLoadError: (message) => notice.show([message]),
});
const panel = new DiagnosticsPanel($('panel'), (j) => view.highlight(j));
// the diagnostics first: what the solver does matters more than the knobs
$('panel').prepend(panel.root);
const plots = document.createElement('section');
plots.className = 'plots';
const plotTitle = document.createElement('h3');
plotTitle.textContent = 'Filter factors: DLS against the pseudoinverse';
plots.append(plotTitle);
$('below').append(plots);
const filterArea = document.createElement('div');
plots.append(filterArea);
const plotColors = projector ? PROJECTOR_PLOT_COLORS : DARK_PLOT_COLORS;
filterFactorPlot({
  el: filterArea,
  options: new Map([
    // projector mode: a plot area of at least 120 px under a legend of up to three rows (issue 21)
    ['height', projector ? '250' : '150'],
    ['hz', String(PANEL_HZ)],
  ]),
  figure: null,
  source: model,
  colors: plotColors,
  reducedMotion: matchMedia('(prefers-reduced-motion: reduce)').matches,
});
const chartsBox = document.createElement('section');
chartsBox.className = 'charts';
$('below').append(chartsBox);

const charts = new IterationCharts(chartsBox, model.state(), plotColors);
model.subscribeIterations((a, b) => {
  // the charts of this chain and these methods (a new chain's first iterations come before the
  // panel's next refresh)
  charts.sync(model.state());
  charts.push(a, b);
});

// ------------------------------------------------------------------ chains and the panel
function setChain(k: string): void {
  if (k === 'custom') {
    if (custom) {
      loadChain(custom);
      return;
    }
    customBox.open();
    notice.show([
      'A custom chain comes from JSON: paste a ChainSpec under “Custom chain (JSON)” below and press Load.',
    ]);
    controls.sync(model.state());
    return;
  }
  const pk = parseAnyPresetKey(k);
  if (!pk) throw new RangeError(`setPreset: unknown preset "${k}"`);
  const p = anyPresetByKey(pk),
    chain = createChain(p.spec),
    sg = startAndGoal(chain, p.home);
  // a tree's goals start on its effectors (the model's several-goal form)
  model.setChain(chain, pk, sg.start, chain.isTree ? null : sg.goal);
  afterChainSwitch();
}

function loadChain(chain: Chain): void {
  custom = chain;
  const sg = startAndGoal(chain);
  model.setChain(chain, 'custom', sg.start, chain.isTree ? null : sg.goal);
  afterChainSwitch();
}

/** The page's settings that scale with the chain (the largest step, the tolerance), for the new chain. */
function afterChainSwitch(): void {
  model.setMaxStep(page.maxStep * model.chain.scale);
  model.setTolerance(toleranceFor(model.chain, page.toleranceExp));
  charts.clear();
  goalPaths.stop();
}

const controls = new Controls($('controls'), model, page, {
  setChain: (k) => {
    try {
      setChain(k);
    } catch (e) {
      notice.show([(e as Error).message]);
      controls.sync(model.state());
    }
  },
  setOrientationGoal: (on) => setOrientationGoal(on),
  redraw: () => view.invalidate(),
  clearTrail: () => view.clearTrail(),
  notify: (m) => notice.show([m]),
});
const customBox = new CustomChainBox($('controls'), loadChain, () => model.chain);
const goalPaths = new GoalPaths(
  model,
  (m) => notice.show(m),
  () => {
    view.clearTrail();
    charts.clear();
  },
);
goalPaths.addControls(controls.pathFolder);

function setOrientationGoal(on: boolean): void {
  const s = model.state();
  if (on && s.form === 'several') {
    notice.show([
      'A tree has a goal per effector: click an effector (or tick it, or press P) to pin its goal, which then holds its orientation too.',
    ]);
    controls.sync(s);
    return;
  }
  if (on && s.chain.planar) {
    notice.show([
      'Orientation goals are for spatial chains: a planar chain’s orientation is its angle in the plane.',
    ]);
    controls.sync(s);
    return;
  }
  // start from the end effector's orientation, so that nothing jumps
  model.setOrientation(on ? view.effectorQuaternion(s) : null);
}

function reset(): void {
  goalPaths.stop();
  model.reset();
  view.clearTrail();
}

/**
 * Reset all, a clean start for the next class: the chain stays, and everything else is as a
 * fresh page has it: the chain's start pose and goal, no trail, no charts, no goal path, DLS
 * with its default λ, live mode, no safeguards, no compare arm, no orientation goal, the
 * default largest step, tolerance and display toggles, and the default view.
 */
function resetAll(): void {
  goalPaths.stop();
  Object.assign(page, PAGE_DEFAULTS);
  if (model.state().chainKey === 'custom' && custom) loadChain(custom);
  else setChain(model.state().chainKey);
  model.setOrientation(null);
  model.setCompare('off');
  model.setSafeguards([]);
  model.setMethod('dls');
  model.setMode('live');
  view.clearTrail();
  view.resetView();
  controls.setPage(page);
  notice.show([
    'Reset all: the start pose and goal, DLS, live, no safeguards, and the default view.',
  ]);
}

// ------------------------------------------------------------------ buttons and keys
$('btn-step').addEventListener('click', () => {
  model.setMode('step');
  model.step(1);
});
$('btn-play').addEventListener('click', () =>
  model.setMode(model.mode === 'live' ? 'pause' : 'live'),
);
$('btn-reset').addEventListener('click', reset);
$('btn-reset-view').addEventListener('click', () => view.resetView());
$('btn-reset-all').addEventListener('click', resetAll);
// the compact form (z=) of the state stateURL() writes plain
// Share (a disclosure in the header): it closes after a choice, on Esc, and on a click elsewhere
const share = $<HTMLDetailsElement>('share-menu');
share.addEventListener('click', (e) => {
  if ((e.target as HTMLElement).closest('.share-items button')) share.open = false;
});
share.addEventListener('keydown', (e) => {
  if (e.key === 'Escape' && share.open) {
    share.open = false;
    share.querySelector('summary')!.focus();
    e.stopPropagation();
  }
});
document.addEventListener('pointerdown', (e) => {
  // not from inside the phone's More drop-down: closing Share there moved the items under the
  // finger between its pointerdown and its click (the tap then missed); More closes it instead
  const t = e.target as Node;
  if (share.open && !share.contains(t) && !$('actions-more').contains(t)) share.open = false;
});
// on a phone the header folds its other actions into "More" (widgets/moreMenu.ts)
bindMoreMenu($('btn-more'), $('actions-more'));
bindCopyLink($('btn-link'), notice, () => ({ state: linkState(), chainName: model.chain.name }));
// a live class's Snapshot and Follow me send the state as Copy link writes it
setClassLink(() => linkQueryOf(linkState()));
bindCopyLink(
  $('btn-embed'),
  notice,
  () => ({ state: linkState(), chainName: model.chain.name }),
  'embed',
);
$('btn-image').addEventListener('click', async () => {
  try {
    const { canvas, scale, imageFileName, toPNG } = await sceneImage();
    downloadURL(imageFileName(`ik ${model.chain.name}`), toPNG(canvas));
    notice.show([
      `Image saved: ${canvas.width} × ${canvas.height} pixels (${Math.round(scale * 100) / 100} per CSS pixel), the scene and its panels as shown.`,
    ]);
  } catch (e) {
    notice.show([`The image could not be made: ${(e as Error).message}`]);
  }
});
// embedded in a slide (?embed): the scene alone, with a link to the full playground at its state
if (embedded) {
  const open = $<HTMLAnchorElement>('embed-open');
  open.hidden = false;
  open.href = pageURL('');
  const follow = () => {
    open.href = stateURL();
  };
  open.addEventListener('pointerdown', follow);
  open.addEventListener('focus', follow);
  open.addEventListener('click', follow);
}
/** What the keys and present mode's console do (one set of actions for both). */
const lecture = {
  step: () => {
    if (model.mode !== 'step') model.setMode('step');
    model.step(1);
  },
  togglePlay: () => model.setMode(model.mode === 'live' ? 'pause' : 'live'),
  reset,
  toggleDamping: () => {
    const next = model.state().method === 'dls' ? 'pinv' : 'dls';
    model.setMethod(next);
    notice.show([
      next === 'dls'
        ? 'Damping on: damped least squares.'
        : 'Damping off: the pseudoinverse, dΘ = J⁺dX.',
    ]);
  },
  toggleCompare: () => model.setCompare(model.state().compare === 'off' ? 'auto' : 'off'),
  /** λ × factor, within the λ slider's range (a λ of 0 starts from the slider's smallest). */
  lambdaTimes: (factor: number) => {
    const s = model.state(),
      lo = lambdaFromSlider(1, s.chain),
      hi = lambdaFromSlider(LAMBDA_SLIDER_STEPS, s.chain);
    model.setLambda(Math.min(hi, Math.max(lo, (s.lambda || lo) * factor)));
  },
  singularityPath: () => {
    if (model.form !== 'one') {
      notice.show(['The singularity path moves the one goal G of a chain; choose a chain.']);
      return;
    }
    goalPaths.playDemo();
  },
  help: () => $('btn-help').click(),
};
// present mode (the lecture console): its code loads when first asked for (its button, ?present,
// an embedded view); the widget then takes the button's clicks itself
let present: PresentMode | null = null;
async function startPresent(): Promise<void> {
  if (present) return;
  const { PresentMode } = await import('./present.ts');
  present ??= new PresentMode($('btn-present'), $('stage'), () => view.invalidate(), lecture);
  present.set(true);
  present.update(model.state());
}
$('btn-present').hidden = false;
$('btn-present').addEventListener('click', () => void startPresent(), { once: true });
const phone = new PhoneReadouts($('stage'));
// the challenges (challenges.ts, checked by the model): their code loads when first opened
const challengesBox = document.createElement('details');
challengesBox.className = 'challenges';
challengesBox.id = 'challenges';
const challengesSummary = document.createElement('summary');
challengesSummary.textContent = 'Challenges: three to start with';
challengesBox.append(challengesSummary);
$('controls').before(challengesBox);
let challenges: { update(s: IKState): void } | null = null;
challengesBox.addEventListener('toggle', () => {
  if (!challengesBox.open || challengesBox.dataset.loading) return;
  challengesBox.dataset.loading = '1';
  void import('./challenges.ts').then(
    ({ mountChallenges }) => {
      challenges = mountChallenges(challengesBox, challengesSummary, model, {
        setChain,
        reset,
      });
      challengesBox.dataset.ready = '1';
    },
    (e: unknown) => {
      delete challengesBox.dataset.loading;
      notice.show([
        `The challenges could not be loaded (${e instanceof Error ? e.message : String(e)}): reload the page, online.`,
      ]);
    },
  );
});
// a real robot from URDF (?urdf=<address>&tip=<link>, the Real robot box, a drop on the scene): on demand
const urdfBox = $('urdf-box') as HTMLDetailsElement;
type RealRobot = readonly [typeof import('./realRobot.ts'), import('./realRobot.ts').RealRobotBox];
let realRobot: Promise<RealRobot | void> | null = null;
const openRealRobot = (): Promise<RealRobot | void> =>
  (realRobot ??= import('./realRobot.ts').then(
    (m) => [m, m.initRealRobot(urdfBox, loadChain, location.search, view)] as const,
    (e: unknown) => notice.show([`The URDF reader could not be loaded (${String(e)}).`]),
  ));
if (new URLSearchParams(location.search).has('urdf')) void openRealRobot();
urdfBox.addEventListener('toggle', () => void openRealRobot());
// a .urdf file or a folder dropped on the scene (its entries read now: a drop's items last only the event)
$('stage').addEventListener('dragover', (e) => {
  if (e.dataTransfer?.types.includes('Files')) e.preventDefault();
});
$('stage').addEventListener('drop', (e) => {
  const items = [...(e.dataTransfer?.items ?? [])].filter((i) => i.kind === 'file');
  if (items.length === 0) return;
  e.preventDefault();
  // a folder only as an entry; a file as an entry, or as a file where there is none
  const got = items.map((i) => ({ entry: i.webkitGetAsEntry(), file: i.getAsFile() }));
  void openRealRobot().then(async (r) => {
    if (!r) return;
    const entries = got.flatMap((g) => (g.entry ? [g.entry] : []));
    const loose = got.flatMap((g) =>
      !g.entry && g.file ? [{ path: g.file.name, file: g.file }] : [],
    );
    await r[1].openFiles([...(await r[0].droppedFiles(entries)), ...loose]);
  });
});
// the Basic and Full views (widgets/viewToggle.ts): the link's, else this browser's, else Full
const views = viewToggle({
  view: url.view ?? storedView() ?? 'full',
  onChange: () => view.invalidate(),
  toggleDamping: lecture.toggleDamping,
});
$('btn-present').before(views.button);
panel.root.querySelector('.kappa-row')!.after(views.box);
views.update(model.state());
$('btn-help').before(projectorToggle({ on: projector, reloads: true, onChange: switchProjector }));
bindKeys($('help'), $('btn-help'), $('help-close'), {
  canvas: view.canvas,
  escape: () => {
    if (!present?.active) return false;
    present.set(false);
    return true;
  },
  step: lecture.step,
  togglePlay: lecture.togglePlay,
  stepMode: () => model.setMode('step'),
  reset,
  toggleDamping: lecture.toggleDamping,
  toggleCompare: lecture.toggleCompare,
  toggleOrientation: () => setOrientationGoal(model.state().orientation === null),
  toggleView: () => views.button.click(),
  moveGoal: (e) => view.key(e),
});

// ------------------------------------------------------------------ the state, out
/** The state a link reproduces. */
function linkState(): PlaygroundState {
  const s = model.state();
  const out: PlaygroundState = {
    preset: s.chainKey === 'custom' ? url.preset : s.chainKey,
    chain: s.chainKey === 'custom' ? JSON.stringify(JSON.parse(chainJSON(s.chain))) : null,
    theta: Array.from(s.theta),
    goal: s.goal ? [s.goal[0], s.goal[1], s.goal[2]] : null,
    method: s.method,
    lambda: s.lambda,
    mode: s.mode,
    projector: url.projector,
    compare: s.compare,
    orient: s.orientation,
    maxStep:
      Math.abs(s.maxStep / s.chain.scale - PLAYGROUND_MAX_STEP) < 1e-12
        ? null
        : s.maxStep / s.chain.scale,
    safeguards: [...s.safeguards],
    // a tree's goals, one per effector (a pinned one with its orientation), and pins first
    goals:
      s.form === 'several'
        ? s.effectors.map((e) => ({
            position: [...e.goal] as [number, number, number],
            orientation: e.pinned && e.orientation ? ([...e.orientation] as Quat) : null,
          }))
        : null,
    pinsFirst: s.pinsFirst,
    // the Basic view, or the view the link said (the Full view is what a link opens by default)
    view: views.view === 'basic' || url.view !== null ? views.view : null,
  };
  return out;
}

/**
 * The header's projector toggle: reload with the situation kept (the plain state link, as
 * ik.stateURL()). The choice is remembered (the toggle stored it); the link carries it only when
 * the browser would not keep it, so that the links the page hands out do not pick it up.
 */
function switchProjector(on: boolean, kept: boolean): void {
  const q = serializeState({ ...linkState(), projector: !kept && on });
  location.replace(pageURL(kept || on ? q : `${q}${q ? '&' : ''}projector=0`));
}

/**
 * Save image's picture (see saveImage.ts). The painter is loaded when first asked for: a page
 * opening does not need it (build/bundleReport.ts ON_DEMAND).
 */
async function sceneImage() {
  const { playgroundImage, imageFileName, toPNG } = await import('./saveImage.ts');
  const image = playgroundImage({
    stage: $('stage'),
    below: $('below'),
    diagnostics: panel.root,
    sceneCanvas: view.canvas,
    renderScene: (k) => view.renderAt(k),
  });
  return { ...image, imageFileName, toPNG };
}

/** The plain link (ik.stateURL()); Copy link writes the same state compact. */
function stateURL(): string {
  return pageURL(serializeState(linkState()));
}

let resolveReady!: () => void;
let readyDone = false;
const ready = new Promise<void>((r) => {
  resolveReady = r;
});
const frameMs: number[] = [];
const fpsWindow: number[] = [];
/** The frames of the last second in which the scene was drawn (it is not while nothing changes). */
const drawWindow: number[] = [];
let drawn = 0;
let frames = 0,
  panelVersion = -1,
  lastPanel = -Infinity;

function p95(xs: number[]): number {
  if (xs.length === 0) return 0;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(0.95 * s.length))];
}

installConsoleApi({
  model,
  ready,
  setPreset: (k) => setChain(k),
  loadChainJSON: (text) => loadChain(parseCustomChain(text)),
  chainJSON: () => chainJSON(model.chain),
  setOrientationGoal,
  stateURL,
  toScreen: (p) => view.toScreen(p),
  gizmo: () => view.gizmoState(),
  frameStats: () => ({
    frames,
    drawn,
    solverMsP95: p95(frameMs),
    fps: fpsWindow.length,
    drawnPerSecond: drawWindow.length,
  }),
  rendererInfo: () => view.rendererInfo(),
  replay: (format) => goalPaths.replay(format).text,
  exportPNG: async () => {
    const { canvas, toPNG } = await sceneImage();
    return toPNG(canvas);
  },
  embedCode: async () => {
    const e = await embedCodeOf(linkState(), model.chain.name);
    if (!e.ok) throw new RangeError(e.message);
    return e.code;
  },
  display: () => ({
    ...panel.displayed,
    lambdaMax: controls.displayed.lambdaMax,
    lambdaLabel: controls.lambdaLabel(),
    filterLambda: Number(
      filterArea.querySelector<HTMLElement>('.plot-widget')?.dataset.lambda ?? NaN,
    ),
    filterVersion: Number(
      filterArea.querySelector<HTMLElement>('.plot-widget')?.dataset.version ?? NaN,
    ),
    chartLabels: [...charts.labels],
    filterLabel: filterArea.querySelector<HTMLElement>('.plot-widget')?.dataset.dlsLabel ?? null,
    stepArrow: view.stepArrowOnScreen(),
    trailPoints: view.trailPoints(),
  }),
});

// ------------------------------------------------------------------ the frame loop
model.subscribe((s) => {
  goalPaths.recordGoal(s.goal ?? [0, 0, 0]);
});

function frame(now: number): void {
  requestAnimationFrame(frame);
  fpsWindow.push(now);
  while (fpsWindow.length > 0 && now - fpsWindow[0] > 1000) fpsWindow.shift();
  while (drawWindow.length > 0 && now - drawWindow[0] > 1000) drawWindow.shift();
  const t0 = performance.now();
  if (goalPaths.isPlaying && model.mode === 'live') goalPaths.advance();
  else if (model.wantsStep()) model.step(page.stepsPerFrame, FRAME_BUDGET_MS);
  const worked = performance.now() - t0;
  if (worked > 0.01) {
    frameMs.push(worked);
    if (frameMs.length > 240) frameMs.shift();
  }
  const s = model.state();
  if (view.draw(s)) {
    drawn++;
    drawWindow.push(now);
  }
  present?.update(s);
  if (s.version !== panelVersion && now - lastPanel >= 1000 / PANEL_HZ) {
    panel.update(s);
    views.update(s);
    challenges?.update(s);
    phone.update(s);
    controls.sync(s);
    $('btn-play').textContent = s.mode === 'live' ? 'Pause' : 'Play';
    charts.sync(s);
    charts.redraw();
    panelVersion = s.version;
    lastPanel = now;
  }
  frames++;
  if (frames % 15 === 0) {
    $('stats').textContent =
      `${s.chain.name}: ${s.chain.jointCount} joints${s.chain.coupled ? ` (${s.chain.n} coordinates)` : ''} · solver per frame p95 ${formatNumber(p95(frameMs), { digits: 3 })} ms · ${fpsWindow.length} fps (${drawWindow.length} drawn) · ${s.iterations} iterations${view.antialias ? '' : ' · software WebGL: antialiasing off'}`;
  }
  // ready once two frames have drawn the model's chain (a tree's parts load first)
  if (!readyDone && frames >= 2 && view.built) {
    readyDone = true;
    resolveReady();
  }
}

controls.sync(model.state());
notice.show(notices);
// embedded, the readouts of present mode (smaller) say what the scene does
if (embedded || new URLSearchParams(location.search).has('present')) void startPresent();
requestAnimationFrame(frame);

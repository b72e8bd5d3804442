/**
 * The character page (issue 12, item 5): a tree chain with one colour-coded, draggable goal per
 * effector, pins, and the stacked Jacobian's σ and κ. The page wires CharacterModel (the state)
 * to TreeView (the scene) and the panel; it computes no mathematics of its own. `window.ik`
 * exposes the state for DevTools and the end-to-end tests.
 *
 * ?preset=<ytree|doubley|humanoid|luxo> chooses the character (an unknown name: a notice, and
 * the humanoid); ?anim=… holds its keys (the compact form of src/model/animation/link.ts; a
 * tampered one: a notice naming it, and no keys). The timeline under the scene sets, moves and
 * deletes keys and plays the in-betweens at 24 or 30 fps with onion skins of the neighbouring keys;
 * the panel exports .glb (GLTFExporter, loaded when first used), CSV and JSON.
 * ?urdf=<address>&tips=<link>,…&base=fixed|floating opens a real robot from a URDF file of this
 * site instead (urdfBox.ts, loaded on demand, as is the panel's Real robot box): one goal per tip.
 */
import { browserStorage } from '../../widgets/storage.ts';
import type { PresentMode } from '../../widgets/present.ts';
import { SigmaBars } from '../../widgets/sigmaBars.ts';
import { describeTreeSettings, describeTreeStatus } from '../../model/describeTree.ts';
import { Legend, treeLegendEntries } from '../../widgets/sceneOverlay.ts';
import { checkNumber } from '../../model/options.ts';
import { MAX_ANIMATION_TIME } from '../../model/animation/animation.ts';
import './character.css';
import {
  CHARACTER_PRESETS,
  CharacterModel,
  type CharacterState,
  type CustomCharacter,
  POSE_PARAM,
} from '../../model/characterModel.ts';
import type { URDFBox, URDFLinkParams } from './urdfBox.ts';
import { Vector3 } from 'three';
import { formatNumber } from '../../model/format.ts';
import { Stage } from '../../scene/stage.ts';
import { TreeGoals, frameTree } from '../../scene/treeGoals.ts';
import { TreeView } from '../../scene/treeView.ts';
import { webglAvailable } from '../../scene/webgl.ts';
import {
  DARK_PLOT_COLORS,
  DARK_THEME,
  OKABE_ITO,
  PROJECTOR_PLOT_COLORS,
  PROJECTOR_THEME,
  cssColor,
  effectorColor,
} from '../../theme/palette.ts';
import {
  applyProjectorClass,
  initialProjector,
  projectorToggle,
} from '../../widgets/projectorToggle.ts';
import { filterFactorPlot } from '../../plots/filterFactor.ts';
import { type IKState, effectorContract } from '../../model/ikModel.ts';
import { Timeline } from '../../widgets/timeline.ts';
import { JacobianPattern } from '../../widgets/jacobianPattern.ts';
import { ANIMATION_PARAM, MAX_ANIMATION_LINK_LENGTH } from '../../model/animation/link.ts';
import {
  ANY_PRESET_KEY_HELP,
  type AnyPresetKey,
  FLOATING_ROOT_DOF,
  isTreePresetKey,
  parseAnyPresetKey,
  treeReach,
} from '../../solver/index.ts';
import { registerServiceWorker } from '../serviceWorker.ts';
import { joinClassIfAsked } from '../classroom.ts';

// the offline copy of the site (build/serviceWorker.ts), from this page as from the others
registerServiceWorker();
joinClassIfAsked();

const el = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const statusLine = el<HTMLParagraphElement>('status');
const presetSelect = el<HTMLSelectElement>('preset');
const tbody = el<HTMLTableElement>('effectors').tBodies[0];
// the σ bars of the playground's panel (one widget, one log scale)
const sigmaBars = new SigmaBars('sigma', 'Singular values of the stacked J');
el<HTMLDivElement>('sigma-box').append(sigmaBars.root);
const jinfo = el<HTMLParagraphElement>('jinfo');
const pinsFirst = el<HTMLInputElement>('pins-first');
const sceneBox = el<HTMLDivElement>('scene');

const params = new URLSearchParams(location.search);
const asked = params.get('preset');
let notice = '';
let initial: AnyPresetKey = 'humanoid';
if (asked !== null) {
  const key = parseAnyPresetKey(asked);
  if (key !== null) initial = key;
  else
    notice = `There is no character "${asked.slice(0, 40)}" (preset must be ${ANY_PRESET_KEY_HELP}): showing the humanoid. `;
}

const model = new CharacterModel(initial);
const animParam = params.get(ANIMATION_PARAM);
/** A real robot from the link (urdf=…): the link's keys and pose wait until it is read. */
const urdfParam = params.get('urdf');
/** The link's keys, onto the character shown. */
function loadLinkKeys(): void {
  if (animParam === null) return;
  try {
    model.loadAnimationLink(animParam);
  } catch (e) {
    notice += `The link's keys were not loaded (${e instanceof Error ? e.message : String(e)}): starting with none. `;
  }
}
if (urdfParam === null) loadLinkKeys();

// ---- the keys kept in this browser, per character (localStorage; a link's keys come first)

/** The localStorage key of a character's keys (the animation JSON). */
const KEYS_STORAGE = (preset: string) => `ik-character-keys-${preset}`;
/** The animation last saved (by identity: the model makes a new one at every change of the keys). */
let savedAnimation: unknown = null;
/** While a character is switched, the model's passing states are not saved (they would erase the keys kept). */
let switching = false;
/** Keep the keys of the character shown (none: forget them). Blocked or full storage: nothing kept, nothing thrown. */
function saveKeys(): void {
  if (switching || model.animation === savedAnimation) return;
  savedAnimation = model.animation;
  const key = KEYS_STORAGE(model.state().preset);
  try {
    if (model.animation.keys.length) browserStorage()?.setItem(key, model.animationJSON());
    else browserStorage()?.removeItem(key);
  } catch {
    // the keys stay on the page; Save JSON still works
  }
}
/** The keys this browser kept for the character shown, if any (a bad copy is dropped, with a notice). */
function restoreKeys(): void {
  const preset = model.state().preset;
  let text: string | null;
  try {
    text = browserStorage()?.getItem(KEYS_STORAGE(preset)) ?? null;
  } catch {
    text = null;
  }
  if (text === null) return;
  try {
    model.loadAnimation(text);
    notice += `Restored the ${model.animation.keys.length} keys of ${preset} kept in this browser. `;
  } catch (e) {
    notice += `The keys of ${preset} kept in this browser were not loaded (${e instanceof Error ? e.message : String(e)}). `;
  }
  savedAnimation = model.animation;
}
if (animParam === null && urdfParam === null) restoreKeys();
// the pose of a shared link (Copy link writes it): after the keys, so that it is the pose shown
const poseParam = params.get(POSE_PARAM);
function loadLinkPose(): void {
  if (poseParam === null) return;
  try {
    model.loadPoseLink(poseParam);
  } catch (e) {
    notice += `The link's pose was not loaded (${e instanceof Error ? e.message : String(e)}): showing the home pose. `;
  }
}
if (urdfParam === null) loadLinkPose();
// the characters (trees) first, then the serial chains (a tree with one effector, the tool)
{
  const groups = [
    { label: 'characters (several effectors)', keys: CHARACTER_PRESETS.filter(isTreePresetKey) },
    {
      label: 'chains (one effector)',
      keys: [
        ...CHARACTER_PRESETS.filter((k) => !isTreePresetKey(k)),
        ...(CHARACTER_PRESETS.includes(initial) ? [] : [initial]),
      ],
    },
  ];
  for (const g of groups) {
    const group = document.createElement('optgroup');
    group.label = g.label;
    for (const p of g.keys) group.append(new Option(p, p, p === initial, p === initial));
    presetSelect.append(group);
  }
}

let stage: Stage | null = null;
let legend: Legend | null = null;
let view: TreeView | null = null;
/** The onion skins: the keys before (blue) and after (vermillion) the playhead. */
let onionBefore: TreeView | null = null;
let onionAfter: TreeView | null = null;
/** The onion frames the ghosts last drew (a new scene draws them again). */
let drawnOnion: { before: Float64Array | null; after: Float64Array | null } = {
  before: null,
  after: null,
};
const timeline = new Timeline({
  setKey: () => {
    try {
      model.setKey();
    } catch (e) {
      fail(e);
    }
  },
  deleteKey: (i) => {
    try {
      model.deleteKey(i);
    } catch (e) {
      fail(e);
    }
  },
  moveKey: (i, f) => model.moveKey(i, f),
  // the playback clock restarts from the new frame after a seek or a new frame rate
  seek: (f) => {
    model.seek(f);
    clock = null;
  },
  play: (on) => {
    model.setPlaying(on);
    clock = null;
  },
  setFps: (f) => {
    try {
      model.setFps(f);
    } catch (e) {
      fail(e);
      timeline.render(model.state().timeline);
    }
    clock = null;
  },
  setInterp: (i, k) => {
    try {
      model.setInterp(i, k);
    } catch (e) {
      fail(e);
      timeline.render(model.state().timeline);
    }
  },
  setOnion: (on) => model.setOnion(on),
  error: (m) => say(m),
});
el<HTMLDivElement>('timeline').append(timeline.element);
// the filter-factor plot of both other pages, fed the stacked J's σ and λ: it reads the state's
// chain (σ's units), method, λ (set and used), safeguards, σ and status, which this adapter gives it
const filterListeners = new Set<() => void>();
// projector mode (light, high contrast, large type), live: the scene and the plot are made again
let projector = initialProjector(location.search);
applyProjectorClass(projector);
const sceneTheme = () => (projector ? PROJECTOR_THEME : DARK_THEME);
let filterPlot = makeFilterPlot();
function makeFilterPlot() {
  return filterFactorPlot({
    el: el<HTMLDivElement>('filter'),
    options: new Map([
      ['height', '190'],
      ['hz', '15'],
      ['points', 'the stacked J’s σᵢ'],
    ]),
    figure: null,
    source: {
      state: () => {
        const s = model.state();
        return {
          chain: s.chain,
          method: 'dls',
          lambda: s.lambda,
          safeguards: s.errorScaledDamping ? ['error-scaled-damping'] : [],
          lastStep: null,
          record: { sigma: s.sigma, lambda: s.lambdaUsed },
          status: s.status,
        } as unknown as IKState;
      },
      subscribe: (cb) => {
        filterListeners.add(cb);
        return () => filterListeners.delete(cb);
      },
    },
    colors: projector ? PROJECTOR_PLOT_COLORS : DARK_PLOT_COLORS,
    reducedMotion: matchMedia('(prefers-reduced-motion: reduce)').matches,
  });
}
model.subscribe(() => filterListeners.forEach((f) => f()));
el('header-actions').append(
  projectorToggle({
    on: projector,
    onChange: (on) => {
      projector = on;
      applyProjectorClass(on);
      filterPlot.dispose();
      filterPlot = makeFilterPlot();
      buildScene();
      render(model.state());
    },
  }),
);
const errorScaled = el<HTMLInputElement>('error-scaled');
errorScaled.addEventListener('change', () => model.setErrorScaledDamping(errorScaled.checked));
const pattern = new JacobianPattern();
el<HTMLDivElement>('jpattern').append(pattern.element);
/** A message in the status line until the next change (errors that say what to do). */
let message = '';
function say(m: string): void {
  message = m;
  statusLine.textContent = `${notice}${m}`;
}
/** The goals' input: drags, the nearest goal, click to pin, the keyboard (scene/treeGoals.ts). */
let goals: TreeGoals | null = null;
/** What the panel last rendered (ik.display(), so the tests can hold the screen against the state). */
const shown = {
  version: 0,
  status: '',
  /** The status's code and short words (describeTreeStatus). */
  statusCode: '',
  statusShort: '',
  kappa: '',
  /** κ, σ and λ as numbers, as shown (the text above rounds them). */
  kappaValue: 0,
  sigmaValues: [] as number[],
  lambdaShown: 0,
  lambdaIs: 'set' as 'set' | 'used',
  method: 'dls',
  sigma: [] as string[],
  effectors: [] as { name: string; error: string; status: string; pinned: boolean }[],
  pattern: '',
  zeros: 0,
};

function buildScene(): void {
  goals?.dispose();
  goals = null;
  view?.dispose();
  onionBefore?.dispose();
  onionAfter?.dispose();
  stage?.dispose();
  const s = model.state(),
    chain = s.chain;
  const theme = sceneTheme();
  // the floor grid's cells from the character's longest limb (treeReach), not chain.scale, the sum
  // of every branch (4.75 m on the humanoid, whose longest path is 1.28 m: its cells were 0.95 m,
  // and a quadruped's so coarse that no line passed near its feet)
  stage = new Stage(sceneBox, theme, treeReach(chain));
  stage.renderer.domElement.setAttribute(
    'aria-label',
    `${chain.name}: a tree of ${chain.jointCount} joints${chain.coupled ? ` (${chain.n} coordinates: the others follow, mimic)` : ''} with ${chain.effectors.count} effectors and their goals. Keys 1 to ${Math.min(9, chain.effectors.count)} choose a goal, arrows and Page Up/Down move it, P pins or unpins its effector.`,
  );
  view = new TreeView(chain, theme);
  onionBefore = new TreeView(chain, theme, { color: OKABE_ITO.skyBlue, opacity: 0.28 });
  onionAfter = new TreeView(chain, theme, { color: OKABE_ITO.vermillion, opacity: 0.28 });
  onionBefore.group.visible = onionAfter.group.visible = false;
  drawnOnion = { before: null, after: null };
  stage.scene.add(onionBefore.group, onionAfter.group, view.group);
  legend?.dispose();
  legend = new Legend(sceneBox);
  legend.update(treeLegendEntries(chain));
  const fitted = view;
  stage.beforeRender.push((camera, h) => fitted.beforeDraw(camera, h));
  frameTree(stage, s.frames, chain.frameCount, chain.planar);
  // the floor under the character as it starts (its lowest joint or effector drawn: a foot's
  // sole; the floating root's six frames, at the world's origin, are not drawn), not through its
  // root at z = 0 (a humanoid's pelvis)
  let floor = Infinity;
  for (let f = chain.root === 'floating' ? FLOATING_ROOT_DOF : 0; f < chain.frameCount; f++)
    floor = Math.min(floor, s.frames[16 * f + 14]);
  stage.setFloor(floor);
  // the new character's input: the keyboard's goal the first, no drag or pick
  goals = new TreeGoals(stage, view, chain, {
    setGoal: (name, p) => model.setGoal(name, p),
    pin: (name, on) => model.pin(name, on),
    isPinned: (name) => model.isPinned(name),
    onKeyGoal: (name) => {
      statusLine.textContent = `${notice}Keys move the goal of ${name}. ${shown.status}`;
    },
  });
  stage.renderer.domElement.addEventListener('keydown', (ev) => {
    if (goals?.key(ev)) ev.preventDefault();
  });
  buildTable();
}

function buildTable(): void {
  tbody.replaceChildren();
  model.effectorNames().forEach((name, e) => {
    const tr = tbody.insertRow();
    const th = document.createElement('th');
    th.scope = 'row';
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = cssColor(effectorColor(e));
    th.append(sw, name);
    tr.append(th);
    tr.insertCell();
    tr.insertCell();
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.setAttribute('aria-label', `Pin ${name}`);
    box.addEventListener('change', () => model.pin(name, box.checked));
    tr.insertCell().append(box);
  });
}

function render(s: CharacterState): void {
  if (!view || !stage) return;
  // a new character: a scene of its own first (the old one has the old chain's joints)
  if (view.chain !== s.chain) buildScene();
  // the heading's words for it (a serial chain has one goal)
  const sub = document.querySelector('h1 .sub');
  if (sub)
    sub.textContent =
      s.effectors.length > 1
        ? '— several goals, one stacked Jacobian'
        : '— one goal on a chain, the same solver';
  if (!view || !stage) return;
  view.update(s.frames);
  s.effectors.forEach((f, e) => {
    view!.setGoal(e, f.goal);
    view!.setPinned(e, f.pinned);
  });
  // the status and settings sentences of describe.ts, as on the playground
  const st = describeTreeStatus(s);
  const sentence = st.sentence.charAt(0).toUpperCase() + st.sentence.slice(1);
  shown.status = `${sentence}. ${describeTreeSettings(s)}`;
  shown.statusCode = st.code;
  shown.statusShort = st.short;
  // (the live region is written only when its text changes)
  const line = notice + (message ? `${message} ` : '') + shown.status;
  if (statusLine.textContent !== line) statusLine.textContent = line;
  message = '';
  // the timeline and its onion skins
  const tl = s.timeline;
  timeline.render(tl);
  // (the model keeps the same arrays until the skins change: draw them again only then)
  onionBefore!.group.visible = !!tl.onion.before;
  onionAfter!.group.visible = !!tl.onion.after;
  if (tl.onion.before && tl.onion.before !== drawnOnion.before)
    onionBefore!.update(tl.onion.before);
  if (tl.onion.after && tl.onion.after !== drawnOnion.after) onionAfter!.update(tl.onion.after);
  drawnOnion = tl.onion;
  shown.effectors = s.effectors.map((f) => ({
    name: f.name,
    error: formatNumber(f.error, { digits: 2 }),
    status: f.status,
    pinned: f.pinned,
  }));
  shown.effectors.forEach((f, e) => {
    const row = tbody.rows[e];
    row.cells[1].textContent = `${f.error} m`;
    row.cells[2].textContent = f.pinned ? `${f.status} (pinned)` : f.status;
    (row.cells[3].firstChild as HTMLInputElement).checked = f.pinned;
  });
  shown.kappa = formatNumber(s.kappa, { digits: 3 });
  // λ: the last step's (error-scaled, it is smaller than the λ set), or the λ set when no step ran
  // (with Pins first each level fades its own λ: the λ set is shown)
  const used = s.status === 'running' && s.errorScaledDamping && !s.pinsFirst;
  const lam = used ? s.lambdaUsed : s.lambda;
  shown.kappaValue = s.kappa;
  shown.sigmaValues = Array.from(s.sigma);
  shown.lambdaShown = lam;
  shown.lambdaIs = used ? 'used' : 'set';
  shown.method = s.method;
  shown.version = s.version;
  jinfo.textContent = `J is ${s.rows} × ${s.chain.n}: ${s.rowBlocks.map((b) => `${b.rows} rows for ${b.name}`).join(', ')}. κ = σ_max/σ_min = ${shown.kappa}; λ ${used ? 'used' : 'set'} = ${formatNumber(lam, { digits: 3 })}.`;
  const names = model.effectorNames();
  pattern.render({
    J: s.J,
    rows: s.rows,
    n: s.chain.n,
    blocks: s.rowBlocks.map((b) => ({
      ...b,
      color: cssColor(effectorColor(names.indexOf(b.name))),
    })),
  });
  shown.pattern = pattern.summary;
  shown.zeros = pattern.zeros;
  shown.sigma = sigmaBars.update(s.sigma, (x) => formatNumber(x, { digits: 3 }));
  stage.render();
}

model.subscribe(render);
model.subscribe(saveKeys);
presetSelect.addEventListener('change', () => {
  notice = '';
  const robot = robots.get(presetSelect.value);
  if (robot) showRobot(robot.custom, robot.link);
  else switchPreset(presetSelect.value as AnyPresetKey);
});

// ---- real robots (URDF): the box and the link's urdf= load urdfBox.ts on demand

/** The URDF robots opened on this page, by character key: the character and its link's fields. */
const robots = new Map<string, { custom: CustomCharacter; link: URDFLinkParams }>();
/** The select's group of the robots opened. */
let robotGroup: HTMLOptGroupElement | null = null;
/** Show a URDF robot (the box's load): its keys from this browser, its entry in the select. */
function showRobot(custom: CustomCharacter, link: URDFLinkParams, restore = true): void {
  saveKeys();
  switching = true;
  try {
    model.setCustomCharacter(custom);
    notice = '';
    if (restore) restoreKeys();
  } finally {
    switching = false;
  }
  robots.set(custom.key, { custom, link });
  if (!robotGroup) {
    robotGroup = document.createElement('optgroup');
    robotGroup.label = 'real robots (URDF)';
    presetSelect.prepend(robotGroup);
  }
  robotGroup.replaceChildren(
    ...[...robots.values()].map((r) => new Option(`${r.custom.chain.name} (URDF)`, r.custom.key)),
  );
  presetSelect.value = custom.key;
  showDropped();
  render(model.state());
}
const urdfBox = el<HTMLDetailsElement>('urdf-box');
let urdfLoader: Promise<URDFBox> | null = null;
const openURDFBox = () =>
  (urdfLoader ??= import('./urdfBox.ts').then((m) => new m.URDFBox(urdfBox, showRobot)));
urdfBox.addEventListener('toggle', () => {
  if (urdfBox.open) void openURDFBox();
});
// the Open buttons wait for the box's code (a click as the box opens is not lost)
el('urdf-open-bundled').addEventListener(
  'click',
  () => void openURDFBox().then((b) => b.openBundled()),
);
el('urdf-open').addEventListener('click', () => void openURDFBox().then((b) => b.openFields()));
if (urdfParam !== null)
  void openURDFBox().then(async (box) => {
    // the link's keys and pose are the robot's: loaded once it is shown (its stored keys not)
    if (!(await box.openLink(params, animParam === null))) return;
    loadLinkKeys();
    loadLinkPose();
    render(model.state());
  });
/** Another character: its own keys from this browser; the old one's set aside (Undo) and kept. */
function switchPreset(p: AnyPresetKey): void {
  saveKeys();
  switching = true;
  try {
    model.setPreset(p);
    presetSelect.value = p;
    restoreKeys();
  } finally {
    switching = false;
  }
  showDropped();
  render(model.state());
}
el<HTMLButtonElement>('btn-reset').addEventListener('click', () => model.reset());
// Present: the scene fills the window with large readouts (the playground's widget); Esc leaves.
// Its code loads when first asked for (its button, ?present); the widget then takes the clicks
let present: PresentMode | null = null;
async function startPresent(): Promise<void> {
  if (present) return;
  const { PresentMode } = await import('../../widgets/present.ts');
  present ??= new PresentMode(
    el<HTMLButtonElement>('btn-present'),
    sceneBox,
    [
      ['goals', 'goals reached'],
      ['kappa', 'κ'],
      ['err', '√Σ‖G − E‖²'],
      ['status', 'status'],
    ],
    () => stage?.resize(),
  );
  present.set(true);
  showPresent(model.state());
}
el<HTMLButtonElement>('btn-present').hidden = false;
el<HTMLButtonElement>('btn-present').addEventListener('click', () => void startPresent(), {
  once: true,
});
if (params.has('present')) void startPresent();
document.addEventListener('keydown', (e) => {
  if (e.key === 'Escape' && present?.active) present.set(false);
});
/** The readouts of the state shown (from the frame loop: also right after Present is pressed). */
function showPresent(s: CharacterState): void {
  if (!present?.wants(s.version)) return;
  const reached = s.effectors.filter((e) => e.status === 'reached').length;
  present.show(
    s.version,
    {
      goals: `${reached} of ${s.effectors.length}`,
      kappa: formatNumber(s.record.kappa, { digits: 4 }),
      err: formatNumber(s.record.positionError, { digits: 4 }),
      status: describeTreeStatus(s).short,
    },
    s.status,
  );
}
// Reset view: the camera only, framing the character as it stands now
el<HTMLButtonElement>('btn-reset-view').addEventListener('click', () => {
  const s = model.state();
  if (stage) frameTree(stage, s.frames, s.chain.frameCount, s.chain.planar);
});
// a preset change sets the keys aside: say so, with Undo (they are also kept in this browser)
const keysNotice = el<HTMLParagraphElement>('keys-notice');
function showDropped(): void {
  const d = model.droppedKeys();
  keysNotice.hidden = d === null;
  if (d)
    el('keys-notice-text').textContent =
      `The ${d.keys} key${d.keys === 1 ? '' : 's'} of ${d.preset} were set aside (a key is a pose of one character).`;
}
el<HTMLButtonElement>('btn-undo-preset').addEventListener('click', () => {
  saveKeys();
  notice = '';
  switching = true;
  let back: boolean;
  try {
    back = model.undoPresetChange();
  } finally {
    switching = false;
  }
  if (back) {
    presetSelect.value = model.state().preset;
    saveKeys();
    say(`Back to ${model.state().preset} and its keys.`);
  }
  showDropped();
});
pinsFirst.addEventListener('change', () => model.setPinsFirst(pinsFirst.checked));

// the frame loop: a few iterations per frame while the solver runs, then idle
let clock: { t0: number; f0: number } | null = null;
function frame(now: number): void {
  // the next frame first: an error below must not stop the loop
  requestAnimationFrame(frame);
  // in-betweens a seek waits for: a budget a frame (the page stays live however heavy they are;
  // during playback, playTo's seek takes that frame's budget itself)
  if (!model.isPlaying) model.pump();
  if (model.isPlaying) {
    // playback at the animation's frame rate, whatever the display's
    clock ??= { t0: now, f0: model.frame };
    model.playTo(clock.f0 + ((now - clock.t0) / 1000) * model.fps);
  } else {
    clock = null;
    // up to 4 iterations a frame, one snapshot (and one SVD for σ) a frame
    if (model.running) model.stepFrame(4);
  }
  // the model's changes draw in render(); a new view (orbit, zoom, a resize, the canvas's first
  // size after the layout, a restored context) draws here: before, the scene stayed blank at load
  stage?.renderIfChanged(false);
  showPresent(model.state());
}

// the files: downloads of what the model writes, and a JSON file read back
function download(name: string, data: BlobPart, type: string): void {
  const url = URL.createObjectURL(new Blob([data], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
async function exportGLB(): Promise<ArrayBuffer> {
  const sm = model.sampled();
  if (sm.times.length === 0)
    throw new RangeError('Set at least one key first: the .glb holds the keyed animation.');
  const { exportAnimationGLB } = await import('../../scene/gltf/exportGLB.ts');
  return exportAnimationGLB(model.state().chain, sm.times, sm.thetas, {
    name: `${model.state().preset} animation`,
  });
}
const fail = (e: unknown) => say(e instanceof Error ? e.message : String(e));
el<HTMLButtonElement>('btn-glb').addEventListener('click', () => {
  exportGLB().then((b) => download(`${model.state().preset}.glb`, b, 'model/gltf-binary'), fail);
});
el<HTMLButtonElement>('btn-csv').addEventListener('click', () => {
  try {
    if (!model.state().timeline.keys.length)
      throw new RangeError(
        'Set at least one key first: the CSV holds θ(t) of the keyed animation.',
      );
    download(`${model.state().preset}.csv`, model.animationCSV(), 'text/csv');
  } catch (e) {
    fail(e);
  }
});
el<HTMLButtonElement>('btn-save').addEventListener('click', () =>
  download(`${model.state().preset}-animation.json`, model.animationJSON(), 'application/json'),
);
el<HTMLInputElement>('file-load').addEventListener('change', async (ev) => {
  const input = ev.target as HTMLInputElement,
    file = input.files?.[0];
  input.value = '';
  if (!file) return;
  try {
    model.loadAnimation(await file.text());
    say(`Loaded ${file.name.slice(0, 60)}.`);
  } catch (e) {
    say(
      `${file.name.slice(0, 60)} was not loaded (the keys you had stay): ${e instanceof Error ? e.message : String(e)}`,
    );
  }
});
function linkURL(): string | null {
  const code = model.animationLink();
  const u = new URL(location.href);
  u.search = '';
  const s = model.state();
  const robot = s.custom ? robots.get(s.preset) : undefined;
  if (robot) {
    u.searchParams.set('urdf', robot.link.address);
    u.searchParams.set('tips', robot.link.tips.join(','));
    u.searchParams.set('base', robot.link.base);
  } else u.searchParams.set('preset', s.preset);
  if (code) u.searchParams.set(ANIMATION_PARAM, code);
  u.searchParams.set(POSE_PARAM, model.poseLink());
  return code === null && model.state().timeline.keys.length ? null : u.href;
}
el<HTMLButtonElement>('btn-link').addEventListener('click', () => {
  const href = linkURL();
  if (href === null) {
    say(
      `These keys do not fit in a link (over ${MAX_ANIMATION_LINK_LENGTH} characters): use Save JSON instead.`,
    );
    return;
  }
  if (!navigator.clipboard) {
    say(`Copy this link: ${href}`);
    return;
  }
  navigator.clipboard.writeText(href).then(
    () => say('Link copied.'),
    () => say(`Copy this link: ${href}`),
  );
});

declare global {
  interface Window {
    ik: unknown;
  }
}
/** A time in seconds given to ik: a finite number from 0 to the animation format's 600 s, not a string. */
function seconds(t: unknown, field: string): number {
  return checkNumber(t, field, 0, MAX_ANIMATION_TIME);
}
window.ik = {
  /** The effectors: names, positions, goals, errors, statuses, pins. */
  effectors: () => model.state().effectors.map((f) => ({ ...f })),
  setGoal: (name: string, p: [number, number, number]) => model.setGoal(name, p),
  pin: (name: string, on: boolean = true) => model.pin(name, on),
  setPreset: (p: AnyPresetKey) => switchPreset(p),
  /** Open a URDF file of this site with its tips and base (the box's Open); whether it opened. */
  openURDF: async (address: string, tips?: string[], base?: 'fixed' | 'floating') =>
    (await openURDFBox()).open(address, tips, base),
  setPinsFirst: (on: boolean) => {
    model.setPinsFirst(on);
    pinsFirst.checked = on;
  },
  setErrorScaledDamping: (on: boolean) => {
    model.setErrorScaledDamping(on);
    errorScaled.checked = on;
  },
  /** The keys: time (s), frame, in-between. */
  keys: () => model.state().timeline.keys.map((k) => ({ ...k })),
  /** A key at time t (s; default the playhead's) with the pose shown. */
  addKey: (t?: number) =>
    model.setKey(t === undefined ? model.frame : Math.round(seconds(t, 't') * model.fps)),
  deleteKey: (i: number) => model.deleteKey(i),
  moveKey: (i: number, t: number) => model.moveKey(i, Math.round(seconds(t, 't') * model.fps)),
  setInterp: (i: number, interp: 'linear' | 'spline' | 'goals') => model.setInterp(i, interp),
  /** The playhead to time t (s). */
  seek: (t: number) => model.seek(Math.round(seconds(t, 't') * model.fps)),
  play: (on: boolean = true) => {
    model.setPlaying(on);
    clock = null;
  },
  timeline: () => {
    const t = model.state().timeline;
    return {
      fps: t.fps,
      frame: t.frame,
      length: t.length,
      playing: t.playing,
      keyAtPlayhead: t.keyAtPlayhead,
      onion: { before: !!t.onion.before, after: !!t.onion.after },
      sampling: t.sampling ? { ...t.sampling } : null,
    };
  },
  /** Every frame: times and θ (frames × n). */
  sampled: () => {
    const sm = model.sampled();
    return {
      times: Array.from(sm.times),
      thetas: Array.from(sm.thetas),
      n: sm.n,
      ikError: Array.from(sm.ikError),
    };
  },
  exportGLTF: () => exportGLB(),
  animationJSON: () => model.animationJSON(),
  loadAnimation: (text: string) => model.loadAnimation(text),
  csv: () => model.animationCSV(),
  link: () => linkURL(),
  /** Iterate until the solver stops (tests). */
  settle: () => model.settle(),
  /**
   * The state, with the playground's contract (version, preset, θ, method, lambdaMax, tolerance,
   * safeguards, record {status, kappa, sigma, lambda, positionError, trackingError, dThetaNorm})
   * and the goals: effectors [{name, position, goal, error, status, pinned}]; and the stacked J.
   */
  state: () => {
    const s = model.state();
    return {
      version: s.version,
      preset: s.preset,
      custom: s.custom,
      n: s.chain.n,
      theta: Array.from(s.theta),
      method: s.method,
      lambdaMax: s.lambda,
      tolerance: s.tolerance,
      safeguards: [...s.safeguards],
      record: {
        status: s.record.status,
        kappa: s.record.kappa,
        sigma: Array.from(s.record.sigma),
        lambda: s.record.lambda,
        positionError: s.record.positionError,
        trackingError: s.record.trackingError,
        dThetaNorm: s.record.dThetaNorm,
      },
      effectors: s.effectors.map(effectorContract),
      pinsFirst: s.pinsFirst,
      rows: s.rows,
      sigma: Array.from(s.sigma),
      kappa: s.kappa,
      status: s.status,
      iteration: s.iteration,
      rowBlocks: s.rowBlocks,
      J: Array.from(s.J),
    };
  },
  /** Where effector `name` (or its goal) is drawn, in the page's CSS pixels (tests click there). */
  screenPosition: (name: string, what: 'effector' | 'goal' = 'effector') => {
    if (!stage || !view) return null;
    const e = model.effectorNames().indexOf(name);
    if (e < 0) throw new RangeError(`no effector named ${JSON.stringify(String(name))}`);
    const s = model.state().effectors[e],
      p = stage.toScreen(new Vector3(...(what === 'goal' ? s.goal : s.position)));
    return [p.x, p.y];
  },
  /** What the panel last rendered. */
  display: () => JSON.parse(JSON.stringify(shown)),
  /** The floor grid's height (world z): the character's lowest point as it started. */
  floor: () => stage?.floor ?? null,
};

if (!webglAvailable()) {
  statusLine.textContent =
    'This page needs WebGL, which this browser has turned off or does not have. Turn on hardware acceleration, or try another browser.';
} else {
  buildScene();
  render(model.state());
  requestAnimationFrame(frame);
}

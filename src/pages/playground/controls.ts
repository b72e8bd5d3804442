/**
 * The playground's panel (lil-gui): chain, method, λ, mode, the Safeguards group, display
 * toggles, compare, orientation goal, the largest step, the tolerance and the iterations per
 * frame. Every control calls a model setter (or a page action); `sync` reads the model's state
 * back into every control in one place, so nothing the panel shows can go stale.
 */
import GUI, { type Controller, type NumberController } from 'lil-gui';
import type { IKModel, IKState } from '../../model/ikModel.ts';
import { formatNumber } from '../../model/format.ts';
import {
  IK_METHODS,
  LAMBDA_SLIDER_STEPS,
  MAX_STEP_RANGE,
  MAX_STEPS_PER_FRAME,
  METHOD_NAMES,
  MODES,
  type Mode,
  SAFEGUARDS,
  type Safeguard,
  TOLERANCE_EXPONENTS,
  lambdaFromSlider,
  sliderFromLambda,
  toleranceFor,
} from '../../model/options.ts';
import {
  SAFEGUARD_INFO,
  FIXED_PRESETS,
  JOINT_PRISMATIC,
  SNAKE_DEFAULT_LINKS,
  TREE_PRESET_NAMES,
} from '../../solver/index.ts';
import type { DisplayToggles } from './view.ts';
import { type AccessibleSlider, makeSliderAccessible } from '../../widgets/sliderKeys.ts';

/** The joint sliders' folder, for a chain of hinges. */
const JOINTS_FOLDER_TITLE = 'Joint angles Θ (forward kinematics by hand)';

/** What the panel asks of the page beyond the model. */
export interface PanelActions {
  /** Switch to a preset key, or 'custom' (the last chain loaded from JSON). */
  setChain(key: string): void;
  setOrientationGoal(on: boolean): void;
  /** Something the scene shows changed (a display toggle). */
  redraw(): void;
  clearTrail(): void;
  /** A message for the notice line. */
  notify?(message: string): void;
}

/** Page settings the panel owns (not the solver's): display toggles and iterations per frame. */
export interface PageSettings extends DisplayToggles {
  stepsPerFrame: number;
  toleranceExp: number;
  /** The largest ‖dX‖ as a fraction of the reach (kept across chain switches). */
  maxStep: number;
}

/** Joint sliders are made for chains of at most this many joints (a 100-link snake would fill the panel). */
export const MAX_JOINT_SLIDERS = 12;

/** The max-step slider: positions 0 … MAX_STEP_POSITIONS on a log scale over MAX_STEP_RANGE. */
const MAX_STEP_POSITIONS = 300;
const L0 = Math.log10(MAX_STEP_RANGE[0]),
  L1 = Math.log10(MAX_STEP_RANGE[1]);
function maxStepFromPosition(t: number): number {
  return Math.min(MAX_STEP_RANGE[1], 10 ** (L0 + ((L1 - L0) * t) / MAX_STEP_POSITIONS));
}
function positionFromMaxStep(f: number): number {
  return Math.max(
    0,
    Math.min(
      MAX_STEP_POSITIONS,
      Math.round(((Math.log10(f) - L0) / (L1 - L0)) * MAX_STEP_POSITIONS),
    ),
  );
}

export class Controls {
  readonly gui: GUI;
  private readonly values = {
    chain: 'planar3',
    method: 'dls' as string,
    lambda: 0,
    mode: 'live' as Mode,
    compare: false,
    orientation: false,
    maxStep: 1,
    toleranceExp: -7,
    stepsPerFrame: MAX_STEPS_PER_FRAME,
    ellipsoid: true,
    singular: false,
    trail: true,
    frames: false,
    planarView: true,
    safeguards: Object.fromEntries(SAFEGUARDS.map((s) => [s, false])) as Record<Safeguard, boolean>,
  };
  private chainCtl: Controller;
  private readonly lambdaCtl: Controller;
  private readonly maxStepCtl: Controller;
  /** The orientation goal's toggle (off for a tree: its goals are pinned, one by one). */
  private readonly orientationCtl: Controller;
  /** The log sliders as keyboard sliders (lil-gui's own input is hidden for them). */
  private readonly lambdaSlider: AccessibleSlider;
  private readonly maxStepSlider: AccessibleSlider;
  private readonly safeguardCtls = new Map<Safeguard, Controller>();
  readonly safeguardsFolder: GUI;
  readonly pathFolder: GUI;
  private chainKeys: string[];
  /** What the panel last showed (for display()). */
  readonly displayed = { lambdaMax: NaN, method: '', safeguards: [] as Safeguard[] };

  constructor(
    container: HTMLElement,
    private readonly model: IKModel,
    readonly page: PageSettings,
    private readonly actions: PanelActions,
  ) {
    const v = this.values;
    Object.assign(v, {
      stepsPerFrame: page.stepsPerFrame,
      toleranceExp: page.toleranceExp,
      ellipsoid: page.ellipsoid,
      singular: page.singular,
      trail: page.trail,
      frames: page.frames,
      planarView: page.planarView,
    });
    this.gui = new GUI({ container, title: 'Controls' });
    const gui = this.gui;
    this.chainKeys = [
      ...FIXED_PRESETS,
      `snake-${SNAKE_DEFAULT_LINKS}`,
      ...TREE_PRESET_NAMES,
      'custom',
    ];
    this.chainCtl = gui
      .add(v, 'chain', this.chainKeys)
      .name('chain')
      .onChange((k: string) => actions.setChain(k));
    gui
      .add(v, 'method', Object.fromEntries(IK_METHODS.map((m) => [METHOD_NAMES[m], m])))
      .name('method (d: DLS ↔ pinv)')
      .onChange((m: string) => this.apply(() => model.setMethod(m as never)));
    this.lambdaCtl = gui
      .add(v, 'lambda', 0, LAMBDA_SLIDER_STEPS, 1)
      .name('λ')
      .onChange((t: number) => this.apply(() => model.setLambda(lambdaFromSlider(t, model.chain))));
    this.lambdaCtl.domElement.classList.add('log-slider');
    // its text input is hidden (a log scale reads badly as slider positions): the slider itself
    // takes the focus and the arrow keys, and says λ in words
    this.lambdaSlider = makeSliderAccessible(
      (this.lambdaCtl as NumberController).$slider,
      'λ, the damping of damped least squares',
      { min: 0, max: LAMBDA_SLIDER_STEPS, step: 1, page: 20 },
      () => v.lambda,
      (t) => this.lambdaCtl.setValue(t),
    );
    gui
      .add(v, 'mode', MODES)
      .name('mode')
      .onChange((m: Mode) => this.apply(() => model.setMode(m)));
    this.safeguardsFolder = gui.addFolder('Safeguards (off: the lecture’s iteration)');
    for (const s of SAFEGUARDS) {
      const info = SAFEGUARD_INFO[s];
      const c = this.safeguardsFolder
        .add(v.safeguards, s)
        .name(info.label)
        .onChange((on: boolean) => this.apply(() => model.setSafeguard(s, on)));
      c.domElement.title = `${info.doc}${info.methods.length < IK_METHODS.length ? ` (${info.methods.join(', ')} only)` : ''}`;
      c.domElement.dataset.safeguard = s;
      this.safeguardCtls.set(s, c);
    }
    gui
      .add(v, 'compare')
      .name('compare a second method (c)')
      .onChange((on: boolean) => this.apply(() => model.setCompare(on ? 'auto' : 'off')));
    this.orientationCtl = gui
      .add(v, 'orientation')
      .name('orientation goal (o)')
      .onChange((on: boolean) => actions.setOrientationGoal(on));
    // on a log scale from MAX_STEP_RANGE[0] to [1] of the reach
    this.maxStepCtl = gui.add(v, 'maxStep', 0, MAX_STEP_POSITIONS, 1).onChange((t: number) => {
      page.maxStep = maxStepFromPosition(t);
      this.apply(() => model.setMaxStep(page.maxStep * model.chain.scale));
    });
    this.maxStepCtl.domElement.classList.add('log-slider');
    this.maxStepSlider = makeSliderAccessible(
      (this.maxStepCtl as NumberController).$slider,
      'largest step max ‖dX‖, as a fraction of the chain’s length s (its reach when every joint is a hinge)',
      { min: 0, max: MAX_STEP_POSITIONS, step: 1, page: 15 },
      () => v.maxStep,
      (t) => this.maxStepCtl.setValue(t),
    );
    gui
      .add(v, 'toleranceExp', TOLERANCE_EXPONENTS[0], TOLERANCE_EXPONENTS[1], 1)
      .name('tolerance 10^')
      .onChange((e: number) => {
        page.toleranceExp = e;
        this.apply(() => model.setTolerance(toleranceFor(model.chain, e)));
      });
    gui
      .add(v, 'stepsPerFrame', 1, MAX_STEPS_PER_FRAME, 1)
      .name('iterations per frame')
      .onChange((k: number) => {
        page.stepsPerFrame = k;
      });
    const display = gui.addFolder('Display').close();
    display
      .add(v, 'ellipsoid')
      .name('manipulability ellipsoid')
      .onChange((on: boolean) => {
        page.ellipsoid = on;
        actions.redraw();
      });
    display
      .add(v, 'singular')
      .name('singular directions σᵢuᵢ')
      .onChange((on: boolean) => {
        page.singular = on;
        actions.redraw();
      });
    display
      .add(v, 'trail')
      .name('end-effector trail')
      .onChange((on: boolean) => {
        page.trail = on;
        if (!on) actions.clearTrail();
        actions.redraw();
      });
    display
      .add(v, 'frames')
      .name('local frames Tⱼ')
      .onChange((on: boolean) => {
        page.frames = on;
        actions.redraw();
      });
    display
      .add(v, 'planarView')
      .name('planar view (square to the plane; off: orbit in 3-D)')
      .onChange((on: boolean) => {
        page.planarView = on;
        actions.redraw();
      });
    this.pathFolder = gui.addFolder('Goal path').close();
    this.jointsFolder = gui.addFolder(JOINTS_FOLDER_TITLE).close();
  }

  /** The joint sliders' folder, its sliders and the chain they were made for. */
  private readonly jointsFolder: GUI;
  private jointCtls: Controller[] = [];
  private readonly jointValues: Record<string, number> = {};
  private jointsFor: IKState['chain'] | null = null;

  /**
   * One slider per joint (a chain of at most MAX_JOINT_SLIDERS joints), within its limits (±π for
   * an unlimited revolute joint, ± the reach for an unlimited prismatic one). Moving one sets Θ:
   * the model runs FK, and J, σ and κ follow at once; the solver pauses first (live mode would
   * pull the arm back to the goal), which the notice says.
   */
  private buildJointSliders(s: IKState): void {
    this.jointsFor = s.chain;
    for (const c of this.jointCtls) c.destroy();
    this.jointCtls = [];
    for (const k of Object.keys(this.jointValues)) delete this.jointValues[k];
    const chain = s.chain;
    this.jointsFolder.domElement.hidden = chain.n > MAX_JOINT_SLIDERS;
    // a sliding joint's value is a length: metres for a preset (presets.ts), the chain's own unit for a custom one
    const sliding = chain.coordinateTypes.includes(JOINT_PRISMATIC),
      lengthUnit = s.chainKey === 'custom' ? 'length' : 'm';
    this.jointsFolder.title(
      sliding
        ? 'Joint values Θ: angles and lengths (forward kinematics by hand)'
        : JOINTS_FOLDER_TITLE,
    );
    if (chain.n > MAX_JOINT_SLIDERS) return;
    for (let j = 0; j < chain.n; j++) {
      const prismatic = chain.coordinateTypes[j] === JOINT_PRISMATIC;
      const wide = prismatic ? chain.scale : Math.PI;
      // with mimic joints: the joints that follow this one move with its slider
      const followers = chain.frameNames.filter(
        (_, k) => chain.jointCoordinate[k] === j && chain.leaderJoint[j] !== k,
      );
      const lo = Number.isFinite(chain.lower[j]) ? chain.lower[j] : -wide,
        hi = Number.isFinite(chain.upper[j]) ? chain.upper[j] : wide;
      const key = `θ${j + 1}`;
      this.jointValues[key] = s.theta[j];
      const c = this.jointsFolder
        .add(this.jointValues, key, lo, hi, prismatic ? chain.scale / 1000 : 0.001)
        .name(
          `${key}${chain.jointNames[j] !== `θ${j + 1}` ? ` ${chain.jointNames[j]}` : ''}${followers.map((f) => ` + ${f}`).join('')}${prismatic ? ` (${lengthUnit})` : ' (rad)'}`,
        )
        .onChange((x: number) => {
          const st = this.model.state();
          if (st.mode === 'live') {
            this.model.setMode('pause');
            this.actions.notify?.(
              'Moving a joint by hand paused the solver (press space or Play to let it iterate again).',
            );
          }
          const th = Float64Array.from(this.model.state().theta);
          th[j] = x;
          this.apply(() => this.model.setTheta(th));
        });
      c.domElement.dataset.joint = String(j);
      this.jointCtls.push(c);
    }
  }

  /** Take the page's settings (display toggles, iterations per frame, tolerance) into the panel, after Reset all. */
  setPage(page: PageSettings): void {
    const v = this.values;
    Object.assign(v, {
      stepsPerFrame: page.stepsPerFrame,
      toleranceExp: page.toleranceExp,
      ellipsoid: page.ellipsoid,
      singular: page.singular,
      trail: page.trail,
      frames: page.frames,
      planarView: page.planarView,
    });
    this.sync(this.model.state());
  }

  /** Call a model setter; a refused value is put back by sync (the model's state is the truth). */
  private apply(f: () => void): void {
    try {
      f();
    } finally {
      this.sync(this.model.state());
    }
  }

  /** Read the state into every control (the one subscriber of the panel). */
  sync(s: IKState): void {
    const v = this.values;
    if (s.chain !== this.jointsFor) this.buildJointSliders(s);
    this.jointCtls.forEach((c, j) => {
      this.jointValues[`θ${j + 1}`] = s.theta[j];
    });
    if (!this.chainKeys.includes(s.chainKey) && s.chainKey !== 'custom') {
      // another snake length (from a link): offer it in the menu
      this.chainKeys = [...FIXED_PRESETS, s.chainKey, ...TREE_PRESET_NAMES, 'custom'];
      this.chainCtl = this.chainCtl
        .options(this.chainKeys)
        .name('chain')
        .onChange((k: string) => this.actions.setChain(k));
    }
    v.chain = s.chainKey;
    v.method = s.method;
    v.lambda = sliderFromLambda(s.lambda, s.chain);
    v.mode = s.mode;
    v.compare = s.compare !== 'off';
    v.orientation = s.orientation !== null;
    this.orientationCtl.enable(s.form === 'one');
    const frac = s.maxStep / s.chain.scale;
    v.maxStep = positionFromMaxStep(frac);
    // the step is a fraction of the chain's scale s; s is the reach only when no sliding travel
    // or other branch adds to it (the telescope's s is its 0.5 m hand, its reach 2 m)
    const isReach = Math.abs(s.chain.reach - s.chain.scale) <= 1e-12 * s.chain.scale;
    const unit = isReach ? 'reach' : 's';
    this.maxStepCtl.name(`max ‖dX‖ = ${formatNumber(frac, { digits: 2 })} × ${unit}`);
    this.maxStepCtl.domElement.title = isReach
      ? ''
      : `s = ${formatNumber(s.chain.scale, { digits: 3 })}, the sum of the chain’s fixed link lengths (the reach of a chain of hinges; this chain’s reach is ${formatNumber(s.chain.reach, { digits: 3 })})`;
    this.maxStepSlider.update(
      v.maxStep,
      `${formatNumber(frac, { digits: 2 })} times ${isReach ? 'the reach' : `s = ${formatNumber(s.chain.scale, { digits: 3 })}, the fixed link lengths`}`,
    );
    for (const g of SAFEGUARDS) v.safeguards[g] = s.safeguards.includes(g);
    const variable = s.method === 'dls' && s.safeguards.includes('variable-damping');
    this.lambdaCtl.name(
      s.method === 'dls'
        ? `${variable ? 'λmax' : 'λ'} = ${formatNumber(s.lambda, { digits: 3 })}`
        : `λ = ${formatNumber(s.lambda, { digits: 3 })} (for DLS)`,
    );
    this.lambdaSlider.update(
      v.lambda,
      `${variable ? 'λmax' : 'λ'} = ${formatNumber(s.lambda, { digits: 3 })}${s.method === 'dls' ? '' : ' (used by DLS; the method now is not DLS)'}`,
    );
    this.displayed.lambdaMax = s.lambda;
    this.displayed.method = v.method;
    this.displayed.safeguards = SAFEGUARDS.filter((g) => v.safeguards[g]);
    for (const [g, c] of this.safeguardCtls) {
      // a safeguard that does not act on this method is shown, but greyed (0.6, not less: it is
      // still a control, and its name keeps a contrast of 4.5:1 on the panel, WCAG AA)
      c.domElement.style.opacity = SAFEGUARD_INFO[g].methods.includes(s.method) ? '' : '0.6';
    }
    this.gui.controllersRecursive().forEach((c) => c.updateDisplay());
  }

  /** The λ label shown (for display()). */
  lambdaLabel(): string {
    return this.lambdaCtl.$name.textContent ?? '';
  }
}

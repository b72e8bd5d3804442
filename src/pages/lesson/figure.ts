/**
 * One interactive figure of a lesson: the three.js scene (only while it is on screen), the
 * controls under it (joint sliders, λ, method, Step, Play, Reset), the line that says which
 * method and safeguards run, and the solver loop. Its state lives in an IKModel (through
 * Figure), so formulas, plots and exercises work whether or not the scene exists (off screen,
 * or without WebGL).
 */
import type { LessonScene } from './scene.ts';
import { NO_WEBGL_MESSAGE, webglAvailable } from '../../scene/webgl.ts';
import { IK_METHODS, type IKMethod, JOINT_PRISMATIC } from '../../solver/index.ts';
import { describeStatus } from '../../model/describe.ts';
import { subscript } from '../../model/format.ts';
import { figurePathSetup } from '../../model/lesson/checks.ts';
import {
  Figure,
  type FigureOptions,
  figureSettingsText,
  pathSamples,
} from '../../model/lesson/figure.ts';
import {
  FIGURE_INTERPOLATIONS,
  type FigureInterpolation,
  KEY_FPS,
} from '../../model/lesson/keys.ts';
import { formatLive, formatLiveName } from '../../model/lesson/liveValues.ts';
import {
  FRAME_BUDGET_MS,
  LAMBDA_SLIDER_STEPS,
  MAX_STEPS_PER_FRAME,
  METHOD_NAMES,
  lambdaFromSlider,
  sliderFromLambda,
} from '../../model/options.ts';
import { DEFAULT_STATE, serializeState } from '../../model/urlState.ts';
import { BUNDLED_ROBOTS } from '../../model/bundledRobots.ts';
import type { ExerciseFigure } from '../../widgets/lesson/exercises.ts';
import { downloadURL, el } from '../../widgets/dom.ts';
import { copyText, embedCode, embedURL } from '../../widgets/embed.ts';
import { StatusLive } from '../../widgets/statusLive.ts';

/**
 * WebGL contexts kept alive at once: a figure that leaves the view pauses and keeps its scene
 * (so the page still shows it), and the least recently seen paused one is freed beyond this.
 */
const MAX_LIVE_SCENES = 4;
const liveScenes: LessonFigure[] = [];
/** The three.js part, loaded once for all figures of a page. */
let sceneModule: Promise<typeof import('./scene.ts')> | undefined;
/** Joint sliders move in steps of this many degrees (a hinge) or metres (a sliding joint: presets are in metres). */
const SLIDER_STEP_DEG = 0.1;
const SLIDER_STEP_M = 0.001;
/**
 * Joint j's slider: a hinge in degrees, on a 0.1° grid, so that 0, ±90° and ±180° can be set
 * exactly; a sliding joint in metres, on a 1 mm grid (± the chain's scale without limits).
 * `perUnit`: slider units per unit of θ_j.
 */
function sliderRange(
  chain: FigureOptions['chain'],
  j: number,
): { lo: number; hi: number; step: number; perUnit: number; unit: string } {
  const sliding = chain.coordinateTypes[j] === JOINT_PRISMATIC;
  const perUnit = sliding ? 1 : 180 / Math.PI,
    step = sliding ? SLIDER_STEP_M : SLIDER_STEP_DEG,
    wide = sliding ? chain.scale : 180;
  const lo = chain.lower[j],
    hi = chain.upper[j];
  return {
    // (× and ÷ by the grid 1/step, 10 or 1000, both exact: 120° stays 120)
    lo: Number.isFinite(lo) ? Math.ceil(lo * perUnit * (1 / step)) / (1 / step) : -wide,
    hi: Number.isFinite(hi) ? Math.floor(hi * perUnit * (1 / step)) / (1 / step) : wide,
    step,
    perUnit,
    unit: sliding ? 'a sliding joint, in metres' : 'in degrees',
  };
}

/** Path samples played per second. */
const PLAY_RATE = 12;
/** Keyframe in-betweens played per second: film's 24 frames. */
/** The self-motion slider walks up to this joint-space arc length (rad) either way, in steps of SELF_MOTION_STEP. */
const SELF_MOTION_RANGE = 3;
const SELF_MOTION_STEP = 0.01;
/** The In-betweens menu (controls=interp). */
const INTERP_NAMES: Record<FigureInterpolation, string> = {
  linear: 'linear angles',
  spline: 'Catmull–Rom angles',
  goals: 'goals, IK every frame',
};
/** A solve animated by Run stops after this many iterations. */
const RUN_MAX_ITERATIONS = 200;

/**
 * A lesson figure on the page: the Figure (its options, its IK model, the keys set) with its
 * controls, its scene and its animations. It is the Figure the widgets get (no layer between).
 */
export class LessonFigure extends Figure implements ExerciseFigure {
  private scene: LessonScene | null = null;
  private sceneLoading = false;
  private raf = 0;
  private inLoop = false;
  private dirty = true;
  private running = false;
  /** An animation under way: a goal path (one iteration per sample) or keyframes' in-betweens (one pose per frame). */
  private playing: {
    samples: number[][];
    i: number;
    last: number;
    rate: number;
    apply: (sample: number[]) => void;
    done: () => void;
  } | null = null;
  private solving: { left: number; done: () => void } | null = null;
  private readonly stageEl: HTMLElement;
  private readonly controlsEl: HTMLElement;
  private readonly sliders: { input: HTMLInputElement; out: HTMLOutputElement }[] = [];
  private lambdaInput: HTMLInputElement | null = null;
  private lambdaOut: HTMLOutputElement | null = null;
  private methodSelect: HTMLSelectElement | null = null;
  /** controls=setkey: how many keys are set, and Play (off until there are two keys). */
  private keysOut: HTMLOutputElement | null = null;
  private playButton: HTMLButtonElement | null = null;
  /** How Play in-betweens the keys: the figure's interp, or the In-betweens menu's choice (controls=interp). */
  private interp: FigureInterpolation;
  private interpSelect: HTMLSelectElement | null = null;
  /** The self-motion slider: its last value, its readout, and the null direction walked last. */
  private selfMotion: { input: HTMLInputElement; out: HTMLOutputElement } | null = null;
  /** Plays of the keys begun (and Resets): a play whose module loaded after a newer one is dropped. */
  private keysRun = 0;
  private statusEl: HTMLElement;
  /** Announces each change of status once (the status line itself changes every frame, so it is not live). */
  private readonly statusLive = new StatusLive();
  private readonly settingsEl: HTMLElement;
  private readonly openLink = el('a', '');
  /** Copy embed code's box: the iframe HTML, readonly, and whether it was copied. */
  private readonly embedBox = el('p', 'figure-embed-code');
  /** Frames drawn (for tests and the stats line). */
  framesDrawn = 0;

  constructor(
    readonly element: HTMLElement,
    readonly options: FigureOptions,
    private readonly reducedMotion: boolean,
  ) {
    super(options);
    this.interp = options.interp;
    this.stageEl = element.querySelector<HTMLElement>('.figure-stage')!;
    this.controlsEl = element.querySelector<HTMLElement>('.figure-controls')!;
    this.statusEl = el('p', 'figure-status');
    // which method and which safeguards run, from the options themselves (it cannot drift)
    this.settingsEl =
      element.querySelector<HTMLElement>('.figure-settings') ?? el('p', 'figure-settings');
    this.buildControls();
    // the model's changes, and the keys set (Set key, Reset)
    this.subscribe(() => {
      this.syncControls();
      this.wake();
    });
  }

  /** Client coordinates of a world point in the figure's scene, or null while it has none. */
  toScreen(p: ArrayLike<number>): { x: number; y: number } | null {
    return this.scene?.toScreen(p) ?? null;
  }

  /** Predict exercises: do `action` and resolve when it is over. */
  run(action: 'solve' | 'play' | 'step'): Promise<void> {
    this.playing = null;
    this.solving = null;
    if (action === 'step') {
      this.stepOnce();
      return Promise.resolve();
    }
    if (action === 'solve') {
      return new Promise((done) => {
        if (this.reducedMotion || !this.running) {
          this.model.step(RUN_MAX_ITERATIONS);
          done();
        } else {
          this.solving = { left: RUN_MAX_ITERATIONS, done };
          this.wake();
        }
      });
    }
    return this.play();
  }

  /**
   * Move the goal along the path, one iteration per sample, from the start every replay of the
   * path uses (the path plots and checks replay the same): what plays is what they replay.
   */
  play(): Promise<void> {
    if (this.config.keys || this.config.controls.has('setkey')) return this.playKeys();
    const samples = pathSamples(this.config, this.chain);
    if (!samples.length) return Promise.resolve();
    this.playing = null;
    this.solving = null;
    super.reset();
    this.model.setTheta(figurePathSetup(this.config).start);
    this.model.setGoal(samples[0]);
    this.scene?.clearTrail();
    return this.animate(samples, PLAY_RATE, (g) => {
      this.model.setGoal(g);
      this.model.step(1);
      this.scene?.pushTrail();
    });
  }

  /**
   * The keys' in-betweens (inbetweens.ts: by the figure's interp; keys= and the keys set with Set key),
   * one pose per frame at KEY_FPS frames a second, from the first key. A figure that shows its
   * goal keeps it on the tip, so that the IK has nothing to undo when the in-betweens end.
   */
  private async playKeys(): Promise<void> {
    const keys = this.allKeys();
    this.playing = null;
    this.solving = null;
    if (keys.length < 2) return;
    const run = ++this.keysRun;
    // the in-betweens (and the animation model they use) load when a figure first plays its keys
    let keyInbetweens: typeof import('../../model/lesson/inbetweens.ts').keyInbetweens;
    try {
      ({ keyInbetweens } = await import('../../model/lesson/inbetweens.ts'));
    } catch {
      this.controlsEl.append(
        el(
          'p',
          'figure-error',
          'The in-betweens could not be loaded (is this page offline?): reload it to play the keys.',
        ),
      );
      return;
    }
    // a Reset (or another Play) while the module loaded: this play is no longer wanted
    if (run !== this.keysRun) return;
    const frames = keyInbetweens(this.chain, keys, this.interp, this.config.frames);
    super.reset();
    this.scene?.clearTrail();
    const goal = this.model.state().goal !== null;
    return this.animate(frames, KEY_FPS, (th) => {
      this.model.setTheta(th);
      // the tip of the pose just set (the state's frames: E is frame n), no FK of our own per frame
      if (goal) {
        const f = this.model.state().frames,
          o = 16 * this.chain.jointCount + 12;
        this.model.setGoal([f[o], f[o + 1], f[o + 2]]);
      }
      this.scene?.pushTrail();
    });
  }

  /** Apply each sample in turn, `rate` a second (all at once with reduced motion or off screen). */
  private animate(
    samples: number[][],
    rate: number,
    apply: (sample: number[]) => void,
  ): Promise<void> {
    return new Promise((done) => {
      if (this.reducedMotion || !this.running) {
        for (const g of samples) apply(g);
        done();
        return;
      }
      this.playing = { samples, i: 0, last: 0, rate, apply, done };
      this.wake();
    });
  }

  stepOnce(): void {
    this.model.step(1);
    this.wake();
  }

  override reset(): void {
    this.keysRun++;
    this.playing = null;
    this.solving = null;
    if (this.selfMotion) this.selfMotion.input.value = '0';
    this.interp = this.options.interp;
    super.reset();
    this.clearKeys();
    this.scene?.clearTrail();
    this.wake();
  }

  // ------------------------------------------------------------ controls
  private buildControls(): void {
    const c = this.options.controls,
      chain = this.chain,
      box = this.controlsEl;
    if (c.has('sliders') || this.options.solve === 'off') {
      const group = el('div', 'figure-sliders');
      for (let j = 0; j < chain.n; j++) {
        const r = sliderRange(chain, j),
          toDeg = r.perUnit;
        const label = el('label', 'slider');
        const name = el('span', 'slider-name', `θ${subscript(j + 1)}`);
        const input = el('input', '');
        input.type = 'range';
        input.min = String(r.lo);
        input.max = String(r.hi);
        input.step = String(r.step);
        input.value = String(this.model.state().theta[j] * toDeg);
        input.setAttribute('aria-label', `θ${j + 1}, joint ${chain.jointNames[j]}, ${r.unit}`);
        const out = el('output', 'slider-value');
        input.addEventListener('input', () => {
          const th = Float64Array.from(this.model.state().theta);
          th[j] = Number(input.value) / toDeg;
          this.model.setTheta(th);
        });
        label.append(name, input, out);
        group.append(label);
        this.sliders.push({ input, out });
      }
      box.append(group);
    }
    if (c.has('selfmotion')) box.append(this.buildSelfMotion());
    const row = el('div', 'figure-buttons');
    if (c.has('lambda')) {
      const label = el('label', 'slider lambda-slider');
      const input = el('input', '');
      input.type = 'range';
      input.min = '0';
      input.max = String(LAMBDA_SLIDER_STEPS);
      input.step = '1';
      input.value = String(sliderFromLambda(this.model.state().lambda, chain));
      input.setAttribute('aria-label', 'Damping λ (log scale; the far left is λ = 0)');
      const out = el('output', 'slider-value');
      input.addEventListener('input', () =>
        this.model.setLambda(lambdaFromSlider(Number(input.value), chain)),
      );
      // with variable damping the slider sets λ_max
      label.append(
        el(
          'span',
          'slider-name',
          this.options.safeguards.includes('variable-damping') ? 'λmax' : 'λ',
        ),
        input,
        out,
      );
      box.append(label);
      this.lambdaInput = input;
      this.lambdaOut = out;
    }
    if (c.has('method')) {
      const label = el('label', 'method-select', 'Method ');
      const sel = el('select', '');
      for (const m of IK_METHODS) {
        const o = el('option', '', METHOD_NAMES[m]);
        o.value = m;
        sel.append(o);
      }
      sel.value = this.model.state().method;
      sel.addEventListener('change', () => {
        this.model.setMethod(sel.value as IKMethod);
        this.wake();
      });
      label.append(sel);
      row.append(label);
      this.methodSelect = sel;
    }
    if (c.has('interp')) {
      const label = el('label', 'method-select interp-select', 'In-betweens ');
      const sel = el('select', '');
      for (const m of FIGURE_INTERPOLATIONS) {
        const o = el('option', '', INTERP_NAMES[m]);
        o.value = m;
        sel.append(o);
      }
      sel.value = this.interp;
      sel.addEventListener('change', () => {
        this.interp = sel.value as FigureInterpolation;
        this.syncControls();
      });
      label.append(sel);
      row.append(label);
      this.interpSelect = sel;
    }
    const btn = (text: string, f: () => void, cls: string) => {
      const b = el('button', cls, text);
      b.type = 'button';
      b.addEventListener('click', f);
      row.append(b);
      // the figure's image leaves the buttons out
      b.dataset.snapshot = 'skip';
      return b;
    };
    if (c.has('step') || this.options.solve === 'step')
      btn('Step', () => this.stepOnce(), 'figure-step');
    if (c.has('play') && this.config.path)
      btn('Play the path', () => void this.play(), 'figure-play');
    if (c.has('setkey')) {
      btn(
        'Set key',
        () => {
          this.setKey();
          this.wake();
        },
        'figure-setkey',
      ).title = 'Keep the pose shown as the next keyframe';
      this.keysOut = el('output', 'figure-keys');
      this.keysOut.dataset.snapshot = 'skip';
      row.append(this.keysOut);
    }
    if (c.has('play') && (this.config.keys || c.has('setkey')))
      this.playButton = btn('Play the in-betweens', () => void this.play(), 'figure-play');
    btn('Reset', () => this.reset(), 'figure-reset');
    this.openLink.className = 'figure-open';
    this.openLink.textContent = 'Open in the playground';
    this.openLink.title = this.options.robot
      ? 'The same robot, from its URDF file, in the playground'
      : 'The same chain, pose, goal, method and safeguards in the playground';
    btn('Save image', () => void this.saveImage(), 'figure-image').title =
      'A PNG of this figure at twice the screen’s resolution, for slides';
    btn('Copy embed code', () => void this.copyEmbed(), 'figure-embed').title =
      'An iframe of this figure alone, for a slide deck or a web page';
    this.openLink.dataset.snapshot = 'skip';
    row.append(this.openLink, this.statusEl, this.statusLive.element);
    this.embedBox.hidden = true;
    this.embedBox.dataset.snapshot = 'skip';
    box.append(row, this.embedBox);
    if (!this.settingsEl.isConnected) box.append(this.settingsEl);
    this.syncControls();
  }

  /**
   * The self-motion slider: it walks Θ along the null space of J (selfMotion in the solver),
   * so the joints move and the hand stays where it is. Its value is the joint-space arc length
   * walked from the start, in rad; it keeps the walk's direction from one move to the next.
   */
  private buildSelfMotion(): HTMLElement {
    const label = el('label', 'slider selfmotion-slider');
    const input = el('input', '');
    input.type = 'range';
    input.min = String(-SELF_MOTION_RANGE);
    input.max = String(SELF_MOTION_RANGE);
    input.step = String(SELF_MOTION_STEP);
    input.value = '0';
    input.setAttribute(
      'aria-label',
      'Self-motion: move the joints along the null space of J while the hand stays put (joint-space arc length in radians)',
    );
    const out = el('output', 'slider-value');
    const sm = { input, out };
    input.addEventListener('input', () => {
      // the walk is the model's (Figure.walkSelfMotion); the slider only says where to
      this.walkSelfMotion(Number(input.value));
      this.wake();
    });
    const name = el('span', 'slider-name', 'self-motion');
    name.title = 'the joint-space arc length walked along the null space of J';
    label.append(name, input, out);
    this.selfMotion = sm;
    return label;
  }

  private syncControls(): void {
    const s = this.model.state();
    if (this.selfMotion)
      // the arc length alone, so that the row stays on one line on a phone (the slider's name and
      // aria-label say what it walks along)
      this.selfMotion.out.textContent = `${formatLiveName('theta', this.selfMotionWalked, 2)} rad`;
    this.sliders.forEach(({ input, out }, j) => {
      if (this.chain.coordinateTypes[j] === JOINT_PRISMATIC) {
        // a sliding joint: θ_j is a length
        if (document.activeElement !== input) input.value = String(s.theta[j]);
        out.textContent = `${formatLiveName('theta', s.theta[j], 3)} m`;
        return;
      }
      const deg = (s.theta[j] * 180) / Math.PI;
      if (document.activeElement !== input) input.value = String(deg);
      out.textContent = `${formatLiveName('deg', deg, 1)}° · ${formatLiveName('theta', s.theta[j], 2)} rad`;
    });
    if (this.lambdaOut) this.lambdaOut.textContent = formatLive(s.lambda, 3);
    if (this.lambdaInput && document.activeElement !== this.lambdaInput)
      this.lambdaInput.value = String(sliderFromLambda(s.lambda, this.chain));
    if (this.methodSelect && this.methodSelect.value !== s.method)
      this.methodSelect.value = s.method;
    if (this.keysOut) {
      const k = this.keysSet().length;
      this.keysOut.textContent = k === 0 ? 'no keys set' : `${k} key${k === 1 ? '' : 's'} set`;
    }
    if (this.playButton && this.options.controls.has('setkey')) {
      const few = this.allKeys().length < 2;
      this.playButton.disabled = few;
      this.playButton.title = few ? 'Set at least two keys first' : '';
    }
    this.settingsEl.textContent = figureSettingsText(
      s,
      this.interp === this.options.interp ? this.options : { ...this.options, interp: this.interp },
    );
    if (this.interpSelect && this.interpSelect.value !== this.interp)
      this.interpSelect.value = this.interp;
    this.openLink.href = `../index.html?${this.playgroundQuery()}`;
    const r = s.record;
    let words = '';
    if (s.goal && this.options.solve !== 'off') {
      words =
        s.status !== 'running'
          ? describeStatus(s, s).short
          : r.positionError < s.tolerance
            ? 'at the goal'
            : this.options.solve === 'step'
              ? 'press Step'
              : 'iterating';
    }
    this.statusEl.textContent = `${words ? `${words} · ` : ''}κ = ${formatLive(r.kappa, 1)}${s.goal ? ` · ‖G − E‖ = ${formatLive(r.positionError, 3)}` : ''}`;
    const st = s.goal && this.options.solve !== 'off' ? describeStatus(s, s) : null;
    this.statusEl.title = st && s.status !== 'running' ? st.sentence : '';
    this.statusLive.update(st?.code ?? 'running', st?.short ?? '', st?.sentence ?? '');
  }

  /**
   * The figure as a PNG data URL: its scene (drawn again at the image's scale), its sliders,
   * status, settings and caption as shown, at twice the device's pixels (src/widgets/imageExport.ts,
   * loaded when first asked for: a lesson opening does not need it).
   */
  async exportPNG(): Promise<string> {
    const { exportScale, snapshot, toPNG } = await import('../../widgets/imageExport.ts');
    const r = this.element.getBoundingClientRect();
    const scale = exportScale(r.width, r.height);
    const scene = this.scene;
    return toPNG(
      snapshot([{ element: this.element, x: 0, y: 0 }], {
        width: r.width,
        height: r.height,
        scale,
        background: getComputedStyle(document.body).backgroundColor,
        source: (c, k) => (scene && c === scene.canvas ? scene.renderAt(k) : null),
      }),
    );
  }

  private async saveImage(): Promise<void> {
    const lesson = document.querySelector('main')?.dataset.lesson ?? 'lesson';
    const { imageFileName } = await import('../../widgets/imageExport.ts');
    downloadURL(imageFileName(`${lesson} ${this.id}`), await this.exportPNG());
  }

  /** The iframe HTML of this figure alone (this page with ?embed=<id>). */
  embedCode(): string {
    const title = document.querySelector('h1')?.textContent?.trim() || document.title;
    return embedCode(embedURL('embed', this.id), `${title}: figure ${this.id}`);
  }

  /** Copy embed code: to the clipboard, and shown under the buttons to select by hand. */
  private async copyEmbed(): Promise<void> {
    const code = this.embedCode();
    const input = el('input', '');
    input.readOnly = true;
    input.value = code;
    input.setAttribute('aria-label', 'Embed code of this figure (an iframe)');
    const copied = await copyText(code);
    const said = el(
      'span',
      'figure-embed-said',
      copied
        ? 'Copied: paste it into a slide or web page as HTML.'
        : 'Select and copy this code (the browser did not allow the clipboard):',
    );
    said.setAttribute('role', 'status');
    this.embedBox.replaceChildren(said, input);
    this.embedBox.hidden = false;
    if (!copied) {
      input.focus();
      input.select();
    }
  }

  /** The figure's situation as playground URL state (see src/model/urlState.ts). */
  private playgroundQuery(): string {
    const s = this.model.state();
    // a bundled robot opens in the playground from its URDF file (its Real robot box), at its own pose
    const robot = this.options.robot;
    if (robot)
      return new URLSearchParams({
        urdf: BUNDLED_ROBOTS[robot].file,
        tip: BUNDLED_ROBOTS[robot].tip,
      }).toString();
    return serializeState({
      ...DEFAULT_STATE,
      preset: this.options.preset,
      theta: Array.from(s.theta),
      goal: s.goal ? [s.goal[0], s.goal[1], s.goal[2]] : null,
      method: s.method,
      lambda: s.method === 'dls' ? s.lambda : null,
      // the figure's largest step as a fraction of the reach (without maxstep: the whole of G − E)
      maxStep: Math.min(1, s.maxStep / this.chain.scale),
      safeguards: [...s.safeguards],
      compare: this.options.compare ? this.options.compare : 'off',
      orient: s.orientation,
    });
  }

  // ------------------------------------------------------------ the scene
  /** Start drawing (the figure scrolled into view). */
  start(): void {
    if (this.running) return;
    this.running = true;
    if (!this.scene) void this.createScene();
    else this.track();
    this.wake();
  }

  /** Stop drawing (the figure left the view); the scene stays until MAX_LIVE_SCENES frees it. */
  stop(): void {
    this.running = false;
    cancelAnimationFrame(this.raf);
    this.raf = 0;
    // an animation in progress finishes at once
    if (this.playing) {
      const p = this.playing;
      this.playing = null;
      for (; p.i < p.samples.length; p.i++) p.apply(p.samples[p.i]);
      p.done();
    }
    if (this.solving) {
      const s = this.solving;
      this.solving = null;
      this.model.step(s.left);
      s.done();
    }
  }

  wake(): void {
    this.dirty = true;
    if (this.running && !this.raf && !this.inLoop) this.raf = requestAnimationFrame(this.loop);
  }

  /** Load three.js (once per page) and build the scene; a figure without WebGL says so. */
  private async createScene(): Promise<void> {
    if (this.sceneLoading) return;
    if (!webglAvailable()) {
      this.stageEl.replaceChildren(
        el(
          'p',
          'figure-error',
          `${NO_WEBGL_MESSAGE} The numbers, sliders and exercises below still work.`,
        ),
      );
      return;
    }
    this.sceneLoading = true;
    try {
      // the force ellipse's code, only for a figure that draws it (build/bundleReport.ts ON_DEMAND)
      const force = this.options.overlays.has('force')
        ? import('../../scene/forceEllipse.ts')
        : null;
      const { LessonScene, WebGLUnavailableError } = await (sceneModule ??= import('./scene.ts'));
      if (!this.running) return;
      try {
        this.scene = new LessonScene(this.stageEl, this, force);
      } catch (e) {
        const msg =
          e instanceof WebGLUnavailableError
            ? e.message
            : `The figure could not start: ${(e as Error).message}`;
        this.stageEl.replaceChildren(
          el('p', 'figure-error', `${msg} The numbers and sliders below still work.`),
        );
        return;
      }
      this.track();
      this.wake();
    } finally {
      this.sceneLoading = false;
    }
  }

  /** Keep at most MAX_LIVE_SCENES scenes: free the least recently started paused ones. */
  private track(): void {
    const k = liveScenes.indexOf(this);
    if (k >= 0) liveScenes.splice(k, 1);
    liveScenes.push(this);
    for (let i = 0; liveScenes.length > MAX_LIVE_SCENES && i < liveScenes.length;) {
      const f = liveScenes[i];
      if (f.running) {
        i++;
        continue;
      }
      liveScenes.splice(i, 1);
      f.disposeScene();
    }
  }

  private disposeScene(): void {
    const sc = this.scene;
    if (!sc) return;
    this.scene = null;
    sc.dispose();
    this.stageEl.replaceChildren(
      el('p', 'figure-placeholder', 'The interactive figure starts when it scrolls into view.'),
    );
  }

  private readonly loop = () => {
    this.raf = 0;
    if (!this.running) return;
    this.inLoop = true;
    let busy = false;
    const t0 = performance.now();
    if (this.playing) {
      // PLAY_RATE samples a second, so that a spike lasts long enough to be seen (keys: KEY_FPS frames)
      const p = this.playing;
      if (t0 - p.last >= 1000 / p.rate) {
        p.last = t0;
        p.apply(p.samples[p.i++]);
        if (p.i >= p.samples.length) {
          this.playing = null;
          p.done();
        }
      }
      busy = true;
    } else if (this.solving) {
      const s = this.solving;
      this.model.step(1);
      if (--s.left <= 0 || this.model.state().status !== 'running') {
        this.solving = null;
        s.done();
      }
      busy = true;
    } else if (this.model.wantsStep()) {
      this.model.step(MAX_STEPS_PER_FRAME, FRAME_BUDGET_MS);
      busy = true;
    }
    if (this.dirty) this.draw();
    this.inLoop = false;
    // keep the loop only while something moves; input wakes it up again
    if (busy || this.playing || this.solving || this.dirty)
      this.raf = requestAnimationFrame(this.loop);
  };

  private draw(): void {
    this.dirty = false;
    if (!this.scene) return;
    this.scene.draw();
    this.framesDrawn++;
  }

  dispose(): void {
    this.stop();
    const k = liveScenes.indexOf(this);
    if (k >= 0) liveScenes.splice(k, 1);
    this.disposeScene();
  }
}

/**
 * The character page's model: the timeline (keys, playback, in-betweens, files, links) over the
 * one IK model of every page (IKModel, in its 'several' goal form). Pure TypeScript, no DOM.
 *
 * The IK is IKModel's: every effector has a goal, at first where the effector is; dragging moves
 * a goal's position; pinning an effector puts its goal at the effector's current pose (position
 * and orientation) and keeps it there while the other goals move; with "pins first" (a named
 * safeguard, off by default) the pinned goals are priority 1 and the others priority 2, so the
 * free goals are met in the null space of the pins. The iteration is the lecture's DLS with a
 * fixed λ (the default of every page: 0.05 × the chain's scale s) unless the
 * safeguard error-scaled damping is turned on (setErrorScaledDamping).
 *
 * The state is one snapshot per change (state()): the IK model's state (ikState()) in the
 * character page's names, and the timeline. Nothing on screen is computed elsewhere.
 */
import { checkBoolean, checkNumber } from './options.ts';
import { type EffectorState, IKModel, type IKState } from './ikModel.ts';
import {
  type Chain,
  createChain,
  computeFrames,
  ALL_PRESET_KEYS,
  ANY_PRESET_KEY_HELP,
  type AnyPresetKey,
  anyPresetByKey,
  parseAnyPresetKey,
  type MultiRecord,
  checkGoalPosition,
} from '../solver/index.ts';
import {
  type Animation,
  type AnimationFps,
  type KeyInterpolation,
  type SampledAnimation,
  addKey,
  animationToCSV,
  animationToJSON,
  createAnimation,
  MAX_ANIMATION_TIME,
  deleteKey,
  frameOf,
  keyIndexAt,
  moveKey,
  parseAnimation,
  AnimationSampler,
  setFps,
  setInterp,
} from './animation/animation.ts';
import { decodeAnimation, encodeAnimation } from './animation/link.ts';

/** The timeline's state: the keys, the playhead and the onion skins. */
export interface TimelineState {
  fps: AnimationFps;
  /** The keys: time (s), frame, interpolation of the segment that starts at it. */
  keys: { t: number; frame: number; interp: KeyInterpolation }[];
  /** The playhead, a frame number (t = frame / fps). */
  frame: number;
  /** The frames the track shows: 0 … length − 1 (the last key plus a second, at least 2 s). */
  length: number;
  playing: boolean;
  /** The key at the playhead, or −1. */
  keyAtPlayhead: number;
  /** Frames (16·frameCount numbers) of the keys before and after the playhead (onion skins), or null. */
  onion: { before: Float64Array | null; after: Float64Array | null };
  onionOn: boolean;
  /**
   * While the in-betweens up to a frame asked for are still being computed (a budget a display
   * frame: SAMPLING_FRAME_ITERATIONS): the frames ready so far, of how many, and the frame the
   * playhead goes to when it is ready; else null.
   */
  sampling: { ready: number; of: number; frame: number } | null;
}

/** The character page's presets: every preset of the one registry (a serial chain is a tree with one effector). */
export const CHARACTER_PRESETS = ALL_PRESET_KEYS;

/** The character page's pose link: its parameter, its format's version, its longest value. */
export const POSE_PARAM = 'pose';
export const POSE_LINK_VERSION = '1';
export const MAX_POSE_LINK_LENGTH = 8000;

/** An effector's goal and how it stands: the IK model's (ikModel.ts EffectorState). */
export type { EffectorState };

/**
 * A character that is not a preset (a real robot read from URDF): its chain, the key it goes by
 * (the state's `preset`, the keys' and files' name; 1 to 80 characters, not a preset key) and its
 * home pose (default: the IK model's start, every joint at 0.3 rad clamped into its limits).
 */
export interface CustomCharacter {
  readonly key: string;
  readonly chain: Chain;
  readonly home?: ArrayLike<number>;
}

/** The character shown: a preset (by key) or a custom one. */
type Character = { readonly preset: AnyPresetKey } | { readonly custom: CustomCharacter };

export interface CharacterState {
  /** The character's key: a preset key, or a custom character's (CustomCharacter.key). */
  preset: string;
  /** Whether the character is a custom one (setCustomCharacter), not a preset. */
  custom: boolean;
  chain: Chain;
  theta: Float64Array;
  frames: Float64Array;
  effectors: readonly EffectorState[];
  /** The stacked J of the last step (m × n, row-major, weighted) and its rows m. */
  J: Float64Array;
  rows: number;
  /** The names of the goals, in the order of J's row blocks. */
  rowBlocks: readonly { readonly name: string; readonly rows: number }[];
  sigma: Float64Array;
  kappa: number;
  /** λ as set (0.05 × treeReach), as the playground names it (its slider's λ). */
  lambda: number;
  /** λ the last step used (error-scaled damping fades it; the Cholesky floor holds it). */
  lambdaUsed: number;
  status: MultiRecord['status'];
  iteration: number;
  pinsFirst: boolean;
  /** Whether error-scaled damping is on. */
  errorScaledDamping: boolean;
  /** Increases with every published state. */
  version: number;
  /** The method: the lecture's DLS (the tree solver's 'dls'). */
  method: 'dls';
  /** The safeguards on, by the playground's names. */
  safeguards: ('error-scaled-damping' | 'pins-first')[];
  /**
   * The record of the pose shown, as the playground's ik.state().record names its fields: status,
   * κ and σ of the stacked J, λ used, the goals' position error √Σ‖G − E‖², and the last step's
   * tracking error ‖J dΘ − dX‖ and ‖dΘ‖.
   */
  record: {
    status: MultiRecord['status'];
    kappa: number;
    sigma: Float64Array;
    lambda: number;
    positionError: number;
    trackingError: number;
    dThetaNorm: number;
  };
  /** A goal is reached when ‖G − E‖ < tolerance (m) and, pinned, its angle < orientationTolerance (rad). */
  tolerance: number;
  orientationTolerance: number;
  timeline: TimelineState;
}

export class CharacterModel {
  private chain!: Chain;
  /** The character's key (a preset's, or the custom character's). */
  private preset!: string;
  private character!: Character;
  /** The IK: the one model of every page, a goal per effector. */
  private ik!: IKModel;
  private snapshot: CharacterState | null = null;
  private readonly listeners = new Set<(s: CharacterState) => void>();
  private anim: Animation = createAnimation(24);
  /** The in-betweens of the keys, computed a budget at a time (null: not begun for these keys). */
  private sampler: AnimationSampler | null = null;
  /** A seek waiting for its frame's in-between (sampling). */
  private pendingSeek: number | null = null;
  /** The states published so far (CharacterState.version). */
  private version = 0;
  /** The keys the last preset change set aside: their character, count and JSON. */
  private dropped: { character: Character; preset: string; keys: number; json: string } | null =
    null;
  private playhead = 0;
  private playing = false;
  private onionOn = true;
  /** Whether the pose shown is the animation's at the playhead (a seek), not one posed since. */
  private fromAnimation = false;
  /** Whether a timeline change is publishing (the IK model's publish is then not the page's). */
  private quiet = false;

  /**
   * Error-scaled damping, a safeguard beyond the lecture's iteration (off by default):
   * λ² × min(1, ‖dX‖/maxStep), so that the damping fades near the goals and the last steps
   * converge fast. The pose and the goals stay.
   */
  setErrorScaledDamping(on: boolean): void {
    this.ik.setSafeguard('error-scaled-damping', checkBoolean(on, 'errorScaledDamping'));
  }

  /** The IK model's state (the playground's contract: method, λ, record, effectors, …). */
  ikState(): IKState {
    return this.ik.state();
  }

  constructor(preset: AnyPresetKey = 'humanoid') {
    this.setPreset(preset);
  }

  /**
   * Load a tree preset at its home pose, every goal on its effector, nothing pinned, and no keys:
   * keys are poses of one character. The keys it had are set aside, not lost: undoPresetChange()
   * brings that character back with them (droppedKeys() says what was set aside).
   */
  setPreset(preset: AnyPresetKey): void {
    if (typeof preset !== 'string' || parseAnyPresetKey(preset) !== preset)
      throw new RangeError(
        `preset must be ${ANY_PRESET_KEY_HELP} (got ${JSON.stringify(String(preset))})`,
      );
    const had = this.keysHad();
    this.loadCharacter({ preset }, false);
    this.dropped = had;
  }

  /**
   * Load a custom character (a URDF robot) at its home pose, as setPreset loads a preset: every
   * goal on its effector, nothing pinned, no keys (the keys it had set aside, for Undo). Throws a
   * RangeError, and nothing changes, for a bad key or home pose.
   */
  setCustomCharacter(custom: CustomCharacter): void {
    const key: unknown = custom?.key;
    if (typeof key !== 'string' || key.length === 0 || key.length > 80)
      throw new RangeError(
        `a custom character's key must be 1 to 80 characters (got ${JSON.stringify(String(key))})`,
      );
    if (parseAnyPresetKey(key) !== null)
      throw new RangeError(`a custom character's key must not be a preset's (got "${key}")`);
    if (custom.home !== undefined) {
      const n = custom.chain.n;
      if (custom.home.length !== n)
        throw new RangeError(
          `the home pose has ${custom.home.length} values; ${key} has ${n} joints`,
        );
      for (let j = 0; j < n; j++)
        if (!Number.isFinite(custom.home[j]))
          throw new RangeError(`home[${j}] (${custom.chain.jointNames[j]}) is not a finite number`);
    }
    const had = this.keysHad();
    this.loadCharacter({ custom }, false);
    this.dropped = had;
  }

  /** The keys shown, to set aside before another character (null when there are none). */
  private keysHad() {
    return this.anim.keys.length > 0 && this.chain
      ? {
          character: this.character,
          preset: this.preset,
          keys: this.anim.keys.length,
          json: this.animationJSON(),
        }
      : null;
  }

  /**
   * The animation (its keys): a new object after every change of the keys and the same one
   * otherwise, so that a page can tell by identity when to save them.
   */
  get animation(): Animation {
    return this.anim;
  }

  /** The keys the last preset change set aside ({preset, keys}), or null. */
  droppedKeys(): { preset: string; keys: number } | null {
    return this.dropped ? { preset: this.dropped.preset, keys: this.dropped.keys } : null;
  }

  /** Back to the character and the keys the last preset change set aside. False when there are none. */
  undoPresetChange(): boolean {
    const d = this.dropped;
    if (!d) return false;
    this.loadCharacter(d.character, false);
    this.loadAnimation(d.json);
    this.dropped = null;
    return true;
  }

  private loadCharacter(character: Character, keepKeys: boolean): void {
    const p =
      'preset' in character
        ? { key: character.preset, ...anyPresetByKey(character.preset), chain: null }
        : {
            key: character.custom.key,
            chain: character.custom.chain,
            home: character.custom.home,
            spec: null,
          };
    const preset = p.key;
    // the home pose, every goal on its effector, nothing pinned (the safeguards stay); the IK
    // model first, so that a chain or home pose it refuses changes nothing
    this.quiet = true;
    try {
      if (!this.ik) {
        this.chain = p.chain ?? createChain(p.spec!);
        this.ik = new IKModel({
          chain: this.chain,
          chainKey: preset,
          theta: p.home,
          form: 'several',
        });
        this.ik.subscribe(() => {
          if (!this.quiet) this.publish();
        });
      } else {
        const chain =
          p.chain ?? (preset === this.ik.state().chainKey ? this.chain : createChain(p.spec!));
        this.ik.setChain(chain, preset, p.home);
        this.chain = chain;
      }
    } finally {
      this.quiet = false;
    }
    this.preset = preset;
    this.character = character;
    if (!keepKeys) {
      this.anim = createAnimation(this.anim.fps);
      this.dropSampler();
      this.playhead = 0;
    }
    this.playing = false;
    this.publish();
  }

  // ---- the timeline (issue 12, item 6) --------------------------------------------------------

  /** Set a key at the playhead (or at frame `frame`) with the pose shown. */
  setKey(frame = this.playhead, interp?: KeyInterpolation): void {
    this.finishPendingSeek();
    const anim = addKey(this.anim, frame / this.anim.fps, this.ik.state().theta, interp);
    checkGoalFrames(anim);
    this.anim = anim;
    this.dropSampler();
    this.publish();
  }

  /** Move key i to frame `frame`. Throws a RangeError (another key there, out of range). */
  moveKey(i: number, frame: number): void {
    this.edited(moveKey(this.anim, i, frame / this.anim.fps));
  }

  deleteKey(i: number): void {
    this.edited(deleteKey(this.anim, i));
  }

  setInterp(i: number, interp: KeyInterpolation): void {
    this.edited(setInterp(this.anim, i, interp));
  }

  /** 24 or 30 fps: the keys keep their times (rounded to the new frames), and so does the playhead. */
  setFps(fps: AnimationFps): void {
    const old = this.anim.fps;
    const anim = setFps(this.anim, fps);
    this.playhead = Math.round((this.playhead * fps) / old);
    this.edited(anim);
  }

  /**
   * The keys changed: the in-betweens are sampled again, playback stops with fewer than two keys,
   * and a pose that was the animation's at the playhead is the new animation's there.
   */
  private edited(anim: Animation): void {
    checkGoalFrames(anim);
    this.finishPendingSeek();
    this.anim = anim;
    this.dropSampler();
    if (anim.keys.length < 2) this.playing = false;
    if (this.fromAnimation && anim.keys.length > 0) this.seek(this.playhead);
    else this.publish();
  }

  setOnion(on: boolean): void {
    this.onionOn = !!on;
    this.publish();
  }

  /** Every frame of the animation (kept until the keys change; computed to the end now if it is not). */
  sampled(): SampledAnimation {
    return this.samplerNow().result();
  }

  private samplerNow(): AnimationSampler {
    return (this.sampler ??= new AnimationSampler(this.chain, this.anim));
  }

  private dropSampler(): void {
    this.sampler = null;
    this.pendingSeek = null;
  }

  /**
   * Whether the frame at `frame` is ready, computing its in-betweens for at most
   * SAMPLING_FRAME_ITERATIONS IK iterations now (the frames before it first, in order).
   */
  private frameReady(frame: number, budget = SAMPLING_FRAME_ITERATIONS): boolean {
    const sm = this.samplerNow(),
      f = this.sampleIndex(frame);
    // (a key's own frame is ready at once: its pose is the key)
    if (sm.isReady(f)) return true;
    sm.advance(budget);
    return sm.isReady(f);
  }

  /** The sampled frame shown at timeline frame `frame`: before the first key the first, after the last the last. */
  private sampleIndex(frame: number): number {
    const k0 = frameOf(this.anim.fps, this.anim.keys[0].t);
    return Math.min(this.samplerNow().frameTotal - 1, Math.max(0, frame - k0));
  }

  /**
   * A seek still waiting for its in-betweens, finished now (before the keys change, so that a key
   * set or an edit acts on the pose of the frame asked for, as when seeks were immediate).
   */
  private finishPendingSeek(): void {
    const frame = this.pendingSeek;
    if (frame === null) return;
    this.frameReady(frame, Infinity);
    this.pendingSeek = null;
    this.seek(frame);
  }

  /**
   * A display frame's share of the in-betweens (the page calls it once a frame): while a seek
   * waits for its frame, compute up to SAMPLING_FRAME_ITERATIONS more IK iterations, and seek
   * once the frame is ready. Returns whether in-betweens are still being computed for a seek.
   */
  pump(): boolean {
    const frame = this.pendingSeek;
    if (frame === null) return false;
    if (this.frameReady(frame)) {
      this.pendingSeek = null;
      this.seek(frame);
    } else this.publish();
    return this.pendingSeek !== null;
  }

  /**
   * The playhead to frame `frame`: with keys, the pose is the animation's there (before the first
   * key the first key's, after the last the last's), and the goals move onto the effectors (the
   * pins re-pinned at the new pose), so that the IK holds the pose until a goal is dragged.
   */
  seek(frame: number): void {
    // within the animation format's length (600 s): seek(1e300) was taken
    checkNumber(frame, 'frame', 0, MAX_ANIMATION_TIME * this.anim.fps);
    this.playhead = Math.round(frame);
    if (this.anim.keys.length > 0) {
      if (!this.frameReady(this.playhead)) {
        // its in-betweens are not computed yet: pump() seeks there once they are, a budget a frame
        this.pendingSeek = this.playhead;
        this.publish();
        return;
      }
      this.pendingSeek = null;
      const sm = this.samplerNow().view(),
        f = this.sampleIndex(this.playhead);
      this.fromAnimation = true;
      this.ik.goalsToEffectors(true, sm.thetas.subarray(f * sm.n, f * sm.n + sm.n));
    } else this.publish();
  }

  /** Play (from the playhead; from the first key when at or past the last) or pause. */
  setPlaying(on: boolean): void {
    this.playing = checkBoolean(on, 'playing') && this.anim.keys.length >= 2;
    if (this.playing) {
      const last = frameOf(this.anim.fps, this.anim.keys[this.anim.keys.length - 1].t);
      if (this.playhead >= last) this.seek(frameOf(this.anim.fps, this.anim.keys[0].t));
    }
    this.publish();
  }

  /** Playback: advance to frame `frame` (the page's clock); stops at the last key. */
  playTo(frame: number): void {
    if (!this.playing || this.anim.keys.length < 2) {
      this.playing = false;
      return;
    }
    const last = frameOf(this.anim.fps, this.anim.keys[this.anim.keys.length - 1].t);
    if (frame >= last) {
      this.playing = false;
      this.seek(last);
      return;
    }
    if (Math.round(frame) !== this.playhead) this.seek(frame);
  }

  get isPlaying(): boolean {
    return this.playing;
  }
  get fps(): AnimationFps {
    return this.anim.fps;
  }
  get frame(): number {
    return this.playhead;
  }

  /** The animation as JSON (the file format of src/model/animation/animation.ts). */
  animationJSON(): string {
    return animationToJSON(this.chain, this.anim);
  }

  /** θ(t) of every frame as CSV. */
  animationCSV(): string {
    return animationToCSV(this.chain, this.sampled());
  }

  /** The animation from JSON. Throws AnimationFormatError (naming the field); the old one stays. */
  loadAnimation(text: string): void {
    this.useAnimation(parseAnimation(this.chain, text));
  }

  /** The animation's link form, or null when it does not fit a link. */
  animationLink(): string | null {
    return this.anim.keys.length ? encodeAnimation(this.chain, this.anim) : null;
  }

  /**
   * The pose as a link value (POSE_PARAM), so that a shared link reopens what it was made from:
   * `1~θ~goals~pins~flags~frame`, θ and the goals in the shortest decimals that read back to the
   * same doubles (String(x)), the goals in effector order separated by `_` (x,y,z; a pinned
   * goal's quaternion after them), the pinned effectors' indices, the flags pins-first and
   * error-scaled damping (0 or 1 each), the playhead's frame.
   */
  poseLink(): string {
    const num = (x: number) => String(x);
    const st = this.ik.state();
    const theta = Array.from(st.theta, num).join(',');
    const goals = st.effectors
      .map((g) =>
        [...g.goal, ...(g.pinned && g.orientation ? g.orientation : [])].map(num).join(','),
      )
      .join('_');
    const pins = st.effectors.flatMap((g, e) => (g.pinned ? [String(e)] : [])).join(',');
    const flags = `${st.pinsFirst ? 1 : 0}${st.safeguards.includes('error-scaled-damping') ? 1 : 0}`;
    return [POSE_LINK_VERSION, theta, goals, pins, flags, String(this.playhead)].join('~');
  }

  /**
   * The pose from a link value (poseLink's form). Untrusted input: checked as a whole before
   * anything changes (a RangeError naming the part: pose θ[j], pose goal of "name", …; the pose
   * shown stays); nothing in it is run or shown as HTML. The keys stay; the playhead moves to
   * the link's frame without taking the animation's pose there (the link's pose is exact).
   */
  loadPoseLink(value: string): void {
    const chain = this.chain,
      n = chain.n,
      names = chain.effectors.names,
      bad = (what: string) => new RangeError(`${POSE_PARAM}: ${what}`);
    if (typeof value !== 'string' || value.length > MAX_POSE_LINK_LENGTH)
      throw bad(`must be text of at most ${MAX_POSE_LINK_LENGTH} characters`);
    const parts = value.split('~');
    if (parts.length !== 6 || parts[0] !== POSE_LINK_VERSION)
      throw bad(
        `not a pose of this page (${POSE_LINK_VERSION}~θ~goals~pins~flags~frame, 6 parts; got ${parts.length})`,
      );
    const numbers = (text: string, what: string): number[] =>
      text.split(',').map((t, i) => {
        const x = /^[-+0-9.eE]+$/.test(t) ? Number(t) : NaN;
        if (!Number.isFinite(x)) throw bad(`${what}[${i}] is not a finite number`);
        return x;
      });
    const theta = numbers(parts[1], 'θ');
    if (theta.length !== n)
      throw bad(`θ has ${theta.length} values; ${this.preset} has ${n} joints`);
    theta.forEach((x, j) => {
      if (x < chain.lower[j] || x > chain.upper[j])
        throw bad(`θ[${j}] = ${x} is outside the limits of joint ${chain.jointNames[j]}`);
    });
    const goalText = parts[2].split('_');
    if (goalText.length !== names.length)
      throw bad(`${goalText.length} goals; ${this.preset} has ${names.length} effectors`);
    const pinned = names.map(() => false);
    if (parts[3] !== '')
      for (const t of parts[3].split(',')) {
        const e = /^[0-9]{1,3}$/.test(t) ? Number(t) : -1;
        if (!(e >= 0 && e < names.length) || pinned[e])
          throw bad(
            `pins: "${t.slice(0, 8)}" is not an effector's index, once, from 0 to ${names.length - 1}`,
          );
        pinned[e] = true;
      }
    const goals = goalText.map((t, e) => {
      const v = numbers(t, `goal of "${names[e]}"`);
      if (v.length !== (pinned[e] ? 7 : 3))
        throw bad(
          `the goal of "${names[e]}" has ${v.length} numbers (${pinned[e] ? 'pinned: x, y, z and a quaternion' : 'x, y, z'})`,
        );
      checkGoalPosition(chain, v.slice(0, 3), `${POSE_PARAM}: the goal of "${names[e]}"`);
      if (pinned[e] && !(Math.hypot(v[3], v[4], v[5], v[6]) > 1e-12))
        throw bad(`the pinned goal of "${names[e]}" has no orientation (a zero quaternion)`);
      return pinned[e]
        ? { position: v.slice(0, 3), orientation: v.slice(3), pinned: true }
        : { position: v.slice(0, 3) };
    });
    if (!/^[01][01]$/.test(parts[4])) throw bad('flags must be two digits, 0 or 1 each');
    const frame = /^[0-9]{1,6}$/.test(parts[5]) ? Number(parts[5]) : -1;
    if (!(frame >= 0 && frame <= MAX_ANIMATION_TIME * this.anim.fps))
      throw bad(`frame must be a whole number from 0 to ${MAX_ANIMATION_TIME * this.anim.fps}`);
    // every part checked: now the pose
    // the goals first: the model checks them against its own bound, and a refusal there
    // changes nothing (θ and the flags were checked above, with nothing to refuse)
    this.quiet = true;
    try {
      this.ik.setEffectorGoals(goals);
      this.ik.setTheta(theta);
      this.ik.setSafeguard('error-scaled-damping', parts[4][1] === '1');
      this.ik.setPinsFirst(parts[4][0] === '1');
    } finally {
      this.quiet = false;
    }
    this.pendingSeek = null;
    this.fromAnimation = false;
    this.playing = false;
    this.playhead = frame;
    this.publish();
  }

  /** The animation from its link form. Throws a LinkError naming `anim`; the old one stays. */
  loadAnimationLink(value: string): void {
    this.useAnimation(decodeAnimation(this.chain, value));
  }

  /** A loaded animation replaces the keys; the playhead goes to its first key. */
  private useAnimation(anim: Animation): void {
    checkGoalFrames(anim);
    this.anim = anim;
    this.dropSampler();
    this.playing = false;
    if (anim.keys.length) this.seek(frameOf(anim.fps, anim.keys[0].t));
    else this.publish();
  }

  private timelineState(): TimelineState {
    const a = this.anim,
      fps = a.fps;
    const keys = a.keys.map((k) => ({ t: k.t, frame: frameOf(fps, k.t), interp: k.interp }));
    const last = keys.length ? keys[keys.length - 1].frame : 0;
    const at = keyIndexAt(a, this.playhead / fps);
    return {
      fps,
      keys,
      frame: this.playhead,
      length: Math.max(2 * fps, last + fps, this.playhead + 1),
      playing: this.playing,
      keyAtPlayhead: at,
      onion: this.onionSkins(),
      onionOn: this.onionOn,
      sampling:
        this.pendingSeek !== null && this.sampler
          ? { ready: this.sampler.ready, of: this.sampler.frameTotal, frame: this.pendingSeek }
          : null,
    };
  }

  /**
   * The onion skins: the frames of the nearest keys before and after the playhead (not the key at
   * it), kept until the keys, the playhead or the toggle change (the same arrays meanwhile).
   */
  private onionSkins(): TimelineState['onion'] {
    const c = this.onionCache;
    if (c.anim === this.anim && c.frame === this.playhead && c.on === this.onionOn) return c.skins;
    const a = this.anim,
      keys = a.keys,
      f = (k: number) => frameOf(a.fps, keys[k].t);
    const frames = (theta: readonly number[]) =>
      computeFrames(this.chain, theta, new Float64Array(16 * this.chain.frameCount));
    let before: Float64Array | null = null,
      after: Float64Array | null = null;
    if (this.onionOn) {
      for (let i = keys.length - 1; i >= 0; i--)
        if (f(i) < this.playhead) {
          before = frames(keys[i].theta);
          break;
        }
      for (let i = 0; i < keys.length; i++)
        if (f(i) > this.playhead) {
          after = frames(keys[i].theta);
          break;
        }
    }
    this.onionCache = { anim: a, frame: this.playhead, on: this.onionOn, skins: { before, after } };
    return this.onionCache.skins;
  }
  private onionCache: {
    anim: Animation | null;
    frame: number;
    on: boolean;
    skins: TimelineState['onion'];
  } = { anim: null, frame: -1, on: false, skins: { before: null, after: null } };

  /** The effector names, in order. */
  effectorNames(): readonly string[] {
    return this.chain.effectors.names;
  }

  private index(name: string): number {
    const e = this.chain.effectorIndex(name);
    if (e < 0)
      throw new RangeError(
        `no effector named ${JSON.stringify(String(name))} (this chain has: ${this.chain.effectors.names.join(', ')})`,
      );
    return e;
  }

  /** Move effector `name`'s goal to p (a drag). A pinned goal is unpinned first. */
  setGoal(name: string, p: ArrayLike<number>): void {
    this.index(name);
    if (!(
      p &&
      p.length === 3 &&
      [0, 1, 2].every((c) => typeof p[c] === 'number' && Number.isFinite(p[c]))
    )) {
      throw new RangeError(`setGoal: the goal of "${name}" must be three finite numbers [x, y, z]`);
    }
    // a pose of the user's own: a seek still waiting for its in-betweens is dropped
    this.posed();
    this.ik.setEffectorGoal(name, p);
  }

  /** Pin (the goal at the effector's current pose) or unpin (a free position goal where it is). */
  pin(name: string, on: boolean): void {
    this.index(name);
    checkBoolean(on, 'on');
    this.posed();
    this.ik.pin(name, on);
  }

  isPinned(name: string): boolean {
    return this.ik.state().effectors[this.index(name)].pinned;
  }

  /** Pins first: the task-priority solve, pinned goals at priority 1 (a named safeguard). */
  setPinsFirst(on: boolean): void {
    this.ik.setPinsFirst(checkBoolean(on, 'pinsFirst'));
  }

  /** Back to the preset's home pose, goals on the effectors, nothing pinned; the keys stay. */
  reset(): void {
    // the home pose wins over a seek still waiting for its in-betweens
    this.pendingSeek = null;
    this.loadCharacter(this.character, true);
  }

  /** The user posed (a drag, a pin): the pose is not the animation's, and a waiting seek is dropped. */
  private posed(): void {
    this.fromAnimation = false;
    this.pendingSeek = null;
  }

  /** One iteration; returns whether the pose moved. */
  step(): boolean {
    return this.stepFrame(1);
  }

  /**
   * Up to `count` iterations (while the solver runs), then one snapshot: a page steps several
   * times a frame and draws once. Returns whether the pose moved.
   */
  stepFrame(count: number): boolean {
    if (!this.ik.running) return false;
    const moved = this.ik.step(count) > 0;
    if (moved) this.fromAnimation = false;
    return moved;
  }

  /** Iterate until the solver stops (at most `max` steps). */
  settle(max = 2000): void {
    this.stepFrame(max);
  }

  get running(): boolean {
    return this.ik.running;
  }

  subscribe(f: (s: CharacterState) => void): () => void {
    this.listeners.add(f);
    return () => this.listeners.delete(f);
  }

  state(): CharacterState {
    return this.snapshot!;
  }

  private publish(): void {
    const st = this.ik.state(),
      rec = st.record,
      last = st.lastStep,
      running = st.status === 'running';
    // λ the last step used (before any: λ set; the pseudoinverse none), and the last step's
    // ‖dΘ‖ and tracking error while the solve runs (0 once it has ended: no step is taken)
    const lambdaUsed = last ? last.lambda : st.method === 'pinv' ? 0 : st.lambda;
    const errorScaled = st.safeguards.includes('error-scaled-damping');
    this.snapshot = {
      preset: this.preset,
      custom: 'custom' in this.character,
      chain: st.chain,
      theta: st.theta,
      frames: st.frames,
      effectors: st.effectors,
      J: rec.J,
      rows: rec.m,
      rowBlocks: st.rowBlocks,
      sigma: rec.sigma,
      kappa: rec.kappa,
      lambda: st.lambda,
      lambdaUsed,
      status: st.status,
      iteration: rec.iteration,
      pinsFirst: st.pinsFirst,
      timeline: this.timelineState(),
      errorScaledDamping: errorScaled,
      version: ++this.version,
      method: 'dls',
      safeguards: [
        ...(errorScaled ? (['error-scaled-damping'] as const) : []),
        ...(st.pinsFirst ? (['pins-first'] as const) : []),
      ],
      record: {
        status: st.status,
        kappa: rec.kappa,
        sigma: rec.sigma,
        lambda: lambdaUsed,
        positionError: rec.positionError,
        trackingError: running && last ? last.trackingError : 0,
        dThetaNorm: running && last ? last.dThetaNorm : 0,
      },
      tolerance: st.tolerance,
      orientationTolerance: st.orientationTolerance,
    };
    for (const f of this.listeners) f(this.snapshot);
  }
}

/**
 * The most frames that 'goals' segments may hold in all: each is an IK solve of at most
 * GOALS_FRAME_ITERATIONS iterations (a few in practice: 4.5 and 2.9 a frame between two distant
 * keys of the humanoid and of luxo, tests/model/regression-inbetween-budget); 1800 (a minute at
 * 30 fps) of them took 128 ms on the humanoid here, which the page now spreads over display frames
 * (SAMPLING_FRAME_ITERATIONS); 600 s of them would still take seconds before the last frame shows.
 */
export const MAX_GOAL_FRAMES = 1800;

/**
 * The IK iterations of the in-betweens a display frame may take (seek(), pump(); the last frame
 * computed may add its own, at most GOALS_FRAME_ITERATIONS, since a frame is never split). Measured in
 * Node on two distant humanoid keys a minute apart (the regression test's, 8,180 iterations in
 * all): 18 µs an iteration warm, 33 µs on the first pass (luxo: 5 and 9 µs); so 250 are about
 * 4.5 ms of a 16.7 ms frame warm and 8 ms cold, where the whole sampling at once took 150–270 ms.
 */
export const SAMPLING_FRAME_ITERATIONS = 250;

/** Throws a RangeError naming keys[i].interp when the 'goals' segments hold more than MAX_GOAL_FRAMES frames. */
function checkGoalFrames(anim: Animation): void {
  let frames = 0;
  for (let i = 0; i + 1 < anim.keys.length; i++) {
    const k = anim.keys[i];
    if (k.interp !== 'goals') continue;
    frames += frameOf(anim.fps, anim.keys[i + 1].t) - frameOf(anim.fps, k.t);
    if (frames > MAX_GOAL_FRAMES) {
      throw new RangeError(
        `keys[${i}].interp: the in-betweens after key ${i + 1} are by goals, which solve the IK every frame, and these would be ${frames} frames, more than ${MAX_GOAL_FRAMES} (${MAX_GOAL_FRAMES / anim.fps} s at ${anim.fps} fps): choose linear or spline angles for the long segments`,
      );
    }
  }
}

/**
 * A keyframed animation of one chain (issue 12, item 6; the lecture's slides 2–10, "Character
 * Animation": keyframes posed by hand, by the joint angles and the global position and
 * orientation of the root, and the in-betweens "interpolated by semi-automatic techniques":
 * linear interpolation, spline interpolation, quaternions). Pure TypeScript: no DOM, no three.js.
 *
 * The model. An Animation is { fps: 24 | 30, keys }, each Key { t (seconds), θ (every joint, the
 * floating root's six included), interp }, sorted by t, at distinct times, t ≥ 0. A key's time is
 * a whole frame: t = k / fps for a whole k (addKey and moveKey round to the nearest frame, so two
 * times within half a frame are the same key; parseAnimation refuses a time off the frame grid).
 * The frames run from the first key's frame k₀ to the last's k_K, both included:
 *   frameCount = k_K − k₀ + 1,   frameTime(f) = (k₀ + f) / fps,   duration = t_K − t₀.
 * The objects are frozen; the editing functions (addKey, moveKey, deleteKey, setInterp) return a
 * new Animation and leave the old one as it was, and throw a RangeError naming the field.
 *
 * In-betweens. A key's `interp` says how the segment that starts at it, from key a (frame k_a,
 * θ_a) to key b (frame k_b, θ_b), is filled; the last key's interp is kept but unused. At frame
 * k_a ≤ k ≤ k_b the segment's local parameter is u = (k − k_a)/(k_b − k_a) ∈ [0, 1], and
 *   'linear':  θ(u) = (1 − u) θ_a + u θ_b                                  (keyframes.ts lerp)
 *   'spline':  the uniform Catmull–Rom spline through the keys, P₁ = θ_a, P₂ = θ_b and their
 *              neighbours P₀ = θ_{a−1}, P₃ = θ_{b+1} (the end keys repeated at the ends, whatever
 *              the neighbours' own interp):
 *              θ(u) = ½ [2P₁ + (P₂ − P₀) u + (2P₀ − 5P₁ + 4P₂ − P₃) u² + (3P₁ − P₀ − 3P₂ + P₃) u³]
 *              (keyframes.ts catmullRom). "Uniform": u is linear in time within the segment and
 *              the tangents ignore the keys' spacing. The spline may overshoot between keys; a
 *              joint that would pass its limit is clamped at it.
 *   'goals':   the lecture's "inverse kinematics … used for posing characters and interpolation
 *              in keyframed animation": the effectors' positions are interpolated instead of the
 *              angles. With E_e(θ) every effector's position (forward kinematics),
 *                G_e(u) = (1 − u) E_e(θ_a) + u E_e(θ_b)   (a straight line per effector),
 *              and θ(u) solves the IK for all the effectors at once, each G_e(u) a position goal
 *              (IKSolver: DLS on the stacked Jacobian, default options; restarts 0, so the
 *              answer is the one nearest its start and moves continuously with it; deterministic).
 *              The IK's start: the linear in-between θ_a + u (θ_b − θ_a) (options.goalsStart
 *              'inbetween', the default: at u = 1 it is θ_b, so θ does not pop into the next key;
 *              DEFAULT_GOALS_START has the measurement), or the previous frame's θ ('previous');
 *              either way with a floating root's yaw, pitch and roll replaced by the slerp below,
 *              which the IK may then change like any joint (position goals do not fix the root's
 *              orientation by themselves; on luxo it ends within 4.5° of the slerp). The remaining
 *              IK error, max_e ‖G_e − E_e‖, is in `ikError` (on luxo under 10⁻⁷, the IK's tolerance).
 *   At a key's own frame θ is the key's θ exactly, in every mode (no rounding of the formulas).
 *
 * The floating root's orientation (chain.root = 'floating': θ₃, θ₄, θ₅ = yaw ψ, pitch ϑ, roll φ,
 * R = Rz(ψ) Ry(ϑ) Rx(φ)). Interpolating three Euler angles separately does not turn the lamp
 * about one axis (lesson 1's half turn), so in every mode the root's rotation is interpolated
 * with quaternions:
 *   q = q_z(ψ) ⊗ q_y(ϑ) ⊗ q_x(φ),  q_z(ψ) = (0, 0, sin ψ/2, cos ψ/2) etc. ([x, y, z, w]);
 *   q_b ← −q_b when q_a · q_b < 0 (the shortest arc);  Ω = angle between them, cos Ω = q_a · q_b;
 *   slerp(q_a, q_b; u) = [sin((1 − u)Ω) q_a + sin(uΩ) q_b] / sin Ω   (normalised lerp when sin²Ω ≤ ε);
 * and back to angles: with R the matrix of the slerped q, ψ = atan2(R₁₀, R₀₀) or ψ + π, and for a
 * given ψ, from Rz(ψ)ᵀR = Ry(ϑ) Rx(φ),
 *   ϑ = atan2(−R₂₀, cos ψ R₀₀ + sin ψ R₁₀),  φ = atan2(sin ψ R₀₂ − cos ψ R₁₂, cos ψ R₁₁ − sin ψ R₀₁)
 * (at gimbal lock, cos ϑ = 0, only φ ∓ ψ is fixed: its value nearest the previous frame's, the
 * change shared equally by ψ and φ). Of the two families
 * (ψ, ϑ, φ) and (ψ + π, π − ϑ, φ + π), each angle shifted by the multiple of 2π nearest the
 * previous frame's value, the one nearest the previous frame is taken (the first in-between's
 * reference is key a's own angles), so the angles stay continuous along the segment. Only the
 * rotation is kept from the keys: a key whose angles differ from the tracked ones by whole turns
 * (or by the other family), the same orientation, shows its own numbers at its frame. The root's
 * translation θ₀, θ₁, θ₂ follows the segment's mode like any other joint.
 *
 * Exports: animationToCSV (one row per frame), animationToJSON / parseAnimation (a versioned JSON
 * form, validated field by field; the rules are above parseAnimation). The URL form is link.ts.
 */
import {
  type Chain,
  describeValue,
  shortNumber,
  csvCell,
  computeFrames,
  IKSolver,
  type IKOptions,
} from '../../solver/index.ts';
import { catmullRom, lerp } from '../keyframes.ts';

// ------------------------------------------------------------------ the model

import { KEY_INTERPOLATIONS, type KeyInterpolation } from './interpolations.ts';
export { KEY_INTERPOLATIONS, type KeyInterpolation };
export const ANIMATION_FPS = [24, 30] as const;
export type AnimationFps = (typeof ANIMATION_FPS)[number];

export interface Key {
  /** Seconds, a whole frame (k / fps), ≥ 0. */
  readonly t: number;
  /** Every joint's value, the floating root's six included (chain.n values). */
  readonly theta: readonly number[];
  /** How the segment that starts at this key is in-betweened. */
  readonly interp: KeyInterpolation;
}

export interface Animation {
  readonly fps: AnimationFps;
  /** Sorted by t, at distinct frames. */
  readonly keys: readonly Key[];
}

/** The most keys an animation may have. */
export const MAX_KEYS = 1000;
/** The latest time a key may have, in seconds (10 minutes: 18,000 frames at 30 fps). */
export const MAX_ANIMATION_TIME = 600;
/** How far (in frames) a time read from a file may be off the frame grid and still count as on it. */
export const FRAME_GRID_TOLERANCE = 1e-6;
/** The interp of a new key when there is no earlier key to copy it from. */
export const DEFAULT_INTERP: KeyInterpolation = 'linear';

type Fail = (path: string, message: string) => never;
const rangeFail: Fail = (path, message) => {
  throw new RangeError(`${path} ${message}`);
};

function isFps(v: unknown): v is AnimationFps {
  return v === 24 || v === 30;
}

function isInterp(v: unknown): v is KeyInterpolation {
  return typeof v === 'string' && (KEY_INTERPOLATIONS as readonly string[]).includes(v);
}

/** The frame of time t (seconds) at fps: the nearest whole frame. */
export function frameOf(fps: AnimationFps, t: number): number {
  return Math.round(t * fps);
}

/** Check a time (finite, ≥ 0, ≤ MAX_ANIMATION_TIME) and return its frame (the nearest; `strict`: it must be on the grid). */
function checkTime(
  t: unknown,
  fps: AnimationFps,
  path: string,
  fail: Fail,
  strict: boolean,
): number {
  if (typeof t !== 'number' || !Number.isFinite(t))
    fail(path, `must be a finite number of seconds (got ${describeValue(t)})`);
  const s = t as number;
  if (!(s >= 0)) fail(path, `must be ≥ 0 (got ${s})`);
  if (!(s <= MAX_ANIMATION_TIME)) fail(path, `must be at most ${MAX_ANIMATION_TIME} s (got ${s})`);
  const k = frameOf(fps, s);
  if (strict && Math.abs(s * fps - k) > FRAME_GRID_TOLERANCE) {
    fail(
      path,
      `must be a whole frame at ${fps} fps, k/${fps} s (got ${s} s, frame ${shortNumber(s * fps)})`,
    );
  }
  return k;
}

/** Check θ: an array of finite numbers, of length `n` when n ≥ 0. Returns a copy. */
function checkThetaValues(
  theta: unknown,
  n: number,
  path: string,
  fail: Fail,
  what = 'the other keys have',
): number[] {
  if (!Array.isArray(theta) && !ArrayBuffer.isView(theta))
    fail(path, `must be an array of joint values (got ${describeValue(theta)})`);
  const a = theta as ArrayLike<unknown>;
  if (n >= 0 && a.length !== n) fail(path, `has ${a.length} values; ${what} ${n}`);
  if (a.length === 0) fail(path, 'must have at least one joint value');
  const out = new Array<number>(a.length);
  for (let j = 0; j < a.length; j++) {
    const v = a[j];
    if (typeof v !== 'number' || !Number.isFinite(v))
      fail(`${path}[${j}]`, `must be a finite number (got ${describeValue(v)})`);
    out[j] = v as number;
  }
  return out;
}

function freezeKey(t: number, theta: number[], interp: KeyInterpolation): Key {
  return Object.freeze({ t, theta: Object.freeze(theta), interp });
}

function freezeAnimation(fps: AnimationFps, keys: Key[]): Animation {
  return Object.freeze({ fps, keys: Object.freeze(keys) });
}

/** The length of the keys' θ (−1 when there are none). */
function jointCount(anim: Animation): number {
  return anim.keys.length > 0 ? anim.keys[0].theta.length : -1;
}

/**
 * A new animation, checked (the rules of the header; a RangeError naming the field). The keys'
 * times are rounded to whole frames and must then be strictly increasing.
 */
export function createAnimation(
  fps: AnimationFps = 24,
  keys: readonly { t: number; theta: ArrayLike<number>; interp?: KeyInterpolation }[] = [],
): Animation {
  return buildAnimation(fps, keys, rangeFail, false);
}

function buildAnimation(
  fps: unknown,
  keys: unknown,
  fail: Fail,
  strict: boolean,
  n = -1,
): Animation {
  if (!isFps(fps)) fail('fps', `must be 24 or 30 (got ${describeValue(fps)})`);
  const f = fps as AnimationFps;
  if (!Array.isArray(keys))
    fail('keys', `must be an array of keys { t, theta, interp } (got ${describeValue(keys)})`);
  const list = keys as unknown[];
  if (list.length > MAX_KEYS)
    fail('keys', `has ${list.length} keys; at most ${MAX_KEYS} are allowed`);
  const out: Key[] = [];
  let prev = -1;
  list.forEach((raw, i) => {
    const path = `keys[${i}]`;
    if (typeof raw !== 'object' || raw === null || Array.isArray(raw))
      fail(path, `must be an object { t, theta, interp } (got ${describeValue(raw)})`);
    const k = raw as { t?: unknown; theta?: unknown; interp?: unknown };
    const frame = checkTime(k.t, f, `${path}.t`, fail, strict);
    if (frame <= prev) {
      fail(
        `${path}.t`,
        frame === prev
          ? `is frame ${frame} at ${f} fps, the frame of keys[${i - 1}]; keys must be at distinct frames`
          : `must be later than keys[${i - 1}].t (${out[i - 1].t} s): keys are sorted by time (got ${String(k.t)} s)`,
      );
    }
    prev = frame;
    const theta = checkThetaValues(
      k.theta,
      i === 0 ? n : out[0].theta.length,
      `${path}.theta`,
      fail,
      i === 0 ? 'the chain has' : 'keys[0] has',
    );
    const interp = k.interp === undefined ? DEFAULT_INTERP : k.interp;
    if (!isInterp(interp))
      fail(
        `${path}.interp`,
        `must be one of ${KEY_INTERPOLATIONS.map((s) => `'${s}'`).join(', ')} (got ${describeValue(interp)})`,
      );
    out.push(freezeKey(frame / f, theta, interp as KeyInterpolation));
  });
  return freezeAnimation(f, out);
}

function checkIndex(anim: Animation, index: number, what: string): void {
  if (!(Number.isInteger(index) && index >= 0 && index < anim.keys.length)) {
    throw new RangeError(
      anim.keys.length === 0
        ? `${what}: index ${index}: the animation has no keys`
        : `${what}: index must be a whole number from 0 to ${anim.keys.length - 1} (got ${describeValue(index)})`,
    );
  }
}

/** The index of the key at time t's frame, or −1. */
export function keyIndexAt(anim: Animation, t: number): number {
  const k = frameOf(anim.fps, t);
  return anim.keys.findIndex((key) => frameOf(anim.fps, key.t) === k);
}

/**
 * A key at t (rounded to the nearest frame) with pose θ: inserted in time order, or replacing the
 * key already at that frame (any time within half a frame of it). interp defaults to the replaced
 * key's, else the previous key's (a key added inside a spline stays spline), else DEFAULT_INTERP.
 * Throws a RangeError naming `t`, `theta[j]` or `interp`.
 */
export function addKey(
  anim: Animation,
  t: number,
  theta: ArrayLike<number>,
  interp?: KeyInterpolation,
): Animation {
  const frame = checkTime(t, anim.fps, 't', rangeFail, false);
  const values = checkThetaValues(theta, jointCount(anim), 'theta', rangeFail);
  if (interp !== undefined && !isInterp(interp))
    rangeFail(
      'interp',
      `must be one of ${KEY_INTERPOLATIONS.map((s) => `'${s}'`).join(', ')} (got ${describeValue(interp)})`,
    );
  const keys = [...anim.keys];
  const at = keys.findIndex((k) => frameOf(anim.fps, k.t) >= frame);
  const replace = at >= 0 && frameOf(anim.fps, keys[at].t) === frame;
  const before = at < 0 ? keys.length - 1 : at - 1;
  const chosen =
    interp ?? (replace ? keys[at].interp : before >= 0 ? keys[before].interp : DEFAULT_INTERP);
  const key = freezeKey(frame / anim.fps, values, chosen);
  if (replace) keys[at] = key;
  else keys.splice(at < 0 ? keys.length : at, 0, key);
  if (keys.length > MAX_KEYS)
    rangeFail('keys', `would have ${keys.length} keys; at most ${MAX_KEYS} are allowed`);
  return freezeAnimation(anim.fps, keys);
}

/**
 * Key `index` moved to time t (rounded to the nearest frame), the keys sorted again (its index may
 * change: keyIndexAt finds it). Throws a RangeError naming keys[index].t when t is out of range or
 * another key is at that frame.
 */
export function moveKey(anim: Animation, index: number, t: number): Animation {
  checkIndex(anim, index, 'moveKey');
  const path = `keys[${index}].t`;
  const frame = checkTime(t, anim.fps, path, rangeFail, false);
  const other = anim.keys.findIndex((k, i) => i !== index && frameOf(anim.fps, k.t) === frame);
  if (other >= 0)
    rangeFail(
      path,
      `cannot move to ${t} s: that is frame ${frame} at ${anim.fps} fps, where keys[${other}] is (delete it first)`,
    );
  const old = anim.keys[index];
  const keys = anim.keys.filter((_, i) => i !== index);
  keys.push(freezeKey(frame / anim.fps, [...old.theta], old.interp));
  keys.sort((a, b) => a.t - b.t);
  return freezeAnimation(anim.fps, keys);
}

/** The animation without key `index`. */
export function deleteKey(anim: Animation, index: number): Animation {
  checkIndex(anim, index, 'deleteKey');
  return freezeAnimation(
    anim.fps,
    anim.keys.filter((_, i) => i !== index),
  );
}

/** Key `index` with another interp. Throws a RangeError naming keys[index].interp. */
export function setInterp(anim: Animation, index: number, interp: KeyInterpolation): Animation {
  checkIndex(anim, index, 'setInterp');
  if (!isInterp(interp))
    rangeFail(
      `keys[${index}].interp`,
      `must be one of ${KEY_INTERPOLATIONS.map((s) => `'${s}'`).join(', ')} (got ${describeValue(interp)})`,
    );
  const keys = [...anim.keys];
  keys[index] = freezeKey(keys[index].t, [...keys[index].theta], interp);
  return freezeAnimation(anim.fps, keys);
}

/** The same keys at another frame rate (times rounded to its frames; a RangeError if two keys then share one). */
export function setFps(anim: Animation, fps: AnimationFps): Animation {
  return createAnimation(
    fps,
    anim.keys.map((k) => ({ t: k.t, theta: k.theta, interp: k.interp })),
  );
}

/** The time from the first key to the last, in seconds (0 with fewer than two keys). */
export function duration(anim: Animation): number {
  const k = anim.keys;
  return k.length < 2 ? 0 : k[k.length - 1].t - k[0].t;
}

/** The frames from the first key to the last, both included: k_last − k_first + 1 (0 without keys). */
export function frameCount(anim: Animation): number {
  const k = anim.keys;
  return k.length === 0 ? 0 : frameOf(anim.fps, k[k.length - 1].t) - frameOf(anim.fps, k[0].t) + 1;
}

/** The time of frame f (0 = the first key's frame): (k_first + f) / fps. */
export function frameTime(anim: Animation, f: number): number {
  const F = frameCount(anim);
  if (!(Number.isInteger(f) && f >= 0 && f < F)) {
    throw new RangeError(
      `frameTime: f must be a whole number from 0 to ${F - 1} (got ${describeValue(f)})`,
    );
  }
  return (frameOf(anim.fps, anim.keys[0].t) + f) / anim.fps;
}

/**
 * Check an animation against a chain: every key's θ has chain.n finite values, a prismatic
 * joint's within the supported range (chain.checkTheta), every value within its joint's limits.
 * Throws a RangeError naming keys[i].theta[j].
 */
export function checkAnimation(chain: Chain, anim: Animation): void {
  anim.keys.forEach((k, i) => {
    chain.checkTheta(k.theta, `keys[${i}].theta`);
    for (let j = 0; j < chain.n; j++) {
      const v = k.theta[j];
      if (v < chain.lower[j] || v > chain.upper[j]) {
        throw new RangeError(
          `keys[${i}].theta[${j}] (joint "${chain.jointNames[j]}") is ${v}, outside its limits [${chain.lower[j]}, ${chain.upper[j]}]`,
        );
      }
    }
  });
}

// ------------------------------------------------------------------ quaternions of the root

/** q = q_z(ψ) ⊗ q_y(ϑ) ⊗ q_x(φ) into out[o..o+3] ([x, y, z, w]). */
export function quatFromYawPitchRoll(
  out: Float64Array | number[],
  yaw: number,
  pitch: number,
  roll: number,
  o = 0,
): typeof out {
  const cy = Math.cos(yaw / 2),
    sy = Math.sin(yaw / 2);
  const cp = Math.cos(pitch / 2),
    sp = Math.sin(pitch / 2);
  const cr = Math.cos(roll / 2),
    sr = Math.sin(roll / 2);
  out[o] = sr * cp * cy - cr * sp * sy;
  out[o + 1] = cr * sp * cy + sr * cp * sy;
  out[o + 2] = cr * cp * sy - sr * sp * cy;
  out[o + 3] = cr * cp * cy + sr * sp * sy;
  return out;
}

/**
 * slerp(a, b; u) along the shortest arc into out (a, b unit quaternions [x, y, z, w]; b taken as
 * −b when a · b < 0): [sin((1 − u)Ω) a + sin(uΩ) b] / sin Ω, the normalised lerp when sin²Ω ≤ ε.
 */
export function slerpQuat(
  out: Float64Array | number[],
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  u: number,
): typeof out {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const sign = d < 0 ? -1 : 1;
  d *= sign;
  const sin2 = 1 - d * d;
  let wa: number, wb: number;
  if (sin2 <= Number.EPSILON) {
    wa = 1 - u;
    wb = u;
  } else {
    const s = Math.sqrt(sin2),
      omega = Math.atan2(s, d);
    wa = Math.sin((1 - u) * omega) / s;
    wb = Math.sin(u * omega) / s;
  }
  wb *= sign;
  const x = wa * a[0] + wb * b[0],
    y = wa * a[1] + wb * b[1],
    z = wa * a[2] + wb * b[2],
    w = wa * a[3] + wb * b[3];
  const len = Math.hypot(x, y, z, w);
  out[0] = x / len;
  out[1] = y / len;
  out[2] = z / len;
  out[3] = w / len;
  return out;
}

const TWO_PI = 2 * Math.PI;
/** x + 2πk nearest `ref`. */
function nearestTurn(x: number, ref: number): number {
  return x + TWO_PI * Math.round((ref - x) / TWO_PI);
}

/** Below this, cos ϑ counts as 0 (gimbal lock). */
const GIMBAL_COS = 1e-12;

/**
 * Yaw, pitch, roll (R = Rz(ψ) Ry(ϑ) Rx(φ)) of unit quaternion q, the branch nearest ref (see the
 * header), into out[o..o+2]. ref may alias out.
 */
export function yawPitchRollNearest(
  out: Float64Array | number[],
  q: ArrayLike<number>,
  ref: ArrayLike<number>,
  o = 0,
  ro = 0,
): typeof out {
  const x = q[0],
    y = q[1],
    z = q[2],
    w = q[3];
  const r00 = 1 - 2 * (y * y + z * z),
    r01 = 2 * (x * y - w * z),
    r02 = 2 * (x * z + w * y);
  const r10 = 2 * (x * y + w * z),
    r11 = 1 - 2 * (x * x + z * z),
    r12 = 2 * (y * z - w * x);
  const r20 = 2 * (x * z - w * y);
  const ry = ref[ro],
    rp = ref[ro + 1],
    rr = ref[ro + 2];
  if (Math.hypot(r00, r10) < GIMBAL_COS) {
    // gimbal lock, ϑ = ±π/2: R fixes only φ − ψ (ϑ = π/2: R₀₁ = sin(φ − ψ), R₀₂ = cos(φ − ψ)) or
    // φ + ψ (ϑ = −π/2: R₀₁ = −sin(φ + ψ), R₀₂ = −cos(φ + ψ)); its value nearest the reference's,
    // the change split evenly between ψ and φ (the nearest such pair)
    const up = -r20 > 0,
      pitch = nearestTurn(up ? Math.PI / 2 : -Math.PI / 2, rp);
    const refC = up ? rr - ry : rr + ry;
    const delta = nearestTurn(up ? Math.atan2(r01, r02) : Math.atan2(-r01, -r02), refC) - refC;
    out[o] = up ? ry - delta / 2 : ry + delta / 2;
    out[o + 1] = pitch;
    out[o + 2] = rr + delta / 2;
    return out;
  }
  const psi0 = Math.atan2(r10, r00);
  let best = Infinity,
    by = 0,
    bp = 0,
    br = 0;
  for (let family = 0; family < 2; family++) {
    // ψ, then ϑ and φ from Rz(ψ)ᵀ R = Ry(ϑ) Rx(φ) (the second family: ψ + π)
    const psi = family === 0 ? psi0 : psi0 + Math.PI;
    const c = Math.cos(psi),
      s = Math.sin(psi);
    const yaw = nearestTurn(psi, ry);
    const pitch = nearestTurn(Math.atan2(-r20, c * r00 + s * r10), rp);
    const roll = nearestTurn(Math.atan2(s * r02 - c * r12, c * r11 - s * r01), rr);
    const d = (yaw - ry) ** 2 + (pitch - rp) ** 2 + (roll - rr) ** 2;
    if (d < best) {
      best = d;
      by = yaw;
      bp = pitch;
      br = roll;
    }
  }
  out[o] = by;
  out[o + 1] = bp;
  out[o + 2] = br;
  return out;
}

// ------------------------------------------------------------------ sampling

export interface SampledAnimation {
  /** Joints per frame (chain.n). */
  readonly n: number;
  /** The frames' times, seconds: (k_first + f)/fps. */
  readonly times: Float64Array;
  /** θ of every frame, frames × n row-major. */
  readonly thetas: Float64Array;
  /** The frame index (into times) of each key. */
  readonly keyFrames: Int32Array;
  /** Per frame, max_e ‖G_e − E_e‖ after the IK in a 'goals' segment; 0 elsewhere. */
  readonly ikError: Float64Array;
  /** The IK iterations of the 'goals' frames together (each at most GOALS_FRAME_ITERATIONS). */
  readonly ikIterations: number;
}

/**
 * A 'goals' in-between's IK iterations at most (its maxIterations, unless options.ik says): each
 * starts at the linear in-between, near its answer, so that a frame needs few; the cap bounds the
 * whole sampling (MAX_GOAL_FRAMES × this), which a page does at once. Measured on two distant
 * humanoid keys and on luxo (three seeds each, 61 frames): 60 and 500 give the same poses and
 * errors (every frame within the tolerance but one unreachable stretch of luxo's, 3·10⁻² m both).
 */
export const GOALS_FRAME_ITERATIONS = 60;

/** The floating root's orientation joints: yaw, pitch, roll. */
const ROOT_YAW = 3;

/**
 * Where a 'goals' frame's IK starts: 'inbetween', the keys' linear in-between θ_a + u (θ_b − θ_a);
 * 'previous', the previous frame's θ. Both with the floating root's orientation slerped.
 */
export type GoalsStart = 'inbetween' | 'previous';
/**
 * 'inbetween': measured on luxo (tests/model/animation.test.ts), starting from the previous frame
 * lets the redundant joints drift along the segment, so that the last in-between is far from the
 * next key and θ pops at the key (A→B→C at 30 fps: 0.47 and 0.43 rad in one frame, against at
 * most 0.07 rad per frame from the in-between), though the effectors do not; from the in-between, the start is θ_b itself at u = 1,
 * and the step into the key is like the others. The IK's answer stays continuous in u either way
 * (restarts 0: the solution nearest a start that moves continuously).
 */
export const DEFAULT_GOALS_START: GoalsStart = 'inbetween';

export interface SampleOptions {
  /** Options of the 'goals' segments' IKSolver (restarts is always 0). */
  ik?: Omit<IKOptions, 'restarts'>;
  /** Where a 'goals' frame's IK starts (default DEFAULT_GOALS_START). */
  goalsStart?: GoalsStart;
}

/**
 * Every frame of the animation (the rules of the header). Throws a RangeError (checkAnimation)
 * when a key does not fit the chain. Allocates the result and, per segment, small workspaces;
 * the loop over frames allocates nothing but the IK's own per-solve bookkeeping. All at once:
 * AnimationSampler computes the same frames a budget at a time.
 */
export function sampleAnimation(
  chain: Chain,
  anim: Animation,
  options: SampleOptions = {},
): SampledAnimation {
  const sampler = new AnimationSampler(chain, anim, options);
  sampler.advance(Infinity);
  return sampler.result();
}

/**
 * sampleAnimation a budget at a time, so that a page keeps to its frame budget however heavy
 * the in-betweens: advance(budget) computes the frames in order, each 'goals' in-between with
 * its IK, until the IK iterations of this call reach `budget` (at least one frame a call), and
 * says whether every frame is done. The frames are sampleAnimation's, bit for bit (it is this,
 * run with no budget). `ready` frames (from the first) are final.
 */
export class AnimationSampler {
  readonly n: number;
  /** The frames in all (frameCount). */
  readonly frameTotal: number;
  private readonly times: Float64Array;
  private readonly thetas: Float64Array;
  private readonly ikError: Float64Array;
  private readonly keyFrames: Int32Array;
  private iterations = 0;
  /** The segment being sampled and the next frame in it (the keys' own frames are set at once). */
  private segment = 0;
  private nextFrame = 0;
  private segmentReady = false;
  private readonly goalsStart: GoalsStart;
  private readonly floating: boolean;
  private readonly qa = new Float64Array(4);
  private readonly qb = new Float64Array(4);
  private readonly q = new Float64Array(4);
  private readonly rootRef = new Float64Array(3);
  private readonly start: Float64Array;
  private readonly frames: Float64Array;
  private readonly ea: Float64Array;
  private readonly eb: Float64Array;
  private solver: IKSolver | null = null;

  constructor(
    private readonly chain: Chain,
    private readonly anim: Animation,
    private readonly options: SampleOptions = {},
  ) {
    checkAnimation(chain, anim);
    const n = (this.n = chain.n),
      keys = anim.keys,
      K = keys.length,
      fps = anim.fps;
    const F = (this.frameTotal = frameCount(anim));
    this.times = new Float64Array(F);
    this.thetas = new Float64Array(F * n);
    this.ikError = new Float64Array(F);
    this.keyFrames = new Int32Array(K);
    const goalsStart = options.goalsStart ?? DEFAULT_GOALS_START;
    if (goalsStart !== 'inbetween' && goalsStart !== 'previous')
      throw new RangeError(
        `options.goalsStart must be 'inbetween' or 'previous' (got ${describeValue(goalsStart)})`,
      );
    this.goalsStart = goalsStart;
    this.floating = chain.root === 'floating';
    this.start = new Float64Array(n);
    const m = chain.effectors.count;
    this.frames = new Float64Array(16 * chain.frameCount);
    this.ea = new Float64Array(3 * m);
    this.eb = new Float64Array(3 * m);
    if (K === 0) return;
    const k0 = frameOf(fps, keys[0].t);
    for (let f = 0; f < F; f++) this.times[f] = (k0 + f) / fps;
    for (let i = 0; i < K; i++) {
      this.keyFrames[i] = frameOf(fps, keys[i].t) - k0;
      const th = keys[i].theta,
        o = this.keyFrames[i] * n;
      for (let j = 0; j < n; j++) this.thetas[o + j] = th[j];
    }
  }

  /** The frames final so far, from the first (the keys' frames are set from the start). */
  get ready(): number {
    const K = this.anim.keys.length;
    if (K === 0) return 0;
    if (this.segment + 1 >= K) return this.frameTotal;
    return this.segmentReady ? this.nextFrame : this.keyFrames[this.segment] + 1;
  }

  /** Whether frame f (0-based from the first key's) is final: one of the first `ready`, or a key's own. */
  isReady(f: number): boolean {
    if (f < this.ready) return true;
    const kf = this.keyFrames;
    for (let i = 0; i < kf.length; i++) if (kf[i] === f) return true;
    return false;
  }

  /** Whether every frame is done. */
  get done(): boolean {
    return this.ready === this.frameTotal;
  }

  /** The IK iterations so far. */
  get ikIterations(): number {
    return this.iterations;
  }

  /** Compute frames in order until this call's IK iterations reach `budget`; returns done. */
  advance(budget: number): boolean {
    const keys = this.anim.keys,
      K = keys.length;
    const before = this.iterations;
    let sampled = 0;
    while (this.segment + 1 < K) {
      if (sampled > 0 && this.iterations - before >= budget) return false;
      if (!this.segmentReady) this.beginSegment();
      const fb = this.keyFrames[this.segment + 1];
      if (this.nextFrame < fb) {
        this.sampleFrame(this.nextFrame++);
        sampled++;
      } else {
        this.segment++;
        this.segmentReady = false;
      }
    }
    return true;
  }

  /** Every frame (advancing to the end first). */
  result(): SampledAnimation {
    if (!this.done) this.advance(Infinity);
    return this.view();
  }

  /** The frames as they are now, without advancing: only the first `ready` are final. */
  view(): SampledAnimation {
    return {
      n: this.n,
      times: this.times,
      thetas: this.thetas,
      keyFrames: this.keyFrames,
      ikError: this.ikError,
      ikIterations: this.iterations,
    };
  }

  /** The set-up of segment `segment`: the keys' slerp ends and, for 'goals', the goals' ends. */
  private beginSegment(): void {
    const chain = this.chain,
      keys = this.anim.keys,
      s = this.segment;
    const a = keys[s],
      b = keys[s + 1];
    if (this.floating) {
      quatFromYawPitchRoll(
        this.qa,
        a.theta[ROOT_YAW],
        a.theta[ROOT_YAW + 1],
        a.theta[ROOT_YAW + 2],
      );
      quatFromYawPitchRoll(
        this.qb,
        b.theta[ROOT_YAW],
        b.theta[ROOT_YAW + 1],
        b.theta[ROOT_YAW + 2],
      );
    }
    const fa = this.keyFrames[s],
      span = this.keyFrames[s + 1] - fa;
    if (a.interp === 'goals' && span > 1) {
      const m = chain.effectors.count,
        frames = this.frames;
      // G_e(u) = (1 − u) E_e(θ_a) + u E_e(θ_b): the effectors' positions at the two keys
      for (const [theta, e] of [
        [a.theta, this.ea],
        [b.theta, this.eb],
      ] as const) {
        computeFrames(chain, theta, frames);
        for (let k = 0; k < m; k++)
          for (let c = 0; c < 3; c++) e[3 * k + c] = frames[16 * (chain.jointCount + k) + 12 + c];
      }
      this.solver ??= new IKSolver(chain, a.theta, {
        maxIterations: GOALS_FRAME_ITERATIONS,
        ...this.options.ik,
        restarts: 0,
      });
      const ea = this.ea;
      this.solver.setGoals(
        chain.effectors.names.map((effector, k) => ({
          effector,
          position: [ea[3 * k], ea[3 * k + 1], ea[3 * k + 2]],
        })),
      );
    }
    this.nextFrame = fa + 1;
    this.segmentReady = true;
  }

  /** Frame f of the current segment (fa < f < fb). */
  private sampleFrame(f: number): void {
    const chain = this.chain,
      n = this.n,
      keys = this.anim.keys,
      s = this.segment,
      thetas = this.thetas;
    const a = keys[s],
      b = keys[s + 1],
      p0 = keys[Math.max(0, s - 1)].theta,
      p3 = keys[Math.min(keys.length - 1, s + 2)].theta;
    const fa = this.keyFrames[s],
      span = this.keyFrames[s + 1] - fa,
      mode = a.interp,
      lower = chain.lower,
      upper = chain.upper;
    const u = (f - fa) / span,
      o = f * n,
      prev = o - n;
    if (mode === 'linear') {
      for (let j = 0; j < n; j++) thetas[o + j] = lerp(a.theta[j], b.theta[j], u);
    } else if (mode === 'spline') {
      for (let j = 0; j < n; j++) {
        const v = catmullRom(p0[j], a.theta[j], b.theta[j], p3[j], u);
        thetas[o + j] = v < lower[j] ? lower[j] : v > upper[j] ? upper[j] : v;
      }
    } else if (this.goalsStart === 'inbetween') {
      // the IK's start: the linear in-between (the root's orientation set below)
      for (let j = 0; j < n; j++) thetas[o + j] = lerp(a.theta[j], b.theta[j], u);
    } else {
      // the IK's start: the previous frame (the root's orientation set below)
      for (let j = 0; j < n; j++) thetas[o + j] = thetas[prev + j];
    }
    if (this.floating) {
      // the root's orientation: slerp of the keys', back to angles nearest the previous frame's
      slerpQuat(this.q, this.qa, this.qb, u);
      for (let c = 0; c < 3; c++) this.rootRef[c] = thetas[prev + ROOT_YAW + c];
      yawPitchRollNearest(thetas, this.q, this.rootRef, o + ROOT_YAW, 0);
    }
    if (mode === 'goals') {
      const ik = this.solver!,
        m = chain.effectors.count,
        ea = this.ea,
        eb = this.eb,
        start = this.start;
      for (let k = 0; k < m; k++) {
        ik.setGoalPosition(
          k,
          lerp(ea[3 * k], eb[3 * k], u),
          lerp(ea[3 * k + 1], eb[3 * k + 1], u),
          lerp(ea[3 * k + 2], eb[3 * k + 2], u),
        );
      }
      for (let j = 0; j < n; j++) start[j] = thetas[o + j];
      ik.setTheta(start);
      const rec = ik.solve();
      this.iterations += rec.totalIterations;
      let worst = 0;
      for (let k = 0; k < m; k++) if (rec.positionErrors[k] > worst) worst = rec.positionErrors[k];
      // the record's errors are those of the pose before its last step: after 'converged' that is
      // the pose kept; else the errors of the pose kept (evaluate())
      if (rec.status !== 'converged') {
        const r = ik.evaluate();
        worst = 0;
        for (let k = 0; k < m; k++) if (r.positionErrors[k] > worst) worst = r.positionErrors[k];
      }
      this.ikError[f] = worst;
      for (let j = 0; j < n; j++) thetas[o + j] = ik.theta[j];
    }
  }
}

// ------------------------------------------------------------------ CSV

/**
 * The frames as CSV: the header `t,<joint names>` (names quoted by RFC 4180 when needed), then one
 * row per frame, t and θ as JavaScript writes a double (the shortest text that reads back to the
 * same number: full precision). Lines end in \n, the last one too.
 */
export function animationToCSV(chain: Chain, sampled: SampledAnimation): string {
  const n = chain.n;
  if (sampled.n !== n)
    throw new RangeError(
      `animationToCSV: the frames have ${sampled.n} joints; the chain "${chain.name}" has ${n}`,
    );
  const lines = [['t', ...chain.jointNames].map(csvCell).join(',')];
  const row = new Array<string>(n + 1);
  for (let f = 0; f < sampled.times.length; f++) {
    row[0] = String(sampled.times[f]);
    for (let j = 0; j < n; j++) row[j + 1] = String(sampled.thetas[f * n + j]);
    lines.push(row.join(','));
  }
  return `${lines.join('\n')}\n`;
}

// ------------------------------------------------------------------ JSON

export const ANIMATION_FORMAT = 'ik-animation';
export const ANIMATION_VERSION = 1;
/** The longest JSON text parseAnimation reads (a file could otherwise ask for any size). */
export const MAX_ANIMATION_JSON_LENGTH = 16 * 1024 * 1024;
const DOC_KEYS = ['format', 'version', 'chain', 'fps', 'joints', 'keys', 'about'] as const;
const KEY_KEYS = ['t', 'interp', 'theta'] as const;

/** A JSON animation that cannot be read; `path` is the field, e.g. `keys[1].theta[4]`. */
export class AnimationFormatError extends Error {
  readonly path: string;
  constructor(path: string, message: string) {
    super(path ? `${path} ${message}` : message);
    this.name = 'AnimationFormatError';
    this.path = path;
  }
}
const formatFail: Fail = (path, message) => {
  throw new AnimationFormatError(path, message);
};

/**
 * The versioned JSON form:
 *   { "format": "ik-animation", "version": 1, "chain": <chain.name>, "fps": 24 | 30,
 *     "joints": [<chain.jointNames>], "keys": [{ "t": s, "interp": "...", "theta": [...] }, …] }
 * one key per line, numbers in full precision (JSON.stringify's shortest round-trip form).
 */
export function animationToJSON(chain: Chain, anim: Animation): string {
  checkAnimation(chain, anim);
  const head = [
    `  "format": ${JSON.stringify(ANIMATION_FORMAT)}`,
    `  "version": ${ANIMATION_VERSION}`,
    `  "chain": ${JSON.stringify(chain.name)}`,
    `  "fps": ${anim.fps}`,
    `  "joints": ${JSON.stringify(chain.jointNames)}`,
  ];
  const keys = anim.keys.map(
    (k) => `    ${JSON.stringify({ t: k.t, interp: k.interp, theta: k.theta })}`,
  );
  return `{\n${head.join(',\n')},\n  "keys": [${keys.length ? `\n${keys.join(',\n')}\n  ` : ''}]\n}\n`;
}

function checkKnown(obj: Record<string, unknown>, known: readonly string[], path: string): void {
  for (const key of Object.keys(obj)) {
    if (!known.includes(key))
      formatFail(
        path ? `${path}.${key}` : key,
        `is not a known field (known: ${known.join(', ')})`,
      );
  }
}

/**
 * Fit decoded keys to the chain: θ's length, a prismatic joint's supported range (chain.checkTheta;
 * an error naming keys[i].theta[j]), then every value clamped into its joint's limits.
 */
export function fitToChain(chain: Chain, anim: Animation, fail: Fail = rangeFail): Animation {
  const keys = anim.keys.map((k, i) => {
    if (k.theta.length !== chain.n)
      fail(
        `keys[${i}].theta`,
        `has ${k.theta.length} values; the chain "${chain.name}" has ${chain.n} joints`,
      );
    try {
      chain.checkTheta(k.theta, `keys[${i}].theta`);
    } catch (e) {
      // its message starts with the field, keys[i].theta[j]
      const msg = (e as Error).message,
        at = msg.indexOf(' ');
      fail(msg.slice(0, at), msg.slice(at + 1));
    }
    const theta = k.theta.map((v, j) =>
      v < chain.lower[j] ? chain.lower[j] : v > chain.upper[j] ? chain.upper[j] : v,
    );
    return freezeKey(k.t, theta, k.interp);
  });
  return freezeAnimation(anim.fps, keys);
}

/**
 * Read the JSON form (text, or a value already parsed) for `chain`. Plain data: nothing is
 * evaluated. Every field is checked, and the first bad one throws an AnimationFormatError whose
 * message names it:
 *   - format "ik-animation" and version 1 (a later version is refused as newer than the reader);
 *   - chain: the chain's name; joints (optional): the chain's joint names, in order;
 *   - fps 24 or 30; keys: an array of at most MAX_KEYS objects;
 *   - keys[i].t: a finite number of seconds, ≥ 0, ≤ MAX_ANIMATION_TIME, on the frame grid (within
 *     FRAME_GRID_TOLERANCE frames; stored exactly as k/fps), later than keys[i − 1].t;
 *   - keys[i].theta: chain.n finite numbers, a prismatic joint's within the supported range;
 *   - keys[i].interp: 'linear', 'spline' or 'goals' (optional: absent is 'linear').
 * Decisions: an unknown field, at the top or in a key, is refused (a misspelt "interp" would
 * otherwise silently become 'linear'); only "about", a free text, is allowed besides. A joint value
 * outside its joint's limits is clamped into them, as the playground takes a θ from a link
 * (link.ts resolveForChain): a file from a chain whose limits changed still opens.
 */
export function parseAnimation(chain: Chain, input: string | unknown): Animation {
  let doc: unknown = input;
  if (typeof input === 'string') {
    if (input.length > MAX_ANIMATION_JSON_LENGTH)
      formatFail(
        '',
        `the animation has ${input.length} characters; at most ${MAX_ANIMATION_JSON_LENGTH} are read`,
      );
    try {
      doc = JSON.parse(input);
    } catch (e) {
      formatFail('', `the animation is not valid JSON (${(e as Error).message})`);
    }
  }
  if (typeof doc !== 'object' || doc === null || Array.isArray(doc))
    formatFail(
      '',
      `the animation must be a JSON object { format, version, chain, fps, keys } (got ${describeValue(doc)})`,
    );
  const d = doc as Record<string, unknown>;
  checkKnown(d, DOC_KEYS, '');
  if (d.format !== ANIMATION_FORMAT)
    formatFail(
      'format',
      `must be ${JSON.stringify(ANIMATION_FORMAT)} (got ${describeValue(d.format)})`,
    );
  if (d.version !== ANIMATION_VERSION) {
    formatFail(
      'version',
      typeof d.version === 'number' && Number.isInteger(d.version) && d.version > ANIMATION_VERSION
        ? `is ${d.version}, newer than this reader (version ${ANIMATION_VERSION})`
        : `must be ${ANIMATION_VERSION} (got ${describeValue(d.version)})`,
    );
  }
  if (d.chain !== chain.name)
    formatFail(
      'chain',
      `must be ${JSON.stringify(chain.name)}, the chain it is loaded on (got ${describeValue(d.chain)})`,
    );
  if (d.about !== undefined && typeof d.about !== 'string')
    formatFail('about', `must be a string (got ${describeValue(d.about)})`);
  if (d.joints !== undefined) {
    if (!Array.isArray(d.joints))
      formatFail(
        'joints',
        `must be an array of the chain's ${chain.n} joint names (got ${describeValue(d.joints)})`,
      );
    const names = d.joints as unknown[];
    if (names.length !== chain.n)
      formatFail(
        'joints',
        `has ${names.length} names; the chain "${chain.name}" has ${chain.n} joints`,
      );
    names.forEach((name, j) => {
      if (name !== chain.jointNames[j])
        formatFail(
          `joints[${j}]`,
          `must be ${JSON.stringify(chain.jointNames[j])} (got ${describeValue(name)})`,
        );
    });
  }
  if (Array.isArray(d.keys)) {
    d.keys.forEach((k, i) => {
      if (typeof k === 'object' && k !== null && !Array.isArray(k))
        checkKnown(k as Record<string, unknown>, KEY_KEYS, `keys[${i}]`);
    });
  }
  const anim = buildAnimation(d.fps, d.keys, formatFail, true, chain.n);
  return fitToChain(chain, anim, formatFail);
}

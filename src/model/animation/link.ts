/**
 * An animation as one URL parameter (ANIMATION_PARAM, `anim=`), in the conventions of
 * src/model/link.ts: base64url (RFC 4648 §5, no padding), a version in the data, untrusted input
 * refused as a whole with a LinkError naming the parameter and saying what is wrong, never
 * anything evaluated. Synchronous (no deflate: the bytes below are already compact, and a
 * CompressionStream would make the API async).
 *
 * The bytes (v1): unsigned LEB128 varints ("uv") and zigzag varints ("zv", z = 2v for v ≥ 0,
 * −2v − 1 for v < 0):
 *   [1: version] [2: chain fingerprint] uv fps, uv n (joints), uv K (keys),
 *   K × ( uv frame (the first key's frame; then the step from the previous key, ≥ 1),
 *         [1: interp 0 linear | 1 spline | 2 goals],
 *         n × zv (q_j − q′_j) )          q_j = round(θ_j / quantum_j), q′ the previous key's (0 before the first)
 *   [2: checksum]
 * The fingerprint is FNV-1a of the chain's name and joint names (a link for another chain is
 * refused, not misread); the checksum is FNV-1a of all the bytes before it (a damaged link is
 * refused). Both keep the low 16 bits.
 *
 * Quantisation: times are whole frames, exact. A revolute joint's angle to ANGLE_QUANTUM = 10⁻⁴
 * rad (0.0057°, an error at most 5·10⁻⁵ rad: 0.05 mm at the end of a 1 m arm); a prismatic
 * joint's value (the floating root's x, y, z) to lengthQuantum(chain) = 10^(⌊log₁₀ s⌋ − 4), s the
 * chain's scale (10⁻⁴ for the lamp, s ≈ 1.2: 0.1 mm when the unit is the metre). Decoding gives
 * q · quantum; a value that quantisation pushed past a joint's limit (by at most half a quantum)
 * is clamped back, as parseAnimation clamps. Encoding the decoded animation gives the same text.
 *
 * Size: the luxo lamp's 10 joints take about 2 bytes a value after the first key, about 30
 * characters a key; a link is at most MAX_ANIMATION_LINK_LENGTH characters (the page's reader
 * limit per parameter, urlState.MAX_VALUE_LENGTH), and encodeAnimation returns null when the
 * animation does not fit (or holds a value too large to quantise, |θ/quantum| > 2⁵⁰).
 */
import { type Chain, JOINT_PRISMATIC } from '../../solver/index.ts';
import { LinkError, fromBase64url, toBase64url } from '../link.ts';
import { MAX_VALUE_LENGTH } from '../urlState.ts';
import {
  type Animation,
  type AnimationFps,
  KEY_INTERPOLATIONS,
  MAX_ANIMATION_TIME,
  MAX_KEYS,
  createAnimation,
  fitToChain,
} from './animation.ts';

/** The URL parameter of an animation. */
export const ANIMATION_PARAM = 'anim';
/** The encoding's version (the first byte). */
export const ANIMATION_LINK_VERSION = 1;
/** The longest link encodeAnimation writes and decodeAnimation reads. */
export const MAX_ANIMATION_LINK_LENGTH = MAX_VALUE_LENGTH;
/** A revolute joint's quantum, rad. */
export const ANGLE_QUANTUM = 1e-4;
/** The largest |q| written: z = 2|q| + 1 stays an exact double. */
const MAX_Q = 2 ** 50;

/** The decimal exponent of ANGLE_QUANTUM. */
const ANGLE_EXPONENT = -4;
/** The decimal exponent of a prismatic joint's quantum: ⌊log₁₀ s⌋ − 4, s = chain.scale. */
function lengthExponent(chain: Chain): number {
  return Math.floor(Math.log10(chain.scale)) - 4;
}
/** A prismatic joint's quantum: 10^(⌊log₁₀ s⌋ − 4), s = chain.scale. */
export function lengthQuantum(chain: Chain): number {
  const e = lengthExponent(chain);
  // 1 / 10^|e|: the double nearest 10^e (10 ** −4 is 0.00009999999999999999)
  return e < 0 ? 1 / 10 ** -e : 10 ** e;
}

/**
 * Per joint, 10^|e| of its quantum 10^e (an exact double for |e| ≤ 22), signed: −10^|e| when
 * e < 0. θ ↦ q = round(θ · 10^|e|) and back q / 10^|e| for e < 0 (a division by an exact power of
 * ten gives the double nearest the decimal q·10^e, so 5000 quanta read back as 0.5, not
 * 0.49999999999999994); × and ÷ swapped for e ≥ 0.
 */
function quanta(chain: Chain): Float64Array {
  const le = lengthExponent(chain);
  return Float64Array.from({ length: chain.n }, (_, j) => {
    const e = chain.coordinateTypes[j] === JOINT_PRISMATIC ? le : ANGLE_EXPONENT;
    return e < 0 ? -(10 ** -e) : 10 ** e;
  });
}
function quantise(theta: number, p: number): number {
  return Math.round(p < 0 ? theta * -p : theta / p);
}
function dequantise(q: number, p: number): number {
  return p < 0 ? q / -p : q * p;
}

/** FNV-1a (32 bits) of bytes. */
function fnv1a(bytes: Uint8Array, end = bytes.length): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < end; i++) {
    h ^= bytes[i];
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h;
}

/** The low 16 bits of FNV-1a of the chain's name and joint names (NUL-separated). */
export function chainFingerprint(chain: Chain): number {
  return fnv1a(new TextEncoder().encode([chain.name, ...chain.jointNames].join('\0'))) & 0xffff;
}

// ------------------------------------------------------------------ encode

function writeUV(out: number[], v: number): void {
  while (v >= 128) {
    out.push((v % 128) + 128);
    v = Math.floor(v / 128);
  }
  out.push(v);
}

function writeZV(out: number[], v: number): void {
  writeUV(out, v >= 0 ? 2 * v : -2 * v - 1);
}

/**
 * The animation as the value of `anim=` (base64url), or null when it does not fit in
 * MAX_ANIMATION_LINK_LENGTH characters (or holds a value too large to quantise). Throws a
 * RangeError naming the field when the animation does not fit the chain (checkAnimation's rules:
 * θ's length, finite values within the limits).
 */
export function encodeAnimation(chain: Chain, anim: Animation): string | null {
  const fitted = fitToChain(chain, anim);
  fitted.keys.forEach((k, i) =>
    k.theta.forEach((v, j) => {
      if (v !== anim.keys[i].theta[j])
        throw new RangeError(
          `keys[${i}].theta[${j}] (joint "${chain.jointNames[j]}") is ${anim.keys[i].theta[j]}, outside its limits [${chain.lower[j]}, ${chain.upper[j]}]`,
        );
    }),
  );
  const n = chain.n,
    quantum = quanta(chain),
    fp = chainFingerprint(chain);
  const bytes: number[] = [ANIMATION_LINK_VERSION, fp >> 8, fp & 0xff];
  writeUV(bytes, anim.fps);
  writeUV(bytes, n);
  writeUV(bytes, anim.keys.length);
  const prevQ = new Float64Array(n);
  let prevFrame = 0;
  for (const key of anim.keys) {
    const frame = Math.round(key.t * anim.fps);
    writeUV(bytes, frame - prevFrame);
    prevFrame = frame;
    bytes.push(KEY_INTERPOLATIONS.indexOf(key.interp));
    for (let j = 0; j < n; j++) {
      const q = quantise(key.theta[j], quantum[j]);
      if (!(Math.abs(q) <= MAX_Q)) return null;
      writeZV(bytes, q - prevQ[j]);
      prevQ[j] = q;
    }
    // 4 characters per 3 bytes: give up early on a long animation
    if (bytes.length > (MAX_ANIMATION_LINK_LENGTH * 3) / 4) return null;
  }
  const sum = fnv1a(Uint8Array.from(bytes)) & 0xffff;
  bytes.push(sum >> 8, sum & 0xff);
  const text = toBase64url(Uint8Array.from(bytes));
  return text.length > MAX_ANIMATION_LINK_LENGTH ? null : text;
}

// ------------------------------------------------------------------ decode

class Reader {
  at = 0;
  constructor(
    readonly bytes: Uint8Array,
    readonly end: number,
  ) {}
  byte(what: string): number {
    if (this.at >= this.end)
      throw new LinkError(
        ANIMATION_PARAM,
        `it ends early, in ${what}: the link is cut off or damaged`,
      );
    return this.bytes[this.at++];
  }
  uv(what: string): number {
    let v = 0,
      scale = 1;
    for (let i = 0; ; i++) {
      // 8 bytes hold 56 bits, more than any value written (≤ 2⁵¹)
      if (i === 8)
        throw new LinkError(
          ANIMATION_PARAM,
          `it holds a number too long in ${what}: the link is damaged`,
        );
      const b = this.byte(what);
      v += (b & 127) * scale;
      if (b < 128) return v;
      scale *= 128;
    }
  }
  zv(what: string): number {
    const z = this.uv(what);
    return z % 2 === 0 ? z / 2 : -(z + 1) / 2;
  }
}

/**
 * The animation in an `anim=` value, for `chain`. Throws a LinkError (param ANIMATION_PARAM) that
 * says what is wrong, naming the field when one is: too long, not base64url, another version,
 * written for another chain (fingerprint or joint count), damaged (checksum, cut off, trailing
 * bytes), or a field out of range (keys[i].t, keys[i].interp, keys[i].theta[j]).
 */
export function decodeAnimation(chain: Chain, value: string): Animation {
  const fail = (message: string): never => {
    throw new LinkError(ANIMATION_PARAM, message);
  };
  if (typeof value !== 'string') fail('it is not text');
  if (value.length > MAX_ANIMATION_LINK_LENGTH)
    fail(`it has ${value.length} characters; at most ${MAX_ANIMATION_LINK_LENGTH} are read`);
  if (value.length === 0) fail('it is empty');
  const bytes = fromBase64url(value, ANIMATION_PARAM);
  if (bytes.length < 5) fail('it is too short to be an animation: the link is cut off or damaged');
  if (bytes[0] !== ANIMATION_LINK_VERSION) {
    fail(
      bytes[0] > ANIMATION_LINK_VERSION
        ? `it is version ${bytes[0]}, newer than this page (version ${ANIMATION_LINK_VERSION})`
        : `it is not an animation link (version byte ${bytes[0]}): the link is damaged`,
    );
  }
  const end = bytes.length - 2,
    sum = fnv1a(bytes, end) & 0xffff;
  if (sum !== ((bytes[end] << 8) | bytes[end + 1]))
    fail('its checksum does not match: the link is damaged (or cut off)');
  if (((bytes[1] << 8) | bytes[2]) !== chainFingerprint(chain))
    fail(`it was written for another chain than "${chain.name}" (its joints differ)`);
  const r = new Reader(bytes, end);
  r.at = 3;
  const fps = r.uv('fps');
  if (fps !== 24 && fps !== 30) fail(`fps must be 24 or 30 (got ${fps})`);
  const n = r.uv('the joint count');
  if (n !== chain.n) fail(`it is for a chain of ${n} joints; "${chain.name}" has ${chain.n}`);
  const K = r.uv('the key count');
  if (K > MAX_KEYS) fail(`keys: it has ${K} keys; at most ${MAX_KEYS} are allowed`);
  const quantum = quanta(chain),
    q = new Float64Array(n);
  const keys: { t: number; theta: number[]; interp: (typeof KEY_INTERPOLATIONS)[number] }[] = [];
  let frame = 0;
  for (let i = 0; i < K; i++) {
    const step = r.uv(`keys[${i}].t`);
    if (i > 0 && step === 0)
      fail(`keys[${i}].t is the frame of keys[${i - 1}]; keys must be at distinct frames`);
    frame += step;
    if (frame / fps > MAX_ANIMATION_TIME)
      fail(
        `keys[${i}].t must be at most ${MAX_ANIMATION_TIME} s (got frame ${frame} at ${fps} fps)`,
      );
    const code = r.byte(`keys[${i}].interp`);
    if (code >= KEY_INTERPOLATIONS.length)
      fail(`keys[${i}].interp must be 0 (linear), 1 (spline) or 2 (goals) (got ${code})`);
    const theta = new Array<number>(n);
    for (let j = 0; j < n; j++) {
      q[j] += r.zv(`keys[${i}].theta[${j}]`);
      if (!(Math.abs(q[j]) <= MAX_Q))
        fail(`keys[${i}].theta[${j}] is out of range: the link is damaged`);
      theta[j] = dequantise(q[j], quantum[j]);
    }
    keys.push({ t: frame / fps, theta, interp: KEY_INTERPOLATIONS[code] });
  }
  if (r.at !== end) fail(`it has ${end - r.at} bytes after the last key: the link is damaged`);
  let anim: Animation;
  try {
    anim = createAnimation(fps as AnimationFps, keys);
  } catch (e) {
    return fail((e as Error).message);
  }
  return fitToChain(chain, anim, (path, message) => fail(`${path} ${message}`));
}

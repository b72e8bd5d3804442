/**
 * An exercise's answer key, sealed into its markup so that view-source does not hand over the
 * answers: the numeric answer, which options are right, the feedback on each option, and the
 * `right:` and `solution:` text. The build seals it (build/lessons/compile.ts); the page unseals
 * it when it marks an answer, shows an answer, or opens the teacher view.
 *
 * This is obfuscation, not security: a static site cannot keep a determined student from its
 * own answers. The sealed text is the UTF-8 JSON of the key, XORed with a mulberry32 stream
 * seeded by a hash of the exercise's id, in base64. Pure TypeScript (Node and the browser).
 */
import { mulberry32Next } from '../../solver/index.ts';

export interface AnswerKey {
  /** The numeric answer, as the lesson writes it ("2.414", "1/2"), or absent. */
  readonly answer?: string;
  /** The indexes of the right options (choice and predict). */
  readonly correct?: readonly number[];
  /** Per option, its feedback markup ('' for none). */
  readonly feedback?: readonly string[];
  /** The `right:` lines, as markup. */
  readonly right: readonly string[];
  /** The `solution:` lines, as markup. */
  readonly solution: readonly string[];
}

/** FNV-1a of the salt: the stream's seed. */
function seedOf(salt: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < salt.length; i++) h = Math.imul(h ^ salt.charCodeAt(i), 0x01000193) >>> 0;
  return h;
}

/** XOR the bytes with the salt's stream, in place. */
function xorStream(bytes: Uint8Array, salt: string): Uint8Array {
  const state = new Uint32Array([seedOf(salt)]);
  for (let i = 0; i < bytes.length; i++) bytes[i] ^= Math.floor(mulberry32Next(state) * 256);
  return bytes;
}

function toBase64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i++) s += String.fromCharCode(bytes[i]);
  return btoa(s);
}

function fromBase64(text: string): Uint8Array {
  const s = atob(text);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

/** Seal a key for the exercise `salt` (its id). */
export function sealAnswerKey(key: AnswerKey, salt: string): string {
  return toBase64(xorStream(new TextEncoder().encode(JSON.stringify(key)), salt));
}

/** An error in a sealed key: the markup was changed or cut. */
export class AnswerKeyError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'AnswerKeyError';
  }
}

const isStrings = (v: unknown): v is string[] =>
  Array.isArray(v) && v.every((x) => typeof x === 'string');

/** Unseal a key sealed for `salt`; an AnswerKeyError when it is not one. */
export function unsealAnswerKey(sealed: string, salt: string): AnswerKey {
  let v: unknown;
  try {
    v = JSON.parse(
      new TextDecoder('utf-8', { fatal: true }).decode(xorStream(fromBase64(sealed), salt)),
    );
  } catch {
    throw new AnswerKeyError(
      `the answer key of exercise ${salt} cannot be read: rebuild the lesson`,
    );
  }
  const k = v as Record<string, unknown>;
  const ok =
    k !== null &&
    typeof k === 'object' &&
    isStrings(k.right) &&
    isStrings(k.solution) &&
    (k.answer === undefined || typeof k.answer === 'string') &&
    (k.correct === undefined ||
      (Array.isArray(k.correct) && k.correct.every((i) => Number.isInteger(i) && i >= 0))) &&
    (k.feedback === undefined || isStrings(k.feedback));
  if (!ok)
    throw new AnswerKeyError(`the answer key of exercise ${salt} is malformed: rebuild the lesson`);
  return k as unknown as AnswerKey;
}

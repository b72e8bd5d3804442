/**
 * Links to the playground, read and written.
 *
 * The compact form, which Copy link writes: `?z=<base64url>`, the plain query (the parameters of
 * urlState.ts: preset=…&theta=…&chain=…) deflated with CompressionStream('deflate-raw') and
 * encoded base64url (RFC 4648 §5, no padding). A 60-joint custom chain with its pose and goal is
 * about 12,500 characters plain and 1,500 compact. The parameter's name is the format's version:
 * another encoding would get another name, and z= keeps opening.
 *
 * Reading: every plain form still opens (urlState.parseState). A z= value is untrusted input: it
 * is refused as a whole, with a notice naming “z”, when it is longer than the reader's limit
 * (MAX_VALUE_LENGTH), is not base64url, is not deflate data, inflates to more than
 * MAX_INFLATED_BYTES (a zip bomb stops there), is not UTF-8, or holds a parameter the reader does
 * not know (which is how a tampered link usually shows, raw deflate having no checksum). What it
 * inflates to is read by parseState as plain parameters, field by field, exactly as a plain link;
 * nothing from a link is ever run or inserted as HTML. Plain parameters written next to z= (say
 * `&projector` added by hand for a lecture room) override the ones inside it; a bad one is named
 * and leaves the link's value.
 *
 * Both forms then go through resolveForChain: the checks that need the chain (the chain text
 * itself, by parseCustomChain as in the JSON box; θ's length and range; the goal's bound), so that
 * the page never starts on a value its model would refuse.
 *
 * Pure: no DOM. CompressionStream and DecompressionStream are globals of browsers and of Node 20,
 * so the unit tests run this code as the page does.
 */
import { type Chain, anyPresetByKey, createChain, inPlane } from '../solver/index.ts';
import { parseCustomChain } from './customChain.ts';
import { maxGoalCoordinate } from './ikModel.ts';
import { LAMBDA_MAX_FACTOR } from './options.ts';
import {
  KNOWN_PARAMS,
  LAMBDA_RANGE,
  MAX_CHAIN_VALUE_LENGTH,
  MAX_VALUE_LENGTH,
  type ParsedState,
  type PlaygroundState,
  bound,
  parseState,
  serializeState,
} from './urlState.ts';

/** The compact link's parameter. */
export const COMPACT_PARAM = 'z';
/**
 * The most a z= value may inflate to, in bytes. 64× what the reader's limit lets z= carry (4,000
 * base64url characters are 3,000 bytes of deflate), and about 20× a 60-joint chain's plain form,
 * so every real state fits; deflate can expand about 1,000-fold, so without the cap a 4 KB link
 * could ask for 3 MB. Reading stops as soon as the output passes it.
 */
export const MAX_INFLATED_BYTES = MAX_CHAIN_VALUE_LENGTH;

const IN_COMPACT = ` in the compact link “${COMPACT_PARAM}”`;

/** A compact link that cannot be decoded; `param` is the URL parameter to name. */
export class LinkError extends Error {
  constructor(
    readonly param: string,
    message: string,
  ) {
    super(message);
    this.name = 'LinkError';
  }
}

// ------------------------------------------------------------------ base64url

const BASE64URL = /^[A-Za-z0-9_-]*$/;

export function toBase64url(bytes: Uint8Array): string {
  let bin = '';
  // in slices: String.fromCharCode(...all) would overflow the argument limit on large inputs
  for (let i = 0; i < bytes.length; i += 0x2000)
    bin += String.fromCharCode(...bytes.subarray(i, i + 0x2000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** Throws a LinkError naming `param` (default z) unless `text` is base64url without padding. */
export function fromBase64url(text: string, param: string = COMPACT_PARAM): Uint8Array {
  // a length of 4k + 1 is no whole number of bytes
  if (!BASE64URL.test(text) || text.length % 4 === 1) {
    throw new LinkError(param, 'it is not base64url text (letters, digits, - and _)');
  }
  const bin = atob(
    text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4),
  );
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

// ------------------------------------------------------------------ deflate-raw

async function readAll(stream: ReadableStream<Uint8Array>, maxBytes: number): Promise<Uint8Array> {
  const reader = stream.getReader();
  const parts: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    let r: ReadableStreamReadResult<Uint8Array>;
    try {
      r = await reader.read();
    } catch (e) {
      throw new LinkError(
        COMPACT_PARAM,
        `it is not deflate data (${e instanceof Error ? e.message : String(e)})`,
      );
    }
    if (r.done) break;
    total += r.value.byteLength;
    if (total > maxBytes) {
      // stop inflating: the rest is never produced (and the writer's side errors, caught below)
      reader.cancel().catch(() => {});
      throw new LinkError(
        COMPACT_PARAM,
        `it inflates to more than ${maxBytes} bytes, the most a link may hold`,
      );
    }
    parts.push(r.value);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.byteLength;
  }
  return out;
}

/** Run `bytes` through a (De)CompressionStream, reading at most maxBytes of output. */
async function transform(
  stream: CompressionStream | DecompressionStream,
  bytes: Uint8Array,
  maxBytes: number,
): Promise<Uint8Array> {
  const writer = stream.writable.getWriter();
  // a bad input errors the readable side, which readAll reports; the writer's promises reject
  // too and are only caught here (an unhandled rejection is a console error on the page)
  writer.write(new Uint8Array(bytes)).catch(() => {});
  writer.close().catch(() => {});
  return readAll(stream.readable, maxBytes);
}

export async function deflateRaw(bytes: Uint8Array): Promise<Uint8Array> {
  return transform(new CompressionStream('deflate-raw'), bytes, Infinity);
}

/** Inflate raw deflate data; a LinkError naming z when it is not deflate or passes maxBytes. */
export async function inflateRaw(
  bytes: Uint8Array,
  maxBytes = MAX_INFLATED_BYTES,
): Promise<Uint8Array> {
  return transform(new DecompressionStream('deflate-raw'), bytes, maxBytes);
}

// ------------------------------------------------------------------ z= ⇄ the plain query

/** The plain query (no '?') as a z= value. */
export async function encodeCompact(plainQuery: string): Promise<string> {
  return toBase64url(await deflateRaw(new TextEncoder().encode(plainQuery)));
}

/** The plain query inside a z= value; a LinkError naming z when it is not one. */
export async function decodeCompact(value: string): Promise<string> {
  // the length first: nothing longer than the reader's limit is even decoded
  if (value.length > MAX_VALUE_LENGTH) {
    throw new LinkError(
      COMPACT_PARAM,
      `it has ${value.length} characters; at most ${MAX_VALUE_LENGTH} are read`,
    );
  }
  if (value.length === 0) throw new LinkError(COMPACT_PARAM, 'it is empty');
  const bytes = await inflateRaw(fromBase64url(value));
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new LinkError(COMPACT_PARAM, 'it does not inflate to UTF-8 text');
  }
}

/**
 * The parameters inside a z= value, checked as a whole: only parameters the reader knows, each
 * once, and no z= inside (no second round of inflating).
 */
async function compactParams(value: string): Promise<URLSearchParams> {
  const text = await decodeCompact(value);
  const inner = new URLSearchParams(text);
  const seen = new Set<string>();
  for (const k of inner.keys()) {
    if (!KNOWN_PARAMS.includes(k)) {
      throw new LinkError(
        COMPACT_PARAM,
        `it holds a parameter the page does not know (${JSON.stringify(k.replace(/[^\x20-\x7e]/g, '?').slice(0, 40))}): the link is damaged`,
      );
    }
    if (seen.has(k))
      throw new LinkError(COMPACT_PARAM, `it holds “${k}” twice: the link is damaged`);
    seen.add(k);
  }
  return inner;
}

// ------------------------------------------------------------------ reading a link

export interface ReadLink extends ParsedState {
  /** The chain the state is for: the custom chain, or the preset's. */
  chain: Chain;
  /** The custom chain, when chain= held a valid one; null = the preset. */
  custom: Chain | null;
  /** Whether the state came from a compact link (z=). */
  compact: boolean;
}

/**
 * The checks that need the chain, after parseState: the chain text (parseCustomChain, the JSON
 * box's function), θ (one value per joint, within the limits' clamp and the supported range), the
 * goal (the model's bound for the chain, also after a planar chain's projection), λ (at most 10 ×
 * the chain's scale, as the model takes it). A value that fails is dropped with a notice naming
 * its parameter, as parseState does.
 */
export function resolveForChain(
  parsed: ParsedState,
  where: (name: string) => string = () => '',
): ReadLink {
  const state: PlaygroundState = { ...parsed.state };
  const notices = [...parsed.notices];
  let custom: Chain | null = null;
  if (state.chain !== null) {
    try {
      custom = parseCustomChain(state.chain);
    } catch (e) {
      notices.push(
        `Ignored the URL parameter “chain”${where('chain')}: ${(e as Error).message}. Using the preset.`,
      );
      state.chain = null;
    }
  }
  const chain = custom ?? createChain(anyPresetByKey(state.preset).spec);
  // a tree has a goal per effector (goals=); a serial chain the one goal G (goal=, orient=)
  if (chain.isTree) {
    for (const [name, had] of [
      ['goal', state.goal !== null],
      ['orient', state.orient !== null],
    ] as const)
      if (had)
        notices.push(
          `Ignored the URL parameter “${name}”${where(name)}: ${chain.name} is a tree with a goal per effector (goals=x,y,z_…, in the order ${chain.effectors.names.join(', ')}). Using its goals.`,
        );
    state.goal = null;
    state.orient = null;
  } else if (state.goals !== null || state.pinsFirst) {
    notices.push(
      `Ignored the URL parameter${state.goals !== null ? ' “goals”' + where('goals') : ' “pinsfirst”' + where('pinsfirst')}: it is for a tree's goals, and ${chain.name} has the one goal G (goal=x,y,z). Using the default goal.`,
    );
    state.goals = null;
    state.pinsFirst = false;
  }
  // CCD turns one end toward one goal, one joint at a time: the model refuses it for a goal per
  // effector, and for mimic joints (a coordinate that turns several)
  const noCCD = chain.isTree ? 'has a goal per effector' : chain.coupled ? 'has mimic joints' : '';
  for (const key of ['method', 'compare'] as const)
    if (noCCD && state[key] === 'ccd') {
      notices.push(
        `Ignored the URL parameter “${key}”${where(key)} (ccd): CCD turns one end toward one goal, one joint at a time, and ${chain.name} ${noCCD}. Using ${key === 'method' ? 'DLS' : 'no compare arm'}.`,
      );
      if (key === 'method') state.method = 'dls';
      else state.compare = 'off';
    }
  if (state.goals !== null) {
    const lim = maxGoalCoordinate(chain),
      M = chain.effectors.count;
    const why =
      state.goals.length !== M
        ? `it has ${state.goals.length} goals and ${chain.name} has ${M} effectors (${chain.effectors.names.join(', ')})`
        : !state.goals.every((g) => g.position.every((x) => Math.abs(x) <= lim))
          ? `expected coordinates within ±${bound(lim)} for ${chain.name}`
          : null;
    if (why !== null) {
      notices.push(
        `Ignored the URL parameter “goals”${where('goals')}: ${why}. Using goals on the effectors.`,
      );
      state.goals = null;
    }
  }
  if (state.theta) {
    if (state.theta.length !== chain.n) {
      notices.push(
        `Ignored the URL parameter “theta”${where('theta')}: it has ${state.theta.length} values and ${chain.name} has ${chain.n} joints. Using the start pose.`,
      );
      state.theta = null;
    } else {
      try {
        // as the model takes it: clamped into the joint limits, then checked (a prismatic joint's supported travel)
        chain.checkTheta(chain.clampToLimits(Float64Array.from(state.theta)), 'theta');
      } catch (e) {
        notices.push(
          `Ignored the URL parameter “theta”${where('theta')}: ${(e as Error).message}. Using the start pose.`,
        );
        state.theta = null;
      }
    }
  }
  if (state.goal) {
    const lim = maxGoalCoordinate(chain);
    const g = state.goal,
      p = inPlane(chain, g);
    if (![g[0], g[1], g[2], p[0], p[1], p[2]].every((x) => Math.abs(x) <= lim)) {
      notices.push(
        `Ignored the URL parameter “goal”${where('goal')} (${g.join(',')}): expected coordinates within ±${bound(lim)} for ${chain.name}. Using the default goal.`,
      );
      state.goal = null;
    }
  }
  if (state.lambda !== null && state.lambda > LAMBDA_MAX_FACTOR * chain.scale) {
    notices.push(
      `Ignored the URL parameter “lambda”${where('lambda')} (${state.lambda}): expected 0 or a number from ${bound(LAMBDA_RANGE[0])} to ` +
        `${bound(LAMBDA_MAX_FACTOR * chain.scale)} (${LAMBDA_MAX_FACTOR} × the scale of ${chain.name}). Using the default.`,
    );
    state.lambda = null;
  }
  return { state, notices, chain, custom, compact: false };
}

/**
 * Read the page's URL (location.search): a compact link (z=) or any plain form. Never throws; a
 * bad z= falls back to the defaults (and any plain parameters beside it) with a notice naming “z”.
 */
export async function readLink(search: string): Promise<ReadLink> {
  const outer = new URLSearchParams(search);
  const z = outer.get(COMPACT_PARAM);
  if (z === null) return resolveForChain(parseState(search));
  const rest = new URLSearchParams();
  const notices: string[] = [];
  for (const [k, v] of outer) {
    if (k === COMPACT_PARAM || rest.has(k)) continue;
    // a plain parameter beside z= keeps the plain reader's limit
    if (v.length > MAX_VALUE_LENGTH)
      notices.push(
        `Ignored the URL parameter “${k}”: it has ${v.length} characters; at most ${MAX_VALUE_LENGTH} are read. Using the default.`,
      );
    else rest.set(k, v);
  }
  let inner: URLSearchParams;
  try {
    inner = await compactParams(z);
  } catch (e) {
    const param = e instanceof LinkError ? e.param : COMPACT_PARAM;
    notices.push(
      `Ignored the URL parameter “${param}” (the compact link): ${(e as Error).message}. Using the defaults.`,
    );
    const r = resolveForChain(parseState(rest.toString()));
    return { ...r, notices: [...notices, ...r.notices] };
  }
  for (const [k, v] of rest) {
    // a bad override is named and leaves the link's own value
    const alone = parseState(new URLSearchParams([[k, v]]).toString(), {
      fallback: 'the value in the compact link',
    });
    if (alone.notices.length > 0) {
      notices.push(...alone.notices);
      rest.delete(k);
    } else inner.set(k, v);
  }
  const where = (name: string) => (rest.has(name) ? '' : IN_COMPACT);
  const r = resolveForChain(
    parseState(inner.toString(), { maxValueLength: MAX_INFLATED_BYTES, where }),
    where,
  );
  return { ...r, notices: [...notices, ...r.notices], compact: true };
}

// ------------------------------------------------------------------ writing a link

export type WrittenLink =
  | {
      ok: true;
      /** the query to put after '?': z=… */ query: string;
      /** the same state, plain */ plain: string;
    }
  | { ok: false; reason: 'too-large' | 'unreadable'; message: string; plain: string };

/**
 * The compact link of a state, checked before it is handed out: the reader must take it back
 * whole (same parameters, no notice), and z= must fit the reader's limit. Otherwise a message
 * saying why, for the page to show with a JSON download of the state instead.
 */
export async function writeLink(state: PlaygroundState): Promise<WrittenLink> {
  const plain = serializeState(state);
  const back = resolveForChain(parseState(plain, { maxValueLength: MAX_INFLATED_BYTES }));
  if (back.notices.length > 0 || serializeState(back.state) !== plain) {
    return {
      ok: false,
      reason: 'unreadable',
      plain,
      message: `This state cannot be written as a link, because the page would not read it back: ${back.notices.join(' ')} Download it as JSON instead.`,
    };
  }
  const bytes = new TextEncoder().encode(plain).byteLength;
  const z = await encodeCompact(plain);
  if (z.length > MAX_VALUE_LENGTH || bytes > MAX_INFLATED_BYTES) {
    return {
      ok: false,
      reason: 'too-large',
      plain,
      message:
        `This state is too large for a link: compressed it is ${z.length} characters (${bytes} bytes plain), and a link is read up to ` +
        `${MAX_VALUE_LENGTH} characters (${MAX_INFLATED_BYTES} bytes plain). Download it as JSON instead.`,
    };
  }
  return { ok: true, query: `${COMPACT_PARAM}=${z}`, plain };
}

/** What "Download the state as JSON" saves: the state field by field, the chain as a ChainSpec, and the plain query. */
export function stateDocument(state: PlaygroundState): string {
  const { chain, ...rest } = state;
  return JSON.stringify(
    {
      format: 'ik-playground-state',
      version: 1,
      about:
        'The playground\u2019s state (too large for a link). The chain loads with ik.loadChainJSON(JSON.stringify(doc.chain)) or under ' +
        '\u201cCustom chain (JSON)\u201d; "query" holds every parameter as a plain link would.',
      state: rest,
      chain: chain === null ? null : (JSON.parse(chain) as unknown),
      query: serializeState(state),
    },
    null,
    2,
  );
}

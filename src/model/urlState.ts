/**
 * The playground's state in the URL: parse with validation (every bad parameter is named in a
 * notice and falls back to its default), and serialize. Pure: no DOM, so it is unit-tested.
 * Nothing read from a URL is ever evaluated or inserted as HTML; values are numbers or one of a
 * fixed set of names.
 */
import { IK_METHODS, SAFEGUARDS, type IKMethod, type Safeguard } from '../solver/ik/index.ts';
import { PRESET_KEY_HELP, SNAKE_MAX_LINKS, SNAKE_MIN_LINKS, parsePresetKey } from '../solver/presets.ts';
import { COMPARE_SETTINGS, type CompareSetting, MAX_STEP_RANGE, MODES, type Mode } from './options.ts';

export type { Mode };
export { MODES };

export interface PlaygroundState {
  /** A preset key: planar2 … puma6, or snake-N. */
  preset: string;
  /** Joint values; null = the preset's home pose. */
  theta: number[] | null;
  /** Goal position; null = the end effector of the start pose. */
  goal: [number, number, number] | null;
  method: IKMethod;
  /** λ; null = the default for the chain. */
  lambda: number | null;
  mode: Mode;
  projector: boolean;
  /** The compare arm: off, auto (pinv, or DLS beside pinv), or a method. */
  compare: CompareSetting;
  /** A custom chain as ChainSpec JSON text (validated by the page, never evaluated); null = preset. */
  chain: string | null;
  /** An orientation goal [x, y, z, w] (spatial chains); null = position only. */
  orient: [number, number, number, number] | null;
  /** Largest ‖dX‖ per iteration as a fraction of the reach; null = the default (1). */
  maxStep: number | null;
  /** The safeguards on; none is the lecture's iteration. */
  safeguards: Safeguard[];
}

export const DEFAULT_STATE: Readonly<PlaygroundState> = Object.freeze({
  preset: 'planar3', theta: null, goal: null, method: 'dls', lambda: null, mode: 'live', projector: false,
  compare: 'off', chain: null, orient: null, maxStep: null, safeguards: [],
});

/** Longest URL parameter value read; anything longer is refused as a whole. */
const MAX_VALUE_LENGTH = 4000;
const MAX_THETA = 512;

function numbers(text: string, max: number): number[] | null {
  if (text.length > MAX_VALUE_LENGTH) return null;
  const parts = text.split(',');
  if (parts.length === 0 || parts.length > max) return null;
  const out: number[] = [];
  for (const p of parts) {
    const t = p.trim();
    // a plain decimal number only: no hex, no Infinity, no empty
    if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)) return null;
    const v = Number(t);
    if (!Number.isFinite(v)) return null;
    out.push(v);
  }
  return out;
}

/** A short, printable rendering of a bad value for a notice (as text, never as HTML). */
function shown(v: string): string {
  const clean = v.replace(/[^\x20-\x7e]/g, '?');
  return JSON.stringify(clean.length > 40 ? `${clean.slice(0, 40)}…` : clean);
}

export interface ParsedState {
  state: PlaygroundState;
  /** One message per parameter that was ignored, naming it. */
  notices: string[];
}

export function parseState(search: string): ParsedState {
  const params = new URLSearchParams(search);
  const state: PlaygroundState = { ...DEFAULT_STATE };
  const notices: string[] = [];
  const bad = (name: string, value: string, expected: string) =>
    notices.push(`Ignored the URL parameter “${name}” (${shown(value)}): ${expected}. Using the default.`);

  const preset = params.get('preset');
  if (preset !== null) {
    const key = parsePresetKey(preset);
    if (key) state.preset = key;
    else bad('preset', preset, `expected ${PRESET_KEY_HELP}`);
  }
  // links=N (older links: preset=snake&links=N) picks the snake's length
  const links = params.get('links');
  if (links !== null) {
    const v = numbers(links, 1);
    if (v && Number.isInteger(v[0]) && v[0] >= SNAKE_MIN_LINKS && v[0] <= SNAKE_MAX_LINKS) {
      if (state.preset.startsWith('snake-')) state.preset = `snake-${v[0]}`;
    } else bad('links', links, `expected a whole number of snake links from ${SNAKE_MIN_LINKS} to ${SNAKE_MAX_LINKS}`);
  }
  const method = params.get('method');
  if (method !== null) {
    if ((IK_METHODS as readonly string[]).includes(method)) state.method = method as IKMethod;
    else bad('method', method, `expected one of ${IK_METHODS.join(', ')}`);
  }
  const mode = params.get('mode');
  if (mode !== null) {
    if ((MODES as readonly string[]).includes(mode)) state.mode = mode as Mode;
    else bad('mode', mode, `expected one of ${MODES.join(', ')}`);
  }
  const lambda = params.get('lambda');
  if (lambda !== null) {
    const v = numbers(lambda, 1);
    if (v && v[0] >= 0 && v[0] <= 1e3) state.lambda = v[0];
    else bad('lambda', lambda, 'expected a number from 0 to 1000');
  }
  const goal = params.get('goal');
  if (goal !== null) {
    const v = numbers(goal, 3);
    if (v && v.length === 3 && v.every((x) => Math.abs(x) <= 1e4)) state.goal = [v[0], v[1], v[2]];
    else bad('goal', goal, 'expected three numbers x,y,z');
  }
  const theta = params.get('theta');
  if (theta !== null) {
    const v = numbers(theta, MAX_THETA);
    if (v && v.every((x) => Math.abs(x) <= 1e4)) state.theta = v;
    else bad('theta', theta, 'expected comma-separated joint values');
  }
  state.projector = params.has('projector') && params.get('projector') !== '0';
  const compare = params.get('compare');
  if (compare !== null) {
    // compare, compare=1: auto; compare=0: off; or a setting by name
    const c = compare === '' || compare === '1' ? 'auto' : compare === '0' ? 'off' : compare;
    if ((COMPARE_SETTINGS as readonly string[]).includes(c)) state.compare = c as CompareSetting;
    else bad('compare', compare, `expected 1, 0 or one of ${COMPARE_SETTINGS.join(', ')}`);
  }
  const safeguards = params.get('safeguards');
  if (safeguards !== null) {
    const items = safeguards === '' ? [] : safeguards.split(',');
    if (items.length <= SAFEGUARDS.length && items.every((x) => (SAFEGUARDS as readonly string[]).includes(x))) state.safeguards = SAFEGUARDS.filter((x) => items.includes(x));
    else bad('safeguards', safeguards, `expected a comma-separated list of ${SAFEGUARDS.join(', ')}`);
  }
  const orient = params.get('orient');
  if (orient !== null) {
    const v = numbers(orient, 4);
    if (v && v.length === 4 && Math.hypot(v[0], v[1], v[2], v[3]) > 1e-6) state.orient = [v[0], v[1], v[2], v[3]];
    else bad('orient', orient, 'expected a non-zero quaternion x,y,z,w');
  }
  const maxStep = params.get('maxstep');
  if (maxStep !== null) {
    const v = numbers(maxStep, 1);
    if (v && v[0] >= MAX_STEP_RANGE[0] && v[0] <= MAX_STEP_RANGE[1]) state.maxStep = v[0];
    else bad('maxstep', maxStep, `expected a fraction of the reach from ${MAX_STEP_RANGE[0]} to ${MAX_STEP_RANGE[1]}`);
  }
  const chain = params.get('chain');
  if (chain !== null) {
    if (chain.length <= MAX_VALUE_LENGTH) state.chain = chain;
    else bad('chain', chain, `expected chain JSON of at most ${MAX_VALUE_LENGTH} characters`);
  }
  return { state, notices };
}

/** Shortest decimal that reads back to the same double (−0 included). */
function num(x: number): string {
  return Object.is(x, -0) ? '-0' : String(x);
}

export function serializeState(s: PlaygroundState): string {
  const p = new URLSearchParams();
  p.set('preset', s.preset);
  if (s.theta) p.set('theta', s.theta.map(num).join(','));
  if (s.goal) p.set('goal', s.goal.map(num).join(','));
  if (s.method !== DEFAULT_STATE.method) p.set('method', s.method);
  if (s.lambda !== null) p.set('lambda', num(s.lambda));
  if (s.mode !== DEFAULT_STATE.mode) p.set('mode', s.mode);
  if (s.projector) p.set('projector', '1');
  if (s.compare !== 'off') p.set('compare', s.compare === 'auto' ? '1' : s.compare);
  if (s.safeguards.length) p.set('safeguards', s.safeguards.join(','));
  if (s.chain !== null) p.set('chain', s.chain);
  if (s.orient) p.set('orient', s.orient.map(num).join(','));
  if (s.maxStep !== null) p.set('maxstep', num(s.maxStep));
  return p.toString().replace(/%2C/g, ',');
}

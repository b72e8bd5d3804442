/**
 * The playground's state in the URL: parse with validation (every bad parameter is named in a
 * notice and falls back to its default), and serialize. Pure: no DOM, so it is unit-tested.
 * Nothing read from a URL is ever evaluated or inserted as HTML; values are numbers or one of a
 * fixed set of names.
 */
import { IK_METHODS, type IKMethod } from '../solver/ik/index.ts';
import { PRESET_NAMES, type PresetName } from '../solver/presets.ts';

export type Mode = 'live' | 'step' | 'pause';
export const MODES: readonly Mode[] = ['live', 'step', 'pause'];

export interface PlaygroundState {
  preset: PresetName;
  /** Joint values; null = the preset's home pose. */
  theta: number[] | null;
  /** Goal position; null = the end effector of the start pose. */
  goal: [number, number, number] | null;
  method: IKMethod;
  /** λ; null = the solver's default for the chain. */
  lambda: number | null;
  mode: Mode;
  projector: boolean;
  /** Compare mode: a second, ghost arm driven by the pseudoinverse. */
  compare: boolean;
  /** A custom chain as ChainSpec JSON text (validated by the page, never evaluated); null = preset. */
  chain: string | null;
  /** Links of the snake preset. */
  links: number;
  /** An orientation goal [x, y, z, w] (spatial chains); null = position only. */
  orient: [number, number, number, number] | null;
  /** Largest ‖dX‖ per iteration as a fraction of the reach; null = the default. */
  maxStep: number | null;
}

export const DEFAULT_STATE: Readonly<PlaygroundState> = Object.freeze({
  preset: 'planar3', theta: null, goal: null, method: 'dls', lambda: null, mode: 'live', projector: false,
  compare: false, chain: null, links: 20, orient: null, maxStep: null,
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
    if ((PRESET_NAMES as readonly string[]).includes(preset)) state.preset = preset as PresetName;
    else bad('preset', preset, `expected one of ${PRESET_NAMES.join(', ')}`);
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
  state.compare = params.has('compare') && params.get('compare') !== '0';
  const links = params.get('links');
  if (links !== null) {
    const v = numbers(links, 1);
    if (v && Number.isInteger(v[0]) && v[0] >= 2 && v[0] <= 200) state.links = v[0];
    else bad('links', links, 'expected a whole number of snake links from 2 to 200');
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
    if (v && v[0] > 0 && v[0] <= 1) state.maxStep = v[0];
    else bad('maxstep', maxStep, 'expected a fraction of the reach in (0, 1]');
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
  if (s.compare) p.set('compare', '1');
  if (s.chain !== null) p.set('chain', s.chain);
  if (s.links !== DEFAULT_STATE.links) p.set('links', String(s.links));
  if (s.orient) p.set('orient', s.orient.map(num).join(','));
  if (s.maxStep !== null) p.set('maxstep', num(s.maxStep));
  return p.toString().replace(/%2C/g, ',');
}

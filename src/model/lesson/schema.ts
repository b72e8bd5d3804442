/**
 * The lesson directives and their options: one table, read by the build (which rejects a bad
 * lesson with file:line) and by the page (which reads the options the build checked).
 * Pure TypeScript: no DOM, no three.js.
 *
 * The syntax (lessons/README.md has the author's guide):
 *
 *   ::: figure id=arm preset=planar2 theta=0.5,1 goal=1.2,0.6 overlays=ellipsoid
 *   Caption, in Markdown.
 *   :::
 */
import {
  IK_METHODS,
  NULL_SPACE_OBJECTIVES,
  SAFEGUARDS,
  PRESET_KEY_HELP,
  parsePresetKey,
} from '../../solver/index.ts';
import { parseAngleOption, parseNumberOption } from './numberOption.ts';
import { FIGURE_INTERPOLATIONS } from './keys.ts';
import { BUNDLED_ROBOT_NAMES } from '../bundledRobots.ts';

export const DIRECTIVE_NAMES = ['figure', 'plot', 'formula', 'exercise'] as const;
export type DirectiveName = (typeof DIRECTIVE_NAMES)[number];

export const SOLVE_MODES = ['live', 'step', 'off'] as const;
export const FIGURE_CONTROLS = [
  'sliders',
  'lambda',
  'method',
  'step',
  'play',
  'reset',
  'selfmotion',
  'setkey',
  'interp',
] as const;
export const FIGURE_OVERLAYS = [
  'frames',
  'columns',
  'ellipsoid',
  'force',
  'singular',
  'trail',
  'dx',
  'goal',
] as const;
export const PLOT_KINDS = [
  'filter-factor',
  'step-error',
  'atlas',
  'sweeps',
  'svd-accuracy',
  'lambda-tradeoff',
  'path-compare',
  'two-link',
  'sigma-theta',
  'convergence',
  'normal-equations',
  'euler-slerp',
  'solutions',
  'priority',
  'path-kappa',
  'joint-limits',
] as const;
export type PlotKind = (typeof PLOT_KINDS)[number];
/** Plots that read a figure's state (they need `figure=`). */
export const PLOTS_NEEDING_FIGURE: readonly PlotKind[] = [
  'filter-factor',
  'step-error',
  'atlas',
  'sweeps',
  'lambda-tradeoff',
  'path-compare',
  'sigma-theta',
  'convergence',
  'solutions',
  'path-kappa',
  'joint-limits',
];
/** Plots that need a puma6 figure with an orientation goal (the closed form is the Puma's). */
export const PLOTS_NEEDING_PUMA_POSE: readonly PlotKind[] = ['solutions'];
/** Plots that need a planar two-joint figure. */
export const PLOTS_NEEDING_PLANAR2: readonly PlotKind[] = ['atlas', 'sigma-theta'];
/** Plots that need a figure with a `path`. */
export const PLOTS_NEEDING_PATH: readonly PlotKind[] = [
  'lambda-tradeoff',
  'path-compare',
  'path-kappa',
];
export const EXERCISE_KINDS = ['numeric', 'choice', 'predict', 'task'] as const;
export type ExerciseKind = (typeof EXERCISE_KINDS)[number];
/**
 * Scene tasks, checked by the solver on the figure's state (see src/model/lesson/checks.ts):
 * - kappa-above value=V: κ of the figure's Jacobian exceeds V
 * - sigma-min-below value=V: σ_min below V
 * - error-below value=V: ‖G − E‖ below V (the goal is reached)
 * - unreachable: the solver reports the goal out of reach
 * - lambda-path maxdtheta=A maxtrack=B: replaying the figure's path with DLS at the figure's λ,
 *   every ‖dΘ‖ stays below A and every ‖J dΘ − dX‖ below B
 * - self-motion value=V: ‖Θ − Θ₀‖ > V while the hand stays at the figure's start goal
 * - keys-set value=N apart=D: at least N of the keys set with Set key (controls=setkey) have
 *   tips more than D apart (keys.ts keysApart: in the order set, each counted key's tip more
 *   than D from every counted one's)
 */
export const TASK_CHECKS = [
  'kappa-above',
  'sigma-min-below',
  'error-below',
  'unreachable',
  'lambda-path',
  'self-motion',
  'keys-set',
] as const;
export type TaskCheck = (typeof TASK_CHECKS)[number];
/** What "Run" does in a predict exercise. */
export const PREDICT_RUNS = ['solve', 'play', 'step'] as const;
/** Colour classes for \htmlClass{…}{…} in formulas; each matches a colour in the scene. */
export const COLOR_CLASSES = [
  'ik-u',
  'ik-v',
  'ik-goal',
  'ik-effector',
  'ik-link',
  'ik-joint',
  'ik-ellipsoid',
  'ik-force',
  'ik-dx',
  'ik-dtheta',
  'ik-pinv',
  'ik-dls',
] as const;

export type OptionType =
  | { type: 'id' }
  | { type: 'ref' }
  | { type: 'preset' }
  | { type: 'enum'; values: readonly string[] }
  | { type: 'list'; values: readonly string[] }
  | { type: 'number'; min?: number; max?: number; integer?: boolean }
  | { type: 'numbers'; min?: number; max?: number; angles?: boolean }
  | { type: 'path' }
  | { type: 'orientation' }
  | { type: 'poses' }
  | { type: 'bool' };

export interface OptionSpec {
  type: OptionType;
  required?: boolean;
  doc: string;
}

export const OPTIONS: Record<DirectiveName, Record<string, OptionSpec>> = {
  figure: {
    id: { type: { type: 'id' }, required: true, doc: 'name other directives use in figure=' },
    preset: {
      type: { type: 'preset' },
      doc: `${PRESET_KEY_HELP}; a figure has a preset or a robot`,
    },
    robot: {
      type: { type: 'enum', values: BUNDLED_ROBOT_NAMES },
      doc: 'a bundled robot, read from its URDF file in public/robots (the page fetches it): panda or iiwa14; a figure has a preset or a robot',
    },
    theta: {
      type: { type: 'numbers', min: -100, max: 100, angles: true },
      doc: 'start pose Θ, one number per joint, in rad or with deg (30deg); default the preset home',
    },
    goal: {
      type: { type: 'numbers', min: -100, max: 100 },
      doc: 'goal G, x,y or x,y,z (world); default: none for solve=off, else E of the start pose',
    },
    solve: {
      type: { type: 'enum', values: SOLVE_MODES },
      doc: 'live: iterate toward G every frame; step: one iteration per Step; off: Θ from the sliders only',
    },
    drag: {
      type: { type: 'bool' },
      doc: 'whether the goal can be dragged (default: yes unless solve=off)',
    },
    controls: { type: { type: 'list', values: FIGURE_CONTROLS }, doc: 'widgets under the figure' },
    overlays: {
      type: { type: 'list', values: FIGURE_OVERLAYS },
      doc: 'what the scene draws besides the arm',
    },
    method: {
      type: { type: 'enum', values: IK_METHODS },
      doc: 'dls (default), pinv, sdls, transpose',
    },
    lambda: { type: { type: 'number', min: 0, max: 10 }, doc: 'damping λ for dls' },
    safeguards: {
      type: { type: 'list', values: SAFEGUARDS },
      doc: 'safeguards beyond the lecture’s iteration (default: none)',
    },
    maxstep: { type: { type: 'number', min: 1e-4, max: 100 }, doc: 'largest ‖dX‖ per iteration' },
    path: {
      type: { type: 'path' },
      doc: 'goal waypoints x,y[,z];x,y[,z];… for play and path plots',
    },
    compare: {
      type: { type: 'enum', values: IK_METHODS },
      doc: 'a ghost arm driven by this method toward the same goal',
    },
    height: {
      type: { type: 'number', min: 160, max: 900, integer: true },
      doc: 'height in CSS pixels (default 420)',
    },
    orient: {
      type: { type: 'orientation' },
      doc: 'an orientation goal (spatial chains): a quaternion x,y,z,w, or start (E’s orientation at the start pose)',
    },
    weight: {
      type: { type: 'number', min: 1e-3, max: 1e3 },
      doc: 'with orient: the weight w of the angular rows (length per radian), default 1',
    },
    nullspace: {
      type: { type: 'enum', values: NULL_SPACE_OBJECTIVES },
      doc: 'a secondary task in the null space of J: off (default), home (toward the home pose), limits (away from the joint limits)',
    },
    nullgain: {
      type: { type: 'number', min: 0, max: 10 },
      doc: 'the gain k of the null-space task per iteration (default 0.5)',
    },
    home: {
      type: { type: 'numbers', min: -100, max: 100 },
      doc: 'the home pose of nullspace=home, one number per joint (default: the start pose)',
    },
    keys: {
      type: { type: 'poses' },
      doc: 'the keyframe poses after the start pose (the first key), θ;θ;… in rad or with deg, one number per joint each: play shows the in-betweens',
    },
    interp: {
      type: { type: 'enum', values: FIGURE_INTERPOLATIONS },
      doc: 'how the keys are in-betweened: linear (default) or spline (Catmull–Rom) in the joint angles, or goals (the tip along straight lines, IK every frame)',
    },
    frames: {
      type: { type: 'number', min: 2, max: 240, integer: true },
      doc: 'in-betweens per key segment, played at 24 a second (default 24)',
    },
  },
  plot: {
    kind: { type: { type: 'enum', values: PLOT_KINDS }, required: true, doc: 'which plot' },
    figure: { type: { type: 'ref' }, doc: 'the figure whose state it reads' },
    id: { type: { type: 'id' }, doc: 'optional name, for the anchor' },
    lambdas: {
      type: { type: 'numbers', min: 0, max: 10 },
      doc: 'λ values for lambda-tradeoff and path-compare',
    },
  },
  formula: {
    figure: {
      type: { type: 'ref' },
      required: true,
      doc: 'the figure whose numbers \\live{…} shows',
    },
  },
  exercise: {
    id: {
      type: { type: 'id' },
      required: true,
      doc: 'unique in the lesson; keys the saved progress',
    },
    kind: {
      type: { type: 'enum', values: EXERCISE_KINDS },
      required: true,
      doc: 'numeric, choice, predict or task',
    },
    answer: {
      type: { type: 'number' },
      doc: 'numeric: the answer (a number or a fraction like 1/2)',
    },
    tol: {
      type: { type: 'number', min: 0 },
      doc: 'numeric: accepted absolute error (default 0.5% of the answer)',
    },
    unit: {
      type: { type: 'list', values: [] },
      doc: 'numeric: units that may follow the number, e.g. unit=m,metres',
    },
    figure: { type: { type: 'ref' }, doc: 'task and predict: the figure' },
    check: { type: { type: 'enum', values: TASK_CHECKS }, doc: 'task: what is checked' },
    value: { type: { type: 'number' }, doc: 'task: the threshold of the check' },
    maxdtheta: {
      type: { type: 'number', min: 0 },
      doc: 'task lambda-path: bound on ‖dΘ‖ per iteration',
    },
    maxtrack: { type: { type: 'number', min: 0 }, doc: 'task lambda-path: bound on ‖J dΘ − dX‖' },
    apart: {
      type: { type: 'number', min: 0 },
      doc: 'task keys-set: how far apart (a length) the tips of the counted keys must be',
    },
    run: {
      type: { type: 'enum', values: PREDICT_RUNS },
      doc: 'predict: what Run does to the figure',
    },
  },
};

/** Per-kind requirements of exercises (beyond the table). */
export const EXERCISE_REQUIRES: Record<ExerciseKind, readonly string[]> = {
  numeric: ['answer'],
  choice: [],
  predict: ['figure', 'run'],
  task: ['figure', 'check'],
};
export const CHECK_REQUIRES: Record<TaskCheck, readonly string[]> = {
  'kappa-above': ['value'],
  'sigma-min-below': ['value'],
  'error-below': ['value'],
  unreachable: [],
  'lambda-path': ['maxdtheta', 'maxtrack'],
  'self-motion': ['value'],
  'keys-set': ['value', 'apart'],
};

/** Parse `a=1 b="x y" c` into a map; throws with the offending text. */
export function parseAttributes(s: string): Map<string, string> {
  const out = new Map<string, string>();
  const re = /\s*([A-Za-z][\w-]*)(?:=(?:"([^"]*)"|([^\s"]+)))?/y;
  let i = 0;
  s = s.trimEnd();
  while (i < s.length) {
    re.lastIndex = i;
    const m = re.exec(s);
    if (!m || m[0].length === 0)
      throw new Error(
        `cannot read the options from "${s.slice(i).trim()}": write key=value or key="a value"`,
      );
    const key = m[1];
    if (out.has(key)) throw new Error(`option ${key} is given twice`);
    out.set(key, m[2] ?? m[3] ?? 'true');
    i = re.lastIndex;
  }
  return out;
}

export function parsePath(s: string): number[][] {
  return s.split(';').map((p) => p.split(',').map(parseNumberOption));
}

export function isPresetOption(s: string): boolean {
  return parsePresetKey(s) !== null;
}

/**
 * Check one directive's options; returns messages (empty when all is well). Values stay strings
 * in the page; the page reads them with the same parsers.
 */
export function validateOptions(name: DirectiveName, opts: Map<string, string>): string[] {
  const errs: string[] = [];
  const table = OPTIONS[name];
  for (const [key, raw] of opts) {
    const spec = table[key];
    if (!spec) {
      errs.push(`unknown option ${key} for ${name} (known: ${Object.keys(table).join(', ')})`);
      continue;
    }
    const t = spec.type;
    const bad = (what: string) => errs.push(`${name} option ${key}="${raw}": ${what}`);
    switch (t.type) {
      case 'id':
      case 'ref':
        if (!/^[a-z][a-z0-9-]{0,39}$/.test(raw))
          bad('must be a name of lower-case letters, digits and -');
        break;
      case 'preset':
        if (!isPresetOption(raw)) bad(`must be ${PRESET_KEY_HELP}`);
        break;
      case 'enum':
        if (!t.values.includes(raw)) bad(`must be one of ${t.values.join(', ')}`);
        break;
      case 'list': {
        const items = raw.split(',').map((x) => x.trim());
        if (items.some((x) => x === '')) {
          bad('has an empty item');
          break;
        }
        if (t.values.length)
          for (const x of items)
            if (!t.values.includes(x)) bad(`${x} is not one of ${t.values.join(', ')}`);
        break;
      }
      case 'bool':
        if (raw !== 'true' && raw !== 'false') bad('must be true or false');
        break;
      case 'number': {
        const v = parseNumberOption(raw);
        if (!Number.isFinite(v)) {
          bad('must be a finite number');
          break;
        }
        if (t.min !== undefined && v < t.min) bad(`must be at least ${t.min}`);
        if (t.max !== undefined && v > t.max) bad(`must be at most ${t.max}`);
        if (t.integer && !Number.isInteger(v)) bad('must be an integer');
        break;
      }
      case 'numbers': {
        const vs = raw.split(',').map(t.angles ? parseAngleOption : parseNumberOption);
        if (vs.some((v) => !Number.isFinite(v))) {
          bad(
            t.angles
              ? 'must be finite numbers separated by commas, in rad or with deg (30deg)'
              : 'must be finite numbers separated by commas',
          );
          break;
        }
        if (
          vs.some((v) => (t.min !== undefined && v < t.min) || (t.max !== undefined && v > t.max))
        )
          bad(`numbers must lie in [${t.min}, ${t.max}]`);
        break;
      }
      case 'orientation': {
        if (raw === 'start') break;
        const q = raw.split(',').map(parseNumberOption);
        if (q.length !== 4 || q.some((v) => !Number.isFinite(v)))
          bad('must be start or a quaternion x,y,z,w of four finite numbers');
        else if (!(Math.hypot(...q) > 1e-9)) bad('is a zero quaternion');
        break;
      }
      case 'poses': {
        const poses = raw.split(';').map((p) => p.split(',').map(parseAngleOption));
        if (poses.some((p) => p.some((v) => !Number.isFinite(v) || Math.abs(v) > 100)))
          bad('each pose is finite joint values (rad, or with deg) separated by commas');
        else if (poses.some((p) => p.length !== poses[0].length))
          bad('every pose needs the same number of joint values');
        break;
      }
      case 'path': {
        const pts = parsePath(raw);
        if (pts.length < 2) bad('needs at least two waypoints separated by ;');
        else if (
          pts.some(
            (p) =>
              (p.length !== 2 && p.length !== 3) ||
              p.some((v) => !Number.isFinite(v) || Math.abs(v) > 100),
          )
        )
          bad('each waypoint is x,y or x,y,z of finite numbers');
        break;
      }
    }
  }
  for (const [key, spec] of Object.entries(table))
    if (spec.required && !opts.has(key)) errs.push(`${name} needs ${key}=…`);
  if (name === 'exercise') {
    const kind = opts.get('kind') as ExerciseKind | undefined;
    if (kind && (EXERCISE_KINDS as readonly string[]).includes(kind)) {
      for (const k of EXERCISE_REQUIRES[kind])
        if (!opts.has(k)) errs.push(`a ${kind} exercise needs ${k}=…`);
      const check = opts.get('check') as TaskCheck | undefined;
      if (kind === 'task' && check && (TASK_CHECKS as readonly string[]).includes(check)) {
        for (const k of CHECK_REQUIRES[check])
          if (!opts.has(k)) errs.push(`the check ${check} needs ${k}=…`);
      }
    }
  }
  if (name === 'figure' && opts.has('preset') === opts.has('robot'))
    errs.push(
      opts.has('preset')
        ? 'a figure has either preset=… or robot=…, not both'
        : 'figure needs preset=… (or robot=… for a bundled robot)',
    );
  if (name === 'plot') {
    const kind = opts.get('kind') as PlotKind | undefined;
    if (kind && PLOTS_NEEDING_FIGURE.includes(kind) && !opts.has('figure'))
      errs.push(`a ${kind} plot needs figure=…`);
  }
  return errs;
}

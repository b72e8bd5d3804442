/**
 * Goal paths: the samples a path is played at, the pose every replay starts from, and replays
 * of a path with a method, one iteration per sample, as the lecture tracks a moving goal. The
 * lesson figures, their path plots and checks, and the playground's demo path and export all use
 * these, with the page's own solver settings (solverOptions), so that what plays on screen is
 * what the plots replay. Pure TypeScript.
 */
import {
  type Chain,
  type Vec3,
  solveIK,
  type IKMethod,
  type Safeguard,
  type ReplayMethod,
  type ReplayRow,
  replayGoalPath,
} from '../solver/index.ts';
import { type SolverExtras, solverOptions } from './ikModel.ts';

/** Spacing of a path's samples, as a fraction of the chain's reach (one iteration per sample). */
export const PATH_SPACING = 0.02;

/**
 * A path as the samples it is played and replayed at: the waypoints joined by straight
 * segments, a sample every PATH_SPACING × reach, the waypoints included.
 */
export function pathSamples(
  config: { path: readonly (readonly number[])[] | null },
  chain: Chain,
): Vec3[] {
  const path = config.path;
  if (!path || path.length === 0) return [];
  const h = PATH_SPACING * chain.scale;
  const out: Vec3[] = [[path[0][0], path[0][1], path[0][2]]];
  for (let i = 1; i < path.length; i++) {
    const a = path[i - 1],
      b = path[i];
    const len = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const steps = Math.max(1, Math.ceil(len / h));
    for (let s = 1; s <= steps; s++) {
      const t = s / steps;
      out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]);
    }
  }
  return out;
}

export interface PathSetup {
  /** The goal samples (pathSamples). */
  readonly samples: Vec3[];
  /** Θ at the first sample: solveIK (DLS, the library's robust defaults) from the start pose. */
  readonly start: Float64Array;
}

/**
 * What every replay of a path starts from: its samples, and the pose that reaches the first one,
 * solved from `theta0`, so that a replay measures the path and not the approach to it.
 * Deterministic (the solve's restarts come from a fixed seed).
 */
export function pathSetup(
  chain: Chain,
  theta0: ArrayLike<number>,
  path: readonly (readonly number[])[],
): PathSetup {
  const samples = pathSamples({ path }, chain);
  if (samples.length === 0) throw new RangeError('pathSetup: the path is empty');
  const start = solveIK(chain, theta0, { position: samples[0] }, { method: 'dls' }).theta;
  return { samples, start: Float64Array.from(start) };
}

/** The settings a replay takes from its page: the largest step and the safeguards. */
export interface ReplaySettings {
  readonly maxStep?: number;
  readonly safeguards: readonly Safeguard[];
  /** A lesson figure's null-space objective and row weight. */
  readonly extras?: SolverExtras;
}

/** A replay method: `method` (with λ for DLS) under the page's settings. */
export function replayMethod(
  settings: ReplaySettings,
  method: IKMethod,
  lambda?: number,
  label: string = method,
): ReplayMethod {
  return {
    label,
    options: solverOptions({
      method,
      lambda,
      maxStep: settings.maxStep,
      safeguards: settings.safeguards,
      extras: settings.extras,
    }),
  };
}

/** Replay the samples from the setup's start, one iteration per sample, for each method. */
export function replayPath(
  chain: Chain,
  setup: PathSetup,
  methods: readonly ReplayMethod[],
  stepsPerGoal = 1,
): ReplayRow[] {
  return replayGoalPath(chain, setup.start, setup.samples, methods, stepsPerGoal);
}

export interface ReplayStats {
  /** ‖dΘ‖ of every iteration, in order. */
  readonly dTheta: Float64Array;
  /** ‖J dΘ − dX‖ of every iteration. */
  readonly tracking: Float64Array;
  readonly peakDTheta: number;
  readonly maxTracking: number;
}

/** One method's replay of the path, as ‖dΘ‖ and ‖J dΘ − dX‖ per iteration. */
export function replayStats(chain: Chain, setup: PathSetup, method: ReplayMethod): ReplayStats {
  const rows = replayPath(chain, setup, [method]);
  const dTheta = new Float64Array(rows.length),
    tracking = new Float64Array(rows.length);
  let peakDTheta = 0,
    maxTracking = 0;
  rows.forEach((row, i) => {
    dTheta[i] = row.record.dThetaNorm;
    tracking[i] = row.record.trackingError;
    if (dTheta[i] > peakDTheta) peakDTheta = dTheta[i];
    if (tracking[i] > maxTracking) maxTracking = tracking[i];
  });
  return { dTheta, tracking, peakDTheta, maxTracking };
}

export interface TradeoffPoint {
  readonly lambda: number;
  /** Peak ‖dΘ‖ along the path (rad). */
  readonly peakDTheta: number;
  /** Largest ‖J dΘ − dX‖ along the path (task units). */
  readonly maxTracking: number;
}

/** DLS at λ along the path: its peak ‖dΘ‖ and largest tracking error. */
export function tradeoffPoint(
  chain: Chain,
  setup: PathSetup,
  settings: ReplaySettings,
  lambda: number,
): TradeoffPoint {
  const s = replayStats(chain, setup, replayMethod(settings, 'dls', lambda));
  return { lambda, peakDTheta: s.peakDTheta, maxTracking: s.maxTracking };
}

/**
 * The playground's demo path: the goal slides from the end effector's distance out past the
 * reach (to 1.05 × reach) and back in, along the line from the base through E, in 60 samples.
 */
export function singularityPath(chain: Chain, E: ArrayLike<number>): Vec3[] {
  // the greatest reach, limited prismatic travel included (unlimited travel has no reach to pass)
  const reach = chain.finiteReach > 0 ? chain.finiteReach : chain.scale;
  const d = Math.hypot(E[0], E[1], E[2]) || 1;
  const u = [E[0] / d, E[1] / d, E[2] / d];
  return Array.from({ length: 60 }, (_, i) => {
    const r = Math.min(d, 0.95 * reach) + 0.1 * reach * Math.sin((Math.PI * i) / 59);
    return [u[0] * r, u[1] * r, u[2] * r] as Vec3;
  });
}

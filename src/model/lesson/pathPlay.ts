/**
 * A figure's path as its Play button plays it, for the path-kappa plot and the play-… quoted
 * numbers. Pure TypeScript; the plot's chunk and the build load it, not every lesson.
 */
import type { IKModel } from '../ikModel.ts';
import type { FigureOptions } from './figure.ts';
import { figurePathSetup } from './checks.ts';

/** What the figure's Play does along its path, sample by sample (figurePathPlay). */
export interface PathPlay {
  /** κ of the task J at the pose after each sample's iteration (the figure's weighted J with orient). */
  readonly kappa: Float64Array;
  /** ‖G − E‖ after each sample's iteration (the hand's lag behind the moving goal). */
  readonly positionError: Float64Array;
  /** The orientation error (rad) after each iteration (0 without orient). */
  readonly orientationError: Float64Array;
  /** Θ after each iteration. */
  readonly theta: readonly Float64Array[];
}

const playCache = new WeakMap<FigureOptions, PathPlay>();

/**
 * The figure's path as its Play button plays it (src/pages/lesson/figure.ts play): the figure's
 * model (its method, λ, safeguards, orientation goal and null-space task), Θ at the path's start
 * pose (figurePathSetup), then per goal sample G_k: G ← G_k and one iteration. Unlike the replays
 * of the ‖dΘ‖ plots (replayGoalPath: position goals only), it keeps the figure's orientation
 * goal, so a hand that holds its orientation along the line is what is measured. Once per figure.
 */
export function figurePathPlay(
  config: FigureOptions,
  model: (o: FigureOptions) => IKModel,
): PathPlay {
  const cached = playCache.get(config);
  if (cached) return cached;
  const setup = figurePathSetup(config);
  const m = model(config);
  m.setTheta(setup.start);
  m.setGoal(setup.samples[0]);
  const N = setup.samples.length;
  const out = {
    kappa: new Float64Array(N),
    positionError: new Float64Array(N),
    orientationError: new Float64Array(N),
    theta: [] as Float64Array[],
  };
  setup.samples.forEach((g, k) => {
    m.setGoal(g);
    m.step(1);
    const s = m.state();
    out.theta.push(Float64Array.from(s.theta));
    // κ, ‖G − E‖ and the angle at the pose reached (the state's record is of the next step)
    out.kappa[k] = s.record.kappa;
    out.positionError[k] = s.record.positionError;
    out.orientationError[k] = s.record.orientationError;
  });
  playCache.set(config, out);
  return out;
}

/**
 * What the lesson widgets (plots, live formulas, exercises) see of a figure: its state from
 * the solver, change notifications, and a few setters. The figure itself (three.js scene and
 * controls) lives in src/pages/lessonFigure.ts; widgets never touch the scene.
 */
import type { Chain } from '../../solver/chain.ts';
import type { IKMethod } from '../../solver/ik/index.ts';
import type { FigureState } from '../../model/lesson/liveValues.ts';

export type { FigureState } from '../../model/lesson/liveValues.ts';

export interface FigureConfig {
  readonly method: IKMethod;
  readonly lambda: number;
  readonly variable: boolean;
  /** Largest ‖dX‖ per iteration, or undefined for the solver's default. */
  readonly maxStep: number | undefined;
  /** The start pose Θ₀ (paths are replayed from it). */
  readonly theta0: Float64Array;
  /** Goal waypoints (world, 3 numbers each), or null. */
  readonly path: readonly (readonly number[])[] | null;
}

export interface FigureHandle {
  readonly id: string;
  readonly chain: Chain;
  readonly config: FigureConfig;
  /** The current state (always valid; computed without WebGL). */
  state(): FigureState;
  /** Called after every change of Θ, G or λ; returns an unsubscribe function. */
  subscribe(cb: () => void): () => void;
  setTheta(theta: ArrayLike<number>): void;
  setGoal(goal: ArrayLike<number>): void;
  /** λ now (the figure's λ slider may change it). */
  lambda(): number;
  /** The method now (the figure's method menu may change it). */
  method(): IKMethod;
}

/** Colours for 2D plots, as CSS colours, from the same palette as the scene. */
export interface PlotColors {
  background: string;
  text: string;
  axis: string;
  grid: string;
  pinv: string;
  dls: string;
  goal: string;
  effector: string;
  link: string;
  u: string;
  v: string;
  ellipsoid: string;
}

export interface PlotContext {
  /** An empty element to draw into (its width is the column's width). */
  readonly el: HTMLElement;
  readonly options: ReadonlyMap<string, string>;
  readonly figure: FigureHandle | null;
  readonly colors: PlotColors;
  /** prefers-reduced-motion: no animation, show the end state. */
  readonly reducedMotion: boolean;
}

export interface LessonPlot {
  dispose(): void;
}

export type PlotFactory = (ctx: PlotContext) => LessonPlot;

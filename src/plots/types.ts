/**
 * What a plot gets: an element to draw into, its options, the figure (or page model) whose state
 * it reads, the colours of the theme, and whether motion is reduced.
 */
import type { PlotColors } from '../theme/palette.ts';
import type { FigureHandle } from '../model/lesson/figure.ts';
import type { IKState } from '../model/ikModel.ts';

export type { PlotColors, FigureHandle };

/** Anything with an IK state to read and changes to hear of: an IKModel, a lesson figure. */
export interface StateSource {
  state(): IKState;
  subscribe(cb: () => void): () => void;
}

export interface PlotContext {
  /** An empty element to draw into (its width is the column's width). */
  readonly el: HTMLElement;
  readonly options: ReadonlyMap<string, string>;
  readonly figure: FigureHandle | null;
  /** The state a plot of the current state reads (the figure's, or the playground's model); default the figure. */
  readonly source?: StateSource | null;
  readonly colors: PlotColors;
  /** prefers-reduced-motion: no animation, show the end state. */
  readonly reducedMotion: boolean;
}

export interface LessonPlot {
  dispose(): void;
}

export type PlotFactory = (ctx: PlotContext) => LessonPlot;

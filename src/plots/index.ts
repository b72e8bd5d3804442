/**
 * The lesson's 2D plots (the `::: plot kind=…` directive; lessons/README.md lists them), one
 * factory per kind. A factory draws into ctx.el and returns { dispose() }, which removes what
 * it added, stops its timers and animation frames, disconnects its ResizeObserver and
 * unsubscribes from the figure. A factory never throws into the page: a plot that cannot draw
 * (no figure, the wrong chain, an error) shows a sentence saying why.
 */
import type { PlotKind } from '../model/lesson/schema.ts';
import type { LessonPlot, PlotContext, PlotFactory } from './types.ts';
import { messagePlot } from './common.ts';

/** Wrap a factory: an exception while it builds removes what it added and shows a message instead. */
function guarded(kind: PlotKind, factory: PlotFactory): PlotFactory {
  return (ctx: PlotContext): LessonPlot => {
    const before = new Set(Array.from(ctx.el.childNodes));
    try {
      return factory(ctx);
    } catch (err) {
      console.error(err);
      for (const node of Array.from(ctx.el.childNodes)) if (!before.has(node)) node.remove();
      return messagePlot(
        ctx,
        kind,
        `This ${kind} plot could not be drawn: ${err instanceof Error ? err.message : String(err)}`,
      );
    }
  };
}

/**
 * Each kind's factory, loaded when a page has a plot of that kind: a kind is used by one or two
 * lessons, so a lesson loads only its own kinds' code. The module of kind `a-b` is `./aB.ts`
 * (camelCase); the build's report (build/bundleReport.ts plotChunk) counts a lesson's kinds in
 * its first load by that name, and tests/build/plotModules.test.ts checks the rule.
 */
const LOADERS: Record<PlotKind, () => Promise<PlotFactory>> = {
  'filter-factor': async () => (await import('./filterFactor.ts')).filterFactorPlot,
  'step-error': async () => (await import('./stepError.ts')).stepErrorPlot,
  atlas: async () => (await import('./atlas.ts')).atlasPlot,
  sweeps: async () => (await import('./sweeps.ts')).sweepsPlot,
  'svd-accuracy': async () => (await import('./svdAccuracy.ts')).svdAccuracyPlot,
  'lambda-tradeoff': async () => (await import('./lambdaTradeoff.ts')).lambdaTradeoffPlot,
  'path-compare': async () => (await import('./pathCompare.ts')).pathComparePlot,
  'two-link': async () => (await import('./twoLink.ts')).twoLinkPlot,
  'sigma-theta': async () => (await import('./sigmaTheta.ts')).sigmaThetaPlot,
  convergence: async () => (await import('./convergence.ts')).convergencePlot,
  'normal-equations': async () => (await import('./normalEquations.ts')).normalEquationsPlot,
  'euler-slerp': async () => (await import('./eulerSlerp.ts')).eulerSlerpPlot,
  solutions: async () => (await import('./solutions.ts')).solutionsPlot,
  priority: async () => (await import('./priority.ts')).priorityPlot,
  'path-kappa': async () => (await import('./pathKappa.ts')).pathKappaPlot,
  'joint-limits': async () => (await import('./jointLimits.ts')).jointLimitsPlot,
};

/** Whether `kind` is a plot kind (a page's data-plot attribute is checked before it is loaded). */
export const isPlotKind = (kind: string): kind is PlotKind => Object.hasOwn(LOADERS, kind);

/**
 * The factories of `kinds` (each loaded once), guarded: a kind whose code fails to load draws a
 * message saying so instead.
 */
export async function loadPlots(kinds: Iterable<PlotKind>): Promise<Map<PlotKind, PlotFactory>> {
  const wanted = [...new Set(kinds)];
  const loaded = await Promise.all(
    wanted.map(async (kind): Promise<[PlotKind, PlotFactory]> => {
      try {
        return [kind, guarded(kind, await LOADERS[kind]())];
      } catch (err) {
        console.error(err);
        const why = err instanceof Error ? err.message : String(err);
        return [
          kind,
          (ctx) =>
            messagePlot(
              ctx,
              kind,
              `This ${kind} plot's code could not be loaded (${why}); reload the page to try again.`,
            ),
        ];
      }
    }),
  );
  return new Map(loaded);
}

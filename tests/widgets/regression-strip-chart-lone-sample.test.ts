/**
 * Regression (a review of the canvas strip charts): a sample with no drawn neighbour was not drawn
 * at all, since a polyline through one point has no length. uPlot, which drew the charts before,
 * showed such a sample as a point; in step mode the charts stayed empty after Reset and the first
 * Step. The charts now draw a dot at every sample isolatedSamples() names: those whose neighbours
 * on both sides are gaps (NaN) or the ends of the strip.
 */
import { describe, expect, it } from 'vitest';
import { isolatedSamples } from '../../src/widgets/stripChart.ts';

describe('regression: a strip chart draws a lone sample', () => {
  it('the first sample alone, and a sample between gaps, are isolated; a run of two is a line', () => {
    expect(isolatedSamples([0.5])).toEqual([0]);
    expect(isolatedSamples([])).toEqual([]);
    expect(isolatedSamples([0.5, 0.4])).toEqual([]);
    expect(isolatedSamples([NaN, 1e-3, NaN, 2, 3, NaN, 7])).toEqual([1, 6]);
    expect(isolatedSamples([NaN, NaN])).toEqual([]);
  });
});

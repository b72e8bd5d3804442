/**
 * The kinds of in-between a key may have, in a module of their own so that a page can name them
 * (a lesson figure's interp=) without loading the animation model that computes them.
 */
export const KEY_INTERPOLATIONS = ['linear', 'spline', 'goals'] as const;
export type KeyInterpolation = (typeof KEY_INTERPOLATIONS)[number];

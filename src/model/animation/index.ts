/** The keyframe animation model (issue 12, item 6): animation.ts, and its URL form link.ts. */
export * from './animation.ts';
export * from './link.ts';

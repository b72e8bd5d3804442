/**
 * The graded SVD test set (tests/data/graded-svd.json, a copy of ../shared/data/graded-svd.json):
 * row-major matrices with exact singular values (50-digit arithmetic, see tests/data/README.md).
 */
import { readFileSync } from 'node:fs';

export interface GradedCase {
  seed: number;
  m: number;
  n: number;
  A: number[][];
  singularValues: number[];
  singularValues30: string[];
}

export const GRADED_PATH = new URL('../data/graded-svd.json', import.meta.url);
export const SHARED_GRADED_PATH = new URL('../../../shared/data/graded-svd.json', import.meta.url);

export function loadGraded(): GradedCase[] {
  return JSON.parse(readFileSync(GRADED_PATH, 'utf8')).cases;
}

/** The wide and tall graded set (the shapes where the SVD preconditions; 200-digit truth). */
export const GRADED_WIDE_PATH = new URL('../data/graded-svd-wide.json', import.meta.url);
export const SHARED_GRADED_WIDE_PATH = new URL(
  '../../../shared/data/graded-svd-wide.json',
  import.meta.url,
);

export function loadGradedWide(): GradedCase[] {
  return JSON.parse(readFileSync(GRADED_WIDE_PATH, 'utf8')).cases;
}

/** This project's own graded set (tests/data/generate/graded.py, 250-digit truth): every SVD path's shapes. */
export const GRADED_OWN_PATH = new URL('../data/graded-svd-own.json', import.meta.url);

export function loadGradedOwn(): GradedCase[] {
  return JSON.parse(readFileSync(GRADED_OWN_PATH, 'utf8')).cases;
}

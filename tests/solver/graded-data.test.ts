/** The committed copy of the graded set is the shared file, byte for byte, wherever that file is present. */
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  GRADED_PATH,
  GRADED_WIDE_PATH,
  SHARED_GRADED_PATH,
  SHARED_GRADED_WIDE_PATH,
  loadGraded,
  loadGradedWide,
} from '../helpers/graded.ts';

describe('tests/data/graded-svd.json', () => {
  it('holds the 32 cases with exact singular values', () => {
    const cases = loadGraded();
    expect(cases.length).toBe(32);
    for (const c of cases) expect(c.singularValues30.length).toBe(Math.min(c.m, c.n));
  });
  it.skipIf(!existsSync(SHARED_GRADED_PATH))(
    'is the same as ../shared/data/graded-svd.json',
    () => {
      expect(readFileSync(GRADED_PATH)).toEqual(readFileSync(SHARED_GRADED_PATH));
    },
  );
});

describe('tests/data/graded-svd-wide.json', () => {
  it('holds the 168 wide and tall cases with exact singular values', () => {
    const cases = loadGradedWide();
    expect(cases.length).toBe(168);
    for (const c of cases) expect(c.singularValues30.length).toBe(Math.min(c.m, c.n));
  });
  it.skipIf(!existsSync(SHARED_GRADED_WIDE_PATH))(
    'is the same as ../shared/data/graded-svd-wide.json',
    () => {
      expect(readFileSync(GRADED_WIDE_PATH)).toEqual(readFileSync(SHARED_GRADED_WIDE_PATH));
    },
  );
});

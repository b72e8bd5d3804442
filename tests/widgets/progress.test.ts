/**
 * Saved progress: kept per lesson, reset per lesson or for all, and a tampered store is not
 * trusted (only booleans and short strings under well-formed keys are read back).
 */
import { beforeEach, describe, expect, it } from 'vitest';
import {
  PROGRESS_KEY,
  lessonProgress,
  resetProgress,
  saveExercise,
} from '../../src/widgets/lesson/progress.ts';

class MemoryStorage {
  data = new Map<string, string>();
  getItem(k: string) {
    return this.data.get(k) ?? null;
  }
  setItem(k: string, v: string) {
    this.data.set(k, String(v));
  }
  removeItem(k: string) {
    this.data.delete(k);
  }
}
let store: MemoryStorage;
beforeEach(() => {
  store = new MemoryStorage();
  (globalThis as { localStorage?: unknown }).localStorage = store;
});

describe('progress', () => {
  it('saves per lesson and resets one lesson or all', () => {
    saveExercise('03-two-link-arm', 'reach', { done: true, answer: '1.7' });
    saveExercise('04-jacobian', 'shape', { done: false });
    expect(lessonProgress('03-two-link-arm')).toEqual({ reach: { done: true, answer: '1.7' } });
    resetProgress('03-two-link-arm');
    expect(lessonProgress('03-two-link-arm')).toEqual({});
    expect(lessonProgress('04-jacobian')).toEqual({ shape: { done: false } });
    resetProgress();
    expect(lessonProgress('04-jacobian')).toEqual({});
  });

  it.each([
    ['not JSON', '{oops'],
    ['an array', '[1,2]'],
    ['a string', '"x"'],
    ['null', 'null'],
  ])('a store holding %s reads as empty', (_n, raw) => {
    store.setItem(PROGRESS_KEY, raw);
    expect(lessonProgress('x')).toEqual({});
  });

  it('drops malformed keys and values from a tampered store', () => {
    store.setItem(
      PROGRESS_KEY,
      JSON.stringify({
        good: {
          a: { done: true, answer: 'x'.repeat(500) },
          b: { done: 'yes' },
          'bad key!': { done: true },
        },
        '<script>': { a: { done: true } },
      }),
    );
    const p = lessonProgress('good');
    expect(p.a.done).toBe(true);
    expect(p.a.answer!.length).toBe(200);
    expect(p.b).toEqual({ done: false });
    expect(Object.keys(p)).toEqual(['a', 'b']);
    expect(lessonProgress('<script>')).toEqual({});
  });
});

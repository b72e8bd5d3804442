/**
 * Regression (issue 10, item 11): with localStorage blocked (its getter, getItem or setItem
 * throws) or full (setItem throws QuotaExceededError), a lesson showed "✓ done" and forgot it on
 * reload, silently: progress.ts swallowed the error. Now the page is told once, with the reason
 * (onProgressNotKept: 'blocked' or 'full'), and the progress is kept in memory for the page, so
 * that what it shows (the index's counts, a reset) stays consistent until the reload.
 */
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import {
  PROGRESS_KEY,
  PROGRESS_NOT_KEPT,
  type StorageProblem,
  lessonProgress,
  onProgressNotKept,
  progressStorage,
  resetProgress,
  resetProgressStorageForTests,
  saveExercise,
} from '../../src/widgets/lesson/progress.ts';

class MemoryStorage {
  data = new Map<string, string>();
  writes = 0;
  getItem(k: string) {
    return this.data.get(k) ?? null;
  }
  setItem(k: string, v: string) {
    this.writes++;
    this.data.set(k, String(v));
  }
  removeItem(k: string) {
    this.data.delete(k);
  }
}

/** A DOMException-like error, as a browser throws it (Node has DOMException too). */
const domError = (name: string, code = 0) => Object.assign(new Error(name), { name, code });

const g = globalThis as { localStorage?: unknown };
let heard: StorageProblem[];

function setStorage(s: unknown, getterThrows = false): void {
  if (getterThrows)
    Object.defineProperty(globalThis, 'localStorage', {
      configurable: true,
      get() {
        throw domError('SecurityError', 18);
      },
    });
  else
    Object.defineProperty(globalThis, 'localStorage', {
      configurable: true,
      writable: true,
      value: s,
    });
}

beforeEach(() => {
  resetProgressStorageForTests();
  heard = [];
  onProgressNotKept((p) => heard.push(p));
});
afterEach(() => {
  setStorage(undefined);
  delete g.localStorage;
});

describe('regression: progress when storage cannot keep it (issue 10, item 11)', () => {
  it('storage that works: nothing is said, and progress is stored', () => {
    const s = new MemoryStorage();
    setStorage(s);
    saveExercise('01-keyframes', 'upright', { done: true, answer: '1.01' });
    expect(JSON.parse(s.data.get(PROGRESS_KEY)!)).toEqual({
      '01-keyframes': { upright: { done: true, answer: '1.01' } },
    });
    expect(heard).toEqual([]);
    expect(progressStorage()).toBe('ok');
  });

  it('the localStorage getter throws: said once ("blocked") at the first read; progress lives for the page', () => {
    setStorage(null, true);
    expect(lessonProgress('01-keyframes')).toEqual({});
    expect(heard).toEqual(['blocked']);
    saveExercise('01-keyframes', 'upright', { done: true });
    saveExercise('01-keyframes', 'spin', { done: true });
    expect(lessonProgress('01-keyframes')).toEqual({
      upright: { done: true },
      spin: { done: true },
    });
    resetProgress('01-keyframes');
    expect(lessonProgress('01-keyframes')).toEqual({});
    expect(heard, 'once').toEqual(['blocked']);
    expect(progressStorage()).toBe('blocked');
  });

  it('getItem throws: "blocked"', () => {
    const s = new MemoryStorage();
    s.getItem = () => {
      throw domError('SecurityError', 18);
    };
    setStorage(s);
    saveExercise('a', 'x', { done: true });
    expect(heard).toEqual(['blocked']);
    expect(s.writes, 'nothing is written once reading failed').toBe(0);
    expect(lessonProgress('a')).toEqual({ x: { done: true } });
  });

  it.each([
    ['QuotaExceededError (Chromium, Safari)', domError('QuotaExceededError', 22)],
    ['NS_ERROR_DOM_QUOTA_REACHED (older Firefox)', domError('NS_ERROR_DOM_QUOTA_REACHED', 1014)],
  ])(
    'setItem throws %s: "full" at the first save, once; what was stored before still reads',
    (_n, error) => {
      const s = new MemoryStorage();
      s.data.set(PROGRESS_KEY, JSON.stringify({ 'lesson-b': { q: { done: true } } }));
      s.setItem = () => {
        throw error;
      };
      setStorage(s);
      expect(lessonProgress('lesson-b')).toEqual({ q: { done: true } });
      expect(heard).toEqual([]);
      saveExercise('lesson-a', 'x', { done: true });
      expect(heard).toEqual(['full']);
      saveExercise('lesson-a', 'y', { done: false });
      expect(heard, 'once').toEqual(['full']);
      expect(lessonProgress('lesson-a')).toEqual({ x: { done: true }, y: { done: false } });
      expect(lessonProgress('lesson-b')).toEqual({ q: { done: true } });
    },
  );

  it('setItem throws something else: "blocked"', () => {
    const s = new MemoryStorage();
    s.setItem = () => {
      throw domError('SecurityError', 18);
    };
    setStorage(s);
    saveExercise('a', 'x', { done: true });
    expect(heard).toEqual(['blocked']);
  });

  it('no localStorage at all: "blocked" at the first save', () => {
    setStorage(undefined);
    expect(lessonProgress('a')).toEqual({});
    expect(heard).toEqual([]);
    saveExercise('a', 'x', { done: true });
    expect(heard).toEqual(['blocked']);
  });

  it('a listener that comes after the failure hears it at once; a tampered store is not a storage failure', () => {
    const s = new MemoryStorage();
    s.data.set(PROGRESS_KEY, '{oops');
    setStorage(s);
    expect(lessonProgress('a')).toEqual({});
    expect(heard).toEqual([]);
    s.setItem = () => {
      throw domError('QuotaExceededError', 22);
    };
    saveExercise('a', 'x', { done: true });
    const late: StorageProblem[] = [];
    onProgressNotKept((p) => late.push(p));
    expect(late).toEqual(['full']);
    expect(heard).toEqual(['full']);
  });

  it('the messages are one line each and say that progress will not be kept after a reload', () => {
    for (const k of ['blocked', 'full'] as const) {
      expect(PROGRESS_NOT_KEPT[k]).not.toMatch(/\n|</);
      expect(PROGRESS_NOT_KEPT[k]).toMatch(/will not be kept after a reload\.$/);
    }
  });
});

/**
 * Exercise progress, saved in localStorage under one key. A tampered or unreadable value is
 * dropped (progress starts again) rather than trusted; only booleans and short strings are kept.
 *
 * Storage may be unusable: blocked (the localStorage getter, getItem or setItem throws, as with
 * cookies blocked or some private modes) or full (setItem throws QuotaExceededError). Then the
 * progress is kept in memory for this page, so that what the page shows stays consistent, and the
 * page is told once (onProgressNotKept) so that it can say the progress will not survive a
 * reload, instead of showing "✓ done" and forgetting it. Pure: no DOM, so it is unit-tested.
 */
export const PROGRESS_KEY = 'ik-lessons:progress:v1';

export interface ExerciseProgress {
  done: boolean;
  answer?: string;
}
type Store = Record<string, Record<string, ExerciseProgress>>;

/** Why progress is not kept: storage refused access, or refused to write for lack of room. */
export type StorageProblem = 'blocked' | 'full';

/** What a page says, once, when progress will not be kept (one line each). */
export const PROGRESS_NOT_KEPT: Readonly<Record<StorageProblem, string>> = Object.freeze({
  blocked:
    'This browser does not let the page save anything, so your progress in the exercises will not be kept after a reload.',
  full: 'This browser’s storage for this site is full, so your progress in the exercises will not be kept after a reload.',
});

/** The progress of this page once storage has failed (null while storage works). */
let memory: Store | null = null;
let problem: StorageProblem | null = null;
const listeners = new Set<(p: StorageProblem) => void>();

/** A quota error, however the browser spells it (Firefox had its own name and code). */
function isQuotaError(e: unknown): boolean {
  if (typeof e !== 'object' || e === null) return false;
  const { name, code } = e as { name?: unknown; code?: unknown };
  return (
    name === 'QuotaExceededError' ||
    name === 'NS_ERROR_DOM_QUOTA_REACHED' ||
    code === 22 ||
    code === 1014
  );
}

/** Storage failed: from now on progress lives in `memory`; the listeners hear of it once. */
function storageFailed(kind: StorageProblem, keep: Store): void {
  memory ??= keep;
  if (problem !== null) return;
  problem = kind;
  for (const cb of listeners) cb(kind);
}

/** The browser's storage, or null where there is none; throws where reaching it is blocked. */
function storage(): Storage | null {
  return globalThis.localStorage ?? null;
}

/** Only well-formed keys, booleans and short strings are read back from stored text. */
function parse(raw: string | null): Store {
  if (!raw) return {};
  let data: unknown;
  try {
    data = JSON.parse(raw);
  } catch {
    return {};
  }
  if (!data || typeof data !== 'object' || Array.isArray(data)) return {};
  const out: Store = {};
  for (const [lesson, exs] of Object.entries(data as Record<string, unknown>)) {
    if (!/^[a-z0-9-]{1,80}$/.test(lesson) || !exs || typeof exs !== 'object') continue;
    out[lesson] = {};
    for (const [id, p] of Object.entries(exs as Record<string, unknown>)) {
      if (!/^[a-z0-9-]{1,40}$/.test(id) || !p || typeof p !== 'object') continue;
      const { done, answer } = p as { done?: unknown; answer?: unknown };
      out[lesson][id] = {
        done: done === true,
        ...(typeof answer === 'string' ? { answer: answer.slice(0, 200) } : {}),
      };
    }
  }
  return out;
}

function read(): Store {
  if (memory) return structuredClone(memory);
  let raw: string | null;
  try {
    raw = storage()?.getItem(PROGRESS_KEY) ?? null;
  } catch {
    // reading is refused: nothing saved can be seen, and nothing will be kept
    storageFailed('blocked', {});
    return {};
  }
  return parse(raw);
}

function write(s: Store): void {
  if (memory) {
    memory = s;
    return;
  }
  try {
    const st = storage();
    if (st === null) {
      storageFailed('blocked', s);
      return;
    }
    st.setItem(PROGRESS_KEY, JSON.stringify(s));
  } catch (e) {
    storageFailed(isQuotaError(e) ? 'full' : 'blocked', s);
  }
}

/**
 * Calls `cb` once, when progress first fails to be read or saved (at once if it already has).
 * Returns an unsubscribe function.
 */
export function onProgressNotKept(cb: (p: StorageProblem) => void): () => void {
  if (problem !== null) {
    cb(problem);
    return () => {};
  }
  listeners.add(cb);
  return () => listeners.delete(cb);
}

/** Whether progress is being kept across reloads ('ok'), or why not. */
export function progressStorage(): 'ok' | StorageProblem {
  return problem ?? 'ok';
}

/** Forget a storage failure and the in-memory progress (for tests: a new page load). */
export function resetProgressStorageForTests(): void {
  memory = null;
  problem = null;
  listeners.clear();
}

export function lessonProgress(lesson: string): Record<string, ExerciseProgress> {
  return read()[lesson] ?? {};
}

export function saveExercise(lesson: string, id: string, p: ExerciseProgress): void {
  const s = read();
  (s[lesson] ??= {})[id] = p;
  write(s);
}

export function resetProgress(lesson?: string): void {
  if (lesson === undefined) {
    write({});
    return;
  }
  const s = read();
  delete s[lesson];
  write(s);
}

/**
 * Exercise progress, saved in localStorage under one key. A tampered or unreadable value is
 * dropped (progress starts again) rather than trusted; only booleans and short strings are kept.
 */
export const PROGRESS_KEY = 'ik-lessons:progress:v1';

export interface ExerciseProgress { done: boolean; answer?: string }
type Store = Record<string, Record<string, ExerciseProgress>>;

function read(): Store {
  try {
    const raw = globalThis.localStorage?.getItem(PROGRESS_KEY);
    if (!raw) return {};
    const data: unknown = JSON.parse(raw);
    if (!data || typeof data !== 'object' || Array.isArray(data)) return {};
    const out: Store = {};
    for (const [lesson, exs] of Object.entries(data as Record<string, unknown>)) {
      if (!/^[a-z0-9-]{1,80}$/.test(lesson) || !exs || typeof exs !== 'object') continue;
      out[lesson] = {};
      for (const [id, p] of Object.entries(exs as Record<string, unknown>)) {
        if (!/^[a-z0-9-]{1,40}$/.test(id) || !p || typeof p !== 'object') continue;
        const { done, answer } = p as { done?: unknown; answer?: unknown };
        out[lesson][id] = { done: done === true, ...(typeof answer === 'string' ? { answer: answer.slice(0, 200) } : {}) };
      }
    }
    return out;
  } catch {
    return {};
  }
}

function write(s: Store): void {
  try { globalThis.localStorage?.setItem(PROGRESS_KEY, JSON.stringify(s)); } catch { /* private mode or full: progress is kept for this page only */ }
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
  if (lesson === undefined) { write({}); return; }
  const s = read();
  delete s[lesson];
  write(s);
}

/**
 * The browser's localStorage, or null where there is none or reaching it is blocked (the getter
 * throws): what a page remembers (the projector choice, a character's keys) is then not kept,
 * and nothing is thrown. Its methods may still throw (full storage): callers catch.
 */
export function browserStorage(): Storage | null {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null;
  }
}

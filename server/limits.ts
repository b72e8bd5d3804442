/**
 * Guessing join codes is slowed down: each address may make WRONG_JOIN_LIMIT joins with a code
 * that names no open session per WRONG_JOIN_WINDOW_MS; past that, every join from it (right code
 * or wrong) is refused with 429 (HTTP) or a `rate-limited` error (WebSocket) until its oldest
 * miss leaves the window. A guesser at 10 codes a minute needs about 20 years on average (32⁶ / 10 guesses, at 10 a minute) to hit
 * one of 10 live sessions among 32⁶ ≈ 1.07·10⁹ codes.
 */
export const WRONG_JOIN_LIMIT = 10;
export const WRONG_JOIN_WINDOW_MS = 60_000;

export class JoinLimiter {
  private readonly misses = new Map<string, number[]>();

  constructor(
    readonly limit = WRONG_JOIN_LIMIT,
    readonly windowMs = WRONG_JOIN_WINDOW_MS,
  ) {}

  private recent(addr: string, now: number): number[] {
    const list = (this.misses.get(addr) ?? []).filter((t) => t > now - this.windowMs);
    if (list.length) this.misses.set(addr, list);
    else this.misses.delete(addr);
    return list;
  }

  /** Milliseconds until this address may join again; 0 when it may now. */
  retryAfter(addr: string, now = Date.now()): number {
    const list = this.recent(addr, now);
    return list.length >= this.limit ? list[list.length - this.limit] + this.windowMs - now : 0;
  }

  miss(addr: string, now = Date.now()): void {
    const list = this.recent(addr, now);
    list.push(now);
    this.misses.set(addr, list);
  }
}

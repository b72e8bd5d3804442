/**
 * A status's polite live region: visually hidden, written once per change of status (its code
 * and its few words), never per frame, so that a screen reader says "converged: …" or
 * "unreachable: …" once. The visible status lines, whose numbers change every frame, are not
 * live regions. The element needs a `.visually-hidden` rule (the playground's diagnostics.css,
 * the lessons' lesson.css).
 */
import { el } from './dom.ts';

/**
 * What the region says: the status sentence when the arm has come to rest (converged,
 * unreachable, stalled, the iteration cap), '' while it iterates. `key` changes only when the
 * status does (its code and its few words, not its numbers).
 */
export function statusAnnouncement(
  code: string,
  short: string,
  sentence: string,
): { key: string; text: string } {
  if (code === 'running' || !short) return { key: '', text: '' };
  return { key: `${code}|${short}`, text: sentence };
}

export class StatusLive {
  readonly element: HTMLElement = el('p', 'status-live visually-hidden');
  private key = '';
  /** Writes so far (also in data-writes, for tests). */
  writes = 0;

  constructor() {
    this.element.setAttribute('aria-live', 'polite');
    this.element.setAttribute('aria-atomic', 'true');
  }

  update(code: string, short: string, sentence: string): void {
    const said = statusAnnouncement(code, short, sentence);
    if (said.key === this.key) return;
    this.key = said.key;
    this.element.textContent = said.text;
    this.element.dataset.writes = String(++this.writes);
  }
}

/**
 * The singular values σ₁ ≥ σ₂ ≥ … as bars on one log scale, from SIGMA_LOG_MIN to SIGMA_LOG_MAX
 * (decades), with each value in text: the σ bars of the playground's panel and of the character
 * page (they were a log and a linear scale). A list (ol/li), its label for screen readers; the
 * text goes in with textContent. It renders the values it is given and computes nothing.
 */
import { subscript } from '../model/format.ts';
import { el } from './dom.ts';
import './sigmaBars.css';

/** The scale's ends, log₁₀ σ: 10⁻⁶ to 10 (the presets' σ are O(1) and below; a singular one is 0). */
export const SIGMA_LOG_MIN = -6;
export const SIGMA_LOG_MAX = 1;

/** A bar's length on the scale, 0 to 1 (0 for σ ≤ 10⁻⁶ and for σ = 0). */
export function sigmaBarFraction(s: number): number {
  if (!(s > 0)) return 0;
  const t = (Math.log10(s) - SIGMA_LOG_MIN) / (SIGMA_LOG_MAX - SIGMA_LOG_MIN);
  return Math.max(0, Math.min(1, t));
}

export class SigmaBars {
  readonly root: HTMLOListElement;
  private rows: HTMLLIElement[] = [];

  constructor(id: string, label: string) {
    this.root = el('ol', 'sigma-bars');
    this.root.id = id;
    this.root.setAttribute('aria-label', `${label} (bars on a log scale from 10⁻⁶ to 10)`);
  }

  /** Show σ (descending) with each value as `format` writes it; returns the texts shown. */
  update(sigma: ArrayLike<number>, format: (x: number) => string): string[] {
    if (this.rows.length !== sigma.length) {
      this.rows = Array.from({ length: sigma.length }, (_, i) => {
        const row = el('li', 'bar-row');
        row.append(
          el('span', 'bar-name', `σ${subscript(i + 1)}`),
          el('span', 'bar-fill'),
          el('span', 'bar-label'),
        );
        return row;
      });
      this.root.replaceChildren(...this.rows);
    }
    const shown: string[] = [];
    for (let i = 0; i < sigma.length; i++) {
      const row = this.rows[i],
        text = format(sigma[i]);
      (row.children[1] as HTMLElement).style.width = `${sigmaBarFraction(sigma[i]) * 100}%`;
      row.children[2].textContent = text;
      shown.push(text);
    }
    return shown;
  }
}

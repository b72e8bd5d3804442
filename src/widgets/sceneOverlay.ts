/**
 * DOM overlays on a scene: text labels pinned to screen points (the planar view's tick values
 * and axis names), and the legend of the scene's colours and glyphs. Text goes in with
 * textContent only; neither reads the mouse (pointer-events: none, except the legend's toggle).
 */
import { el } from './dom.ts';
import type { Chain } from '../solver/index.ts';
import { cssColor, effectorColor } from '../theme/palette.ts';
import './sceneOverlay.css';

/** A label at (x, y) CSS pixels in the scene's box; `anchor` says which side of the text sits at the point. */
export interface SceneLabel {
  text: string;
  x: number;
  y: number;
  anchor: 'above' | 'below' | 'left' | 'right';
  cls?: string;
}

/** Labels over a scene: one span each, reused as the set changes. */
export class SceneLabels {
  readonly root: HTMLDivElement;
  private spans: HTMLSpanElement[] = [];

  constructor(parent: HTMLElement) {
    this.root = el('div', 'scene-labels');
    // the values are on the axes for the eye; a screen reader gets the legend and the readouts
    this.root.setAttribute('aria-hidden', 'true');
    parent.appendChild(this.root);
  }

  set(labels: readonly SceneLabel[]): void {
    while (this.spans.length < labels.length)
      this.spans.push(this.root.appendChild(el('span', 'scene-label')));
    this.spans.forEach((s, i) => {
      const l = labels[i];
      s.hidden = !l;
      if (!l) return;
      s.textContent = l.text;
      s.className = `scene-label ${l.anchor}${l.cls ? ` ${l.cls}` : ''}`;
      s.style.left = `${l.x.toFixed(1)}px`;
      s.style.top = `${l.y.toFixed(1)}px`;
    });
  }

  set visible(on: boolean) {
    this.root.hidden = !on;
  }

  dispose(): void {
    this.root.remove();
  }
}

/** The glyphs a legend entry can show (drawn in CSS in the entry's colour). */
export type LegendGlyph =
  'dot' | 'ring' | 'block' | 'sleeve' | 'line' | 'dashed' | 'arrow' | 'ellipse' | 'area';

export interface LegendEntry {
  /** A stable key (data-key, for tests). */
  key: string;
  label: string;
  /** A CSS colour. */
  color: string;
  glyph: LegendGlyph;
}

/**
 * Scenes at least this wide (CSS px) show the legend open at first; a narrower one (a 1024 px
 * projector, a phone) starts with it closed, so that it does not cover the plane's axes.
 */
export const LEGEND_OPEN_MIN_WIDTH = 720;

/**
 * The legend: a <details> in a corner of the scene, listing what is drawn now; open at first on a
 * wide scene, closed in an embedded one (?embed: a slide, the class dashboard's snapshot), where
 * it covered the plane's axis labels beside the readouts.
 */
export class Legend {
  readonly root: HTMLDetailsElement;
  private readonly list: HTMLUListElement;
  private shown = '';

  constructor(parent: HTMLElement) {
    this.root = el('details', 'scene-legend');
    this.root.open =
      parent.clientWidth >= LEGEND_OPEN_MIN_WIDTH && !document.body.classList.contains('embed');
    this.root.appendChild(el('summary', undefined, 'Legend'));
    this.list = this.root.appendChild(el('ul'));
    this.list.setAttribute('aria-label', 'What the scene draws');
    parent.appendChild(this.root);
  }

  /** Show these entries (cheap when they did not change). */
  update(entries: readonly LegendEntry[]): void {
    const sig = entries.map((e) => `${e.key}|${e.label}|${e.color}|${e.glyph}`).join(';');
    if (sig === this.shown) return;
    this.shown = sig;
    this.list.replaceChildren(
      ...entries.map((e) => {
        const li = el('li');
        li.dataset.key = e.key;
        const g = li.appendChild(el('span', `legend-glyph ${e.glyph}`));
        g.style.setProperty('--c', e.color);
        g.setAttribute('aria-hidden', 'true');
        li.appendChild(el('span', undefined, e.label));
        return li;
      }),
    );
  }

  dispose(): void {
    this.root.remove();
  }
}

/** The legend's shapes without an effector's colour: a grey that reads on the dark and the light page. */
const NEUTRAL = '#8a8f99';

/** A tree's legend: each effector in its colour, the goal ring, a pinned goal, the line to a goal. */
export function treeLegendEntries(chain: Chain): LegendEntry[] {
  return [
    ...chain.effectors.names.map((name, e) => ({
      key: `effector-${e}`,
      label: name,
      color: cssColor(effectorColor(e)),
      glyph: 'dot' as const,
    })),
    { key: 'goal', label: 'goal (drag it)', color: NEUTRAL, glyph: 'ring' as const },
    {
      key: 'pinned',
      label: 'pinned goal (click the effector)',
      color: NEUTRAL,
      glyph: 'block' as const,
    },
    { key: 'to-goal', label: 'effector to its goal', color: NEUTRAL, glyph: 'line' as const },
  ];
}

/**
 * Live formulas: the numbers the build typeset with \htmlData{live=…} follow their figure.
 * Only the text of each number changes (the KaTeX markup around it stays), at most once per
 * animation frame. The MathML copy for screen readers is kept in step by position.
 */
import { formatLiveName, liveValue } from '../../model/lesson/liveValues.ts';
import type { FigureHandle } from '../../model/lesson/figure.ts';

interface Slot {
  name: string;
  digits: number;
  text: Text;
  mathml: Element | null;
  last: string;
}

export function bindFormula(container: HTMLElement, fig: FigureHandle): () => void {
  const slots: Slot[] = [];
  for (const math of container.querySelectorAll('.katex')) {
    const spans = [...math.querySelectorAll<HTMLElement>('.katex-html [data-live]')];
    // KaTeX writes the MathML first, in the same order: each \text{…} becomes an <mtext>
    const initial = spans.map((s) => s.textContent ?? '');
    const mtexts = [...math.querySelectorAll('.katex-mathml mtext')].filter((m) =>
      initial.includes(m.textContent ?? ''),
    );
    spans.forEach((s, i) => {
      const leaf = s.querySelector('.mord.text > .mord') ?? s.querySelector('.mord') ?? s;
      let text = [...leaf.childNodes].find((c): c is Text => c.nodeType === Node.TEXT_NODE);
      if (!text) {
        text = document.createTextNode(leaf.textContent ?? '');
        leaf.replaceChildren(text);
      }
      slots.push({
        name: s.dataset.live!,
        digits: Number(s.dataset.digits ?? 3),
        text,
        mathml: mtexts.length === spans.length ? mtexts[i] : null,
        last: text.data,
      });
    });
  }
  let queued = 0;
  const draw = () => {
    queued = 0;
    const st = fig.state();
    for (const s of slots) {
      const v = liveValue(s.name, st);
      const t = v === undefined ? '—' : formatLiveName(s.name, v, s.digits);
      if (t === s.last) continue;
      s.last = t;
      s.text.data = t;
      if (s.mathml) s.mathml.textContent = t;
    }
  };
  const unsubscribe = fig.subscribe(() => {
    if (!queued) queued = requestAnimationFrame(draw);
  });
  draw();
  return () => {
    unsubscribe();
    if (queued) cancelAnimationFrame(queued);
  };
}

/**
 * Keyboard use of a slider drawn without a visible input (lil-gui's log sliders, λ and the
 * largest step): the WAI-ARIA slider keys, and the attributes a screen reader reads. Pure apart
 * from `makeSliderAccessible`, which wires them onto an element.
 */

export interface SliderRange {
  min: number;
  max: number;
  /** One arrow press. */
  step: number;
  /** One Page Up/Down press (default: a tenth of the range, at least one step). */
  page?: number;
}

/**
 * The value a key takes a slider to, or null for a key the slider does not use: arrows by one
 * step (Right/Up up, Left/Down down), Page Up/Down by a page, Home/End to the ends; clamped to
 * [min, max] and rounded to the step grid from min.
 */
export function sliderKeyValue(key: string, value: number, r: SliderRange): number | null {
  const page = r.page ?? Math.max(r.step, Math.round((r.max - r.min) / 10 / r.step) * r.step);
  let v: number;
  switch (key) {
    case 'ArrowRight':
    case 'ArrowUp':
      v = value + r.step;
      break;
    case 'ArrowLeft':
    case 'ArrowDown':
      v = value - r.step;
      break;
    case 'PageUp':
      v = value + page;
      break;
    case 'PageDown':
      v = value - page;
      break;
    case 'Home':
      v = r.min;
      break;
    case 'End':
      v = r.max;
      break;
    default:
      return null;
  }
  v = r.min + Math.round((v - r.min) / r.step) * r.step;
  return Math.min(r.max, Math.max(r.min, v));
}

export interface AccessibleSlider {
  /** Show the current value (aria-valuenow) and its words (aria-valuetext, e.g. "λ = 0.115"). */
  update(value: number, text: string): void;
}

/**
 * Make `el` a focusable slider (role="slider", tabindex 0, an accessible name) that the arrow,
 * Page and Home/End keys move: `set` gets the new position (the caller applies it, and calls
 * update with what the model then holds).
 */
export function makeSliderAccessible(
  el: HTMLElement,
  name: string,
  r: SliderRange,
  get: () => number,
  set: (v: number) => void,
): AccessibleSlider {
  el.tabIndex = 0;
  el.setAttribute('role', 'slider');
  el.setAttribute('aria-label', name);
  el.setAttribute('aria-valuemin', String(r.min));
  el.setAttribute('aria-valuemax', String(r.max));
  el.setAttribute('aria-orientation', 'horizontal');
  el.addEventListener('keydown', (e) => {
    const v = sliderKeyValue(e.key, get(), r);
    if (v === null) return;
    e.preventDefault();
    e.stopPropagation();
    if (v !== get()) set(v);
  });
  let lastNow = '',
    lastText = '';
  return {
    update(value, text) {
      const now = String(value);
      if (now !== lastNow) {
        el.setAttribute('aria-valuenow', now);
        lastNow = now;
      }
      if (text !== lastText) {
        el.setAttribute('aria-valuetext', text);
        lastText = text;
      }
    },
  };
}

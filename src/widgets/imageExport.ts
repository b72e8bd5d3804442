/**
 * "Save image": a PNG of what a page shows, drawn again at a higher resolution for slides and
 * handouts. No screenshot API can reach into a page, so this paints it: each part (an element,
 * placed at a point of the image) is walked as the browser laid it out, and its backgrounds,
 * solid borders, text (word by word, at the positions the layout gave each word, in the
 * element's own font and colour), form controls and canvases are drawn on one 2D canvas at
 * `scale` image pixels per CSS pixel. A canvas is drawn from `source(canvas, scale)` when that
 * gives one (a WebGL scene or a plot drawn again at the scale, so that they stay sharp), else
 * from its backing store. Elements that are not shown (display: none, visibility: hidden,
 * clipped away as the visually hidden live regions are) are left out, so the image says what
 * the screen says, and so are elements marked data-snapshot="skip" (buttons an image has no
 * use for). Only the page's own DOM is read; nothing is inserted anywhere.
 */

/** The image's resolution: twice the device's pixels (so at least 2× CSS pixels), at most this. */
export const MAX_EXPORT_SCALE = 4;
/** At most this many pixels in an image (a phone has little memory for a 2D canvas). */
export const MAX_EXPORT_PIXELS = 40e6;

/** Image pixels per CSS pixel for a `width` × `height` (CSS px) image: 2 × devicePixelRatio, within the limits above. */
export function exportScale(
  width: number,
  height: number,
  dpr = typeof window !== 'undefined' ? window.devicePixelRatio || 1 : 1,
): number {
  const wanted = Math.min(MAX_EXPORT_SCALE, 2 * Math.max(1, dpr));
  const fit = Math.sqrt(MAX_EXPORT_PIXELS / Math.max(1, width * height));
  return Math.max(1, Math.min(wanted, fit));
}

export interface SnapshotPart {
  readonly element: HTMLElement;
  /** Where the element's top left goes in the image, CSS px. */
  readonly x: number;
  readonly y: number;
  /** A colour behind the part (the panel's, when the part's own background is transparent). */
  readonly background?: string;
}

export interface SnapshotOptions {
  /** The image's size in CSS px (its pixels are these × scale). */
  readonly width: number;
  readonly height: number;
  readonly scale: number;
  /** The colour behind everything (the page's background). */
  readonly background: string;
  /** A sharper picture of a canvas at `scale`, or null to use its backing store. */
  readonly source?: (canvas: HTMLCanvasElement, scale: number) => CanvasImageSource | null;
}

/** Paint `parts` on a new canvas (see the header). Throws when the browser gives no 2D context. */
export function snapshot(parts: readonly SnapshotPart[], o: SnapshotOptions): HTMLCanvasElement {
  const out = document.createElement('canvas');
  out.width = Math.max(1, Math.round(o.width * o.scale));
  out.height = Math.max(1, Math.round(o.height * o.scale));
  const g = out.getContext('2d');
  if (!g) throw new Error('Save image: the browser gave no 2D canvas to draw the image on.');
  g.fillStyle = o.background;
  g.fillRect(0, 0, out.width, out.height);
  for (const p of parts) {
    const r = p.element.getBoundingClientRect();
    if (p.background) {
      g.fillStyle = p.background;
      g.fillRect(p.x * o.scale, p.y * o.scale, r.width * o.scale, r.height * o.scale);
    }
    g.save();
    // CSS px of the page → image px: the part's top left at (x, y)
    g.setTransform(o.scale, 0, 0, o.scale, (p.x - r.left) * o.scale, (p.y - r.top) * o.scale);
    paintElement(g, p.element, o);
    g.restore();
  }
  return out;
}

/** The image as a PNG data URL. */
export function toPNG(canvas: HTMLCanvasElement): string {
  return canvas.toDataURL('image/png');
}

/** A file name from words: lower case, safe characters, a date stamp, `.png`. */
export function imageFileName(words: string): string {
  const base =
    words
      .toLowerCase()
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-|-$/g, '')
      .slice(0, 48) || 'ik';
  const d = new Date(),
    pad = (n: number) => String(n).padStart(2, '0');
  return `${base}-${d.getFullYear()}${pad(d.getMonth() + 1)}${pad(d.getDate())}-${pad(d.getHours())}${pad(d.getMinutes())}${pad(d.getSeconds())}.png`;
}

// ------------------------------------------------------------------------------ the painter

const TRANSPARENT = /^(transparent|rgba\([^)]*,\s*0\)|rgb\([^)]*\/\s*0\))$/;
const visibleColour = (c: string) => c !== '' && !TRANSPARENT.test(c.trim());

/** Not painted: elements whose box the layout hides (the visually hidden live regions, clipped to nothing). */
function clippedAway(cs: CSSStyleDeclaration, r: DOMRect): boolean {
  if (cs.clipPath !== 'none' && cs.clipPath !== '') return true;
  return (
    cs.position === 'absolute' &&
    cs.clip !== 'auto' &&
    cs.clip !== '' &&
    r.width <= 1 &&
    r.height <= 1
  );
}

function paintElement(g: CanvasRenderingContext2D, e: Element, o: SnapshotOptions): void {
  // left out on purpose (a figure's buttons): data-snapshot="skip"
  if (e instanceof HTMLElement && e.dataset.snapshot === 'skip') return;
  const cs = getComputedStyle(e);
  if (cs.display === 'none') return;
  const r = e.getBoundingClientRect();
  if (clippedAway(cs, r)) return;
  const shown = cs.visibility !== 'hidden' && cs.display !== 'contents';
  const alpha = g.globalAlpha;
  g.globalAlpha = alpha * Number(cs.opacity || 1);
  if (shown && r.width > 0 && r.height > 0) {
    paintBox(g, cs, r);
    paintPseudo(g, e, '::before', cs, r);
    if (e instanceof HTMLCanvasElement) paintCanvas(g, e, r, o);
    else if (e instanceof HTMLImageElement) {
      if (e.complete && e.naturalWidth > 0) g.drawImage(e, r.left, r.top, r.width, r.height);
    } else if (e instanceof HTMLInputElement) paintInput(g, e, cs, r);
    else if (e instanceof HTMLSelectElement)
      paintControlText(g, e.selectedOptions[0]?.text ?? '', cs, r);
  }
  const clips = cs.overflowX !== 'visible' || cs.overflowY !== 'visible';
  if (clips) {
    g.save();
    g.beginPath();
    g.rect(r.left, r.top, r.width, r.height);
    g.clip();
  }
  if (!(e instanceof HTMLSelectElement) && !(e instanceof HTMLCanvasElement)) {
    for (const c of e.childNodes) {
      if (c.nodeType === Node.TEXT_NODE) {
        if (cs.visibility !== 'hidden') paintText(g, c as Text, cs);
      } else if (c instanceof Element) paintElement(g, c, o);
    }
  }
  if (shown && r.width > 0 && r.height > 0) paintPseudo(g, e, '::after', cs, r);
  if (clips) g.restore();
  g.globalAlpha = alpha;
}

/**
 * A ::before or ::after drawn as a box (the legend's glyphs are): placed from its resolved
 * left, top, width and height when it is positioned, else over the whole element. A box of no
 * size with one coloured border is the CSS triangle (an arrowhead), and is drawn as one.
 */
function paintPseudo(
  g: CanvasRenderingContext2D,
  e: Element,
  which: '::before' | '::after',
  owner: CSSStyleDeclaration,
  r: DOMRect,
): void {
  const cs = getComputedStyle(e, which);
  if (cs.content === 'none' || cs.content === 'normal' || cs.display === 'none') return;
  const px = (v: string) => parseFloat(v) || 0;
  const bl = px(cs.borderLeftWidth),
    br = px(cs.borderRightWidth),
    bt = px(cs.borderTopWidth),
    bb = px(cs.borderBottomWidth);
  const w = px(cs.width) + px(cs.paddingLeft) + px(cs.paddingRight) + bl + br;
  const h = px(cs.height) + px(cs.paddingTop) + px(cs.paddingBottom) + bt + bb;
  const positioned = cs.position === 'absolute' || cs.position === 'fixed';
  const x = positioned ? r.left + px(owner.borderLeftWidth) + px(cs.left) : r.left;
  const y = positioned ? r.top + px(owner.borderTopWidth) + px(cs.top) : r.top;
  const box = new DOMRect(x, y, positioned ? w : r.width, positioned ? h : r.height);
  if (box.width <= 0 || box.height <= 0) return;
  if (px(cs.width) === 0 && px(cs.height) === 0) {
    const on = (c: string, wd: number) => wd > 0 && visibleColour(c);
    const sides = [
      on(cs.borderLeftColor, bl),
      on(cs.borderRightColor, br),
      on(cs.borderTopColor, bt),
      on(cs.borderBottomColor, bb),
    ];
    if (sides.filter(Boolean).length === 1) {
      const k = sides.indexOf(true),
        { left: L, right: R, top: T, bottom: B } = box;
      g.fillStyle = [
        cs.borderLeftColor,
        cs.borderRightColor,
        cs.borderTopColor,
        cs.borderBottomColor,
      ][k];
      g.beginPath();
      // the coloured side is the triangle's base; it points away from it
      if (k === 0) {
        g.moveTo(L, T);
        g.lineTo(L, B);
        g.lineTo(R, (T + B) / 2);
      } else if (k === 1) {
        g.moveTo(R, T);
        g.lineTo(R, B);
        g.lineTo(L, (T + B) / 2);
      } else if (k === 2) {
        g.moveTo(L, T);
        g.lineTo(R, T);
        g.lineTo((L + R) / 2, B);
      } else {
        g.moveTo(L, B);
        g.lineTo(R, B);
        g.lineTo((L + R) / 2, T);
      }
      g.fill();
      return;
    }
  }
  paintBox(g, cs, box);
}

function paintBox(g: CanvasRenderingContext2D, cs: CSSStyleDeclaration, r: DOMRect): void {
  const radius = Math.min(parseFloat(cs.borderTopLeftRadius) || 0, r.width / 2, r.height / 2);
  if (visibleColour(cs.backgroundColor)) {
    g.fillStyle = cs.backgroundColor;
    g.beginPath();
    g.roundRect(r.left, r.top, r.width, r.height, radius);
    g.fill();
  }
  const side = (style: string, width: string, colour: string) =>
    style !== 'none' && style !== 'hidden' && parseFloat(width) > 0 && visibleColour(colour);
  const t = cs.borderTopWidth,
    ri = cs.borderRightWidth,
    b = cs.borderBottomWidth,
    l = cs.borderLeftWidth;
  const all =
    side(cs.borderTopStyle, t, cs.borderTopColor) &&
    t === ri &&
    t === b &&
    t === l &&
    cs.borderTopColor === cs.borderRightColor &&
    cs.borderTopColor === cs.borderBottomColor &&
    cs.borderTopColor === cs.borderLeftColor;
  if (all) {
    const w = parseFloat(t);
    g.strokeStyle = cs.borderTopColor;
    g.lineWidth = w;
    g.setLineDash(
      cs.borderTopStyle === 'dashed'
        ? [3 * w, 2 * w]
        : cs.borderTopStyle === 'dotted'
          ? [w, w]
          : [],
    );
    g.beginPath();
    g.roundRect(
      r.left + w / 2,
      r.top + w / 2,
      r.width - w,
      r.height - w,
      Math.max(0, radius - w / 2),
    );
    g.stroke();
    g.setLineDash([]);
    return;
  }
  // sides of their own (a rule under a heading, a table's cell borders): drawn as strips
  const strip = (on: boolean, colour: string, x: number, y: number, w: number, h: number) => {
    if (on) {
      g.fillStyle = colour;
      g.fillRect(x, y, w, h);
    }
  };
  strip(
    side(cs.borderTopStyle, t, cs.borderTopColor),
    cs.borderTopColor,
    r.left,
    r.top,
    r.width,
    parseFloat(t),
  );
  strip(
    side(cs.borderBottomStyle, b, cs.borderBottomColor),
    cs.borderBottomColor,
    r.left,
    r.bottom - parseFloat(b),
    r.width,
    parseFloat(b),
  );
  strip(
    side(cs.borderLeftStyle, l, cs.borderLeftColor),
    cs.borderLeftColor,
    r.left,
    r.top,
    parseFloat(l),
    r.height,
  );
  strip(
    side(cs.borderRightStyle, ri, cs.borderRightColor),
    cs.borderRightColor,
    r.right - parseFloat(ri),
    r.top,
    parseFloat(ri),
    r.height,
  );
}

function paintCanvas(
  g: CanvasRenderingContext2D,
  c: HTMLCanvasElement,
  r: DOMRect,
  o: SnapshotOptions,
): void {
  const src = o.source?.(c, o.scale) ?? (c.width > 0 && c.height > 0 ? c : null);
  if (!src) return;
  g.imageSmoothingEnabled = true;
  g.imageSmoothingQuality = 'high';
  g.drawImage(src, r.left, r.top, r.width, r.height);
}

function setFont(g: CanvasRenderingContext2D, cs: CSSStyleDeclaration): void {
  g.font = `${cs.fontStyle} ${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
  g.letterSpacing = cs.letterSpacing === 'normal' ? '0px' : cs.letterSpacing;
  g.fillStyle = cs.color;
  g.textAlign = 'left';
  g.textBaseline = 'alphabetic';
}

function transform(text: string, how: string): string {
  return how === 'uppercase' ? text.toUpperCase() : how === 'lowercase' ? text.toLowerCase() : text;
}

const range = typeof document !== 'undefined' ? document.createRange() : null;

/** A text node, word by word where the layout put each word (wrapped lines included). */
function paintText(g: CanvasRenderingContext2D, t: Text, cs: CSSStyleDeclaration): void {
  const text = t.data;
  if (!range || !/\S/.test(text)) return;
  setFont(g, cs);
  const how = cs.textTransform;
  for (const m of text.matchAll(/\S+/g)) {
    range.setStart(t, m.index);
    range.setEnd(t, m.index + m[0].length);
    const rects = range.getClientRects();
    if (rects.length === 0) continue;
    const word = transform(m[0], how);
    if (rects.length === 1) {
      drawWord(g, word, rects[0]);
      continue;
    }
    // a word broken across lines (a long number, a URL): character by character
    for (let i = 0; i < m[0].length; i++) {
      range.setStart(t, m.index + i);
      range.setEnd(t, m.index + i + 1);
      const cr = range.getClientRects()[0];
      if (cr) drawWord(g, transform(m[0][i], how), cr);
    }
  }
}

/** The word's baseline is its line box's top plus the font's ascent (the range's box is the font's content area). */
function drawWord(g: CanvasRenderingContext2D, word: string, r: DOMRect): void {
  const m = g.measureText(word);
  const ascent = m.fontBoundingBoxAscent,
    descent = m.fontBoundingBoxDescent;
  // centre the font's box in the range's box (they agree unless line-height clips it)
  const y = r.top + (r.height - (ascent + descent)) / 2 + ascent;
  g.fillText(word, r.left, y);
}

function paintControlText(
  g: CanvasRenderingContext2D,
  text: string,
  cs: CSSStyleDeclaration,
  r: DOMRect,
): void {
  if (!text) return;
  setFont(g, cs);
  g.textBaseline = 'middle';
  g.save();
  g.beginPath();
  g.rect(r.left, r.top, r.width, r.height);
  g.clip();
  g.fillText(
    text,
    r.left + (parseFloat(cs.paddingLeft) || 0) + (parseFloat(cs.borderLeftWidth) || 0),
    r.top + r.height / 2,
  );
  g.restore();
}

function paintInput(
  g: CanvasRenderingContext2D,
  e: HTMLInputElement,
  cs: CSSStyleDeclaration,
  r: DOMRect,
): void {
  const accent = cs.accentColor && cs.accentColor !== 'auto' ? cs.accentColor : cs.color;
  if (e.type === 'range') {
    const lo = Number(e.min || 0),
      hi = Number(e.max || 100),
      v = Number(e.value);
    const f = hi > lo ? Math.max(0, Math.min(1, (v - lo) / (hi - lo))) : 0;
    const rad = Math.min(r.height / 2, 8),
      x0 = r.left + rad,
      x1 = r.right - rad,
      y = r.top + r.height / 2,
      x = x0 + f * (x1 - x0);
    g.fillStyle = cs.color;
    g.globalAlpha *= 0.35;
    g.fillRect(x0, y - 2, x1 - x0, 4);
    g.globalAlpha /= 0.35;
    g.fillStyle = accent;
    g.fillRect(x0, y - 2, x - x0, 4);
    g.beginPath();
    g.arc(x, y, rad, 0, 2 * Math.PI);
    g.fill();
  } else if (e.type === 'checkbox' || e.type === 'radio') {
    const s = Math.min(r.width, r.height);
    g.strokeStyle = cs.color;
    g.lineWidth = 1.5;
    g.beginPath();
    if (e.type === 'radio')
      g.arc(r.left + r.width / 2, r.top + r.height / 2, s / 2 - 1, 0, 2 * Math.PI);
    else g.roundRect(r.left + 1, r.top + 1, r.width - 2, r.height - 2, 2);
    g.stroke();
    if (e.checked) {
      g.fillStyle = accent;
      g.beginPath();
      if (e.type === 'radio')
        g.arc(r.left + r.width / 2, r.top + r.height / 2, s / 4, 0, 2 * Math.PI);
      else g.roundRect(r.left + 3, r.top + 3, r.width - 6, r.height - 6, 1);
      g.fill();
    }
  } else if (e.type !== 'hidden' && e.type !== 'file') {
    paintControlText(
      g,
      e.type === 'password' ? '•'.repeat(e.value.length) : e.value || e.placeholder,
      cs,
      r,
    );
  }
}

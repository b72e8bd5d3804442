/**
 * Embedding in slides: the HTML of an iframe that shows a page (the playground with `?embed`, or
 * one lesson figure with `?embed=<figure-id>`), and copying text to the clipboard with a plain
 * fallback. The iframe's attributes are escaped here; the address comes from the page's own
 * location, never from its input.
 */

/** Default size of an embedded view, CSS px (16:9, a slide's shape). */
export const EMBED_WIDTH = 960;
export const EMBED_HEIGHT = 540;

const escapeAttr = (s: string) =>
  s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * An iframe for `src`: `title` names it for screen readers, it may go full screen, and it loads
 * when scrolled to. (clipboard-write lets Copy link work inside it.)
 */
export function embedCode(
  src: string,
  title: string,
  width = EMBED_WIDTH,
  height = EMBED_HEIGHT,
): string {
  return `<iframe src="${escapeAttr(src)}" title="${escapeAttr(title)}" width="${width}" height="${height}" style="border:0;max-width:100%" allow="fullscreen; clipboard-write" loading="lazy"></iframe>`;
}

/** Put `text` on the clipboard; false when the browser refuses (no permission, an insecure page, an iframe without clipboard-write). */
export async function copyText(text: string): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

/** The address of this page with `param` set (`value` '' writes a bare `?param`), keeping nothing else of the query but `keep`. */
export function embedURL(param: string, value: string, keep = ''): string {
  const q = `${keep ? `${keep}&` : ''}${encodeURIComponent(param)}${value ? `=${encodeURIComponent(value)}` : ''}`;
  return `${location.origin}${location.pathname}?${q}`;
}

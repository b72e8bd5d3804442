/** The one DOM helper the widgets share: an element with a class and text (never HTML). */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  cls?: string,
  text?: string,
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** Save what `url` holds (a data or object URL) as a file named `name`: a link, clicked once. */
export function downloadURL(name: string, url: string): void {
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
}

/** Save `text` as a file named `name` (a Blob behind a temporary object URL). */
export function downloadText(name: string, text: string, type: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  downloadURL(name, url);
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

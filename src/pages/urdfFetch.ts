/**
 * A URDF file fetched for a page (the playground's Real robot box, the character page's): from
 * this site, or from another whose server sends CORS (Access-Control-Allow-Origin); an http(s)
 * address only, the text read with a bound on its size. The text is only parsed, never run or
 * inserted as HTML. Each refusal is an Error whose message says why (shown in the page's box).
 */

/** The largest URDF read, in characters (the bundled Panda is 23 k): a bound on a link's work. */
export const MAX_URDF_CHARS = 4 * 1024 * 1024;

/** The address as a URL (relative to `base`), or an Error saying why not. */
export function urlOf(address: string, base: string): URL {
  let url: URL;
  try {
    url = new URL(address, base);
  } catch (e) {
    throw new Error(`“${address.slice(0, 80)}” is not an address`, { cause: e });
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:')
    throw new Error(`“${address.slice(0, 80)}” is not an http(s) address`);
  return url;
}

/** The text, or an Error when it is longer than MAX_URDF_CHARS. */
export function checkSize(name: string, text: string): string {
  if (text.length > MAX_URDF_CHARS)
    throw new Error(`${name} has ${text.length} characters; at most ${MAX_URDF_CHARS} are read`);
  return text;
}

/**
 * The text at `url`, or an Error naming the file and what went wrong (a status, the size; for
 * another site, that its server must allow CORS).
 */
export async function fetchText(url: URL): Promise<string> {
  const other = url.origin !== location.origin;
  const name = other ? url.href : url.pathname;
  let r: Response;
  try {
    r = await fetch(url);
  } catch (e) {
    throw new Error(
      `${name} could not be fetched (${(e as Error).message})${other ? `: a file on another site opens only when its server allows it (CORS: Access-Control-Allow-Origin); check that ${url.origin} sends it, or download the file and open it here` : ''}`,
      { cause: e },
    );
  }
  if (!r.ok) throw new Error(`${name} could not be fetched: ${r.status} ${r.statusText}`);
  return checkSize(name, await r.text());
}

/**
 * A URDF file of this site, fetched for a page (the playground's Real robot box, the character
 * page's): the address checked to be on this site, the text read with a bound on its size. Each
 * refusal is an Error whose message says why (shown in the page's box).
 */

/** The largest URDF read, in characters (the bundled Panda is 23 k): a bound on a link's work. */
export const MAX_URDF_CHARS = 4 * 1024 * 1024;

/** The address as a URL of this site, or an Error saying why not. */
export function sameOriginURL(address: string, base: string): URL {
  let url: URL;
  try {
    url = new URL(address, base);
  } catch (e) {
    throw new Error(`“${address.slice(0, 80)}” is not an address`, { cause: e });
  }
  const here = new URL(base);
  if (url.origin !== here.origin)
    throw new Error(
      `only files on this site are opened (${here.origin}); “${address.slice(0, 80)}” is on ${url.origin}`,
    );
  return url;
}

/** The text at `url`, or an Error naming the path and what went wrong (status, size). */
export async function fetchText(url: URL): Promise<string> {
  let r: Response;
  try {
    r = await fetch(url);
  } catch (e) {
    throw new Error(`${url.pathname} could not be fetched (${(e as Error).message})`, {
      cause: e,
    });
  }
  if (!r.ok) throw new Error(`${url.pathname} could not be fetched: ${r.status} ${r.statusText}`);
  const text = await r.text();
  if (text.length > MAX_URDF_CHARS)
    throw new Error(
      `${url.pathname} has ${text.length} characters; at most ${MAX_URDF_CHARS} are read`,
    );
  return text;
}

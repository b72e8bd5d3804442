/**
 * How this page writes its link, for a live class: a page with a Copy link registers here
 * (setClassLink) the query its Copy link would write, and the class client reads it for a
 * teacher's Snapshot and for Follow me (classClient.ts pageLinkQuery, lead.ts), so that both
 * send the state exactly as Copy link hands it out. A page that registers nothing answers its
 * address. No dependency: the playground's first load carries it (a few bytes).
 */

/** The page's link query as its Copy link writes it, or null when the state cannot be linked. */
export type ClassLink = () => Promise<string | null>;
let classLink: ClassLink | null = null;

export function setClassLink(f: ClassLink): void {
  classLink = f;
}

export function pageLinkSource(): ClassLink | null {
  return classLink;
}

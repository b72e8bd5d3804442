/**
 * "Copy link": the compact link of the page's state (src/model/link.ts writeLink) to the
 * clipboard. A state the reader would not take back whole, or too large for a link, is refused
 * here, at copy time, with the reason and a JSON download of the state instead; a link that
 * would open on the defaults is never handed out. "Embed" copies the same link with `embed`
 * (the playground without its chrome) inside an iframe's HTML, for a slide.
 */
import type { PlaygroundState } from '../../model/urlState.ts';
import { stateDocument, writeLink } from '../../model/link.ts';
import type { Notice } from '../../widgets/notice.ts';
import { downloadText } from '../../widgets/dom.ts';
import { copyText, embedCode } from '../../widgets/embed.ts';

/** The page's own address for a query (no origin or path from anything but location). */
export function pageURL(query: string): string {
  return `${location.origin}${location.pathname}?${query}`;
}

/** The file name of a state download: the chain's name, reduced to safe characters. */
function fileName(state: PlaygroundState, chainName: string): string {
  const base =
    (state.chain !== null ? chainName : state.preset)
      .toLowerCase()
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-|-$/g, '')
      .slice(0, 40) || 'chain';
  return `ik-state-${base}.json`;
}

/** The iframe HTML for a link's query: the same state with `embed` (the playground without its chrome). */
const embedFor = (query: string, chainName: string) =>
  embedCode(pageURL(`${query}&embed`), `Inverse kinematics: ${chainName}`);

/** The iframe HTML of the state, or why it cannot be linked (as Copy link would say). */
export async function embedCodeOf(
  s: PlaygroundState,
  chainName: string,
): Promise<{ ok: true; code: string } | { ok: false; message: string }> {
  const w = await writeLink(s);
  return w.ok ? { ok: true, code: embedFor(w.query, chainName) } : w;
}

/** The query Copy link would write for the state, or null when it would refuse it (the class's Snapshot and Follow me). */
export async function linkQueryOf(s: PlaygroundState): Promise<string | null> {
  const w = await writeLink(s);
  return w.ok ? w.query : null;
}

export function bindCopyLink(
  button: HTMLElement,
  notice: Notice,
  state: () => { state: PlaygroundState; chainName: string },
  kind: 'link' | 'embed' = 'link',
): void {
  button.addEventListener('click', async () => {
    // the state of the moment of the click (the arm may move on while the link is compressed)
    const { state: s, chainName } = state();
    const w = await writeLink(s);
    if (!w.ok) {
      notice.show(
        [w.message],
        [
          {
            label: 'Download the state as JSON',
            run: () => downloadText(fileName(s, chainName), stateDocument(s), 'application/json'),
          },
        ],
      );
      return;
    }
    if (kind === 'embed') {
      const code = embedFor(w.query, chainName);
      notice.show([
        (await copyText(code))
          ? `Embed code copied: paste it into a slide or web page (as HTML) to show this chain live, without the panels. ${code}`
          : `Copy this embed code into a slide or web page (as HTML): ${code}`,
      ]);
      return;
    }
    const link = pageURL(w.query);
    notice.show([
      (await copyText(link))
        ? `Link copied (${link.length} characters): it reproduces this chain, pose, goal, method and safeguards.`
        : `Copy this link: ${link}`,
    ]);
  });
}

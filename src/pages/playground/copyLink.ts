/**
 * "Copy link": the compact link of the page's state (src/model/link.ts writeLink) to the
 * clipboard. A state the reader would not take back whole, or too large for a link, is refused
 * here, at copy time, with the reason and a JSON download of the state instead; a link that
 * would open on the defaults is never handed out.
 */
import type { PlaygroundState } from '../../model/urlState.ts';
import { stateDocument, writeLink } from '../../model/link.ts';
import type { Notice } from '../../widgets/notice.ts';
import { downloadText } from '../../widgets/dom.ts';

/** The page's own address for a query (no origin or path from anything but location). */
export function pageURL(query: string): string {
  return `${location.origin}${location.pathname}?${query}`;
}

/** The file name of a state download: the chain's name, reduced to safe characters. */
function fileName(state: PlaygroundState, chainName: string): string {
  const base = (state.chain !== null ? chainName : state.preset).toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '').slice(0, 40) || 'chain';
  return `ik-state-${base}.json`;
}

export function bindCopyLink(button: HTMLElement, notice: Notice, state: () => { state: PlaygroundState; chainName: string }): void {
  button.addEventListener('click', async () => {
    // the state of the moment of the click (the arm may move on while the link is compressed)
    const { state: s, chainName } = state();
    const w = await writeLink(s);
    if (!w.ok) {
      notice.show([w.message], [{ label: 'Download the state as JSON', run: () => downloadText(fileName(s, chainName), stateDocument(s), 'application/json') }]);
      return;
    }
    const link = pageURL(w.query);
    try {
      await navigator.clipboard.writeText(link);
      notice.show([`Link copied (${link.length} characters): it reproduces this chain, pose, goal, method and safeguards.`]);
    } catch {
      notice.show([`Copy this link: ${link}`]);
    }
  });
}

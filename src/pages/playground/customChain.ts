/**
 * Custom chains: ChainSpec JSON pasted in a box (or from the URL's chain=, or ik.loadChainJSON),
 * all checked by one function, parseCustomChain (src/model/customChain.ts).
 * A bad spec is refused with a message naming the field, and the chain on screen stays.
 * Nothing in the text is ever run: it is parsed as JSON and validated field by field.
 */
import { type Chain, ChainSpecError } from '../../solver/index.ts';
import { chainJSON, parseCustomChain } from '../../model/customChain.ts';
import { el } from '../../widgets/dom.ts';

// the checks live in src/model/customChain.ts: the URL reader applies the very same function
export { MAX_CHAIN_TEXT, chainJSON, parseCustomChain } from '../../model/customChain.ts';

export class CustomChainBox {
  readonly box = el('details', 'custom-chain');
  private readonly area = el('textarea');
  private readonly error = el('p', 'chain-error');

  /**
   * @param load builds the page on the parsed chain
   * @param current the chain on screen, for "Show the current chain"
   */
  constructor(parent: HTMLElement, load: (chain: Chain) => void, current: () => Chain) {
    const summary = el('summary', undefined, 'Custom chain (JSON)');
    this.area.rows = 8;
    this.area.spellcheck = false;
    this.area.setAttribute('aria-label', 'Chain JSON');
    const loadBtn = el('button', undefined, 'Load');
    loadBtn.type = 'button';
    const show = el('button', undefined, 'Show the current chain');
    show.type = 'button';
    this.error.setAttribute('role', 'alert');
    this.box.append(summary, this.area, loadBtn, show, this.error);
    parent.append(this.box);
    loadBtn.addEventListener('click', () => {
      try {
        load(parseCustomChain(this.area.value));
        this.error.textContent = '';
      } catch (e) {
        this.error.textContent =
          e instanceof ChainSpecError
            ? `Not loaded: ${e.message}. The previous chain stays.`
            : `Not loaded: ${(e as Error).message}`;
      }
    });
    show.addEventListener('click', () => {
      this.area.value = chainJSON(current());
    });
  }

  open(): void {
    this.box.open = true;
  }
}

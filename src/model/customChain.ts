/**
 * The one check of a custom chain's text, wherever the text comes from: the playground's
 * "Custom chain (JSON)" box, the URL's chain= (plain or inside a compact z= link) and
 * ik.loadChainJSON. Pure (no DOM), so the URL reader in src/model uses it and unit tests reach it.
 * Nothing in the text is ever run: it is parsed as JSON and validated field by field.
 */
import {
  type Chain,
  ChainSpecError,
  JOINT_PRISMATIC,
  MAX_JOINTS,
  parseChainJSON,
  toChainSpec,
} from '../solver/index.ts';

/**
 * The longest chain text taken, in characters, checked before JSON.parse so that a huge paste or
 * link costs nothing. Room for the largest supported chain: MAX_JOINTS (512) joints pretty-printed
 * as chainJSON writes them (about 200 KB with 17-digit numbers) plus names.
 */
export const MAX_CHAIN_TEXT = 512 * 1024;

/** Parse and check a custom chain; throws a ChainSpecError naming the field. */
export function parseCustomChain(text: string): Chain {
  if (typeof text !== 'string') throw new ChainSpecError('', 'the chain must be JSON text');
  if (text.length > MAX_CHAIN_TEXT) {
    throw new ChainSpecError(
      '',
      `the chain text has ${text.length} characters; at most ${MAX_CHAIN_TEXT} are read (room for ${MAX_JOINTS} joints)`,
    );
  }
  const chain = parseChainJSON(text);
  // (a length scale below 10⁻⁶ is refused by parseChainJSON itself: chain.ts, the supported range)
  if (chain.linkLength === 0 && !chain.types.includes(JOINT_PRISMATIC)) {
    throw new ChainSpecError(
      'joints',
      'give the chain some length: every link offset (origin.xyz) and the tool are zero and no joint is prismatic, so the end effector cannot move',
    );
  }
  // the playground drives one serial chain toward one goal; trees are posed on the character page
  if (chain.isTree) {
    const field = chain.effectors.count !== 1 ? 'effectors' : 'joints';
    throw new ChainSpecError(
      field,
      `describe a tree (a parent other than the joint before, or ${chain.effectors.count} effectors); the playground takes serial chains with one end effector, so give every joint the one before it as parent and use tool (trees are posed on the character page, character.html, which has the tree presets ytree, doubley, humanoid and luxo; it does not load custom trees yet)`,
    );
  }
  return chain;
}

/** The chain as ChainSpec JSON (pretty-printed). */
export function chainJSON(chain: Chain): string {
  return JSON.stringify(toChainSpec(chain.spec), null, 2);
}

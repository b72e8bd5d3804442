/**
 * Regression (issue 12, items 1–2): the chain format now describes trees, but the pages drive
 * one serial chain toward one goal. A tree pasted or linked into the playground must be refused
 * with a ChainSpecError that names the field, before any model is built; a floating root is
 * six ordinary joints, and stays welcome.
 */
import { describe, expect, it } from 'vitest';
import { parseCustomChain } from '../../src/model/customChain.ts';
import { ChainSpecError } from '../../src/solver/chain.ts';
import { IKModel } from '../../src/model/ikModel.ts';

const leg = { axis: [0, 1, 0], origin: { xyz: [0, 0, 0.5] } };

describe('regression: a tree chain in the playground', () => {
  it('two branches (a parent other than the joint before) are refused, naming joints', () => {
    const text = JSON.stringify({
      joints: [leg, { ...leg, parent: 0 }, { ...leg, parent: 0 }],
      effectors: [{ name: 'a', parent: 1, origin: { xyz: [0, 0, 0.3] } }],
    });
    expect(() => parseCustomChain(text)).toThrow(ChainSpecError);
    expect(() => parseCustomChain(text)).toThrow(/^joints describe a tree/);
  });

  it('two effectors on a serial chain are refused, naming effectors', () => {
    const text = JSON.stringify({
      joints: [leg, leg],
      effectors: [
        { name: 'a', parent: 1 },
        { name: 'b', parent: 0 },
      ],
    });
    expect(() => parseCustomChain(text)).toThrow(/^effectors describe a tree \(.*2 effectors\)/);
  });

  it('a serial chain with a floating root is six more joints, and the model drives it', () => {
    const chain = parseCustomChain(
      JSON.stringify({ root: 'floating', joints: [leg, leg], tool: { xyz: [0, 0, 0.3] } }),
    );
    expect(chain.n).toBe(8);
    const m = new IKModel({ chain, chainKey: 'custom', goal: [0.3, 0.2, 1.0], mode: 'step' });
    m.step(50);
    expect(m.state().record.positionError).toBeLessThan(1e-6);
  });
});

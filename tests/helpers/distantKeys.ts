/**
 * The heavy animation of issue 20's frozen link: two keys of a tree preset MAX_GOAL_FRAMES
 * frames apart at 30 fps with 'goals' in-betweens, the second a pose uniform within the limits
 * (mulberry32(9)) whose floating root is also moved and turned. Allocates (set-up).
 */
import { type Animation, addKey, createAnimation } from '../../src/model/animation/animation.ts';
import { MAX_GOAL_FRAMES } from '../../src/model/characterModel.ts';
import {
  type Chain,
  TREE_PRESETS,
  type TreePresetName,
  createChain,
  mulberry32,
  randomPose,
} from '../../src/solver/index.ts';

export function distantKeys(preset: TreePresetName = 'humanoid'): {
  chain: Chain;
  anim: Animation;
  home: number[];
  far: number[];
} {
  const p = TREE_PRESETS[preset]();
  const chain = createChain(p.spec);
  const far = randomPose(new Float64Array(chain.n), mulberry32(9), chain.lower, chain.upper);
  // the far key also moves and turns the floating root
  [1.5, 1, 0.3, 2, 0.5, 0.4].forEach((d, j) => (far[j] = p.home[j] + d));
  let anim = createAnimation(30);
  anim = addKey(anim, 0, p.home, 'goals');
  anim = addKey(anim, MAX_GOAL_FRAMES / 30, far, 'goals');
  return { chain, anim, home: p.home, far: Array.from(far) };
}

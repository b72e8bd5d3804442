/**
 * The one preset registry: every preset by its key, the serial chains (presets.ts: planar2 …
 * puma6, snake-N) and the trees (treePresets.ts: the Y trees, the humanoid, luxo). A serial chain
 * is a tree with one effector, so every page that runs several goals opens both kinds; a page
 * that runs one goal on a serial chain (the playground, the lessons) reads the serial keys
 * (parsePresetKey) and says where a tree opens.
 */
import {
  FIXED_PRESETS,
  type Preset,
  type PresetKey,
  SNAKE_DEFAULT_LINKS,
  SNAKE_MAX_LINKS,
  SNAKE_MIN_LINKS,
  parsePresetKey,
  presetByKey,
} from './presets.ts';
import { TREE_PRESETS, TREE_PRESET_NAMES, type TreePresetName } from './treePresets.ts';

/** A key of any preset: a serial chain's (PresetKey) or a tree's (TreePresetName). */
export type AnyPresetKey = PresetKey | TreePresetName;

/** The keys a page lists: the trees first, then the serial chains and the default snake (snake-N besides). */
export const ALL_PRESET_KEYS: readonly AnyPresetKey[] = Object.freeze([
  ...TREE_PRESET_NAMES,
  ...FIXED_PRESETS,
  `snake-${SNAKE_DEFAULT_LINKS}` as const,
]);

/** Whether a key names a tree (several effectors). */
export function isTreePresetKey(key: string): key is TreePresetName {
  return (TREE_PRESET_NAMES as string[]).includes(key);
}

/** The key of a preset text, or null: a tree's name, or a serial key (parsePresetKey). */
export function parseAnyPresetKey(text: string): AnyPresetKey | null {
  return isTreePresetKey(text) ? text : parsePresetKey(text);
}

/** What a key may be, for messages. */
export const ANY_PRESET_KEY_HELP = `one of ${[...TREE_PRESET_NAMES, ...FIXED_PRESETS].join(', ')}, or snake-N with N from ${SNAKE_MIN_LINKS} to ${SNAKE_MAX_LINKS}`;

/** The preset of any key; throws a RangeError saying what keys there are. */
export function anyPresetByKey(key: string): Preset {
  if (isTreePresetKey(key)) return TREE_PRESETS[key]();
  if (parsePresetKey(key) === null)
    throw new RangeError(`unknown preset "${key}": ${ANY_PRESET_KEY_HELP}`);
  return presetByKey(key);
}

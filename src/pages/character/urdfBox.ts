/**
 * A real robot on the character page, from a URDF file (this site's, or another's that sends CORS):
 * `?urdf=<address>&tips=<link>,<link>,…&base=fixed|floating`, or the panel's "Real robot (URDF)"
 * box (the bundled Solo 12 quadruped, or an address, its tips and its base). Loaded on demand
 * (the page opens on a preset): main.ts imports this when the link has urdf= or the box is
 * opened, so the URDF reader is a chunk of its own.
 *
 * The file is read by chainFromURDF with `tips` (src/robots/character.ts): a tree with one
 * effector per tip link, every tip a goal of the page's one model and solver, and every panel
 * (J, σ, κ, the filter factors) reading it as it reads a preset. Without tips, the leaf links a
 * chain can end on (a quadruped's four feet). The base is fixed (the root link where the file
 * puts it) or floating (the solver's six free root joints; the bundled quadruped's default): see
 * character.ts. A bad address, a URDF error (its element and line) or an unknown tip shows its
 * error in the box, and the character on screen stays.
 */
import type { CustomCharacter } from '../../model/characterModel.ts';
import { bundledAt, urdfCharacter, URDF_BASES, type URDFBase } from '../../robots/character.ts';
import { fetchText, urlOf } from '../urdfFetch.ts';

/** What a link to the character shown says: the file, its tips and its base. */
export interface URDFLinkParams {
  readonly address: string;
  readonly tips: readonly string[];
  readonly base: URDFBase;
}

/** Show a character (main.ts: keys saved and restored, the select and the scene made again). */
export type LoadCharacter = (
  custom: CustomCharacter,
  link: URDFLinkParams,
  restoreKeys: boolean,
) => void;

const byId = <T extends HTMLElement>(root: HTMLElement, id: string) =>
  root.querySelector<T>(`#${id}`)!;

/** The tips of a comma-separated list (spaces around names dropped); empty: the default. */
export function parseTips(text: string): string[] | undefined {
  const tips = text
    .split(',')
    .map((t) => t.trim())
    .filter((t) => t.length > 0);
  return tips.length ? tips : undefined;
}

export class URDFBox {
  private readonly status: HTMLElement;
  private readonly error: HTMLElement;
  private readonly url: HTMLInputElement;
  private readonly tips: HTMLInputElement;
  private readonly base: HTMLSelectElement;
  private readonly bundled: HTMLSelectElement;

  constructor(
    private readonly box: HTMLDetailsElement,
    private readonly load: LoadCharacter,
  ) {
    this.status = byId(box, 'urdf-status');
    this.error = byId(box, 'urdf-error');
    this.url = byId<HTMLInputElement>(box, 'urdf-url');
    this.tips = byId<HTMLInputElement>(box, 'urdf-tips');
    this.base = byId<HTMLSelectElement>(box, 'urdf-base');
    this.bundled = byId<HTMLSelectElement>(box, 'urdf-bundled');
  }

  /** The box's Open by the bundled list: the robot chosen there (its tips, base, home pose). */
  openBundled(): Promise<boolean> {
    return this.open(this.bundled.value);
  }

  /** The box's Open by the fields: the address, the tips (comma-separated) and the base. */
  openFields(): Promise<boolean> {
    return this.open(
      this.url.value.trim(),
      parseTips(this.tips.value),
      this.base.value as URDFBase,
    );
  }

  /** The link's robot: `urdf=` with its `tips=` (comma-separated) and `base=`. */
  openLink(q: URLSearchParams, restoreKeys: boolean): Promise<boolean> {
    const tips = q.get('tips');
    return this.open(
      q.get('urdf') ?? '',
      tips === null ? undefined : parseTips(tips),
      (q.get('base') ?? undefined) as URDFBase | undefined,
      restoreKeys,
    );
  }

  /**
   * Fetch the file at `address` (this site only) and show it with `tips` (default: the bundled
   * robot's, or the leaf links) on `base` (default: the bundled robot's, or fixed); the keys this
   * browser kept for it are restored unless `restoreKeys` is false (a link's keys come instead).
   */
  async open(
    address: string,
    tips?: readonly string[],
    base?: URDFBase,
    restoreKeys = true,
  ): Promise<boolean> {
    this.box.dataset.busy = 'true';
    try {
      if (base !== undefined && !URDF_BASES.includes(base))
        throw new Error(`base must be fixed or floating (got “${String(base).slice(0, 40)}”)`);
      const text = await fetchText(urlOf(address, location.href));
      const bundled = bundledAt(address);
      const b = base ?? bundled?.base ?? 'fixed';
      const t = tips ?? bundled?.tips;
      const c = urdfCharacter(text, { tips: t, base: b, home: bundled?.home });
      this.load(c.custom, { address, tips: c.tips, base: b }, restoreKeys);
      this.url.value = address;
      this.tips.value = c.tips.join(', ');
      this.base.value = b;
      const chain = c.custom.chain;
      this.status.textContent =
        `${c.robotName}: ${chain.jointCount} joints${b === 'floating' ? ' (6 of them the floating base)' : ''}${chain.coupled ? `, ${chain.jointCount - chain.n} of them following another (mimic): ${chain.n} coordinates` : ''}, ` +
        `${c.tips.length} goals (${c.tips.join(', ')}), read from ${address}. ` +
        `Links drawn as tubes between the joint origins (no meshes).`;
      this.error.textContent = '';
      this.box.open = true;
      return true;
    } catch (e) {
      this.box.open = true;
      this.error.textContent = `Not opened: ${(e as Error).message}. The character on screen stays.`;
      return false;
    } finally {
      delete this.box.dataset.busy;
    }
  }
}

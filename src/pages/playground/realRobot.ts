/**
 * A real robot in the playground, from a URDF file on this site: `?urdf=<address>&tip=<link>`, or
 * the panel's "Real robot (URDF)" box (a bundled robot, or an address). Loaded on demand (the
 * page opens on a preset): app.ts imports this when the link has urdf= or the box is opened.
 *
 * The file is read by chainFromURDF (src/robots), the movable joints from the root link to the
 * tip, and opened as a custom chain: every panel (J, σ, κ, the filter factors) reads it as it
 * reads a preset. No meshes: the scene draws its links as it draws every chain, tubes between the
 * joint origins with the joints as short cylinders. URDF is Z-up, as the scene is (its camera's
 * up is +z), so the robot stands as in ROS tools with no turn.
 * A bad address or file shows its error in the box (URDFError: the element and the line), and
 * the chain on screen stays.
 */
import { chainFromURDF, defaultTip, parseURDF, usableTips } from '../../robots/index.ts';
import { type Chain, createChain } from '../../solver/index.ts';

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

async function fetchText(url: URL): Promise<string> {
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

const byId = <T extends HTMLElement>(root: HTMLElement, id: string) =>
  root.querySelector<T>(`#${id}`)!;

/** The box's controls, wired: Open (bundled), Open (address), the tip list, and what it shows. */
export class RealRobotBox {
  private text = '';
  /** The tip of the chain on screen (of the last robot opened here). */
  private shownTip = '';
  private address = '';
  private readonly status: HTMLElement;
  private readonly error: HTMLElement;
  private readonly tip: HTMLSelectElement;

  constructor(
    private readonly box: HTMLDetailsElement,
    private readonly load: (chain: Chain) => void,
  ) {
    this.status = byId(box, 'urdf-status');
    this.error = byId(box, 'urdf-error');
    this.tip = byId<HTMLSelectElement>(box, 'urdf-tip');
    const bundled = byId<HTMLSelectElement>(box, 'urdf-bundled');
    const input = byId<HTMLInputElement>(box, 'urdf-url');
    byId(box, 'urdf-open-bundled').addEventListener('click', () => {
      const o = bundled.selectedOptions[0];
      if (o) void this.open(o.value, o.dataset.tip);
    });
    byId(box, 'urdf-open').addEventListener('click', () => void this.open(input.value.trim()));
    this.tip.addEventListener('change', () => this.show(this.tip.value));
  }

  /** Fetch the file at `address` (this site only) and open it with `tip` (default: chainFromURDF's). */
  async open(address: string, tip?: string): Promise<boolean> {
    this.box.dataset.busy = 'true';
    try {
      const text = await fetchText(sameOriginURL(address, location.href));
      return this.showText(text, address, tip);
    } catch (e) {
      return this.fail(e);
    } finally {
      delete this.box.dataset.busy;
    }
  }

  /** The file already read, with another tip; on a failure the list shows the tip on screen again. */
  private show(tip: string): boolean {
    const ok = this.showText(this.text, this.address, tip);
    if (!ok) this.tip.value = this.shownTip;
    return ok;
  }

  private showText(text: string, address: string, tip: string | undefined): boolean {
    try {
      const robot = parseURDF(text);
      const end = tip ?? defaultTip(robot, robot.root);
      const chain = createChain(chainFromURDF(text, { tip: end }));
      this.load(chain);
      [this.text, this.address, this.shownTip] = [text, address, end];
      this.tip.replaceChildren(
        ...usableTips(robot).map((n) => {
          const o = document.createElement('option');
          o.value = o.textContent = n;
          o.selected = n === end;
          return o;
        }),
      );
      this.tip.disabled = false;
      const names = chain.jointNames;
      this.status.textContent =
        `${robot.name}: ${chain.n} joints (${names[0]} … ${names[names.length - 1]}) from the root link ` +
        `${robot.root} to the tip ${end}, read from ${address}. Links drawn as tubes between the joint origins (no meshes).`;
      this.error.textContent = '';
      // the robot's name, its tip and the tip list in view (a link opens the box closed)
      this.box.open = true;
      return true;
    } catch (e) {
      return this.fail(e);
    }
  }

  private fail(e: unknown): false {
    this.box.open = true;
    this.error.textContent = `Not opened: ${(e as Error).message}. The chain on screen stays.`;
    return false;
  }
}

/**
 * Wire the box, and open the link's `urdf=` (with its `tip=`) when it has one.
 * Returns the box (the console API and tests may call open()).
 */
export function initRealRobot(
  box: HTMLDetailsElement,
  load: (chain: Chain) => void,
  search: string,
): RealRobotBox {
  const b = new RealRobotBox(box, load);
  const q = new URLSearchParams(search);
  const address = q.get('urdf');
  if (address !== null) void b.open(address, q.get('tip') ?? undefined);
  return b;
}

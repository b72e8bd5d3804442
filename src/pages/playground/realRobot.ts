/**
 * A real robot in the playground, from a URDF file: `?urdf=<address>&tip=<link>`, the panel's
 * "Real robot (URDF)" box (a bundled robot, an address, Open URDF…), or a drop on the scene of a
 * .urdf file or of a folder (the URDF and its meshes). Loaded on demand (the page opens on a
 * preset): app.ts imports this when the link has urdf=, the box is opened or a file is dropped.
 *
 * The file is read by chainFromURDF (src/robots), the movable joints from the root link to the
 * tip, and opened as a custom chain: every panel (J, σ, κ, the filter factors) reads it as it
 * reads a preset. Its visuals (readVisuals) are drawn on the links' frames by
 * scene/robotVisuals.ts (a chunk of its own, with each mesh format's loader in another), and when
 * a mesh is missing or fails the links are drawn as capsules between the joint origins, the box
 * saying so. URDF is Z-up, as the scene is (its camera's up is +z): no turn.
 * An address of another site opens when that server allows it (CORS): the text is only parsed,
 * never run or inserted as HTML. A bad address or file shows its error in the box (URDFError:
 * the element and the line), and the chain on screen stays.
 */
import {
  chainFromURDF,
  defaultTip,
  linkAttachments,
  meshFormat,
  parseURDF,
  readVisuals,
  resolveMesh,
  usableTips,
  type URDFVisual,
} from '../../robots/index.ts';
import { type Chain, createChain } from '../../solver/index.ts';
import type { SceneExtra } from './view.ts';
import type { MeshRequest, RobotVisuals, VisualsOutcome } from '../../scene/robotVisuals.ts';
// the fetch of a URDF (this site's, or another's that sends CORS), shared with the character page
import { checkSize, fetchText, urlOf } from '../urdfFetch.ts';

/** A dropped or chosen file's path (a folder's files keep theirs), '/'-separated. */
export interface OpenedFile {
  readonly path: string;
  readonly file: File;
}

/** Where a URDF came from: an address, or files at hand (its meshes among them, or not). */
type Source =
  | { readonly kind: 'url'; readonly url: URL }
  | { readonly kind: 'files'; readonly path: string; readonly files: ReadonlyMap<string, File> };

/** The base of the addresses a dropped folder's files get (read from the files, never fetched). */
const DROPPED = 'https://dropped.invalid/';

/** The scene, as far as the box needs it: the chain's visuals shown beside its arm. */
export interface RobotScene {
  setExtra(e: SceneExtra | null): void;
  invalidate(): void;
}

const byId = <T extends HTMLElement>(root: HTMLElement, id: string) =>
  root.querySelector<T>(`#${id}`)!;

/** Files of a drop: each entry walked (a folder's files with their paths), read in parallel. */
export async function droppedFiles(entries: readonly FileSystemEntry[]): Promise<OpenedFile[]> {
  const out: OpenedFile[] = [];
  const walk = async (e: FileSystemEntry): Promise<void> => {
    if (e.isFile) {
      const file = await new Promise<File>((ok, fail) => (e as FileSystemFileEntry).file(ok, fail));
      out.push({ path: e.fullPath.replace(/^\/+/, ''), file });
    } else if (e.isDirectory) {
      const reader = (e as FileSystemDirectoryEntry).createReader();
      // readEntries gives a folder's entries in batches, until an empty one
      for (;;) {
        const batch = await new Promise<FileSystemEntry[]>((ok, fail) =>
          reader.readEntries(ok, fail),
        );
        if (batch.length === 0) break;
        await Promise.all(batch.map(walk));
      }
    }
  };
  await Promise.all(entries.map(walk));
  return out;
}

/** The box's controls, wired: Open (bundled), Open (address), Open URDF…, the tip list, and what it shows. */
export class RealRobotBox {
  private text = '';
  /** The tip of the chain on screen (of the last robot opened here). */
  private shownTip = '';
  private address = '';
  private source: Source | null = null;
  /** Counts the robots shown: a mesh that loads for one shown before is not drawn. */
  private generation = 0;
  private visuals: RobotVisuals | null = null;
  private readonly status: HTMLElement;
  private readonly meshes: HTMLElement;
  private readonly error: HTMLElement;
  private readonly tip: HTMLSelectElement;

  constructor(
    private readonly box: HTMLDetailsElement,
    private readonly load: (chain: Chain) => void,
    private readonly scene: RobotScene | null = null,
  ) {
    this.status = byId(box, 'urdf-status');
    this.meshes = byId(box, 'urdf-meshes');
    this.error = byId(box, 'urdf-error');
    this.tip = byId<HTMLSelectElement>(box, 'urdf-tip');
    const bundled = byId<HTMLSelectElement>(box, 'urdf-bundled');
    const input = byId<HTMLInputElement>(box, 'urdf-url');
    const file = byId<HTMLInputElement>(box, 'urdf-file');
    byId(box, 'urdf-open-bundled').addEventListener('click', () => {
      const o = bundled.selectedOptions[0];
      if (o) void this.open(o.value, o.dataset.tip);
    });
    byId(box, 'urdf-open').addEventListener('click', () => void this.open(input.value.trim()));
    const chosen = () => {
      const list = [...(file.files ?? [])];
      if (list.length > 0)
        void this.openFiles(list.map((f) => ({ path: f.webkitRelativePath || f.name, file: f })));
      file.value = '';
    };
    file.addEventListener('change', chosen);
    // files chosen while this code was still loading (the box opened, Open URDF… used at once)
    chosen();
    this.tip.addEventListener('change', () => this.show(this.tip.value));
  }

  /** Fetch the file at `address` and open it with `tip` (default: chainFromURDF's). */
  async open(address: string, tip?: string): Promise<boolean> {
    this.box.dataset.busy = 'true';
    try {
      const url = urlOf(address, location.href);
      const text = await fetchText(url);
      return this.showText(text, address, tip, { kind: 'url', url });
    } catch (e) {
      return this.fail(e);
    } finally {
      delete this.box.dataset.busy;
    }
  }

  /**
   * Open a URDF among `files` (a drop, or Open URDF…): the one .urdf file (the first by path when
   * there are several, which the box says), its meshes looked up among the others.
   */
  async openFiles(files: readonly OpenedFile[]): Promise<boolean> {
    this.box.dataset.busy = 'true';
    try {
      const urdfs = files
        .filter((f) => /\.urdf$/i.test(f.path))
        .sort((a, b) => a.path.localeCompare(b.path));
      if (urdfs.length === 0)
        throw new Error(
          `no .urdf file among the ${files.length} opened (${files
            .slice(0, 3)
            .map((f) => f.path)
            .join(', ')}${files.length > 3 ? ', …' : ''})`,
        );
      const u = urdfs[0];
      const text = checkSize(u.path, await u.file.text());
      const map = new Map(files.map((f) => [f.path, f.file]));
      const ok = this.showText(text, u.path, undefined, {
        kind: 'files',
        path: u.path,
        files: map,
      });
      if (ok && urdfs.length > 1)
        this.status.textContent += ` (${urdfs.length} .urdf files were opened; this is the first by name.)`;
      return ok;
    } catch (e) {
      return this.fail(e);
    } finally {
      delete this.box.dataset.busy;
    }
  }

  /** The file already read, with another tip; on a failure the list shows the tip on screen again. */
  private show(tip: string): boolean {
    const ok = this.showText(this.text, this.address, tip, this.source!);
    if (!ok) this.tip.value = this.shownTip;
    return ok;
  }

  private showText(
    text: string,
    address: string,
    tip: string | undefined,
    source: Source,
  ): boolean {
    try {
      const robot = parseURDF(text);
      const end = tip ?? defaultTip(robot, robot.root);
      const chain = createChain(chainFromURDF(text, { tip: end }));
      // a bad <visual> is refused before the chain changes, as a bad joint is
      const visuals = readVisuals(text);
      this.load(chain);
      [this.text, this.address, this.shownTip, this.source] = [text, address, end, source];
      this.tip.replaceChildren(
        ...usableTips(robot).map((n) => {
          const o = document.createElement('option');
          o.value = o.textContent = n;
          o.selected = n === end;
          return o;
        }),
      );
      this.tip.disabled = false;
      const names = chain.frameNames;
      // with mimic joints: how many follow a leader, so that the count of sliders adds up
      const coupled = chain.coupled
        ? `, ${chain.jointCount - chain.n} of them following another (mimic): ${chain.n} coordinates`
        : '';
      this.status.textContent =
        `${robot.name}: ${chain.jointCount} joints (${names[0]} … ${names[names.length - 1]}${coupled}) from the root link ` +
        `${robot.root} to the tip ${end}, read from ${address}.`;
      this.error.textContent = '';
      this.showVisuals(chain, visuals, linkAttachments(robot, chain.frameNames), source);
      // the robot's name, its tip and the tip list in view (a link opens the box closed)
      this.box.open = true;
      return true;
    } catch (e) {
      // the file's name in front of the line and element
      return this.fail(e, address);
    }
  }

  /** Where a visual's mesh is: addresses to try, or why it cannot be found. */
  private request(v: URDFVisual, source: Source): MeshRequest | { reason: string } {
    if (v.geometry.kind !== 'mesh') return { reason: 'not a mesh' };
    const filename = v.geometry.filename;
    const format = meshFormat(filename);
    if (!format)
      return { reason: 'a format not read here (STL, COLLADA .dae, glTF/GLB and OBJ are)' };
    const r =
      source.kind === 'url'
        ? resolveMesh(filename, { address: source.url.href })
        : resolveMesh(filename, { path: source.path, files: [...source.files.keys()] });
    if (r.kind === 'missing') return { reason: r.reason };
    if (r.kind === 'url') return { filename, format, urls: r.urls };
    return {
      filename,
      format,
      urls: [DROPPED + r.path.split('/').map(encodeURIComponent).join('/')],
    };
  }

  /** A file's bytes: a dropped folder's own, or fetched. */
  private bytesOf(url: string, fetchBytes: (url: string) => Promise<ArrayBuffer>) {
    const src = this.source;
    if (!url.startsWith(DROPPED)) return fetchBytes(url);
    const path = decodeURIComponent(url.slice(DROPPED.length));
    const file = src?.kind === 'files' ? src.files.get(path) : undefined;
    if (!file) return Promise.reject(new Error(`no file ${path} among the files opened`));
    return file.arrayBuffer();
  }

  /** Draw the chain's visuals (loading the scene's part first), and say how they came out. */
  private showVisuals(
    chain: Chain,
    visuals: readonly URDFVisual[],
    attachments: ReturnType<typeof linkAttachments>,
    source: Source,
  ): void {
    const scene = this.scene;
    if (!scene) return;
    const gen = ++this.generation;
    this.visuals?.dispose();
    this.visuals = null;
    scene.setExtra(null);
    const count = visuals.filter((v) => v.geometry.kind === 'mesh').length;
    this.meshes.textContent = count > 0 ? `Loading ${count} meshes…` : '';
    this.box.dataset.meshes = 'loading';
    void import('../../scene/robotVisuals.ts').then(
      async ({ RobotVisuals, fetchBytes }) => {
        if (gen !== this.generation) return;
        const rv = new RobotVisuals(
          chain,
          visuals,
          attachments,
          (v) => this.request(v, source),
          () => scene.invalidate(),
          undefined,
          (url) => this.bytesOf(url, fetchBytes),
        );
        this.visuals = rv;
        scene.setExtra(rv);
        const outcome = await rv.ready;
        if (gen !== this.generation) return;
        this.meshes.textContent = meshWords(outcome, count);
        this.box.dataset.meshes = outcome.capsules ? 'capsules' : 'drawn';
      },
      (e: unknown) => {
        if (gen !== this.generation) return;
        this.meshes.textContent = `The mesh drawing could not be loaded (${String(e)}): links drawn as tubes.`;
        this.box.dataset.meshes = 'failed';
      },
    );
  }

  private fail(e: unknown, file?: string): false {
    this.box.open = true;
    this.error.textContent = `Not opened: ${file ? `${file}, ` : ''}${(e as Error).message}. The chain on screen stays.`;
    return false;
  }
}

/** What the box says of the visuals: how many meshes were drawn, or why capsules. */
export function meshWords(o: VisualsOutcome, meshCount: number): string {
  if (!o.capsules)
    return `Drawn with its ${o.meshes} mesh${o.meshes === 1 ? '' : 'es'}${o.primitives ? ` and ${o.primitives} primitive shapes` : ''} from the URDF's <visual> elements.`;
  if (meshCount === 0 && o.primitives === 0)
    return 'The URDF has no <visual> elements: links drawn as capsules between the joint origins.';
  const first = o.failed[0];
  return (
    `Meshes not found (${o.failed.length} of ${meshCount}; ${first.filename}: ${first.reason}${o.failed.length > 1 ? '; …' : ''}): ` +
    'links drawn as capsules between the joint origins.'
  );
}

/**
 * Wire the box, and open the link's `urdf=` (with its `tip=`) when it has one.
 * Returns the box (the console API and tests may call open()).
 */
export function initRealRobot(
  box: HTMLDetailsElement,
  load: (chain: Chain) => void,
  search: string,
  scene: RobotScene | null = null,
): RealRobotBox {
  const b = new RealRobotBox(box, load, scene);
  const q = new URLSearchParams(search);
  const address = q.get('urdf');
  if (address !== null) void b.open(address, q.get('tip') ?? undefined);
  return b;
}

/**
 * glTF in Node, for tests only: a minimal FileReader (GLTFExporter's binary path reads its Blob
 * with one; Node 20 has Blob but no FileReader), GLTFLoader.parse as a promise, and a reader of a
 * .glb's JSON chunk that does not use three.js (the file as written, names unsanitized).
 */
import { GLTFLoader, type GLTF } from 'three/addons/loaders/GLTFLoader.js';

type Handler = ((this: unknown, ev: unknown) => void) | null;

/** The parts of FileReader that GLTFExporter uses: readAsArrayBuffer, readAsDataURL, result, onload/onloadend/onerror. */
class NodeFileReader {
  result: ArrayBuffer | string | null = null;
  error: unknown = null;
  readyState = 0;
  onload: Handler = null;
  onloadend: Handler = null;
  onerror: Handler = null;

  readAsArrayBuffer(blob: Blob): void {
    this.read(blob.arrayBuffer());
  }

  readAsDataURL(blob: Blob): void {
    this.read(
      blob
        .arrayBuffer()
        .then(
          (b) =>
            `data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(b).toString('base64')}`,
        ),
    );
  }

  private read(p: Promise<ArrayBuffer | string>): void {
    this.readyState = 1;
    p.then(
      (r) => {
        this.result = r;
        this.readyState = 2;
        this.onload?.call(this, { target: this });
        this.onloadend?.call(this, { target: this });
      },
      (e: unknown) => {
        this.error = e;
        this.readyState = 2;
        this.onerror?.call(this, { target: this });
        this.onloadend?.call(this, { target: this });
      },
    );
  }
}

/** Install NodeFileReader as globalThis.FileReader when there is none. Returns whether it did. */
export function installGLTFNodeGlobals(): boolean {
  const g = globalThis as { FileReader?: unknown };
  if (typeof g.FileReader !== 'undefined') return false;
  g.FileReader = NodeFileReader;
  return true;
}

/** GLTFLoader.parse of a .glb, as a promise. */
export function parseGLB(glb: ArrayBuffer): Promise<GLTF> {
  return new Promise((resolve, reject) => new GLTFLoader().parse(glb, '', resolve, reject));
}

/** The glTF JSON of the fields the tests read. */
export interface GLTFJson {
  asset: { version: string };
  nodes: {
    name?: string;
    children?: number[];
    translation?: number[];
    rotation?: number[];
    scale?: number[];
    matrix?: number[];
    mesh?: number;
    skin?: number;
  }[];
  skins?: { joints: number[]; inverseBindMatrices?: number }[];
  accessors: {
    count: number;
    type: string;
    componentType: number;
    min?: number[];
    max?: number[];
  }[];
  animations?: {
    name?: string;
    channels: { sampler: number; target: { node: number; path: string } }[];
    samplers: { input: number; output: number; interpolation?: string }[];
  }[];
  meshes?: {
    primitives: { attributes: Record<string, number>; indices?: number; material?: number }[];
  }[];
  [key: string]: unknown;
}

/** The JSON chunk of a .glb, read by hand from the GLB header (magic 'glTF', version 2, chunk 0 'JSON'). */
export function glbJSON(glb: ArrayBuffer): GLTFJson {
  const view = new DataView(glb);
  if (view.getUint32(0, true) !== 0x46546c67)
    throw new Error('not a .glb: the magic is not "glTF"');
  if (view.getUint32(4, true) !== 2)
    throw new Error(`not glTF 2: version ${view.getUint32(4, true)}`);
  if (view.getUint32(8, true) !== glb.byteLength)
    throw new Error(
      `the header's length ${view.getUint32(8, true)} is not the file's ${glb.byteLength}`,
    );
  const length = view.getUint32(12, true);
  if (view.getUint32(16, true) !== 0x4e4f534a) throw new Error('chunk 0 is not JSON');
  return JSON.parse(new TextDecoder().decode(new Uint8Array(glb, 20, length))) as GLTFJson;
}

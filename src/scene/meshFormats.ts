/**
 * Small readers of the mesh files URDFs point at: STL (binary and ASCII), Wavefront OBJ, glTF 2.0
 * (.gltf with its buffers, or .glb) and COLLADA (.dae, its triangles and polygons). Why not three's loaders: they pull dozens of
 * three.js classes (the animation system, textures, lights, cameras) into the shared three chunk
 * that every page loads first, 7.6 KB gzipped past the playground's budget; these readers use
 * only the geometry and material classes the scene already has, and load with the URDF reader.
 *
 * What they read: triangles (a polygon fanned), positions, normals (else the faces are shaded
 * flat), glTF's vertex colours and base colour factor, its node hierarchy (TRS or matrix). Not
 * read: textures, skins, morph targets, animations, lines and points (glTF modes other than 4,
 * which are refused by name), Draco or meshopt compression (refused by name). COLLADA (.dae):
 * see readDAE.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  Group,
  Matrix4,
  Mesh,
  MeshStandardMaterial,
  Quaternion,
  Vector3,
  type Object3D,
} from 'three';
import type { MeshFormat } from '../robots/index.ts';

/** Fetches a file by address (a dropped file's resources mapped to its folder's files). */
export type FetchBytes = (url: string) => Promise<ArrayBuffer>;

/** A mesh's colour when the file gives none. */
export const DEFAULT_MESH_COLOR = 0xb8bcc4;

function meshOf(positions: Float32Array, normals: Float32Array | null, color?: Color): Mesh {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(positions, 3));
  if (normals) g.setAttribute('normal', new BufferAttribute(normals, 3));
  return new Mesh(
    g,
    new MeshStandardMaterial({
      color: color ?? DEFAULT_MESH_COLOR,
      roughness: 0.6,
      flatShading: !normals,
    }),
  );
}

/** STL: binary (80-byte header, count, 50 bytes a triangle) or ASCII (`solid … facet … vertex`). */
export function readSTL(data: ArrayBuffer): Mesh {
  const view = new DataView(data);
  const count = data.byteLength >= 84 ? view.getUint32(80, true) : -1;
  if (count >= 0 && 84 + 50 * count === data.byteLength) {
    // each triangle: its normal (12 bytes, not used: the faces are shaded flat), three vertices
    const p = new Float32Array(9 * count);
    for (let t = 0; t < count; t++)
      for (let k = 0; k < 9; k++) p[9 * t + k] = view.getFloat32(84 + 50 * t + 12 + 4 * k, true);
    return meshOf(p, null);
  }
  const text = new TextDecoder().decode(data);
  if (!/^\s*solid/.test(text))
    throw new Error(
      `not an STL file (${data.byteLength} bytes: neither 84 + 50 × its triangle count nor ASCII "solid …")`,
    );
  const v: number[] = [];
  for (const m of text.matchAll(/vertex\s+(\S+)\s+(\S+)\s+(\S+)/g))
    v.push(Number(m[1]), Number(m[2]), Number(m[3]));
  if (v.length === 0 || v.length % 9 !== 0 || v.some((x) => !Number.isFinite(x)))
    throw new Error('an ASCII STL file without whole triangles of numbers');
  return meshOf(Float32Array.from(v), null);
}

/** OBJ: `v x y z` and `f a b c …` (a/b/c forms, negative indices), polygons fanned. */
export function readOBJ(text: string): Mesh {
  const v: number[] = [],
    out: number[] = [];
  const lines = text.split(/\r?\n/);
  lines.forEach((line, i) => {
    const w = line.trim().split(/\s+/);
    if (w[0] === 'v') v.push(Number(w[1]), Number(w[2]), Number(w[3]));
    else if (w[0] === 'f') {
      const idx = w.slice(1).map((s) => {
        const k = parseInt(s, 10);
        const at = k < 0 ? v.length / 3 + k : k - 1;
        if (!(at >= 0 && at < v.length / 3))
          throw new Error(`line ${i + 1}: face vertex ${s} is no vertex of the file`);
        return at;
      });
      for (let k = 1; k + 1 < idx.length; k++)
        for (const a of [idx[0], idx[k], idx[k + 1]])
          out.push(v[3 * a], v[3 * a + 1], v[3 * a + 2]);
    }
  });
  if (out.length === 0) throw new Error('an OBJ file without faces');
  return meshOf(Float32Array.from(out), null);
}

type Json = Record<string, unknown> & {
  asset?: { version?: string };
  extensionsRequired?: string[];
  scene?: number;
  scenes?: { nodes?: number[] }[];
  nodes?: {
    mesh?: number;
    children?: number[];
    matrix?: number[];
    translation?: number[];
    rotation?: number[];
    scale?: number[];
  }[];
  meshes?: {
    primitives: {
      attributes: Record<string, number>;
      indices?: number;
      material?: number;
      mode?: number;
    }[];
  }[];
  materials?: { pbrMetallicRoughness?: { baseColorFactor?: number[] } }[];
  accessors?: {
    bufferView?: number;
    byteOffset?: number;
    componentType: number;
    normalized?: boolean;
    count: number;
    type: string;
  }[];
  bufferViews?: { buffer: number; byteOffset?: number; byteLength: number; byteStride?: number }[];
  buffers?: { uri?: string; byteLength: number }[];
};

const COMPONENTS: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };
/** componentType → bytes, and the largest value of a normalized integer type. */
const TYPES: Record<number, { bytes: number; max: number }> = {
  5120: { bytes: 1, max: 127 },
  5121: { bytes: 1, max: 255 },
  5122: { bytes: 2, max: 32767 },
  5123: { bytes: 2, max: 65535 },
  5125: { bytes: 4, max: 1 },
  5126: { bytes: 4, max: 1 },
};
const GLB_MAGIC = 0x46546c67,
  GLB_JSON = 0x4e4f534a,
  GLB_BIN = 0x004e4942;

/** glTF 2.0, .gltf (JSON, its buffers fetched relative to it) or .glb (binary container). */
export async function readGLTF(data: ArrayBuffer, url: string, fetchBytes: FetchBytes) {
  const view = new DataView(data);
  let json: Json,
    glbBin: ArrayBuffer | null = null;
  if (data.byteLength >= 12 && view.getUint32(0, true) === GLB_MAGIC) {
    let off = 12;
    json = {};
    while (off + 8 <= data.byteLength) {
      const len = view.getUint32(off, true),
        type = view.getUint32(off + 4, true);
      const body = data.slice(off + 8, off + 8 + len);
      if (type === GLB_JSON) json = JSON.parse(new TextDecoder().decode(body)) as Json;
      else if (type === GLB_BIN) glbBin = body;
      off += 8 + len;
    }
  } else {
    try {
      json = JSON.parse(new TextDecoder().decode(data)) as Json;
    } catch (e) {
      throw new Error(`not glTF: ${(e as Error).message}`, { cause: e });
    }
  }
  if (!json.asset?.version?.startsWith('2'))
    throw new Error(`not glTF 2.0 (asset.version ${JSON.stringify(json.asset?.version)})`);
  if (json.extensionsRequired?.length)
    throw new Error(`needs glTF extensions not read here: ${json.extensionsRequired.join(', ')}`);
  const buffers = await Promise.all(
    (json.buffers ?? []).map(async (b, k) => {
      if (b.uri === undefined) {
        if (!glbBin) throw new Error(`buffer ${k} has no uri and the file no binary chunk`);
        return glbBin;
      }
      if (b.uri.startsWith('data:')) return (await fetch(b.uri)).arrayBuffer();
      return fetchBytes(new URL(b.uri, url).href);
    }),
  );
  const read = (k: number): { array: Float32Array | Uint32Array; size: number } => {
    const a = json.accessors?.[k];
    if (!a) throw new Error(`accessor ${k} is missing`);
    const size = COMPONENTS[a.type],
      t = TYPES[a.componentType];
    if (!size || !t) throw new Error(`accessor ${k} has type ${a.type}/${a.componentType}`);
    const bv = a.bufferView !== undefined ? json.bufferViews?.[a.bufferView] : undefined;
    const isIndex = a.componentType === 5125 || (a.type === 'SCALAR' && !a.normalized);
    const out = isIndex ? new Uint32Array(a.count * size) : new Float32Array(a.count * size);
    if (!bv) return { array: out, size };
    const buf = buffers[bv.buffer];
    if (!buf) throw new Error(`buffer ${bv.buffer} is missing`);
    const dv = new DataView(buf),
      stride = bv.byteStride ?? size * t.bytes,
      base = (bv.byteOffset ?? 0) + (a.byteOffset ?? 0);
    if (base + stride * (a.count - 1) + size * t.bytes > buf.byteLength)
      throw new Error(`accessor ${k} reads past the end of buffer ${bv.buffer}`);
    for (let i = 0; i < a.count; i++)
      for (let c = 0; c < size; c++) {
        const o = base + i * stride + c * t.bytes;
        let x: number;
        switch (a.componentType) {
          case 5126:
            x = dv.getFloat32(o, true);
            break;
          case 5125:
            x = dv.getUint32(o, true);
            break;
          case 5123:
            x = dv.getUint16(o, true);
            break;
          case 5122:
            x = dv.getInt16(o, true);
            break;
          case 5121:
            x = dv.getUint8(o);
            break;
          default:
            x = dv.getInt8(o);
        }
        out[i * size + c] = a.normalized ? Math.max(x / t.max, -1) : x;
      }
    return { array: out, size };
  };
  const meshCache = new Map<number, Group>();
  const meshGroup = (k: number): Group => {
    const cached = meshCache.get(k);
    if (cached) return cached.clone();
    const m = json.meshes?.[k];
    if (!m) throw new Error(`mesh ${k} is missing`);
    const g = new Group();
    m.primitives.forEach((p, i) => {
      if ((p.mode ?? 4) !== 4)
        throw new Error(`mesh ${k} primitive ${i} has mode ${p.mode}; only triangles (4) are read`);
      const geo = new BufferGeometry();
      const pos = read(p.attributes.POSITION);
      geo.setAttribute('position', new BufferAttribute(Float32Array.from(pos.array), 3));
      if (p.attributes.NORMAL !== undefined)
        geo.setAttribute(
          'normal',
          new BufferAttribute(Float32Array.from(read(p.attributes.NORMAL).array), 3),
        );
      if (p.attributes.COLOR_0 !== undefined) {
        const c = read(p.attributes.COLOR_0);
        geo.setAttribute('color', new BufferAttribute(Float32Array.from(c.array), c.size));
      }
      if (p.indices !== undefined)
        geo.setIndex(new BufferAttribute(Uint32Array.from(read(p.indices).array), 1));
      const f = json.materials?.[p.material ?? -1]?.pbrMetallicRoughness?.baseColorFactor ?? [
        1, 1, 1, 1,
      ];
      g.add(
        new Mesh(
          geo,
          new MeshStandardMaterial({
            // glTF's factors are linear, as three's Color components are
            color: new Color(f[0], f[1], f[2]),
            opacity: f[3],
            transparent: f[3] < 1,
            vertexColors: p.attributes.COLOR_0 !== undefined,
            flatShading: p.attributes.NORMAL === undefined,
            roughness: 0.6,
          }),
        ),
      );
    });
    meshCache.set(k, g);
    return g.clone();
  };
  const node = (k: number, depth: number): Object3D => {
    const n = json.nodes?.[k];
    if (!n || depth > 64) throw new Error(`node ${k} is missing (or the nodes loop)`);
    const g = new Group();
    if (n.matrix) g.applyMatrix4(new Matrix4().fromArray(n.matrix));
    else {
      if (n.translation) g.position.fromArray(n.translation);
      if (n.rotation) g.quaternion.copy(new Quaternion().fromArray(n.rotation));
      if (n.scale) g.scale.copy(new Vector3().fromArray(n.scale));
    }
    if (n.mesh !== undefined) g.add(meshGroup(n.mesh));
    for (const c of n.children ?? []) g.add(node(c, depth + 1));
    return g;
  };
  const root = new Group();
  const scene = json.scenes?.[json.scene ?? 0];
  for (const k of scene?.nodes ?? (json.nodes ?? []).map((_, i) => i)) root.add(node(k, 0));
  return root;
}

/** The default loader: the file's bytes, read by its format. */
export async function loadMesh(
  url: string,
  format: MeshFormat,
  fetchBytes: FetchBytes,
): Promise<Object3D> {
  const data = await fetchBytes(url);
  switch (format) {
    case 'stl':
      return readSTL(data);
    case 'obj':
      return readOBJ(new TextDecoder().decode(data));
    case 'gltf':
    case 'glb':
      return readGLTF(data, url, fetchBytes);
    default:
      return readDAE(new TextDecoder().decode(data));
  }
}

/** The numbers of an element's text. */
const numbersOf = (el: Element | null | undefined): number[] =>
  (el?.textContent ?? '').trim().split(/\s+/).filter(Boolean).map(Number);

/**
 * COLLADA 1.4/1.5 (read with the browser's DOMParser): the <visual_scene>'s nodes (matrix,
 * translate, rotate, scale, in order), their <instance_geometry> and <instance_node>, each mesh's
 * <triangles>, <polylist> and <polygons> (VERTEX positions, NORMAL when given), the diffuse
 * colour of the bound material's effect, and <unit meter>. The file's <up_axis> is applied: a
 * Y_UP file is turned to Z-up (+90° about x), a Z_UP one is drawn as it is (URDF is Z-up).
 */
export function readDAE(text: string): Group {
  const doc = new DOMParser().parseFromString(text, 'application/xml');
  const error = doc.getElementsByTagName('parsererror')[0];
  if (error)
    throw new Error(`not well-formed XML (${(error.textContent ?? '').trim().slice(0, 80)})`);
  const root = doc.documentElement;
  if (root.localName !== 'COLLADA')
    throw new Error(`the root element is <${root.localName}>, not <COLLADA>`);
  const ids = new Map<string, Element>();
  for (const el of Array.from(doc.getElementsByTagName('*'))) {
    const id = el.getAttribute('id');
    if (id) ids.set(id, el);
  }
  const ref = (url: string | null) => (url ? ids.get(url.replace(/^#/, '')) : undefined);
  const kids = (el: Element, name: string) =>
    Array.from(el.children).filter((c) => c.localName === name);
  const first = (el: Element | undefined, name: string) => (el ? kids(el, name)[0] : undefined);
  /** A <source>'s floats and stride. */
  const source = (id: string | null) => {
    const el = ref(id);
    if (!el) throw new Error(`no element ${id}`);
    // a <vertices> refers on to its POSITION source
    if (el.localName === 'vertices')
      return source(
        kids(el, 'input')
          .find((i) => i.getAttribute('semantic') === 'POSITION')
          ?.getAttribute('source') ?? null,
      );
    const acc = el.getElementsByTagName('accessor')[0];
    return {
      data: numbersOf(first(el, 'float_array')),
      stride: Number(acc?.getAttribute('stride') ?? 3),
    };
  };
  const colorOf = (symbol: string | null, bind: Map<string, string>): Color | undefined => {
    const mat = ref(bind.get(symbol ?? '') ?? null);
    const effect = ref(first(mat, 'instance_effect')?.getAttribute('url') ?? null);
    const c = numbersOf(effect?.querySelector('diffuse > color'));
    return c.length >= 3 ? new Color().setRGB(c[0], c[1], c[2]) : undefined;
  };
  const geometry = (el: Element, bind: Map<string, string>): Group => {
    const g = new Group();
    const mesh = first(el, 'mesh');
    if (!mesh) return g;
    for (const prim of Array.from(mesh.children)) {
      const kind = prim.localName;
      if (kind !== 'triangles' && kind !== 'polylist' && kind !== 'polygons') continue;
      const inputs = kids(prim, 'input');
      const stride = Math.max(...inputs.map((i) => Number(i.getAttribute('offset') ?? 0))) + 1;
      const vIn = inputs.find((i) => i.getAttribute('semantic') === 'VERTEX');
      const nIn = inputs.find((i) => i.getAttribute('semantic') === 'NORMAL');
      if (!vIn) throw new Error(`a <${kind}> without a VERTEX input`);
      const V = source(vIn.getAttribute('source')),
        N = nIn ? source(nIn.getAttribute('source')) : null;
      const vo = Number(vIn.getAttribute('offset') ?? 0),
        no = Number(nIn?.getAttribute('offset') ?? 0);
      // the polygons: each a list of index tuples
      const polys: number[][] = [];
      const ps = kids(prim, 'p').map(numbersOf);
      if (kind === 'polygons') for (const p of ps) polys.push(p);
      else {
        const p = ps[0] ?? [];
        const counts = kind === 'polylist' ? numbersOf(first(prim, 'vcount')) : [];
        const n = kind === 'polylist' ? counts.length : p.length / (3 * stride);
        for (let k = 0, at = 0; k < n; k++) {
          const c = kind === 'polylist' ? counts[k] : 3;
          polys.push(p.slice(at * stride, (at + c) * stride));
          at += c;
        }
      }
      const pos: number[] = [],
        nor: number[] = [];
      for (const poly of polys) {
        const count = poly.length / stride;
        for (let k = 1; k + 1 < count; k++)
          for (const v of [0, k, k + 1]) {
            const vi = poly[v * stride + vo];
            if (!(vi >= 0 && vi * V.stride + 2 < V.data.length))
              throw new Error(`a <${kind}> index ${vi} past its positions`);
            pos.push(V.data[vi * V.stride], V.data[vi * V.stride + 1], V.data[vi * V.stride + 2]);
            if (N) {
              const ni = poly[v * stride + no];
              nor.push(N.data[ni * N.stride], N.data[ni * N.stride + 1], N.data[ni * N.stride + 2]);
            }
          }
      }
      g.add(
        meshOf(
          Float32Array.from(pos),
          N ? Float32Array.from(nor) : null,
          colorOf(prim.getAttribute('material'), bind),
        ),
      );
    }
    return g;
  };
  const node = (el: Element, depth: number): Group => {
    if (depth > 64) throw new Error('the nodes nest more than 64 deep (a loop?)');
    const g = new Group();
    const m = new Matrix4(),
      t = new Matrix4();
    for (const c of Array.from(el.children)) {
      const v = numbersOf(c);
      if (c.localName === 'matrix') m.multiply(t.fromArray(v).transpose());
      else if (c.localName === 'translate') m.multiply(t.makeTranslation(v[0], v[1], v[2]));
      else if (c.localName === 'rotate')
        m.multiply(
          t.makeRotationAxis(new Vector3(v[0], v[1], v[2]).normalize(), (v[3] * Math.PI) / 180),
        );
      else if (c.localName === 'scale') m.multiply(t.makeScale(v[0], v[1], v[2]));
      else if (c.localName === 'instance_geometry') {
        const bind = new Map<string, string>();
        for (const im of Array.from(c.getElementsByTagName('instance_material')))
          bind.set(im.getAttribute('symbol') ?? '', im.getAttribute('target') ?? '');
        const geo = ref(c.getAttribute('url'));
        if (geo) g.add(geometry(geo, bind));
      } else if (c.localName === 'instance_node') {
        const n = ref(c.getAttribute('url'));
        if (n) g.add(node(n, depth + 1));
      } else if (c.localName === 'node') g.add(node(c, depth + 1));
    }
    g.applyMatrix4(m);
    return g;
  };
  const scene = ref(
    root.querySelector('scene > instance_visual_scene')?.getAttribute('url') ?? null,
  );
  if (!scene) throw new Error('a COLLADA file without a <scene> to draw');
  const out = new Group();
  for (const n of kids(scene, 'node')) out.add(node(n, 0));
  const meter = Number(root.querySelector('asset > unit')?.getAttribute('meter') ?? 1);
  if (meter > 0 && meter !== 1) out.scale.setScalar(meter);
  if (/^\s*Y_UP\s*$/.test(root.querySelector('asset > up_axis')?.textContent ?? ''))
    out.applyMatrix4(new Matrix4().makeRotationX(Math.PI / 2));
  return out;
}

/**
 * Simplified visual meshes for the bundled robots (public/robots/…/meshes): run once by hand,
 *   npx tsx build/robots/simplifyMeshes.ts <source folder> <output folder> <triangles per mesh> [names…]
 * with the source folder holding the glTF files of RobotLocomotion/models (each .gltf with its .bin
 * and, for the Panda, its base-colour .png). The outputs are committed; the site's build does not
 * run this.
 *
 * For each mesh: every node's mesh, its node transform (TRS or matrix) applied; each vertex's colour
 * the material's base colour factor times its base-colour texture at the vertex's UV (the nearest
 * texel, sRGB made linear; a small PNG reader below, 8-bit RGB/RGBA, not interlaced); vertices at the same position
 * (to 1e-6 m) welded, their colours averaged; then meshoptimizer's simplifyWithAttributes (colours
 * weighted, so that a black band keeps its edge) down to the target triangle count. Written as
 * glTF 2.0 with the same file name (.gltf + .bin): float positions, RGBA8 colours, 16-bit indices,
 * no normals (three's GLTFLoader then shades the faces flat), no textures. The glTF stays Y-up as
 * its source: the URDF's reader turns glTF's Y-up into URDF's Z-up, as Drake does.
 */
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { basename, join } from 'node:path';
import { inflateSync } from 'node:zlib';
import { MeshoptSimplifier } from 'meshoptimizer';

/** Welding distance, metres. */
const WELD = 1e-6;
/** How much a colour difference counts against a position error in the simplifier. */
const COLOR_WEIGHT = 0.5;

/** The sRGB transfer function undone (IEC 61966-2-1). */
const srgbToLinear = (c: number) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

interface Png {
  width: number;
  height: number;
  channels: number;
  data: Uint8Array;
}

/** An 8-bit, non-interlaced RGB or RGBA PNG, decoded. */
function readPng(buf: Buffer): Png {
  let off = 8,
    width = 0,
    height = 0,
    channels = 0;
  const idat: Buffer[] = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off),
      type = buf.toString('latin1', off + 4, off + 8);
    const body = buf.subarray(off + 8, off + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      const depth = body[8],
        color = body[9],
        interlace = body[12];
      if (depth !== 8 || (color !== 2 && color !== 6) || interlace !== 0)
        throw new Error(
          `PNG of depth ${depth}, colour type ${color}, interlace ${interlace}: not read`,
        );
      channels = color === 2 ? 3 : 4;
    } else if (type === 'IDAT') idat.push(body);
    off += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels,
    data = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)],
      src = y * (stride + 1) + 1,
      dst = y * stride;
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? data[dst + x - channels] : 0,
        b = y > 0 ? data[dst - stride + x] : 0,
        c = x >= channels && y > 0 ? data[dst - stride + x - channels] : 0;
      let p = 0;
      if (f === 1) p = a;
      else if (f === 2) p = b;
      else if (f === 3) p = (a + b) >> 1;
      else if (f === 4) {
        const q = a + b - c,
          pa = Math.abs(q - a),
          pb = Math.abs(q - b),
          pc = Math.abs(q - c);
        p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      data[dst + x] = (raw[src + x] + p) & 255;
    }
  }
  return { width, height, channels, data };
}

type Gltf = {
  nodes: {
    mesh?: number;
    rotation?: number[];
    translation?: number[];
    scale?: number[];
    matrix?: number[];
  }[];
  meshes: {
    primitives: { attributes: Record<string, number>; indices: number; material?: number }[];
  }[];
  materials?: {
    pbrMetallicRoughness?: { baseColorFactor?: number[]; baseColorTexture?: { index: number } };
  }[];
  textures?: { source: number }[];
  images?: { uri: string }[];
  accessors: {
    bufferView: number;
    byteOffset?: number;
    componentType: number;
    count: number;
    type: string;
  }[];
  bufferViews: { buffer: number; byteOffset?: number; byteLength: number; byteStride?: number }[];
  buffers: { uri: string }[];
};

const SIZE: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };

function accessor(g: Gltf, bins: Buffer[], k: number): Float64Array {
  const a = g.accessors[k],
    v = g.bufferViews[a.bufferView];
  const n = SIZE[a.type],
    buf = bins[v.buffer];
  const bytes =
    a.componentType === 5126 ? 4 : a.componentType === 5125 ? 4 : a.componentType === 5123 ? 2 : 1;
  const stride = v.byteStride ?? n * bytes,
    base = (v.byteOffset ?? 0) + (a.byteOffset ?? 0);
  const out = new Float64Array(a.count * n);
  for (let i = 0; i < a.count; i++)
    for (let c = 0; c < n; c++) {
      const o = base + i * stride + c * bytes;
      out[i * n + c] =
        a.componentType === 5126
          ? buf.readFloatLE(o)
          : a.componentType === 5125
            ? buf.readUInt32LE(o)
            : a.componentType === 5123
              ? buf.readUInt16LE(o)
              : buf[o];
    }
  return out;
}

/** A node's matrix, column-major (glTF's TRS: T · R · S). */
function nodeMatrix(n: Gltf['nodes'][number]): number[] {
  if (n.matrix) return n.matrix;
  const [x, y, z, w] = n.rotation ?? [0, 0, 0, 1],
    [sx, sy, sz] = n.scale ?? [1, 1, 1],
    t = n.translation ?? [0, 0, 0];
  return [
    (1 - 2 * (y * y + z * z)) * sx,
    2 * (x * y + z * w) * sx,
    2 * (x * z - y * w) * sx,
    0,
    2 * (x * y - z * w) * sy,
    (1 - 2 * (x * x + z * z)) * sy,
    2 * (y * z + x * w) * sy,
    0,
    2 * (x * z + y * w) * sz,
    2 * (y * z - x * w) * sz,
    (1 - 2 * (x * x + y * y)) * sz,
    0,
    t[0],
    t[1],
    t[2],
    1,
  ];
}

function convert(dir: string, name: string, out: string, triangles: number) {
  const g = JSON.parse(readFileSync(join(dir, `${name}.gltf`), 'utf8')) as Gltf;
  const bins = g.buffers.map((b) => readFileSync(join(dir, b.uri)));
  const pos: number[] = [],
    col: number[] = [],
    idx: number[] = [];
  const pngs = new Map<number, Png>();
  for (const node of g.nodes) {
    if (node.mesh === undefined) continue;
    const M = nodeMatrix(node);
    for (const p of g.meshes[node.mesh].primitives) {
      const P = accessor(g, bins, p.attributes.POSITION);
      const I = accessor(g, bins, p.indices);
      const mat = p.material !== undefined ? g.materials?.[p.material] : undefined;
      const factor = mat?.pbrMetallicRoughness?.baseColorFactor ?? [1, 1, 1, 1];
      const texIndex = mat?.pbrMetallicRoughness?.baseColorTexture?.index;
      let tex: Png | null = null;
      if (texIndex !== undefined) {
        const src = g.textures![texIndex].source;
        if (!pngs.has(src)) pngs.set(src, readPng(readFileSync(join(dir, g.images![src].uri))));
        tex = pngs.get(src)!;
      }
      const UV = tex ? accessor(g, bins, p.attributes.TEXCOORD_0) : null;
      const first = pos.length / 3;
      for (let i = 0; i < P.length / 3; i++) {
        const [x, y, z] = [P[3 * i], P[3 * i + 1], P[3 * i + 2]];
        pos.push(
          M[0] * x + M[4] * y + M[8] * z + M[12],
          M[1] * x + M[5] * y + M[9] * z + M[13],
          M[2] * x + M[6] * y + M[10] * z + M[14],
        );
        let rgb = [1, 1, 1];
        if (tex && UV) {
          // glTF's UV origin is the image's top left; repeat wrapping
          const u = UV[2 * i] - Math.floor(UV[2 * i]),
            v = UV[2 * i + 1] - Math.floor(UV[2 * i + 1]);
          const px = Math.min(tex.width - 1, Math.floor(u * tex.width)),
            py = Math.min(tex.height - 1, Math.floor(v * tex.height));
          const o = (py * tex.width + px) * tex.channels;
          // a base-colour texture is sRGB; glTF's COLOR_0 is linear
          rgb = [0, 1, 2].map((c) => srgbToLinear(tex.data[o + c] / 255));
        }
        col.push(rgb[0] * factor[0], rgb[1] * factor[1], rgb[2] * factor[2]);
      }
      for (const k of I) idx.push(first + k);
    }
  }
  // weld: one vertex per position, its colour the mean
  const key = new Map<string, number>(),
    remap = new Uint32Array(pos.length / 3);
  const wp: number[] = [],
    wc: number[] = [],
    cnt: number[] = [];
  for (let i = 0; i < pos.length / 3; i++) {
    const k = [0, 1, 2].map((c) => Math.round(pos[3 * i + c] / WELD)).join(',');
    let w = key.get(k);
    if (w === undefined) {
      w = wp.length / 3;
      key.set(k, w);
      wp.push(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
      wc.push(0, 0, 0);
      cnt.push(0);
    }
    remap[i] = w;
    for (let c = 0; c < 3; c++) wc[3 * w + c] += col[3 * i + c];
    cnt[w]++;
  }
  for (let w = 0; w < cnt.length; w++) for (let c = 0; c < 3; c++) wc[3 * w + c] /= cnt[w];
  const welded = Uint32Array.from(idx, (i) => remap[i]);
  const P32 = Float32Array.from(wp),
    C32 = Float32Array.from(wc);
  const [simple, error] = MeshoptSimplifier.simplifyWithAttributes(
    welded,
    P32,
    3,
    C32,
    3,
    [COLOR_WEIGHT, COLOR_WEIGHT, COLOR_WEIGHT],
    null,
    Math.min(welded.length, 3 * triangles),
    1e-2,
    [],
  );
  // keep the vertices the simplified triangles use
  const used = new Map<number, number>(),
    fp: number[] = [],
    fc: number[] = [];
  const fi = new Uint16Array(simple.length);
  simple.forEach((v, k) => {
    let u = used.get(v);
    if (u === undefined) {
      u = fp.length / 3;
      used.set(v, u);
      fp.push(P32[3 * v], P32[3 * v + 1], P32[3 * v + 2]);
      fc.push(...[0, 1, 2].map((c) => Math.round(255 * Math.min(1, C32[3 * v + c]))), 255);
    }
    fi[k] = u;
  });
  if (fp.length / 3 > 65535)
    throw new Error(`${name}: ${fp.length / 3} vertices, more than 16-bit indices hold`);
  const pb = Buffer.from(Float32Array.from(fp).buffer),
    cb = Buffer.from(Uint8Array.from(fc).buffer);
  const ib = Buffer.from(fi.buffer);
  const pad = (b: Buffer) => Buffer.concat([b, Buffer.alloc((4 - (b.length % 4)) % 4)]);
  const bin = Buffer.concat([pad(pb), pad(cb), pad(ib)]);
  const min = [0, 1, 2].map((c) => Math.min(...fp.filter((_, i) => i % 3 === c)));
  const max = [0, 1, 2].map((c) => Math.max(...fp.filter((_, i) => i % 3 === c)));
  const nv = fp.length / 3;
  const gltf = {
    asset: { version: '2.0', generator: 'ik-lecture-visualizer build/robots/simplifyMeshes.ts' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, name }],
    materials: [
      {
        name: `${name}_material`,
        pbrMetallicRoughness: { metallicFactor: 0, roughnessFactor: 0.6 },
      },
    ],
    meshes: [
      { name, primitives: [{ attributes: { POSITION: 0, COLOR_0: 1 }, indices: 2, material: 0 }] },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count: nv, type: 'VEC3', min, max },
      { bufferView: 1, componentType: 5121, normalized: true, count: nv, type: 'VEC4' },
      { bufferView: 2, componentType: 5123, count: fi.length, type: 'SCALAR' },
    ],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: pb.length, target: 34962 },
      { buffer: 0, byteOffset: pad(pb).length, byteLength: cb.length, target: 34962 },
      {
        buffer: 0,
        byteOffset: pad(pb).length + pad(cb).length,
        byteLength: ib.length,
        target: 34963,
      },
    ],
    buffers: [{ byteLength: bin.length, uri: `${name}.bin` }],
  };
  writeFileSync(join(out, `${name}.gltf`), JSON.stringify(gltf) + '\n');
  writeFileSync(join(out, `${name}.bin`), bin);
  console.log(
    `${name}: ${idx.length / 3} → ${simple.length / 3} triangles, ${nv} vertices, relative error ${error.toExponential(2)}, ${bin.length} + ${JSON.stringify(gltf).length + 1} bytes`,
  );
}

const [dir, out, target, ...names] = process.argv.slice(2);
if (!dir || !out || !target) {
  console.error(
    'usage: simplifyMeshes.ts <source folder> <output folder> <triangles per mesh> [names…]',
  );
  process.exit(2);
}
await MeshoptSimplifier.ready;
mkdirSync(out, { recursive: true });
const all =
  names.length > 0
    ? names
    : (await import('node:fs'))
        .readdirSync(dir)
        .filter((f) => f.endsWith('.gltf'))
        .map((f) => basename(f, '.gltf'));
for (const n of all) convert(dir, n, out, Number(target));

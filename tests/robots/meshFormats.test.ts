/**
 * The mesh readers (src/scene/meshFormats.ts): STL (binary, ASCII), OBJ and glTF read into
 * triangles whose vertices are the file's, checked against files written here (and the bundled
 * Panda's simplified link, whose triangle count its NOTICE states); bad files refused by name.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { BufferGeometry, Mesh, Object3D } from 'three';
import { readGLTF, readOBJ, readSTL } from '../../src/scene/meshFormats.ts';

const TRI = [
  [0, 0, 0],
  [1, 0, 0],
  [0, 2, 0.5],
];

function binarySTL(tris: number[][][]): ArrayBuffer {
  const buf = new ArrayBuffer(84 + 50 * tris.length);
  const v = new DataView(buf);
  v.setUint32(80, tris.length, true);
  tris.forEach((t, k) =>
    t.forEach((p, i) =>
      p.forEach((x, c) => v.setFloat32(84 + 50 * k + 12 + 12 * i + 4 * c, x, true)),
    ),
  );
  return buf;
}
const positions = (m: Mesh) => Array.from(m.geometry.getAttribute('position').array);
const meshes = (o: Object3D) => {
  const out: Mesh[] = [];
  o.traverse((x) => {
    if ((x as Mesh).isMesh) out.push(x as Mesh);
  });
  return out;
};

describe('readSTL', () => {
  it('reads a binary file’s triangles, and an ASCII file’s', () => {
    expect(positions(readSTL(binarySTL([TRI, TRI])))).toEqual([...TRI.flat(), ...TRI.flat()]);
    const ascii = `solid t\n facet normal 0 0 1\n  outer loop\n${TRI.map((p) => `   vertex ${p.join(' ')}`).join('\n')}\n  endloop\n endfacet\nendsolid t\n`;
    expect(positions(readSTL(new TextEncoder().encode(ascii).buffer as ArrayBuffer))).toEqual(
      TRI.flat(),
    );
  });
  it('refuses a file that is neither, saying what was expected', () => {
    expect(() => readSTL(new ArrayBuffer(90))).toThrow(/not an STL file \(90 bytes/);
    const half = 'solid x\n vertex 0 0 0\n vertex 1 1 1\nendsolid';
    expect(() => readSTL(new TextEncoder().encode(half).buffer as ArrayBuffer)).toThrow(
      /without whole triangles/,
    );
  });
});

describe('readOBJ', () => {
  it('fans a quad into two triangles, with a/b/c forms and negative indices', () => {
    const m = readOBJ('v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2/2/2 -2 -1\n');
    expect(positions(m)).toEqual([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0]);
  });
  it('refuses a face with a vertex the file does not have, naming the line', () => {
    expect(() => readOBJ('v 0 0 0\n\nf 1 2 3\n')).toThrow(/^line 3: face vertex 2 is no vertex/);
    expect(() => readOBJ('v 0 0 0\n')).toThrow(/without faces/);
  });
});

describe('readGLTF', () => {
  const dir = 'public/robots/panda/franka_description/meshes/visual';
  const fetchFile = async (url: string) => {
    const name = new URL(url).pathname.split('/').pop()!;
    const b = readFileSync(`${dir}/${name}`);
    return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
  };
  it('reads the bundled Panda link 1: the triangles its accessor counts (at most 1500, NOTICE), its buffer fetched beside it', async () => {
    const json = readFileSync(`${dir}/link1.gltf`);
    const g = await readGLTF(
      json.buffer.slice(json.byteOffset, json.byteOffset + json.byteLength) as ArrayBuffer,
      'https://x.test/m/link1.gltf',
      fetchFile,
    );
    const [m] = meshes(g);
    const geo = m.geometry as BufferGeometry;
    const file = JSON.parse(json.toString());
    expect(geo.index!.count).toBe(file.accessors[2].count);
    expect(geo.index!.count / 3).toBeLessThanOrEqual(1500);
    expect(geo.getAttribute('position').count).toBe(file.accessors[0].count);
    expect(geo.getAttribute('color').itemSize).toBe(4);
    // the accessor's own bounds (min, max) hold every position read
    const acc = file.accessors[0];
    const p = geo.getAttribute('position').array;
    for (let i = 0; i < p.length; i++) {
      expect(p[i]).toBeGreaterThanOrEqual(acc.min[i % 3] - 1e-7);
      expect(p[i]).toBeLessThanOrEqual(acc.max[i % 3] + 1e-7);
    }
  });
  it('reads a .glb with a node transform; refuses glTF 1, extensions and lines by name', async () => {
    const pos = new Float32Array(TRI.flat());
    const json = {
      asset: { version: '2.0' },
      nodes: [{ mesh: 0, translation: [0, 0, 3] }],
      meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
      accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3' }],
      bufferViews: [{ buffer: 0, byteLength: pos.byteLength }],
      buffers: [{ byteLength: pos.byteLength }],
    };
    const glb = (j: object) => {
      let text = JSON.stringify(j);
      while (text.length % 4) text += ' ';
      const jb = new TextEncoder().encode(text);
      const out = new ArrayBuffer(12 + 8 + jb.length + 8 + pos.byteLength);
      const v = new DataView(out);
      v.setUint32(0, 0x46546c67, true);
      v.setUint32(4, 2, true);
      v.setUint32(8, out.byteLength, true);
      v.setUint32(12, jb.length, true);
      v.setUint32(16, 0x4e4f534a, true);
      new Uint8Array(out, 20, jb.length).set(jb);
      v.setUint32(20 + jb.length, pos.byteLength, true);
      v.setUint32(24 + jb.length, 0x004e4942, true);
      new Uint8Array(out, 28 + jb.length).set(new Uint8Array(pos.buffer));
      return out;
    };
    const none = () => Promise.reject(new Error('no fetch'));
    const g = await readGLTF(glb(json), 'https://x.test/a.glb', none);
    const [m] = meshes(g);
    expect(positions(m)).toEqual(TRI.flat());
    g.updateMatrixWorld(true);
    expect(m.matrixWorld.elements[14]).toBe(3);
    await expect(
      readGLTF(glb({ ...json, asset: { version: '1.0' } }), 'https://x.test/a.glb', none),
    ).rejects.toThrow(/not glTF 2\.0/);
    await expect(
      readGLTF(
        glb({ ...json, extensionsRequired: ['KHR_draco_mesh_compression'] }),
        'https://x.test/a.glb',
        none,
      ),
    ).rejects.toThrow(/KHR_draco_mesh_compression/);
    const lines = { ...json, meshes: [{ primitives: [{ attributes: { POSITION: 0 }, mode: 1 }] }] };
    await expect(readGLTF(glb(lines), 'https://x.test/a.glb', none)).rejects.toThrow(
      /mesh 0 primitive 0 has mode 1; only triangles/,
    );
  });
});

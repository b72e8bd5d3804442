/**
 * A drop's folders walked into files with their paths (droppedFiles, src/pages/playground/
 * realRobot.ts), on entries that behave as the File and Directory Entries API says: a folder's
 * reader hands its entries out in batches, then an empty batch.
 */
import { describe, expect, it } from 'vitest';
import { droppedFiles } from '../../src/pages/playground/realRobot.ts';

type Tree = { [name: string]: Tree | string };

/** Entries for a tree of folders (objects) and files (their text), batches of `batch` entries. */
function entry(name: string, node: Tree | string, parent = '', batch = 2): FileSystemEntry {
  const fullPath = `${parent}/${name}`;
  if (typeof node === 'string')
    return {
      isFile: true,
      isDirectory: false,
      name,
      fullPath,
      file: (ok: (f: File) => void) => ok(new File([node], name)),
    } as unknown as FileSystemEntry;
  const children = Object.entries(node).map(([n, c]) => entry(n, c, fullPath, batch));
  return {
    isFile: false,
    isDirectory: true,
    name,
    fullPath,
    createReader: () => {
      let at = 0;
      return {
        readEntries: (ok: (e: FileSystemEntry[]) => void) => {
          ok(children.slice(at, at + batch));
          at += batch;
        },
      };
    },
  } as unknown as FileSystemEntry;
}

describe('droppedFiles', () => {
  it('walks a dropped folder, every batch, keeping each file’s path; a loose file keeps its name', async () => {
    const arm = {
      urdf: { 'arm.urdf': '<robot/>' },
      meshes: { 'a.stl': 'a', 'b.stl': 'b', 'c.dae': 'c', visual: { 'd.gltf': 'd' } },
    };
    const got = await droppedFiles([entry('arm', arm), entry('notes.txt', 'x')]);
    const paths = got.map((f) => f.path).sort();
    expect(paths).toEqual([
      'arm/meshes/a.stl',
      'arm/meshes/b.stl',
      'arm/meshes/c.dae',
      'arm/meshes/visual/d.gltf',
      'arm/urdf/arm.urdf',
      'notes.txt',
    ]);
    const byPath = new Map(got.map((f) => [f.path, f.file]));
    expect(await byPath.get('arm/meshes/visual/d.gltf')!.text()).toBe('d');
  });
});

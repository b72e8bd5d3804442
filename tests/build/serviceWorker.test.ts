/**
 * The service worker's generator (build/serviceWorker.ts): its cache version follows the build's
 * contents (a page's text changed under the same file name is a new version; the same files in
 * another order are not), and the worker's text is the template with the build's data as JSON
 * only (a hostile file name stays a string). The worker's behaviour in a browser is tested in
 * tests/e2e/offline.e2e.test.ts and offline-update.e2e.test.ts.
 */
import { describe, expect, it } from 'vitest';
import { createContext, runInContext } from 'node:vm';
import {
  SKIP_WAITING_MESSAGE,
  buildVersion,
  serviceWorkerSource,
} from '../../build/serviceWorker.ts';

const BUILD = {
  'index.html': '<!doctype html><title>IK playground</title>',
  'lessons/04-jacobian.html': '<!doctype html><h1>The Jacobian</h1>',
  'assets/main-abc123.js': 'console.log(1)',
  'assets/KaTeX_Main-Regular-x1.woff2': new Uint8Array([0x77, 0x4f, 0x46, 0x32, 0, 1, 2]),
};

/** Run the worker's text with a stub `self`; its CACHE, FILES and the events it listens to. */
function load(source: string): {
  CACHE: string;
  FILES: string[];
  ON_USE: string[];
  events: string[];
} {
  const events: string[] = [];
  const self = {
    registration: { scope: 'https://example.org/site/' },
    addEventListener: (type: string) => events.push(type),
  };
  const ctx = createContext({ self, URL });
  const { CACHE, FILES, ON_USE } = runInContext(`${source}\n;({ CACHE, FILES, ON_USE })`, ctx) as {
    ON_USE: string[];
    CACHE: string;
    FILES: string[];
  };
  return { CACHE, FILES: [...FILES], ON_USE: [...ON_USE], events };
}

describe('the cache version', () => {
  it('is the same for the same files, in any order', () => {
    const reversed = Object.fromEntries(Object.entries(BUILD).reverse());
    expect(buildVersion(reversed)).toBe(buildVersion(BUILD));
    expect(serviceWorkerSource(reversed)).toBe(serviceWorkerSource(BUILD));
    // a copy of the bytes, not the same array
    expect(
      buildVersion({
        ...BUILD,
        'assets/KaTeX_Main-Regular-x1.woff2': new Uint8Array([0x77, 0x4f, 0x46, 0x32, 0, 1, 2]),
      }),
    ).toBe(buildVersion(BUILD));
    // text and its UTF-8 bytes are the same file
    expect(
      buildVersion({ ...BUILD, 'index.html': new TextEncoder().encode(BUILD['index.html']) }),
    ).toBe(buildVersion(BUILD));
  });

  it("changes when one file's contents change, the file names staying the same", () => {
    const v = buildVersion(BUILD);
    const changed = [
      { ...BUILD, 'lessons/04-jacobian.html': '<!doctype html><h1>The Jacobian, again</h1>' },
      { ...BUILD, 'index.html': BUILD['index.html'] + ' ' },
      {
        ...BUILD,
        'assets/KaTeX_Main-Regular-x1.woff2': new Uint8Array([0x77, 0x4f, 0x46, 0x32, 0, 1, 3]),
      },
    ];
    for (const build of changed) {
      expect(Object.keys(build).sort()).toEqual(Object.keys(BUILD).sort());
      expect(buildVersion(build)).not.toBe(v);
      expect(load(serviceWorkerSource(build)).CACHE).not.toBe(
        load(serviceWorkerSource(BUILD)).CACHE,
      );
    }
  });

  it('changes when a file is added, removed or renamed', () => {
    const v = buildVersion(BUILD);
    const { 'assets/main-abc123.js': main, ...rest } = BUILD;
    expect(buildVersion({ ...BUILD, 'assets/extra.js': '' })).not.toBe(v);
    expect(buildVersion(rest)).not.toBe(v);
    expect(buildVersion({ ...rest, 'assets/main-abc124.js': main })).not.toBe(v);
    // a name and contents are not run together: moving a character across makes a new version
    expect(buildVersion({ ab: 'c' })).not.toBe(buildVersion({ a: 'bc' }));
  });
});

describe('the worker text', () => {
  it('names the cache by the version and lists the root and every file, sorted', () => {
    const sw = load(serviceWorkerSource(BUILD));
    expect(sw.CACHE).toBe(`ik-${buildVersion(BUILD)}`);
    expect(sw.CACHE).toMatch(/^ik-[0-9a-f]{16}$/);
    expect(sw.FILES).toEqual([
      './',
      './assets/KaTeX_Main-Regular-x1.woff2',
      './assets/main-abc123.js',
      './index.html',
      './lessons/04-jacobian.html',
    ]);
    expect(sw.events.sort()).toEqual(['activate', 'fetch', 'install', 'message']);
  });

  it('leaves the robots’ meshes out of the precache, to be cached on use, their URDFs in', () => {
    const mesh = 'robots/panda/franka_description/meshes/visual/link1.gltf';
    const sw = load(
      serviceWorkerSource({
        ...BUILD,
        'robots/panda/panda_arm_hand.urdf': '<robot/>',
        [mesh]: '{}',
        'robots/panda/franka_description/meshes/visual/link1.bin': new Uint8Array(4),
      }),
    );
    expect(sw.FILES).toContain('./robots/panda/panda_arm_hand.urdf');
    expect(sw.FILES.filter((f) => f.includes('meshes'))).toEqual([]);
    expect(sw.ON_USE).toEqual([
      './robots/panda/franka_description/meshes/visual/link1.bin',
      `./${mesh}`,
    ]);
  });

  it('fetches past the HTTP cache, waits instead of taking over at install, and takes over on a message', () => {
    const source = serviceWorkerSource(BUILD);
    expect(source).toContain("new Request(f, { cache: 'reload' })");
    // skipWaiting only in the message handler, for the page's "Reload for the new version"
    expect(source.match(/skipWaiting\(\)/g)).toHaveLength(1);
    expect(source).toContain(
      `event.data.type === ${JSON.stringify(SKIP_WAITING_MESSAGE)}) self.skipWaiting()`,
    );
  });

  it('keeps a hostile file name a string: nothing but JSON goes into the template', () => {
    const evil = 'assets/x";self.pwned=1;"`${self.pwned=2}`</script>.js';
    const sw = load(serviceWorkerSource({ ...BUILD, [evil]: 'x' }));
    expect(sw.FILES).toContain(`./${evil}`);
    const self = { registration: { scope: 'https://example.org/' }, addEventListener() {} } as {
      pwned?: number;
    };
    runInContext(serviceWorkerSource({ [evil]: 'x' }), createContext({ self, URL }));
    expect(self.pwned).toBeUndefined();
  });
});

/**
 * The offline copy of the site: after `vite build`, a service worker (sw.js at the site's root)
 * that precaches every file of the build (the pages, scripts, styles and fonts), so that after one
 * visit the playground, the character page and every lesson open with no network, and that stays
 * right across deployments (issue 21, item 7).
 *
 *   version   the cache is `ik-<hash>`, the hash of every file's name AND contents (and of this
 *             template): a change of a page's text, with the same file names, is a new version.
 *   install   fetch every file of this build from the server, bypassing the browser's HTTP cache
 *             (`cache: 'reload'`): a copy the browser kept from before a deployment would mix
 *             the old build into the new one. No skipWaiting: the new worker waits while a page
 *             of the old build is open.
 *   message   `{ type: 'ik-skip-waiting' }` from a page (its "Reload for the new version"
 *             button, src/pages/updateNotice.ts): the waiting worker takes over now.
 *   activate  take over the open pages. The older builds' caches stay while a window that was
 *             open at the take-over is still open (its lazily loaded code, e.g. the .glb
 *             exporter, has names only the old build has); they are deleted at the first page
 *             load after those windows are gone. (The list is kept in the cache `ik:state`, as
 *             the worker is stopped when idle.)
 *   fetch     GET requests of this origin only. The bundled robots' meshes (ON_USE) are not
 *             precached: a mesh is cached when a page first fetches it. A page (navigation): the network first, else the
 *             cached page; offline, an address not cached keeps its folder: `lessons/` is the
 *             lessons' index, an unknown page redirects to the index of its folder (or the
 *             folder above), so that its relative paths stay right. Anything else: this build's
 *             cache, then an older build's still kept, then the network.
 *
 * The worker's text is generated here from a template with the build's data as JSON: nothing
 * from a URL or a page is evaluated. Pages register it (src/pages/serviceWorker.ts) only in a
 * build served over http(s); the dev server has no sw.js.
 */
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { join, relative, sep } from 'node:path';
import type { Plugin } from 'vite';

/** The worker's file name, at the root of the build (its scope is the whole site). */
export const SERVICE_WORKER_FILE = 'sw.js';

/** The message a page posts to the waiting worker to make it take over. */
export const SKIP_WAITING_MESSAGE = 'ik-skip-waiting';

/** The worker's code; CACHE and FILES are declared before it (JSON data only). */
const WORKER = `
// the previous builds' caches and the windows open when this build took over, kept in a cache
// of their own (a worker is stopped when idle, and its variables with it)
const STATE = 'ik:state';
const RETIRED = new URL('./ik-retired.json', self.registration.scope).href;
async function retired() {
  const r = await (await caches.open(STATE)).match(RETIRED);
  return r ? r.json() : { caches: [], clients: [] };
}
async function dropRetired() {
  const { caches: old, clients } = await retired();
  if (old.length === 0) return;
  if ((await Promise.all(clients.map((id) => self.clients.get(id)))).some((c) => c)) return;
  await Promise.all(old.map((k) => caches.delete(k)));
  await (await caches.open(STATE)).delete(RETIRED);
}
self.addEventListener('install', (event) => {
  // from the server, not from the HTTP cache (which may hold the previous build's pages)
  event.waitUntil(caches.open(CACHE)
    .then((c) => c.addAll(FILES.map((f) => new Request(f, { cache: 'reload' })))));
});
self.addEventListener('message', (event) => {
  if (event.data && event.data.type === ${JSON.stringify(SKIP_WAITING_MESSAGE)}) self.skipWaiting();
});
self.addEventListener('activate', (event) => {
  event.waitUntil((async () => {
    const old = (await caches.keys()).filter((k) => k.startsWith('ik-') && k !== CACHE);
    const open = await self.clients.matchAll({ type: 'window', includeUncontrolled: true });
    if (open.length === 0) await Promise.all(old.map((k) => caches.delete(k)));
    else {
      const state = JSON.stringify({ caches: old, clients: open.map((c) => c.id) });
      await (await caches.open(STATE)).put(RETIRED, new Response(state));
    }
    await self.clients.claim();
  })());
});
// this build's copy, else the newest older build's still kept
async function fromCaches(req) {
  const own = await (await caches.open(CACHE)).match(req);
  if (own) return own;
  const older = (await caches.keys()).filter((k) => k.startsWith('ik-') && k !== CACHE);
  for (const k of older.reverse()) {
    const r = await (await caches.open(k)).match(req);
    if (r) return r;
  }
  return undefined;
}
// offline: the cached page, else the index of its folder (or of a folder above, in the scope)
async function offlinePage(href) {
  const cache = await caches.open(CACHE);
  const url = new URL(href);
  // the query (a link's state) and the fragment aside
  url.search = '';
  url.hash = '';
  const page = await cache.match(url.href);
  if (page) return page;
  const scope = self.registration.scope;
  for (let dir = new URL('./', url).href; dir.startsWith(scope); ) {
    const index = new URL('index.html', dir).href;
    const r = await cache.match(index);
    // the folder itself (lessons/) is its index; any other address goes to the index, so that
    // the page's relative paths are those of its own folder
    if (r) return url.href === dir ? r : Response.redirect(index, 302);
    if (dir === scope) break;
    dir = new URL('../', dir).href;
  }
  return Response.error();
}
self.addEventListener('fetch', (event) => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== self.location.origin) return;
  if (req.mode === 'navigate') {
    // a page: the network's newest, else this build's copy (its query, the state of a link, aside)
    event.respondWith(fetch(req).catch(() => offlinePage(req.url)));
    // a page opens: the older builds' caches go once their windows are gone
    event.waitUntil(dropRetired());
    return;
  }
  event.respondWith(fromCaches(req).then((r) => r || fetch(req).then((res) => {
    // a robot's mesh is not precached: kept once it was used (ON_USE), so that it opens offline after
    const path = './' + new URL(req.url).pathname.slice(new URL(self.registration.scope).pathname.length);
    if (res.ok && ON_USE.includes(path)) {
      const copy = res.clone();
      event.waitUntil(caches.open(CACHE).then((c) => c.put(req, copy)));
    }
    return res;
  })));
});
`;

/** A file of the build: its contents as emitted (a chunk's code, an asset's source). */
export type BuildFile = string | Uint8Array;

/**
 * The cache version of a build: a hash of every file's name and contents (in name order) and
 * of the worker's code, so that any change of either makes a new cache.
 */
export function buildVersion(files: Readonly<Record<string, BuildFile>>): string {
  const h = createHash('sha256').update(WORKER);
  for (const name of Object.keys(files).sort()) {
    const digest = createHash('sha256').update(files[name]).digest('hex');
    h.update(`\0${name}\0${digest}`);
  }
  return h.digest('hex').slice(0, 16);
}

/**
 * Files not precached, cached when first fetched instead: the bundled robots' meshes (a few
 * hundred KB each robot, which only a visitor who opens that robot needs).
 */
export const ON_USE = /^robots\/[^/]+\/.*meshes\//;

/** The service worker's source for a build whose files (by path relative to the root) are `files`. */
export function serviceWorkerSource(files: Readonly<Record<string, BuildFile>>): string {
  const list = Object.keys(files).sort();
  const pre = list.filter((f) => !ON_USE.test(f)),
    onUse = list.filter((f) => ON_USE.test(f));
  return `// generated by build/serviceWorker.ts: the offline copy of this build
const CACHE = ${JSON.stringify(`ik-${buildVersion(files)}`)};
const FILES = ${JSON.stringify(['./', ...pre.map((f) => `./${f}`)])};
const ON_USE = ${JSON.stringify(onUse.map((f) => `./${f}`))};
${WORKER}`;
}

/** Every file under `dir` (public/: copied into the build as it is), by path relative to it. */
function publicFiles(dir: string): Record<string, BuildFile> {
  const files: Record<string, BuildFile> = {};
  if (!dir || !existsSync(dir)) return files;
  for (const e of readdirSync(dir, { recursive: true, withFileTypes: true })) {
    if (!e.isFile()) continue;
    const path = join(e.parentPath, e.name);
    files[relative(dir, path).split(sep).join('/')] = new Uint8Array(readFileSync(path));
  }
  return files;
}

/**
 * The Vite plugin: emits sw.js listing every other file of the build (the bundle, and public/'s
 * files, which Vite copies: the bundled robots), versioned by their contents.
 */
export function serviceWorker(): Plugin {
  let publicDir = '';
  return {
    name: 'ik-service-worker',
    apply: 'build',
    configResolved(config) {
      publicDir = config.publicDir;
    },
    // after Vite's own plugins, so that the HTML pages are in the bundle
    enforce: 'post',
    generateBundle: {
      // after every other plugin's generateBundle: the contents hashed are those written
      order: 'post',
      handler(_options, bundle) {
        const files: Record<string, BuildFile> = publicFiles(publicDir);
        for (const [name, out] of Object.entries(bundle)) {
          if (name === SERVICE_WORKER_FILE || name.endsWith('.map')) continue;
          files[name] = out.type === 'chunk' ? out.code : out.source;
        }
        this.emitFile({
          type: 'asset',
          fileName: SERVICE_WORKER_FILE,
          source: serviceWorkerSource(files),
        });
      },
    },
  };
}

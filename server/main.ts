/**
 * `npm run class -- --port 8775 --data ./class-data`: the live class server (README "Live class
 * sessions"). `npm run class -- backup <file> [--data DIR]` copies the database while it serves.
 * stdout carries one line, the URL, when the server is ready; everything else goes to stderr.
 */
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ClassServer, DEFAULT_TTL_MS, type ClassConfig } from './app.ts';
import { buildSite, staleReason } from './site.ts';
import { Store } from './store.ts';

const ROOT = fileURLToPath(new URL('..', import.meta.url));

export const USAGE = `usage: npm run class -- [--port N] [--data DIR] [--host ADDR] [--site DIR] [--no-build]
                      [--ttl-hours H | --ttl-seconds S]
       npm run class -- backup FILE [--data DIR]
  --port         the port (default 8775; 0 picks a free one, printed in the URL)
  --data         the folder of the SQLite database (default ./class-data)
  --host         the address to listen on (default 127.0.0.1: this machine only; 0.0.0.0 for the room's network)
  --site         the built site's folder (default dist/, built first when missing or older than the sources)
  --no-build     serve --site as it is, without building
  --no-site      serve the API and /ws only
  --ttl-hours    how long a session lives (default 12)
  REDIS_URL      (environment) share sessions with the other processes on this Redis`;

interface Args {
  command: 'serve' | 'backup';
  file?: string;
  port: number;
  data: string;
  host: string;
  site: string | null;
  build: boolean;
  ttlMs: number;
}

export function parseArgs(argv: string[]): Args {
  const a: Args = {
    command: 'serve',
    port: 8775,
    data: './class-data',
    host: '127.0.0.1',
    site: 'dist',
    build: true,
    ttlMs: DEFAULT_TTL_MS,
  };
  const rest = [...argv];
  if (rest[0] === 'backup') {
    rest.shift();
    a.command = 'backup';
    a.file = rest.shift();
    if (!a.file || a.file.startsWith('--'))
      throw new Error('backup: name the file to write (npm run class -- backup FILE)');
  }
  const value = (flag: string): string => {
    const v = rest.shift();
    if (v === undefined || v.startsWith('--')) throw new Error(`${flag}: needs a value`);
    return v;
  };
  const number = (flag: string, min: number, max: number): number => {
    const v = value(flag);
    const n = Number(v);
    if (!/^\d+(\.\d+)?$/.test(v) || n < min || n > max)
      throw new Error(`${flag}: must be a number from ${min} to ${max}, not '${v}'`);
    return n;
  };
  while (rest.length) {
    const flag = rest.shift()!;
    if (flag === '--port') a.port = number(flag, 0, 65535);
    else if (flag === '--data') a.data = value(flag);
    else if (flag === '--host') a.host = value(flag);
    else if (flag === '--site') a.site = value(flag);
    else if (flag === '--no-build') a.build = false;
    else if (flag === '--no-site') a.site = null;
    else if (flag === '--ttl-hours') a.ttlMs = number(flag, 0.001, 24 * 365) * 3600_000;
    else if (flag === '--ttl-seconds') a.ttlMs = number(flag, 1, 3600 * 24 * 365) * 1000;
    else if (flag === '--help' || flag === '-h') throw new Error(USAGE);
    else throw new Error(`unknown option '${flag}'\n${USAGE}`);
  }
  if (!Number.isInteger(a.port)) throw new Error(`--port: must be a whole number, not ${a.port}`);
  return a;
}

async function main(): Promise<void> {
  const args = parseArgs(process.argv.slice(2));
  if (args.command === 'backup') {
    const store = new Store(resolve(args.data));
    await store.backup(resolve(args.file!));
    store.close();
    console.error(`[class] backed up ${store.file} to ${resolve(args.file!)}`);
    return;
  }
  let siteDir: string | null = null;
  if (args.site) {
    siteDir = resolve(args.site);
    const why = args.build && siteDir === resolve(ROOT, 'dist') ? staleReason(ROOT, siteDir) : null;
    if (why) {
      console.error(`[class] building the site: ${why}`);
      buildSite(ROOT);
    }
  }
  const config: ClassConfig = {
    port: args.port,
    host: args.host,
    dataDir: resolve(args.data),
    siteDir,
    ttlMs: args.ttlMs,
    redisUrl: process.env.REDIS_URL || undefined,
  };
  const server = new ClassServer(config);
  const url = await server.listen();
  console.log(url);
  console.error(
    `[class] data in ${server.store.file}${config.redisUrl ? ', sharing sessions through Redis' : ''}`,
  );
  let stopping = false;
  const stop = (signal: string) => {
    if (stopping) return;
    stopping = true;
    console.error(`[class] ${signal}: closing`);
    server.close().then(
      () => {
        console.error('[class] closed');
        process.exit(0);
      },
      (e: unknown) => {
        console.error('[class] close failed', e);
        process.exit(1);
      },
    );
  };
  process.on('SIGTERM', () => stop('SIGTERM'));
  process.on('SIGINT', () => stop('SIGINT'));
}

main().catch((e: unknown) => {
  console.error(`[class] ${e instanceof Error ? e.message : String(e)}`);
  process.exit(1);
});

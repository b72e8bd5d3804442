/**
 * The class server under test: started as its own process (`node --import tsx server/main.ts`,
 * what `npm run class` runs) on port 0 with a temporary data folder, its URL read from the one
 * line it prints on stdout; and a small WebSocket client that queues what it receives.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import WebSocket from 'ws';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));

/** How long a server may take to print its URL (tsx compiles on start; the machine is shared). */
const START_TIMEOUT_MS = 30_000;

export interface Running {
  url: string;
  port: number;
  proc: ChildProcess;
  stderr: () => string;
  /** SIGTERM, and the exit code */
  stop(): Promise<number | null>;
}

export function tempDir(prefix = 'ik-class-'): string {
  return mkdtempSync(join(tmpdir(), prefix));
}

export function startServer(opts: {
  data: string;
  args?: string[];
  env?: Record<string, string>;
}): Promise<Running> {
  const args = [
    '--import',
    'tsx',
    'server/main.ts',
    '--port',
    '0',
    '--data',
    opts.data,
    '--no-site',
    ...(opts.args ?? []),
  ];
  const proc = spawn(process.execPath, args, {
    cwd: ROOT,
    env: { ...process.env, ...opts.env },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let out = '',
    err = '';
  proc.stderr!.on('data', (d: Buffer) => (err += d.toString()));
  const exited = new Promise<number | null>((ok) => proc.on('exit', (code) => ok(code)));
  return new Promise((ok, fail) => {
    const timer = setTimeout(
      () => fail(new Error(`the server printed no URL in ${START_TIMEOUT_MS} ms:\n${err}`)),
      START_TIMEOUT_MS,
    );
    proc.on('exit', (code) =>
      fail(new Error(`the server exited (${code}) before it was ready:\n${err}`)),
    );
    proc.stdout!.on('data', (d: Buffer) => {
      out += d.toString();
      const m = /^(http:\/\/127\.0\.0\.1:(\d+))\n/.exec(out);
      if (!m) return;
      clearTimeout(timer);
      ok({
        url: m[1],
        port: Number(m[2]),
        proc,
        stderr: () => err,
        stop: () => {
          if (proc.exitCode === null) proc.kill('SIGTERM');
          return exited;
        },
      });
    });
  });
}

export async function api(
  base: string,
  method: string,
  path: string,
  opts: { key?: string; body?: unknown; raw?: string } = {},
): Promise<{ status: number; json: any; text: string; headers: Headers }> {
  const headers: Record<string, string> = { 'content-type': 'application/json' };
  if (opts.key !== undefined) headers.authorization = `Bearer ${opts.key}`;
  const res = await fetch(base + path, {
    method,
    headers,
    body: opts.raw ?? (opts.body === undefined ? undefined : JSON.stringify(opts.body)),
  });
  const text = await res.text();
  let json: any = undefined;
  try {
    json = JSON.parse(text);
  } catch {
    /* not JSON: the CSV */
  }
  return { status: res.status, json, text, headers: res.headers };
}

export async function newSession(base: string): Promise<{ code: string; teacherKey: string }> {
  const r = await api(base, 'POST', '/api/sessions');
  if (r.status !== 201) throw new Error(`POST /api/sessions: ${r.status} ${r.text}`);
  return r.json;
}

/** A WebSocket client whose messages are queued and taken in order with next(). */
export class Client {
  readonly ws: WebSocket;
  readonly received: any[] = [];
  private waiters: { test: (m: any) => boolean; ok: (m: any) => void }[] = [];
  closed: { code: number; reason: string } | null = null;
  readonly opened: Promise<void>;

  constructor(base: string) {
    this.ws = new WebSocket(base.replace(/^http/, 'ws') + '/ws');
    this.opened = new Promise((ok, fail) => {
      this.ws.once('open', () => ok());
      this.ws.once('error', fail);
    });
    this.ws.on('message', (data) => {
      const m = JSON.parse(data.toString());
      this.received.push(m);
      const i = this.waiters.findIndex((w) => w.test(m));
      if (i >= 0) this.waiters.splice(i, 1)[0].ok(m);
    });
    this.ws.on('close', (code, reason) => (this.closed = { code, reason: reason.toString() }));
  }

  send(msg: unknown): void {
    this.ws.send(typeof msg === 'string' ? msg : JSON.stringify(msg));
  }

  /** The first message (received or to come) of this type and test, within `ms`. */
  next(type: string, ms = 5000, test: (m: any) => boolean = () => true): Promise<any> {
    const match = (m: any) => m.type === type && test(m);
    const have = this.received.find(match);
    if (have) {
      this.received.splice(this.received.indexOf(have), 1);
      return Promise.resolve(have);
    }
    return new Promise((ok, fail) => {
      const w = {
        test: match,
        ok: (m: any) => {
          clearTimeout(timer);
          this.received.splice(this.received.indexOf(m), 1);
          ok(m);
        },
      };
      const timer = setTimeout(() => {
        this.waiters.splice(this.waiters.indexOf(w), 1);
        fail(
          new Error(`no '${type}' message in ${ms} ms; received: ${JSON.stringify(this.received)}`),
        );
      }, ms);
      this.waiters.push(w);
    });
  }

  /** Resolves when the server has closed this socket. */
  whenClosed(): Promise<{ code: number; reason: string }> {
    if (this.closed) return Promise.resolve(this.closed);
    return new Promise((ok) =>
      this.ws.once('close', (code, reason) => ok({ code, reason: reason.toString() })),
    );
  }

  close(): void {
    this.ws.close();
  }
}

export async function student(
  base: string,
  code: string,
  name: string,
  resume?: string,
): Promise<{ c: Client; welcome: any }> {
  const c = new Client(base);
  await c.opened;
  c.send({ type: 'join', code, name, ...(resume ? { resume } : {}) });
  return { c, welcome: await c.next('welcome') };
}

export async function teacher(
  base: string,
  code: string,
  key: string,
): Promise<{ c: Client; watching: any }> {
  const c = new Client(base);
  await c.opened;
  c.send({ type: 'watch', code, key });
  return { c, watching: await c.next('watching') };
}

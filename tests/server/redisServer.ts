/**
 * Debian's redis-server for the tests of several class server processes (tests/server/redis.test.ts,
 * tests/e2e/class-redis.e2e.test.ts): is it installed, a free loopback port, and a server of the
 * test's own on it (no persistence). .ci/run installs redis-server; without it the tests are
 * skipped with MISSING, and under CI=true they fail with MISSING_CI.
 */
import { spawn, spawnSync, type ChildProcess } from 'node:child_process';
import { createServer } from 'node:net';

export const REDIS = process.env.REDIS_SERVER ?? 'redis-server';
export const haveRedis = spawnSync(REDIS, ['--version'], { encoding: 'utf8' }).status === 0;
export const ci = !!process.env.CI && !['0', 'false'].includes(process.env.CI.toLowerCase());
export const MISSING = `[server] No ${REDIS}: the Redis test is SKIPPED (apt-get install -y redis-server; under CI=true this fails).`;
export const MISSING_CI = `[server] No ${REDIS}, and CI is set: a missing redis-server fails the run (apt-get install -y redis-server).`;

export function freePort(): Promise<number> {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const port = (s.address() as { port: number }).port;
      s.close(() => ok(port));
    });
  });
}

export function startRedis(port: number): Promise<ChildProcess> {
  const proc = spawn(
    REDIS,
    ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'],
    {
      stdio: ['ignore', 'pipe', 'pipe'],
    },
  );
  return new Promise((ok, fail) => {
    let out = '';
    const timer = setTimeout(() => fail(new Error(`redis-server not ready:\n${out}`)), 15_000);
    proc.on('exit', (c) => fail(new Error(`redis-server exited (${c}):\n${out}`)));
    proc.stdout!.on('data', (d: Buffer) => {
      out += d.toString();
      if (out.includes('Ready to accept connections')) {
        clearTimeout(timer);
        ok(proc);
      }
    });
  });
}

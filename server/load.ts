/**
 * `npm run class:load -- --students 500`: a load run of the class server on this machine. It
 * starts a server (a process of its own, port 0, a temporary data folder, no site), joins N
 * simulated students to one session over WebSocket, makes P pushes one after another (each
 * waits until every student has it), then sends A answers at once, and prints
 *  - push latency: from just before the teacher's POST to each student's receipt (N·P samples),
 *  - answer round trip: from a student's send to its ack (A samples),
 *  - the server's resident memory (VmRSS, VmHWM from /proc) before the joins and at the end,
 * and checks that nothing was lost: every student got every push, in order, every answer was
 * acknowledged, and the summary counts them all. Bounded: at most MAX_STUDENTS students,
 * MAX_PUSHES pushes, and --timeout seconds in all; loopback addresses only (--url).
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import WebSocket from 'ws';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const MAX_STUDENTS = 2000;
const MAX_PUSHES = 1000;
const MAX_TIMEOUT_S = 600;
/** The goal of issue 22 on this 2-core machine. */
const GOAL_P95_PUSH_MS = 200;
/** Students joined at once (the rest wait): a burst of connections within the listen backlog. */
const JOIN_BATCH = 50;
/** A push that has not reached every student in this time is counted as lost. */
const PUSH_WAIT_MS = 10_000;

interface Options {
  students: number;
  pushes: number;
  answers: number;
  timeoutS: number;
  url: string | null;
}

function parse(argv: string[]): Options {
  const o: Options = { students: 500, pushes: 50, answers: -1, timeoutS: 120, url: null };
  const int = (flag: string, v: string | undefined, max: number) => {
    const n = Number(v);
    if (!v || !/^\d+$/.test(v) || n < 1 || n > max)
      throw new Error(`${flag}: a whole number from 1 to ${max}, not '${v}'`);
    return n;
  };
  for (let i = 0; i < argv.length; i++) {
    const f = argv[i];
    if (f === '--students') o.students = int(f, argv[++i], MAX_STUDENTS);
    else if (f === '--pushes') o.pushes = int(f, argv[++i], MAX_PUSHES);
    else if (f === '--answers') o.answers = int(f, argv[++i], 10 * MAX_STUDENTS);
    else if (f === '--timeout') o.timeoutS = int(f, argv[++i], MAX_TIMEOUT_S);
    else if (f === '--url') o.url = argv[++i];
    else
      throw new Error(
        `unknown option '${f}' (--students N --pushes P --answers A --timeout S --url URL)`,
      );
  }
  if (o.answers < 0) o.answers = o.students;
  if (o.url) {
    const host = new URL(o.url).hostname;
    if (!/^(127\.\d+\.\d+\.\d+|localhost|\[::1\])$/.test(host))
      throw new Error(`--url: loopback addresses only, not ${host}`);
  }
  return o;
}

/** The nearest-rank percentile of sorted samples. */
export function percentile(sorted: number[], p: number): number {
  if (!sorted.length) return NaN;
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil((p / 100) * sorted.length) - 1))];
}

function memory(pid: number | undefined): { rss: number; hwm: number } | null {
  if (!pid) return null;
  try {
    const s = readFileSync(`/proc/${pid}/status`, 'utf8');
    const kb = (k: string) => Number(new RegExp(`^${k}:\\s+(\\d+) kB`, 'm').exec(s)?.[1] ?? NaN);
    return { rss: kb('VmRSS') / 1024, hwm: kb('VmHWM') / 1024 };
  } catch {
    return null;
  }
}

/** The server this run started, stopped however the run ends. */
let child: ChildProcess | null = null;

function startServer(data: string): Promise<{ url: string; proc: ChildProcess }> {
  const proc = (child = spawn(
    process.execPath,
    ['--import', 'tsx', 'server/main.ts', '--port', '0', '--data', data, '--no-site'],
    {
      cwd: ROOT,
      stdio: ['ignore', 'pipe', 'inherit'],
    },
  ));
  return new Promise((ok, fail) => {
    let out = '';
    proc.on('exit', (c) => fail(new Error(`the server exited (${c})`)));
    proc.stdout!.on('data', (d: Buffer) => {
      out += d.toString();
      const m = /^(http:\/\/\S+)\n/.exec(out);
      if (m) ok({ url: m[1], proc });
    });
  });
}

interface Sim {
  ws: WebSocket;
  pushes: number[]; // seq received, in order
  acks: Set<string>;
}

async function run(o: Options): Promise<boolean> {
  let data: string | null = null;
  let server: { url: string; proc: ChildProcess | null };
  if (o.url) server = { url: o.url, proc: null };
  else {
    data = mkdtempSync(join(tmpdir(), 'ik-class-load-'));
    server = await startServer(data);
  }
  const pid = server.proc?.pid;
  const sims: Sim[] = [];
  try {
    const created = await fetch(`${server.url}/api/sessions`, { method: 'POST' });
    const { code, teacherKey } = (await created.json()) as { code: string; teacherKey: string };
    const memBefore = memory(pid);

    const sent = new Map<number, number>(); // push seq → time its POST was made
    const pushLatency: number[] = [];
    const answerSent = new Map<string, number>();
    const answerRtt: number[] = [];
    let waitingPush: { seq: number; left: number; done: () => void } | null = null;
    let answersLeft = 0,
      answersDone: () => void = () => {};

    const tJoin = performance.now();
    for (let b = 0; b < o.students; b += JOIN_BATCH) {
      const batch = [];
      for (let i = b; i < Math.min(o.students, b + JOIN_BATCH); i++) {
        batch.push(
          new Promise<void>((ok, fail) => {
            const sim: Sim = {
              ws: new WebSocket(server.url.replace(/^http/, 'ws') + '/ws'),
              pushes: [],
              acks: new Set(),
            };
            sims.push(sim);
            sim.ws.on('error', fail);
            sim.ws.on('open', () =>
              sim.ws.send(JSON.stringify({ type: 'join', code, name: `student ${i + 1}` })),
            );
            sim.ws.on('message', (raw: Buffer) => {
              const now = performance.now();
              const m = JSON.parse(raw.toString()) as { type: string; seq?: number; id?: string };
              if (m.type === 'welcome') ok();
              else if (m.type === 'push') {
                sim.pushes.push(m.seq!);
                pushLatency.push(now - sent.get(m.seq!)!);
                if (waitingPush && m.seq === waitingPush.seq && --waitingPush.left === 0)
                  waitingPush.done();
              } else if (m.type === 'ack') {
                sim.acks.add(m.id!);
                answerRtt.push(now - answerSent.get(m.id!)!);
                if (--answersLeft === 0) answersDone();
              } else if (m.type === 'error') fail(new Error(JSON.stringify(m)));
            });
          }),
        );
      }
      await Promise.all(batch);
    }
    const joinMs = performance.now() - tJoin;
    const memJoined = memory(pid);

    for (let p = 1; p <= o.pushes; p++) {
      const all = new Promise<void>((ok) => (waitingPush = { seq: p, left: o.students, done: ok }));
      sent.set(p, performance.now());
      const r = await fetch(`${server.url}/api/sessions/${code}/push`, {
        method: 'POST',
        headers: { authorization: `Bearer ${teacherKey}`, 'content-type': 'application/json' },
        body: JSON.stringify({
          page: 'playground',
          state: `?preset=arm3&goal=${(p / 10).toFixed(1)},0.5,0`,
        }),
      });
      if (r.status !== 200) throw new Error(`push ${p}: ${r.status} ${await r.text()}`);
      await Promise.race([all, new Promise((ok) => setTimeout(ok, PUSH_WAIT_MS))]);
    }

    const allAcked = new Promise<void>((ok) => (answersDone = ok));
    answersLeft = o.answers;
    for (let a = 0; a < o.answers; a++) {
      const sim = sims[a % o.students];
      const round = Math.floor(a / o.students);
      const id = `load-${a}`;
      answerSent.set(id, performance.now());
      sim.ws.send(
        JSON.stringify({
          type: 'answer',
          id,
          exercise: `load-${round + 1}`,
          kind: 'numeric',
          value: a / 7,
          correct: a % 3 === 0,
        }),
      );
    }
    await Promise.race([allAcked, new Promise((ok) => setTimeout(ok, PUSH_WAIT_MS))]);
    const memEnd = memory(pid);

    const summary = (await (
      await fetch(`${server.url}/api/sessions/${code}/summary`, {
        headers: { authorization: `Bearer ${teacherKey}` },
      })
    ).json()) as { students: number; exercises: Record<string, { answered: number }> };
    const counted = Object.values(summary.exercises).reduce((s, e) => s + e.answered, 0);

    const inOrder = sims.every(
      (s) => s.pushes.length === o.pushes && s.pushes.every((q, i) => q === i + 1),
    );
    const lostPushes = o.students * o.pushes - sims.reduce((n, s) => n + s.pushes.length, 0);
    const lostAnswers = o.answers - sims.reduce((n, s) => n + s.acks.size, 0);
    pushLatency.sort((a, b) => a - b);
    answerRtt.sort((a, b) => a - b);
    const ms = (v: number) => `${v.toFixed(1)} ms`;
    const mb = (m: { rss: number; hwm: number } | null) =>
      m ? `${m.rss.toFixed(0)} MB (peak ${m.hwm.toFixed(0)} MB)` : 'n/a (--url)';
    const p95 = percentile(pushLatency, 95);
    console.log(
      `class server load: ${o.students} students in one session, ${o.pushes} pushes, ${o.answers} answers (${server.url})`,
    );
    console.log(`  joined in ${ms(joinMs)}`);
    console.log(
      `  push latency       p50 ${ms(percentile(pushLatency, 50))}  p95 ${ms(p95)}  p99 ${ms(percentile(pushLatency, 99))}  max ${ms(pushLatency.at(-1) ?? NaN)}  (${pushLatency.length} receipts)`,
    );
    console.log(
      `  answer round trip  p50 ${ms(percentile(answerRtt, 50))}  p95 ${ms(percentile(answerRtt, 95))}  p99 ${ms(percentile(answerRtt, 99))}  max ${ms(answerRtt.at(-1) ?? NaN)}  (${answerRtt.length} acks, sent at once)`,
    );
    console.log(
      `  server memory      before joins ${mb(memBefore)}; joined ${mb(memJoined)}; end ${mb(memEnd)}`,
    );
    console.log(
      `  lost               pushes ${lostPushes}, answers ${lostAnswers}; pushes in order: ${inOrder ? 'yes' : 'NO'}; summary counts ${counted} of ${o.answers} answers, ${summary.students} students`,
    );
    console.log(
      `  goal p95 push ≤ ${GOAL_P95_PUSH_MS} ms: ${p95 <= GOAL_P95_PUSH_MS ? 'met' : 'MISSED'}`,
    );
    return (
      lostPushes === 0 &&
      lostAnswers === 0 &&
      inOrder &&
      counted === o.answers &&
      summary.students === o.students
    );
  } finally {
    for (const s of sims) s.ws.terminate();
    if (server.proc) {
      const exited = new Promise((ok) => server.proc!.once('exit', ok));
      server.proc.kill('SIGTERM');
      await exited;
    }
    if (data) rmSync(data, { recursive: true, force: true });
  }
}

const opts = parse(process.argv.slice(2));
const deadline = setTimeout(() => {
  console.error(`class:load: not done in ${opts.timeoutS} s; stopping`);
  child?.kill('SIGKILL');
  process.exit(2);
}, opts.timeoutS * 1000);
run(opts).then(
  (ok) => {
    clearTimeout(deadline);
    process.exit(ok ? 0 : 1);
  },
  (e: unknown) => {
    console.error(`class:load: ${e instanceof Error ? e.message : String(e)}`);
    process.exit(1);
  },
);

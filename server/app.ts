/**
 * The class server: one HTTP server on one port that answers the teacher's JSON API under
 * /api/, upgrades /ws to the WebSocket protocol of students and teachers, and serves the built
 * site for every other GET. The routes and messages are listed, with their schemas, in the
 * README ("Live class sessions"); the schemas themselves are in schema.ts.
 */
import { randomBytes } from 'node:crypto';
import { createServer, type IncomingMessage, type Server, type ServerResponse } from 'node:http';
import type { AddressInfo } from 'node:net';
import { WebSocketServer, type WebSocket } from 'ws';
import { answersCsv } from './csv.ts';
import { Hub } from './hub.ts';
import { JoinLimiter } from './limits.ts';
import {
  clientMsg,
  code as codeSchema,
  createBody,
  MAX_MESSAGE_BYTES,
  paceBody,
  parseMessage,
  pushBody,
  revealBody,
  SchemaError,
  snapshotBody,
  type AnswerMsg,
  type ClientMsg,
  type SnapshotMsg,
} from './schema.ts';
import { serveStatic } from './site.ts';
import { hashKey, Store } from './store.ts';

export interface ClassConfig {
  port: number;
  host: string;
  dataDir: string;
  /** the built site's folder; null serves no site (the API and /ws only) */
  siteDir: string | null;
  /** how long a session lives after it is created */
  ttlMs: number;
  redisUrl?: string;
}

/** A session lasts a school day unless --ttl-hours says otherwise. */
export const DEFAULT_TTL_MS = 12 * 3600_000;
/** How often expired sessions are deleted. */
export const PURGE_INTERVAL_MS = 60_000;
/** WebSocket close code when the server stops (RFC 6455 1001 "going away"). */
const GOING_AWAY = 1001;
/** Our close codes (4000–4999 are the application's): a refused join, a refused message. */
export const CLOSE_REFUSED = 4000;
export const CLOSE_RATE_LIMITED = 4429;

class HttpError extends Error {
  constructor(
    readonly status: number,
    message: string,
    readonly headers: Record<string, string> = {},
  ) {
    super(message);
  }
}

function send(
  res: ServerResponse,
  status: number,
  body: unknown,
  headers: Record<string, string> = {},
): void {
  const text = JSON.stringify(body);
  res.writeHead(status, {
    'content-type': 'application/json; charset=utf-8',
    'content-length': Buffer.byteLength(text),
    'cache-control': 'no-store',
    ...headers,
  });
  res.end(text);
}

async function readJson(req: IncomingMessage): Promise<unknown> {
  const chunks: Buffer[] = [];
  let size = 0;
  for await (const chunk of req as AsyncIterable<Buffer>) {
    size += chunk.length;
    if (size > MAX_MESSAGE_BYTES)
      throw new HttpError(413, `body: must be at most ${MAX_MESSAGE_BYTES} bytes`);
    chunks.push(chunk);
  }
  const text = Buffer.concat(chunks).toString('utf8');
  if (text.trim() === '') return {};
  try {
    return JSON.parse(text);
  } catch {
    throw new HttpError(400, 'body: must be JSON');
  }
}

function check<T>(schema: (v: unknown, f: string) => T, value: unknown): T {
  try {
    return schema(value, '');
  } catch (e) {
    if (e instanceof SchemaError) throw new HttpError(400, e.message);
    throw e;
  }
}

function remote(req: IncomingMessage): string {
  return req.socket.remoteAddress ?? 'unknown';
}

/** A student page keeps at most this many Snapshot requests open (the oldest is forgotten). */
export const SNAPSHOTS_OPEN_MAX = 4;

interface Conn {
  ws: WebSocket;
  addr: string;
  /** the Snapshot requests sent to this socket and not yet answered (in memory only) */
  snapshots: string[];
  role:
    | { kind: 'student'; code: string; id: number; name: string }
    | { kind: 'teacher'; code: string }
    | null;
}

function wsError(ws: WebSocket, error: string, message: string, extra: object = {}): void {
  ws.send(JSON.stringify({ type: 'error', error, message, ...extra }));
}

export class ClassServer {
  readonly store: Store;
  readonly hub = new Hub();
  readonly limiter = new JoinLimiter();
  private readonly http: Server;
  private readonly wss: WebSocketServer;
  private purgeTimer: NodeJS.Timeout | null = null;
  private closing = false;
  private readonly conns = new WeakMap<WebSocket, Conn>();

  constructor(readonly config: ClassConfig) {
    this.store = new Store(config.dataDir);
    // a Snapshot's request reaching one student's socket (from this process or through Redis) is
    // noted on it: the page may answer that request, and only once
    this.hub.onTargeted = (ws, text) => {
      const conn = this.conns.get(ws);
      const m = JSON.parse(text) as { type: string; request?: string };
      if (!conn || m.type !== 'snapshot' || !m.request) return;
      conn.snapshots.push(m.request);
      if (conn.snapshots.length > SNAPSHOTS_OPEN_MAX) conn.snapshots.shift();
    };
    this.http = createServer((req, res) => {
      this.route(req, res).catch((e: unknown) => {
        if (e instanceof HttpError) return send(res, e.status, { error: e.message }, e.headers);
        console.error('[class]', e);
        send(res, 500, { error: 'internal error' });
      });
    });
    this.wss = new WebSocketServer({ noServer: true, maxPayload: MAX_MESSAGE_BYTES });
    this.http.on('upgrade', (req, socket, head) => {
      const path = new URL(req.url ?? '/', 'http://x').pathname;
      if (path !== '/ws' || this.closing) {
        socket.end('HTTP/1.1 404 Not Found\r\nConnection: close\r\n\r\n');
        return;
      }
      this.wss.handleUpgrade(req, socket, head, (ws) => this.connection(ws, req));
    });
  }

  /** Listen; resolves with the URL (the real port when config.port is 0). */
  async listen(): Promise<string> {
    await this.hub.start(this.config.redisUrl);
    this.store.purgeExpired();
    this.purgeTimer = setInterval(() => this.store.purgeExpired(), PURGE_INTERVAL_MS);
    this.purgeTimer.unref();
    await new Promise<void>((ok, fail) => {
      this.http.once('error', fail);
      this.http.listen(this.config.port, this.config.host, () => ok());
    });
    const { port } = this.http.address() as AddressInfo;
    const host = this.config.host.includes(':') ? `[${this.config.host}]` : this.config.host;
    return `http://${host}:${port}`;
  }

  /** Close every socket, stop listening, fold the WAL into the database and close it. */
  async close(): Promise<void> {
    if (this.closing) return;
    this.closing = true;
    if (this.purgeTimer) clearInterval(this.purgeTimer);
    for (const ws of this.wss.clients) ws.close(GOING_AWAY, 'server stopping');
    const closed = new Promise<void>((ok) => this.http.close(() => ok()));
    this.http.closeAllConnections();
    // sockets that do not answer the close handshake promptly are cut
    setTimeout(() => this.wss.clients.forEach((ws) => ws.terminate()), 1000).unref();
    await closed;
    await new Promise<void>((ok) => this.wss.close(() => ok()));
    await this.hub.close();
    this.store.close();
  }

  // ---- HTTP ----------------------------------------------------------------------------------

  private async route(req: IncomingMessage, res: ServerResponse): Promise<void> {
    const url = new URL(req.url ?? '/', 'http://x');
    const parts = url.pathname.split('/').filter(Boolean);
    if (parts[0] !== 'api') {
      if (req.method !== 'GET' && req.method !== 'HEAD')
        throw new HttpError(405, 'method not allowed');
      if (this.config.siteDir && serveStatic(this.config.siteDir, req, res, url.pathname)) return;
      res.writeHead(404, { 'content-type': 'text/plain; charset=utf-8' }).end('not found\n');
      return;
    }
    const method = req.method ?? 'GET';
    if (parts.length === 2 && parts[1] === 'sessions' && method === 'POST') {
      check(createBody, await readJson(req));
      const s = this.store.createSession(this.config.ttlMs);
      return send(res, 201, s);
    }
    if (parts[1] !== 'sessions' || parts.length < 3 || parts.length > 4)
      throw new HttpError(404, 'no such route');
    const code = parts[2].toUpperCase();
    const action = parts[3] ?? '';
    const routes: Record<string, string> = {
      '': 'GET',
      push: 'POST',
      pace: 'POST',
      reveal: 'POST',
      snapshot: 'POST',
      summary: 'GET',
      'answers.csv': 'GET',
    };
    if (!(action in routes)) throw new HttpError(404, 'no such route');
    if (routes[action] !== method)
      throw new HttpError(405, `${method} is not allowed here: use ${routes[action]}`, {
        allow: routes[action],
      });
    if (action === '') return this.probe(req, res, code);
    this.authorize(req, code);
    if (action === 'push') {
      const body = check(pushBody, await readJson(req));
      const p = this.store.push(code, body);
      const delivered = this.hub.publish(code, 'students', { type: 'push', ...p });
      this.hub.publish(code, 'teachers', { type: 'pushed', ...p });
      return send(res, 200, { ...p, delivered });
    }
    if (action === 'pace') {
      const pace = check(paceBody, await readJson(req));
      this.store.setPace(code, pace);
      this.hub.publish(code, 'students', { type: 'pace', ...pace });
      return send(res, 200, pace);
    }
    if (action === 'reveal') {
      const { exercise } = check(revealBody, await readJson(req));
      const msg =
        exercise === undefined ? { type: 'reveal', exercise: null } : this.reveal(code, exercise);
      this.hub.publish(code, 'students', msg);
      return send(res, 200, msg);
    }
    if (action === 'snapshot') {
      const { student } = check(snapshotBody, await readJson(req));
      if (!this.store.students(code).some((s) => s.id === student))
        throw new HttpError(404, `student: no student ${student} has joined this session`);
      // 16 random bytes: the dashboard matches the answer to its request by this id
      const request = randomBytes(16).toString('base64url');
      const delivered = this.hub.publish(code, 'students', { type: 'snapshot', request }, student);
      return send(res, 202, { request, student, delivered });
    }
    if (action === 'summary') return send(res, 200, this.store.summary(code));
    const csv = answersCsv(this.store.answers(code));
    res.writeHead(200, {
      'content-type': 'text/csv; charset=utf-8',
      'content-disposition': `attachment; filename="answers-${code}.csv"`,
      'cache-control': 'no-store',
    });
    res.end(csv);
  }

  /**
   * What the class is shown of one exercise's answers: each student's latest counted once (the
   * summary's), with no names and no marks (`correct` is left out: the class sees how it split
   * before it is told which answer is right).
   */
  private reveal(code: string, exercise: string): object {
    const e = this.store.summary(code).exercises[exercise];
    return {
      type: 'reveal',
      exercise,
      answered: e?.answered ?? 0,
      ...(e?.choices ? { choices: e.choices } : {}),
      ...(e?.values ? { values: e.values } : {}),
    };
  }

  /** GET /api/sessions/:code — is there an open session of this code? (counts as a join for the limit) */
  private probe(req: IncomingMessage, res: ServerResponse, code: string): void {
    const wait = this.limiter.retryAfter(remote(req));
    if (wait > 0)
      throw new HttpError(429, 'too many wrong codes: wait', {
        'retry-after': String(Math.ceil(wait / 1000)),
      });
    const s = this.validCode(code) ? this.store.session(code) : null;
    if (!s) {
      this.limiter.miss(remote(req));
      throw new HttpError(404, 'no open session has this code');
    }
    send(res, 200, { code: s.code, expiresAt: new Date(s.expiresAt).toISOString(), pace: s.pace });
  }

  private validCode(code: string): boolean {
    try {
      codeSchema(code, 'code');
      return true;
    } catch {
      return false;
    }
  }

  /**
   * 401 without a bearer key or with a key that opens no session; 403 with another session's
   * key; 410 when the session has expired. Keys are compared as SHA-256 digests in constant time.
   */
  private authorize(req: IncomingMessage, code: string): void {
    const m = /^Bearer ([A-Za-z0-9_-]{1,128})$/.exec(req.headers.authorization ?? '');
    const challenge = { 'www-authenticate': 'Bearer realm="class"' };
    if (!m) throw new HttpError(401, 'Authorization: Bearer <teacherKey> is required', challenge);
    if (this.store.keyMatches(code, m[1])) {
      if (!this.store.session(code)) throw new HttpError(410, 'this session has expired');
      return;
    }
    if (this.store.codeForKeyHash(hashKey(m[1])) !== null)
      throw new HttpError(403, "this key is another session's");
    throw new HttpError(401, 'this key opens no session', challenge);
  }

  // ---- WebSocket -----------------------------------------------------------------------------

  private connection(ws: WebSocket, req: IncomingMessage): void {
    const conn: Conn = { ws, addr: remote(req), role: null, snapshots: [] };
    this.conns.set(ws, conn);
    ws.on('message', (data: Buffer, isBinary) => {
      try {
        this.message(conn, data, isBinary);
      } catch (e) {
        console.error('[class]', e);
        wsError(ws, 'internal', 'the server could not handle this message');
      }
    });
    ws.on('close', () => {
      const role = conn.role;
      if (!role) return;
      if (role.kind === 'teacher') return this.hub.remove(role.code, 'teachers', ws);
      this.hub.remove(role.code, 'students', ws, role.id);
      if (!this.closing) {
        this.hub.publish(role.code, 'teachers', {
          type: 'left',
          student: { id: role.id, name: role.name },
        });
      }
    });
    ws.on('error', () => ws.terminate());
  }

  private message(conn: Conn, data: Buffer, isBinary: boolean): void {
    if (isBinary) return wsError(conn.ws, 'invalid', 'message: must be JSON text');
    let msg: ClientMsg;
    try {
      msg = parseMessage(data.toString('utf8'), clientMsg);
    } catch (e) {
      if (e instanceof SchemaError) return wsError(conn.ws, 'invalid', e.message);
      throw e;
    }
    if (msg.type === 'answer') return this.answer(conn, msg);
    if (msg.type === 'snapshot') return this.snapshot(conn, msg);
    if (conn.role) return wsError(conn.ws, 'invalid', 'type: this socket has joined already');
    if (msg.type === 'join') this.join(conn, msg);
    else this.watch(conn, msg);
  }

  /** A student joins: limited per address when codes are wrong; a resume token is the same student. */
  private join(conn: Conn, msg: Extract<ClientMsg, { type: 'join' }>): void {
    const { ws, addr } = conn;
    const wait = this.limiter.retryAfter(addr);
    if (wait > 0) {
      wsError(ws, 'rate-limited', 'too many wrong codes: wait', {
        retryAfter: Math.ceil(wait / 1000),
      });
      return ws.close(CLOSE_RATE_LIMITED, 'rate limited');
    }
    const s = this.store.session(msg.code);
    if (!s) {
      this.limiter.miss(addr);
      wsError(ws, 'unknown-code', 'no open session has this code');
      return ws.close(CLOSE_REFUSED, 'unknown code');
    }
    const { student, resumed } = this.store.join(s.code, msg.name, msg.resume);
    conn.role = { kind: 'student', code: s.code, id: student.id, name: student.name };
    this.hub.add(s.code, 'students', ws, student.id);
    const { name, resume } = student;
    ws.send(
      JSON.stringify({
        type: 'welcome',
        code: s.code,
        name,
        resume,
        resumed,
        push: s.lastPush,
        pace: s.pace,
      }),
    );
    this.hub.publish(s.code, 'teachers', {
      type: 'joined',
      student: { id: student.id, name },
      resumed,
    });
  }

  /** A teacher's dashboard watches its session: the key in the message, never in the URL. */
  private watch(conn: Conn, msg: Extract<ClientMsg, { type: 'watch' }>): void {
    const { ws } = conn;
    const s = this.store.session(msg.code);
    if (!s || !this.store.keyMatches(s.code, msg.key)) {
      wsError(ws, 'unauthorized', 'this key does not open this session');
      return ws.close(CLOSE_REFUSED, 'unauthorized');
    }
    conn.role = { kind: 'teacher', code: s.code };
    this.hub.add(s.code, 'teachers', ws);
    ws.send(
      JSON.stringify({
        type: 'watching',
        code: s.code,
        expiresAt: new Date(s.expiresAt).toISOString(),
        students: this.store.students(s.code),
        summary: this.store.summary(s.code),
        push: s.lastPush,
        pace: s.pace,
      }),
    );
  }

  /**
   * A student page answers a Snapshot request made of it: relayed to the teachers, not stored.
   * A request this socket was not sent (or has answered) is refused.
   */
  private snapshot(conn: Conn, msg: SnapshotMsg): void {
    const { ws, role } = conn;
    if (role?.kind !== 'student')
      return wsError(ws, 'invalid', 'type: join as a student before sending a snapshot');
    const i = conn.snapshots.indexOf(msg.request);
    if (i < 0) return wsError(ws, 'invalid', 'request: no snapshot was asked of this page with it');
    conn.snapshots.splice(i, 1);
    this.hub.publish(role.code, 'teachers', {
      type: 'snapshot',
      request: msg.request,
      student: { id: role.id, name: role.name },
      page: msg.page,
      ...(msg.state === undefined ? {} : { state: msg.state }),
      at: Date.now(),
    });
  }

  /** An answer is stored, acknowledged, and (the first time its id is seen) shown to the teachers. */
  private answer(conn: Conn, msg: AnswerMsg): void {
    const { ws, role } = conn;
    if (role?.kind !== 'student')
      return wsError(ws, 'invalid', 'type: join as a student before answering');
    if (!this.store.session(role.code)) return wsError(ws, 'expired', 'this session has expired');
    const at = Date.now();
    const student = { id: role.id, name: role.name };
    const { exercise, kind, value, correct } = msg;
    const fresh = this.store.answer(role.code, {
      student,
      clientId: msg.id,
      exercise,
      kind,
      value,
      correct,
      at,
    });
    ws.send(JSON.stringify({ type: 'ack', id: msg.id, duplicate: !fresh }));
    if (fresh)
      this.hub.publish(role.code, 'teachers', {
        type: 'answer',
        student,
        exercise,
        kind,
        value,
        correct,
        at,
      });
  }
}

/**
 * Fan-out: who is connected to which session in this process, and delivery of one message to a
 * session's students or its teachers. A message is serialised once and sent to every socket.
 *
 * With REDIS_URL the hub also publishes each message on one Redis channel and delivers what the
 * other processes publish, so that a push made on one process reaches the students connected to
 * another (README "Past one machine"). Each message carries its process's id; a process ignores
 * its own (it has delivered them already).
 */
import { randomUUID } from 'node:crypto';
import { Redis } from 'ioredis';
import type { WebSocket } from 'ws';

export type Audience = 'students' | 'teachers';

/** The Redis channel every process of a deployment shares. */
export const CHANNEL = 'ik-class';

interface Envelope {
  o: string; // the publishing process
  c: string; // session code
  a: Audience;
  m: string; // the message, as JSON text
  s?: number; // one student only (a Snapshot's request), by id
}

interface Room {
  students: Set<WebSocket>;
  teachers: Set<WebSocket>;
  /** the students' sockets by student id (a student may have several tabs open) */
  byId: Map<number, Set<WebSocket>>;
}

export class Hub {
  readonly id = randomUUID();
  private readonly rooms = new Map<string, Room>();
  private pub: Redis | null = null;
  /** Told of each message sent to one student's socket (the server notes a Snapshot's request there). */
  onTargeted: ((ws: WebSocket, text: string) => void) | null = null;
  private sub: Redis | null = null;

  /** Connect to Redis (when a URL is given) and start listening to the other processes. */
  async start(redisUrl: string | undefined): Promise<void> {
    if (!redisUrl) return;
    const opts = { lazyConnect: true, maxRetriesPerRequest: 3 };
    this.pub = new Redis(redisUrl, opts);
    this.sub = new Redis(redisUrl, opts);
    await Promise.all([this.pub.connect(), this.sub.connect()]);
    this.sub.on('message', (_channel: string, text: string) => {
      let env: Envelope;
      try {
        env = JSON.parse(text) as Envelope;
      } catch {
        return;
      }
      if (env.o !== this.id) this.deliver(env.c, env.a, env.m, env.s);
    });
    await this.sub.subscribe(CHANNEL);
  }

  /** A socket joins a session's students (with its student id) or its teachers. */
  add(code: string, audience: Audience, ws: WebSocket, student?: number): void {
    let room = this.rooms.get(code);
    if (!room)
      this.rooms.set(code, (room = { students: new Set(), teachers: new Set(), byId: new Map() }));
    room[audience].add(ws);
    if (student !== undefined) {
      let mine = room.byId.get(student);
      if (!mine) room.byId.set(student, (mine = new Set()));
      mine.add(ws);
    }
  }

  remove(code: string, audience: Audience, ws: WebSocket, student?: number): void {
    const room = this.rooms.get(code);
    if (!room) return;
    room[audience].delete(ws);
    if (student !== undefined) {
      const mine = room.byId.get(student);
      mine?.delete(ws);
      if (mine?.size === 0) room.byId.delete(student);
    }
    if (room.students.size === 0 && room.teachers.size === 0) this.rooms.delete(code);
  }

  /** Sockets of this process in a session. */
  count(code: string, audience: Audience): number {
    return this.rooms.get(code)?.[audience].size ?? 0;
  }

  /**
   * Send `msg` to a session's students or teachers (or to one student's sockets, by id), here and
   * (with Redis) in every other process. Answers how many sockets of this process it was sent to.
   */
  publish(code: string, audience: Audience, msg: object, student?: number): number {
    const text = JSON.stringify(msg);
    const n = this.deliver(code, audience, text, student);
    if (this.pub) {
      const env: Envelope = {
        o: this.id,
        c: code,
        a: audience,
        m: text,
        ...(student === undefined ? {} : { s: student }),
      };
      this.pub.publish(CHANNEL, JSON.stringify(env)).catch((e: unknown) => {
        console.error(`[class] redis publish failed: ${String(e)}`);
      });
    }
    return n;
  }

  private deliver(code: string, audience: Audience, text: string, student?: number): number {
    const room = this.rooms.get(code);
    if (!room) return 0;
    const to =
      student === undefined ? room[audience] : (room.byId.get(student) ?? new Set<WebSocket>());
    let n = 0;
    for (const ws of to) {
      if (ws.readyState === ws.OPEN) {
        if (student !== undefined) this.onTargeted?.(ws, text);
        ws.send(text);
        n++;
      }
    }
    return n;
  }

  async close(): Promise<void> {
    await Promise.all([this.pub?.quit(), this.sub?.quit()].filter(Boolean));
  }
}

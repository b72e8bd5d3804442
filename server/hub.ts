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
}

export class Hub {
  readonly id = randomUUID();
  private readonly rooms = new Map<string, Record<Audience, Set<WebSocket>>>();
  private pub: Redis | null = null;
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
      if (env.o !== this.id) this.deliver(env.c, env.a, env.m);
    });
    await this.sub.subscribe(CHANNEL);
  }

  add(code: string, audience: Audience, ws: WebSocket): void {
    let room = this.rooms.get(code);
    if (!room) this.rooms.set(code, (room = { students: new Set(), teachers: new Set() }));
    room[audience].add(ws);
  }

  remove(code: string, audience: Audience, ws: WebSocket): void {
    const room = this.rooms.get(code);
    if (!room) return;
    room[audience].delete(ws);
    if (room.students.size === 0 && room.teachers.size === 0) this.rooms.delete(code);
  }

  /** Sockets of this process in a session. */
  count(code: string, audience: Audience): number {
    return this.rooms.get(code)?.[audience].size ?? 0;
  }

  /** Send `msg` to a session's students or teachers, here and (with Redis) in every other process. */
  publish(code: string, audience: Audience, msg: object): number {
    const text = JSON.stringify(msg);
    const n = this.deliver(code, audience, text);
    if (this.pub) {
      const env: Envelope = { o: this.id, c: code, a: audience, m: text };
      this.pub.publish(CHANNEL, JSON.stringify(env)).catch((e: unknown) => {
        console.error(`[class] redis publish failed: ${String(e)}`);
      });
    }
    return n;
  }

  private deliver(code: string, audience: Audience, text: string): number {
    const room = this.rooms.get(code);
    if (!room) return 0;
    let n = 0;
    for (const ws of room[audience]) {
      if (ws.readyState === ws.OPEN) {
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

/**
 * The class server's storage: one SQLite file (better-sqlite3) in the data folder, in WAL mode so
 * that several processes on one host can share it (REDIS_URL: README "Past one machine"). The
 * schema is versioned: `schema_migrations` lists the migrations applied, and opening the store
 * applies the missing ones in order, inside one IMMEDIATE transaction (a second process opening
 * the same file at the same moment waits, then finds them applied).
 *
 * What is stored about a student is the display name they typed and a random resume token (so a
 * reconnecting page is the same student); nothing else.
 */
import Database from 'better-sqlite3';
import { createHash, randomBytes, randomInt, timingSafeEqual } from 'node:crypto';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { CODE_ALPHABET, CODE_LENGTH, type AnswerKind, type Pace, type PushBody } from './schema.ts';

export const DB_FILE = 'class.sqlite';

/** Each migration once, in order; never edit one that has shipped, add the next. */
const MIGRATIONS: string[] = [
  `CREATE TABLE sessions (
     code TEXT PRIMARY KEY,
     key_hash TEXT NOT NULL UNIQUE,
     created_at INTEGER NOT NULL,
     expires_at INTEGER NOT NULL,
     pace TEXT NOT NULL DEFAULT '{"mode":"release"}',
     push_seq INTEGER NOT NULL DEFAULT 0,
     last_push TEXT
   );
   CREATE TABLE students (
     id INTEGER PRIMARY KEY,
     session_code TEXT NOT NULL REFERENCES sessions(code) ON DELETE CASCADE,
     resume TEXT NOT NULL,
     name TEXT NOT NULL,
     joined_at INTEGER NOT NULL,
     UNIQUE (session_code, resume)
   );
   CREATE TABLE answers (
     id INTEGER PRIMARY KEY,
     session_code TEXT NOT NULL REFERENCES sessions(code) ON DELETE CASCADE,
     student_id INTEGER NOT NULL REFERENCES students(id) ON DELETE CASCADE,
     client_id TEXT NOT NULL,
     exercise TEXT NOT NULL,
     kind TEXT NOT NULL,
     value TEXT NOT NULL,
     correct INTEGER NOT NULL,
     at INTEGER NOT NULL,
     UNIQUE (student_id, client_id)
   );
   CREATE INDEX answers_by_session ON answers (session_code, exercise, student_id, id);
   CREATE INDEX sessions_by_expiry ON sessions (expires_at);`,
];

export interface Session {
  code: string;
  createdAt: number;
  expiresAt: number;
  pace: Pace;
  pushSeq: number;
  lastPush: Push | null;
}

export interface Push extends PushBody {
  seq: number;
  at: number;
}

export interface Student {
  id: number;
  name: string;
  resume: string;
}

export interface Answer {
  student: { id: number; name: string };
  clientId: string;
  exercise: string;
  kind: AnswerKind;
  value: number | string;
  correct: boolean;
  at: number;
}

export interface ExerciseSummary {
  answered: number;
  correct: number;
  choices?: Record<string, number>;
  values?: number[];
}

export interface Summary {
  students: number;
  exercises: Record<string, ExerciseSummary>;
}

/** sha-256 of a teacher key, hex: only this is stored. */
export function hashKey(key: string): string {
  return createHash('sha256').update(key, 'utf8').digest('hex');
}

/** Two hex digests compared in constant time. */
export function sameHash(a: string, b: string): boolean {
  const x = Buffer.from(a, 'hex'),
    y = Buffer.from(b, 'hex');
  return x.length === y.length && timingSafeEqual(x, y);
}

export function newCode(): string {
  let s = '';
  for (let i = 0; i < CODE_LENGTH; i++) s += CODE_ALPHABET[randomInt(CODE_ALPHABET.length)];
  return s;
}

/** A secret of 32 random bytes, base64url (43 characters). */
export function newSecret(bytes = 32): string {
  return randomBytes(bytes).toString('base64url');
}

interface SessionRow {
  code: string;
  key_hash: string;
  created_at: number;
  expires_at: number;
  pace: string;
  push_seq: number;
  last_push: string | null;
}

const toSession = (r: SessionRow): Session => ({
  code: r.code,
  createdAt: r.created_at,
  expiresAt: r.expires_at,
  pace: JSON.parse(r.pace) as Pace,
  pushSeq: r.push_seq,
  lastPush: r.last_push ? (JSON.parse(r.last_push) as Push) : null,
});

export class Store {
  readonly db: Database.Database;
  readonly file: string;

  constructor(dataDir: string) {
    mkdirSync(dataDir, { recursive: true });
    this.file = join(dataDir, DB_FILE);
    this.db = new Database(this.file);
    // another process holding the write lock (REDIS_URL, one file): wait for it, do not fail
    this.db.pragma('busy_timeout = 5000');
    this.db.pragma('journal_mode = WAL');
    this.db.pragma('synchronous = NORMAL');
    this.db.pragma('foreign_keys = ON');
    this.migrate();
  }

  /** The migrations applied, newest last. */
  versions(): number[] {
    return (
      this.db.prepare('SELECT version FROM schema_migrations ORDER BY version').all() as {
        version: number;
      }[]
    ).map((r) => r.version);
  }

  private migrate(): void {
    this.db.exec(
      'CREATE TABLE IF NOT EXISTS schema_migrations (version INTEGER PRIMARY KEY, applied_at INTEGER NOT NULL)',
    );
    this.db
      .transaction(() => {
        const done = new Set(this.versions());
        MIGRATIONS.forEach((sql, i) => {
          const version = i + 1;
          if (done.has(version)) return;
          this.db.exec(sql);
          this.db
            .prepare('INSERT INTO schema_migrations (version, applied_at) VALUES (?, ?)')
            .run(version, Date.now());
        });
      })
      .immediate();
  }

  createSession(ttlMs: number, now = Date.now()): { code: string; teacherKey: string } {
    const teacherKey = newSecret();
    const insert = this.db.prepare(
      'INSERT INTO sessions (code, key_hash, created_at, expires_at) VALUES (?, ?, ?, ?)',
    );
    for (;;) {
      const code = newCode();
      try {
        insert.run(code, hashKey(teacherKey), now, now + ttlMs);
        return { code, teacherKey };
      } catch (e) {
        // a code already taken (1 in 32⁶ per live session): draw again
        if ((e as { code?: string }).code !== 'SQLITE_CONSTRAINT_PRIMARYKEY') throw e;
      }
    }
  }

  /** The session, or null when there is none or it has expired. */
  session(code: string, now = Date.now()): Session | null {
    const r = this.db.prepare('SELECT * FROM sessions WHERE code = ?').get(code) as
      SessionRow | undefined;
    return r && r.expires_at > now ? toSession(r) : null;
  }

  /** Whether a session of this code exists but has expired (and is not yet purged). */
  expired(code: string, now = Date.now()): boolean {
    const r = this.db.prepare('SELECT expires_at FROM sessions WHERE code = ?').get(code) as
      { expires_at: number } | undefined;
    return !!r && r.expires_at <= now;
  }

  /** The code of the session whose key hashes to this, or null. */
  codeForKeyHash(hash: string): string | null {
    const r = this.db
      .prepare('SELECT code, key_hash FROM sessions WHERE key_hash = ?')
      .get(hash) as { code: string; key_hash: string } | undefined;
    return r && sameHash(r.key_hash, hash) ? r.code : null;
  }

  /** Whether `key` is the teacher key of session `code` (compared as hashes, in constant time). */
  keyMatches(code: string, key: string): boolean {
    const r = this.db.prepare('SELECT key_hash FROM sessions WHERE code = ?').get(code) as
      { key_hash: string } | undefined;
    return !!r && sameHash(r.key_hash, hashKey(key));
  }

  push(code: string, body: PushBody, now = Date.now()): Push {
    return this.db
      .transaction(() => {
        this.db.prepare('UPDATE sessions SET push_seq = push_seq + 1 WHERE code = ?').run(code);
        const { push_seq } = this.db
          .prepare('SELECT push_seq FROM sessions WHERE code = ?')
          .get(code) as { push_seq: number };
        const p: Push = { seq: push_seq, page: body.page, state: body.state, at: now };
        this.db
          .prepare('UPDATE sessions SET last_push = ? WHERE code = ?')
          .run(JSON.stringify(p), code);
        return p;
      })
      .immediate();
  }

  setPace(code: string, pace: Pace): void {
    this.db.prepare('UPDATE sessions SET pace = ? WHERE code = ?').run(JSON.stringify(pace), code);
  }

  /** The student of this resume token in this session, or a new one (with a new token). */
  join(
    code: string,
    name: string,
    resume: string | undefined,
    now = Date.now(),
  ): { student: Student; resumed: boolean } {
    if (resume) {
      const r = this.db
        .prepare('SELECT id, name, resume FROM students WHERE session_code = ? AND resume = ?')
        .get(code, resume) as Student | undefined;
      if (r) {
        if (r.name !== name)
          this.db.prepare('UPDATE students SET name = ? WHERE id = ?').run(name, r.id);
        return { student: { ...r, name }, resumed: true };
      }
    }
    const token = newSecret(18);
    const info = this.db
      .prepare('INSERT INTO students (session_code, resume, name, joined_at) VALUES (?, ?, ?, ?)')
      .run(code, token, name, now);
    return { student: { id: Number(info.lastInsertRowid), name, resume: token }, resumed: false };
  }

  students(code: string): { id: number; name: string }[] {
    return this.db
      .prepare('SELECT id, name FROM students WHERE session_code = ? ORDER BY id')
      .all(code) as {
      id: number;
      name: string;
    }[];
  }

  /** Store one answer; false when this student already sent this answer id (a re-send after a reconnect). */
  answer(code: string, a: Answer): boolean {
    const info = this.db
      .prepare(
        `INSERT OR IGNORE INTO answers (session_code, student_id, client_id, exercise, kind, value, correct, at)
         VALUES (?, ?, ?, ?, ?, ?, ?, ?)`,
      )
      .run(
        code,
        a.student.id,
        a.clientId,
        a.exercise,
        a.kind,
        JSON.stringify(a.value),
        a.correct ? 1 : 0,
        a.at,
      );
    return info.changes === 1;
  }

  /** Every answer of the session, oldest first. */
  answers(code: string): Answer[] {
    const rows = this.db
      .prepare(
        `SELECT a.client_id, a.exercise, a.kind, a.value, a.correct, a.at, s.id AS sid, s.name
         FROM answers a JOIN students s ON s.id = a.student_id
         WHERE a.session_code = ? ORDER BY a.id`,
      )
      .all(code) as {
      client_id: string;
      exercise: string;
      kind: AnswerKind;
      value: string;
      correct: number;
      at: number;
      sid: number;
      name: string;
    }[];
    return rows.map((r) => ({
      student: { id: r.sid, name: r.name },
      clientId: r.client_id,
      exercise: r.exercise,
      kind: r.kind,
      value: JSON.parse(r.value) as number | string,
      correct: r.correct === 1,
      at: r.at,
    }));
  }

  /**
   * Per exercise, each student's latest answer counts once: `answered` students, `correct` of
   * them, and the distribution of their answers: options picked (choice, and predict with options)
   * counted by value, numbers (numeric, and predict with a number) listed in order of answer.
   */
  summary(code: string): Summary {
    const latest = new Map<string, Answer>();
    for (const a of this.answers(code)) latest.set(`${a.exercise}\u0000${a.student.id}`, a);
    const exercises: Record<string, ExerciseSummary> = {};
    for (const a of latest.values()) {
      const e = (exercises[a.exercise] ??= { answered: 0, correct: 0 });
      e.answered++;
      if (a.correct) e.correct++;
      if (typeof a.value === 'string' && a.kind !== 'scene') {
        e.choices ??= {};
        e.choices[String(a.value)] = (e.choices[String(a.value)] ?? 0) + 1;
      } else if (typeof a.value === 'number') {
        (e.values ??= []).push(a.value);
      }
    }
    return { students: this.students(code).length, exercises };
  }

  /** Delete the sessions (with their students and answers) that expired before `now`. */
  purgeExpired(now = Date.now()): number {
    return this.db.prepare('DELETE FROM sessions WHERE expires_at <= ?').run(now).changes;
  }

  /** A consistent copy of the database into `file` (SQLite's online backup; safe while serving). */
  async backup(file: string): Promise<void> {
    await this.db.backup(file);
  }

  /** Fold the WAL into the database file and close. */
  close(): void {
    if (!this.db.open) return;
    this.db.pragma('wal_checkpoint(TRUNCATE)');
    this.db.close();
  }
}

/**
 * The playground's goal paths: record a drag, or take the demo path out past the reach and back;
 * play it on screen (one sample and one iteration per frame, as the lecture tracks a moving
 * goal); or replay it from the start pose with every method under the page's settings and
 * export the iterations as CSV or JSON.
 */
import type GUI from 'lil-gui';
import type { Controller } from 'lil-gui';
import type { IKModel } from '../../model/ikModel.ts';
import { replayMethod, singularityPath } from '../../model/goalPath.ts';
import { formatNumber } from '../../model/format.ts';
import {
  IK_METHODS,
  replayGoalPath,
  replayToCSV,
  replayToJSON,
  type Vec3,
} from '../../solver/index.ts';
import { downloadText } from '../../widgets/dom.ts';

export type ReplayFormat = 'csv' | 'json';
export const REPLAY_FORMATS: readonly ReplayFormat[] = ['csv', 'json'];

export class GoalPaths {
  private recording = false;
  private path: Vec3[] = [];
  /** A path being played: one sample and one iteration per frame. */
  private playing: { path: Vec3[]; i: number } | null = null;
  private recordCtl: Controller | null = null;

  constructor(
    private readonly model: IKModel,
    private readonly notify: (m: string[]) => void,
    private readonly onPlayStart: () => void,
  ) {}

  /** The recorded path, or the demo path when none is recorded. */
  current(): Vec3[] {
    if (this.path.length > 1) return this.path;
    const s = this.model.state(),
      e = 16 * s.chain.jointCount;
    return singularityPath(s.chain, s.frames.subarray(e + 12, e + 15));
  }

  /** Called by the page with each goal the user sets while recording. */
  recordGoal(g: ArrayLike<number>): void {
    if (!this.recording) return;
    const last = this.path[this.path.length - 1];
    if (last && last[0] === g[0] && last[1] === g[1] && last[2] === g[2]) return;
    this.path.push([g[0], g[1], g[2]]);
  }

  get isPlaying(): boolean {
    return this.playing !== null;
  }

  /** One frame of a path being played: the next sample and one iteration. */
  advance(): void {
    const p = this.playing;
    if (!p) return;
    this.model.setGoal(p.path[p.i++]);
    this.model.step(1);
    if (p.i >= p.path.length) this.playing = null;
  }

  stop(): void {
    this.playing = null;
  }

  /** Whether the chain has the one goal G a path moves; else says so (a tree has a goal per effector). */
  private oneGoal(): boolean {
    if (this.model.form === 'one') return true;
    this.notify([
      'A goal path moves the one goal G of a chain; this tree has a goal per effector: drag them, or choose a chain.',
    ]);
    return false;
  }

  /** The singularity demo path (out past the reach and back), played: present mode's button. */
  playDemo(): void {
    if (!this.oneGoal()) return;
    this.path = [];
    this.play();
  }

  play(): void {
    if (!this.oneGoal()) return;
    const path = this.current();
    this.model.reset();
    this.onPlayStart();
    this.playing = { path, i: 0 };
    this.model.setMode('live');
    const s = this.model.state();
    this.notify([
      `Playing ${path.length} goal samples, one iteration per sample${s.ghost ? ' for both arms' : ' (turn on compare to see a second method beside this one)'}.`,
    ]);
  }

  /**
   * The path replayed from the start pose with every method, one iteration per sample, under the
   * page's safeguards and largest step (DLS at the λ set), as CSV or JSON text.
   */
  replay(format: ReplayFormat): { text: string; samples: number; labels: string[]; rows: number } {
    if (!(REPLAY_FORMATS as readonly string[]).includes(format))
      throw new RangeError(
        `replay: format must be one of ${REPLAY_FORMATS.join(', ')} (got ${JSON.stringify(format)})`,
      );
    const s = this.model.state(),
      path = this.current();
    const settings = { maxStep: s.maxStep, safeguards: s.safeguards };
    const methods = IK_METHODS.map((m) =>
      replayMethod(settings, m, m === 'dls' ? s.lambda : undefined),
    );
    const rows = replayGoalPath(s.chain, s.start, path, methods, 1);
    const text = format === 'csv' ? replayToCSV(rows, s.chain.n) : replayToJSON(rows);
    return {
      text,
      samples: path.length,
      labels: methods.map((m) =>
        m.label === 'dls' ? `dls (λ = ${formatNumber(s.lambda, { digits: 3 })})` : m.label,
      ),
      rows: rows.length,
    };
  }

  /** The "Goal path" folder of the panel. */
  addControls(folder: GUI): void {
    const actions = {
      record: () => {
        if (!this.recording && !this.oneGoal()) return;
        this.recording = !this.recording;
        if (this.recording) this.path = [];
        this.recordCtl?.name(this.recording ? '■ stop recording' : '● record the goal path');
        this.notify([
          this.recording
            ? 'Recording: drag the goal.'
            : `Recorded ${this.path.length} goal samples.`,
        ]);
      },
      demo: () => {
        if (!this.oneGoal()) return;
        this.path = [];
        this.path = this.current().slice();
        this.notify([
          'The demo path is set: out past the reach and back. Play it, or replay it for every method.',
        ]);
      },
      play: () => this.play(),
      csv: () => this.oneGoal() && this.download('csv'),
      json: () => this.oneGoal() && this.download('json'),
    };
    this.recordCtl = folder.add(actions, 'record').name('● record the goal path');
    folder.add(actions, 'demo').name('use the singularity demo path');
    folder.add(actions, 'play').name('▶ play the path on screen');
    folder.add(actions, 'csv').name('replay every method → CSV');
    folder.add(actions, 'json').name('replay every method → JSON');
  }

  private download(format: ReplayFormat): void {
    const r = this.replay(format);
    const s = this.model.state();
    downloadText(
      `ik-${s.chain.name}-${r.samples}-samples.${format}`,
      r.text,
      format === 'csv' ? 'text/csv' : 'application/json',
    );
    this.notify([
      `Replayed ${r.samples} goal samples with ${r.labels.join(', ')}: ${r.rows} iterations exported as ${format.toUpperCase()}.`,
    ]);
  }
}

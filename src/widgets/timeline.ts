/**
 * The keyframe timeline under the character's scene (issue 12, item 6): Set key, Delete key,
 * Play, the frame rate, the selected key's in-between, onion skins, and a track with the
 * playhead (a range input: keyboard and screen readers) and one marker per key (a button: click
 * to go to the key, drag or Alt+arrows to move it, Delete to delete it).
 *
 * It renders the model's TimelineState and calls back; it computes nothing of its own.
 */
import type { TimelineState } from '../model/characterModel.ts';
import type { AnimationFps, KeyInterpolation } from '../model/animation/animation.ts';

export interface TimelineCallbacks {
  setKey(): void;
  deleteKey(i: number): void;
  moveKey(i: number, frame: number): void;
  seek(frame: number): void;
  play(on: boolean): void;
  setFps(fps: AnimationFps): void;
  setInterp(i: number, interp: KeyInterpolation): void;
  setOnion(on: boolean): void;
  /** An error from a callback (a key moved onto another): say it, keep the state. */
  error(message: string): void;
}

const INTERP_LABELS: Record<KeyInterpolation, string> = {
  linear: 'linear angles',
  spline: 'Catmull–Rom angles',
  goals: 'goals (IK per frame)',
};

function button(text: string, title: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.title = title;
  return b;
}

export class Timeline {
  readonly element: HTMLElement;
  private readonly setKeyBtn = button('Set key', 'A key at the playhead with the pose shown (K)');
  private readonly deleteBtn = button('Delete key', 'Delete the key at the playhead');
  private readonly playBtn = button(
    'Play',
    'Play the in-betweens from the playhead (space with the track focused)',
  );
  private readonly fps = document.createElement('select');
  private readonly interp = document.createElement('select');
  private readonly onion = document.createElement('input');
  private readonly range = document.createElement('input');
  private readonly markers = document.createElement('div');
  private readonly readout = document.createElement('span');
  private state: TimelineState | null = null;
  private drag: { i: number; id: number; moved: boolean } | null = null;

  constructor(private readonly cb: TimelineCallbacks) {
    const el = (this.element = document.createElement('section'));
    el.className = 'timeline';
    el.setAttribute('aria-label', 'Keyframe timeline');
    const bar = document.createElement('div');
    bar.className = 'timeline-bar';
    for (const f of [24, 30]) this.fps.add(new Option(`${f} fps`, String(f)));
    this.fps.setAttribute('aria-label', 'Frame rate');
    for (const k of Object.keys(INTERP_LABELS) as KeyInterpolation[])
      this.interp.add(new Option(INTERP_LABELS[k], k));
    this.interp.setAttribute('aria-label', 'In-between from this key to the next');
    this.onion.type = 'checkbox';
    const onionLabel = document.createElement('label');
    onionLabel.append(this.onion, ' Onion skins');
    const interpLabel = document.createElement('label');
    interpLabel.append('From this key: ', this.interp);
    // (not a live region: during playback it changes every frame; the playhead's aria-valuetext says it)
    this.readout.className = 'timeline-readout';
    bar.append(
      this.setKeyBtn,
      this.deleteBtn,
      this.playBtn,
      this.fps,
      interpLabel,
      onionLabel,
      this.readout,
    );
    const track = document.createElement('div');
    track.className = 'timeline-track';
    this.range.type = 'range';
    this.range.min = '0';
    this.range.step = '1';
    this.range.setAttribute('aria-label', 'Playhead (frame)');
    this.markers.className = 'timeline-markers';
    track.append(this.markers, this.range);
    el.append(bar, track);

    this.setKeyBtn.addEventListener('click', () => this.cb.setKey());
    this.deleteBtn.addEventListener('click', () => {
      const s = this.state;
      if (s && s.keyAtPlayhead >= 0) {
        this.cb.deleteKey(s.keyAtPlayhead);
        this.range.focus();
      }
    });
    this.playBtn.addEventListener('click', () => this.cb.play(!this.state?.playing));
    this.fps.addEventListener('change', () =>
      this.cb.setFps(Number(this.fps.value) as AnimationFps),
    );
    this.interp.addEventListener('change', () => {
      const i = this.selectedKey();
      if (i >= 0) this.cb.setInterp(i, this.interp.value as KeyInterpolation);
    });
    this.onion.addEventListener('change', () => this.cb.setOnion(this.onion.checked));
    this.range.addEventListener('input', () => this.cb.seek(Number(this.range.value)));
    this.range.addEventListener('keydown', (e) => {
      if (e.key === ' ') {
        e.preventDefault();
        this.cb.play(!this.state?.playing);
      } else if (e.key === 'k' || e.key === 'K') {
        e.preventDefault();
        this.cb.setKey();
      }
    });
  }

  /** The key the interpolation menu edits: the one at the playhead, else the one before it. */
  private selectedKey(): number {
    const s = this.state;
    if (!s || s.keys.length === 0) return -1;
    if (s.keyAtPlayhead >= 0) return s.keyAtPlayhead;
    let i = -1;
    s.keys.forEach((k, j) => {
      if (k.frame < s.frame) i = j;
    });
    return i;
  }

  render(s: TimelineState): void {
    this.state = s;
    this.fps.value = String(s.fps);
    this.onion.checked = s.onionOn;
    this.range.max = String(s.length - 1);
    this.range.value = String(s.frame);
    this.range.setAttribute(
      'aria-valuetext',
      `frame ${s.frame}, ${(s.frame / s.fps).toFixed(2)} s${s.keyAtPlayhead >= 0 ? `, key ${s.keyAtPlayhead + 1}` : ''}`,
    );
    this.playBtn.textContent = s.playing ? 'Pause' : 'Play';
    this.playBtn.disabled = s.keys.length < 2 && !s.playing;
    this.deleteBtn.disabled = s.keyAtPlayhead < 0;
    const sel = this.selectedKey();
    this.interp.disabled = sel < 0 || sel === s.keys.length - 1;
    if (sel >= 0) this.interp.value = s.keys[sel].interp;
    this.readout.textContent = `Frame ${s.frame} (${(s.frame / s.fps).toFixed(2)} s) · ${s.keys.length} key${s.keys.length === 1 ? '' : 's'}${s.keyAtPlayhead >= 0 ? ` · on key ${s.keyAtPlayhead + 1}` : ''}${s.sampling ? ` · computing the in-betweens: ${s.sampling.ready} of ${s.sampling.of} frames` : ''}`;
    // the markers: one button per key, at its frame along the track (rebuilt only when they change)
    const sig =
      s.keys.map((k) => `${k.frame}:${k.interp}`).join(',') + `/${s.length}/${s.keyAtPlayhead}`;
    if (this.markers.dataset.sig === sig) return;
    this.markers.dataset.sig = sig;
    // the keyboard stays on the key it was on (a rebuild would drop the focus to the page)
    const focused = this.markers.contains(document.activeElement)
      ? Number((document.activeElement as HTMLElement).dataset.key)
      : -1;
    const focusFrame = focused >= 0 && this.focusFrame !== null ? this.focusFrame : null;
    this.markers.replaceChildren(
      ...s.keys.map((k, i) => {
        const b = document.createElement('button');
        b.type = 'button';
        b.dataset.key = String(i);
        b.className = `timeline-key${i === s.keyAtPlayhead ? ' current' : ''}`;
        b.addEventListener('focus', () => {
          this.focusFrame = k.frame;
        });
        b.style.left = `${(100 * k.frame) / Math.max(1, s.length - 1)}%`;
        b.setAttribute(
          'aria-label',
          `Key ${i + 1} at frame ${k.frame} (${k.t.toFixed(2)} s), ${INTERP_LABELS[k.interp]} to the next; Alt+arrows move it, Delete deletes it`,
        );
        b.addEventListener('click', () => {
          if (!this.drag?.moved) this.cb.seek(k.frame);
        });
        b.addEventListener('keydown', (e) => {
          if (e.key === 'Delete' || e.key === 'Backspace') {
            e.preventDefault();
            this.focusFrame = null;
            this.cb.deleteKey(i);
            this.range.focus();
          } else if (e.altKey && (e.key === 'ArrowLeft' || e.key === 'ArrowRight')) {
            e.preventDefault();
            this.focusFrame = k.frame + (e.key === 'ArrowLeft' ? -1 : 1);
            this.tryMove(i, this.focusFrame);
          }
        });
        b.addEventListener('pointerdown', (e) => {
          this.drag = { i, id: e.pointerId, moved: false };
          b.setPointerCapture(e.pointerId);
        });
        b.addEventListener('pointermove', (e) => {
          const d = this.drag;
          if (!d || d.id !== e.pointerId) return;
          const r = this.markers.getBoundingClientRect();
          const f = Math.round(((e.clientX - r.left) / Math.max(1, r.width)) * (s.length - 1));
          if (f !== s.keys[d.i].frame && f >= 0) {
            d.moved = true;
            b.style.left = `${(100 * f) / Math.max(1, s.length - 1)}%`;
            b.dataset.to = String(f);
          }
        });
        b.addEventListener('pointerup', (e) => {
          const d = this.drag;
          if (!d || d.id !== e.pointerId) return;
          if (d.moved && b.dataset.to) this.tryMove(d.i, Number(b.dataset.to));
          setTimeout(() => {
            this.drag = null;
          }, 0);
        });
        return b;
      }),
    );
    if (focusFrame !== null) {
      const at = s.keys.findIndex((k) => k.frame === focusFrame);
      (
        this.markers.children[at >= 0 ? at : Math.min(focused, s.keys.length - 1)] as
          HTMLElement | undefined
      )?.focus();
    }
  }

  /** The frame of the key whose marker has the keyboard (kept across rebuilds). */
  private focusFrame: number | null = null;

  private tryMove(i: number, frame: number): void {
    try {
      this.cb.moveKey(i, Math.max(0, frame));
    } catch (e) {
      this.cb.error(e instanceof Error ? e.message : String(e));
      if (this.state) {
        this.markers.dataset.sig = '';
        this.render(this.state);
      }
    }
  }
}

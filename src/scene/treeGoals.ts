/**
 * A tree's goals in the scene, for every page that shows one (the character page, the
 * playground): one drag per effector's goal, a press routed to the goal nearest the pointer's ray
 * (a character's goals can be close together), a click on an effector (a press and release
 * without a drag) to pin or unpin it, and the keyboard: keys 1–9 choose a goal, the arrows and
 * Page Up/Down move it, P pins or unpins its effector. And the camera's framing of a tree.
 *
 * It turns pointer and key input into the model's setters (TreeGoalInput) and keeps no state of
 * the solve: the TreeView draws the goals where the model's state says.
 */
import { Raycaster, Vector3 } from 'three';
import type { Chain } from '../solver/index.ts';
import type { Stage } from './stage.ts';
import { GoalDrag } from './goalDrag.ts';
import { type TreeView, typicalLink } from './treeView.ts';

/** What the goals' input sets: the model's setters for effector goals and pins. */
export interface TreeGoalInput {
  setGoal(name: string, p: [number, number, number]): void;
  pin(name: string, on: boolean): void;
  isPinned(name: string): boolean;
  /** The keyboard chose effector `name`'s goal (keys 1–9): a page may say so. */
  onKeyGoal?(name: string): void;
}

/**
 * A press on an effector is a click (pin or unpin) unless the pointer moves CLICK_SLOP CSS px or
 * more before the release: then it is a drag (of the goal the press grabbed, or of the camera).
 * The press grabs the goal too when its marker covers the effector (at load, and whenever a goal
 * is reached): a grab alone used to cancel the click, so the effector could not be pinned there.
 */
export const CLICK_SLOP = 5;

const _ray = /*@__PURE__*/ new Raycaster();

export class TreeGoals {
  readonly drags: GoalDrag[];
  /** The goal the keyboard moves (keys 1–9 choose it). */
  keyGoal = 0;
  /** The goal a press went to (nearest the pointer's ray), the one being dragged, the click's effector. */
  private nearest = -1;
  private dragging = -1;
  private pick: { e: number; x: number; y: number } | null = null;
  private readonly canvas: HTMLCanvasElement;
  private readonly listeners: [string, (ev: PointerEvent) => void][];

  constructor(
    private readonly stage: Stage,
    private readonly view: TreeView,
    private readonly chain: Chain,
    private readonly input: TreeGoalInput,
  ) {
    this.canvas = stage.renderer.domElement;
    // a press goes to the goal nearest the pointer's ray: this listener runs before the goals'
    // own, which it is registered before
    const first: [string, (ev: PointerEvent) => void] = ['pointerdown', (ev) => this.onNearest(ev)];
    this.canvas.addEventListener(first[0], first[1] as EventListener);
    const grab = 2 * typicalLink(chain);
    this.drags = chain.effectors.names.map(
      (name, e) =>
        new GoalDrag({
          stage,
          goal: view.goals[e],
          // a planar chain's goal stays in its plane (a drag off it would make the goal unreachable)
          planar: chain.planar,
          scale: grab,
          onMove: (p) => input.setGoal(name, [p.x, p.y, p.z]),
          onDragStart: () => {
            this.dragging = e;
          },
          onDragEnd: () => {
            this.dragging = -1;
          },
          // one goal at a time, the nearest
          blocked: () => (this.dragging !== -1 && this.dragging !== e) || this.nearest !== e,
        }),
    );
    this.listeners = [
      first,
      ['pointerdown', (ev) => this.onPick(ev)],
      ['pointermove', (ev) => this.onPickMove(ev)],
      ['pointerup', (ev) => this.onPickUp(ev)],
    ];
    for (const [type, f] of this.listeners.slice(1))
      this.canvas.addEventListener(type, f as EventListener);
  }

  /** Keys 1–9 choose a goal, P pins or unpins its effector, the rest move it. Returns whether it took the key. */
  key(ev: KeyboardEvent): boolean {
    const names = this.chain.effectors.names;
    if (/^[1-9]$/.test(ev.key) && Number(ev.key) <= names.length) {
      this.keyGoal = Number(ev.key) - 1;
      this.input.onKeyGoal?.(names[this.keyGoal]);
      return true;
    }
    if (ev.key === 'p' || ev.key === 'P') {
      const name = names[this.keyGoal];
      this.input.pin(name, !this.input.isPinned(name));
      return true;
    }
    return !!this.drags[this.keyGoal]?.key(ev);
  }

  dispose(): void {
    for (const [type, f] of this.listeners)
      this.canvas.removeEventListener(type, f as EventListener);
    this.drags.forEach((d) => d.dispose());
  }

  private onNearest(ev: PointerEvent): void {
    this.nearest = -1;
    this.stage.rayAt(_ray, ev.clientX, ev.clientY);
    let best = Infinity;
    this.view.goals.forEach((g, e) => {
      const d = _ray.ray.distanceSqToPoint(g.position);
      if (d < best) {
        best = d;
        this.nearest = e;
      }
    });
  }

  private effectorUnder(ev: PointerEvent): number {
    this.stage.rayAt(_ray, ev.clientX, ev.clientY);
    const meshes = this.view.effectorMeshes;
    const hits = _ray.intersectObjects(meshes, false);
    return hits.length ? meshes.indexOf(hits[0].object as never) : -1;
  }

  private onPick(ev: PointerEvent): void {
    const e = this.effectorUnder(ev);
    this.pick = e >= 0 ? { e, x: ev.clientX, y: ev.clientY } : null;
  }

  private onPickMove(ev: PointerEvent): void {
    const p = this.pick;
    if (p && Math.hypot(ev.clientX - p.x, ev.clientY - p.y) >= CLICK_SLOP) this.pick = null;
  }

  private onPickUp(ev: PointerEvent): void {
    const p = this.pick;
    this.pick = null;
    if (!p) return;
    if (
      Math.hypot(ev.clientX - p.x, ev.clientY - p.y) < CLICK_SLOP &&
      this.effectorUnder(ev) === p.e
    ) {
      const name = this.chain.effectors.names[p.e];
      this.input.pin(name, !this.input.isPinned(name));
    }
  }
}

/**
 * Look at a tree's box (its frames' origins at the pose given) from behind its right shoulder
 * (the characters face +x, their left is +y): so the camera sees its left on the left of the
 * screen, as the effectors' names say (from the front right, "left tip" was drawn on the right).
 * A planar chain nearly face-on, from its plane's normal side tilted 20° (seen edge-on, a small
 * drag moved its goal metres in the plane).
 */
export function frameTree(
  stage: Stage,
  frames: Float64Array,
  count: number,
  planar: { normal: readonly number[] } | null = null,
): void {
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  for (let f = 0; f < count; f++)
    for (let c = 0; c < 3; c++) {
      const v = frames[16 * f + 12 + c];
      lo[c] = Math.min(lo[c], v);
      hi[c] = Math.max(hi[c], v);
    }
  // room around it: a character steps and hops out of its home box
  const size = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.1);
  const n = planar?.normal;
  const dir = n
    ? new Vector3(n[0], n[1], n[2]).normalize().add(new Vector3(0, -0.36, 0))
    : new Vector3(-1.2, -1.6, 0.5);
  stage.frame(
    new Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2 + 0.1 * size),
    dir,
    size,
    2.2,
  );
}

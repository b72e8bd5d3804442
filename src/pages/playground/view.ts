/**
 * The playground's scene: the stage, the arm and its ghost, goal dragging, the goal gizmo
 * (TransformControls, spatial chains), the local frames and the orientation axes. It draws the
 * model's state and turns pointer input into model setters; it keeps no state of the solve.
 */
import { AxesHelper, Matrix4, type Object3D, Vector3 } from 'three';
import type { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import type { Chain } from '../../solver/chain.ts';
import type { IKModel, IKState } from '../../model/ikModel.ts';
import { Stage } from '../../scene/stage.ts';
import { ArmView } from '../../scene/armView.ts';
import { GoalDrag } from '../../scene/goalDrag.ts';
import { FrameAxes } from '../../scene/overlays.ts';
import type { Theme } from '../../theme/palette.ts';

/** The ellipsoid's semi-axes are σ_i · this (σ has units of length per radian). */
const ELLIPSOID_SCALE = 0.15;

/** What the scene shows besides the arm (the panel's display toggles). */
export interface DisplayToggles {
  ellipsoid: boolean;
  singular: boolean;
  trail: boolean;
  frames: boolean;
}

export class PlaygroundView {
  readonly stage: Stage;
  private chain: Chain | null = null;
  private arm: ArmView | null = null;
  private ghost: ArmView | null = null;
  private drag: GoalDrag | null = null;
  private axes: FrameAxes | null = null;
  private gizmo: { controls: TransformControls; helper: Object3D } | null = null;
  private gizmoLoading: Promise<void> | null = null;
  private readonly goalAxes = new AxesHelper(1);
  private readonly effectorAxes = new AxesHelper(1);
  private readonly axesScale = new Vector3();
  private drawn = -1;
  private dirty = true;

  constructor(container: HTMLElement, private readonly theme: Theme, private readonly model: IKModel, private readonly toggles: DisplayToggles,
    events: { onContextLost: () => void; onContextRestored: () => void }) {
    this.stage = new Stage(container, theme, 1, {
      onContextLost: events.onContextLost,
      onContextRestored: () => { this.dirty = true; events.onContextRestored(); },
    });
    this.goalAxes.visible = this.effectorAxes.visible = false;
    this.effectorAxes.matrixAutoUpdate = false;
    this.stage.scene.add(this.effectorAxes);
  }

  get canvas(): HTMLCanvasElement { return this.stage.renderer.domElement; }

  /** Something changed that the state does not say (a display toggle): draw again. */
  invalidate(): void { this.dirty = true; }

  /** The goal's gizmo: its mode, the handle under the pointer, whether it is attached. */
  gizmoState(): { mode: string | null; axis: string | null; attached: boolean } {
    const g = this.gizmo;
    return { mode: g?.controls.mode ?? null, axis: g?.controls.axis ?? null, attached: !!g && !!this.arm && g.controls.object === this.arm.goal };
  }

  /** The goal's orientation from the gizmo's frame [x, y, z, w]. */
  goalQuaternion(): [number, number, number, number] | null {
    if (!this.arm) return null;
    const q = this.arm.goal.quaternion;
    return [q.x, q.y, q.z, q.w];
  }

  toScreen(p: ArrayLike<number>): { x: number; y: number } {
    return this.stage.toScreen(new Vector3(p[0], p[1], p[2]));
  }

  /** Arrow keys and Page Up/Down on the focused canvas move the goal. */
  key(e: KeyboardEvent): boolean {
    return e.target === this.canvas && !!this.drag?.key(e);
  }

  highlight(j: number): void { this.arm?.highlight(j); }
  clearTrail(): void { this.arm?.clearTrail(); }

  /** Draw the state (rebuilding the arm for a new chain); cheap when nothing changed. */
  draw(s: IKState): void {
    if (s.chain !== this.chain) this.build(s);
    const arm = this.arm!, t = this.toggles;
    if (s.version !== this.drawn || this.dirty) {
      this.drawn = s.version;
      this.dirty = false;
      arm.update(s.frames);
      if (s.goal) arm.setGoal(s.goal);
      this.axes!.object.visible = t.frames;
      if (t.frames) this.axes!.update(s.frames);
      arm.trail.visible = t.trail;
      if (t.trail) arm.pushTrail();
      arm.ellipsoid.visible = t.ellipsoid;
      if (t.ellipsoid) arm.updateEllipsoid(s.record, ELLIPSOID_SCALE);
      arm.showSingularDirections(t.singular ? s.record : null, ELLIPSOID_SCALE);
      // step mode shows the pending step: dX from E toward G, and the dΘ_j it will turn the joints by
      arm.showStep(s.mode === 'step' ? s.record : null);
      arm.showJointSteps(s.mode === 'step' ? s.record : null, s.frames);
      this.syncGhost(s);
      this.syncOrientation(s);
    }
    this.stage.render();
  }

  private build(s: IKState): void {
    this.disposeArm();
    const chain = (this.chain = s.chain), sc = chain.scale;
    this.arm = new ArmView(chain, this.theme);
    this.stage.scene.add(this.arm.group);
    this.axes = new FrameAxes(chain, 0.15 * sc);
    this.stage.scene.add(this.axes.object);
    this.drag = new GoalDrag({
      stage: this.stage, goal: this.arm.goal, planar: chain.planar, scale: sc,
      onMove: (p) => this.model.setGoal([p.x, p.y, p.z]),
      // a press on a handle of the gizmo is the gizmo's; a press on the sphere elsewhere drags it
      blocked: () => this.gizmo !== null && this.gizmo.controls.axis !== null && this.gizmo.controls.object === this.arm?.goal,
    });
    const pl = chain.planar;
    this.stage.frameChain(chain);
    this.ghost = null;
    if (!pl) void this.attachGizmo(s.orientation ? 'rotate' : 'translate');
    else if (this.gizmo) { this.gizmo.controls.detach(); this.gizmo.helper.visible = false; }
    this.drawn = -1;
  }

  private syncGhost(s: IKState): void {
    if (s.ghost && !this.ghost) {
      this.ghost = new ArmView(s.chain, this.theme, true);
      this.stage.scene.add(this.ghost.group);
    } else if (!s.ghost && this.ghost) {
      this.ghost.dispose();
      this.ghost = null;
    }
    if (this.ghost && s.ghost) this.ghost.update(s.ghost.frames);
  }

  /** Orientation goals: the goal's and the end effector's frames, and the gizmo in rotate mode. */
  private syncOrientation(s: IKState): void {
    const on = s.orientation !== null && !s.chain.planar, arm = this.arm!;
    if (on !== this.goalAxes.visible) {
      this.goalAxes.visible = this.effectorAxes.visible = on;
      if (on) {
        arm.goal.add(this.goalAxes);
        this.goalAxes.scale.setScalar(0.12 * s.chain.scale / arm.goal.scale.x);
      }
      if (!s.chain.planar) void this.attachGizmo(on ? 'rotate' : 'translate');
    }
    if (on) {
      const q = s.orientation!;
      arm.goal.quaternion.set(q[0], q[1], q[2], q[3]);
      const a = 0.12 * s.chain.scale;
      this.effectorAxes.matrix.fromArray(s.frames, 16 * s.chain.n).scale(this.axesScale.set(a, a, a));
      this.effectorAxes.matrixWorldNeedsUpdate = true;
    }
  }

  /** The end effector's orientation as a quaternion (for turning an orientation goal on without a jump). */
  effectorQuaternion(s: IKState): [number, number, number, number] {
    const q = this.arm!.goal.quaternion.clone().setFromRotationMatrix(new Matrix4().fromArray(s.frames, 16 * s.chain.n));
    return [q.x, q.y, q.z, q.w];
  }

  /** The gizmo (loaded when first needed): translate moves the goal, rotate turns its frame. */
  private async attachGizmo(mode: 'translate' | 'rotate'): Promise<void> {
    if (!this.gizmo) {
      this.gizmoLoading ??= import('three/examples/jsm/controls/TransformControls.js').then(({ TransformControls }) => {
        const controls = new TransformControls(this.stage.camera, this.canvas);
        controls.setSpace('world');
        controls.addEventListener('dragging-changed', (e) => { this.stage.controls.enabled = !(e as unknown as { value: boolean }).value; });
        controls.addEventListener('objectChange', () => {
          const g = this.arm?.goal;
          if (!g) return;
          // translate: the gizmo moved the goal; rotate: it turned it, and the position stays
          if (controls.mode === 'translate') this.model.setGoal([g.position.x, g.position.y, g.position.z]);
          else this.model.setOrientation([g.quaternion.x, g.quaternion.y, g.quaternion.z, g.quaternion.w]);
        });
        const helper = controls.getHelper();
        this.stage.scene.add(helper);
        this.gizmo = { controls, helper };
      });
      await this.gizmoLoading;
    }
    const g = this.gizmo!;
    if (!this.arm || this.chain?.planar) return;
    g.controls.setMode(mode);
    g.controls.size = mode === 'rotate' ? 0.7 : 0.6;
    g.controls.attach(this.arm.goal);
    g.helper.visible = true;
    this.dirty = true;
  }

  private disposeArm(): void {
    if (this.gizmo) { this.gizmo.controls.detach(); this.gizmo.helper.visible = false; }
    if (this.goalAxes.parent) this.goalAxes.parent.remove(this.goalAxes);
    this.goalAxes.visible = this.effectorAxes.visible = false;
    this.drag?.dispose();
    this.arm?.dispose();
    this.ghost?.dispose();
    this.axes?.dispose();
    this.arm = this.ghost = null;
    this.drag = null;
    this.axes = null;
  }

  /** three.js's counts of live GPU resources (for leak checks). */
  rendererInfo(): Record<string, number> {
    return { ...this.stage.renderer.info.memory, programs: this.stage.renderer.info.programs?.length ?? 0 };
  }
}

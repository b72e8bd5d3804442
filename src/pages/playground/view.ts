/**
 * The playground's scene: the stage, the arm and its ghost, goal dragging, the goal gizmo
 * (TransformControls, spatial chains), the local frames and the orientation axes; a tree (the
 * model's several-goal form) as the character page draws it, with a goal per effector
 * (scene/treeGoals.ts). It draws the model's state and turns pointer input into model setters;
 * it keeps no state of the solve.
 */
import { Matrix4, type Object3D, Vector3 } from 'three';
import { linearTicks } from '../../plots/scales.ts';
import { formatTick } from '../../model/format.ts';
import type { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import { type Chain, JOINT_PRISMATIC } from '../../solver/index.ts';
import type { IKModel, IKState } from '../../model/ikModel.ts';
import { Stage } from '../../scene/stage.ts';
import { ArmView, DX_MIN_PX } from '../../scene/armView.ts';
import { drawnScale } from '../../scene/pixels.ts';
import type { TreeView } from '../../scene/treeView.ts';
import type { TreeGoals } from '../../scene/treeGoals.ts';
import { GoalDrag } from '../../scene/goalDrag.ts';
import { FrameAxes } from '../../scene/overlays.ts';
import {
  type PlanarFrame,
  PlanarAxes,
  WorkspaceRegion,
  planarFrame,
} from '../../scene/planarView.ts';
import { type Theme, cssColor } from '../../theme/palette.ts';
import {
  Legend,
  type LegendEntry,
  type SceneLabel,
  SceneLabels,
  treeLegendEntries,
} from '../../widgets/sceneOverlay.ts';

/** A tree's parts (treeParts.ts), loaded when a tree is first shown; then kept. */
let treeParts: typeof import('./treeParts.ts') | null = null;
let treePartsLoading: Promise<void> | null = null;

/** The ellipsoid's semi-axes are σ_i · this (σ: length per radian of a hinge, per length of a slide). */
const ELLIPSOID_SCALE = 0.15;

/** What the scene shows besides the arm (the panel's display toggles). */
export interface DisplayToggles {
  ellipsoid: boolean;
  singular: boolean;
  trail: boolean;
  frames: boolean;
  /**
   * A planar chain in the planar view: an orthographic camera square to its plane, no orbit,
   * axes with labelled ticks (off: the tilted 3-D view that orbits).
   */
  planarView: boolean;
}

/** About this many ticks across the planar view's height. */
const PLANAR_TICKS = 6;

/**
 * A drawing of one chain besides its arm (a URDF's meshes or capsules, scene/robotVisuals.ts,
 * loaded with the URDF reader): shown, and updated from the frames, while that chain is on screen.
 */
export interface SceneExtra {
  readonly chain: Chain;
  readonly object: Object3D;
  /** Whether the arm's link tubes are hidden while it is shown (the meshes or capsules draw the links). */
  readonly hidesLinks: boolean;
  update(frames: Float64Array): void;
}

export class PlaygroundView {
  readonly stage: Stage;
  private extra: SceneExtra | null = null;
  private chain: Chain | null = null;
  private arm: ArmView | null = null;
  private ghost: ArmView | null = null;
  /** A tree: its view, the compare arm's, and its goals' input (else null). */
  private tree: TreeView | null = null;
  private treeGhost: TreeView | null = null;
  private treeGoals: TreeGoals | null = null;
  private drag: GoalDrag | null = null;
  private axes: FrameAxes | null = null;
  private gizmo: { controls: TransformControls; helper: Object3D } | null = null;
  private gizmoLoading: Promise<void> | null = null;
  /**
   * The first minute: "drag me" beside the goal until it is first dragged (or moved by the keys),
   * then it fades (issue 21: at load the goal sat under the effector and nothing said drag me).
   */
  private readonly cue: HTMLElement;
  private cueGone = false;
  private readonly onLoadError: (message: string) => void;

  /** The goal was dragged or moved by a key: the cue has done its work. */
  goalMoved(): void {
    if (this.cueGone) return;
    this.cueGone = true;
    this.cue.classList.add('gone');
  }

  private placeCue(): void {
    const goal = this.arm?.goal;
    const on = !this.cueGone && !!goal && goal.visible && this.model.state().goal !== null;
    this.cue.hidden = !on;
    if (!on || !goal) return;
    const box = this.stage.container.getBoundingClientRect(),
      p = this.stage.toScreen(goal.getWorldPosition(new Vector3()));
    const x = p.x - box.left;
    this.cue.style.left = `${x}px`;
    this.cue.style.top = `${p.y - box.top}px`;
    // under the goal when there is no room on its right (a phone's narrow scene)
    this.cue.classList.toggle('under', x + 18 + this.cue.offsetWidth > box.width);
  }

  /** The method the trail was drawn with. */
  private trailMethod = '';
  /** Whether the arm shows an orientation goal (the gizmo rotates it then). */
  private orientationShown = false;
  private drawn = -1;
  private dirty = true;
  /** The planar view's frame, workspace and axes (planar chains only). */
  private planar: PlanarFrame | null = null;
  private workspace: WorkspaceRegion | null = null;
  private planeAxes: PlanarAxes | null = null;
  private readonly labels: SceneLabels;
  private readonly legend: Legend;
  /** The canvas size and view the labels were laid out for. */
  private laidOut = '';
  /** The switches the legend was last built for (legendEntries). */
  private legendKey = '';

  constructor(
    container: HTMLElement,
    private readonly theme: Theme,
    private readonly model: IKModel,
    private readonly toggles: DisplayToggles,
    events: {
      onContextLost: () => void;
      onContextRestored: () => void;
      /** A part loaded later could not be loaded (offline, a new deployment). */
      onLoadError: (message: string) => void;
    },
  ) {
    this.onLoadError = events.onLoadError;
    this.stage = new Stage(container, theme, 1, {
      onContextLost: events.onContextLost,
      onContextRestored: () => {
        this.dirty = true;
        events.onContextRestored();
      },
    });
    this.labels = new SceneLabels(container);
    this.legend = new Legend(container);
    // sizes kept on screen: a tree's goal rings, the next step's arrow (beforeDraw); the cue
    // beside the goal follows it
    this.stage.beforeRender.push((camera, h) => {
      this.tree?.beforeDraw(camera, h);
      this.arm?.beforeDraw(camera, h);
      this.placeCue();
    });
    this.cue = document.createElement('div');
    this.cue.className = 'drag-cue';
    this.cue.textContent = 'drag me: the goal G';
    this.cue.setAttribute('aria-hidden', 'true');
    // in a layer of its own that clips it to the scene (beside a goal near the right edge it
    // made the phone's page wider than the screen)
    const layer = document.createElement('div');
    layer.className = 'scene-labels';
    layer.append(this.cue);
    container.append(layer);
  }

  /** Which view the scene shows: 'planar' (orthographic, square to the plane) or '3d'. */
  get viewKind(): 'planar' | '3d' {
    return this.stage.planar ? 'planar' : '3d';
  }

  /** Frame the chain again as the view toggle says (the planar view, or the 3-D view): Reset view. */
  resetView(): void {
    if (!this.chain) return;
    if (this.tree && treeParts) {
      treeParts.frameTree(this.stage, this.model.state().frames, this.chain.frameCount, null);
      this.stage.container.dataset.view = this.viewKind;
      this.dirty = true;
      return;
    }
    const f = this.planar;
    if (f && this.toggles.planarView) {
      this.stage.planarView(f.center, f.normal, f.up, f.halfHeight);
    } else this.stage.frameChain(this.chain);
    this.stage.container.dataset.view = this.viewKind;
    this.laidOut = '';
    this.dirty = true;
  }

  get canvas(): HTMLCanvasElement {
    return this.stage.renderer.domElement;
  }

  /** Whether the links are drawn by the extra (meshes or capsules), not as the arm's tubes. */
  private meshLinks(s: IKState): boolean {
    return this.extra?.chain === s.chain && this.extra.hidesLinks;
  }

  /** Show `e` with its chain (replacing the one before), or nothing. */
  setExtra(e: SceneExtra | null): void {
    if (this.extra) this.stage.scene.remove(this.extra.object);
    if (e) this.stage.scene.add(e.object);
    this.extra = e;
    this.dirty = true;
  }

  /** Something changed that the state does not say (a display toggle): draw again. */
  invalidate(): void {
    this.dirty = true;
  }

  /** The goal's gizmo: its mode, the handle under the pointer, whether it is attached. */
  gizmoState(): { mode: string | null; axis: string | null; attached: boolean } {
    const g = this.gizmo;
    return {
      mode: g?.controls.mode ?? null,
      axis: g?.controls.axis ?? null,
      attached: !!g && !!this.arm && g.controls.object === this.arm.goal,
    };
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
    if (e.target !== this.canvas) return false;
    if (this.treeGoals) return this.treeGoals.key(e);
    const moved = !!this.drag?.key(e);
    if (moved) this.goalMoved();
    return moved;
  }

  /**
   * What the scene shows of the next step and the trail (ik.display()): the dX arrow's ends on
   * screen (CSS px, null when hidden), whether it was drawn longer than ‖dX‖, and the trail's points.
   */
  stepArrowOnScreen(): {
    from: { x: number; y: number };
    to: { x: number; y: number };
    lengthened: boolean;
  } | null {
    const arm = this.arm;
    if (!arm || !arm.dxArrow.visible) return null;
    const tip = arm.dxArrow.tipWorld(new Vector3());
    return {
      from: this.stage.toScreen(arm.dxArrow.getWorldPosition(new Vector3())),
      to: this.stage.toScreen(tip),
      lengthened: arm.stepArrowLengthened,
    };
  }
  trailPoints(): number {
    return this.arm?.trailLength() ?? 0;
  }

  highlight(j: number): void {
    this.arm?.highlight(j);
    this.dirty = true;
  }
  clearTrail(): void {
    this.arm?.clearTrail();
    this.dirty = true;
  }

  /**
   * Draw the state (rebuilding the arm for a new chain). Nothing is drawn when neither the state,
   * nor the view (the stage's camera and size), nor anything invalidate() stands for changed since
   * the last frame: the canvas keeps showing it (Stage.renderIfChanged). Returns whether it drew.
   */
  draw(s: IKState): boolean {
    if (s.chain !== this.chain) this.build(s);
    if (this.tree) return this.drawTree(s, this.tree);
    // a tree whose parts are still loading: nothing to draw yet
    if (!this.arm) return false;
    const arm = this.arm!,
      t = this.toggles;
    if (this.planar && t.planarView !== this.stage.planar) this.resetView();
    this.layoutLabels();
    const changed = s.version !== this.drawn || this.dirty;
    if (changed) {
      this.drawn = s.version;
      this.dirty = false;
      arm.update(s.frames);
      const x = this.extra,
        on = x?.chain === s.chain;
      if (x) x.object.visible = on;
      if (on) x!.update(s.frames);
      arm.links.visible = !(on && x!.hidesLinks);
      if (s.goal) arm.setGoal(s.goal);
      this.axes!.object.visible = t.frames;
      if (t.frames) this.axes!.update(s.frames);
      // a trail is one method's: it starts afresh when the method changes (a pseudoinverse
      // drag's jerks stayed on screen under the calm DLS path drawn after it)
      if (s.method !== this.trailMethod) {
        this.trailMethod = s.method;
        arm.clearTrail();
      }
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
      // the entries depend on a few switches only: rebuilt when one of them changes, not per frame
      const t2 = this.toggles;
      const key = `${+!!s.goal}${+(s.mode === 'step')}${+t2.ellipsoid}${+t2.singular}${+t2.trail}${s.ghost?.method ?? '-'}${this.planar ? (this.planar.inner > 0 ? 2 : 1) : 0}${+!!s.chain.planar}${+this.meshLinks(s)}`;
      if (key !== this.legendKey) {
        this.legendKey = key;
        this.legend.update(this.legendEntries(s));
      }
    }
    return this.stage.renderIfChanged(changed);
  }

  /**
   * The planar view's axes and labelled ticks, laid out again when the canvas size or the view
   * changed: round values (1, 2, 5 × 10ⁿ) along both axes, a label under each tick of the
   * horizontal axis and left of each tick of the vertical one, and the axes' names at the ends.
   */
  private layoutLabels(): void {
    const f = this.planar,
      on = !!f && this.stage.planar;
    // the size the stage's cameras were last set up for (its ResizeObserver): reading the
    // canvas' own size here would force a layout every frame, and could run ahead of the camera
    const st = this.stage,
      aspect = st.perspective.aspect;
    const key = on ? `${st.width}×${st.height}` : 'off';
    if (key === this.laidOut) return;
    this.laidOut = key;
    this.planeAxes?.dispose();
    this.planeAxes = null;
    this.labels.visible = on;
    if (!on || !f) {
      this.labels.set([]);
      return;
    }
    const halfW = f.halfHeight * aspect;
    // the view's extent along each axis, in the axis' own coordinate from the plane's origin
    const off = f.center.clone().sub(f.origin),
      cr = off.dot(f.right),
      cu = off.dot(f.up);
    const count = Math.max(3, Math.round((PLANAR_TICKS * halfW) / f.halfHeight));
    const inner = 0.92; // keep labels off the very edge
    const tr = linearTicks(cr - inner * halfW, cr + inner * halfW, count);
    const tu = linearTicks(cu - inner * f.halfHeight, cu + inner * f.halfHeight, PLANAR_TICKS);
    this.planeAxes = new PlanarAxes(f, tr, tu, this.theme);
    this.stage.scene.add(this.planeAxes.object);
    const box = this.stage.container.getBoundingClientRect();
    const at = (r: number, u: number) => {
      const p = this.stage.toScreen(
        f.origin.clone().addScaledVector(f.right, r).addScaledVector(f.up, u),
      );
      return { x: p.x - box.left, y: p.y - box.top };
    };
    const labels: SceneLabel[] = [];
    for (const t of tr) labels.push({ text: formatTick(t), ...at(t, 0), anchor: 'below' });
    for (const t of tu)
      if (t !== 0) labels.push({ text: formatTick(t), ...at(0, t), anchor: 'left' });
    labels.push({
      text: f.names[0],
      ...at(cr + 0.97 * halfW, 0),
      anchor: 'above',
      cls: 'axis-name',
    });
    labels.push({
      text: f.names[1],
      ...at(0, cu + 0.95 * f.halfHeight),
      anchor: 'right',
      cls: 'axis-name',
    });
    this.labels.set(labels);
  }

  /** What the scene draws now, for the legend. */
  private legendEntries(s: IKState): LegendEntry[] {
    const th = this.theme,
      t = this.toggles,
      css = cssColor;
    const e: LegendEntry[] = [];
    if (s.goal)
      e.push({ key: 'goal', label: 'goal G (drag it)', color: css(th.goal), glyph: 'ring' });
    e.push({ key: 'effector', label: 'end effector E', color: css(th.effector), glyph: 'dot' });
    const sliding = s.chain.types.includes(JOINT_PRISMATIC);
    e.push({
      key: 'joints',
      label: sliding ? 'hinges (along their axes uⱼ)' : 'joints (along their axes uⱼ)',
      color: css(th.joint),
      glyph: 'block',
    });
    if (sliding)
      e.push({
        key: 'sliders',
        label: 'sliding joints (rod in a sleeve)',
        color: css(th.joint),
        glyph: 'sleeve',
      });
    if (!this.meshLinks(s))
      e.push({ key: 'links', label: 'links', color: css(th.link), glyph: 'line' });
    if (s.mode === 'step')
      e.push({
        key: 'dx',
        label: `next step dX (≥ ${DX_MIN_PX} px long)`,
        color: css(th.step ?? th.highlight),
        glyph: 'arrow',
      });
    if (t.ellipsoid)
      e.push({
        key: 'ellipse',
        label: s.chain.planar ? 'manipulability ellipse' : 'manipulability ellipsoid',
        color: css(th.ellipsoid),
        glyph: 'ellipse',
      });
    if (t.singular)
      e.push({
        key: 'singular',
        label: 'singular directions σᵢuᵢ',
        color: css(th.highlight),
        glyph: 'arrow',
      });
    if (t.trail)
      e.push({ key: 'trail', label: 'trail of E', color: css(th.effector), glyph: 'line' });
    if (s.ghost)
      e.push({
        key: 'compare',
        label: `compare arm (${s.ghost.method === 'pinv' ? 'pseudoinverse' : s.ghost.method.toUpperCase()})`,
        color: css(th.ghost ?? th.highlight),
        glyph: 'dashed',
      });
    if (this.planar) {
      e.push({
        key: 'workspace',
        label: this.planar.inner > 0 ? 'reachable: r ≤ ‖E − P₁‖ ≤ R' : 'reachable: ‖E − P₁‖ ≤ R',
        color: css(th.workspace ?? th.link),
        glyph: 'area',
      });
    }
    return e;
  }

  /** A tree: its pose, every goal and pin, the compare arm; the legend once per tree. */
  private drawTree(s: IKState, tree: TreeView): boolean {
    const changed = s.version !== this.drawn || this.dirty;
    if (changed) {
      this.drawn = s.version;
      this.dirty = false;
      tree.update(s.frames);
      s.effectors.forEach((f, e) => {
        tree.setGoal(e, f.goal);
        tree.setPinned(e, f.pinned);
      });
      if (s.ghost && !this.treeGhost) {
        this.treeGhost = new treeParts!.TreeView(s.chain, this.theme, {
          color: this.theme.ghost ?? this.theme.highlight,
          opacity: 0.35,
        });
        this.stage.scene.add(this.treeGhost.group);
      } else if (!s.ghost && this.treeGhost) {
        this.treeGhost.dispose();
        this.treeGhost = null;
      }
      if (this.treeGhost && s.ghost) this.treeGhost.update(s.ghost.frames);
      const key = `tree${s.ghost?.method ?? '-'}`;
      if (key !== this.legendKey) {
        this.legendKey = key;
        this.legend.update([
          ...treeLegendEntries(s.chain),
          ...(s.ghost
            ? [
                {
                  key: 'compare',
                  label: `compare arm (${s.ghost.method === 'pinv' ? 'pseudoinverse' : s.ghost.method.toUpperCase()})`,
                  color: cssColor(this.theme.ghost ?? this.theme.highlight),
                  glyph: 'dashed' as const,
                },
              ]
            : []),
        ]);
      }
    }
    return this.stage.renderIfChanged(changed);
  }

  /** Whether the scene holds the model's chain (false while a tree's parts load). */
  get built(): boolean {
    return this.chain !== null && (this.arm !== null || this.tree !== null);
  }

  /** A tree: drawn and dragged as on the character page. */
  private buildTree(chain: Chain, parts: typeof import('./treeParts.ts')): void {
    const tree = (this.tree = new parts.TreeView(chain, this.theme));
    this.stage.scene.add(tree.group);
    const m = this.model;
    this.treeGoals = new parts.TreeGoals(this.stage, tree, chain, {
      setGoal: (name, p) => m.setEffectorGoal(name, p),
      pin: (name, on) => m.pin(name, on),
      isPinned: (name) => m.state().effectors.some((e) => e.name === name && e.pinned),
    });
    this.resetView();
    this.drawn = -1;
    this.dirty = true;
  }

  private build(s: IKState): void {
    this.disposeArm();
    const chain = (this.chain = s.chain),
      sc = drawnScale(chain);
    if (chain.isTree) {
      this.labels.visible = false;
      this.labels.set([]);
      if (treeParts) this.buildTree(chain, treeParts);
      else {
        treePartsLoading ??= import('./treeParts.ts').then((m) => {
          treeParts = m;
        });
        void treePartsLoading.then(
          () => {
            // still this tree (not another chain chosen meanwhile)
            if (this.chain === chain && !this.tree) this.buildTree(chain, treeParts!);
          },
          (e: unknown) => {
            treePartsLoading = null;
            this.onLoadError(
              `The tree's drawing could not be loaded (${e instanceof Error ? e.message : String(e)}): reload the page, online.`,
            );
          },
        );
      }
      return;
    }
    this.arm = new ArmView(chain, this.theme, false, () => (this.dirty = true));
    this.stage.scene.add(this.arm.group);
    this.axes = new FrameAxes(chain, 0.15 * sc);
    this.stage.scene.add(this.axes.object);
    this.drag = new GoalDrag({
      stage: this.stage,
      goal: this.arm.goal,
      planar: chain.planar,
      scale: sc,
      onMove: (p) => this.model.setGoal([p.x, p.y, p.z]),
      onDragStart: () => this.goalMoved(),
      // a press on a handle of the gizmo is the gizmo's; a press on the sphere elsewhere drags it
      blocked: () =>
        this.gizmo !== null &&
        this.gizmo.controls.axis !== null &&
        this.gizmo.controls.object === this.arm?.goal,
    });
    const pl = chain.planar;
    this.planar = planarFrame(chain);
    if (this.planar) {
      this.workspace = new WorkspaceRegion(this.planar, this.theme);
      this.stage.scene.add(this.workspace.object);
    }
    this.resetView();
    this.ghost = null;
    if (!pl) void this.attachGizmo(s.orientation ? 'rotate' : 'translate');
    else if (this.gizmo) {
      this.gizmo.controls.detach();
      this.gizmo.helper.visible = false;
    }
    this.drawn = -1;
  }

  private syncGhost(s: IKState): void {
    if (s.ghost && !this.ghost) {
      this.ghost = new ArmView(s.chain, this.theme, true, () => (this.dirty = true));
      this.stage.scene.add(this.ghost.group);
    } else if (!s.ghost && this.ghost) {
      this.ghost.dispose();
      this.ghost = null;
    }
    if (this.ghost && s.ghost) this.ghost.update(s.ghost.frames);
  }

  /** Orientation goals: the goal's and the end effector's frames, and the gizmo in rotate mode. */
  private syncOrientation(s: IKState): void {
    const on = s.orientation !== null && !s.chain.planar,
      arm = this.arm!;
    if (on !== this.orientationShown) {
      this.orientationShown = on;
      if (!s.chain.planar) void this.attachGizmo(on ? 'rotate' : 'translate');
    }
    arm.showOrientation(on ? s.orientation : null, s.frames);
  }

  /** The end effector's orientation as a quaternion (for turning an orientation goal on without a jump). */
  effectorQuaternion(s: IKState): [number, number, number, number] {
    const q = this.arm!.goal.quaternion.clone().setFromRotationMatrix(
      new Matrix4().fromArray(s.frames, 16 * s.chain.jointCount),
    );
    return [q.x, q.y, q.z, q.w];
  }

  /** The gizmo (loaded when first needed): translate moves the goal, rotate turns its frame. */
  private async attachGizmo(mode: 'translate' | 'rotate'): Promise<void> {
    if (!this.gizmo) {
      this.gizmoLoading ??= import('three/examples/jsm/controls/TransformControls.js').then(
        ({ TransformControls }) => {
          const controls = new TransformControls(this.stage.camera, this.canvas);
          controls.setSpace('world');
          // the handle under the pointer is drawn highlighted: a change of the scene
          controls.addEventListener('change', () => {
            this.dirty = true;
          });
          controls.addEventListener('dragging-changed', (e) => {
            this.stage.controls.enabled = !(e as unknown as { value: boolean }).value;
          });
          controls.addEventListener('objectChange', () => {
            const g = this.arm?.goal;
            if (!g) return;
            // translate: the gizmo moved the goal; rotate: it turned it, and the position stays
            if (controls.mode === 'translate')
              this.model.setGoal([g.position.x, g.position.y, g.position.z]);
            else
              this.model.setOrientation([
                g.quaternion.x,
                g.quaternion.y,
                g.quaternion.z,
                g.quaternion.w,
              ]);
          });
          const helper = controls.getHelper();
          this.stage.scene.add(helper);
          this.gizmo = { controls, helper };
        },
      );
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
    this.treeGoals?.dispose();
    this.tree?.dispose();
    this.treeGhost?.dispose();
    this.tree = this.treeGhost = null;
    this.treeGoals = null;
    this.legendKey = '';
    if (this.gizmo) {
      this.gizmo.controls.detach();
      this.gizmo.helper.visible = false;
    }
    this.orientationShown = false;
    this.drag?.dispose();
    this.workspace?.dispose();
    this.planeAxes?.dispose();
    this.workspace = null;
    this.planeAxes = null;
    this.planar = null;
    this.laidOut = '';
    this.arm?.dispose();
    this.ghost?.dispose();
    this.axes?.dispose();
    this.arm = this.ghost = null;
    this.drag = null;
    this.axes = null;
  }

  /** Whether edges are multisampled (not on a software renderer: see scene/webgl.ts). */
  get antialias(): boolean {
    return this.stage.antialias;
  }

  /** The scene as shown, drawn again at `scale` pixels per CSS pixel (Save image). */
  renderAt(scale: number): HTMLCanvasElement | null {
    return this.stage.renderAt(scale);
  }

  /** three.js's counts of live GPU resources (for leak checks), and the last drawn frame's draw calls and triangles. */
  rendererInfo(): Record<string, number> {
    const info = this.stage.renderer.info;
    return {
      ...info.memory,
      programs: info.programs?.length ?? 0,
      calls: info.render.calls,
      triangles: info.render.triangles,
      antialias: Number(this.stage.antialias),
    };
  }
}

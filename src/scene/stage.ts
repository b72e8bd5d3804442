/**
 * The three.js stage: renderer, cameras, orbit controls, lights, resize and WebGL context loss.
 * Two cameras: a perspective one that orbits (spatial chains, and the 3-D view of a planar one),
 * and an orthographic one square to a planar chain's plane (the planar view: true lengths, no
 * orbit, so that the reach circle and the axes' ticks read as they would on the blackboard).
 */
import {
  AmbientLight,
  Color,
  DirectionalLight,
  GridHelper,
  OrthographicCamera,
  PerspectiveCamera,
  Scene,
  Vector2,
  Vector3,
  WebGLRenderer,
  type Raycaster,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { Theme } from '../theme/palette.ts';
import type { Chain } from '../solver/index.ts';
import { softwareWebGL } from './webgl.ts';
import { drawnScale } from './pixels.ts';

const _ndc = /*@__PURE__*/ new Vector2();

export class WebGLUnavailableError extends Error {
  constructor(cause?: unknown) {
    super(
      'This page needs WebGL, and the browser could not create a WebGL context. Try another browser, or enable hardware acceleration in its settings.',
    );
    this.name = 'WebGLUnavailableError';
    if (cause !== undefined) (this as { cause?: unknown }).cause = cause;
  }
}

export interface StageEvents {
  onContextLost?: () => void;
  onContextRestored?: () => void;
}

export class Stage {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly perspective = new PerspectiveCamera(45, 1, 0.01, 1000);
  readonly orthographic = new OrthographicCamera(-1, 1, 1, -1, 0.01, 1000);
  /** The camera in use: `perspective`, or `orthographic` in the planar view (planarView). */
  camera: PerspectiveCamera | OrthographicCamera = this.perspective;
  /** Orbits the perspective camera; off in the planar view. */
  readonly controls: OrbitControls;
  /** The planar view's half height in world units (its width follows the aspect). */
  private orthoHalfHeight = 1;
  private readonly grid: GridHelper;
  private readonly resizeObserver: ResizeObserver;
  private contextLost = false;
  /** Multisampled edges: off on a software renderer (webgl.ts softwareWebGL), where they cost too much. */
  readonly antialias = !softwareWebGL();

  /**
   * `gridExtent`: the floor grid's side, × `scale`, in cells of 0.2 × scale (a lesson's planar
   * figure, face on across a wide canvas, needs more of it than the tilted view does).
   */
  constructor(
    readonly container: HTMLElement,
    theme: Theme,
    scale: number,
    events: StageEvents = {},
    gridExtent = 4,
  ) {
    try {
      this.renderer = new WebGLRenderer({
        antialias: this.antialias,
        preserveDrawingBuffer: false,
      });
    } catch (e) {
      throw new WebGLUnavailableError(e);
    }
    const canvas = this.renderer.domElement;
    canvas.tabIndex = 0;
    canvas.setAttribute('role', 'application');
    canvas.setAttribute(
      'aria-label',
      'The kinematic chain and its goal. Arrow keys and Page Up/Down move the goal; press ? for all keys.',
    );
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    container.appendChild(canvas);

    this.scene.background = new Color(theme.background);
    this.scene.add(new AmbientLight(0xffffff, 0.6));
    const sun = new DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, 3, 4);
    this.scene.add(sun);
    this.grid = new GridHelper(
      gridExtent * scale,
      Math.round(5 * gridExtent),
      theme.grid,
      theme.grid,
    );
    this.grid.rotation.x = Math.PI / 2; // the xy-plane: z is up, as in the lecture's frames
    this.scene.add(this.grid);

    this.perspective.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.perspective, canvas);
    this.controls.enableDamping = false;

    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      this.contextLost = true;
      events.onContextLost?.();
    });
    canvas.addEventListener('webglcontextrestored', () => {
      this.contextLost = false;
      this.invalidate();
      events.onContextRestored?.();
    });
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
  }

  /**
   * Put the floor grid at height z (world; 0, the world's xy-plane, until set): a character's
   * floor under its feet rather than through its root.
   */
  setFloor(z: number): void {
    if (Number.isFinite(z)) this.grid.position.z = z;
  }

  /** The floor grid's height z (world). */
  get floor(): number {
    return this.grid.position.z;
  }

  /**
   * Look at `target` from `direction` at a distance that shows a chain of reach `scale`
   * (`distance` × scale away: 2.8 leaves room around the whole reach).
   */
  frame(target: Vector3, direction: Vector3, scale: number, distance = 2.8): void {
    this.camera = this.perspective;
    this.controls.enabled = true;
    const cam = this.perspective;
    this.controls.target.copy(target);
    cam.position
      .copy(direction)
      .normalize()
      .multiplyScalar(distance * scale)
      .add(target);
    cam.near = scale / 100;
    cam.far = scale * 100;
    cam.updateProjectionMatrix();
    this.controls.update();
  }

  /**
   * The planar view: the orthographic camera looks along −normal at `center`, with `up` up on
   * the screen, and shows `halfHeight` world units above and below the centre (the width follows
   * the canvas). Orbit is off; frame() or frameChain() with `planar = false` leaves the view.
   */
  planarView(center: Vector3, normal: Vector3, up: Vector3, halfHeight: number): void {
    const cam = this.orthographic;
    this.camera = cam;
    this.controls.enabled = false;
    this.orthoHalfHeight = halfHeight;
    cam.up.copy(up);
    cam.position
      .copy(normal)
      .normalize()
      .multiplyScalar(10 * halfHeight)
      .add(center);
    cam.near = halfHeight / 100;
    cam.far = 100 * halfHeight;
    cam.zoom = 1;
    cam.lookAt(center);
    this.updateOrthographic();
  }

  /** Whether the planar view is shown. */
  get planar(): boolean {
    return this.camera === this.orthographic;
  }

  private updateOrthographic(): void {
    // the square ±halfHeight always fits: on a canvas taller than wide (a phone) the width is
    // what bounds it
    const aspect = this.perspective.aspect,
      fit = aspect < 1 ? this.orthoHalfHeight / aspect : this.orthoHalfHeight;
    const cam = this.orthographic,
      h = fit,
      w = h * aspect;
    cam.left = -w;
    cam.right = w;
    cam.top = h;
    cam.bottom = -h;
    cam.updateProjectionMatrix();
  }

  /**
   * Frame a chain: a planar one face on (tilted a little, so that its hinge axes read as axes),
   * a spatial one from the front right, looking a third of the way up its reach; `distance` as
   * in frame(). (The playground's planar view is planarView.)
   */
  frameChain(chain: Chain, distance = 2.8): void {
    const s = drawnScale(chain),
      pl = chain.planar;
    const center = new Vector3(0, 0, pl ? 0 : 0.35 * s);
    const dir = pl
      ? new Vector3(pl.normal[0], pl.normal[1], pl.normal[2]).add(new Vector3(0, -0.18, 0))
      : new Vector3(1.2, -1.6, 0.9);
    this.frame(center, dir, s, distance);
  }

  setTheme(theme: Theme): void {
    this.invalidate();
    (this.scene.background as Color).set(theme.background);
  }

  /** The canvas size (CSS pixels) at the last resize: what the cameras' projections are for. */
  width = 1;
  height = 1;

  resize(): void {
    // setSize writes the canvas's size, which may clear it even when the size stays the same
    this.invalidate();
    const w = Math.max(1, this.container.clientWidth),
      h = Math.max(1, this.container.clientHeight);
    this.width = w;
    this.height = h;
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.perspective.aspect = w / h;
    this.perspective.updateProjectionMatrix();
    this.updateOrthographic();
  }

  /**
   * Called before every draw with the camera and the canvas's CSS height: what must follow the
   * view (a handle kept a minimum size on screen, TreeView.beforeDraw) registers here.
   */
  readonly beforeRender: ((
    camera: PerspectiveCamera | OrthographicCamera,
    heightPx: number,
  ) => void)[] = [];

  render(): void {
    if (this.contextLost) return;
    const h = this.renderer.domElement.clientHeight || 1;
    for (const f of this.beforeRender) f(this.camera, h);
    this.renderer.render(this.scene, this.camera);
    this.keepView();
  }

  /**
   * Draw the scene when `changed` (the caller's scene changed), or when the view did since the
   * last draw: another camera, a camera moved or zoomed (orbit, Reset view, the planar view), a
   * new canvas size or pixel ratio, a restored context. Otherwise the canvas keeps the frame it
   * shows, and the page costs nothing to draw: a software renderer spent more than a core of
   * this machine drawing the same picture 60 times a second. Returns whether it drew.
   */
  renderIfChanged(changed: boolean): boolean {
    if (this.contextLost) return false;
    if (!changed && this.sameView()) return false;
    this.render();
    return true;
  }

  /** The next renderIfChanged draws, whatever changed (a resize, a restored context, a theme). */
  private invalidate(): void {
    this.drawnCamera = null;
  }

  /** The view of the last draw: the camera, its matrixWorld and projection, the drawing buffer's size. */
  private readonly drawnView = new Float64Array(34);
  private drawnCamera: PerspectiveCamera | OrthographicCamera | null = null;

  private sameView(): boolean {
    const cam = this.camera,
      v = this.drawnView,
      gl = this.renderer.getContext();
    if (cam !== this.drawnCamera) return false;
    if (v[32] !== gl.drawingBufferWidth || v[33] !== gl.drawingBufferHeight) return false;
    cam.updateMatrixWorld();
    const m = cam.matrixWorld.elements,
      p = cam.projectionMatrix.elements;
    for (let i = 0; i < 16; i++) if (v[i] !== m[i] || v[16 + i] !== p[i]) return false;
    return true;
  }

  private keepView(): void {
    const cam = this.camera,
      v = this.drawnView,
      gl = this.renderer.getContext();
    v.set(cam.matrixWorld.elements, 0);
    v.set(cam.projectionMatrix.elements, 16);
    v[32] = gl.drawingBufferWidth;
    v[33] = gl.drawingBufferHeight;
    this.drawnCamera = cam;
  }

  /**
   * The scene drawn once more at `scale` pixels per CSS pixel and copied to a 2D canvas (Save
   * image); or null while the context is lost. The renderer is back at its own pixel ratio, and
   * the screen redrawn, before this returns. The browser may give a smaller drawing buffer than
   * asked for (its largest): the copy has the size it got.
   */
  renderAt(scale: number): HTMLCanvasElement | null {
    if (this.contextLost) return null;
    const r = this.renderer,
      own = r.getPixelRatio(),
      gl = r.getContext();
    const out = document.createElement('canvas');
    try {
      r.setPixelRatio(scale);
      r.render(this.scene, this.camera);
      // copied in the same task as the render: the drawing buffer is not cleared before then
      out.width = gl.drawingBufferWidth;
      out.height = gl.drawingBufferHeight;
      out.getContext('2d')?.drawImage(r.domElement, 0, 0);
    } finally {
      r.setPixelRatio(own);
      r.render(this.scene, this.camera);
    }
    return out;
  }

  /** The ray through client (CSS pixel) coordinates, from the camera in use: toScreen's inverse. Writes `ray`, returns it. */
  rayAt(ray: Raycaster, clientX: number, clientY: number): Raycaster {
    // the camera as it is now (its matrices follow a move only at the next draw otherwise)
    this.camera.updateMatrixWorld();
    const r = this.renderer.domElement.getBoundingClientRect();
    _ndc.set(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    ray.setFromCamera(_ndc, this.camera);
    return ray;
  }

  /** Client (CSS pixel) coordinates of a world point. */
  toScreen(p: Vector3): { x: number; y: number } {
    // the camera as it is now: after Reset view and before the next draw, its matrixWorldInverse
    // was still the orbited one's (reset.e2e read a point 1,600 px off)
    this.camera.updateMatrixWorld();
    const v = p.clone().project(this.camera);
    const r = this.renderer.domElement.getBoundingClientRect();
    return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
  }

  dispose(): void {
    this.resizeObserver.disconnect();
    this.controls.dispose();
    this.grid.geometry.dispose();
    (this.grid.material as { dispose(): void }).dispose();
    this.renderer.dispose();
    this.renderer.domElement.remove();
  }
}

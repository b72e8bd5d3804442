/**
 * The planar view of a planar chain: how to frame it square to its plane, the reachable
 * workspace (the annulus r ≤ ‖E − P₁‖ ≤ R of the lecture's reachability test, task.ts
 * reachBounds) shaded in the plane, and the plane's two axes with tick marks. The tick values
 * come from the page (round numbers are a presentation matter); the labels are the page's DOM.
 */
import {
  BufferGeometry,
  CircleGeometry,
  DoubleSide,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineLoop,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  Quaternion,
  RingGeometry,
  Vector3,
} from 'three';
import { type Chain, reachBounds } from '../solver/index.ts';
import type { Theme } from '../theme/palette.ts';

/** How much beyond the outer reach R the planar view shows (each side). */
const VIEW_MARGIN = 1.15;
/** Segments of the reach circles. */
const CIRCLE_SEGMENTS = 160;
/** Opacity of the shaded workspace: enough to see on a projector, light enough to draw over. */
const WORKSPACE_OPACITY = 0.14;

const _z = /*@__PURE__*/ new Vector3(0, 0, 1);

/** Where a planar chain is seen from in the planar view. */
export interface PlanarFrame {
  /** The view's centre: P₁, the point every pose keeps fixed, in the plane. */
  center: Vector3;
  /** The plane's unit normal (the camera looks along −normal). */
  normal: Vector3;
  /** The in-plane axes: `right` to the right of the screen, `up` up (right × up = normal). */
  right: Vector3;
  up: Vector3;
  /** The plane's origin (axes cross here) and the axes' names ('x', 'y', or 'e₁', 'e₂'). */
  origin: Vector3;
  names: [string, string];
  /** Half the height shown, world units: VIEW_MARGIN × the outer reach. */
  halfHeight: number;
  /** The reach bounds in the plane: r and R (R finite here). */
  inner: number;
  outer: number;
}

/** The name of a unit vector that is a world axis, else `fallback`. */
function axisName(v: Vector3, fallback: string): string {
  const names = ['x', 'y', 'z'],
    c = [v.x, v.y, v.z];
  for (let i = 0; i < 3; i++)
    if (Math.abs(Math.abs(c[i]) - 1) < 1e-9) return c[i] > 0 ? names[i] : `−${names[i]}`;
  return fallback;
}

/** The planar view's frame of a chain, or null for a spatial chain. */
export function planarFrame(chain: Chain): PlanarFrame | null {
  const pl = chain.planar;
  if (!pl) return null;
  const b = reachBounds(chain);
  const normal = new Vector3(...pl.normal),
    right = new Vector3(...pl.e1),
    up = new Vector3(...pl.e2);
  const origin = new Vector3(...pl.origin);
  // P₁ projected into the plane (it lies in it for a planar chain; rounding aside)
  const a = new Vector3(...b.anchor);
  const center = a.clone().addScaledVector(normal, -a.clone().sub(origin).dot(normal));
  const outer = Number.isFinite(b.outer) ? b.outer : 1.2 * chain.scale;
  return {
    center,
    normal,
    right,
    up,
    origin,
    names: [axisName(right, 'e₁'), axisName(up, 'e₂')],
    halfHeight: VIEW_MARGIN * Math.max(outer, 1e-9),
    inner: b.inner,
    outer,
  };
}

/** The reachable workspace: r ≤ ‖E − P₁‖ ≤ R shaded, and its two circles drawn (R only when r = 0). */
export class WorkspaceRegion {
  readonly object = new Group();
  private readonly disposables: { dispose(): void }[] = [];

  constructor(f: PlanarFrame, theme: Theme) {
    const color = theme.workspace ?? theme.link;
    const fill =
      f.inner > 0
        ? new RingGeometry(f.inner, f.outer, CIRCLE_SEGMENTS, 1)
        : new CircleGeometry(f.outer, CIRCLE_SEGMENTS);
    const fillMat = new MeshBasicMaterial({
      color,
      transparent: true,
      opacity: WORKSPACE_OPACITY,
      depthWrite: false,
      side: DoubleSide,
    });
    const disc = new Mesh(fill, fillMat);
    disc.renderOrder = -1;
    this.object.add(disc);
    const lineMat = new LineBasicMaterial({ color, transparent: true, opacity: 0.75 });
    for (const r of f.inner > 0 ? [f.inner, f.outer] : [f.outer]) {
      const pts: number[] = [];
      for (let i = 0; i < CIRCLE_SEGMENTS; i++) {
        const t = (2 * Math.PI * i) / CIRCLE_SEGMENTS;
        pts.push(r * Math.cos(t), r * Math.sin(t), 0);
      }
      const g = new BufferGeometry().setAttribute('position', new Float32BufferAttribute(pts, 3));
      this.object.add(new LineLoop(g, lineMat));
      this.disposables.push(g);
    }
    this.disposables.push(fill, fillMat, lineMat);
    // the geometry lies in z = 0 about the origin: turn z onto the plane's normal (and x onto
    // its right axis), and put it at P₁, a hair behind the plane so that the arm draws over it
    const q = new Quaternion().setFromUnitVectors(_z, f.normal);
    this.object.quaternion.copy(q);
    this.object.position.copy(f.center).addScaledVector(f.normal, -1e-3 * f.outer);
    this.object.name = 'reachable workspace';
  }

  dispose(): void {
    this.object.removeFromParent();
    for (const d of this.disposables) d.dispose();
  }
}

/** The plane's two axes through its origin, with a tick mark at each given value (world units). */
export class PlanarAxes {
  readonly object: LineSegments;

  constructor(
    f: PlanarFrame,
    ticksRight: readonly number[],
    ticksUp: readonly number[],
    theme: Theme,
  ) {
    const pts: number[] = [];
    const push = (v: Vector3) => pts.push(v.x, v.y, v.z);
    const w = 2 * f.halfHeight * 4; // longer than any view is wide
    const tick = 0.012 * f.halfHeight;
    const p = new Vector3();
    for (const [axis, other, ticks] of [
      [f.right, f.up, ticksRight],
      [f.up, f.right, ticksUp],
    ] as const) {
      push(p.copy(f.origin).addScaledVector(axis, -w));
      push(p.copy(f.origin).addScaledVector(axis, w));
      for (const t of ticks) {
        push(p.copy(f.origin).addScaledVector(axis, t).addScaledVector(other, -tick));
        push(p.copy(f.origin).addScaledVector(axis, t).addScaledVector(other, tick));
      }
    }
    const g = new BufferGeometry().setAttribute('position', new Float32BufferAttribute(pts, 3));
    this.object = new LineSegments(g, new LineBasicMaterial({ color: theme.axes ?? theme.grid }));
    this.object.name = 'plane axes';
  }

  dispose(): void {
    this.object.removeFromParent();
    this.object.geometry.dispose();
    (this.object.material as LineBasicMaterial).dispose();
  }
}

/** Screen sizes in world units: what a CSS pixel measures at a point, for handles kept a size on screen. */
import { type Camera, Vector3 } from 'three';

const _at = /*@__PURE__*/ new Vector3();

/** World units per CSS pixel at `at`, seen by `camera` in a canvas `heightPx` CSS pixels tall. */
export function worldPerPixel(camera: Camera, at: Vector3, heightPx: number): number {
  const c = camera as Camera & {
    isPerspectiveCamera?: boolean;
    isOrthographicCamera?: boolean;
    fov?: number;
    zoom?: number;
    top?: number;
    bottom?: number;
  };
  if (c.isOrthographicCamera && c.top !== undefined && c.bottom !== undefined)
    return (c.top - c.bottom) / (c.zoom ?? 1) / heightPx;
  camera.getWorldPosition(_at);
  const dist = _at.distanceTo(at);
  return (2 * dist * Math.tan(((c.fov ?? 50) * Math.PI) / 360)) / (c.zoom ?? 1) / heightPx;
}

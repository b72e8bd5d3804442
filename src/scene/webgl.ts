/**
 * Whether the browser can make a WebGL context at all, asked before three.js is loaded (a
 * renderer that fails logs console errors; this does not). No three.js here.
 */
export function webglAvailable(): boolean {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') ?? c.getContext('webgl'));
  } catch {
    return false;
  }
}

export const NO_WEBGL_MESSAGE = 'This figure needs WebGL, and the browser could not create a WebGL context. Try another browser, or turn on hardware acceleration in its settings, then reload.';

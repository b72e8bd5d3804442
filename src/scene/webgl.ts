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

/**
 * Renderers that rasterise on the CPU, without a graphics card (SwiftShader, Mesa's llvmpipe):
 * there, 4× multisampling costs a third to a half of the frame rate (`npm run bench`), so the
 * stages turn antialiasing off and the playground's footer says so.
 */
const SOFTWARE_RENDERER = /swiftshader|llvmpipe|softpipe|software rasterizer/i;
let software: boolean | null = null;

/** Whether WebGL runs on a software renderer (asked once, with a context that is freed again). */
export function softwareWebGL(): boolean {
  if (software !== null) return software;
  software = false;
  try {
    const c = document.createElement('canvas');
    const gl = (c.getContext('webgl2') ?? c.getContext('webgl')) as WebGLRenderingContext | null;
    if (gl) {
      const ext = gl.getExtension('WEBGL_debug_renderer_info');
      const name = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? '');
      software = SOFTWARE_RENDERER.test(name);
      gl.getExtension('WEBGL_lose_context')?.loseContext();
    }
  } catch {
    software = false;
  }
  return software;
}

export const NO_WEBGL_MESSAGE =
  'This figure needs WebGL, and the browser could not create a WebGL context. Try another browser, or turn on hardware acceleration in its settings, then reload.';

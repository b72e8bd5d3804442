/**
 * The join address as a QR code, drawn as one SVG path of its modules, with the four-module
 * quiet zone the standard asks for (ISO/IEC 18004). The encoding runs in qrWorker.ts, loaded
 * only when the first code is drawn.
 */

/** The white border around the code, in modules. */
export const QUIET_ZONE = 4;
const SVG_NS = 'http://www.w3.org/2000/svg';

let worker: Worker | null = null;

/** The modules of `text` (rows of dark = true), encoded by the worker. */
export function qrModules(text: string): Promise<boolean[][]> {
  worker ??= new Worker(new URL('./qrWorker.ts', import.meta.url), { type: 'module' });
  const w = worker;
  return new Promise((ok, fail) => {
    w.onmessage = (e: MessageEvent<boolean[][]>) => ok(e.data);
    w.onerror = () => fail(new Error('the QR code could not be made: type the code instead'));
    w.postMessage(text);
  });
}

/** An SVG of the modules: a white square and one black path, scaled by CSS. */
export function qrSVG(data: boolean[][]): SVGSVGElement {
  const size = data.length;
  const n = size + 2 * QUIET_ZONE;
  let d = '';
  data.forEach((row, y) =>
    row.forEach((dark, x) => {
      if (dark) d += `M${x + QUIET_ZONE} ${y + QUIET_ZONE}h1v1h-1z`;
    }),
  );
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('viewBox', `0 0 ${n} ${n}`);
  svg.setAttribute('shape-rendering', 'crispEdges');
  svg.dataset.modules = String(size);
  const bg = document.createElementNS(SVG_NS, 'rect');
  bg.setAttribute('width', String(n));
  bg.setAttribute('height', String(n));
  bg.setAttribute('fill', '#fff');
  const path = document.createElementNS(SVG_NS, 'path');
  path.setAttribute('d', d);
  path.setAttribute('fill', '#000');
  svg.append(bg, path);
  return svg;
}

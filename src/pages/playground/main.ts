/**
 * Entry of the playground page: check for WebGL first, and explain what to do when there is
 * none; otherwise load the app (three.js and all), which starts as it is imported.
 */
import './playground.css';
import { webglAvailable } from '../../scene/webgl.ts';
import { registerServiceWorker } from '../serviceWorker.ts';
import { joinClassIfAsked } from '../classroom.ts';

registerServiceWorker();
joinClassIfAsked();

function showNoWebGL(detail?: string): void {
  const stage = document.getElementById('stage');
  if (!stage) return;
  const box = document.createElement('div');
  box.className = 'fallback';
  box.setAttribute('role', 'alert');
  const h = document.createElement('h2');
  h.textContent = 'This page needs WebGL';
  const p = document.createElement('p');
  p.textContent =
    'The browser could not create a WebGL context, so the 3D scene cannot be drawn. ' +
    'Try another browser, or turn on hardware acceleration in this browser’s settings, then reload.';
  box.append(h, p);
  if (detail) {
    const d = document.createElement('p');
    d.textContent = detail;
    box.append(d);
  }
  stage.replaceChildren(box);
}

if (!webglAvailable()) showNoWebGL();
else
  import('./app.ts').catch((e: unknown) =>
    showNoWebGL(`(${e instanceof Error ? e.message : String(e)})`),
  );

/**
 * Pages opened from a file. Browsers do not run module scripts from file:// (each import is a
 * cross-origin request, and is blocked), so a double-clicked dist/index.html was a blank page
 * with CORS errors in the console. Every page of the build gets a small classic script in its
 * head that runs even there: on file:// it puts a plain message at the top of the page saying
 * how to serve the folder. Over http(s) it does nothing. Its text is fixed here (textContent
 * only, nothing from the URL).
 */
import type { Plugin } from 'vite';

/** What a page opened from a file says (one paragraph each). */
export const FILE_PROTOCOL_MESSAGE = [
  'This page was opened as a file, and browsers do not run its scripts from file:// (they block the modules it is made of). Serve the folder instead:',
  'in the project folder, run “npm run build” and then “npx vite preview”, and open the address it prints; or serve the dist folder with any static server (for example “python3 -m http.server” inside dist) and open http://localhost:8000/.',
];

/** The inline script (classic, so that it runs from file:// too). */
export function fileProtocolScript(): string {
  return `(function () {
  if (location.protocol !== 'file:') return;
  var text = ${JSON.stringify(FILE_PROTOCOL_MESSAGE)};
  function show() {
    var box = document.createElement('div');
    box.id = 'file-protocol';
    box.setAttribute('role', 'alert');
    box.style.cssText = 'margin:1rem;padding:1rem 1.2rem;max-width:44rem;border:2px solid #d55e00;border-radius:8px;background:#fff;color:#111;font:1rem/1.5 system-ui,sans-serif';
    var h = document.createElement('h2');
    h.textContent = 'Open this page through a web server';
    h.style.margin = '0 0 0.5rem';
    box.appendChild(h);
    text.forEach(function (t) { var p = document.createElement('p'); p.textContent = t; p.style.margin = '0.4rem 0'; box.appendChild(p); });
    document.body.insertBefore(box, document.body.firstChild);
  }
  if (document.body) show(); else document.addEventListener('DOMContentLoaded', show);
})();`;
}

/** The Vite plugin: the script in the head of every HTML page of the build. */
export function fileProtocolNotice(): Plugin {
  return {
    name: 'ik-file-protocol',
    apply: 'build',
    transformIndexHtml() {
      return [{ tag: 'script', children: fileProtocolScript(), injectTo: 'head-prepend' }];
    },
  };
}

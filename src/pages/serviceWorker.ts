/// <reference types="vite/client" />
/**
 * Register the site's service worker (build/serviceWorker.ts): after one visit the pages work
 * offline. Only in a build, and only over http(s): the dev server has no sw.js, and a page opened
 * from a file cannot have a worker (file://, see the page's own message). A refusal (private
 * mode, a blocked origin) leaves the page working online, without a message in the console.
 */
export function registerServiceWorker(fromPage: './sw.js' | '../sw.js' = './sw.js'): void {
  if (
    !import.meta.env.PROD ||
    !('serviceWorker' in navigator) ||
    !/^https?:$/.test(location.protocol)
  )
    return;
  // the worker sits at the site's root: `fromPage` is its address relative to the page
  // (one level up from lessons/)
  const root = new URL(fromPage, location.href);
  window.addEventListener('load', () => {
    navigator.serviceWorker.register(root, { scope: new URL('./', root).href }).catch(() => {
      /* online only */
    });
  });
}

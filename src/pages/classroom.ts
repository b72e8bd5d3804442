/**
 * A page opened with `?class=<code>` joins that live class: the class client
 * (src/class/classClient.ts, README "Live class sessions") is a chunk of its own, joinClass,
 * loaded only then (build/bundleReport.ts ON_DEMAND). Every page calls this once; without
 * ?class= it does nothing. Kept this small on purpose: it is in every page's first load.
 */
export function joinClassIfAsked(): void {
  if (/[?&]class=/.test(location.search)) void import('../class/joinClass.ts');
}

/**
 * Check every lesson without building the site: `npx tsx build/lessons/check.ts`.
 * Prints file:line: message for the first error of each broken lesson, and exits 1 if any.
 */
import { readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { compileLesson } from './compile.ts';
import { LESSONS_DIR, compileLessons, lessonFiles } from './site.ts';

const root = resolve(import.meta.dirname, '../..');
const dir = join(root, LESSONS_DIR);
let failed = 0;
for (const f of lessonFiles(dir)) {
  try {
    const l = compileLesson(`${LESSONS_DIR}/${f}`, readFileSync(join(dir, f), 'utf8'));
    console.log(
      `ok  ${LESSONS_DIR}/${f}: lesson ${l.meta.order}, ${l.figures.length} figures, ${l.exercises.length} exercises, ${l.sections.length} sections, ${l.claims} quoted numbers checked`,
    );
  } catch (e) {
    failed++;
    console.log(`ERR ${(e as Error).message}`);
  }
}
if (!failed) {
  try {
    compileLessons(dir, root);
  } catch (e) {
    failed++;
    console.log(`ERR ${(e as Error).message}`);
  }
}
process.exit(failed ? 1 : 0);

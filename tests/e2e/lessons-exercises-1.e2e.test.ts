/**
 * Every exercise of lessons 1–7, marked through the page (tests/e2e/lessonDriver.ts, exerciseTests);
 * lessons-exercises-2 takes the others, so that the two halves run side by side.
 */
import { exerciseTests } from './lessonDriver.ts';

exerciseTests((l) => l.meta.order <= 7);

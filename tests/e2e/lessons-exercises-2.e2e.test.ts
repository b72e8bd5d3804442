/**
 * Every exercise of lessons 8 on, marked through the page (tests/e2e/lessonDriver.ts, exerciseTests);
 * lessons-exercises-1 takes the others, so that the two halves run side by side.
 */
import { exerciseTests } from './lessonDriver.ts';

exerciseTests((l) => l.meta.order > 7);

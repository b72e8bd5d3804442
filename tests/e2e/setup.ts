/**
 * Setup file of the e2e project (vitest.config: setupFiles), run in each test file's context:
 * the file's shared browser (harness.ts sharedBrowser) is closed once its tests are done.
 */
import { afterAll } from 'vitest';
import { closeSharedBrowser } from './harness.ts';

afterAll(closeSharedBrowser);

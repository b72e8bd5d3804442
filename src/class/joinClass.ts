/** Imported by src/pages/classroom.ts only when the page's address has ?class=: join that class. */
import { startClass } from './classClient.ts';

startClass();

/**
 * Imported by src/pages/classroom.ts only when the page's address has ?class=: join that class,
 * or, with &lead (the dashboard's Follow me), lead it (lead.ts, a chunk of its own).
 */
import { startClass } from './classClient.ts';

if (new URLSearchParams(location.search).has('lead'))
  void import('./lead.ts').then((m) => m.startLead());
else startClass();

/**
 * answers.csv: RFC 4180 (CRLF rows, a cell quoted when it holds a comma, a quote or a line
 * break, quotes doubled), and guarded against formula injection: a text cell that a spreadsheet
 * would read as a formula (starting with =, +, -, @, a tab or a carriage return) gets a leading
 * apostrophe, so `=HYPERLINK(…)` typed as a name is shown as text. Numbers are written from the
 * number itself (a validated finite value), so -0.5 stays a number.
 */
import type { Answer } from './store.ts';

const FORMULA_START = /^[=+\-@\t\r]/;

export function textCell(s: string): string {
  const guarded = FORMULA_START.test(s) ? `'${s}` : s;
  return /[",\r\n]/.test(guarded) ? `"${guarded.replace(/"/g, '""')}"` : guarded;
}

export const CSV_HEADER = ['time', 'student', 'exercise', 'kind', 'value', 'correct'];

export function answersCsv(answers: Answer[]): string {
  const rows = [CSV_HEADER.join(',')];
  for (const a of answers) {
    rows.push(
      [
        new Date(a.at).toISOString(),
        textCell(a.student.name),
        textCell(a.exercise),
        a.kind,
        typeof a.value === 'number' ? String(a.value) : textCell(a.value),
        a.correct ? 'true' : 'false',
      ].join(','),
    );
  }
  return rows.join('\r\n') + '\r\n';
}

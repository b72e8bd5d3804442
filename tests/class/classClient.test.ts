/**
 * The class client's addresses (src/class/classClient.ts): where a push or a lock takes a page,
 * keeping the class and the name. (The client in a page, against the server: tests/e2e/class-student.e2e.test.ts.)
 */
import { describe, expect, it } from 'vitest';
import { currentPage, followURL, pagePath } from '../../src/class/classClient.ts';

describe('the class client’s addresses', () => {
  it('maps the server’s page names to the site’s paths and back', () => {
    for (const [page, path] of [
      ['playground', '/'],
      ['character', '/character.html'],
      ['lessons/04-jacobian.html', '/lessons/04-jacobian.html'],
    ]) {
      expect(pagePath(page)).toBe(path);
      expect(currentPage(path)).toBe(page);
    }
    expect(currentPage('/index.html')).toBe('playground');
  });

  it('a followed push keeps its own state and this page’s class and name', () => {
    const url = new URL(
      followURL({ page: 'character', state: '?preset=humanoid&pose=abc' }, 'ABC234', 'Zoë & co'),
      'http://h',
    );
    expect(url.pathname).toBe('/character.html');
    expect(Object.fromEntries(url.searchParams)).toEqual({
      preset: 'humanoid',
      pose: 'abc',
      class: 'ABC234',
      name: 'Zoë & co',
    });
    // a push that carries class= of its own cannot move the student to another class
    const other = new URL(
      followURL({ page: 'playground', state: 'class=ZZZZZZ&name=x' }, 'ABC234', 'Ada'),
      'http://h',
    );
    expect(other.searchParams.getAll('class')).toEqual(['ABC234']);
    expect(other.searchParams.getAll('name')).toEqual(['Ada']);
  });
});

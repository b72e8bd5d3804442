/**
 * The URDF reader's XML layer: each element's line, attribute decoding, and the malformed input it
 * refuses (each error starting with the line at fault).
 */
import { describe, expect, it } from 'vitest';
import { parseXml, XmlError } from '../../src/robots/xml.ts';

function xmlError(text: string): XmlError {
  try {
    parseXml(text);
  } catch (e) {
    expect(e).toBeInstanceOf(XmlError);
    return e as XmlError;
  }
  throw new Error('expected an XmlError');
}

describe('parseXml', () => {
  it('keeps the line of every element, counting lines inside comments and attribute values', () => {
    const root = parseXml('<a>\n<!-- one\ntwo -->\n<b x="1\n2"/>\n\n<c>\n<d/></c></a>');
    expect(root.line).toBe(1);
    expect(root.children.map((e) => [e.name, e.line])).toEqual([
      ['b', 4],
      ['c', 7],
    ]);
    expect(root.children[1].children[0].line).toBe(8);
  });

  it('decodes the predefined entities and character references in attributes', () => {
    const root = parseXml(`<a v="&lt;&gt;&amp;&quot;&apos;&#65;&#x42;" w='say "hi"'/>`);
    expect(root.attributes.v).toBe(`<>&"'AB`);
    expect(root.attributes.w).toBe('say "hi"');
  });

  it('refuses a closing tag that does not match', () => {
    const e = xmlError('<a>\n<b>\n</a>');
    expect(e.line).toBe(3);
    expect(e.message).toBe('line 3: </a> does not match <b> (opened on line 2)');
  });

  it('refuses an element never closed', () => {
    expect(xmlError('<a>\n  <b>\n').message).toBe(
      'line 2: <b> is never closed (the document ends first)',
    );
  });

  it('refuses a repeated attribute, an unknown entity, an unquoted value', () => {
    expect(xmlError('<a x="1" x="2"/>').message).toMatch(/has attribute x twice/);
    expect(xmlError('<a x="&nbsp;"/>').message).toMatch(/"&nbsp;" is not a known entity/);
    expect(xmlError('<a x=1/>').message).toMatch(/the value of x must be quoted/);
  });

  it('refuses a second root element, text outside it, and an empty document', () => {
    expect(xmlError('<a/>\n<b/>').message).toBe(
      'line 2: <b> is a second root element (the first is <a>)',
    );
    expect(xmlError('<a/> tail').message).toMatch(/text "tail" outside the root element/);
    expect(xmlError('  \n').message).toMatch(/the document has no element/);
  });

  it('refuses an unclosed comment', () => {
    expect(xmlError('<a>\n<!-- open\n</a>').message).toMatch(/^line 2: a comment is never closed/);
  });
});

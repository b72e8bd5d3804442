/**
 * A small XML reader that keeps the line of every element, for URDF files.
 *
 * Why not the browser's DOMParser: it is absent in Node (the tests read URDF there), and it
 * reports neither an element's line nor, in every browser, where a file stops being
 * well-formed. A URDF error has to say which element is wrong and on which line.
 *
 * What it reads: elements, attributes (single or double quotes, the five predefined entities
 * and numeric character references decoded), comments, CDATA sections, processing instructions
 * (the `<?xml …?>` declaration) and a DOCTYPE (skipped, internal subset included; its entities
 * are not expanded). Character data between elements is dropped: URDF keeps everything in
 * attributes. Namespace prefixes stay part of the name (`drake:acceleration`).
 * What it refuses, with an XmlError naming the line: a tag that is not closed, a closing tag
 * that does not match, a repeated attribute, an unknown entity, text or a second element
 * outside the root element, and an empty document.
 */

/** One element: its name, attributes, child elements, and the line (from 1) its start tag opens on. */
export interface XmlElement {
  readonly name: string;
  readonly attributes: Readonly<Record<string, string>>;
  readonly children: readonly XmlElement[];
  readonly line: number;
}

/** Not well-formed XML: the message starts with the line. */
export class XmlError extends Error {
  readonly line: number;
  constructor(line: number, message: string) {
    super(`line ${line}: ${message}`);
    this.name = 'XmlError';
    this.line = line;
  }
}

/** XML names (a practical subset of the spec's NameStartChar / NameChar, non-ASCII letters included). */
const NAME = /[A-Za-z_:\u00C0-\uFFFF][\w.:\u00B7\u00C0-\uFFFF-]*/y;
const SPACE = /[ \t\r\n]*/y;
const PREDEFINED: Readonly<Record<string, string>> = {
  lt: '<',
  gt: '>',
  amp: '&',
  quot: '"',
  apos: "'",
};

/** The offsets at which each line starts, for line numbers by binary search. */
function lineStarts(text: string): number[] {
  const starts = [0];
  for (let i = 0; i < text.length; i++) if (text.charCodeAt(i) === 10) starts.push(i + 1);
  return starts;
}

export function parseXml(text: string): XmlElement {
  if (typeof text !== 'string') throw new XmlError(1, 'the document must be text');
  const starts = lineStarts(text);
  const lineAt = (offset: number): number => {
    let lo = 0,
      hi = starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid] <= offset) lo = mid;
      else hi = mid - 1;
    }
    return lo + 1;
  };
  const fail = (offset: number, message: string): never => {
    throw new XmlError(lineAt(offset), message);
  };

  interface Open {
    name: string;
    attributes: Record<string, string>;
    children: XmlElement[];
    line: number;
  }
  const stack: Open[] = [];
  let root: XmlElement | null = null;
  let i = text.charCodeAt(0) === 0xfeff ? 1 : 0;

  const skipTo = (from: number, end: string, what: string): number => {
    const k = text.indexOf(end, from);
    if (k < 0) fail(from, `${what} is never closed (no "${end}")`);
    return k + end.length;
  };
  const decode = (raw: string, at: number): string =>
    raw.replace(/&([^;&<\s]*);?/g, (whole, ref: string) => {
      if (!whole.endsWith(';'))
        fail(at, `"&${ref}" is not an entity reference (escape & as &amp;)`);
      if (ref in PREDEFINED) return PREDEFINED[ref];
      const m = /^#(?:x([0-9A-Fa-f]+)|([0-9]+))$/.exec(ref);
      if (m) {
        const code = m[1] !== undefined ? parseInt(m[1], 16) : parseInt(m[2], 10);
        if (code > 0 && code <= 0x10ffff) return String.fromCodePoint(code);
      }
      return fail(at, `"&${ref};" is not a known entity`);
    });
  const name = (at: number, what: string): string => {
    NAME.lastIndex = at;
    const m = NAME.exec(text);
    if (!m) fail(at, `expected ${what}, found ${JSON.stringify(text.slice(at, at + 12))}`);
    return m![0];
  };
  const space = (at: number): number => {
    SPACE.lastIndex = at;
    SPACE.exec(text);
    return SPACE.lastIndex;
  };
  const attach = (el: XmlElement, at: number): void => {
    if (stack.length > 0) stack[stack.length - 1].children.push(el);
    else if (root) fail(at, `<${el.name}> is a second root element (the first is <${root.name}>)`);
    else root = el;
  };

  while (i < text.length) {
    const lt = text.indexOf('<', i);
    const chunk = text.slice(i, lt < 0 ? text.length : lt);
    if (stack.length === 0 && chunk.trim() !== '') {
      const first = i + chunk.search(/\S/);
      fail(
        first,
        `text ${JSON.stringify(chunk.trim().split(/\s*\n/)[0].slice(0, 40))} outside the root element`,
      );
    }
    if (lt < 0) break;
    i = lt;
    if (text.startsWith('<!--', i)) {
      i = skipTo(i + 4, '-->', 'a comment');
    } else if (text.startsWith('<![CDATA[', i)) {
      if (stack.length === 0) fail(i, 'a CDATA section outside the root element');
      i = skipTo(i + 9, ']]>', 'a CDATA section');
    } else if (text.startsWith('<?', i)) {
      i = skipTo(i + 2, '?>', 'a processing instruction');
    } else if (text.startsWith('<!DOCTYPE', i)) {
      // skip to the '>' that ends it, past an internal subset [ … ]
      const open = text.indexOf('[', i),
        gt = text.indexOf('>', i);
      i = open >= 0 && (gt < 0 || open < gt) ? skipTo(open, ']', 'a DOCTYPE') : i;
      i = skipTo(i, '>', 'a DOCTYPE');
    } else if (text.startsWith('</', i)) {
      const tagName = name(i + 2, 'a tag name after "</"');
      let k = space(i + 2 + tagName.length);
      if (text[k] !== '>') fail(k, `</${tagName} is not closed with ">"`);
      k++;
      const top = stack.pop();
      if (!top) fail(i, `</${tagName}> closes no open element`);
      if (top!.name !== tagName)
        fail(i, `</${tagName}> does not match <${top!.name}> (opened on line ${top!.line})`);
      const el: XmlElement = Object.freeze({
        name: top!.name,
        attributes: Object.freeze(top!.attributes),
        children: Object.freeze(top!.children),
        line: top!.line,
      });
      attach(el, i);
      i = k;
    } else if (text.startsWith('<!', i)) {
      fail(i, `unsupported markup ${JSON.stringify(text.slice(i, i + 10))}`);
    } else {
      const start = i;
      const tagName = name(i + 1, 'a tag name after "<"');
      const attributes: Record<string, string> = Object.create(null) as Record<string, string>;
      let k = i + 1 + tagName.length;
      for (;;) {
        const afterSpace = space(k);
        const c = text[afterSpace];
        if (c === '>' || (c === '/' && text[afterSpace + 1] === '>')) {
          k = afterSpace;
          break;
        }
        if (c === undefined) fail(start, `<${tagName}> is never closed with ">"`);
        if (afterSpace === k)
          fail(k, `<${tagName}>: expected a space, ">" or "/>" before ${JSON.stringify(c)}`);
        const attr = name(afterSpace, `an attribute name in <${tagName}>`);
        k = space(afterSpace + attr.length);
        if (text[k] !== '=') fail(k, `<${tagName}>: attribute ${attr} has no "=" and value`);
        k = space(k + 1);
        const q = text[k];
        if (q !== '"' && q !== "'") fail(k, `<${tagName}>: the value of ${attr} must be quoted`);
        const end = text.indexOf(q, k + 1);
        if (end < 0) fail(k, `<${tagName}>: the value of ${attr} is never closed`);
        const raw = text.slice(k + 1, end);
        if (raw.includes('<')) fail(k, `<${tagName}>: the value of ${attr} contains "<"`);
        if (attr in attributes) fail(afterSpace, `<${tagName}> has attribute ${attr} twice`);
        attributes[attr] = decode(raw, k);
        k = end + 1;
      }
      const line = lineAt(start);
      if (text[k] === '/') {
        attach(
          Object.freeze({ name: tagName, attributes, children: Object.freeze([]), line }),
          start,
        );
        i = k + 2;
      } else {
        stack.push({ name: tagName, attributes, children: [], line });
        i = k + 1;
      }
    }
  }
  if (stack.length > 0) {
    const top = stack[stack.length - 1];
    throw new XmlError(top.line, `<${top.name}> is never closed (the document ends first)`);
  }
  if (!root) throw new XmlError(lineAt(text.length), 'the document has no element');
  return root;
}

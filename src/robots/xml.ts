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

interface Open {
  name: string;
  attributes: Record<string, string>;
  children: XmlElement[];
  line: number;
}

/** One pass over the text: `i` the offset read to, `stack` the elements open, `root` once closed. */
class Reader {
  private readonly starts = [0];
  private readonly stack: Open[] = [];
  private root: XmlElement | null = null;
  private i: number;

  constructor(private readonly text: string) {
    for (let k = 0; k < text.length; k++) if (text.charCodeAt(k) === 10) this.starts.push(k + 1);
    this.i = text.charCodeAt(0) === 0xfeff ? 1 : 0;
  }

  /** The line (from 1) of an offset, by binary search over the line starts. */
  lineAt(offset: number): number {
    let lo = 0,
      hi = this.starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.starts[mid] <= offset) lo = mid;
      else hi = mid - 1;
    }
    return lo + 1;
  }

  fail(offset: number, message: string): never {
    throw new XmlError(this.lineAt(offset), message);
  }

  /** The offset just past `end`, searched from `from`. */
  private skipTo(from: number, end: string, what: string): number {
    const k = this.text.indexOf(end, from);
    if (k < 0) this.fail(from, `${what} is never closed (no "${end}")`);
    return k + end.length;
  }

  private decode(raw: string, at: number): string {
    return raw.replace(/&([^;&<\s]*);?/g, (whole, ref: string) => {
      if (!whole.endsWith(';'))
        this.fail(at, `"&${ref}" is not an entity reference (escape & as &amp;)`);
      if (ref in PREDEFINED) return PREDEFINED[ref];
      const m = /^#(?:x([0-9A-Fa-f]+)|([0-9]+))$/.exec(ref);
      if (m) {
        const code = m[1] !== undefined ? parseInt(m[1], 16) : parseInt(m[2], 10);
        if (code > 0 && code <= 0x10ffff) return String.fromCodePoint(code);
      }
      return this.fail(at, `"&${ref};" is not a known entity`);
    });
  }

  private name(at: number, what: string): string {
    NAME.lastIndex = at;
    const m = NAME.exec(this.text);
    if (!m)
      this.fail(at, `expected ${what}, found ${JSON.stringify(this.text.slice(at, at + 12))}`);
    return m![0];
  }

  private space(at: number): number {
    SPACE.lastIndex = at;
    SPACE.exec(this.text);
    return SPACE.lastIndex;
  }

  private attach(el: XmlElement, at: number): void {
    if (this.stack.length > 0) this.stack[this.stack.length - 1].children.push(el);
    else if (this.root)
      this.fail(at, `<${el.name}> is a second root element (the first is <${this.root.name}>)`);
    else this.root = el;
  }

  /** The whole document: its root element. */
  read(): XmlElement {
    const text = this.text;
    while (this.i < text.length) {
      const lt = text.indexOf('<', this.i);
      const chunk = text.slice(this.i, lt < 0 ? text.length : lt);
      if (this.stack.length === 0 && chunk.trim() !== '') {
        const first = this.i + chunk.search(/\S/);
        this.fail(
          first,
          `text ${JSON.stringify(chunk.trim().split(/\s*\n/)[0].slice(0, 40))} outside the root element`,
        );
      }
      if (lt < 0) break;
      this.i = this.markup(lt);
    }
    if (this.stack.length > 0) {
      const top = this.stack[this.stack.length - 1];
      throw new XmlError(top.line, `<${top.name}> is never closed (the document ends first)`);
    }
    if (!this.root) throw new XmlError(this.lineAt(text.length), 'the document has no element');
    return this.root;
  }

  /** The markup at `i` (a '<'): returns the offset after it. */
  private markup(i: number): number {
    const text = this.text;
    if (text.startsWith('<!--', i)) return this.skipTo(i + 4, '-->', 'a comment');
    if (text.startsWith('<![CDATA[', i)) {
      if (this.stack.length === 0) this.fail(i, 'a CDATA section outside the root element');
      return this.skipTo(i + 9, ']]>', 'a CDATA section');
    }
    if (text.startsWith('<?', i)) return this.skipTo(i + 2, '?>', 'a processing instruction');
    if (text.startsWith('<!DOCTYPE', i)) {
      // skip to the '>' that ends it, past an internal subset [ … ]
      const open = text.indexOf('[', i),
        gt = text.indexOf('>', i);
      const from = open >= 0 && (gt < 0 || open < gt) ? this.skipTo(open, ']', 'a DOCTYPE') : i;
      return this.skipTo(from, '>', 'a DOCTYPE');
    }
    if (text.startsWith('</', i)) return this.endTag(i);
    if (text.startsWith('<!', i))
      this.fail(i, `unsupported markup ${JSON.stringify(text.slice(i, i + 10))}`);
    return this.startTag(i);
  }

  private endTag(i: number): number {
    const tagName = this.name(i + 2, 'a tag name after "</"');
    const k = this.space(i + 2 + tagName.length);
    if (this.text[k] !== '>') this.fail(k, `</${tagName} is not closed with ">"`);
    const top = this.stack.pop();
    if (!top) this.fail(i, `</${tagName}> closes no open element`);
    if (top!.name !== tagName)
      this.fail(i, `</${tagName}> does not match <${top!.name}> (opened on line ${top!.line})`);
    this.attach(
      Object.freeze({
        name: top!.name,
        attributes: Object.freeze(top!.attributes),
        children: Object.freeze(top!.children),
        line: top!.line,
      }),
      i,
    );
    return k + 1;
  }

  private startTag(start: number): number {
    const text = this.text;
    const tagName = this.name(start + 1, 'a tag name after "<"');
    const attributes: Record<string, string> = Object.create(null) as Record<string, string>;
    let k = start + 1 + tagName.length;
    for (;;) {
      const at = this.space(k);
      const c = text[at];
      if (c === '>' || (c === '/' && text[at + 1] === '>')) {
        k = at;
        break;
      }
      if (c === undefined) this.fail(start, `<${tagName}> is never closed with ">"`);
      if (at === k)
        this.fail(k, `<${tagName}>: expected a space, ">" or "/>" before ${JSON.stringify(c)}`);
      const attr = this.name(at, `an attribute name in <${tagName}>`);
      k = this.space(at + attr.length);
      if (text[k] !== '=') this.fail(k, `<${tagName}>: attribute ${attr} has no "=" and value`);
      k = this.space(k + 1);
      const q = text[k];
      if (q !== '"' && q !== "'") this.fail(k, `<${tagName}>: the value of ${attr} must be quoted`);
      const end = text.indexOf(q, k + 1);
      if (end < 0) this.fail(k, `<${tagName}>: the value of ${attr} is never closed`);
      const raw = text.slice(k + 1, end);
      if (raw.includes('<')) this.fail(k, `<${tagName}>: the value of ${attr} contains "<"`);
      if (attr in attributes) this.fail(at, `<${tagName}> has attribute ${attr} twice`);
      attributes[attr] = this.decode(raw, k);
      k = end + 1;
    }
    const line = this.lineAt(start);
    if (text[k] === '/') {
      this.attach(
        Object.freeze({
          name: tagName,
          attributes: Object.freeze(attributes),
          children: Object.freeze([]),
          line,
        }),
        start,
      );
      return k + 2;
    }
    this.stack.push({ name: tagName, attributes, children: [], line });
    return k + 1;
  }
}

/** Parse XML text into its root element (see the module's comment); throws XmlError naming the line. */
export function parseXml(text: string): XmlElement {
  if (typeof text !== 'string') throw new XmlError(1, 'the document must be text');
  return new Reader(text).read();
}

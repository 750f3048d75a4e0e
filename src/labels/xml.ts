import { DecorumError } from '../core/index.js';

/**
 * A small XML reader and writer for ELAN files, the same in Node and the browser (no DOMParser).
 * It reads elements, attributes, text and CDATA; it skips comments, processing instructions and the
 * DOCTYPE, and expands only the five predefined and numeric entities, so a hostile file cannot make it
 * fetch anything or blow up through entity expansion. Namespaces are kept as part of the name.
 */
export interface XmlElement {
  name: string;
  attrs: Record<string, string>;
  children: XmlElement[];
  /** The element's own text (its text and CDATA children joined), entities decoded. */
  text: string;
  /** 1-based line the start tag is on, for error messages. */
  line: number;
}

const MAX_DEPTH = 256;
const NAME = /^[A-Za-z_:][-A-Za-z0-9_:.]*/;

export function parseXml(src: string, fileName = 'file.xml'): XmlElement {
  let i = src.charCodeAt(0) === 0xfeff ? 1 : 0;
  let line = 1;
  const fail = (msg: string): never => {
    throw new DecorumError(`not well-formed XML: ${msg}`, { file: fileName, line });
  };
  /** Moves to `to`, counting newlines on the way. */
  const advance = (to: number) => {
    for (; i < to; i++) if (src.charCodeAt(i) === 10) line++;
  };
  const skipPast = (end: string, what: string) => {
    const k = src.indexOf(end, i);
    if (k < 0) fail(`${what} is never closed`);
    advance(k + end.length);
  };

  const stack: XmlElement[] = [];
  let root: XmlElement | undefined;
  while (i < src.length) {
    const lt = src.indexOf('<', i);
    const textEnd = lt < 0 ? src.length : lt;
    if (textEnd > i) {
      const raw = src.slice(i, textEnd);
      const top = stack[stack.length - 1];
      if (top) top.text += decodeEntities(raw, fail);
      else if (raw.trim()) fail('text outside the root element');
      advance(textEnd);
      continue;
    }
    if (src.startsWith('<!--', i)) skipPast('-->', 'a comment');
    else if (src.startsWith('<![CDATA[', i)) {
      const k = src.indexOf(']]>', i);
      if (k < 0) fail('a CDATA section is never closed');
      const top = stack[stack.length - 1];
      if (!top) fail('CDATA outside the root element');
      top!.text += src.slice(i + 9, k);
      advance(k + 3);
    } else if (src.startsWith('<?', i)) skipPast('?>', 'a processing instruction');
    else if (src.startsWith('<!DOCTYPE', i)) skipDoctype();
    else if (src.startsWith('</', i)) {
      advance(i + 2);
      const name = NAME.exec(src.slice(i, i + 200))?.[0];
      if (!name) fail('a closing tag without a name');
      advance(i + name!.length);
      skipSpace();
      if (src[i] !== '>') fail(`the closing tag </${name} is not closed with ">"`);
      advance(i + 1);
      const open = stack.pop();
      if (!open) fail(`</${name}> closes nothing`);
      if (open!.name !== name) fail(`</${name}> closes <${open!.name}> (opened on line ${open!.line})`);
    } else openTag();
  }
  if (stack.length) fail(`<${stack[stack.length - 1]!.name}> (line ${stack[stack.length - 1]!.line}) is never closed`);
  if (!root) fail('no root element');
  return root!;

  function skipSpace() {
    while (i < src.length && /\s/.test(src[i]!)) advance(i + 1);
  }

  function skipDoctype() {
    // The internal subset [...] may hold '>' characters; entity declarations in it are ignored.
    let depth = 0;
    for (; i < src.length; advance(i + 1)) {
      const c = src[i];
      if (c === '[') depth++;
      else if (c === ']') depth--;
      else if (c === '>' && depth <= 0) {
        advance(i + 1);
        return;
      }
    }
    fail('the DOCTYPE is never closed');
  }

  function openTag() {
    const tagLine = line;
    advance(i + 1);
    const name = NAME.exec(src.slice(i, i + 200))?.[0];
    if (!name) fail('"<" that starts no tag (write &lt; in text)');
    advance(i + name!.length);
    const el: XmlElement = { name: name!, attrs: {}, children: [], text: '', line: tagLine };
    for (;;) {
      skipSpace();
      if (i >= src.length) fail(`the tag <${name} is never closed`);
      if (src.startsWith('/>', i)) {
        advance(i + 2);
        attach(el);
        return;
      }
      if (src[i] === '>') {
        advance(i + 1);
        attach(el);
        stack.push(el);
        if (stack.length > MAX_DEPTH) fail(`elements nested deeper than ${MAX_DEPTH}`);
        return;
      }
      const attr = NAME.exec(src.slice(i, i + 200))?.[0];
      if (!attr) fail(`unexpected "${src[i]}" in the tag <${name}>`);
      advance(i + attr!.length);
      skipSpace();
      if (src[i] !== '=') fail(`the attribute ${attr} of <${name}> has no value`);
      advance(i + 1);
      skipSpace();
      const q = src[i];
      if (q !== '"' && q !== "'") fail(`the value of ${attr} in <${name}> is not quoted`);
      const end = src.indexOf(q!, i + 1);
      if (end < 0) fail(`the value of ${attr} in <${name}> is never closed`);
      const value = src.slice(i + 1, end);
      if (value.includes('<')) fail(`"<" inside the value of ${attr} in <${name}>`);
      if (attr! in el.attrs) fail(`the attribute ${attr} appears twice in <${name}>`);
      // Attribute-value normalisation: literal whitespace becomes spaces; &#10; etc. survive.
      el.attrs[attr!] = decodeEntities(value.replace(/[\t\n\r]/g, ' '), fail);
      advance(end + 1);
    }
  }

  function attach(el: XmlElement) {
    const parent = stack[stack.length - 1];
    if (parent) parent.children.push(el);
    else if (root) fail(`a second root element <${el.name}>`);
    else root = el;
  }
}

const PREDEFINED: Record<string, string> = { lt: '<', gt: '>', amp: '&', quot: '"', apos: "'" };

function decodeEntities(s: string, fail: (msg: string) => never): string {
  if (!s.includes('&')) return s;
  return s.replace(/&([^;&\s]{0,12});?/g, (whole, ent: string) => {
    if (!whole.endsWith(';')) return fail(`"&" that starts no entity (write &amp;)`);
    if (ent in PREDEFINED) return PREDEFINED[ent]!;
    const m = /^#(x[0-9a-fA-F]+|[0-9]+)$/.exec(ent);
    if (!m) return fail(`unknown entity &${ent}; (only &lt; &gt; &amp; &quot; &apos; and &#...; are read)`);
    const code = m[1]!.startsWith('x') ? parseInt(m[1]!.slice(1), 16) : parseInt(m[1]!, 10);
    if (!(code > 0 && code <= 0x10ffff) || (code >= 0xd800 && code <= 0xdfff))
      return fail(`&${ent}; is not a character`);
    return String.fromCodePoint(code);
  });
}

/** Children with this name. */
export function childrenNamed(el: XmlElement, name: string): XmlElement[] {
  return el.children.filter((c) => c.name === name);
}

export function escapeXml(s: string): string {
  // Control characters XML 1.0 cannot hold are dropped rather than written into an unreadable file.
  // eslint-disable-next-line no-control-regex
  return s
    .replace(/[\u0000-\u0008\u000b\u000c\u000e-\u001f\ufffe\uffff]/g, '')
    .replace(/[<>&"'\n\r\t]/g, (c) => XML_ESCAPES[c]!);
}

const XML_ESCAPES: Record<string, string> = {
  '<': '&lt;',
  '>': '&gt;',
  '&': '&amp;',
  '"': '&quot;',
  "'": '&apos;',
  '\n': '&#10;',
  '\r': '&#13;',
  '\t': '&#9;',
};

// A JSON parser that also keeps each number's source text, so the UI can show
// (and expose to tests) a number exactly as the server wrote it: the server
// writes 290.0 where JavaScript's String(290) gives "290".

export type Json = null | boolean | number | string | Json[] | { [key: string]: Json };

export interface RawJson {
  value: Json;
  /** The source text of the number at `holder[key]`, if `holder` came from this parse. */
  raw(holder: object, key: string | number): string | undefined;
  /** The source text of an object or array that came from this parse. */
  source(value: object): string | undefined;
}

export function parseWithRaw(text: string): RawJson {
  const sources = new WeakMap<object, Map<string, string>>();
  const spans = new WeakMap<object, [number, number]>();
  let i = 0;

  const fail = (what: string): never => {
    throw new SyntaxError(`JSON: ${what} at offset ${i}`);
  };
  const ws = () => {
    while (i < text.length) {
      const c = text.charCodeAt(i);
      if (c === 0x20 || c === 0x0a || c === 0x0d || c === 0x09) i++;
      else break;
    }
  };
  const remember = (holder: object, key: string, src: string) => {
    let m = sources.get(holder);
    if (!m) sources.set(holder, (m = new Map()));
    m.set(key, src);
  };
  const numberAt = (): [number, string] => {
    const m = /^-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?/.exec(text.slice(i, i + 64));
    if (!m) fail("bad number");
    const src = m![0];
    i += src.length;
    return [Number(src), src];
  };
  const stringAt = (): string => {
    // Find the closing quote, skipping escapes, and let JSON.parse decode it.
    const start = i;
    i++;
    while (i < text.length && text[i] !== '"') i += text[i] === "\\" ? 2 : 1;
    if (i >= text.length) fail("unterminated string");
    i++;
    return JSON.parse(text.slice(start, i)) as string;
  };
  const value = (holder: object | null, key: string): Json => {
    ws();
    const c = text[i];
    if (c === "{") {
      const start = i;
      i++;
      const obj: { [k: string]: Json } = {};
      ws();
      if (text[i] === "}") {
        i++;
        spans.set(obj, [start, i]);
        return obj;
      }
      for (;;) {
        ws();
        if (text[i] !== '"') fail("expected a key");
        const k = stringAt();
        ws();
        if (text[i] !== ":") fail("expected ':'");
        i++;
        obj[k] = value(obj, k);
        ws();
        if (text[i] === ",") i++;
        else if (text[i] === "}") {
          i++;
          spans.set(obj, [start, i]);
          return obj;
        } else fail("expected ',' or '}'");
      }
    }
    if (c === "[") {
      const start = i;
      i++;
      const arr: Json[] = [];
      ws();
      if (text[i] === "]") {
        i++;
        spans.set(arr, [start, i]);
        return arr;
      }
      for (;;) {
        arr.push(value(arr, String(arr.length)));
        ws();
        if (text[i] === ",") i++;
        else if (text[i] === "]") {
          i++;
          spans.set(arr, [start, i]);
          return arr;
        } else fail("expected ',' or ']'");
      }
    }
    if (c === '"') return stringAt();
    if (text.startsWith("true", i)) return (i += 4), true;
    if (text.startsWith("false", i)) return (i += 5), false;
    if (text.startsWith("null", i)) return (i += 4), null;
    const [n, src] = numberAt();
    if (holder) remember(holder, key, src);
    return n;
  };

  const result = value(null, "");
  ws();
  if (i !== text.length) fail("trailing text");
  return {
    value: result,
    raw: (holder, key) => sources.get(holder)?.get(String(key)),
    source: (v) => {
      const span = spans.get(v);
      return span ? text.slice(span[0], span[1]) : undefined;
    },
  };
}

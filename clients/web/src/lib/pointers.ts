// JSON pointers (RFC 6901) and which form field a 422 error belongs to.

export function pointerTokens(pointer: string): string[] {
  if (pointer === "") return [];
  if (!pointer.startsWith("/")) throw new Error(`not a JSON pointer: ${pointer}`);
  return pointer
    .slice(1)
    .split("/")
    .map((t) => t.replace(/~1/g, "/").replace(/~0/g, "~"));
}

export function pointerOf(tokens: (string | number)[]): string {
  return tokens.map((t) => "/" + String(t).replace(/~/g, "~0").replace(/\//g, "~1")).join("");
}

/**
 * The field an error at `pointer` is shown beside: the field with that
 * pointer, else the nearest field above it (e.g. /optimizer/initial for
 * /optimizer/initial/control_points/2); null when no field is at or above it
 * (the form's own error list shows those).
 */
export function fieldForPointer(pointer: string, fields: ReadonlySet<string>): string | null {
  let tokens: string[];
  try {
    tokens = pointerTokens(pointer);
  } catch {
    return null;
  }
  for (let n = tokens.length; n > 0; n--) {
    const p = pointerOf(tokens.slice(0, n));
    if (fields.has(p)) return p;
  }
  return null;
}

/** Groups errors by the field they are shown at; key "" is the form's own list. */
export function groupErrors(errors: { pointer: string; message: string }[], fields: ReadonlySet<string>): Map<string, string[]> {
  const out = new Map<string, string[]>();
  for (const e of errors) {
    const key = fieldForPointer(e.pointer, fields) ?? "";
    const msg = key === "" && e.pointer !== "" ? `${e.pointer}: ${e.message}` : e.message;
    out.set(key, [...(out.get(key) ?? []), msg]);
  }
  return out;
}

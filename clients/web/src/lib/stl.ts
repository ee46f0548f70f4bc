// A surface mesh from an STL file (binary or ASCII), for the port search's
// candidate surface. Corners at the same coordinates are joined, so the
// request carries each vertex once.

import type { Vec3 } from "./types";

export interface Surface {
  vertices: Vec3[];
  triangles: [number, number, number][];
}

export class StlError extends Error {
  constructor(message: string) {
    super(message);
    this.name = "StlError";
  }
}

/** Binary when the size matches the triangle count of the header (80 bytes, then a uint32). */
function isBinary(bytes: Uint8Array): boolean {
  if (bytes.length < 84) return false;
  const count = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(80, true);
  return bytes.length === 84 + 50 * count;
}

class Joiner {
  readonly surface: Surface = { vertices: [], triangles: [] };
  private index = new Map<string, number>();
  add(a: Vec3, b: Vec3, c: Vec3): void {
    this.surface.triangles.push([this.id(a), this.id(b), this.id(c)]);
  }
  private id(p: Vec3): number {
    const key = `${p[0]},${p[1]},${p[2]}`;
    let i = this.index.get(key);
    if (i === undefined) {
      i = this.surface.vertices.length;
      this.surface.vertices.push(p);
      this.index.set(key, i);
    }
    return i;
  }
}

function readBinary(bytes: Uint8Array): Surface {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const count = view.getUint32(80, true);
  const out = new Joiner();
  for (let t = 0; t < count; t++) {
    const at = 84 + 50 * t + 12; // after the facet normal
    const corner = (k: number): Vec3 => [0, 1, 2].map((i) => view.getFloat32(at + 12 * k + 4 * i, true)) as Vec3;
    const [a, b, c] = [corner(0), corner(1), corner(2)];
    if (![...a, ...b, ...c].every(Number.isFinite)) throw new StlError(`triangle ${t + 1}: a corner is not a finite number`);
    out.add(a, b, c);
  }
  return out.surface;
}

function readAscii(text: string): Surface {
  const out = new Joiner();
  let corners: Vec3[] = [];
  const lines = text.split(/\r?\n/);
  for (let n = 0; n < lines.length; n++) {
    const words = lines[n].trim().split(/\s+/);
    const key = words[0].toLowerCase();
    if (key === "vertex") {
      const p = words.slice(1).map(Number);
      if (p.length !== 3 || !p.every(Number.isFinite)) throw new StlError(`line ${n + 1}: a vertex needs three numbers`);
      corners.push(p as Vec3);
    } else if (key === "endloop") {
      if (corners.length !== 3) throw new StlError(`line ${n + 1}: a facet has ${corners.length} vertices, not 3`);
      out.add(corners[0], corners[1], corners[2]);
      corners = [];
    }
  }
  return out.surface;
}

/** The file's triangles; StlError when it is neither a binary STL nor an ASCII one with facets. */
export function parseStl(bytes: Uint8Array): Surface {
  const head = new TextDecoder().decode(bytes.subarray(0, Math.min(bytes.length, 512)));
  const surface = isBinary(bytes) ? readBinary(bytes) : /^\s*solid\b/i.test(head) ? readAscii(new TextDecoder().decode(bytes)) : null;
  if (!surface) throw new StlError("not an STL file: neither binary (84-byte header and 50 bytes a triangle) nor ASCII ('solid ...')");
  if (surface.triangles.length === 0) throw new StlError("the file has no triangles");
  return surface;
}

// Decodes the sources route's true surfaces (one triangle mesh per organ,
// flat vertex and triangle arrays as the geometry route's) into the arrays
// the view draws, and the organ colour's paler tint they are drawn in.

import type { Rgb } from "./colors";
import type { SourceObject } from "./types";

export interface SurfaceArrays {
  positions: Float32Array;
  indices: Uint32Array;
  triangles: number;
}

/** An organ's surface as drawn: positions and triangle indices, checked (triples, indices in range). */
export function decodeSurface(o: SourceObject): SurfaceArrays {
  if (o.vertices.length % 3 !== 0 || o.triangles.length % 3 !== 0) throw new Error(`sources: ${o.name}: arrays are not triples`);
  const n = o.vertices.length / 3;
  for (const i of o.triangles) if (!Number.isInteger(i) || i < 0 || i >= n) throw new Error(`sources: ${o.name}: triangle index out of range`);
  return { positions: Float32Array.from(o.vertices), indices: Uint32Array.from(o.triangles), triangles: o.triangles.length / 3 };
}

/** The surface's colour: the organ's, a share `t` of the way to white, so it reads over the hull's fill. */
export function surfaceTint(c: Rgb, t = 0.55): Rgb {
  return c.map((x) => Math.round(x + (255 - x) * t)) as Rgb;
}

// A tube around a polyline (the tip curve), one ring of vertices per point so
// each ring can take the colour of its pose; frames by parallel transport.

import type { Vec3 } from "./types";

export interface TubeArrays {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
  /** Vertices per ring; ring i holds vertices i*sides .. i*sides+sides-1. */
  sides: number;
}

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a: Vec3): Vec3 => {
  const l = Math.hypot(a[0], a[1], a[2]);
  return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
};

export function tubeArrays(points: Vec3[], radius: number, sides: number): TubeArrays {
  const n = points.length;
  const positions = new Float32Array(n * sides * 3);
  const normals = new Float32Array(n * sides * 3);
  const indices = new Uint32Array(Math.max(0, n - 1) * sides * 6);
  if (n < 2) return { positions, normals, indices, sides };
  const tangents: Vec3[] = points.map((_, i) => {
    const t = norm(sub(points[Math.min(n - 1, i + 1)], points[Math.max(0, i - 1)]));
    return t[0] === 0 && t[1] === 0 && t[2] === 0 ? [0, 0, 1] : t;
  });
  // A first normal: any unit vector perpendicular to the first tangent.
  const t0 = tangents[0];
  const helper: Vec3 = Math.abs(t0[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  let nrm = norm(cross(t0, helper));
  for (let i = 0; i < n; i++) {
    const t = tangents[i];
    // Parallel transport: the previous normal with its part along t removed.
    const d = dot(nrm, t);
    const moved = norm([nrm[0] - d * t[0], nrm[1] - d * t[1], nrm[2] - d * t[2]]);
    if (moved[0] !== 0 || moved[1] !== 0 || moved[2] !== 0) nrm = moved;
    const bin = cross(t, nrm);
    for (let k = 0; k < sides; k++) {
      const a = (2 * Math.PI * k) / sides;
      const dir: Vec3 = [
        Math.cos(a) * nrm[0] + Math.sin(a) * bin[0],
        Math.cos(a) * nrm[1] + Math.sin(a) * bin[1],
        Math.cos(a) * nrm[2] + Math.sin(a) * bin[2],
      ];
      const o = (i * sides + k) * 3;
      positions[o] = points[i][0] + radius * dir[0];
      positions[o + 1] = points[i][1] + radius * dir[1];
      positions[o + 2] = points[i][2] + radius * dir[2];
      normals[o] = dir[0];
      normals[o + 1] = dir[1];
      normals[o + 2] = dir[2];
    }
  }
  let o = 0;
  for (let i = 0; i + 1 < n; i++) {
    for (let k = 0; k < sides; k++) {
      const a = i * sides + k;
      const b = i * sides + ((k + 1) % sides);
      const c = a + sides;
      const d = b + sides;
      indices.set([a, b, d, a, d, c], o);
      o += 6;
    }
  }
  return { positions, normals, indices, sides };
}

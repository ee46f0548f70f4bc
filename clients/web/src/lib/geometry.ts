// Decodes the geometry route's hulls (flat vertex and triangle arrays per
// part) into one indexed triangle mesh per organ: positions, indices (each
// triangle wound counter-clockwise seen from outside) and outward normals.

import { BufferAttribute, BufferGeometry } from "three";
import type { Box, GeometryPart, Vec3 } from "./types";

export interface MeshArrays {
  positions: Float32Array;
  indices: Uint32Array;
  normals: Float32Array;
}

/**
 * All parts of one object in one mesh. A triangle that faces its part's
 * centroid is turned round (the parts are convex, so outward is away from it).
 * Vertex normals are the angle-weighted mean of the faces around a vertex.
 */
export function decodeParts(parts: GeometryPart[]): MeshArrays {
  let nv = 0;
  let nt = 0;
  for (const p of parts) {
    if (p.vertices.length % 3 !== 0 || p.triangles.length % 3 !== 0) throw new Error("geometry: arrays are not triples");
    nv += p.vertices.length / 3;
    nt += p.triangles.length / 3;
  }
  const positions = new Float32Array(nv * 3);
  const indices = new Uint32Array(nt * 3);
  const normals = new Float64Array(nv * 3);
  let vo = 0;
  let to = 0;
  for (const p of parts) {
    const n = p.vertices.length / 3;
    let cx = 0, cy = 0, cz = 0;
    for (let i = 0; i < n; i++) {
      cx += p.vertices[3 * i];
      cy += p.vertices[3 * i + 1];
      cz += p.vertices[3 * i + 2];
    }
    cx /= n; cy /= n; cz /= n;
    positions.set(p.vertices, vo * 3);
    const v = p.vertices;
    for (let t = 0; t < p.triangles.length; t += 3) {
      let a = p.triangles[t], b = p.triangles[t + 1], c = p.triangles[t + 2];
      if (a >= n || b >= n || c >= n || a < 0 || b < 0 || c < 0) throw new Error("geometry: triangle index out of range");
      let fn = faceNormal(v, a, b, c);
      const mx = (v[3 * a] + v[3 * b] + v[3 * c]) / 3 - cx;
      const my = (v[3 * a + 1] + v[3 * b + 1] + v[3 * c + 1]) / 3 - cy;
      const mz = (v[3 * a + 2] + v[3 * b + 2] + v[3 * c + 2]) / 3 - cz;
      if (fn[0] * mx + fn[1] * my + fn[2] * mz < 0) {
        [b, c] = [c, b];
        fn = [-fn[0], -fn[1], -fn[2]];
      }
      const len = Math.hypot(fn[0], fn[1], fn[2]);
      if (len > 0) {
        const unit: Vec3 = [fn[0] / len, fn[1] / len, fn[2] / len];
        for (const [p0, p1, p2] of [[a, b, c], [b, c, a], [c, a, b]]) {
          const w = angleAt(v, p0, p1, p2);
          const k = (vo + p0) * 3;
          normals[k] += unit[0] * w;
          normals[k + 1] += unit[1] * w;
          normals[k + 2] += unit[2] * w;
        }
      }
      indices[to++] = vo + a;
      indices[to++] = vo + b;
      indices[to++] = vo + c;
    }
    vo += n;
  }
  const out = new Float32Array(nv * 3);
  for (let i = 0; i < nv; i++) {
    const x = normals[3 * i], y = normals[3 * i + 1], z = normals[3 * i + 2];
    const len = Math.hypot(x, y, z) || 1;
    out[3 * i] = x / len;
    out[3 * i + 1] = y / len;
    out[3 * i + 2] = z / len;
  }
  return { positions, indices, normals: out };
}

function faceNormal(v: number[], a: number, b: number, c: number): Vec3 {
  const ux = v[3 * b] - v[3 * a], uy = v[3 * b + 1] - v[3 * a + 1], uz = v[3 * b + 2] - v[3 * a + 2];
  const wx = v[3 * c] - v[3 * a], wy = v[3 * c + 1] - v[3 * a + 1], wz = v[3 * c + 2] - v[3 * a + 2];
  return [uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx];
}

/** The angle of the triangle at vertex p0 (between the edges to p1 and p2). */
function angleAt(v: number[], p0: number, p1: number, p2: number): number {
  const ax = v[3 * p1] - v[3 * p0], ay = v[3 * p1 + 1] - v[3 * p0 + 1], az = v[3 * p1 + 2] - v[3 * p0 + 2];
  const bx = v[3 * p2] - v[3 * p0], by = v[3 * p2 + 1] - v[3 * p0 + 1], bz = v[3 * p2 + 2] - v[3 * p0 + 2];
  const cross = Math.hypot(ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx);
  return Math.atan2(cross, ax * bx + ay * by + az * bz);
}

/** The raw points of every part that has them, one flat array. */
export function decodePoints(parts: GeometryPart[]): Float32Array {
  let n = 0;
  for (const p of parts) n += p.points?.length ?? 0;
  const out = new Float32Array(n);
  let o = 0;
  for (const p of parts) {
    if (p.points) {
      out.set(p.points, o);
      o += p.points.length;
    }
  }
  return out;
}

export function toBufferGeometry(m: MeshArrays): BufferGeometry {
  const g = new BufferGeometry();
  g.setAttribute("position", new BufferAttribute(m.positions, 3));
  g.setAttribute("normal", new BufferAttribute(m.normals, 3));
  g.setIndex(new BufferAttribute(m.indices, 1));
  g.computeBoundingBox();
  g.computeBoundingSphere();
  return g;
}

export function boxCenter(b: Box): Vec3 {
  return [(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2];
}

export function boxSize(b: Box): Vec3 {
  return [b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]];
}

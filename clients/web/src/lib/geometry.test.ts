import { describe, expect, it } from "vitest";
import { decodeParts, decodePoints, toBufferGeometry } from "./geometry";

const s = 1 / Math.sqrt(3);

// The unit tetrahedron, its faces wound counter-clockwise seen from outside.
const tetra = {
  vertices: [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1],
  triangles: [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3],
};

// The cube [0,2]^3, two triangles a face, outward.
const cube = {
  vertices: [0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0, 0, 0, 2, 2, 0, 2, 2, 2, 2, 0, 2, 2],
  triangles: [
    0, 2, 1, 0, 3, 2, // z = 0
    4, 5, 6, 4, 6, 7, // z = 2
    0, 1, 5, 0, 5, 4, // y = 0
    3, 6, 2, 3, 7, 6, // y = 2
    0, 4, 7, 0, 7, 3, // x = 0
    1, 2, 6, 1, 6, 5, // x = 2
  ],
};

function faceNormals(positions: Float32Array, indices: Uint32Array) {
  const out: number[][] = [];
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]].map((i) => [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]]);
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const l = Math.hypot(n[0], n[1], n[2]);
    out.push(n.map((x) => x / l));
  }
  return out;
}

describe("decodeParts", () => {
  it("keeps a tetrahedron's positions and indices and gives outward vertex normals", () => {
    const m = decodeParts([tetra]);
    expect(Array.from(m.positions)).toEqual(tetra.vertices);
    expect(Array.from(m.indices)).toEqual(tetra.triangles);
    const n = Array.from(m.normals);
    // The corner at the origin: the three right angles of the axis faces weigh equally.
    expect(n[0]).toBeCloseTo(-s, 6);
    expect(n[1]).toBeCloseTo(-s, 6);
    expect(n[2]).toBeCloseTo(-s, 6);
    // Every normal points away from the centroid (1/4, 1/4, 1/4).
    for (let i = 0; i < 4; i++) {
      const d = [0, 1, 2].map((k) => tetra.vertices[3 * i + k] - 0.25);
      expect(d[0] * n[3 * i] + d[1] * n[3 * i + 1] + d[2] * n[3 * i + 2]).toBeGreaterThan(0);
      expect(Math.hypot(n[3 * i], n[3 * i + 1], n[3 * i + 2])).toBeCloseTo(1, 6);
    }
  });

  it("gives a cube's corners the normal along their diagonal, whatever the face split", () => {
    const m = decodeParts([cube]);
    expect(Array.from(m.indices)).toEqual(cube.triangles);
    for (let i = 0; i < 8; i++) {
      for (let k = 0; k < 3; k++) {
        const sign = cube.vertices[3 * i + k] > 1 ? 1 : -1;
        expect(m.normals[3 * i + k]).toBeCloseTo(sign * s, 6);
      }
    }
    const faces = faceNormals(m.positions, m.indices);
    expect(faces[0]).toEqual([0, 0, -1]);
    expect(faces[2]).toEqual([0, 0, 1]);
    expect(faces[10]).toEqual([1, 0, 0]);
  });

  it("turns an inward triangle round", () => {
    const flipped = { ...tetra, triangles: [0, 1, 2, ...tetra.triangles.slice(3)] };
    const m = decodeParts([flipped]);
    expect(Array.from(m.indices.slice(0, 3))).toEqual([0, 2, 1]);
    expect(faceNormals(m.positions, m.indices)[0]).toEqual([0, 0, -1]);
  });

  it("joins parts with their indices offset", () => {
    const moved = { vertices: tetra.vertices.map((x, i) => (i % 3 === 0 ? x + 10 : x)), triangles: tetra.triangles };
    const m = decodeParts([tetra, moved]);
    expect(m.positions.length).toBe(24);
    expect(Array.from(m.positions.slice(12, 15))).toEqual([10, 0, 0]);
    expect(Array.from(m.indices.slice(12))).toEqual(tetra.triangles.map((i) => i + 4));
  });

  it("refuses an index out of range", () => {
    expect(() => decodeParts([{ vertices: tetra.vertices, triangles: [0, 1, 4] }])).toThrow(/out of range/);
  });

  it("makes a BufferGeometry with those attributes and bounds", () => {
    const g = toBufferGeometry(decodeParts([cube]));
    expect(g.getAttribute("position").count).toBe(8);
    expect(g.getIndex()!.count).toBe(36);
    expect(g.boundingBox!.min.toArray()).toEqual([0, 0, 0]);
    expect(g.boundingBox!.max.toArray()).toEqual([2, 2, 2]);
  });
});

describe("decodePoints", () => {
  it("concatenates the parts' raw points", () => {
    expect(Array.from(decodePoints([{ ...tetra, points: [1, 2, 3] }, tetra, { ...tetra, points: [4, 5, 6, 7, 8, 9] }]))).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
  });
});

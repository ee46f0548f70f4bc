import { describe, expect, it } from "vitest";
import { parseStl, StlError } from "./stl";

function binaryStl(tris: number[][][]): Uint8Array {
  const buf = new ArrayBuffer(84 + 50 * tris.length);
  const v = new DataView(buf);
  v.setUint32(80, tris.length, true);
  tris.forEach((t, i) => t.forEach((p, k) => p.forEach((x, j) => v.setFloat32(84 + 50 * i + 12 + 12 * k + 4 * j, x, true))));
  return new Uint8Array(buf);
}

const square = [
  [[0, 0, 5], [10, 0, 5], [10, 10, 5]],
  [[0, 0, 5], [10, 10, 5], [0, 10, 5]],
];

describe("parseStl", () => {
  it("reads a binary file and joins shared corners", () => {
    const s = parseStl(binaryStl(square));
    expect(s.vertices).toEqual([[0, 0, 5], [10, 0, 5], [10, 10, 5], [0, 10, 5]]);
    expect(s.triangles).toEqual([[0, 1, 2], [0, 2, 3]]);
  });
  it("reads an ASCII file the same way, keywords in any case", () => {
    const text = `solid wall\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 5\n   vertex 10 0 5\n   VERTEX 10 10 5\n  endloop\n endfacet\n` +
      ` facet normal 0 0 1\n  outer loop\n   vertex 0 0 5\n   vertex 10 10 5\n   vertex 0 10 5e0\n  EndLoop\n endfacet\nendsolid wall\n`;
    const s = parseStl(new TextEncoder().encode(text));
    expect(s).toEqual(parseStl(binaryStl(square)));
  });
  it("names what is wrong", () => {
    expect(() => parseStl(new TextEncoder().encode("hello"))).toThrow(StlError);
    expect(() => parseStl(new TextEncoder().encode("solid x\nendsolid x\n"))).toThrow("no triangles");
    expect(() => parseStl(new TextEncoder().encode("solid x\nouter loop\nvertex 1 2\n"))).toThrow("line 3: a vertex needs three numbers");
    expect(() => parseStl(new TextEncoder().encode("solid x\nouter loop\nvertex 1 2 3\nendloop\n"))).toThrow("line 4: a facet has 1 vertices, not 3");
    expect(() => parseStl(binaryStl([[[0, 0, NaN], [1, 0, 0], [0, 1, 0]]]))).toThrow("triangle 1");
  });
});

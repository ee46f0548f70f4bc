import { describe, expect, it } from "vitest";
import { decodeSurface, surfaceTint } from "./surfaces";

describe("decodeSurface", () => {
  const tetra = { name: "t", vertices: [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], triangles: [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3] };
  it("keeps the vertices and triangles as given, and counts the triangles", () => {
    const s = decodeSurface(tetra);
    expect([...s.positions]).toEqual(tetra.vertices);
    expect([...s.indices]).toEqual(tetra.triangles);
    expect(s.triangles).toBe(4);
  });
  it("refuses arrays that are not triples and indices out of range", () => {
    expect(() => decodeSurface({ ...tetra, vertices: [0, 0] })).toThrow(/triples/);
    expect(() => decodeSurface({ ...tetra, triangles: [0, 1, 4] })).toThrow(/out of range/);
  });
});

describe("surfaceTint", () => {
  it("goes the share of the way to white", () => {
    expect(surfaceTint([0, 100, 255], 0.5)).toEqual([128, 178, 255]);
    expect(surfaceTint([10, 20, 30], 0)).toEqual([10, 20, 30]);
  });
});

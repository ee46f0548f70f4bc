import { describe, expect, it } from "vitest";
import { tubeArrays } from "./tube";

describe("tubeArrays", () => {
  it("puts each ring at the radius around its point, perpendicular to the path", () => {
    const t = tubeArrays([[0, 0, 0], [0, 0, 10], [0, 0, 20]], 2, 4);
    expect(t.positions.length).toBe(3 * 4 * 3);
    expect(t.indices.length).toBe(2 * 4 * 6);
    for (let i = 0; i < 3; i++) {
      for (let k = 0; k < 4; k++) {
        const o = (i * 4 + k) * 3;
        expect(t.positions[o + 2]).toBeCloseTo(10 * i, 6); // in the plane of its point
        expect(Math.hypot(t.positions[o], t.positions[o + 1])).toBeCloseTo(2, 6);
        expect(Math.hypot(t.normals[o], t.normals[o + 1], t.normals[o + 2])).toBeCloseTo(1, 6);
        expect(t.normals[o + 2]).toBeCloseTo(0, 6);
      }
    }
  });
  it("joins consecutive rings with two triangles a side", () => {
    const t = tubeArrays([[0, 0, 0], [5, 0, 0]], 1, 3);
    expect(Array.from(t.indices)).toEqual([0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4, 2, 0, 3, 2, 3, 5]);
  });
  it("is empty for fewer than two points", () => {
    expect(tubeArrays([[1, 2, 3]], 1, 6).indices.length).toBe(0);
  });
});

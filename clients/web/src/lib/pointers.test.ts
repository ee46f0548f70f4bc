import { describe, expect, it } from "vitest";
import { fieldForPointer, groupErrors, pointerOf, pointerTokens } from "./pointers";
import { FIELD_POINTERS } from "./request";

describe("JSON pointers", () => {
  it("splits and escapes per RFC 6901", () => {
    expect(pointerTokens("")).toEqual([]);
    expect(pointerTokens("/a~1b/c~0d/0")).toEqual(["a/b", "c~d", "0"]);
    expect(pointerOf(["a/b", "c~d", 0])).toBe("/a~1b/c~0d/0");
  });
});

describe("fieldForPointer", () => {
  it("maps a field's own pointer to it", () => {
    expect(fieldForPointer("/steps", FIELD_POINTERS)).toBe("/steps");
    expect(fieldForPointer("/entry_point/2", FIELD_POINTERS)).toBe("/entry_point/2");
    expect(fieldForPointer("/bounding_box/max/0", FIELD_POINTERS)).toBe("/bounding_box/max/0");
    expect(fieldForPointer("/optimizer/method", FIELD_POINTERS)).toBe("/optimizer/method");
  });
  it("maps a pointer below a field to the nearest field above it", () => {
    expect(fieldForPointer("/optimizer/initial/control_points/2", FIELD_POINTERS)).toBe("/optimizer/initial");
    expect(fieldForPointer("/optimizer/initial/control_points", FIELD_POINTERS)).toBe("/optimizer/initial");
  });
  it("gives null for pointers with no field at or above them", () => {
    expect(fieldForPointer("", FIELD_POINTERS)).toBeNull();
    expect(fieldForPointer("/entry_point", FIELD_POINTERS)).toBeNull();
    expect(fieldForPointer("/degre", FIELD_POINTERS)).toBeNull();
    expect(fieldForPointer("/scene_id", FIELD_POINTERS)).toBeNull();
    expect(fieldForPointer("not-a-pointer", FIELD_POINTERS)).toBeNull();
  });
  it("groups a 422's errors by field, the rest under the form", () => {
    const g = groupErrors(
      [
        { pointer: "/steps", message: "must be an integer from 2 to 10000 (got 1)" },
        { pointer: "/degre", message: "unknown field" },
        { pointer: "/optimizer/initial/control_points/2", message: "outside the box" },
        { pointer: "/steps", message: "second" },
      ],
      FIELD_POINTERS,
    );
    expect(g.get("/steps")).toEqual(["must be an integer from 2 to 10000 (got 1)", "second"]);
    expect(g.get("/optimizer/initial")).toEqual(["outside the box"]);
    expect(g.get("")).toEqual(["/degre: unknown field"]);
  });
});

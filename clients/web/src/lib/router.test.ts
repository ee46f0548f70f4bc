import { describe, expect, it } from "vitest";
import { parseRoute, routeHash } from "./router";

describe("routes", () => {
  it("parses each route", () => {
    expect(parseRoute("")).toEqual({ kind: "scenes" });
    expect(parseRoute("#/")).toEqual({ kind: "scenes" });
    expect(parseRoute("#/scenes/sc_1")).toEqual({ kind: "scene", id: "sc_1" });
    expect(parseRoute("#/plans/pl_2")).toEqual({ kind: "plan", id: "pl_2" });
    expect(parseRoute("#/compare/pl_a/pl_b")).toEqual({ kind: "compare", a: "pl_a", b: "pl_b" });
    expect(parseRoute("#/nonsense/x/y/z")).toEqual({ kind: "scenes" });
  });
  it("writes what it parses", () => {
    for (const h of ["#/", "#/scenes/sc_1", "#/plans/pl_2", "#/compare/pl_a/pl_b"]) expect(routeHash(parseRoute(h))).toBe(h);
  });
});

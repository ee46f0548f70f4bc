import { describe, expect, it } from "vitest";
import { parseWithRaw } from "./json-raw";

describe("parseWithRaw", () => {
  const text = '{"result": {"cost": 290.0, "initial_cost": 1403.9157289012621, "xs": [1e-05, -0.0, 3], "s": "a\\"b", "t": true, "n": null}}';
  it("parses like JSON.parse", () => {
    expect(parseWithRaw(text).value).toEqual(JSON.parse(text));
  });
  it("keeps each number's source text", () => {
    const p = parseWithRaw(text);
    const result = (p.value as { result: { xs: number[] } }).result;
    expect(p.raw(result, "cost")).toBe("290.0");
    expect(p.raw(result, "initial_cost")).toBe("1403.9157289012621");
    expect(p.raw(result.xs, 0)).toBe("1e-05");
    expect(p.raw(result.xs, 1)).toBe("-0.0");
    expect(p.raw(result, "s")).toBeUndefined();
  });
  it("gives an object's or array's own source text", () => {
    const p = parseWithRaw(text);
    const result = (p.value as { result: { xs: number[] } }).result;
    expect(p.source(result)).toBe(text.slice(11, -1));
    expect(p.source(result.xs)).toBe("[1e-05, -0.0, 3]");
    expect(p.source({})).toBeUndefined();
  });
  it("refuses malformed text", () => {
    expect(() => parseWithRaw('{"a": }')).toThrow(SyntaxError);
    expect(() => parseWithRaw("[1, 2] x")).toThrow(/trailing/);
  });
});

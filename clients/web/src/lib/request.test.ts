import { describe, expect, it } from "vitest";
import { boxOf, buildRequest, defaultForm, emptyForm, FIELDS, pointOf, requestToForm, setPoint } from "./request";

import shipped from "../../../examples/synthetic-abdomen.request.json";

// The shipped example (clients/examples), a deep copy so tests cannot change it.
const example = JSON.parse(JSON.stringify(shipped)) as Record<string, unknown>;

describe("request <-> form", () => {
  it("round-trips the shipped example request", () => {
    const { form, ignored } = requestToForm(example);
    expect(ignored).toEqual([]);
    expect(form.values["/entry_point/2"]).toBe("107.1");
    expect(form.values["/probe/sides"]).toBe("10");
    expect(form.values["/optimizer/initial"]).toBe("random");
    expect(buildRequest(form)).toEqual(example);
    expect(buildRequest(form, "sc_1")).toEqual({ scene_id: "sc_1", ...example });
  });

  it("round-trips a warm start and drops sides for a cylinder", () => {
    const cps = [[26.05, 234.56, 92.75], [1, 2, 3], [62.15, 216.51, -40.26]];
    const req = {
      ...example,
      probe: { shape: "cylinder", radius: 3 },
      optimizer: { method: "nelder-mead", initial: { control_points: cps }, time_limit_ms: 250 },
      safety_margin: 2,
      length_weight: 0.5,
    };
    const { form } = requestToForm(req);
    expect(form.values["/optimizer/initial"]).toBe("control_points");
    expect(buildRequest(form)).toEqual(req);
    form.values["/probe/sides"] = "12";
    expect(buildRequest(form).probe).toEqual({ shape: "cylinder", radius: 3 });
  });

  it("sends what does not read as a number as text, for the server to refuse at its pointer", () => {
    const { form } = requestToForm(example);
    form.values["/steps"] = "1";
    form.values["/degree"] = "five";
    form.values["/start/1"] = "";
    const req = buildRequest(form);
    expect(req.steps).toBe(1);
    expect(req.degree).toBe("five");
    expect(req.start).toEqual([26.05, null, 92.75]);
  });

  it("leaves empty optional fields to the server's defaults", () => {
    const form = emptyForm();
    expect(buildRequest(form, "sc_x")).toEqual({ scene_id: "sc_x", entry_point: null, start: null, goal: null });
  });

  it("names request fields the form has no place for", () => {
    expect(requestToForm({ ...example, foo: 1, optimizer: { bar: 2 } }).ignored.sort()).toEqual(["/foo", "/optimizer/bar"]);
  });

  it("has one field per pointer of the contract", () => {
    const pointers = FIELDS.map((f) => f.pointer);
    expect(new Set(pointers).size).toBe(pointers.length);
    expect(pointers).toContain("/optimizer/time_limit_ms");
    expect(pointers).toContain("/probe/sides");
  });
});

describe("defaultForm", () => {
  it("derives the set-up from the scene bounds", () => {
    const form = defaultForm({ min: [-100, 0, -50], max: [100, 200, 50] });
    expect(boxOf(form)).toEqual({ min: [-110, -10, -60], max: [110, 210, 60] });
    expect(pointOf(form, "entry_point")).toEqual([0, -20, 0]);
    expect(pointOf(form, "start")).toEqual([0, -5, 0]);
    expect(pointOf(form, "goal")).toEqual([0, 100, 0]);
    expect(buildRequest(form).optimizer).toEqual({ method: "multistart", initial: "random", max_evaluations: 5000, restarts: 5, seed: 1, tolerance: 0.01 });
  });
  it("sets a picked point to 0.01 mm", () => {
    const form = emptyForm();
    setPoint(form, "goal", [1.23456, -2.005, 3]);
    expect(pointOf(form, "goal")).toEqual([1.23, -2, 3]);
  });
});

import { describe, expect, it } from "vitest";
import { pdColor } from "./colors";
import { heatMap, portSearchBody, PRUNED_COLOR, rejectionText, REJECTED_COLOR } from "./ports";
import { defaultForm, setPoint } from "./request";
import type { PortSearchResult } from "./types";

const surface = { vertices: [[0, 0, 5], [10, 0, 5], [10, 10, 5]] as [number, number, number][], triangles: [[0, 1, 2]] as [number, number, number][] };

describe("portSearchBody", () => {
  it("sends the set-up's goal and settings, not its entry point or start", () => {
    const form = defaultForm({ min: [0, 0, 0], max: [10, 10, 10] });
    setPoint(form, "entry_point", [1, 2, 3]);
    setPoint(form, "start", [1, 2, 2]);
    setPoint(form, "goal", [5, 5, 5]);
    form.values["/steps"] = "40";
    const body = portSearchBody(form, "sc_x", surface, { spacing: 8, near: [1, 2, 3], radius: 50, max_angle: 45, top: 3 });
    expect(body.scene_id).toBe("sc_x");
    expect(body.goal).toEqual([5, 5, 5]);
    expect(body.steps).toBe(40);
    expect(body).not.toHaveProperty("entry_point");
    expect(body).not.toHaveProperty("start");
    expect(body.candidates).toEqual({ surface, spacing: 8, near: [1, 2, 3], radius: 50 });
    expect(body.max_angle).toBe(45);
    expect(body.top).toBe(3);
    const whole = portSearchBody(form, "sc_x", surface, { spacing: 8, near: null, radius: 50, max_angle: 45, top: 3 });
    expect(whole.candidates).toEqual({ surface, spacing: 8 });
    // A warm start's control points are one entry point's: left out, the rest of the optimiser kept.
    form.values["/optimizer/initial"] = "control_points";
    form.values["/optimizer/seed"] = "4";
    form.initialControlPoints = [[1, 2, 2], [5, 5, 5]];
    const warm = portSearchBody(form, "sc_x", surface, { spacing: 8, near: null, radius: 50, max_angle: 45, top: 3 });
    expect(warm.optimizer).not.toHaveProperty("initial");
    expect((warm.optimizer as Record<string, unknown>).seed).toBe(4);
  });
});

function result(): PortSearchResult {
  const c = (x: number, outcome: PortSearchResult["candidates"][number]["outcome"], cost?: number, feasible?: boolean) => ({ entry_point: [x, 0, 0] as [number, number, number], outcome, length: 10, cost, feasible });
  return {
    status: "succeeded",
    goal: [0, 0, -10],
    counts: { candidates: 5, planned: 3, pruned: 1, cancelled: 0, rejected: { angle: 1, length: 0, too_close: 0, box: 0 } },
    ports: [{ rank: 1, candidate: 0, entry_point: [0, 0, 0], start: [0, 0, -1], length: 10, cost: 2, objective: 2, feasible: true, max_penetration_by_object: {}, control_points: [], evaluations: 9, plan_request: {} }],
    candidates: [c(0, "planned", 2, true), c(1, "planned", 8, false), c(2, "planned", 4, true), c(3, "pruned"), c(4, "angle")],
    elapsed_ms: 5,
  };
}

describe("heatMap", () => {
  it("colours the planned by cost up to the highest, greys the others", () => {
    const m = heatMap(result());
    expect(m.costMax).toBe(8);
    expect(m.points).toHaveLength(5);
    expect(m.colors).toEqual([pdColor(2, 8), pdColor(8, 8), pdColor(4, 8), PRUNED_COLOR, REJECTED_COLOR]);
    expect(m.sizes).toEqual([1, 0.6, 1, 0.45, 0.45]);
    expect(m.top).toEqual([[0, 0, 0]]);
  });
  it("keeps a positive scale when every plan costs 0", () => {
    const r = result();
    for (const c of r.candidates) c.cost = c.outcome === "planned" ? 0 : undefined;
    const m = heatMap(r);
    expect(m.costMax).toBeGreaterThan(0);
    expect(m.colors[0]).toEqual(pdColor(0, 1));
  });
});

describe("rejectionText", () => {
  it("lists the rules that rejected candidates", () => {
    expect(rejectionText(result().counts)).toBe("1 rejected (angle 1)");
    expect(rejectionText({ ...result().counts, rejected: { angle: 0, length: 2, too_close: 1, box: 0 } })).toBe("3 rejected (length 2, too close 1)");
    expect(rejectionText({ ...result().counts, rejected: { angle: 0, length: 0, too_close: 0, box: 0 } })).toBe("none rejected");
  });
});

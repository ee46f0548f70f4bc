import { describe, expect, it } from "vitest";
import { convergenceSeries, LiveConvergence, nearestSample, stackedPd } from "./plotdata";
import type { TraceSample } from "./types";

const trace: TraceSample[] = [
  { u: 0, tip: [0, 0, 0], pd: 0, pd_by_object: {} },
  { u: 0.5, tip: [1, 0, 0], pd: 7, pd_by_object: { liver: 2, colon: 1.5 } },
  { u: 1, tip: [2, 0, 0], pd: 3, pd_by_object: { colon: 1.5 } },
];
const objects = [
  { name: "liver", stiffness: 2 },
  { name: "spleen", stiffness: 1 },
  { name: "colon", stiffness: 2 },
];

describe("stackedPd", () => {
  it("stacks stiffness x depth per organ in scene order, skipping untouched organs", () => {
    const s = stackedPd(trace, objects);
    expect(s.u).toEqual([0, 0.5, 1]);
    expect(s.names).toEqual(["liver", "colon"]);
    expect(s.contribution).toEqual([
      [0, 4, 0],
      [0, 3, 3],
    ]);
    expect(s.stacked).toEqual([
      [0, 4, 0],
      [0, 7, 3],
    ]);
    // The top of the stack is the pose's PD.
    expect(s.stacked[1]).toEqual(s.pd);
  });
  it("has no bands when nothing is penetrated", () => {
    const s = stackedPd([trace[0], { ...trace[0], u: 1 }], objects);
    expect(s.names).toEqual([]);
    expect(s.stacked).toEqual([]);
    expect(s.pd).toEqual([0, 0]);
  });
});

describe("convergence", () => {
  it("splits a result's convergence into evaluations and costs", () => {
    expect(convergenceSeries([{ evaluation: 1, cost: 290.7 }, { evaluation: 40, cost: 12.5 }])).toEqual([[1, 40], [290.7, 12.5]]);
  });
  it("builds the live series from progress events", () => {
    const c = new LiveConvergence();
    expect(c.add(0, null)).toBe(false); // queued: no cost yet
    expect(c.add(10, 50)).toBe(true);
    expect(c.add(10, 50)).toBe(false); // nothing changed
    expect(c.add(10, 45)).toBe(true); // same count, better cost
    expect(c.add(8, 40)).toBe(false); // out of order
    expect(c.add(25, 30)).toBe(true);
    expect(c.series()).toEqual([[10, 25], [45, 30]]);
  });
});

describe("nearestSample", () => {
  it("finds the pose nearest to u", () => {
    expect(nearestSample(trace, 0.2)).toBe(0);
    expect(nearestSample(trace, 0.3)).toBe(1);
    expect(nearestSample(trace, 0.99)).toBe(2);
    expect(nearestSample([], 0.5)).toBe(-1);
  });
});

import { describe, expect, it } from "vitest";
import { flagCounts, flagRuns, poseFlag, poseFlags } from "./fidelity";
import type { Agreement, FidelityPose, FidelityReport } from "./types";

const pose = (...agreements: Agreement[]): FidelityPose => ({
  tip: [0, 0, 0],
  organs: agreements.map((agreement, i) => ({ name: `o${i}`, model_depth: 0, true_distance: 0, agreement })),
});

describe("poseFlag", () => {
  it("is null when model and surface agree (or only graze)", () => {
    expect(poseFlag(pose())).toBeNull();
    expect(poseFlag(pose("contact", "clear", "graze"))).toBeNull();
  });
  it("is phantom when an organ is, and missed wins over phantom", () => {
    expect(poseFlag(pose("clear", "phantom"))).toBe("phantom");
    expect(poseFlag(pose("phantom", "missed", "phantom"))).toBe("missed");
  });
});

describe("poseFlags", () => {
  const report = { trace: [pose(), pose("phantom"), pose("missed")] } as FidelityReport;
  it("gives one flag per pose of the trace", () => {
    expect(poseFlags(report, 3)).toEqual([null, "phantom", "missed"]);
  });
  it("refuses a report of another number of poses", () => {
    expect(poseFlags(report, 4)).toBeNull();
  });
});

describe("flagRuns and flagCounts", () => {
  const flags = [null, "phantom", "phantom", "missed", null, "phantom"] as const;
  const us = [0, 0.2, 0.4, 0.6, 0.8, 1];
  it("joins consecutive poses with the same flag into one stretch of u", () => {
    expect(flagRuns([...flags], us)).toEqual([
      { flag: "phantom", from: 0.2, to: 0.4, poses: 2 },
      { flag: "missed", from: 0.6, to: 0.6, poses: 1 },
      { flag: "phantom", from: 1, to: 1, poses: 1 },
    ]);
  });
  it("counts the poses of each flag", () => {
    expect(flagCounts([...flags])).toEqual({ phantom: 3, missed: 1 });
  });
});

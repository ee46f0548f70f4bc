// The surface check's report (POST /v1/scenes/{id}/fidelity) as the view and
// the result panel use it: each pose's flag (phantom or missed, if any organ
// says so), the flags' colours, and the stretches of u they cover.

import type { Rgb } from "./colors";
import type { FidelityPose, FidelityReport } from "./types";

/** A pose where model and true surface disagree: the hulls say contact, the probe is clear (phantom), or the reverse (missed). */
export type PoseFlag = "phantom" | "missed";

/** Off the PD scale (blue to red through pale green and yellow): magenta and cyan. */
export const FLAG_COLORS: Record<PoseFlag, Rgb> = {
  phantom: [236, 64, 222],
  missed: [40, 226, 255],
};

export const FLAG_TEXT: Record<PoseFlag, string> = {
  phantom: "phantom: the hulls say contact, the probe is clear of the true surface",
  missed: "missed: the probe is inside the true organ, the hulls say no contact",
};

/** A pose's flag: missed when any organ is missed (the unsafe error), else phantom when any is, else null. */
export function poseFlag(pose: FidelityPose): PoseFlag | null {
  let flag: PoseFlag | null = null;
  for (const o of pose.organs) {
    if (o.agreement === "missed") return "missed";
    if (o.agreement === "phantom") flag = "phantom";
  }
  return flag;
}

/**
 * One flag per pose of the plan's trace, or null when the report's poses are
 * not that trace (another count), so nothing is coloured at the wrong pose.
 */
export function poseFlags(report: FidelityReport, poses: number): (PoseFlag | null)[] | null {
  if (report.trace.length !== poses) return null;
  return report.trace.map(poseFlag);
}

export interface FlagRun {
  flag: PoseFlag;
  /** The first and last pose's u (or index when a pose has no u). */
  from: number;
  to: number;
  poses: number;
}

/** The flagged stretches along the path, in order: consecutive poses with the same flag. */
export function flagRuns(flags: (PoseFlag | null)[], us: number[]): FlagRun[] {
  const runs: FlagRun[] = [];
  flags.forEach((f, i) => {
    if (!f) return;
    const u = us[i] ?? i;
    const last = runs[runs.length - 1];
    if (last && last.flag === f && flags[i - 1] === f) {
      last.to = u;
      last.poses++;
    } else runs.push({ flag: f, from: u, to: u, poses: 1 });
  });
  return runs;
}

/** How many poses carry each flag. */
export function flagCounts(flags: (PoseFlag | null)[]): Record<PoseFlag, number> {
  const c: Record<PoseFlag, number> = { phantom: 0, missed: 0 };
  for (const f of flags) if (f) c[f]++;
  return c;
}

// Builds the plots' data: PD along u stacked by organ, and best cost against
// evaluations (from a result's convergence or live progress events).

import type { ConvergencePoint, TraceSample } from "./types";

export interface StackedPd {
  u: number[];
  /** The organs drawn, in scene order: only those some pose penetrates. */
  names: string[];
  /** contribution[k][i]: stiffness x depth of organ k at pose i (its share of the pose's PD). */
  contribution: number[][];
  /** stacked[k][i]: the sum of contribution[0..k][i], the top edge of organ k's band. */
  stacked: number[][];
  /** The pose PD the server reported, for the outline above the bands. */
  pd: number[];
}

/**
 * PD along u, stacked by organ. The pose's `pd` is the stiffness-weighted sum
 * of its depths, so each organ's band is stiffness x depth and the top of the
 * stack is the pose's PD.
 */
export function stackedPd(trace: TraceSample[], objects: { name: string; stiffness: number }[]): StackedPd {
  const u = trace.map((s, i) => (typeof s.u === "number" ? s.u : trace.length > 1 ? i / (trace.length - 1) : 0));
  const used = objects.filter((o) => trace.some((s) => (s.pd_by_object[o.name] ?? 0) > 0));
  const contribution = used.map((o) => trace.map((s) => o.stiffness * (s.pd_by_object[o.name] ?? 0)));
  const stacked: number[][] = [];
  contribution.forEach((row, k) => {
    stacked.push(row.map((v, i) => v + (k > 0 ? stacked[k - 1][i] : 0)));
  });
  return { u, names: used.map((o) => o.name), contribution, stacked, pd: trace.map((s) => s.pd) };
}

/** A result's convergence as [evaluations, costs]. */
export function convergenceSeries(points: ConvergencePoint[]): [number[], number[]] {
  return [points.map((p) => p.evaluation), points.map((p) => p.cost)];
}

/** Live best cost against evaluations, built from progress events. */
export class LiveConvergence {
  readonly evaluations: number[] = [];
  readonly costs: number[] = [];

  /** Adds a progress sample; true when it added a point (a new evaluation count with a cost). */
  add(evaluations: number, bestCost: number | null): boolean {
    if (bestCost === null || !Number.isFinite(bestCost)) return false;
    const n = this.evaluations.length;
    if (n > 0 && evaluations <= this.evaluations[n - 1]) {
      if (evaluations === this.evaluations[n - 1] && bestCost < this.costs[n - 1]) {
        this.costs[n - 1] = bestCost;
        return true;
      }
      return false;
    }
    this.evaluations.push(evaluations);
    this.costs.push(bestCost);
    return true;
  }

  series(): [number[], number[]] {
    return [this.evaluations.slice(), this.costs.slice()];
  }
}

/** The index of the trace sample nearest to u. */
export function nearestSample(trace: { u?: number }[], u: number): number {
  if (trace.length === 0) return -1;
  let best = 0;
  let bd = Infinity;
  trace.forEach((s, i) => {
    const su = typeof s.u === "number" ? s.u : trace.length > 1 ? i / (trace.length - 1) : 0;
    const d = Math.abs(su - u);
    if (d < bd) {
      bd = d;
      best = i;
    }
  });
  return best;
}

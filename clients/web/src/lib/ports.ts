// The port search (POST /v1/port-searches) as the UI builds it from the
// set-up and a wall surface, and its answer as a heat map on that wall.

import { pdColor, type Rgb } from "./colors";
import { buildRequest, type FormState } from "./request";
import type { Surface } from "./stl";
import type { PortSearchResult, Vec3 } from "./types";

export interface PortOptions {
  spacing: number;
  /** The centre of the region searched (the set-up's entry point), or null for the whole surface. */
  near: Vec3 | null;
  radius: number;
  max_angle: number;
  top: number;
}

/**
 * The request: the set-up's goal and plan settings (its entry point, start
 * and a warm start's control points are per candidate, so they are left
 * out), the surface sampled at `spacing`.
 * Numbers are sent as typed; the server's 422 names what is wrong.
 */
export function portSearchBody(form: FormState, sceneId: string, surface: Surface, o: PortOptions): Record<string, unknown> {
  const body = buildRequest(form, sceneId);
  delete body.entry_point;
  delete body.start;
  // A warm start belongs to one entry point; every port starts from its own.
  const optimizer = body.optimizer as Record<string, unknown> | undefined;
  if (optimizer && typeof optimizer.initial === "object") delete optimizer.initial;
  const candidates: Record<string, unknown> = { surface, spacing: o.spacing };
  if (o.near) {
    candidates.near = o.near;
    candidates.radius = o.radius;
  }
  return { ...body, candidates, max_angle: o.max_angle, top: o.top };
}

export interface HeatMap {
  points: Vec3[];
  colors: Rgb[];
  /** 1 for a planned feasible port, 0.6 for an infeasible one, 0.45 pruned or rejected. */
  sizes: number[];
  /** The entry points of the ranked ports, best first. */
  top: Vec3[];
  /** The top of the colour scale: the highest cost planned (at least a tiny positive number). */
  costMax: number;
}

export const PRUNED_COLOR: Rgb = [90, 96, 104];
export const REJECTED_COLOR: Rgb = [170, 176, 184];

/** Each candidate coloured by its plan's cost on the PD scale (0 blue, costMax red); grey when not planned. */
export function heatMap(result: PortSearchResult): HeatMap {
  const planned = result.candidates.filter((c) => c.outcome === "planned");
  const costMax = Math.max(1e-9, ...planned.map((c) => c.cost ?? 0));
  const map: HeatMap = { points: [], colors: [], sizes: [], top: result.ports.map((p) => p.entry_point), costMax };
  for (const c of result.candidates) {
    map.points.push(c.entry_point);
    if (c.outcome === "planned") {
      map.colors.push(pdColor(c.cost ?? 0, costMax));
      map.sizes.push(c.feasible ? 1 : 0.6);
    } else {
      map.colors.push(c.outcome === "pruned" || c.outcome === "cancelled" ? PRUNED_COLOR : REJECTED_COLOR);
      map.sizes.push(0.45);
    }
  }
  return map;
}

/** "3 rejected (angle 2, box 1)": the rejections that happened. */
export function rejectionText(counts: PortSearchResult["counts"]): string {
  const parts = Object.entries(counts.rejected).filter(([, n]) => n > 0);
  const total = parts.reduce((s, [, n]) => s + n, 0);
  return total === 0 ? "none rejected" : `${total} rejected (${parts.map(([k, n]) => `${k.replace("_", " ")} ${n}`).join(", ")})`;
}

// The API's documents as the UI uses them (api/openapi.yaml is the reference).

export type Vec3 = [number, number, number];
export interface Box {
  min: Vec3;
  max: Vec3;
}

export interface SceneObjectSummary {
  name: string;
  stiffness: number;
  max_penetration: number | null;
  parts: number;
  points: number;
  hull_vertices: number;
  bounds: Box;
}

export interface SceneSummary {
  id: string;
  name: string;
  created_at: string;
  objects: SceneObjectSummary[];
  parts: number;
  points: number;
  bounds: Box;
}

export interface GeometryPart {
  vertices: number[];
  triangles: number[];
  points?: number[];
}

export interface GeometryObject {
  name: string;
  stiffness: number;
  max_penetration: number | null;
  parts: GeometryPart[];
}

export interface SceneGeometry {
  scene_id: string;
  bounds: Box;
  objects: GeometryObject[];
}

export type PlanStatus = "queued" | "running" | "succeeded" | "failed" | "cancelled";

export interface TraceSample {
  u: number;
  tip: Vec3;
  pd: number;
  pd_by_object: Record<string, number>;
}

export interface ConvergencePoint {
  evaluation: number;
  cost: number;
}

export interface PlanResult {
  status: "succeeded" | "cancelled";
  timed_out: boolean;
  control_points: Vec3[];
  initial_cost: number;
  cost: number;
  cost_per_step: number;
  evaluations: number;
  restarts: number;
  elapsed_ms: number;
  feasible: boolean;
  max_penetration_by_object: Record<string, number>;
  trace: TraceSample[];
  objective?: {
    safety_margin: number;
    length_weight: number;
    initial_value: number;
    value: number;
    path_length: number;
  };
  convergence: ConvergencePoint[];
}

export interface Progress {
  evaluations: number;
  best_cost: number | null;
  restarts: number;
  elapsed_ms: number;
}

export interface Plan {
  id: string;
  scene_id: string;
  status: PlanStatus;
  /** Starts so far; more than 1 when a server died under the plan and it ran again. */
  attempts: number;
  request: Record<string, unknown>;
  progress: Progress;
  created_at: string;
  started_at: string | null;
  finished_at: string | null;
  result?: PlanResult | null;
  error: { reason: string; message: string } | null;
}

export interface ProgressEvent extends Progress {
  status: "queued" | "running";
}

export interface EndEvent {
  id: string;
  status: "succeeded" | "failed" | "cancelled";
}

export interface PortSearchProgress {
  candidates_done: number;
  candidates_total: number;
  best_cost: number | null;
  best_feasible: boolean;
  elapsed_ms: number;
}

export interface PortCandidate {
  entry_point: Vec3;
  outcome: "planned" | "pruned" | "cancelled" | "angle" | "length" | "too_close" | "box";
  length: number;
  normal?: Vec3;
  angle?: number;
  lower_bound?: number;
  cost?: number;
  objective?: number;
  feasible?: boolean;
}

export interface RankedPort {
  rank: number;
  candidate: number;
  entry_point: Vec3;
  start: Vec3;
  length: number;
  angle?: number;
  cost: number;
  objective: number;
  feasible: boolean;
  max_penetration_by_object: Record<string, number>;
  control_points: Vec3[];
  evaluations: number;
  /** The plain plan request whose plan this port's is, bit for bit. */
  plan_request: Record<string, unknown>;
}

export interface PortSearchResult {
  status: "succeeded" | "cancelled";
  goal: Vec3;
  counts: {
    candidates: number;
    planned: number;
    pruned: number;
    cancelled: number;
    rejected: { angle: number; length: number; too_close: number; box: number };
  };
  ports: RankedPort[];
  candidates: PortCandidate[];
  elapsed_ms: number;
}

export interface PortSearch {
  id: string;
  scene_id: string;
  status: PlanStatus;
  attempts: number;
  request: Record<string, unknown>;
  progress: PortSearchProgress;
  created_at: string;
  started_at: string | null;
  finished_at: string | null;
  result?: PortSearchResult | null;
  error: { reason: string; message: string } | null;
}

export interface FieldError {
  pointer: string;
  message: string;
}

export interface Problem {
  type: string;
  title: string;
  status: number;
  detail: string;
  errors?: FieldError[];
  request_id?: string;
}

export interface Page<T> {
  items: T[];
  next_page_token: string | null;
}

/** GET /v1/scenes/{id}/sources: each organ's true surface (the mesh it was imported from), flat arrays. */
export interface SourceObject {
  name: string;
  vertices: number[];
  triangles: number[];
}

export interface SceneSources {
  objects: SourceObject[];
}

/** A pose's verdict on one organ in POST /v1/scenes/{id}/fidelity. */
export type Agreement = "contact" | "clear" | "graze" | "phantom" | "missed";

export interface FidelityCounts {
  pairs: number;
  phantom: number;
  missed: number;
  rate: number;
  max_model_depth: number;
  max_true_depth: number;
}

export interface FidelityObject extends FidelityCounts {
  name: string;
  /** false: the organ has no true surface, so it is not measured. */
  source: boolean;
}

export interface FidelityPose {
  u?: number;
  tip: Vec3;
  organs: { name: string; model_depth: number; true_distance: number; agreement: Agreement }[];
}

export interface FidelityReport {
  scene_id: string;
  plan_id?: string;
  threshold_mm: number;
  tolerance_mm: number;
  cutoff_mm: number;
  poses: number;
  totals: FidelityCounts;
  by_object: FidelityObject[];
  without_source: string[];
  trace: FidelityPose[];
}

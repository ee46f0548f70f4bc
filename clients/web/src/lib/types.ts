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

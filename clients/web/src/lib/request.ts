// The set-up form's state (one text per request field, keyed by its JSON
// pointer) and the plan request built from it, both ways. Nothing is range
// checked here: the server's 422 is the validator, so text that is not a
// number is sent as text and comes back as an error at its pointer.

import type { Box, Vec3 } from "./types";

export type FieldKind = "number" | "select";

export interface FieldSpec {
  pointer: string;
  label: string;
  kind: FieldKind;
  options?: string[];
  step?: string;
  placeholder?: string;
}

export const METHODS = ["multistart", "nelder-mead", "cmaes", "nlopt:mlsl", "nlopt:crs2-lm", "nlopt:isres", "nlopt:esch"];
export const ENGINES = ["exact", "ccd-epa", "ccd-mpr", "reference"];
export const SHAPES = ["prism", "cylinder", "capsule"];
export const INITIALS = ["random", "straight", "control_points"];
export const POINT_FIELDS = ["entry_point", "start", "goal"] as const;
export type PointName = (typeof POINT_FIELDS)[number];

const vec = (base: string, label: string): FieldSpec[] =>
  ["x", "y", "z"].map((axis, i) => ({ pointer: `${base}/${i}`, label: `${label} ${axis}`, kind: "number" as const, step: "any" }));

export const FIELDS: FieldSpec[] = [
  ...vec("/entry_point", "Entry point"),
  ...vec("/start", "Start"),
  ...vec("/goal", "Goal"),
  ...vec("/bounding_box/min", "Box min"),
  ...vec("/bounding_box/max", "Box max"),
  { pointer: "/degree", label: "Degree", kind: "number", step: "1" },
  { pointer: "/steps", label: "Steps", kind: "number", step: "1" },
  { pointer: "/probe/shape", label: "Probe shape", kind: "select", options: SHAPES },
  { pointer: "/probe/radius", label: "Probe radius (mm)", kind: "number", step: "any" },
  { pointer: "/probe/sides", label: "Prism sides", kind: "number", step: "1" },
  { pointer: "/optimizer/method", label: "Method", kind: "select", options: METHODS },
  { pointer: "/optimizer/initial", label: "Initial curve", kind: "select", options: INITIALS },
  { pointer: "/optimizer/max_evaluations", label: "Budget (evaluations)", kind: "number", step: "1" },
  { pointer: "/optimizer/restarts", label: "Restarts", kind: "number", step: "1" },
  { pointer: "/optimizer/seed", label: "Seed", kind: "number", step: "1" },
  { pointer: "/optimizer/tolerance", label: "Tolerance (mm)", kind: "number", step: "any" },
  { pointer: "/optimizer/time_limit_ms", label: "Time limit (ms)", kind: "number", step: "any", placeholder: "none" },
  { pointer: "/engine", label: "Engine", kind: "select", options: ENGINES },
  { pointer: "/safety_margin", label: "Safety margin (mm)", kind: "number", step: "any", placeholder: "0" },
  { pointer: "/length_weight", label: "Length weight (per mm)", kind: "number", step: "any", placeholder: "0" },
];

export const FIELD_POINTERS: ReadonlySet<string> = new Set(FIELDS.map((f) => f.pointer));

export interface FormState {
  values: Record<string, string>;
  /** The warm start's control points, used when /optimizer/initial is "control_points". */
  initialControlPoints: Vec3[] | null;
}

export function emptyForm(): FormState {
  return { values: Object.fromEntries(FIELDS.map((f) => [f.pointer, ""])), initialControlPoints: null };
}

/** A field's text as JSON: a number when it reads as one, null when empty, else the text itself. */
function numberValue(text: string | undefined): number | string | null {
  const t = (text ?? "").trim();
  if (t === "") return null;
  if (/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) {
    const n = Number(t);
    if (Number.isFinite(n)) return n;
  }
  return t;
}

function vecValue(v: Record<string, string>, base: string): (number | string | null)[] | undefined {
  const xs = [0, 1, 2].map((i) => numberValue(v[`${base}/${i}`]));
  return xs.every((x) => x === null) ? undefined : xs;
}

/** The POST /v1/plans body for the form (empty optional fields left to the server's defaults). */
export function buildRequest(form: FormState, sceneId?: string): Record<string, unknown> {
  const v = form.values;
  const req: Record<string, unknown> = {};
  if (sceneId !== undefined) req.scene_id = sceneId;
  for (const name of POINT_FIELDS) req[name] = vecValue(v, `/${name}`) ?? null;
  const bmin = vecValue(v, "/bounding_box/min");
  const bmax = vecValue(v, "/bounding_box/max");
  if (bmin || bmax) req.bounding_box = { min: bmin ?? [null, null, null], max: bmax ?? [null, null, null] };
  const put = (obj: Record<string, unknown>, key: string, pointer: string) => {
    const x = numberValue(v[pointer]);
    if (x !== null) obj[key] = x;
  };
  put(req, "degree", "/degree");
  put(req, "steps", "/steps");

  const probe: Record<string, unknown> = {};
  const shape = (v["/probe/shape"] ?? "").trim();
  if (shape) probe.shape = shape;
  put(probe, "radius", "/probe/radius");
  if (shape === "" || shape === "prism") put(probe, "sides", "/probe/sides");
  if (Object.keys(probe).length) req.probe = probe;

  const opt: Record<string, unknown> = {};
  const method = (v["/optimizer/method"] ?? "").trim();
  if (method) opt.method = method;
  const initial = (v["/optimizer/initial"] ?? "").trim();
  if (initial === "control_points") opt.initial = { control_points: form.initialControlPoints ?? [] };
  else if (initial) opt.initial = initial;
  put(opt, "max_evaluations", "/optimizer/max_evaluations");
  put(opt, "restarts", "/optimizer/restarts");
  put(opt, "seed", "/optimizer/seed");
  put(opt, "tolerance", "/optimizer/tolerance");
  put(opt, "time_limit_ms", "/optimizer/time_limit_ms");
  if (Object.keys(opt).length) req.optimizer = opt;

  const engine = (v["/engine"] ?? "").trim();
  if (engine) req.engine = engine;
  put(req, "safety_margin", "/safety_margin");
  put(req, "length_weight", "/length_weight");
  return req;
}

export interface FormFromRequest {
  form: FormState;
  /** Fields of the request the form has no place for (they are not sent). */
  ignored: string[];
}

const KNOWN: Record<string, string[] | null> = {
  entry_point: null, start: null, goal: null, bounding_box: null, degree: null, steps: null,
  probe: ["shape", "radius", "sides"],
  optimizer: ["method", "initial", "max_evaluations", "restarts", "seed", "tolerance", "time_limit_ms"],
  engine: null, safety_margin: null, length_weight: null, scene_id: null,
};

const text = (x: unknown): string => (x === undefined || x === null ? "" : typeof x === "string" ? x : JSON.stringify(x));

/** Fills a form from a plan request document (a file, or a plan's request as run). */
export function requestToForm(req: Record<string, unknown>): FormFromRequest {
  const form = emptyForm();
  const v = form.values;
  const ignored: string[] = [];
  for (const [k, sub] of Object.entries(req)) {
    if (!(k in KNOWN)) ignored.push(`/${k}`);
    else {
      const known = KNOWN[k];
      if (known && sub && typeof sub === "object" && !Array.isArray(sub))
        for (const kk of Object.keys(sub)) if (!known.includes(kk)) ignored.push(`/${k}/${kk}`);
    }
  }
  const setVec = (base: string, x: unknown) => {
    if (Array.isArray(x)) x.slice(0, 3).forEach((c, i) => (v[`${base}/${i}`] = text(c)));
  };
  for (const name of POINT_FIELDS) setVec(`/${name}`, req[name]);
  const box = req.bounding_box as Partial<Box> | undefined;
  if (box && typeof box === "object") {
    setVec("/bounding_box/min", box.min);
    setVec("/bounding_box/max", box.max);
  }
  v["/degree"] = text(req.degree);
  v["/steps"] = text(req.steps);
  const probe = (req.probe ?? {}) as Record<string, unknown>;
  v["/probe/shape"] = text(probe.shape);
  v["/probe/radius"] = text(probe.radius);
  v["/probe/sides"] = text(probe.sides);
  const opt = (req.optimizer ?? {}) as Record<string, unknown>;
  v["/optimizer/method"] = text(opt.method);
  if (opt.initial && typeof opt.initial === "object") {
    v["/optimizer/initial"] = "control_points";
    form.initialControlPoints = ((opt.initial as { control_points?: Vec3[] }).control_points ?? []).map((p) => [...p] as Vec3);
  } else v["/optimizer/initial"] = text(opt.initial);
  for (const k of ["max_evaluations", "restarts", "seed", "tolerance", "time_limit_ms"]) v[`/optimizer/${k}`] = text(opt[k]);
  v["/engine"] = text(req.engine);
  v["/safety_margin"] = text(req.safety_margin);
  v["/length_weight"] = text(req.length_weight);
  return { form, ignored };
}

const r2 = (x: number) => Math.round(x * 100) / 100;

/**
 * A form for a scene without a request, from its bounds: the box is the
 * bounds grown by 10 mm (the server's default), the entry point 20 mm in
 * front of the anterior face (LPS: -y is anterior) at the centre, the start
 * 15 mm behind it, inside the box, and the goal at the centre.
 */
export function defaultForm(bounds: Box): FormState {
  const c = [0, 1, 2].map((i) => (bounds.min[i] + bounds.max[i]) / 2);
  const req = {
    entry_point: [r2(c[0]), r2(bounds.min[1] - 20), r2(c[2])],
    start: [r2(c[0]), r2(bounds.min[1] - 5), r2(c[2])],
    goal: c.map(r2),
    bounding_box: { min: bounds.min.map((x) => r2(x - 10)), max: bounds.max.map((x) => r2(x + 10)) },
    degree: 5,
    steps: 100,
    probe: { shape: "prism", radius: 2.5, sides: 10 },
    optimizer: { method: "multistart", initial: "random", max_evaluations: 5000, restarts: 5, seed: 1, tolerance: 0.01 },
    engine: "exact",
  };
  return requestToForm(req).form;
}

/** A point field's value as a vector, or null when a coordinate is not a number. */
export function pointOf(form: FormState, name: string): Vec3 | null {
  const xs = [0, 1, 2].map((i) => numberValue(form.values[`/${name}/${i}`]));
  return xs.every((x) => typeof x === "number") ? (xs as Vec3) : null;
}

export function boxOf(form: FormState): Box | null {
  const min = pointOf(form, "bounding_box/min");
  const max = pointOf(form, "bounding_box/max");
  return min && max ? { min, max } : null;
}

/** Sets a point's three fields (rounded to 0.01 mm, as typed coordinates would be). */
export function setPoint(form: FormState, name: string, p: Vec3): void {
  p.forEach((x, i) => (form.values[`/${name}/${i}`] = String(r2(x))));
}

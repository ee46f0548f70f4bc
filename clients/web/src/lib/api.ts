// The REST client: relative /v1 paths on the page's origin, the bearer token
// when one is set, problem+json errors as ApiError, numbers' source kept.

import { attachmentName, type ExportFormat } from "./exports";
import { parseWithRaw, type RawJson } from "./json-raw";
import { SseParser, type SseEvent } from "./sse";
import type { FidelityReport, Page, Plan, PlanStatus, PortSearch, Problem, SceneGeometry, SceneSources, SceneSummary } from "./types";

const TOKEN_KEY = "mirsplan.token";

export function getToken(): string {
  try {
    return sessionStorage.getItem(TOKEN_KEY) ?? "";
  } catch {
    return "";
  }
}

export function setToken(token: string): void {
  try {
    if (token) sessionStorage.setItem(TOKEN_KEY, token);
    else sessionStorage.removeItem(TOKEN_KEY);
  } catch {
    // storage unavailable (private mode): the token lasts for this page only
  }
  memoryToken = token;
}

let memoryToken = "";
const token = () => getToken() || memoryToken;

export class ApiError extends Error {
  constructor(
    readonly status: number,
    readonly problem: Problem | null,
    message: string,
  ) {
    super(message);
    this.name = "ApiError";
  }
  get fieldErrors() {
    return this.problem?.errors ?? [];
  }
}

function headers(extra: Record<string, string> = {}): Record<string, string> {
  const h: Record<string, string> = { ...extra };
  const t = token();
  if (t) h["Authorization"] = `Bearer ${t}`;
  return h;
}

async function problemOf(res: Response): Promise<ApiError> {
  let problem: Problem | null = null;
  try {
    const text = await res.text();
    if (text) problem = JSON.parse(text) as Problem;
  } catch {
    problem = null;
  }
  let message: string;
  if (res.status === 401) message = "The server requires a token: enter it in the Token field at the top.";
  else if (problem?.title) message = problem.detail ? `${problem.title}: ${problem.detail}` : problem.title;
  else message = `HTTP ${res.status} ${res.statusText}`;
  return new ApiError(res.status, problem, message);
}

async function call(method: string, path: string, body?: BodyInit, type?: string, extra?: Record<string, string>) {
  const init: RequestInit = { method, headers: headers({ Accept: "application/json", ...(type ? { "Content-Type": type } : {}), ...extra }) };
  if (body !== undefined) init.body = body;
  let res: Response;
  try {
    res = await fetch(path, init);
  } catch (e) {
    throw new ApiError(0, null, `The server cannot be reached (${(e as Error).message}).`);
  }
  if (!res.ok && res.status !== 304) throw await problemOf(res);
  return res;
}

async function json<T>(method: string, path: string, body?: unknown): Promise<T> {
  const res = await call(method, path, body === undefined ? undefined : JSON.stringify(body), body === undefined ? undefined : "application/json");
  if (res.status === 204) return undefined as T;
  return (await res.json()) as T;
}

const enc = encodeURIComponent;

export interface PlanWithRaw {
  plan: Plan;
  /** The source text of the JSON document. */
  text: string;
  raw: RawJson["raw"];
  source: RawJson["source"];
}

export const api = {
  listScenes: (pageToken?: string) =>
    json<Page<SceneSummary>>("GET", `/v1/scenes?limit=200${pageToken ? `&page_token=${enc(pageToken)}` : ""}`),
  getScene: (id: string) => json<SceneSummary>("GET", `/v1/scenes/${enc(id)}`),
  uploadScene: (text: string) => call("POST", "/v1/scenes", text, "application/json").then((r) => r.json() as Promise<SceneSummary>),
  importScene: (form: FormData) => call("POST", "/v1/scenes:import", form).then((r) => r.json() as Promise<SceneSummary>),
  deleteScene: (id: string) => json<void>("DELETE", `/v1/scenes/${enc(id)}`),
  geometry: (id: string, points: boolean) =>
    json<SceneGeometry>("GET", `/v1/scenes/${enc(id)}/geometry${points ? "?points=true" : ""}`),
  /** The organs' true surfaces of a scene imported from meshes (409 for one uploaded as hulls). */
  sources: (id: string) => json<SceneSources>("GET", `/v1/scenes/${enc(id)}/sources`),
  /** The model against the true surfaces along a plan's poses (409 for a scene without sources). */
  fidelity: (sceneId: string, body: { plan_id: string } | Record<string, unknown>) =>
    json<FidelityReport>("POST", `/v1/scenes/${enc(sceneId)}/fidelity`, body),
  createPlan: (request: Record<string, unknown>) => json<Plan>("POST", "/v1/plans", request),
  listPlans: (sceneId: string, status?: PlanStatus | "", pageToken?: string) => {
    const q = new URLSearchParams({ scene_id: sceneId, limit: "50" });
    if (status) q.set("status", status);
    if (pageToken) q.set("page_token", pageToken);
    return json<Page<Plan>>("GET", `/v1/plans?${q}`);
  },
  async getPlan(id: string): Promise<PlanWithRaw> {
    const res = await call("GET", `/v1/plans/${enc(id)}`);
    const text = await res.text();
    const parsed = parseWithRaw(text);
    return { plan: parsed.value as unknown as Plan, text, raw: parsed.raw, source: parsed.source };
  },
  /** GET /v1/plans/{id}/export: a finished plan's file, under the name the server gives it (else `fallback`). */
  async exportPlan(id: string, format: ExportFormat, fallback: string): Promise<{ blob: Blob; filename: string }> {
    const res = await call("GET", `/v1/plans/${enc(id)}/export?format=${enc(format)}`, undefined, undefined, { Accept: "*/*" });
    return { blob: await res.blob(), filename: attachmentName(res.headers.get("Content-Disposition"), fallback) };
  },
  /** DELETE: cancels a queued or running plan (202), removes a finished one (204). */
  cancelPlan: (id: string) => json<Plan | undefined>("DELETE", `/v1/plans/${enc(id)}`),
  createPortSearch: (request: Record<string, unknown>) => json<PortSearch>("POST", "/v1/port-searches", request),
  getPortSearch: (id: string) => json<PortSearch>("GET", `/v1/port-searches/${enc(id)}`),
  /** DELETE: cancels a queued or running port search (202), removes a finished one (204). */
  cancelPortSearch: (id: string) => json<PortSearch | undefined>("DELETE", `/v1/port-searches/${enc(id)}`),
};

/**
 * Follows /v1/plans/{id}/events (or another job collection's) with fetch (so the Authorization header can be
 * sent), calling onEvent per event until the stream ends or `signal` aborts.
 */
export async function followPlanEvents(id: string, onEvent: (ev: SseEvent) => void, signal: AbortSignal, collection = "/v1/plans"): Promise<void> {
  const res = await fetch(`${collection}/${enc(id)}/events`, { headers: headers({ Accept: "text/event-stream" }), signal });
  if (!res.ok) throw await problemOf(res);
  if (!res.body) throw new ApiError(0, null, "The event stream has no body.");
  const reader = res.body.pipeThrough(new TextDecoderStream()).getReader();
  const parser = new SseParser();
  for (;;) {
    const { value, done } = await reader.read();
    if (done) break;
    for (const ev of parser.push(value)) onEvent(ev);
  }
}

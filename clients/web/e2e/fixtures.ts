// Shared fixtures of the browser tests:
// - every test fails when the page logged a console error or threw (pageerror);
//   a test that provokes an HTTP error on purpose (a 422) declares it, and only
//   Chromium's own network line for exactly that status and path is let through;
// - `api`: the REST API through Playwright's request context, for setting up
//   scenes and plans and for reading the numbers the UI must show.
import { test as base, expect, type APIRequestContext, type Locator, type Page } from "@playwright/test";
import { readFileSync } from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
export const examplesDir = path.resolve(here, "../../examples");
export const exampleScenePath = path.join(examplesDir, "synthetic-abdomen.scene.json");
export const exampleRequestPath = path.join(examplesDir, "synthetic-abdomen.request.json");

export type Vec3 = [number, number, number];
export interface TracePoint { u: number; tip: Vec3; pd: number; pd_by_object: Record<string, number> }
export interface PlanResult {
  cost: number;
  initial_cost: number;
  feasible: boolean;
  evaluations: number;
  control_points: Vec3[];
  max_penetration_by_object: Record<string, number>;
  trace: TracePoint[];
  convergence: { evaluation: number; cost: number }[];
}
export interface Plan {
  id: string;
  scene_id: string;
  status: "queued" | "running" | "succeeded" | "cancelled" | "failed";
  request: Record<string, unknown>;
  progress: { evaluations: number; best_cost: number | null };
  result: PlanResult | null;
}
export interface SceneObject { name: string; stiffness: number; max_penetration: number | null }
export interface Scene { id: string; name: string; objects: SceneObject[] }
export interface FieldError { pointer: string; message: string }

export function readJson<T = any>(file: string): T {
  return JSON.parse(readFileSync(file, "utf8")) as T;
}

/** The shipped example's plan request (without scene_id). */
export function exampleRequest(): Record<string, any> {
  return readJson(exampleRequestPath);
}

export class Api {
  constructor(private readonly request: APIRequestContext) {}

  private async json<T>(what: string, response: Awaited<ReturnType<APIRequestContext["get"]>>, status: number): Promise<T> {
    const text = await response.text();
    expect(response.status(), `${what}: ${text.slice(0, 400)}`).toBe(status);
    return JSON.parse(text) as T;
  }

  /** POST /v1/scenes with a scene document file; every call stores a new scene. */
  async uploadScene(file: string = exampleScenePath): Promise<Scene> {
    const response = await this.request.post("/v1/scenes", {
      headers: { "Content-Type": "application/json" },
      data: readFileSync(file),
    });
    return this.json<Scene>(`POST /v1/scenes ${file}`, response, 201);
  }

  async scene(id: string): Promise<Scene> {
    return this.json<Scene>(`GET /v1/scenes/${id}`, await this.request.get(`/v1/scenes/${id}`), 200);
  }

  async scenes(): Promise<Scene[]> {
    const list = await this.json<{ items: Scene[] }>("GET /v1/scenes", await this.request.get("/v1/scenes?limit=100"), 200);
    return list.items;
  }

  /** POST /v1/plans?wait=60: the finished plan. */
  async runPlan(body: Record<string, unknown>): Promise<Plan> {
    const response = await this.request.post("/v1/plans?wait=60", { data: body });
    const plan = await this.json<Plan>("POST /v1/plans?wait=60", response, 200);
    expect(plan.status).toBe("succeeded");
    return plan;
  }

  async plan(id: string): Promise<Plan> {
    return this.json<Plan>(`GET /v1/plans/${id}`, await this.request.get(`/v1/plans/${id}`), 200);
  }

  /** The plans of one scene, newest first (without results). */
  async plansOf(sceneId: string): Promise<Plan[]> {
    const list = await this.json<{ items: Plan[] }>(
      `GET /v1/plans?scene_id=${sceneId}`,
      await this.request.get(`/v1/plans?scene_id=${encodeURIComponent(sceneId)}&limit=100`),
      200,
    );
    return list.items;
  }

  /** The 422's errors for a plan request body the server refuses. */
  async planErrors(body: Record<string, unknown>): Promise<FieldError[]> {
    const response = await this.request.post("/v1/plans", { data: body });
    const problem = await this.json<{ errors: FieldError[] }>("POST /v1/plans (expected 422)", response, 422);
    return problem.errors;
  }

  /** Cancel a plan if it is still queued or running (clean-up after a failed test). */
  async cancelIfRunning(id: string): Promise<void> {
    const plan = await this.plan(id);
    if (plan.status === "queued" || plan.status === "running") {
      await this.request.delete(`/v1/plans/${id}`);
    }
  }
}

interface ConsoleGuard {
  /** This test provokes an HTTP `status` answer from a URL whose path contains `pathPart`. */
  allowHttpError(status: number, pathPart: string): void;
}

export const test = base.extend<{ api: Api; consoleGuard: ConsoleGuard }>({
  api: async ({ request }, use) => {
    await use(new Api(request));
  },
  consoleGuard: [
    async ({ page }, use, testInfo) => {
      const allowed: { status: number; pathPart: string }[] = [];
      const problems: string[] = [];
      page.on("console", (message) => {
        if (message.type() !== "error") return;
        const text = message.text();
        const where = message.location().url;
        // Chromium logs every 4xx/5xx fetch as "Failed to load resource: ... status of N".
        const network = /^Failed to load resource: the server responded with a status of (\d+)/.exec(text);
        if (network) {
          const status = Number(network[1]);
          if (allowed.some((a) => a.status === status && new URL(where).pathname.includes(a.pathPart))) return;
        }
        problems.push(`console.error: ${text}${where ? ` (${where})` : ""}`);
      });
      page.on("pageerror", (error) => {
        problems.push(`pageerror: ${error.stack ?? error.message}`);
      });
      await use({ allowHttpError: (status, pathPart) => allowed.push({ status, pathPart }) });
      if (problems.length > 0) await testInfo.attach("console-errors", { body: problems.join("\n") });
      expect(problems, "console errors and page errors during the test").toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };
export type { Page, Locator };

/** `data-value` holds the API's number: the same double, written as a plain JSON number. */
export async function expectNumberValue(locator: Locator, expected: number, what: string): Promise<void> {
  await expect(locator, what).toHaveAttribute("data-value", /^-?\d+(\.\d+)?([eE][-+]?\d+)?$/);
  const text = await locator.getAttribute("data-value");
  expect(Number(text), `${what}: data-value "${text}"`).toBe(expected);
}

export function byTestId(page: Page | Locator, id: string): Locator {
  return page.getByTestId(id);
}

/** Open a scene and wait until the viewer has drawn its hulls. */
export async function openScene(page: Page, sceneId: string): Promise<void> {
  await page.goto(`/#/scenes/${sceneId}`);
  await expect(page.getByTestId("viewer")).toHaveAttribute("data-drawn", sceneId, { timeout: 30_000 });
  await expect(page.getByTestId("setup-form")).toBeVisible();
}

/** Open a finished plan and wait until its result is shown and its scene drawn. */
export async function openPlan(page: Page, plan: Plan): Promise<void> {
  await page.goto(`/#/plans/${plan.id}`);
  await expectPlanShown(page, plan);
}

export async function expectPlanShown(page: Page, plan: Plan): Promise<void> {
  await expect(page.getByTestId("viewer")).toHaveAttribute("data-drawn", plan.scene_id, { timeout: 30_000 });
  const panel = page.getByTestId("result-panel");
  await expect(panel).toBeVisible();
  await expectNumberValue(panel.getByTestId("result-cost"), plan.result!.cost, "result-cost");
}

/** The request form filled from a plan request JSON file through `request-upload`. */
export async function uploadRequest(page: Page, file: string = exampleRequestPath): Promise<void> {
  await page.getByTestId("request-upload").setInputFiles(file);
  const request = readJson(file);
  // The form shows the file's values (a few fields stand for all).
  await expect(field(page, "/degree")).toHaveValue(String(request.degree));
  await expect(field(page, "/steps")).toHaveValue(String(request.steps));
  await expect(field(page, "/goal/2")).toHaveValue(String(request.goal[2]));
}

/** The set-up form's input for a JSON pointer of the plan request. */
export function field(page: Page, pointer: string): Locator {
  return page.getByTestId("setup-form").locator(`[data-pointer="${pointer}"]`);
}

/** Set a form field (text/number input or select) to a value. */
export async function setField(page: Page, pointer: string, value: string): Promise<void> {
  const input = field(page, pointer);
  const tag = await input.evaluate((element) => element.tagName.toLowerCase());
  if (tag === "select") await input.selectOption(value);
  else await input.fill(value);
  await expect(input).toHaveValue(value);
}

/** The point of a Bézier curve with these control points at u (de Casteljau). */
export function bezier(controlPoints: Vec3[], u: number): Vec3 {
  let points = controlPoints.map((p) => [...p] as Vec3);
  while (points.length > 1) {
    const next: Vec3[] = [];
    for (let i = 0; i + 1 < points.length; i++) {
      const a = points[i], b = points[i + 1];
      next.push([a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u]);
    }
    points = next;
  }
  return points[0];
}

/** A screenshot for the README: saved to MIRSPLAN_SCREENSHOT_DIR when set, else kept with the test's output. */
export async function readmeScreenshot(page: Page, name: string, testInfo: { outputPath: (n: string) => string }): Promise<string> {
  const dir = process.env.MIRSPLAN_SCREENSHOT_DIR;
  const file = dir ? path.resolve(dir, name) : testInfo.outputPath(name);
  await page.screenshot({ path: file, fullPage: false });
  return file;
}

// The organs' true surfaces and the surface check (issue 28): a scene
// imported from two small meshes made here (a horseshoe, kept as one convex
// hull so its notch is model but not organ, and a block) draws each organ's
// true surface over its hulls; a plan into the notch, checked against the
// surfaces, shows the API's counts and colours its phantom poses. A scene
// uploaded as hulls has no surfaces: both controls are disabled with the
// reason beside them, and no error is shown.
import AxeBuilder from "@axe-core/playwright";
import { test, expect, exampleRequest, openPlan, openScene, readmeScreenshot, type Page, type Vec3 } from "./fixtures";
import type { APIRequestContext } from "@playwright/test";

type Tri = [Vec3, Vec3, Vec3];

async function seriousViolations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).analyze();
  return results.violations
    .filter((violation) => violation.impact === "serious" || violation.impact === "critical")
    .map((v) => `${v.impact} ${v.id}: ${v.help} — ${v.nodes.map((n) => n.target.join(" ")).join(" | ")}`);
}

/** Binary STL: an 80-byte header, the count, 50 bytes a triangle (normal left zero). */
function binaryStl(triangles: Tri[]): Buffer {
  const out = Buffer.alloc(84 + 50 * triangles.length);
  out.write("mirsplan e2e surface", 0, "ascii");
  out.writeUInt32LE(triangles.length, 80);
  triangles.forEach((t, i) => {
    const o = 84 + 50 * i + 12;
    t.forEach((v, k) => v.forEach((x, d) => out.writeFloatLE(x, o + 12 * k + 4 * d)));
  });
  return out;
}

/**
 * A prism: a simple polygon (counter-clockwise seen from +z, triangulated by
 * `caps`) extruded from z0 to z1, every triangle facing out.
 */
function prism(polygon: [number, number][], caps: [number, number, number][], z0: number, z1: number): Tri[] {
  const bottom = polygon.map(([x, y]) => [x, y, z0] as Vec3);
  const top = polygon.map(([x, y]) => [x, y, z1] as Vec3);
  const tris: Tri[] = [];
  for (const [a, b, c] of caps) {
    tris.push([top[a], top[b], top[c]]);
    tris.push([bottom[a], bottom[c], bottom[b]]);
  }
  polygon.forEach((_, i) => {
    const j = (i + 1) % polygon.length;
    tris.push([bottom[i], bottom[j], top[j]], [bottom[i], top[j], top[i]]);
  });
  return tris;
}

// A U open towards the front (-y): arms at |x| 10..30, y -30..10, joined behind at y 10..30.
const HORSESHOE = prism(
  [[-30, -30], [-10, -30], [-10, 10], [10, 10], [10, -30], [30, -30], [30, 30], [-30, 30]],
  [[0, 1, 2], [0, 2, 7], [2, 3, 7], [3, 6, 7], [3, 4, 5], [3, 5, 6]],
  -15,
  15,
);
const BLOCK = prism([[45, -10], [65, -10], [65, 10], [45, 10]], [[0, 1, 2], [0, 2, 3]], -10, 10);

/** POST /v1/scenes:import of the two meshes: the horseshoe as one hull (max_parts 1), the block. */
async function importMeshScene(request: APIRequestContext): Promise<{ id: string; objects: { name: string }[] }> {
  const manifest = {
    name: "e2e-horseshoe-and-block",
    objects: [
      { name: "horseshoe", mesh: "horseshoe.stl", stiffness: 1.0, shape: "solid", decomposition: { max_parts: 1 } },
      { name: "block", mesh: "block.stl", stiffness: 2.0, max_penetration: 1.0, shape: "solid" },
    ],
  };
  const response = await request.post("/v1/scenes:import", {
    multipart: {
      manifest: { name: "manifest.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(manifest)) },
      horseshoe: { name: "horseshoe.stl", mimeType: "model/stl", buffer: binaryStl(HORSESHOE) },
      block: { name: "block.stl", mimeType: "model/stl", buffer: binaryStl(BLOCK) },
    },
  });
  const text = await response.text();
  expect(response.status(), `POST /v1/scenes:import: ${text.slice(0, 400)}`).toBe(201);
  return JSON.parse(text);
}

/** A plan from the front into the horseshoe's notch: inside its hull, clear of the organ. */
function notchRequest(sceneId: string): Record<string, unknown> {
  return {
    scene_id: sceneId,
    entry_point: [0, -70, 0],
    start: [0, -55, 0],
    goal: [0, -5, 0],
    bounding_box: { min: [-40, -80, -25], max: [75, 40, 25] },
    degree: 3,
    steps: 40,
    engine: "exact",
    probe: { shape: "prism", radius: 2.5, sides: 10 },
    optimizer: { method: "multistart", initial: "straight", max_evaluations: 600, restarts: 2, seed: 1, tolerance: 0.01 },
  };
}

test("the true surfaces are drawn over the hulls, and the surface check shows the API's numbers on the path", async ({ page, api, request }, testInfo) => {
  const scene = await importMeshScene(request);
  const sourcesResponse = await request.get(`/v1/scenes/${scene.id}/sources`);
  expect(sourcesResponse.status()).toBe(200);
  const sources = (await sourcesResponse.json()) as { objects: { name: string; vertices: number[]; triangles: number[] }[] };
  expect(sources.objects.map((o) => o.name).sort()).toEqual(["block", "horseshoe"]);
  const triangles = sources.objects.reduce((n, o) => n + o.triangles.length / 3, 0);

  // The toggle draws every organ's surface, and hides them again.
  await openScene(page, scene.id);
  const viewer = page.getByTestId("viewer");
  const toggle = page.getByTestId("toggle-sources");
  await expect(toggle).toBeEnabled();
  await expect(toggle).toHaveAttribute("aria-pressed", "false");
  await toggle.click();
  await expect(toggle).toHaveAttribute("aria-pressed", "true");
  await expect(viewer).toHaveAttribute("data-sources", String(sources.objects.length));
  await expect(viewer).toHaveAttribute("data-source-triangles", String(triangles));
  await expect(page.getByTestId("surface-key")).toBeVisible();
  await toggle.click();
  await expect(toggle).toHaveAttribute("aria-pressed", "false");
  await expect(viewer).not.toHaveAttribute("data-sources", /.*/);
  await expect(page.getByTestId("surface-key")).toBeHidden();

  // A plan into the notch, checked in the UI and through the API: the same report.
  const plan = await api.runPlan(notchRequest(scene.id));
  const fidelityResponse = await request.post(`/v1/scenes/${scene.id}/fidelity`, { data: { plan_id: plan.id } });
  expect(fidelityResponse.status(), await fidelityResponse.text()).toBe(200);
  const report = await fidelityResponse.json();
  expect(report.plan_id).toBe(plan.id);
  expect(report.trace).toHaveLength(plan.result!.trace.length);
  const flagOf = (pose: { organs: { agreement: string }[] }) =>
    pose.organs.some((o) => o.agreement === "missed") ? "missed" : pose.organs.some((o) => o.agreement === "phantom") ? "phantom" : null;
  const flags = report.trace.map(flagOf);
  const phantomPoses = flags.filter((f: string | null) => f === "phantom").length;
  const missedPoses = flags.filter((f: string | null) => f === "missed").length;
  // The notch is inside the horseshoe's one hull and clear of the organ: phantom poses there.
  expect(report.totals.phantom, "the notch's phantom pairs").toBeGreaterThan(0);
  expect(phantomPoses).toBeGreaterThan(0);

  await openPlan(page, plan);
  const panel = page.getByTestId("result-panel");
  const check = panel.getByTestId("fidelity-check");
  await expect(check).toBeEnabled();
  await expect(panel.getByTestId("fidelity-summary")).toBeHidden();
  await toggle.click();
  await expect(viewer).toHaveAttribute("data-sources", "2");
  await check.click();
  const summary = panel.getByTestId("fidelity-summary");
  await expect(summary).toBeVisible();
  for (const key of ["pairs", "phantom", "missed", "rate"]) {
    const value = summary.getByTestId(`fidelity-total-${key}`);
    await expect(value, `total ${key}`).toHaveAttribute("data-value", String(report.totals[key]));
  }
  const rows = summary.getByTestId("fidelity-row");
  await expect(rows).toHaveCount(report.by_object.length);
  for (const o of report.by_object) {
    const row = rows.and(page.locator(`[data-object="${o.name}"]`));
    await expect(row, o.name).toHaveAttribute("data-source", String(o.source));
    for (const key of ["pairs", "phantom", "missed", "rate"]) {
      await expect(row.getByTestId(`fidelity-${key}`), `${o.name} ${key}`).toHaveAttribute("data-value", String(o[key]));
    }
  }
  // The path: as many poses flagged as the report has phantom or missed poses, with the key's counts.
  await expect(viewer).toHaveAttribute("data-flagged", String(phantomPoses + missedPoses));
  await expect(summary.getByTestId("fidelity-runs")).toHaveAttribute("data-flagged", String(phantomPoses + missedPoses));
  await expect(summary.getByTestId("fidelity-runs")).toContainText("phantom at u");
  const key = page.getByTestId("flag-key");
  await expect(key).toBeVisible();
  await expect(key.locator('[data-flag="phantom"]')).toHaveAttribute("data-poses", String(phantomPoses));
  await expect(key.locator('[data-flag="missed"]')).toHaveAttribute("data-poses", String(missedPoses));
  await expect(page.getByTestId("app-error")).toBeHidden();
  expect(await seriousViolations(page)).toEqual([]);

  // The PNG of the view carries the key of the surfaces and the flags.
  const [png] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save-png").click()]);
  expect(png.suggestedFilename()).toBe(`mirsplan-${plan.id}.png`);
  await png.saveAs(testInfo.outputPath("view.png"));

  await page.getByTestId("u-slider").fill("0.9");
  await summary.scrollIntoViewIfNeeded();
  await readmeScreenshot(page, "web-surfaces.png", testInfo);
});

test("a scene uploaded as hulls has no true surfaces: both controls are disabled with the reason, no error", async ({ page, api, consoleGuard }) => {
  consoleGuard.allowHttpError(409, "/sources");
  consoleGuard.allowHttpError(409, "/fidelity");
  const scene = await api.uploadScene();
  const plan = await api.runPlan({ ...exampleRequest(), scene_id: scene.id });

  // The check first: its 409 disables it, and the view's toggle with it.
  await openPlan(page, plan);
  const panel = page.getByTestId("result-panel");
  const check = panel.getByTestId("fidelity-check");
  await expect(check).toBeEnabled();
  await check.click();
  await expect(check).toBeDisabled();
  await expect(panel.getByTestId("fidelity-note")).toHaveText(/^No true surfaces: this scene was uploaded as hulls/);
  await expect(panel.getByTestId("fidelity-summary")).toBeHidden();
  const toggle = page.getByTestId("toggle-sources");
  await expect(toggle).toBeDisabled();
  await expect(page.getByTestId("sources-note")).toHaveText(/^No true surfaces/);
  await expect(page.getByTestId("viewer")).not.toHaveAttribute("data-flagged", /.*/);
  await expect(page.getByTestId("app-error")).toBeHidden();

  // The toggle first, on a fresh page: its 409 disables it, and the check is disabled from the start.
  await page.goto("about:blank");
  await openScene(page, scene.id);
  await expect(toggle).toBeEnabled();
  await toggle.click();
  await expect(toggle).toBeDisabled();
  await expect(toggle).toHaveAttribute("aria-pressed", "false");
  await expect(page.getByTestId("sources-note")).toHaveText("No true surfaces: this scene was uploaded as hulls, not imported from meshes.");
  await expect(page.getByTestId("viewer")).not.toHaveAttribute("data-sources", /.*/);
  await page.getByTestId("plan-list").getByTestId("plan-item").and(page.locator(`[data-plan-id="${plan.id}"]`)).locator("button.open").click();
  await expect(panel.getByTestId("result-cost")).toBeVisible();
  await expect(panel.getByTestId("fidelity-check")).toBeDisabled();
  await expect(panel.getByTestId("fidelity-note")).toHaveText(/^No true surfaces/);
  await expect(page.getByTestId("app-error")).toBeHidden();
  expect(await seriousViolations(page)).toEqual([]);
});

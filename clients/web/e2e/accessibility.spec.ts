// axe-core on the main states of the UI: the scene list, a scene open with
// the set-up form filled, a plan's result shown, two plans compared. No
// serious or critical violations.
import AxeBuilder from "@axe-core/playwright";
import { test, expect, exampleRequest, openScene, openPlan, uploadRequest, type Page } from "./fixtures";

async function seriousViolations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).analyze();
  return results.violations
    .filter((violation) => violation.impact === "serious" || violation.impact === "critical")
    .map((v) => `${v.impact} ${v.id}: ${v.help} — ${v.nodes.map((n) => n.target.join(" ")).join(" | ")}`);
}

test("the scene list has no serious or critical axe violations", async ({ page, api }) => {
  const scene = await api.uploadScene();
  await page.goto("/#/");
  await expect(page.getByTestId("scene-item").and(page.locator(`[data-scene-id="${scene.id}"]`))).toBeVisible();
  expect(await seriousViolations(page)).toEqual([]);
});

test("a scene open with the set-up form has no serious or critical axe violations", async ({ page, api }) => {
  const scene = await api.uploadScene();
  await openScene(page, scene.id);
  await uploadRequest(page);
  expect(await seriousViolations(page)).toEqual([]);
});

test("a plan's result shown has no serious or critical axe violations", async ({ page, api }) => {
  const scene = await api.uploadScene();
  const plan = await api.runPlan({ ...exampleRequest(), scene_id: scene.id });
  await openPlan(page, plan);
  expect(await seriousViolations(page)).toEqual([]);
});

test("two plans compared have no serious or critical axe violations", async ({ page, api }) => {
  const scene = await api.uploadScene();
  const request: Record<string, any> = { ...exampleRequest(), scene_id: scene.id };
  const a = await api.runPlan(request);
  const b = await api.runPlan({ ...request, optimizer: { ...request.optimizer, seed: 2 } });
  await page.goto(`/#/compare/${a.id}/${b.id}`);
  await expect(page.getByTestId("compare-panel").getByTestId("compare-column")).toHaveCount(2);
  await expect(page.getByTestId("viewer")).toHaveAttribute("data-drawn", scene.id);
  expect(await seriousViolations(page)).toEqual([]);
});

// Two plans of a scene compared: picked in the plan list, shown side by side
// at #/compare/a/b, each column with the API's cost and per-organ depths.
import { test, expect, exampleRequest, openScene, expectNumberValue, readmeScreenshot } from "./fixtures";

test("two plans picked in the plan list are compared side by side", async ({ page, api }, testInfo) => {
  const scene = await api.uploadScene();
  const request: Record<string, any> = { ...exampleRequest(), scene_id: scene.id };
  const multistart = await api.runPlan(request);
  const simplex = await api.runPlan({ ...request, optimizer: { ...request.optimizer, method: "nelder-mead" } });
  expect(simplex.result!.cost).not.toBe(multistart.result!.cost);

  await openScene(page, scene.id);
  const items = page.getByTestId("plan-list").getByTestId("plan-item");
  await expect(items).toHaveCount(2);
  const compare = page.getByTestId("compare-button");
  for (const plan of [multistart, simplex]) {
    await expect(compare).toBeDisabled();
    await items.and(page.locator(`[data-plan-id="${plan.id}"]`)).getByTestId("plan-compare").check();
  }
  await expect(compare).toBeEnabled();
  await compare.click();

  await expect(page).toHaveURL(new RegExp(`#/compare/(${multistart.id}/${simplex.id}|${simplex.id}/${multistart.id})$`));
  const panel = page.getByTestId("compare-panel");
  await expect(panel).toBeVisible();
  const columns = panel.getByTestId("compare-column");
  await expect(columns).toHaveCount(2);
  for (const plan of [multistart, simplex]) {
    const column = columns.and(page.locator(`[data-plan-id="${plan.id}"]`));
    await expect(column).toHaveCount(1);
    await expectNumberValue(column.getByTestId("result-cost"), plan.result!.cost, `${plan.id} cost`);
    const rows = column.getByTestId("organ-table").getByTestId("organ-row");
    await expect(rows).toHaveCount(scene.objects.length);
    for (const object of scene.objects) {
      const row = rows.and(page.locator(`[data-object="${object.name}"]`));
      await expectNumberValue(row.getByTestId("organ-depth"), plan.result!.max_penetration_by_object[object.name], `${plan.id} ${object.name}`);
    }
  }
  await expect(page.getByTestId("viewer")).toHaveAttribute("data-drawn", scene.id);
  await readmeScreenshot(page, "web-compare.png", testInfo);
});

// The result of a plan run in the UI shows exactly the API's numbers: the
// final and initial cost, feasibility, and per organ its deepest penetration,
// its limit and whether it is within it.
import { test, expect, openScene, uploadRequest, expectNumberValue } from "./fixtures";

test("the result panel's costs and per-organ table equal GET /v1/plans/{id}", async ({ page, api }) => {
  const scene = await api.uploadScene();
  await openScene(page, scene.id);
  await uploadRequest(page);
  await page.getByTestId("plan-run").click();
  await expect(page.getByTestId("plan-status")).toHaveText(/^\s*succeeded\s*$/, { timeout: 60_000 });

  const plans = await api.plansOf(scene.id);
  expect(plans).toHaveLength(1);
  const plan = await api.plan(plans[0].id);
  const result = plan.result!;

  const panel = page.getByTestId("result-panel");
  await expect(panel).toBeVisible();
  await expectNumberValue(panel.getByTestId("result-cost"), result.cost, "result-cost");
  await expectNumberValue(panel.getByTestId("result-initial-cost"), result.initial_cost, "result-initial-cost");
  await expect(panel.getByTestId("result-feasible")).toHaveAttribute("data-value", String(result.feasible));

  const rows = panel.getByTestId("organ-table").getByTestId("organ-row");
  await expect(rows).toHaveCount(scene.objects.length);
  for (const object of scene.objects) {
    const row = rows.and(page.locator(`[data-object="${object.name}"]`));
    await expect(row, object.name).toHaveCount(1);
    const depth = result.max_penetration_by_object[object.name];
    expect(depth, `the API's depth in ${object.name}`).toEqual(expect.any(Number));
    await expectNumberValue(row.getByTestId("organ-depth"), depth, `${object.name} depth`);
    if (object.max_penetration == null) {
      // No threshold: the organ never makes the plan infeasible.
      await expect(row.getByTestId("organ-ok")).toHaveAttribute("data-value", "true");
    } else {
      await expectNumberValue(row.getByTestId("organ-limit"), object.max_penetration, `${object.name} limit`);
      await expect(row.getByTestId("organ-ok"), `${object.name} ok`).toHaveAttribute(
        "data-value",
        String(depth <= object.max_penetration),
      );
    }
  }
  // The example's plan is infeasible: at least one organ is over its limit, and the table says so.
  expect(result.feasible).toBe(false);
  await expect(rows.getByTestId("organ-ok").and(page.locator('[data-value="false"]')).first()).toBeVisible();
});

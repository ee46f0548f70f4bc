// The plan URL #/plans/{id} opens the plan, and a reload opens it again: its
// scene drawn, its result shown with the API's cost.
import { test, expect, exampleRequest, openPlan, expectPlanShown } from "./fixtures";

test("#/plans/{id} reopens the plan after a reload", async ({ page, api }) => {
  const scene = await api.uploadScene();
  const plan = await api.runPlan({ ...exampleRequest(), scene_id: scene.id, steps: 80 });
  await openPlan(page, plan);
  await expect(page).toHaveURL(new RegExp(`#/plans/${plan.id}$`));

  await page.reload();
  await expect(page).toHaveURL(new RegExp(`#/plans/${plan.id}$`));
  await expectPlanShown(page, plan);
  await expect(page.getByTestId("organ-table").getByTestId("organ-row")).toHaveCount(scene.objects.length);
  await expect(page.getByTestId("u-slider")).toBeVisible();
});

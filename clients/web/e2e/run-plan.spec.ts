// Set up a plan in the form (the example request loaded from its file, one
// field edited), run it, and follow it to the end: the status, the progress
// bar and the live convergence plot.
import { test, expect, exampleRequest, openScene, uploadRequest, setField } from "./fixtures";

test("a plan set up from the request file with an edited field runs to the end", async ({ page, api }) => {
  const scene = await api.uploadScene();
  await openScene(page, scene.id);
  await uploadRequest(page);
  await setField(page, "/steps", "60");
  await setField(page, "/optimizer/seed", "3");

  await page.getByTestId("plan-run").click();
  await expect(page.getByTestId("plan-status")).toHaveText(/^\s*succeeded\s*$/, { timeout: 60_000 });

  // The server ran exactly what the form said: the file's request with the edits.
  const plans = await api.plansOf(scene.id);
  expect(plans).toHaveLength(1);
  const plan = await api.plan(plans[0].id);
  expect(plan.status).toBe("succeeded");
  const expected = exampleRequest();
  expect(plan.request.steps).toBe(60);
  expect((plan.request.optimizer as Record<string, unknown>).seed).toBe(3);
  for (const key of ["entry_point", "start", "goal", "bounding_box", "degree", "engine", "probe"]) {
    expect(plan.request[key], key).toEqual(expected[key]);
  }
  const optimizer = plan.request.optimizer as Record<string, unknown>;
  for (const key of ["method", "max_evaluations", "restarts"]) {
    expect(optimizer[key], `optimizer.${key}`).toEqual(expected.optimizer[key]);
  }
  expect(plan.result!.trace).toHaveLength(60);

  // Progress at the end: max = the budget, value = the evaluations spent.
  const progress = page.getByTestId("plan-progress");
  await expect(progress).toHaveJSProperty("max", expected.optimizer.max_evaluations);
  await expect(progress).toHaveJSProperty("value", plan.result!.evaluations);

  // The convergence plot is drawn.
  const plot = page.getByTestId("convergence-plot");
  await expect(plot).toBeVisible();
  const box = await plot.boundingBox();
  expect(box!.width).toBeGreaterThan(100);
  expect(box!.height).toBeGreaterThan(50);
  await expect(plot.locator("canvas, svg").first()).toBeVisible();
});

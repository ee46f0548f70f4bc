// A long plan is cancelled from the UI: the status becomes cancelled, and the
// API agrees (a running plan keeps its best-so-far result).
import { test, expect, openScene, uploadRequest, setField } from "./fixtures";

test("a long plan is cancelled with plan-cancel", async ({ page, api }) => {
  const scene = await api.uploadScene();
  await openScene(page, scene.id);
  await uploadRequest(page);
  // CMA-ES spends its whole budget: ten million evaluations take far longer than this test.
  await setField(page, "/optimizer/method", "cmaes");
  await setField(page, "/optimizer/max_evaluations", "10000000");

  await page.getByTestId("plan-run").click();
  await expect(page.getByTestId("plan-status")).toHaveText(/^\s*running\s*$/, { timeout: 30_000 });
  const plans = await api.plansOf(scene.id);
  expect(plans).toHaveLength(1);
  const id = plans[0].id;
  try {
    // It has made progress (the bar moved) before it is cancelled.
    await expect.poll(async () => page.getByTestId("plan-progress").evaluate((p: HTMLProgressElement) => p.value)).toBeGreaterThan(0);
    await expect(page.getByTestId("plan-progress")).toHaveJSProperty("max", 10_000_000);
    await page.getByTestId("plan-cancel").click();
    await expect(page.getByTestId("plan-status")).toHaveText(/^\s*cancelled\s*$/, { timeout: 30_000 });

    const plan = await api.plan(id);
    expect(plan.status).toBe("cancelled");
    expect(plan.request.optimizer).toMatchObject({ method: "cmaes", max_evaluations: 10_000_000 });
    expect(plan.result, "a running plan keeps its best-so-far result").not.toBeNull();
    expect(plan.result!.evaluations).toBeLessThan(10_000_000);
  } finally {
    await api.cancelIfRunning(id);
  }
});

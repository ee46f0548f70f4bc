// The README's picture of a finished plan (docs/web-plan.png with
// MIRSPLAN_SCREENSHOT_DIR=docs): the example's organs, the tip curve, the
// probe part-way along it, the convergence and PD plots.
import { test, expect, exampleRequest, openPlan, readmeScreenshot } from "./fixtures";

test("a finished plan with the probe at u = 0.6", async ({ page, api }, testInfo) => {
  const scene = await api.uploadScene();
  const plan = await api.runPlan({ ...exampleRequest(), scene_id: scene.id });
  await openPlan(page, plan);
  const slider = page.getByTestId("u-slider");
  await slider.fill("0.6");
  const u = Number(await slider.inputValue());
  await expect.poll(async () => Math.abs(Number(await page.getByTestId("viewer").getAttribute("data-probe-u")) - u)).toBeLessThan(1e-9);
  // Both plots in the picture: each column scrolled to its plot.
  for (const plot of ["convergence-plot", "pd-plot"]) {
    await page.getByTestId(plot).scrollIntoViewIfNeeded();
    await expect(page.getByTestId(plot)).toBeInViewport();
  }
  await readmeScreenshot(page, "web-plan.png", testInfo);
});

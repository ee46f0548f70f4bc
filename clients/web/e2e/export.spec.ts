// The download menu of a finished plan (issue 27, item 7): each of its three
// files, downloaded by clicking, is byte for byte what
// GET /v1/plans/{id}/export gives, under the server's file name.
import { test, expect, exampleRequest, openPlan } from "./fixtures";
import { readFileSync } from "node:fs";

test("the export menu downloads the plan's Slicer markups, STL and CSV as the API gives them", async ({ page, api, request }) => {
  const scene = await api.uploadScene();
  const plan = await api.runPlan({ ...exampleRequest(), scene_id: scene.id });
  await openPlan(page, plan);
  const panel = page.getByTestId("result-panel");
  const menu = panel.getByTestId("export-menu");
  await expect(menu).toBeVisible();
  for (const [format, suffix] of [["slicer", ".mrk.json"], ["stl", ".stl"], ["csv", ".csv"]]) {
    await menu.locator("summary").click();
    const item = menu.getByTestId(`export-${format}`);
    await expect(item).toBeVisible();
    const [download] = await Promise.all([page.waitForEvent("download"), item.click()]);
    expect(download.suggestedFilename()).toBe(`${plan.id}${suffix}`);
    const saved = readFileSync((await download.path())!);
    const fromApi = await request.get(`/v1/plans/${plan.id}/export?format=${format}`);
    expect(fromApi.status()).toBe(200);
    expect(saved.equals(await fromApi.body()), `${format}: the download is the API's file`).toBe(true);
    await expect(panel.getByTestId("export-status")).toHaveAttribute("data-file", `${plan.id}${suffix}`);
    await expect(item, "the menu closes once the file is saved").toBeHidden();
    if (format === "slicer") {
      const markups = JSON.parse(saved.toString("utf8"));
      const tips = plan.result!.trace.map((s) => s.tip);
      expect(markups.markups[0].controlPoints.map((p: { position: number[] }) => p.position)).toEqual(tips);
    }
  }
});

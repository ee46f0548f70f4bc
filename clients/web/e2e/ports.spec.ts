// Ports: a wall surface (a plane over the synthetic abdomen, written here as
// a binary STL) searched around the example's entry point; the heat map is on
// the wall, the ranked ports are listed, and one opens as its plan: the same
// plan, bit for bit, as the port search's.
import { writeFileSync } from "node:fs";
import { test, expect, expectPlanShown, openScene, readmeScreenshot, uploadRequest, type Plan } from "./fixtures";

/** The rectangle [x0,x1] x [y0,y1] at height z, outward +z, as a binary STL of two triangles. */
function planeStl(x0: number, x1: number, y0: number, y1: number, z: number): Buffer {
  const tris = [
    [[x0, y0, z], [x1, y0, z], [x1, y1, z]],
    [[x0, y0, z], [x1, y1, z], [x0, y1, z]],
  ];
  const buf = Buffer.alloc(84 + 50 * tris.length);
  buf.writeUInt32LE(tris.length, 80);
  tris.forEach((t, i) => {
    buf.writeFloatLE(1, 84 + 50 * i + 8); // the facet normal, +z
    t.forEach((p, k) => p.forEach((x, j) => buf.writeFloatLE(x, 84 + 50 * i + 12 + 12 * k + 4 * j)));
  });
  return buf;
}

interface PortSearch {
  id: string;
  status: string;
  result: {
    counts: { candidates: number; planned: number };
    ports: { rank: number; cost: number; entry_point: number[]; control_points: number[][] }[];
    candidates: unknown[];
  };
}

test("ports on a wall surface: the heat map, the ranked list, and a port opened as its plan", async ({ page, api, request }, testInfo) => {
  const scene = await api.uploadScene();
  await openScene(page, scene.id);
  await uploadRequest(page); // the goal and plan settings; its entry point is the region's centre
  const stl = testInfo.outputPath("wall.stl");
  writeFileSync(stl, planeStl(-40, 90, 180, 300, 107));
  await page.getByTestId("ports-surface").setInputFiles(stl);
  await expect(page.getByTestId("ports-surface-info")).toContainText("2 triangles, 4 vertices");
  await page.getByTestId("ports-spacing").fill("15");
  await page.getByTestId("ports-radius").fill("45");
  await page.getByTestId("ports-top").fill("3");
  await page.getByTestId("ports-find").click();
  await expect(page.getByTestId("ports-status")).toHaveText(/^\s*succeeded\s*$/, { timeout: 60_000 });

  // The UI shows what the server answered.
  const list = await (await request.get(`/v1/port-searches?scene_id=${scene.id}`)).json();
  expect(list.items).toHaveLength(1);
  const search = (await (await request.get(`/v1/port-searches/${list.items[0].id}`)).json()) as PortSearch;
  expect(search.status).toBe("succeeded");
  const r = search.result;
  expect(r.counts.planned).toBeGreaterThanOrEqual(3);
  await expect(page.getByTestId("ports-item")).toHaveCount(3);
  await expect(page.getByTestId("ports-item").first()).toContainText(`cost ${r.ports[0].cost.toFixed(3)}`);
  await expect(page.getByTestId("ports-detail")).toContainText(`${r.counts.candidates} candidates: ${r.counts.planned} planned`);
  // Every candidate is on the wall in the view.
  await expect(page.getByTestId("viewer")).toHaveAttribute("data-ports", String(r.candidates.length));
  // The README's picture (docs/web-ports.png with MIRSPLAN_SCREENSHOT_DIR=docs), a little closer.
  await page.getByRole("button", { name: "Zoom in" }).click();
  await page.getByRole("button", { name: "Zoom in" }).click();
  await readmeScreenshot(page, "web-ports.png", testInfo);

  // Hiding and showing the heat map.
  await page.getByTestId("ports-toggle-map").click();
  await expect(page.getByTestId("viewer")).not.toHaveAttribute("data-ports", /.*/);
  await page.getByTestId("ports-toggle-map").click();
  await expect(page.getByTestId("viewer")).toHaveAttribute("data-ports", String(r.candidates.length));

  // The best port opens as a plan: the same path and cost as in the search.
  await page.getByTestId("ports-open-1").click();
  await expect(page).toHaveURL(/#\/plans\/pl_[0-9a-f]{32}$/);
  const planId = new URL(page.url()).hash.split("/")[2];
  let plan: Plan;
  await expect(async () => {
    plan = await api.plan(planId);
    expect(plan.status).toBe("succeeded");
  }).toPass({ timeout: 60_000 });
  expect(plan!.result!.cost).toBe(r.ports[0].cost);
  expect(plan!.result!.control_points).toEqual(r.ports[0].control_points);
  expect(plan!.request.entry_point).toEqual(r.ports[0].entry_point);
  await expectPlanShown(page, plan!);
  // The heat map stays on the wall beside the plan.
  await expect(page.getByTestId("viewer")).toHaveAttribute("data-ports", String(r.candidates.length));
});

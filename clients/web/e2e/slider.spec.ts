// The u slider moves the probe: the readout's tip follows the slider, and at
// each u it is the API trace's tip there (to the digits the readout gives).
import { test, expect, exampleRequest, openPlan, bezier, type Plan, type Vec3, type Page } from "./fixtures";

async function readout(page: Page): Promise<{ u: number; tip: Vec3; text: string }> {
  const element = page.getByTestId("probe-readout");
  const u = await element.getAttribute("data-u");
  const tip = await element.getAttribute("data-tip");
  expect(u, "probe-readout data-u").not.toBeNull();
  expect(tip, "probe-readout data-tip").toMatch(/^-?[\d.eE+-]+,-?[\d.eE+-]+,-?[\d.eE+-]+$/);
  return { u: Number(u), tip: tip!.split(",").map(Number) as Vec3, text: tip! };
}

/** Half a unit in the last decimal the readout writes (exact when it writes full doubles). */
function precisionOf(text: string): number {
  const decimals = Math.max(...text.split(",").map((n) => (/\.(\d+)$/.exec(n)?.[1].length ?? 0)));
  return decimals >= 12 ? 1e-9 : 0.5 * 10 ** -decimals + 1e-12;
}

/**
 * The API's tip at u, as the UI may sample it: the trace sample nearest to u
 * (the trace is the plan's own sampling, u = i/(steps-1)), or the plan's Bézier
 * curve evaluated at u itself. At a sample's u the two are the same point.
 */
function apiTips(plan: Plan, u: number): { how: string; tip: Vec3 }[] {
  const trace = plan.result!.trace;
  let nearest = trace[0];
  for (const point of trace) if (Math.abs(point.u - u) < Math.abs(nearest.u - u)) nearest = point;
  return [
    { how: `trace sample at u=${nearest.u}`, tip: nearest.tip },
    { how: `Bézier curve at u=${u}`, tip: bezier(plan.result!.control_points, u) },
  ];
}

async function moveTo(page: Page, plan: Plan, value: string): Promise<Vec3> {
  const slider = page.getByTestId("u-slider");
  await slider.fill(value);
  const sliderValue = Number(await slider.inputValue());
  await expect
    .poll(async () => Math.abs(Number(await page.getByTestId("probe-readout").getAttribute("data-u")) - sliderValue))
    .toBeLessThan(1e-9);
  const shown = await readout(page);
  await expect(page.getByTestId("viewer")).toHaveAttribute("data-probe-u", String(shown.u));
  const tolerance = precisionOf(shown.text);
  const candidates = apiTips(plan, shown.u);
  const matches = candidates.filter(({ tip }) => tip.every((x, axis) => Math.abs(shown.tip[axis] - x) <= tolerance));
  expect(matches.map((m) => m.how), `the readout's tip ${shown.text} at u=${shown.u} against ${JSON.stringify(candidates)} (±${tolerance})`).not.toEqual([]);
  return shown.tip;
}

test("moving the u slider moves the probe along the API's trace", async ({ page, api }) => {
  const scene = await api.uploadScene();
  const plan = await api.runPlan({ ...exampleRequest(), scene_id: scene.id });
  await openPlan(page, plan);

  const slider = page.getByTestId("u-slider");
  await expect(slider).toHaveAttribute("type", "range");
  await expect(slider).toHaveAttribute("min", "0");
  await expect(slider).toHaveAttribute("max", "1");

  // u = 0 and u = 1 are the trace's first and last samples: start and goal.
  const atStart = await moveTo(page, plan, "0");
  const atMiddle = await moveTo(page, plan, "0.3");
  const atEnd = await moveTo(page, plan, "1");

  // The probe moved: three different tips.
  expect(atMiddle).not.toEqual(atStart);
  expect(atEnd).not.toEqual(atMiddle);
  await moveTo(page, plan, "0.7");
});

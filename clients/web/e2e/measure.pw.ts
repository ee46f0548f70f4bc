// Measured, not asserted (run by e2e/measure.sh): on the HuBMAP VH male scene,
// (1) the time from opening #/scenes/{id} (navigation start) to the viewer's
// data-drawn attribute, in a fresh browser context each run (no cache), and
// (2) the frame rate while orbiting: the mouse dragged across the canvas for
// about 3 s, counting requestAnimationFrame callbacks in the page.
// Prints the median of MIRSPLAN_MEASURE_RUNS runs (default 5).
import { test, expect } from "./fixtures";
import path from "node:path";
import { existsSync } from "node:fs";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const shared = process.env.MIRSPLAN_SHARED_DIR ?? path.resolve(here, "../../../../shared");
const hubmapScene = path.join(shared, "anatomy/hubmap-vh-male/scene.json");
const runs = Number(process.env.MIRSPLAN_MEASURE_RUNS ?? 5);
const orbitMs = 3000;

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

test("HuBMAP: time to the scene drawn, frame rate while orbiting", async ({ browser, api }) => {
  expect(existsSync(hubmapScene), `the HuBMAP scene at ${hubmapScene} (set MIRSPLAN_SHARED_DIR)`).toBe(true);
  const scene = await api.uploadScene(hubmapScene);
  const drawnMs: number[] = [];
  const fps: number[] = [];
  const geometryMs: number[] = [];
  const scriptMs: number[] = [];
  const geometryStartMs: number[] = [];
  const afterGeometryMs: number[] = [];
  const movesPerSecond: number[] = [];
  let renderer = "";
  for (let run = 0; run < runs; run++) {
    const context = await browser.newContext();
    const page = await context.newPage();
    // The moment (ms since navigation start) the viewer first says it drew the scene.
    await page.addInitScript(() => {
      const w = window as unknown as { __drawnAt?: number };
      new MutationObserver(() => {
        if (w.__drawnAt === undefined && document.querySelector("[data-testid=viewer][data-drawn]")) w.__drawnAt = performance.now();
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ["data-drawn"], childList: true });
    });
    await page.goto(`/#/scenes/${scene.id}`);
    const viewer = page.getByTestId("viewer");
    await expect(viewer).toHaveAttribute("data-drawn", scene.id, { timeout: 120_000 });
    drawnMs.push(await page.evaluate(() => (window as unknown as { __drawnAt: number }).__drawnAt));
    // Where the time went: the page's script and the scene's geometry (request start to last byte).
    const resources = await page.evaluate(() =>
      (performance.getEntriesByType("resource") as PerformanceResourceTiming[]).map((r) => ({ name: r.name, start: r.startTime, end: r.responseEnd })),
    );
    const geometry = resources.filter((r) => r.name.includes("/geometry"));
    geometryMs.push(Math.max(...geometry.map((r) => r.end - r.start)));
    scriptMs.push(Math.max(...resources.filter((r) => /\/assets\/.*\.js$/.test(r.name)).map((r) => r.end - r.start)));
    // Before the geometry is asked for: the page, its script's download, parse and run, the app's start.
    geometryStartMs.push(Math.min(...geometry.map((r) => r.start)));
    // After its last byte: decoding the hulls, building the meshes, the first frame on SwiftShader.
    afterGeometryMs.push(drawnMs[drawnMs.length - 1] - Math.max(...geometry.map((r) => r.end)));
    if (!renderer) {
      renderer = await page.evaluate(() => {
        const gl = document.createElement("canvas").getContext("webgl2");
        const info = gl?.getExtension("WEBGL_debug_renderer_info");
        return gl && info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : "no WebGL2";
      });
    }

    const canvas = viewer.locator("canvas").first();
    const box = (await canvas.boundingBox())!;
    const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
    await page.evaluate(() => {
      const w = window as unknown as { __frames: number; __counting: boolean };
      w.__frames = 0;
      w.__counting = true;
      const tick = () => { if (!w.__counting) return; w.__frames++; requestAnimationFrame(tick); };
      requestAnimationFrame(tick);
    });
    await page.mouse.move(cx - box.width * 0.3, cy);
    await page.mouse.down();
    const t0 = await page.evaluate(() => { (window as unknown as { __frames: number }).__frames = 0; return performance.now(); });
    const started = Date.now();
    let moves = 0;
    for (; Date.now() - started < orbitMs; moves++) {
      // Back and forth across the canvas, with a little vertical motion.
      const phase = (Date.now() - started) / 1000;
      await page.mouse.move(cx + box.width * 0.3 * Math.sin(phase * 2), cy + box.height * 0.15 * Math.sin(phase * 3));
    }
    const { frames, t1 } = await page.evaluate(() => {
      const w = window as unknown as { __frames: number; __counting: boolean };
      w.__counting = false;
      return { frames: w.__frames, t1: performance.now() };
    });
    await page.mouse.up();
    fps.push((frames * 1000) / (t1 - t0));
    movesPerSecond.push((moves * 1000) / (t1 - t0));
    await context.close();
  }
  const line = (name: string, values: number[], unit: string, digits: number) =>
    `${name}: median ${median(values).toFixed(digits)} ${unit} (runs: ${values.map((v) => v.toFixed(digits)).join(", ")})`;
  console.log(`scene: ${hubmapScene} (${scene.objects.length} organs), WebGL: ${renderer}`);
  console.log(line("opening #/scenes/{id} to the scene drawn", drawnMs, "ms", 0));
  console.log(line("  of which the script bundle's download", scriptMs, "ms", 0));
  console.log(line("  of which GET /v1/scenes/{id}/geometry", geometryMs, "ms", 0));
  console.log(line("  the geometry asked for at (after the page and its script have loaded and run)", geometryStartMs, "ms", 0));
  console.log(line("  from the geometry's last byte to the scene drawn (hulls decoded, meshes built, first frame)", afterGeometryMs, "ms", 0));
  console.log(line("frame rate while orbiting (requestAnimationFrame callbacks)", fps, "frames/s", 1));
  console.log(line("  mouse moves dispatched during the drag", movesPerSecond, "per s", 1));
});

// Playwright configuration of the web UI's browser tests (issue 11).
// Run by e2e/run.sh, which starts the real mirsplan-server serving the built UI
// and passes its URL in MIRSPLAN_WEB_URL. The browser is Debian's chromium
// (no browser download); its WebGL runs on SwiftShader.
import { defineConfig } from "@playwright/test";
import os from "node:os";
import path from "node:path";

const baseURL = process.env.MIRSPLAN_WEB_URL;
if (!baseURL) {
  throw new Error("MIRSPLAN_WEB_URL is not set: run the browser tests through clients/web/e2e/run.sh");
}

export const chromiumLaunch = {
  executablePath: process.env.MIRSPLAN_CHROMIUM ?? "/usr/bin/chromium",
  args: [
    "--no-sandbox",
    // WebGL2 on the CPU: ANGLE over SwiftShader, without a GPU.
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--ignore-gpu-blocklist",
    // A container's /dev/shm is 64 MB by default: shared memory in /tmp instead.
    "--disable-dev-shm-usage",
  ],
};

export default defineConfig({
  testDir: ".",
  testMatch: "*.spec.ts",
  // Test artefacts (traces, failure screenshots) stay out of the checkout.
  outputDir: process.env.MIRSPLAN_E2E_OUTPUT ?? path.join(os.tmpdir(), "mirsplan-e2e-results"),
  fullyParallel: true,
  // Two cores: one browser at a time keeps SwiftShader and the planner from starving each other.
  workers: Number(process.env.MIRSPLAN_E2E_WORKERS ?? 1),
  retries: 0,
  forbidOnly: true,
  timeout: 60_000,
  expect: { timeout: 15_000 },
  reporter: [["list"]],
  use: {
    baseURL,
    browserName: "chromium",
    headless: true,
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
    launchOptions: chromiumLaunch,
    trace: "retain-on-failure",
    screenshot: "only-on-failure",
  },
});

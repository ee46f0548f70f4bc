// Configuration of e2e/measure.sh: only the measurement (measure.pw.ts), one
// browser at a time, no retries. Not part of the browser tests.
import { defineConfig } from "@playwright/test";
import base from "./playwright.config";

export default defineConfig({
  ...base,
  testMatch: "measure.pw.ts",
  fullyParallel: false,
  workers: 1,
  timeout: 600_000,
});

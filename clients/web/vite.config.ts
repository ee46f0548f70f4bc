import { defineConfig } from "vitest/config";

declare const process: { env: Record<string, string | undefined> };

// The API server the dev server and `vite preview` forward /v1 to
// (the UI itself always calls relative /v1/... paths on its own origin).
const api = process.env.MIRSPLAN_API ?? "http://127.0.0.1:8080";
const proxy = { "/v1": { target: api, changeOrigin: false } };

export default defineConfig({
  base: "./",
  build: {
    outDir: "dist",
    assetsDir: "assets",
    chunkSizeWarningLimit: 1024,
  },
  server: { proxy },
  preview: { proxy },
  test: {
    include: ["src/**/*.test.ts"],
    environment: "node",
  },
});

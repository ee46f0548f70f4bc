// Upload the shipped example scene through the scene list's file input; the
// server stores it (the API lists it) and opening it draws its organs with
// the legend the scene defines.
import { test, expect, exampleScenePath, readJson } from "./fixtures";

test("the example scene uploaded through the file input is stored, listed and drawn", async ({ page, api }) => {
  const before = new Set((await api.scenes()).map((scene) => scene.id));
  const document = readJson(exampleScenePath);

  await page.goto("/#/");
  await expect(page.getByTestId("scene-list")).toBeVisible();
  await page.getByTestId("scene-upload").setInputFiles(exampleScenePath);

  // The server has one new scene: the example.
  let added: string[] = [];
  await expect(async () => {
    added = (await api.scenes()).map((scene) => scene.id).filter((id) => !before.has(id));
    expect(added).toHaveLength(1);
  }).toPass();
  const scene = await api.scene(added[0]);
  expect(scene.name).toBe(document.name);
  expect(scene.objects.map((o) => o.name)).toEqual(document.objects.map((o: { name: string }) => o.name));

  // It is in the UI's scene list, and a click on it opens it.
  await page.goto("/#/");
  const item = page.getByTestId("scene-item").and(page.locator(`[data-scene-id="${scene.id}"]`));
  await expect(item).toBeVisible();
  await expect(item).toContainText(scene.name);
  await item.click();
  await expect(page).toHaveURL(new RegExp(`#/scenes/${scene.id}$`));
  await expect(page.getByTestId("viewer")).toHaveAttribute("data-drawn", scene.id, { timeout: 30_000 });

  // The legend: one item per organ with its stiffness and threshold.
  const items = page.getByTestId("legend").getByTestId("legend-item");
  await expect(items).toHaveCount(scene.objects.length);
  for (const object of scene.objects) {
    const item = items.and(page.locator(`[data-object="${object.name}"]`));
    await expect(item).toContainText(object.name);
    await expect(item).toContainText(String(object.stiffness));
    // An organ without a threshold (max_penetration null) has none to show.
    if (object.max_penetration != null) await expect(item).toContainText(String(object.max_penetration));
    await expect(item.getByTestId("legend-toggle")).toBeChecked();
  }
});

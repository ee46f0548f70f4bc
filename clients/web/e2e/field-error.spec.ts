// A field the server refuses shows the 422's message beside that field: the
// same message the API gives for the same request body.
import { test, expect, exampleRequest, openScene, uploadRequest, setField } from "./fixtures";

for (const { pointer, value, body } of [
  { pointer: "/degree", value: "99", body: (r: Record<string, any>) => ({ ...r, degree: 99 }) },
  { pointer: "/steps", value: "0", body: (r: Record<string, any>) => ({ ...r, steps: 0 }) },
]) {
  test(`${pointer} = ${value} shows the server's 422 message at [data-error-for="${pointer}"]`, async ({ page, api, consoleGuard }) => {
    consoleGuard.allowHttpError(422, "/v1/plans");
    const scene = await api.uploadScene();
    const errors = await api.planErrors(body({ ...exampleRequest(), scene_id: scene.id }));
    expect(errors).toHaveLength(1);
    expect(errors[0].pointer).toBe(pointer);

    await openScene(page, scene.id);
    await uploadRequest(page);
    await setField(page, pointer, value);
    await page.getByTestId("plan-run").click();

    const message = page.locator(`[data-error-for="${pointer}"]`);
    await expect(message).toHaveText(errors[0].message);
    await expect(message).toBeVisible();
    // Only that field: no other field's error, nothing in the form-wide list, no plan stored.
    for (const other of await page.locator("[data-error-for]").all()) {
      if ((await other.getAttribute("data-error-for")) !== pointer) await expect(other).toHaveText(/^\s*$/);
    }
    const formErrors = page.getByTestId("form-errors");
    if ((await formErrors.count()) > 0) await expect(formErrors).toHaveText(/^\s*$/);
    expect(await api.plansOf(scene.id)).toHaveLength(0);

    // Corrected, the error goes away and the plan runs.
    await setField(page, pointer, String(exampleRequest()[pointer.slice(1)]));
    await page.getByTestId("plan-run").click();
    await expect(page.getByTestId("plan-status")).toHaveText(/^\s*succeeded\s*$/, { timeout: 60_000 });
    await expect(message).toHaveText(/^\s*$/);
  });
}

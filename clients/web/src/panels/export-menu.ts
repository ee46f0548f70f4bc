// The download menu of a finished plan: its result as a 3D Slicer markups
// file, an STL of the probe's swept volume or a CSV of the trace, fetched from
// GET /v1/plans/{id}/export (with the token, so not a plain link) and saved
// under the name the server gives it.

import { api } from "../lib/api";
import { download, h } from "../lib/dom";
import { byteSize, EXPORT_CHOICES } from "../lib/exports";

export function exportMenu(planId: string): HTMLElement {
  const status = h("p", { class: "muted export-status", dataset: { testid: "export-status" }, "aria-live": "polite" });
  const menu = h("details", { class: "export-menu", dataset: { testid: "export-menu" } }, h("summary", {}, "Export ▾"));
  const list = h("ul", { "aria-label": "Export formats" });
  for (const choice of EXPORT_CHOICES) {
    const button = h("button", { type: "button", dataset: { testid: `export-${choice.format}` }, title: choice.hint }, choice.label);
    button.addEventListener("click", async () => {
      button.disabled = true;
      status.classList.remove("bad");
      status.textContent = `Preparing ${choice.label}…`;
      try {
        const file = await api.exportPlan(planId, choice.format, `${planId}${choice.suffix}`);
        download(file.filename, file.blob);
        status.textContent = `Saved ${file.filename} (${byteSize(file.blob.size)})`;
        status.dataset.file = file.filename;
        menu.open = false;
      } catch (e) {
        status.classList.add("bad");
        status.textContent = (e as Error).message;
      } finally {
        button.disabled = false;
      }
    });
    list.append(h("li", {}, button));
  }
  menu.append(list);
  return h("div", { class: "export" }, menu, status);
}

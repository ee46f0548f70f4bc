// The organ legend over the view: name, stiffness and max_penetration per
// organ, with a visibility checkbox each.

import { rgbCss } from "../lib/colors";
import { clear, h, newId } from "../lib/dom";
import type { GeometryObject } from "../lib/types";
import type { Viewer } from "../view/viewer";

export class Legend {
  readonly el: HTMLElement;
  private list: HTMLUListElement;
  private toggle: HTMLButtonElement;

  constructor(private viewer: Viewer) {
    this.list = h("ul", { id: "legend-list" });
    this.toggle = h("button", { type: "button", class: "legend-head", "aria-expanded": "true", "aria-controls": "legend-list" }, "Organs");
    this.toggle.addEventListener("click", () => {
      const open = this.toggle.getAttribute("aria-expanded") !== "true";
      this.toggle.setAttribute("aria-expanded", String(open));
      this.list.hidden = !open;
    });
    this.el = h("div", { class: "legend", dataset: { testid: "legend" }, role: "group", "aria-label": "Organs" }, this.toggle, this.list);
    this.el.hidden = true;
  }

  set(objects: GeometryObject[]): void {
    clear(this.list);
    this.el.hidden = objects.length === 0;
    this.toggle.textContent = `Organs (${objects.length})`;
    for (const o of objects) {
      const id = newId("organ");
      const box = h("input", { type: "checkbox", id, checked: true, dataset: { testid: "legend-toggle" } });
      box.addEventListener("change", () => this.viewer.setOrganVisible(o.name, box.checked));
      const color = this.viewer.organColor(o.name);
      const limit = o.max_penetration === null || o.max_penetration === undefined ? "no limit" : `max ${o.max_penetration} mm`;
      this.list.append(
        h(
          "li",
          { dataset: { testid: "legend-item", object: o.name } },
          h(
            "label",
            { for: id },
            box,
            h("span", { class: "swatch", style: { background: color ? rgbCss(color) : "#888" }, "aria-hidden": "true" }),
            h("span", { class: "name" }, o.name),
            h("span", { class: "props" }, `stiffness ${o.stiffness} · ${limit}`),
          ),
        ),
      );
    }
  }
}

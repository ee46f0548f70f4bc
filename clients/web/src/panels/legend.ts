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
  private head: HTMLElement;

  constructor(private viewer: Viewer) {
    this.list = h("ul", { id: "legend-list" });
    this.toggle = h("button", { type: "button", class: "legend-head", "aria-expanded": "true", "aria-controls": "legend-list" }, "Organs");
    this.toggle.addEventListener("click", () => {
      const open = this.toggle.getAttribute("aria-expanded") !== "true";
      this.toggle.setAttribute("aria-expanded", String(open));
      this.list.hidden = !open;
      this.head.hidden = !open;
    });
    this.head = h("div", { class: "legend-cols", "aria-hidden": "true" }, h("span", { class: "cb" }), h("span", { class: "swatch-space" }), h("span", {}, "organ"), h("span", {}, "stiffness"), h("span", {}, "max mm"));
    this.el = h("div", { class: "legend", dataset: { testid: "legend" }, role: "group", "aria-label": "Organs: name, stiffness, max_penetration in mm" }, this.toggle, this.head, this.list);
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
      const limit = o.max_penetration === null || o.max_penetration === undefined ? "–" : String(o.max_penetration);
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
            h("span", { class: "k", title: "stiffness" }, String(o.stiffness)),
            h("span", { class: "lim", title: "max_penetration (mm)" }, limit),
          ),
        ),
      );
    }
  }
}

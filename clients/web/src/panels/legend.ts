// The organ legend, in the strip below the view (it never covers the scene):
// each organ's colour and name with a visibility checkbox, as a compact row
// of chips; one click ("Stiffness and limits") shows every organ's stiffness
// and max_penetration as columns. Screen readers hear the stiffness and the
// limit in each checkbox's label in both forms.

import { rgbCss } from "../lib/colors";
import { clear, h, newId } from "../lib/dom";
import type { GeometryObject } from "../lib/types";
import type { Viewer } from "../view/viewer";

const STORE_KEY = "mirsplan.legend";

export class Legend {
  readonly el: HTMLElement;
  private list: HTMLUListElement;
  private more: HTMLButtonElement;
  private title: HTMLElement;
  private head: HTMLElement;

  constructor(private viewer: Viewer) {
    this.list = h("ul", { id: "legend-list" });
    this.title = h("span", { class: "legend-title" }, "Organs");
    this.more = h("button", { type: "button", class: "legend-more small", "aria-expanded": "false", "aria-controls": "legend-list" }, "Stiffness and limits");
    this.more.addEventListener("click", () => this.setExpanded(this.more.getAttribute("aria-expanded") !== "true"));
    this.head = h("div", { class: "legend-cols", "aria-hidden": "true", hidden: true }, h("span", {}), h("span", {}), h("span", {}, "organ"), h("span", {}, "stiffness"), h("span", {}, "max mm"));
    this.el = h(
      "div",
      { class: "legend compact", dataset: { testid: "legend" }, role: "group", "aria-label": "Organs: visibility, name, stiffness, max_penetration in mm" },
      h("div", { class: "legend-bar" }, this.title, this.more),
      this.head,
      this.list,
    );
    this.el.hidden = true;
    this.setExpanded(storedExpanded());
  }

  private setExpanded(open: boolean): void {
    this.more.setAttribute("aria-expanded", String(open));
    this.more.textContent = open ? "Names only" : "Stiffness and limits";
    this.el.classList.toggle("compact", !open);
    this.head.hidden = !open;
    try {
      localStorage.setItem(STORE_KEY, open ? "open" : "compact");
    } catch {
      // storage may be off: the choice then lasts until the page is left
    }
  }

  set(objects: GeometryObject[]): void {
    clear(this.list);
    this.el.hidden = objects.length === 0;
    this.title.textContent = `Organs (${objects.length})`;
    for (const o of objects) {
      const id = newId("organ");
      const box = h("input", { type: "checkbox", id, checked: true, dataset: { testid: "legend-toggle" } });
      box.addEventListener("change", () => this.viewer.setOrganVisible(o.name, box.checked));
      const color = this.viewer.organColor(o.name);
      const hasLimit = o.max_penetration !== null && o.max_penetration !== undefined;
      const limit = hasLimit ? String(o.max_penetration) : "–";
      this.list.append(
        h(
          "li",
          { dataset: { testid: "legend-item", object: o.name }, title: `${o.name}: stiffness ${o.stiffness}, max_penetration ${hasLimit ? `${limit} mm` : "none"}` },
          h(
            "label",
            { for: id },
            box,
            h("span", { class: "swatch", style: { background: color ? rgbCss(color) : "#888" }, "aria-hidden": "true" }),
            h("span", { class: "name" }, o.name),
            h("span", { class: "k" }, h("span", { class: "sr-only" }, ", stiffness "), String(o.stiffness)),
            h("span", { class: "lim" }, h("span", { class: "sr-only" }, ", max penetration "), hasLimit ? limit : h("span", {}, h("span", { "aria-hidden": "true" }, "–"), h("span", { class: "sr-only" }, "none")), hasLimit ? h("span", { class: "sr-only" }, " mm") : null),
          ),
        ),
      );
    }
  }
}

function storedExpanded(): boolean {
  try {
    return localStorage.getItem(STORE_KEY) === "open";
  } catch {
    return false;
  }
}

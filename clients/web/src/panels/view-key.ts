// The key of what the view draws beyond the organs' hulls, in the strip below
// it beside the PD scale: the true surfaces' wireframe when shown, and the
// surface check's flag colours on the path with how many poses carry each.

import { rgbCss } from "../lib/colors";
import { h } from "../lib/dom";
import { FLAG_COLORS, FLAG_TEXT, type PoseFlag } from "../lib/fidelity";

export class ViewKey {
  readonly el: HTMLElement;
  private surfaces: HTMLElement;
  private flags: HTMLElement;

  constructor() {
    this.surfaces = h(
      "span",
      { class: "key-item", dataset: { testid: "surface-key" }, hidden: true },
      h("span", { class: "swatch wire", "aria-hidden": "true" }),
      "wireframe: true surface · filled: convex hulls",
    );
    this.flags = h("span", { class: "key-flags", dataset: { testid: "flag-key" }, hidden: true });
    this.el = h("div", { class: "view-key", role: "group", "aria-label": "Key of the view", hidden: true }, this.surfaces, this.flags);
  }

  setSurfaces(on: boolean): void {
    this.surfaces.hidden = !on;
    this.update();
  }

  /** The flagged poses drawn on the path (null: no check shown). */
  setFlags(counts: Record<PoseFlag, number> | null): void {
    this.flags.replaceChildren();
    this.flags.hidden = counts === null;
    if (counts) {
      this.flags.append(h("span", { class: "pd-label" }, "Surface check on the path (thicker):"));
      for (const flag of ["phantom", "missed"] as PoseFlag[]) {
        this.flags.append(
          h(
            "span",
            { class: "key-item", dataset: { flag, poses: String(counts[flag]) }, title: FLAG_TEXT[flag] },
            h("span", { class: "swatch", style: { background: rgbCss(FLAG_COLORS[flag]) }, "aria-hidden": "true" }),
            `${flag} ${counts[flag]} ${counts[flag] === 1 ? "pose" : "poses"}`,
          ),
        );
      }
    }
    this.update();
  }

  private update(): void {
    this.el.hidden = this.surfaces.hidden && this.flags.hidden;
  }
}

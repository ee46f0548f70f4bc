// Two plans side by side: their costs and per-organ tables (the view draws
// both curves, each in its column's colour).

import type { PlanWithRaw } from "../lib/api";
import { rgbCss, type Rgb } from "../lib/colors";
import { h } from "../lib/dom";
import { costList, organTable, type OrganInfo } from "./summary";

export const COMPARE_COLORS: Rgb[] = [
  [92, 184, 255],
  [255, 140, 220],
];

export interface CompareHost {
  open(id: string): void;
}

export class ComparePanel {
  readonly el: HTMLElement;
  private grid: HTMLElement;

  constructor(private host: CompareHost, private colors: (name: string) => Rgb | undefined) {
    this.grid = h("div", { class: "compare-grid" });
    this.el = h("section", { dataset: { testid: "compare-panel" }, "aria-labelledby": "compare-h" }, h("h2", { id: "compare-h" }, "Comparison"), this.grid);
  }

  show(plans: PlanWithRaw[], organs: OrganInfo[]): void {
    this.grid.replaceChildren();
    plans.forEach((p, i) => {
      const r = p.plan.result;
      const open = h("button", { type: "button", "aria-label": `Open plan ${p.plan.id}` }, "Open");
      open.addEventListener("click", () => this.host.open(p.plan.id));
      const req = p.plan.request as { optimizer?: { method?: string; seed?: number } };
      this.grid.append(
        h(
          "div",
          { class: "compare-column", dataset: { testid: "compare-column", planId: p.plan.id } },
          h("h3", { class: "row" }, h("span", { class: "swatch", style: { background: rgbCss(COMPARE_COLORS[i]) }, "aria-hidden": "true" }), i === 0 ? "Plan A" : "Plan B"),
          h("p", { class: "muted" }, `${p.plan.id.slice(0, 11)}… · ${p.plan.status} · ${req.optimizer?.method ?? ""} seed ${req.optimizer?.seed ?? ""}`),
          r ? costList(p, r) : h("p", { class: "empty-note" }, "No result."),
          r ? organTable(p, r, organs, this.colors) : null,
          open,
        ),
      );
    });
  }
}

// Two plans side by side: their costs and per-organ depths in one aligned
// grid (the view draws both curves, each in its column's colour).
//
// Layout: a label column (the cost names; each organ with its colour and
// limit) and one column per plan (its header, its costs, its organ table).
// The three blocks of every column share rows (CSS subgrid), and every line
// has a fixed height, so a plan's number sits beside the other plan's on the
// same line. Each plan column is complete on its own for assistive
// technology: its costs are a <dl> whose terms are visually hidden (the label
// column shows them once), its organ table has the organ name in each row
// header and the limit beside the status; the label column itself is
// aria-hidden.

import type { PlanWithRaw } from "../lib/api";
import { rgbCss, type Rgb } from "../lib/colors";
import { fmt, h } from "../lib/dom";
import type { PlanResult } from "../lib/types";
import { rawOf, type OrganInfo } from "./summary";

export const COMPARE_COLORS: Rgb[] = [
  [92, 184, 255],
  [255, 140, 220],
];

export interface CompareHost {
  open(id: string): void;
}

interface CostRow {
  label: string;
  /** The cell of one plan's result (null: the plan has no result). */
  cell(p: PlanWithRaw, r: PlanResult, i: number): Node;
}

export class ComparePanel {
  readonly el: HTMLElement;
  private grid: HTMLElement;

  constructor(private host: CompareHost, private colors: (name: string) => Rgb | undefined) {
    this.grid = h("div", { class: "compare-grid" });
    this.el = h(
      "section",
      { dataset: { testid: "compare-panel" }, "aria-labelledby": "compare-h" },
      h("h2", { id: "compare-h" }, "Comparison"),
      h("p", { class: "table-note" }, "Depths and limits in mm. Each plan's curve is drawn in the view in its colour."),
      this.grid,
    );
  }

  show(plans: PlanWithRaw[], organs: OrganInfo[]): void {
    const results = plans.map((p) => p.plan.result ?? null);
    const names = organs.length ? organs.map((o) => o.name) : [...new Set(results.flatMap((r) => (r ? Object.keys(r.max_penetration_by_object) : [])))];
    const limitOf = (name: string) => organs.find((o) => o.name === name)?.max_penetration ?? null;
    const costs = lowest(results.map((r) => r?.cost ?? null));
    const rows: CostRow[] = [
      {
        label: "Cost G",
        cell: (p, r, i) =>
          h(
            "span",
            {},
            h("span", { dataset: { testid: "result-cost", value: rawOf(p, r, "cost") } }, fmt(r.cost, 3)),
            costs === i ? h("span", { class: "lower", title: "the lower cost of the two" }, " lower") : null,
          ),
      },
      { label: "Initial cost", cell: (p, r) => h("span", { dataset: { testid: "result-initial-cost", value: rawOf(p, r, "initial_cost") } }, fmt(r.initial_cost, 3)) },
      {
        label: "Feasible",
        cell: (_p, r) =>
          h(
            "span",
            { dataset: { testid: "result-feasible", value: String(r.feasible) }, class: r.feasible ? "badge ok" : "badge bad", title: r.feasible ? "no organ over its limit" : "an organ is over its limit" },
            r.feasible ? "yes" : "no",
          ),
      },
    ];
    if (results.some((r) => r?.objective)) rows.push({ label: "Objective J", cell: (_p, r) => h("span", {}, r.objective ? fmt(r.objective.value, 3) : "–") });
    rows.push({
      label: "Evaluations",
      cell: (_p, r) => h("span", { title: `${r.evaluations} evaluations in ${r.elapsed_ms} ms` }, `${r.evaluations.toLocaleString("en")} · ${fmt(r.elapsed_ms / 1000, 2)} s${r.timed_out ? " (limit)" : ""}`),
    });

    // The label column (what each line is), seen once.
    const labelHead = h("div", { class: "cmp-head" });
    const labelCosts = h("div", { class: "cmp-costs" }, ...rows.map((row) => h("div", { class: "cmp-line" }, row.label)));
    const labelBody = h("tbody");
    for (const name of names) {
      const color = this.colors(name);
      const limit = limitOf(name);
      labelBody.append(
        h(
          "tr",
          {},
          h("td", { class: "cmp-organ", title: name }, h("span", { class: "swatch", style: { background: color ? rgbCss(color) : "#888" } }), h("span", { class: "cmp-name" }, name)),
          h("td", { class: "num" }, limit === null ? "none" : fmt(limit, 1)),
        ),
      );
    }
    const labelTable = h("table", { class: "cmp-table" }, h("thead", {}, h("tr", {}, h("th", {}, "Organ"), h("th", { class: "num" }, "Limit"))), labelBody);
    this.grid.replaceChildren(h("div", { class: "compare-labels", "aria-hidden": "true" }, labelHead, labelCosts, labelTable));

    plans.forEach((p, i) => {
      const r = results[i];
      const letter = i === 0 ? "A" : "B";
      const req = p.plan.request as { optimizer?: { method?: string; seed?: number } };
      const open = h("button", { type: "button", class: "small", "aria-label": `Open plan ${letter} (${p.plan.id})` }, "Open");
      open.addEventListener("click", () => this.host.open(p.plan.id));
      const method = `${req.optimizer?.method ?? "default optimiser"}${req.optimizer?.seed !== undefined ? ` · seed ${req.optimizer.seed}` : ""}`;
      const head = h(
        "div",
        { class: "cmp-head" },
        h("h3", { class: "cmp-line cmp-title" }, h("span", { class: "swatch", style: { background: rgbCss(COMPARE_COLORS[i]) }, "aria-hidden": "true" }), `Plan ${letter}`, open),
        h("div", { class: "cmp-line cmp-meta muted", title: method }, method),
        h("div", { class: "cmp-line cmp-meta muted", title: p.plan.id }, h("span", { class: `status-${p.plan.status}` }, p.plan.status), ` · ${p.plan.id.slice(0, 11)}…`),
      );
      let costs: HTMLElement;
      let table: HTMLElement;
      if (r) {
        costs = h("dl", { class: "cmp-costs" });
        for (const row of rows) costs.append(h("dt", { class: "sr-only" }, row.label), h("dd", { class: "cmp-line" }, row.cell(p, r, i)));
        table = this.organTable(p, r, letter, names, limitOf);
      } else {
        costs = h("div", { class: "cmp-costs" }, h("p", { class: "empty-note" }, p.plan.status === "failed" ? "The plan failed: no result." : "No result."));
        table = h("div");
      }
      this.grid.append(h("div", { class: "compare-column", dataset: { testid: "compare-column", planId: p.plan.id }, role: "group", "aria-label": `Plan ${letter}` }, head, costs, table));
    });
  }

  private organTable(p: PlanWithRaw, r: PlanResult, letter: string, names: string[], limitOf: (name: string) => number | null): HTMLElement {
    const depths = r.max_penetration_by_object;
    const body = h("tbody");
    for (const name of names) {
      const depth = depths[name] ?? 0;
      const limit = limitOf(name);
      const ok = limit === null || depth <= limit;
      body.append(
        h(
          "tr",
          { dataset: { testid: "organ-row", object: name } },
          h("th", { scope: "row", class: "cmp-key" }, h("span", { class: "sr-only" }, name)),
          h("td", { class: "num", dataset: { testid: "organ-depth", value: name in depths ? rawOf(p, depths, name) : "0" } }, fmt(depth, 2)),
          h(
            "td",
            { dataset: { testid: "organ-ok", value: String(ok) } },
            h("span", { class: ok ? "badge ok" : "badge bad" }, ok ? "ok" : "exceeded"),
            h(
              "span",
              { class: "sr-only", dataset: limit === null ? { testid: "organ-limit" } : { testid: "organ-limit", value: String(limit) } },
              limit === null ? " (no limit)" : ` (limit ${fmt(limit, 1)} mm)`,
            ),
          ),
        ),
      );
    }
    return h(
      "table",
      { class: "cmp-table", dataset: { testid: "organ-table" } },
      h("caption", { class: "sr-only" }, `Plan ${letter}: deepest penetration per organ against its limit (mm)`),
      h("thead", {}, h("tr", {}, h("th", { scope: "col", class: "cmp-key" }, h("span", { class: "sr-only" }, "Organ")), h("th", { scope: "col", class: "num" }, "Depth"), h("th", { scope: "col" }, "Status"))),
      body,
    );
  }
}

/** The index of the strictly lowest of the numbers (null when tied or missing). */
function lowest(xs: (number | null)[]): number | null {
  if (xs.length < 2 || xs.some((x) => x === null)) return null;
  const min = Math.min(...(xs as number[]));
  const at = xs.map((x, i) => (x === min ? i : -1)).filter((i) => i >= 0);
  return at.length === 1 ? at[0] : null;
}

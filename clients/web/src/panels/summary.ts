// The pieces a result and a comparison column share: the costs (with the
// API's numbers as written) and the per-organ table.

import type { PlanWithRaw } from "../lib/api";
import { rgbCss, type Rgb } from "../lib/colors";
import { fmt, h } from "../lib/dom";
import type { PlanResult } from "../lib/types";

export interface OrganInfo {
  name: string;
  stiffness: number;
  max_penetration: number | null;
}

/** The JSON text of result[key] as the server wrote it (falls back to JS's form). */
export function rawOf(p: PlanWithRaw, holder: object, key: string): string {
  return p.raw(holder, key) ?? String((holder as Record<string, unknown>)[key]);
}

export function costList(p: PlanWithRaw, r: PlanResult): HTMLElement {
  const dl = h("dl", { class: "kv" });
  const add = (label: string, value: Node | string) => dl.append(h("dt", {}, label), h("dd", {}, value));
  add("Cost G", h("span", { dataset: { testid: "result-cost", value: rawOf(p, r, "cost") } }, fmt(r.cost, 3)));
  add("Initial cost", h("span", { dataset: { testid: "result-initial-cost", value: rawOf(p, r, "initial_cost") } }, fmt(r.initial_cost, 3)));
  add(
    "Feasible",
    h("span", { dataset: { testid: "result-feasible", value: String(r.feasible) }, class: r.feasible ? "badge ok" : "badge bad" }, r.feasible ? "yes: no organ over its limit" : "no: an organ is over its limit"),
  );
  if (r.objective) add("Objective J", `${fmt(r.objective.value, 3)} (from ${fmt(r.objective.initial_value, 3)}; path ${fmt(r.objective.path_length, 1)} mm)`);
  add("Evaluations", `${r.evaluations.toLocaleString("en")} in ${fmt(r.elapsed_ms / 1000, 2)} s${r.timed_out ? " (time limit)" : ""}`);
  return dl;
}

export function organTable(p: PlanWithRaw, r: PlanResult, organs: OrganInfo[], colors: (name: string) => Rgb | undefined): HTMLTableElement {
  const body = h("tbody");
  const depths = r.max_penetration_by_object;
  const names = organs.length ? organs.map((o) => o.name) : Object.keys(depths);
  for (const name of names) {
    const o = organs.find((x) => x.name === name);
    const depth = depths[name] ?? 0;
    const limit = o ? o.max_penetration : null;
    const ok = limit === null || limit === undefined || depth <= limit;
    const color = colors(name);
    body.append(
      h(
        "tr",
        { dataset: { testid: "organ-row", object: name } },
        h("th", { scope: "row", title: name }, h("span", { class: "row" }, h("span", { class: "swatch", style: { background: color ? rgbCss(color) : "#888" }, "aria-hidden": "true" }), name)),
        h("td", { class: "num", dataset: { testid: "organ-depth", value: name in depths ? rawOf(p, depths, name) : "0" } }, fmt(depth, 2)),
        h("td", { class: "num", dataset: limit === null || limit === undefined ? { testid: "organ-limit" } : { testid: "organ-limit", value: String(limit) } }, limit === null || limit === undefined ? "none" : fmt(limit, 1)),
        h("td", { dataset: { testid: "organ-ok", value: String(ok) } }, h("span", { class: ok ? "badge ok" : "badge bad" }, ok ? "ok" : "exceeded")),
      ),
    );
  }
  return h(
    "table",
    { dataset: { testid: "organ-table" } },
    h("caption", { class: "table-note" }, "Deepest penetration per organ against its limit (mm)"),
    h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Organ"), h("th", { scope: "col", class: "num" }, "Depth"), h("th", { scope: "col", class: "num" }, "Limit"), h("th", { scope: "col" }, "Status"))),
    body,
  );
}

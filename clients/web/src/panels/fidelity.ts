// The result's surface check: "Check against surfaces" holds the plan's poses
// against the organs' true surfaces (POST /v1/scenes/{id}/fidelity with its
// plan_id), then shows the totals (pairs, phantom, missed, rate, the deepest
// model and true depths), a row per organ and the flagged stretches of u,
// and hands the per-pose flags to the view. A scene without sources (409)
// leaves the button disabled with the reason beside it.

import { api, ApiError } from "../lib/api";
import { rgbCss, type Rgb } from "../lib/colors";
import { fmt, h, newId } from "../lib/dom";
import { FLAG_COLORS, flagRuns, poseFlags, type PoseFlag } from "../lib/fidelity";
import type { FidelityCounts, FidelityReport, Plan } from "../lib/types";
import { NO_SOURCES_NOTE, type SourcesState } from "./surfaces";

export interface FidelityHost {
  sourcesState(sceneId: string): SourcesState;
  /** The server said the scene has no sources. */
  noSources(sceneId: string): void;
  /** The check's flags for the plan's poses (null: its poses are not the trace drawn). */
  checked(planId: string, report: FidelityReport, flags: (PoseFlag | null)[] | null): void;
  error(e: unknown): void;
  organColor(name: string): Rgb | undefined;
}

const pct = (rate: number) => `${fmt(100 * rate, 1)} %`;
const num = (testid: string, value: number, text: string) => h("span", { dataset: { testid, value: String(value) } }, text);

export class FidelityPanel {
  readonly el: HTMLElement;
  private button: HTMLButtonElement;
  private note: HTMLElement;
  private out: HTMLElement;
  private plan: Plan | null = null;

  constructor(private host: FidelityHost) {
    const noteId = newId("fidelity-note");
    this.note = h("p", { id: noteId, class: "muted tool-note", dataset: { testid: "fidelity-note" }, role: "status" });
    this.button = h(
      "button",
      { type: "button", dataset: { testid: "fidelity-check" }, "aria-describedby": noteId, title: "Hold this plan's poses against the organs' true surfaces" },
      "Check against surfaces",
    );
    this.button.addEventListener("click", () => void this.check());
    this.out = h("div", { dataset: { testid: "fidelity-summary" }, hidden: true, "aria-live": "polite" });
    this.el = h(
      "div",
      { class: "fidelity", dataset: { testid: "fidelity-panel" } },
      h("h3", {}, "Model against true surfaces"),
      h("div", { class: "row" }, this.button),
      this.note,
      this.out,
    );
  }

  /** A finished plan with a result: the check not run yet. */
  show(plan: Plan): void {
    this.plan = plan;
    this.out.hidden = true;
    this.out.replaceChildren();
    this.note.textContent = "";
    this.setNone(this.host.sourcesState(plan.scene_id) === "none");
  }

  private setNone(none: boolean): void {
    this.button.disabled = none;
    if (none) this.note.textContent = NO_SOURCES_NOTE;
  }

  private async check(): Promise<void> {
    const plan = this.plan;
    if (!plan) return;
    this.button.disabled = true;
    this.note.textContent = "Checking the poses against the true surfaces…";
    try {
      const report = await api.fidelity(plan.scene_id, { plan_id: plan.id });
      if (this.plan !== plan) return;
      this.note.textContent = "";
      const flags = poseFlags(report, plan.result?.trace.length ?? -1);
      this.render(report, flags);
      this.host.checked(plan.id, report, flags);
    } catch (e) {
      if (this.plan !== plan) return;
      this.note.textContent = "";
      if (e instanceof ApiError && e.status === 409) {
        this.host.noSources(plan.scene_id);
        this.setNone(true);
        return;
      }
      this.host.error(e);
    } finally {
      if (this.plan === plan && this.host.sourcesState(plan.scene_id) !== "none") this.button.disabled = false;
    }
  }

  private render(report: FidelityReport, flags: (PoseFlag | null)[] | null): void {
    const t = report.totals;
    const dl = h("dl", { class: "kv" });
    const add = (label: string, value: Node | string) => dl.append(h("dt", {}, label), h("dd", {}, value));
    const note = (text: string) => h("span", { class: "muted" }, text);
    add("Pairs", h("span", {}, num("fidelity-total-pairs", t.pairs, String(t.pairs)), note(` in contact by either (${report.poses} poses)`)));
    add("Phantom", h("span", {}, swatch("phantom"), num("fidelity-total-phantom", t.phantom, String(t.phantom)), note(" hulls: contact, probe clear")));
    add("Missed", h("span", {}, swatch("missed"), num("fidelity-total-missed", t.missed, String(t.missed)), note(" probe inside, hulls: clear")));
    add("Rate", h("span", {}, num("fidelity-total-rate", t.rate, pct(t.rate)), note(" of the pairs disagree")));
    add("Deepest", `model ${fmt(t.max_model_depth, 2)} mm · true ${fmt(t.max_true_depth, 2)} mm`);
    const parts: (Node | string)[] = [
      h("p", { class: "table-note" }, `A disagreement is one by at least ${report.threshold_mm} mm (distances to within ${report.tolerance_mm} mm).`),
      dl,
      this.table(report),
    ];
    if (report.without_source.length) parts.push(h("p", { class: "muted" }, `Not measured (no true surface): ${report.without_source.join(", ")}.`));
    parts.push(this.runs(report, flags));
    this.out.replaceChildren(...parts);
    this.out.hidden = false;
  }

  private table(report: FidelityReport): HTMLTableElement {
    const body = h("tbody");
    for (const o of report.by_object) {
      const color = this.host.organColor(o.name);
      const cells = o.source
        ? [cell("fidelity-pairs", o, "pairs"), cell("fidelity-phantom", o, "phantom"), cell("fidelity-missed", o, "missed"), h("td", { class: "num" }, num("fidelity-rate", o.rate, pct(o.rate)))]
        : [h("td", { colspan: "4", class: "muted" }, "no true surface")];
      body.append(
        h(
          "tr",
          { dataset: { testid: "fidelity-row", object: o.name, source: String(o.source) } },
          h("th", { scope: "row", title: `${o.name}: deepest model ${fmt(o.max_model_depth, 2)} mm, true ${fmt(o.max_true_depth, 2)} mm` }, h("span", { class: "row" }, h("span", { class: "swatch", style: { background: color ? rgbCss(color) : "#888" }, "aria-hidden": "true" }), o.name)),
          ...cells,
        ),
      );
    }
    return h(
      "table",
      { dataset: { testid: "fidelity-table" } },
      h("caption", { class: "table-note" }, "Per organ: pose pairs, phantom, missed, disagreement rate"),
      h("thead", {}, h("tr", {}, h("th", { scope: "col" }, "Organ"), h("th", { scope: "col", class: "num" }, "Pairs"), h("th", { scope: "col", class: "num" }, "Phantom"), h("th", { scope: "col", class: "num" }, "Missed"), h("th", { scope: "col", class: "num" }, "Rate"))),
      body,
    );
  }

  /** Where along the path the flagged poses are, in words (the view shows them in colour). */
  private runs(report: FidelityReport, flags: (PoseFlag | null)[] | null): HTMLElement {
    const el = h("p", { class: "readout", dataset: { testid: "fidelity-runs" } });
    if (!flags) {
      el.textContent = `The check measured ${report.trace.length} poses, the plan's trace has ${this.plan?.result?.trace.length ?? 0}: the path is not coloured.`;
      return el;
    }
    const us = report.trace.map((p, i) => p.u ?? i / Math.max(1, report.trace.length - 1));
    const runs = flagRuns(flags, us);
    el.dataset.flagged = String(runs.reduce((n, r) => n + r.poses, 0));
    if (!runs.length) {
      el.textContent = "No pose is flagged: along this path the hulls and the true surfaces agree.";
      return el;
    }
    const shown = runs.slice(0, 6).map((r) => `${r.flag} at u ${r.from === r.to ? fmt(r.from, 2) : `${fmt(r.from, 2)}–${fmt(r.to, 2)}`} (${r.poses} ${r.poses === 1 ? "pose" : "poses"})`);
    el.textContent = `Flagged on the path: ${shown.join("; ")}${runs.length > 6 ? `; and ${runs.length - 6} more stretches` : ""}.`;
    return el;
  }
}

function swatch(flag: PoseFlag): HTMLElement {
  return h("span", { class: "swatch flag", style: { background: rgbCss(FLAG_COLORS[flag]) }, "aria-hidden": "true" });
}

function cell(testid: string, o: FidelityCounts, key: "pairs" | "phantom" | "missed"): HTMLElement {
  return h("td", { class: "num", dataset: { testid, value: String(o[key]) } }, String(o[key]));
}

// The result of one plan: costs, feasibility, the per-organ table, the check
// against the true surfaces (the host's), the probe at a chosen u (slider,
// play), PD along u stacked by organ, download, re-plan from it.

import type { PlanWithRaw } from "../lib/api";
import { download, fmt, h } from "../lib/dom";
import { nearestSample, stackedPd } from "../lib/plotdata";
import type { PlanResult, Vec3 } from "../lib/types";
import { PdPlot } from "../view/plots";
import type { Viewer } from "../view/viewer";
import { exportMenu } from "./export-menu";
import { costList, organTable, type OrganInfo } from "./summary";

export interface ResultHost {
  replan(p: PlanWithRaw): void;
  /** The probe was drawn at the pose with this u (as the slider writes it) and tip. */
  probeAt(u: string, tip: Vec3): void;
  /** The surface check's section for this plan (shown below the organ table), or null. */
  surfaceCheck(p: PlanWithRaw): HTMLElement | null;
}

export class ResultPanel {
  readonly el: HTMLElement;
  private body: HTMLElement;
  private slider!: HTMLInputElement;
  private play!: HTMLButtonElement;
  private readout!: HTMLElement;
  private pdPlot: PdPlot | null = null;
  private timer: number | null = null;
  private current: { p: PlanWithRaw; r: PlanResult; probe: { shape: string; radius: number; sides: number }; entry: Vec3 } | null = null;

  constructor(private host: ResultHost, private viewer: Viewer) {
    this.body = h("div");
    this.el = h("section", { dataset: { testid: "result-panel" }, "aria-labelledby": "result-h" }, h("h2", { id: "result-h" }, "Result"), this.body);
  }

  destroy(): void {
    this.stopPlay();
    this.pdPlot?.destroy();
    this.pdPlot = null;
    this.current = null;
  }

  show(p: PlanWithRaw, organs: OrganInfo[]): void {
    this.destroy();
    this.body.replaceChildren();
    const plan = p.plan;
    const r = plan.result ?? null;
    this.body.append(
      h("p", { class: "muted" }, `Plan ${plan.id.slice(0, 11)}… · `, h("span", { class: `status-${plan.status}` }, plan.status), ` · ${new Date(plan.created_at).toLocaleString("en-GB")}`, plan.attempts > 1 ? ` · started ${plan.attempts} times (a server stopped under it)` : ""),
    );
    const dl = h("button", { type: "button", dataset: { testid: "download-result" }, disabled: !r }, "Download result JSON");
    dl.addEventListener("click", () => {
      if (!r) return;
      // The result exactly as the server wrote it.
      const text = p.source(r) ?? JSON.stringify(r);
      download(`${plan.id}.result.json`, new Blob([text + "\n"], { type: "application/json" }));
    });
    const replan = h("button", { type: "button", dataset: { testid: "replan-button" }, disabled: !r, title: "Run again from this plan's curve (warm start)" }, "Re-plan from this");
    replan.addEventListener("click", () => this.host.replan(p));
    if (!r) {
      this.body.append(h("p", { class: "empty-note" }, plan.status === "failed" ? `The plan failed: ${plan.error?.message ?? ""}` : "This plan has no result (it was cancelled before it started)."));
      this.body.append(h("div", { class: "row" }, dl, replan));
      return;
    }
    const req = plan.request as { entry_point: Vec3; probe?: { shape?: string; radius?: number; sides?: number } };
    this.current = {
      p,
      r,
      entry: req.entry_point,
      probe: { shape: req.probe?.shape ?? "prism", radius: req.probe?.radius ?? 2.5, sides: req.probe?.sides ?? 10 },
    };
    this.body.append(costList(p, r));
    this.body.append(h("h3", {}, "Organs"), organTable(p, r, organs, (n) => this.viewer.organColor(n)));
    const check = this.host.surfaceCheck(p);
    if (check) this.body.append(check);

    // The probe at u.
    this.slider = h("input", { id: "u-slider", type: "range", min: "0", max: "1", step: "any", value: "0", dataset: { testid: "u-slider" } });
    this.slider.addEventListener("input", () => {
      this.stopPlay();
      this.setU(Number(this.slider.value));
    });
    this.play = h("button", { type: "button", dataset: { testid: "u-play" }, "aria-label": "Play the probe along the path" }, "▶ Play");
    this.play.addEventListener("click", () => (this.timer === null ? this.startPlay() : this.stopPlay()));
    this.readout = h("div", { class: "readout", dataset: { testid: "probe-readout" }, "aria-live": "off" });
    this.body.append(
      h("h3", {}, "Probe along the path"),
      h("label", { for: "u-slider", class: "muted" }, "Pose u (0 = start, 1 = goal)"),
      h("div", { class: "slider-row" }, this.slider, this.play),
      this.readout,
    );

    const plotEl = h("div", { class: "plot", dataset: { testid: "pd-plot" }, role: "img", "aria-label": "Penetration depth along u, stacked by organ" });
    this.body.append(h("h3", {}, "PD along u, by organ"), plotEl);
    this.pdPlot = new PdPlot(plotEl);
    const stack = stackedPd(r.trace, organs.length ? organs : Object.keys(r.max_penetration_by_object).map((name) => ({ name, stiffness: 1 })));
    this.pdPlot.set(
      stack,
      stack.names.map((name) => this.viewer.organColor(name) ?? [136, 136, 136]),
    );
    if (stack.names.length === 0) plotEl.append(h("p", { class: "muted" }, "No pose penetrates any organ."));

    this.body.append(h("div", { class: "row", style: { marginTop: "10px" } }, dl, replan), exportMenu(plan.id));
    this.setU(0);
  }

  /** Draws the probe at the pose nearest to u. */
  setU(u: number): void {
    const c = this.current;
    if (!c) return;
    const i = nearestSample(c.r.trace, u);
    if (i < 0) return;
    const s = c.r.trace[i];
    const su = typeof s.u === "number" ? s.u : i / Math.max(1, c.r.trace.length - 1);
    this.slider.value = String(su);
    this.viewer.setProbe({ entry: c.entry, tip: s.tip, ...c.probe });
    // The slider, the readout and the view's data-probe-u all hold the pose's
    // u as the slider writes it (the browser keeps 15 significant digits).
    const shownU = this.slider.value;
    this.readout.dataset.u = shownU;
    this.readout.dataset.tip = s.tip.join(",");
    const organs = Object.entries(s.pd_by_object)
      .map(([k, v]) => `${k} ${fmt(v, 2)} mm`)
      .join(", ");
    this.readout.textContent = `u ${fmt(su, 3)} · tip (${s.tip.map((x) => fmt(x, 1)).join(", ")}) · PD ${fmt(s.pd, 3)}${organs ? ` · ${organs}` : " · no contact"}`;
    this.pdPlot?.setMarker(su);
    this.host.probeAt(shownU, s.tip);
  }

  private startPlay(): void {
    const c = this.current;
    if (!c) return;
    let u = Number(this.slider.value);
    if (u >= 1) u = 0;
    const t0 = performance.now() - u * 5000;
    this.play.textContent = "❚❚ Pause";
    this.play.setAttribute("aria-label", "Pause the probe");
    const step = () => {
      const t = Math.min(1, (performance.now() - t0) / 5000);
      this.setU(t);
      if (t >= 1) this.stopPlay();
      else this.timer = requestAnimationFrame(step);
    };
    this.timer = requestAnimationFrame(step);
  }

  private stopPlay(): void {
    if (this.timer !== null) cancelAnimationFrame(this.timer);
    this.timer = null;
    if (this.play) {
      this.play.textContent = "▶ Play";
      this.play.setAttribute("aria-label", "Play the probe along the path");
    }
  }
}

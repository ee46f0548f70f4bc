// Run: start the plan, follow its progress (SSE read with fetch), the live
// convergence plot, cancel.

import { api, ApiError, followPlanEvents } from "../lib/api";
import { fmt, h } from "../lib/dom";
import { convergenceSeries, LiveConvergence } from "../lib/plotdata";
import type { EndEvent, Plan, PlanStatus, ProgressEvent } from "../lib/types";
import { ConvergencePlot } from "../view/plots";

export interface RunHost {
  run(): void;
  /** The followed plan ended (or was already over): load its result. */
  ended(id: string): void;
  error(e: unknown): void;
}

export class RunPanel {
  readonly el: HTMLElement;
  private runBtn: HTMLButtonElement;
  private cancelBtn: HTMLButtonElement;
  private progress: HTMLProgressElement;
  private status: HTMLElement;
  private detail: HTMLElement;
  private plot: ConvergencePlot;
  private plotEl: HTMLElement;
  private plotNote: HTMLElement;
  private following: { id: string; abort: AbortController } | null = null;
  private live = new LiveConvergence();
  private budget = 5000;

  constructor(private host: RunHost) {
    this.runBtn = h("button", { type: "button", class: "primary", dataset: { testid: "plan-run" } }, "Run plan");
    this.runBtn.addEventListener("click", () => this.host.run());
    this.cancelBtn = h("button", { type: "button", dataset: { testid: "plan-cancel" }, disabled: true }, "Cancel");
    this.cancelBtn.addEventListener("click", () => void this.cancel());
    this.progress = h("progress", { id: "plan-progress", dataset: { testid: "plan-progress" }, max: 1, value: 0 });
    this.status = h("span", { dataset: { testid: "plan-status" }, "aria-live": "polite" }, "");
    this.detail = h("span", { class: "muted" });
    const plotEl = h("div", { class: "plot", dataset: { testid: "convergence-plot" }, role: "img", "aria-label": "Best cost against evaluations" });
    this.plot = new ConvergencePlot(plotEl);
    this.plotEl = plotEl;
    this.plotNote = h("p", { class: "empty-note" }, "The best cost against evaluations appears here while a plan runs.");
    this.el = h(
      "section",
      { class: "block", "aria-labelledby": "run-h" },
      h("h2", { id: "run-h" }, "Run"),
      h("div", { class: "row" }, this.runBtn, this.cancelBtn, h("span", {}, "Status: ", this.status)),
      h("label", { for: "plan-progress", class: "muted" }, "Evaluations against the budget"),
      this.progress,
      h("div", {}, this.detail),
      this.plotNote,
      plotEl,
    );
  }

  setRunEnabled(on: boolean): void {
    this.runBtn.disabled = !on;
  }

  private setStatus(s: PlanStatus | "", text?: string): void {
    this.status.textContent = s;
    this.status.className = s ? `status-${s}` : "";
    this.cancelBtn.disabled = !(s === "queued" || s === "running");
    if (text !== undefined) this.detail.textContent = text;
  }

  /** Nothing followed, nothing shown. */
  reset(): void {
    this.stop();
    this.live = new LiveConvergence();
    this.progress.value = 0;
    this.progress.max = 1;
    this.setStatus("", "");
    this.budget = 1;
    this.drawPlot([], []);
  }

  get followedId(): string | null {
    return this.following?.id ?? null;
  }

  private stop(): void {
    this.following?.abort.abort();
    this.following = null;
  }

  /** Shows a plan: finished ones at once, unfinished ones followed live until they end. */
  show(plan: Plan): void {
    const budget = Number((plan.request.optimizer as { max_evaluations?: number } | undefined)?.max_evaluations ?? 5000);
    this.budget = budget > 0 ? budget : 1;
    this.progress.max = this.budget;
    if (plan.status === "queued" || plan.status === "running") {
      if (this.following?.id === plan.id) return;
      this.stop();
      this.live = new LiveConvergence();
      this.onProgress({ ...plan.progress, status: plan.status });
      this.follow(plan.id);
      return;
    }
    this.stop();
    this.finished(plan);
  }

  private finished(plan: Plan): void {
    const r = plan.result;
    const evals = r?.evaluations ?? plan.progress.evaluations;
    // value = the evaluations spent, max = the budget (a search may stop early).
    this.progress.value = Math.min(this.progress.max, evals);
    this.progress.dataset.evaluations = String(evals);
    const why = plan.status === "failed" ? ` · ${plan.error?.reason ?? "failed"}: ${plan.error?.message ?? ""}` : r?.timed_out ? " · time limit reached" : "";
    this.setStatus(plan.status, `${evals.toLocaleString("en")} evaluations of ${this.budget.toLocaleString("en")}${r ? ` · ${fmt(r.elapsed_ms / 1000, 2)} s` : ""}${why}`);
    if (r) {
      const [x, y] = convergenceSeries(r.convergence);
      this.drawPlot(x, y);
    } else this.drawPlot([], []);
  }

  private drawPlot(x: number[], y: number[]): void {
    const empty = x.length === 0;
    this.plotEl.hidden = empty;
    this.plotNote.hidden = !empty;
    this.plot.set(x, y, this.budget);
  }

  private onProgress(p: ProgressEvent): void {
    this.progress.value = Math.min(this.progress.max, p.evaluations);
    this.progress.dataset.evaluations = String(p.evaluations);
    this.setStatus(p.status, `${p.evaluations.toLocaleString("en")} of ${this.budget.toLocaleString("en")} evaluations · best ${fmt(p.best_cost, 3)} · ${fmt(p.elapsed_ms / 1000, 1)} s`);
    if (this.live.add(p.evaluations, p.best_cost)) {
      const [x, y] = this.live.series();
      this.drawPlot(x, y);
    }
  }

  private follow(id: string): void {
    const abort = new AbortController();
    this.following = { id, abort };
    let ended = false;
    const onEvent = (ev: { event: string; data: string }) => {
      if (abort.signal.aborted) return;
      if (ev.event === "progress") this.onProgress(JSON.parse(ev.data) as ProgressEvent);
      else if (ev.event === "end") {
        ended = true;
        const end = JSON.parse(ev.data) as EndEvent;
        this.setStatus(end.status);
        this.following = null;
        this.host.ended(end.id);
      }
    };
    followPlanEvents(id, onEvent, abort.signal)
      .catch((e: unknown) => {
        if (abort.signal.aborted) return;
        // The stream could not be read (e.g. 503 busy): poll instead.
        if (!(e instanceof ApiError) || e.status === 503 || e.status === 0) return this.poll(id, abort);
        this.host.error(e);
      })
      .finally(() => {
        if (!ended && !abort.signal.aborted && this.following?.id === id) void this.poll(id, abort);
      });
  }

  private async poll(id: string, abort: AbortController): Promise<void> {
    while (!abort.signal.aborted) {
      try {
        const { plan } = await api.getPlan(id);
        if (abort.signal.aborted) return;
        if (plan.status !== "queued" && plan.status !== "running") {
          this.following = null;
          this.setStatus(plan.status);
          this.host.ended(id);
          return;
        }
        this.onProgress({ ...plan.progress, status: plan.status });
      } catch (e) {
        this.host.error(e);
        return;
      }
      await new Promise((r) => setTimeout(r, 400));
    }
  }

  /** DELETE /v1/plans/{id} while it is queued or running: it ends cancelled, keeping its best so far. */
  private async cancel(): Promise<void> {
    const id = this.following?.id;
    if (!id) return;
    this.cancelBtn.disabled = true;
    try {
      await api.cancelPlan(id);
      this.detail.textContent = "Cancelling…";
    } catch (e) {
      this.host.error(e);
    }
  }

  /** The evaluations so far of the shown plan, as the bar says. */
  get budgetOfShown(): number {
    return this.budget;
  }
}

// Ports: rank trocar positions on the abdominal wall for the set-up's goal
// (POST /v1/port-searches), follow the search, show its candidates as a heat
// map on the wall and list the best ports, each of which opens its plan.

import { api, ApiError, followPlanEvents } from "../lib/api";
import { pdColor, rgbCss } from "../lib/colors";
import { fmt, h } from "../lib/dom";
import { heatMap, rejectionText, type HeatMap, type PortOptions } from "../lib/ports";
import { parseStl, type Surface } from "../lib/stl";
import type { EndEvent, PlanStatus, PortSearch, PortSearchProgress, RankedPort, Vec3 } from "../lib/types";

export interface PortsHost {
  /** The request body for these options, from the set-up and the open scene; null when no scene is open. */
  request(surface: Surface, options: PortOptions): Record<string, unknown> | null;
  /** The set-up's entry point: the centre of the region searched. */
  entryPoint(): Vec3 | null;
  showMap(map: HeatMap | null): void;
  /** Runs the port's plan_request as a plan and opens it. */
  openPlan(port: RankedPort): void;
  error(e: unknown): void;
}

const COLLECTION = "/v1/port-searches";

export class PortsPanel {
  readonly el: HTMLElement;
  private file: HTMLInputElement;
  private fileInfo: HTMLElement;
  private inputs: Record<"spacing" | "radius" | "max_angle" | "top", HTMLInputElement>;
  private whole: HTMLInputElement;
  private findBtn: HTMLButtonElement;
  private cancelBtn: HTMLButtonElement;
  private mapBtn: HTMLButtonElement;
  private status: HTMLElement;
  private progress: HTMLProgressElement;
  private detail: HTMLElement;
  private errors: HTMLUListElement;
  private list: HTMLOListElement;
  private key: HTMLElement;
  private surface: Surface | null = null;
  private following: { id: string; abort: AbortController } | null = null;
  private map: HeatMap | null = null;
  private mapShown = true;
  /** Bumped by reset(): an answer that arrives for an older search is dropped. */
  private generation = 0;

  constructor(private host: PortsHost) {
    this.file = h("input", { type: "file", accept: ".stl,model/stl", id: "ports-surface", dataset: { testid: "ports-surface" } });
    this.file.addEventListener("change", () => void this.readSurface());
    this.fileInfo = h("span", { class: "muted", dataset: { testid: "ports-surface-info" } }, "No surface yet: the skin or the abdominal wall, as STL in the scene's frame.");
    const num = (id: string, value: string, step: string) => h("input", { type: "number", id, value, step, dataset: { testid: id } });
    this.inputs = {
      spacing: num("ports-spacing", "10", "any"),
      radius: num("ports-radius", "150", "any"),
      max_angle: num("ports-max-angle", "60", "any"),
      top: num("ports-top", "5", "1"),
    };
    this.whole = h("input", { type: "checkbox", id: "ports-whole", dataset: { testid: "ports-whole" } });
    this.whole.addEventListener("change", () => (this.inputs.radius.disabled = this.whole.checked));
    const field = (label: string, input: HTMLInputElement) => h("div", { class: "f" }, h("label", { for: input.id }, label), input);
    this.findBtn = h("button", { type: "button", class: "primary", dataset: { testid: "ports-find" }, disabled: true }, "Find ports");
    this.findBtn.addEventListener("click", () => void this.find());
    this.cancelBtn = h("button", { type: "button", dataset: { testid: "ports-cancel" }, disabled: true }, "Cancel");
    this.cancelBtn.addEventListener("click", () => void this.cancel());
    this.mapBtn = h("button", { type: "button", dataset: { testid: "ports-toggle-map" }, "aria-pressed": "true", disabled: true }, "Hide on the wall");
    this.mapBtn.addEventListener("click", () => this.toggleMap());
    this.status = h("span", { dataset: { testid: "ports-status" }, "aria-live": "polite" }, "");
    this.progress = h("progress", { id: "ports-progress", dataset: { testid: "ports-progress" }, max: 1, value: 0 });
    this.detail = h("p", { class: "muted", dataset: { testid: "ports-detail" } });
    this.errors = h("ul", { class: "form-errors", dataset: { testid: "ports-errors" } });
    this.list = h("ol", { class: "ports-list", dataset: { testid: "ports-list" } });
    this.key = h("p", { class: "muted", dataset: { testid: "ports-key" } });
    this.el = h(
      "section",
      { class: "block", "aria-labelledby": "ports-h" },
      h("h2", { id: "ports-h" }, "Ports"),
      h("p", { class: "muted" }, "Where should the trocar go? Every candidate on the wall gets a plan to the set-up's goal, with its settings; the best are ranked."),
      h("label", { for: "ports-surface" }, "Wall surface (STL)"),
      this.file,
      this.fileInfo,
      h("div", { class: "grid2" }, field("Spacing (mm)", this.inputs.spacing), field("Radius around the entry point (mm)", this.inputs.radius), field("Max angle (°)", this.inputs.max_angle), field("Ports ranked", this.inputs.top)),
      h("label", { class: "row" }, this.whole, "The whole surface (no radius)"),
      h("div", { class: "row" }, this.findBtn, this.cancelBtn, h("span", {}, "Status: ", this.status)),
      h("label", { for: "ports-progress", class: "muted" }, "Candidates settled"),
      this.progress,
      this.detail,
      this.errors,
      this.list,
      this.key,
      h("div", { class: "row" }, this.mapBtn),
    );
  }

  /** A new scene: nothing followed, nothing shown (the surface file stays chosen). */
  reset(): void {
    this.generation++;
    this.stop();
    this.setStatus("");
    this.progress.value = 0;
    this.progress.max = 1;
    this.detail.textContent = "";
    this.errors.replaceChildren();
    this.list.replaceChildren();
    this.key.replaceChildren();
    this.setMap(null);
  }

  private stop(): void {
    this.following?.abort.abort();
    this.following = null;
  }

  private setStatus(s: PlanStatus | ""): void {
    this.status.textContent = s;
    this.status.className = s ? `status-${s}` : "";
    this.cancelBtn.disabled = !(s === "queued" || s === "running");
    this.findBtn.disabled = this.surface === null || s === "queued" || s === "running";
  }

  private async readSurface(): Promise<void> {
    const f = this.file.files?.[0];
    this.surface = null;
    if (f) {
      try {
        this.surface = parseStl(new Uint8Array(await f.arrayBuffer()));
        this.fileInfo.textContent = `${f.name}: ${this.surface.triangles.length.toLocaleString("en")} triangles, ${this.surface.vertices.length.toLocaleString("en")} vertices`;
      } catch (e) {
        this.fileInfo.textContent = `${f.name}: ${(e as Error).message}`;
      }
    }
    this.setStatus(this.status.textContent as PlanStatus | "");
  }

  private options(): PortOptions {
    const n = (i: HTMLInputElement) => (i.value.trim() === "" ? NaN : Number(i.value));
    return {
      spacing: n(this.inputs.spacing),
      near: this.whole.checked ? null : this.host.entryPoint(),
      radius: n(this.inputs.radius),
      max_angle: n(this.inputs.max_angle),
      top: n(this.inputs.top),
    };
  }

  private async find(): Promise<void> {
    if (!this.surface) return;
    const options = this.options();
    if (!this.whole.checked && options.near === null) {
      this.host.error(new Error("Set the entry point in the set-up first: the search covers the wall within the radius around it (or tick \"The whole surface\")."));
      return;
    }
    const body = this.host.request(this.surface, options);
    if (!body) return;
    this.reset();
    const generation = this.generation;
    this.findBtn.disabled = true;
    try {
      const search = await api.createPortSearch(body);
      if (generation !== this.generation) return; // another scene meanwhile
      this.show(search);
    } catch (e) {
      if (generation !== this.generation) return;
      this.setStatus("");
      if (e instanceof ApiError && e.status === 422)
        for (const fe of e.fieldErrors) this.errors.append(h("li", {}, `${fe.pointer || "request"}: ${fe.message}`));
      this.host.error(e);
    }
  }

  private show(search: PortSearch): void {
    if (search.status === "queued" || search.status === "running") {
      this.onProgress({ ...search.progress, status: search.status });
      this.follow(search.id);
      return;
    }
    this.finished(search);
  }

  private onProgress(p: PortSearchProgress & { status: PlanStatus }): void {
    this.setStatus(p.status);
    this.progress.max = Math.max(1, p.candidates_total);
    this.progress.value = p.candidates_done;
    this.detail.textContent =
      p.candidates_total > 0
        ? `${p.candidates_done} of ${p.candidates_total} candidates · best cost ${fmt(p.best_cost, 3)}${p.best_cost !== null && !p.best_feasible ? " (infeasible)" : ""} · ${fmt(p.elapsed_ms / 1000, 1)} s`
        : "Waiting for a worker…";
  }

  private follow(id: string): void {
    const abort = new AbortController();
    this.following = { id, abort };
    // The end, or a stream that broke off: read the search, and until it has
    // ended poll it (every 0.4 s, then slower), as the run panel does.
    const ended = async () => {
      for (let delay = 400; !abort.signal.aborted; delay = Math.min(3000, delay * 1.5)) {
        try {
          const search = await api.getPortSearch(id);
          if (abort.signal.aborted) return;
          if (search.status !== "queued" && search.status !== "running") {
            this.following = null;
            this.finished(search);
            return;
          }
          this.onProgress({ ...search.progress, status: search.status });
        } catch (e) {
          if (!abort.signal.aborted) this.host.error(e);
          return;
        }
        await new Promise((r) => setTimeout(r, delay));
      }
    };
    let over = false;
    followPlanEvents(
      id,
      (ev) => {
        if (abort.signal.aborted) return;
        if (ev.event === "progress") this.onProgress(JSON.parse(ev.data) as PortSearchProgress & { status: PlanStatus });
        else if (ev.event === "end") {
          over = true;
          this.setStatus((JSON.parse(ev.data) as EndEvent).status);
          void ended();
        }
      },
      abort.signal,
      COLLECTION,
    )
      .catch((e: unknown) => {
        // A stream refused (503 busy) or cut is not the search's end: poll instead.
        if (!abort.signal.aborted && e instanceof ApiError && e.status !== 503 && e.status !== 0) this.host.error(e);
      })
      .finally(() => {
        if (!over && !abort.signal.aborted) void ended();
      });
  }

  private finished(search: PortSearch): void {
    this.setStatus(search.status);
    const r = search.result;
    this.progress.max = Math.max(1, search.progress.candidates_total);
    this.progress.value = search.progress.candidates_done;
    if (!r) {
      this.detail.textContent = search.error ? `${search.error.reason}: ${search.error.message}` : "No candidate was planned.";
      return;
    }
    const c = r.counts;
    this.detail.textContent =
      `${c.candidates} candidates: ${c.planned} planned, ${c.pruned} pruned, ${rejectionText(c)}` +
      `${c.cancelled ? `, ${c.cancelled} not reached` : ""} · ${fmt(r.elapsed_ms / 1000, 2)} s` +
      (search.error ? ` · ${search.error.reason}: ${search.error.message}` : "");
    this.list.replaceChildren(
      ...r.ports.map((p) => {
        const open = h("button", { type: "button", dataset: { testid: `ports-open-${p.rank}` } }, "Open plan");
        open.addEventListener("click", () => this.host.openPlan(p));
        return h(
          "li",
          { dataset: { testid: "ports-item" } },
          h("span", {}, `cost ${fmt(p.cost, 3)} · ${p.feasible ? "feasible" : "infeasible"}${p.angle !== undefined ? ` · ${fmt(p.angle, 0)}°` : ""} · at (${p.entry_point.map((x) => fmt(x, 1)).join(", ")})`),
          " ",
          open,
        );
      }),
    );
    const map = heatMap(r);
    this.key.replaceChildren(
      "On the wall, each candidate: its plan's cost from 0 ",
      h("span", { class: "badge", style: { background: rgbCss(pdColor(0, 1)), color: "#000" } }, "blue"),
      ` to ${fmt(map.costMax, 2)} `,
      h("span", { class: "badge", style: { background: rgbCss(pdColor(1, 1)), color: "#fff" } }, "red"),
      " (smaller when infeasible); dark grey when pruned or not reached, light grey when rejected; white rings: the ports ranked.",
    );
    this.setMap(map);
  }

  private setMap(map: HeatMap | null): void {
    this.map = map;
    this.mapBtn.disabled = map === null;
    this.host.showMap(map && this.mapShown ? map : null);
  }

  private toggleMap(): void {
    this.mapShown = !this.mapShown;
    this.mapBtn.setAttribute("aria-pressed", String(this.mapShown));
    this.mapBtn.textContent = this.mapShown ? "Hide on the wall" : "Show on the wall";
    this.host.showMap(this.mapShown ? this.map : null);
  }

  private async cancel(): Promise<void> {
    const id = this.following?.id;
    if (!id) return;
    this.cancelBtn.disabled = true;
    try {
      await api.cancelPortSearch(id);
      this.detail.textContent = "Cancelling: the ports planned so far are kept…";
    } catch (e) {
      this.host.error(e);
    }
  }
}

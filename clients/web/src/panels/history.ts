// The plans of the open scene (GET /v1/plans?scene_id=&status=), newest
// first: open one, tick two to compare.

import { api } from "../lib/api";
import { clear, fmt, h, newId } from "../lib/dom";
import type { Plan, PlanStatus } from "../lib/types";

export interface HistoryHost {
  open(id: string): void;
  compare(a: string, b: string): void;
  error(e: unknown): void;
}

export class HistoryPanel {
  readonly el: HTMLElement;
  private list: HTMLUListElement;
  private compareBtn: HTMLButtonElement;
  private more: HTMLButtonElement;
  private filter: HTMLSelectElement;
  private sceneId: string | null = null;
  private checked: string[] = [];
  private nextToken: string | null = null;
  private currentId: string | null = null;
  private seq = 0;

  constructor(private host: HistoryHost) {
    this.list = h("ul", { class: "list", dataset: { testid: "plan-list" }, "aria-label": "Plans of this scene" });
    this.compareBtn = h("button", { type: "button", dataset: { testid: "compare-button" }, disabled: true }, "Compare the two ticked");
    this.compareBtn.addEventListener("click", () => {
      if (this.checked.length === 2) this.host.compare(this.checked[0], this.checked[1]);
    });
    const fid = newId("status-filter");
    this.filter = h("select", { id: fid });
    for (const s of ["", "succeeded", "running", "queued", "cancelled", "failed"]) this.filter.append(h("option", { value: s }, s || "any status"));
    this.filter.addEventListener("change", () => void this.refresh());
    this.more = h("button", { type: "button", hidden: true }, "More");
    this.more.addEventListener("click", () => void this.load(true));
    const refresh = h("button", { type: "button", "aria-label": "Refresh the plan list" }, "Refresh");
    refresh.addEventListener("click", () => void this.refresh());
    this.el = h(
      "section",
      { class: "block", "aria-labelledby": "history-h" },
      h("h2", { id: "history-h" }, "Plans of this scene"),
      h("div", { class: "row" }, h("label", { for: fid }, "Show"), this.filter, refresh, this.compareBtn),
      this.list,
      this.more,
    );
  }

  setScene(id: string | null): void {
    if (id !== this.sceneId) this.checked = [];
    this.sceneId = id;
    void this.refresh();
  }

  setCurrent(id: string | null): void {
    this.currentId = id;
    for (const li of this.list.querySelectorAll<HTMLElement>("li[data-plan-id]")) li.classList.toggle("current", li.dataset.planId === id);
  }

  async refresh(): Promise<void> {
    this.nextToken = null;
    await this.load(false);
  }

  private async load(more: boolean): Promise<void> {
    if (!this.sceneId) {
      clear(this.list);
      this.list.append(h("li", { class: "empty-note" }, "Open a scene to see its plans."));
      this.more.hidden = true;
      return;
    }
    const seq = ++this.seq;
    try {
      const page = await api.listPlans(this.sceneId, this.filter.value as PlanStatus | "", more ? this.nextToken ?? undefined : undefined);
      if (seq !== this.seq) return; // a later refresh answers instead
      if (!more) clear(this.list);
      this.nextToken = page.next_page_token;
      this.more.hidden = !this.nextToken;
      if (!more && page.items.length === 0) this.list.append(h("li", { class: "empty-note" }, "No plans yet."));
      for (const p of page.items) this.list.append(this.item(p));
      this.syncCompare();
    } catch (e) {
      this.host.error(e);
    }
  }

  private item(p: Plan): HTMLElement {
    const cid = newId("cmp");
    const box = h("input", { type: "checkbox", id: cid, dataset: { testid: "plan-compare" }, checked: this.checked.includes(p.id) });
    box.addEventListener("click", (e) => e.stopPropagation());
    box.addEventListener("change", () => {
      this.checked = this.checked.filter((x) => x !== p.id);
      if (box.checked) this.checked.push(p.id);
      while (this.checked.length > 2) {
        const drop = this.checked.shift()!;
        const other = this.list.querySelector<HTMLInputElement>(`li[data-plan-id="${drop}"] input[type=checkbox]`);
        if (other) other.checked = false;
      }
      this.syncCompare();
    });
    const req = p.request as { optimizer?: { method?: string; max_evaluations?: number; initial?: unknown } };
    const warm = req.optimizer?.initial && typeof req.optimizer.initial === "object" ? " · warm" : "";
    const when = new Date(p.created_at).toLocaleTimeString("en-GB");
    const open = h(
      "button",
      { type: "button", class: "open two-line", title: p.id },
      h("span", { class: "item-name" }, h("span", { class: `status-${p.status}` }, p.status), ` · ${req.optimizer?.method ?? "default optimiser"}${warm}`),
      h("span", { class: "item-meta muted" }, `${when} · best cost ${fmt(p.progress.best_cost, 3)}`),
    );
    const li = h("li", { dataset: { testid: "plan-item", planId: p.id }, class: p.id === this.currentId ? "current" : "" }, box, h("label", { for: cid, class: "sr-only" }, `Compare plan ${p.id}`), open);
    li.addEventListener("click", (e) => {
      if ((e.target as HTMLElement).closest("input,label")) return;
      this.host.open(p.id);
    });
    return li;
  }

  private syncCompare(): void {
    this.compareBtn.disabled = this.checked.length !== 2;
  }
}

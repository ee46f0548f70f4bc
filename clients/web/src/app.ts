// The application: routes (#/, #/scenes/{id}, #/plans/{id}, #/compare/{a}/{b})
// and the wiring between the panels, the view and the API.

import { api, ApiError, getToken, setToken, type PlanWithRaw } from "./lib/api";
import { gradientCss, niceMax } from "./lib/colors";
import { download, fmt, h } from "./lib/dom";
import { portSearchBody } from "./lib/ports";
import { boxOf, buildRequest, defaultForm, pointOf, requestToForm, setPoint, type FormState, type PointName } from "./lib/request";
import { flagCounts, type PoseFlag } from "./lib/fidelity";
import { parseRoute, routeHash, type Route } from "./lib/router";
import type { RankedPort, SceneGeometry, SceneSummary, Vec3 } from "./lib/types";
import { ComparePanel, COMPARE_COLORS } from "./panels/compare";
import { FidelityPanel } from "./panels/fidelity";
import { HistoryPanel } from "./panels/history";
import { PortsPanel } from "./panels/ports";
import { Legend } from "./panels/legend";
import { ResultPanel } from "./panels/result";
import { RunPanel } from "./panels/run";
import { ScenesPanel } from "./panels/scenes";
import { SetupForm } from "./panels/setup";
import type { OrganInfo } from "./panels/summary";
import { SurfacesToggle } from "./panels/surfaces";
import { ViewKey } from "./panels/view-key";
import { Viewer, type CurveSpec, type MarkerName } from "./view/viewer";

interface LoadedScene {
  summary: SceneSummary | null;
  geometry: SceneGeometry | null;
  withPoints: SceneGeometry | null;
}

export class App {
  private viewer: Viewer;
  private viewerEl: HTMLElement;
  private scenes: ScenesPanel;
  private setup: SetupForm;
  private run: RunPanel;
  private history: HistoryPanel;
  private ports: PortsPanel;
  private result: ResultPanel;
  private compare: ComparePanel;
  private legend: Legend;
  private surfaces: SurfacesToggle;
  private fidelity: FidelityPanel;
  private viewKey: ViewKey;
  private curve: CurveSpec | null = null; // the open plan's curve as drawn, before any flags
  private flags: Record<PoseFlag, number> | null = null; // the surface check's on that curve
  private pdScale: HTMLElement;
  private viewStatus: HTMLElement;
  private viewEmpty: HTMLElement;
  private viewButtons: HTMLButtonElement[] = [];
  private pointsBtn: HTMLButtonElement;
  private errorEl: HTMLElement;
  private crumbs: HTMLElement;
  private resultsEl: HTMLElement;
  private sceneBlocks: HTMLElement[];
  private scene: { id: string; data: LoadedScene } | null = null;
  private forms = new Map<string, FormState>(); // the set-up per scene, while the page lives
  private openPlanId: string | null = null;
  private routeSeq = 0;
  private pdTop = 1; // the top of the PD colour scale of the curve shown

  constructor(root: Document) {
    this.errorEl = root.getElementById("app-error")!;
    this.crumbs = root.getElementById("crumbs")!;
    this.resultsEl = root.getElementById("results")!;
    const side = root.getElementById("side")!;
    const viewSection = root.getElementById("view-section")!;

    // The token.
    const token = root.getElementById("token-input") as HTMLInputElement;
    token.value = getToken();
    root.getElementById("token-form")!.addEventListener("submit", (e) => {
      e.preventDefault();
      token.dispatchEvent(new Event("change"));
    });
    token.addEventListener("change", () => {
      setToken(token.value.trim());
      this.clearError();
      void this.route(true);
    });

    // The view.
    this.viewerEl = h("div", {
      class: "viewer",
      dataset: { testid: "viewer" },
      tabindex: "0",
      role: "group",
      "aria-label": "3D view. Arrow keys pan, shift + arrows orbit, + and - zoom, 0 resets.",
    });
    this.viewer = new Viewer(this.viewerEl);
    this.legend = new Legend(this.viewer);
    this.pdScale = h("div", { class: "pd-scale", hidden: true, "aria-label": "Colour scale of the curve" });
    this.viewStatus = h("div", { class: "view-status", role: "status" });
    this.viewEmpty = h("div", { class: "view-empty" });
    this.viewerEl.append(this.viewStatus, this.viewEmpty);
    this.viewKey = new ViewKey();
    this.surfaces = new SurfacesToggle(
      { error: (e) => this.error(e), info: (t) => this.info(t), shown: (on) => this.viewKey.setSurfaces(on) },
      this.viewer,
    );
    // The legend, the PD scale and the key sit below the canvas, so they never cover the scene.
    const foot = h("div", { class: "view-foot" }, this.legend.el, this.pdScale, this.viewKey.el);
    this.viewerEl.addEventListener("keydown", (e) => {
      if (e.key === "+" || e.key === "=") this.viewer.zoom(0.85);
      else if (e.key === "-" || e.key === "_") this.viewer.zoom(1 / 0.85);
      else if (e.key === "0") this.viewer.reset();
      else if (e.key === "Escape") this.endPick();
      else return;
      e.preventDefault();
    });
    const reset = h("button", { type: "button", dataset: { testid: "view-reset" } }, "Reset view");
    reset.addEventListener("click", () => this.viewer.reset());
    const zin = h("button", { type: "button", "aria-label": "Zoom in" }, "+");
    zin.addEventListener("click", () => this.viewer.zoom(0.8));
    const zout = h("button", { type: "button", "aria-label": "Zoom out" }, "−");
    zout.addEventListener("click", () => this.viewer.zoom(1.25));
    this.pointsBtn = h("button", { type: "button", dataset: { testid: "toggle-points" }, "aria-pressed": "false" }, "Show raw points");
    this.pointsBtn.addEventListener("click", () => void this.togglePoints());
    const png = h("button", { type: "button", dataset: { testid: "save-png" } }, "Save PNG");
    png.addEventListener("click", () => {
      const caption = `mirsplan, LPS mm · ${this.sceneLabel()}${this.openPlanId ? ` · plan ${this.openPlanId}` : ""}`;
      const key = { surfaces: this.surfaces.on, flags: this.flags };
      download(`mirsplan-${this.openPlanId ?? this.scene?.id ?? "view"}.png`, this.viewer.toPng(caption, this.pdScale.hidden ? null : this.pdTop, key));
    });
    viewSection.append(
      h("div", { class: "view-tools", role: "toolbar", "aria-label": "View" }, reset, zin, zout, this.pointsBtn, this.surfaces.button, png, this.surfaces.note, h("span", { class: "hint" }, "Drag: orbit · right-drag: pan · wheel: zoom · drag a marker")),
      this.viewerEl,
      foot,
    );
    this.viewButtons = [reset, zin, zout, this.pointsBtn, png];
    this.setViewEmpty("No scene open. Choose one in the list, or upload a scene document or a mesh manifest.");
    this.viewer.onMarker = (name, p, final) => this.markerMoved(name, p, final);
    this.viewer.onPickEnd = (name, hit) => {
      this.setup.setPicking(null);
      if (!hit) this.info(`No organ surface under the click: ${name.replace("_", " ")} unchanged.`);
    };

    // The panels.
    this.scenes = new ScenesPanel({
      open: (id) => this.go({ kind: "scene", id }),
      error: (e) => this.error(e),
      info: (t) => this.info(t),
      deleted: (id) => {
        this.forms.delete(id);
        if (this.scene?.id === id) {
          this.scene = null;
          this.go({ kind: "scenes" });
        }
      },
    });
    this.setup = new SetupForm(
      {
        changed: (form, pointer) => this.formChanged(form, pointer),
        pick: (name) => this.startPick(name),
        error: (e) => this.error(e),
        info: (t) => this.info(t),
      },
      defaultForm({ min: [-100, -100, -100], max: [100, 100, 100] }),
    );
    this.run = new RunPanel({ run: () => void this.runPlan(), ended: (id) => void this.planEnded(id), error: (e) => this.error(e) });
    this.ports = new PortsPanel({
      request: (surface, options) => (this.scene ? portSearchBody(this.setup.value, this.scene.id, surface, options) : null),
      entryPoint: () => pointOf(this.setup.value, "entry_point"),
      showMap: (map) => this.viewer.setPorts(map),
      openPlan: (port) => void this.openPort(port),
      error: (e) => this.error(e),
    });
    this.history = new HistoryPanel({
      open: (id) => this.go({ kind: "plan", id }),
      compare: (a, b) => this.go({ kind: "compare", a, b }),
      error: (e) => this.error(e),
    });
    this.result = new ResultPanel(
      {
        replan: (p) => void this.replan(p),
        probeAt: (u) => (this.viewerEl.dataset.probeU = u),
        surfaceCheck: (p) => {
          this.fidelity.show(p.plan);
          return this.fidelity.el;
        },
      },
      this.viewer,
    );
    this.fidelity = new FidelityPanel({
      sourcesState: (id) => this.surfaces.state(id),
      noSources: (id) => this.surfaces.markNone(id),
      checked: (planId, _report, flags) => this.showFlags(planId, flags),
      error: (e) => this.error(e),
      organColor: (n) => this.viewer.organColor(n),
    });
    this.compare = new ComparePanel({ open: (id) => this.go({ kind: "plan", id }) }, (n) => this.viewer.organColor(n));
    side.append(this.scenes.el, this.setup.el, this.run.el, this.ports.el, this.history.el);
    this.sceneBlocks = [this.setup.el, this.run.el, this.ports.el, this.history.el];

    window.addEventListener("hashchange", () => void this.route(false));
    void this.scenes.refresh();
    void this.route(false);
  }

  // ---------------------------------------------------------------- messages

  error(e: unknown): void {
    if (e instanceof ApiError && e.status === 422 && e.fieldErrors.length) {
      this.setup.showErrors(e.fieldErrors);
      return;
    }
    const msg = e instanceof Error ? e.message : String(e);
    this.errorEl.replaceChildren(h("span", {}, msg));
    const close = h("button", { type: "button", "aria-label": "Dismiss the error" }, "Dismiss");
    close.addEventListener("click", () => this.clearError());
    this.errorEl.append(close);
    this.errorEl.hidden = false;
  }

  private clearError(): void {
    this.errorEl.hidden = true;
    this.errorEl.replaceChildren();
  }

  info(text: string): void {
    this.viewStatus.textContent = text;
    const t = text;
    setTimeout(() => {
      if (this.viewStatus.textContent === t) this.viewStatus.textContent = "";
    }, 6000);
  }

  // ---------------------------------------------------------------- routing

  go(r: Route): void {
    const hash = routeHash(r);
    if (location.hash === hash) void this.route(false);
    else location.hash = hash;
  }

  private async route(reload: boolean): Promise<void> {
    const seq = ++this.routeSeq;
    const r = parseRoute(location.hash);
    const stale = () => seq !== this.routeSeq;
    this.endPick();
    try {
      if (reload) void this.scenes.refresh();
      if (r.kind === "scenes") {
        this.openPlanId = null;
        this.scene = null;
        this.viewer.clearScene();
        this.legend.set([]);
        this.surfaces.setScene(null);
        this.viewKey.setSurfaces(false);
        this.setCurve(null);
        this.showScene(false);
        this.setViewEmpty("No scene open. Choose one in the list, or upload a scene document or a mesh manifest.");
        this.showResults(null);
        this.run.reset();
        this.scenes.setCurrent(null);
        this.history.setScene(null);
        this.setCrumbs([]);
        return;
      }
      if (r.kind === "scene") {
        this.openPlanId = null;
        await this.loadScene(r.id, reload);
        if (stale()) return;
        this.run.reset();
        this.showResults(null);
        this.setCurve(null);
        this.viewer.setProbe(null);
        this.pdScale.hidden = true;
        delete this.viewerEl.dataset.probeU;
        this.history.setCurrent(null);
        this.setCrumbs([{ label: this.sceneLabel(), hash: null }]);
        return;
      }
      if (r.kind === "plan") {
        const p = await api.getPlan(r.id);
        if (stale()) return;
        this.openPlanId = r.id;
        await this.loadScene(p.plan.scene_id, reload, true);
        if (stale()) return;
        // The set-up shows the plan's request as run.
        if (this.run.followedId !== r.id) {
          const form = requestToForm(p.plan.request).form;
          this.forms.set(p.plan.scene_id, form);
          this.setup.setState(form);
          this.formChanged(form, "");
        }
        this.history.setCurrent(r.id);
        this.setCrumbs([{ label: this.sceneLabel(), hash: routeHash({ kind: "scene", id: p.plan.scene_id }) }, { label: `plan ${r.id.slice(0, 11)}…`, hash: null }]);
        this.showPlan(p);
        return;
      }
      if (r.kind === "compare") {
        const [a, b] = await Promise.all([api.getPlan(r.a), api.getPlan(r.b)]);
        if (stale()) return;
        this.openPlanId = null;
        await this.loadScene(a.plan.scene_id, reload, true);
        if (stale()) return;
        // The set-up (and so the view's markers and box) shows plan A's request, as a plan's page does.
        const form = requestToForm(a.plan.request).form;
        this.forms.set(a.plan.scene_id, form);
        this.setup.setState(form);
        this.formChanged(form, "");
        this.history.setCurrent(null);
        this.run.reset();
        this.viewer.setProbe(null);
        delete this.viewerEl.dataset.probeU;
        this.pdScale.hidden = true;
        this.compare.show([a, b], this.organs());
        this.showResults("compare");
        this.setCurve(null);
        this.viewer.setCurves(
          [a, b].flatMap((p, i) => (p.plan.result ? [{ id: p.plan.id, result: p.plan.result, color: COMPARE_COLORS[i], pdMax: 1 }] : [])),
        );
        this.setCrumbs([{ label: this.sceneLabel(), hash: routeHash({ kind: "scene", id: a.plan.scene_id }) }, { label: "comparison", hash: null }]);
      }
    } catch (e) {
      if (!stale()) this.error(e);
    }
  }

  private setCrumbs(items: { label: string; hash: string | null }[]): void {
    const parts: (Node | string)[] = [h("a", { href: "#/" }, "Scenes")];
    for (const it of items) parts.push(" › ", it.hash ? h("a", { href: it.hash }, it.label) : h("span", { "aria-current": "page" }, it.label));
    this.crumbs.replaceChildren(...parts);
  }

  private sceneLabel(): string {
    const s = this.scene?.data.summary;
    return s ? s.name || s.id : this.scene?.id ?? "";
  }

  /** The view's note when there is nothing to draw (null: a scene is drawn; the view's buttons work). */
  private setViewEmpty(text: string | null): void {
    this.viewEmpty.textContent = text ?? "";
    this.viewEmpty.hidden = text === null;
    for (const b of this.viewButtons) b.disabled = text !== null;
    this.surfaces.setViewReady(text === null);
  }

  private showScene(on: boolean): void {
    for (const b of this.sceneBlocks) b.hidden = !on;
  }

  private showResults(which: "result" | "compare" | null): void {
    if (which === null) this.result.destroy();
    this.resultsEl.replaceChildren(...(which === "result" ? [this.result.el] : which === "compare" ? [this.compare.el] : []));
    this.resultsEl.classList.toggle("empty", which === null);
    this.resultsEl.classList.toggle("wide", which === "compare");
  }

  // ---------------------------------------------------------------- scenes

  /** Loads a scene's summary and hulls into the view (once per scene). A deleted scene leaves the view empty. */
  private async loadScene(id: string, reload: boolean, tolerateMissing = false): Promise<void> {
    this.scenes.setCurrent(id);
    if (this.scene?.id === id && !reload) {
      this.showScene(true);
      return;
    }
    this.viewer.clearScene();
    this.ports.reset();
    this.legend.set([]);
    this.surfaces.setScene(null);
    this.viewKey.setSurfaces(false);
    this.pointsBtn.setAttribute("aria-pressed", "false");
    this.pointsBtn.textContent = "Show raw points";
    let summary: SceneSummary | null = null;
    let geometry: SceneGeometry | null = null;
    this.setViewEmpty("Loading the scene…");
    try {
      [summary, geometry] = await Promise.all([api.getScene(id), api.geometry(id, false)]);
    } catch (e) {
      if (!(tolerateMissing && e instanceof ApiError && e.status === 404)) {
        // Nothing to set up: no form for a scene that is not there.
        this.scene = null;
        this.scenes.setCurrent(null);
        this.history.setScene(null);
        this.showScene(false);
        this.setViewEmpty(e instanceof ApiError && e.status === 404 ? "This scene does not exist (it may have been deleted). Choose one in the list." : "The scene could not be opened.");
        throw e;
      }
      this.info("The plan's scene was deleted: its organs cannot be drawn.");
    }
    this.showScene(true);
    this.setViewEmpty(geometry ? null : "The plan's scene was deleted: its organs cannot be drawn.");
    this.scene = { id, data: { summary, geometry, withPoints: null } };
    this.surfaces.setScene(geometry ? id : null);
    this.history.setScene(id);
    if (geometry) {
      this.viewer.setScene(geometry);
      this.legend.set(geometry.objects);
    }
    let form = this.forms.get(id);
    if (!form) {
      form = defaultForm(geometry?.bounds ?? summary?.bounds ?? { min: [-100, -100, -100], max: [100, 100, 100] });
      this.forms.set(id, form);
    }
    this.setup.setState(form);
    this.formChanged(form, "");
    this.run.setRunEnabled(summary !== null);
  }

  private organs(): OrganInfo[] {
    const d = this.scene?.data;
    const objs = d?.geometry?.objects ?? d?.summary?.objects ?? [];
    return objs.map((o) => ({ name: o.name, stiffness: o.stiffness, max_penetration: o.max_penetration ?? null }));
  }

  private async togglePoints(): Promise<void> {
    const s = this.scene;
    if (!s) return;
    const on = this.pointsBtn.getAttribute("aria-pressed") !== "true";
    try {
      if (on && !s.data.withPoints) {
        this.info("Loading the raw points…");
        s.data.withPoints = await api.geometry(s.id, true);
      }
      this.viewer.setPoints(on ? s.data.withPoints : null);
      this.pointsBtn.setAttribute("aria-pressed", String(on));
      this.pointsBtn.textContent = on ? "Hide raw points" : "Show raw points";
    } catch (e) {
      this.error(e);
    }
  }

  // ---------------------------------------------------------------- set-up

  private formChanged(form: FormState, pointer: string): void {
    if (this.scene) this.forms.set(this.scene.id, form);
    if (pointer === "" || /^\/(entry_point|start|goal)\//.test(pointer))
      this.viewer.setMarkers({ entry_point: pointOf(form, "entry_point"), start: pointOf(form, "start"), goal: pointOf(form, "goal") });
    if (pointer === "" || pointer.startsWith("/bounding_box/")) this.viewer.setBox(boxOf(form));
  }

  private startPick(name: PointName): void {
    if (this.viewer.pickMode === name) return this.endPick();
    this.viewer.setPickMode(name);
    this.setup.setPicking(name);
    this.info(`Click an organ surface to set the ${name.replace("_", " ")} (Esc cancels).`);
  }

  private endPick(): void {
    this.viewer.setPickMode(null);
    this.setup.setPicking(null);
  }

  private markerMoved(name: MarkerName, p: Vec3, final: boolean): void {
    const form = this.setup.value;
    setPoint(form, name, p);
    this.setup.setValues(Object.fromEntries([0, 1, 2].map((i) => [`/${name}/${i}`, form.values[`/${name}/${i}`]])));
    if (final) {
      this.formChanged(form, `/${name}/0`);
      this.info(`${name.replace("_", " ")} at (${p.map((x) => fmt(x, 1)).join(", ")})`);
    }
  }

  // ---------------------------------------------------------------- plans

  private async runPlan(): Promise<void> {
    if (!this.scene) return;
    this.setup.clearErrors();
    this.clearError();
    const body = buildRequest(this.setup.value, this.scene.id);
    try {
      const plan = await api.createPlan(body);
      this.run.show(plan);
      this.go({ kind: "plan", id: plan.id });
      void this.history.refresh();
    } catch (e) {
      this.error(e);
    }
  }

  /** A ranked port's plan: its plan_request run as a plain plan (the same plan, bit for bit), then opened. */
  private async openPort(port: RankedPort): Promise<void> {
    if (!this.scene) return;
    this.clearError();
    try {
      const plan = await api.createPlan({ ...port.plan_request, scene_id: this.scene.id });
      this.run.show(plan);
      this.go({ kind: "plan", id: plan.id });
      void this.history.refresh();
    } catch (e) {
      this.error(e);
    }
  }

  private async replan(p: PlanWithRaw): Promise<void> {
    const r = p.plan.result;
    if (!r) return;
    const { form } = requestToForm(p.plan.request);
    form.values["/optimizer/initial"] = "control_points";
    form.initialControlPoints = r.control_points.map((c) => [...c] as Vec3);
    this.setup.setState(form);
    this.formChanged(form, "");
    this.info("Re-planning from this plan's control points (warm start)…");
    await this.runPlan();
  }

  private async planEnded(id: string): Promise<void> {
    void this.history.refresh();
    if (this.openPlanId !== id) return;
    try {
      const p = await api.getPlan(id);
      if (this.openPlanId === id) this.showPlan(p);
    } catch (e) {
      this.error(e);
    }
  }

  private showPlan(p: PlanWithRaw): void {
    this.run.show(p.plan);
    const r = p.plan.result;
    const running = p.plan.status === "queued" || p.plan.status === "running";
    if (running) {
      this.showResults(null);
      this.setCurve(null);
      this.viewer.setProbe(null);
      this.pdScale.hidden = true;
      return;
    }
    this.showResults("result");
    this.result.show(p, this.organs());
    if (r) {
      const maxPd = Math.max(0, ...r.trace.map((s) => s.pd));
      const top = niceMax(maxPd);
      this.pdTop = top;
      this.setCurve({ id: p.plan.id, result: r, color: "pd", pdMax: top });
      this.pdScale.replaceChildren(
        h("div", { class: "pd-label" }, "Curve colour: pose PD (stiffness × depth)"),
        h(
          "div",
          { class: "pd-bar" },
          h("div", { class: "bar", style: { background: gradientCss() } }),
          h("div", { class: "ticks" }, ...[0, 0.25, 0.5, 0.75, 1].map((t) => h("span", {}, String(Number((top * t).toPrecision(2)))))),
        ),
      );
      this.pdScale.hidden = false;
    } else {
      this.setCurve(null);
      this.viewer.setProbe(null);
      this.pdScale.hidden = true;
    }
  }

  /** The open plan's curve, drawn without flags (null: none). */
  private setCurve(c: CurveSpec | null): void {
    this.curve = c;
    this.flags = null;
    this.viewKey.setFlags(null);
    this.viewer.setCurves(c ? [c] : []);
  }

  /** The surface check's flags on the open plan's curve. */
  private showFlags(planId: string, flags: (PoseFlag | null)[] | null): void {
    if (!this.curve || this.curve.id !== planId || this.openPlanId !== planId) return;
    this.flags = flags ? flagCounts(flags) : null;
    this.viewer.setCurves([{ ...this.curve, flags: flags ?? undefined }]);
    this.viewKey.setFlags(this.flags);
  }
}

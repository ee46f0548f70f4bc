// The set-up form: every plan request field as an input named by its JSON
// pointer (data-pointer), a 422 error beside the field it points at, the
// pick buttons for the three points, and a request file to fill it.

import { clear, h, newId } from "../lib/dom";
import { groupErrors } from "../lib/pointers";
import { FIELD_POINTERS, FIELDS, requestToForm, type FieldSpec, type FormState, type PointName } from "../lib/request";
import type { FieldError } from "../lib/types";

export interface SetupHost {
  changed(form: FormState, pointer: string): void;
  pick(name: PointName): void;
  error(e: unknown): void;
  info(text: string): void;
}

const POINTS: { name: PointName; label: string }[] = [
  { name: "entry_point", label: "Entry point (trocar)" },
  { name: "start", label: "Start (first control point)" },
  { name: "goal", label: "Goal (last control point)" },
];

export class SetupForm {
  readonly el: HTMLElement;
  private form: HTMLFormElement;
  private inputs = new Map<string, HTMLInputElement | HTMLSelectElement>();
  private errors = new Map<string, HTMLElement>();
  private formErrors: HTMLUListElement;
  private pickButtons = new Map<PointName, HTMLButtonElement>();
  private state: FormState;
  private spec = new Map(FIELDS.map((f) => [f.pointer, f]));

  constructor(private host: SetupHost, initial: FormState) {
    this.state = initial;
    this.formErrors = h("ul", { class: "form-errors", dataset: { testid: "form-errors" }, "aria-live": "polite" });
    this.form = h("form", { dataset: { testid: "setup-form" }, novalidate: true, "aria-labelledby": "setup-h" });
    this.form.addEventListener("submit", (e) => e.preventDefault());

    const reqInput = h("input", { id: "request-upload", type: "file", accept: ".json,application/json", dataset: { testid: "request-upload" } });
    reqInput.addEventListener("change", async () => {
      const f = reqInput.files?.[0];
      reqInput.value = "";
      if (!f) return;
      try {
        const doc = JSON.parse(await f.text()) as Record<string, unknown>;
        if (!doc || typeof doc !== "object" || Array.isArray(doc)) throw new Error(`${f.name} is not a plan request (a JSON object)`);
        const { form, ignored } = requestToForm(doc);
        this.setState(form);
        this.host.changed(form, "");
        this.host.info(`Set-up filled from ${f.name}` + (ignored.length ? ` (ignored: ${ignored.join(", ")})` : "."));
      } catch (e) {
        this.host.error(e);
      }
    });
    this.form.append(h("div", { class: "f" }, h("label", { for: "request-upload" }, "Fill from a plan request (.json)"), reqInput));

    for (const p of POINTS) {
      const pick = h("button", { type: "button", dataset: { testid: `pick-${p.name}` }, "aria-label": `Pick the ${p.label.split(" (")[0].toLowerCase()} on a surface`, title: "Then click an organ surface in the view" }, "Pick");
      pick.addEventListener("click", () => this.host.pick(p.name));
      this.pickButtons.set(p.name, pick);
      this.form.append(this.vecFieldset(p.label, `/${p.name}`, pick));
    }
    const box = h("fieldset", {}, h("legend", {}, "Bounding box (holds the interior control points)"));
    box.append(this.vecGrid("Box min", "/bounding_box/min"), this.vecGrid("Box max", "/bounding_box/max"));
    this.form.append(box);

    this.form.append(this.group("Curve", ["/degree", "/steps"]));
    this.form.append(this.group("Probe", ["/probe/shape", "/probe/radius", "/probe/sides"]));
    this.form.append(
      this.group("Optimizer", [
        "/optimizer/method",
        "/optimizer/initial",
        "/optimizer/max_evaluations",
        "/optimizer/restarts",
        "/optimizer/seed",
        "/optimizer/tolerance",
        "/optimizer/time_limit_ms",
      ]),
    );
    this.form.append(this.group("Cost", ["/engine", "/safety_margin", "/length_weight"]));
    this.form.append(this.formErrors);
    this.el = h("section", { class: "block", "aria-labelledby": "setup-h" }, h("h2", { id: "setup-h" }, "Set-up"), this.form);
    this.setState(initial);
  }

  private input(spec: FieldSpec, label: string, visible: string | null): HTMLElement {
    const id = newId("f");
    const errId = `${id}-err`;
    let control: HTMLInputElement | HTMLSelectElement;
    if (spec.kind === "select") {
      const sel = h("select", { id, dataset: { pointer: spec.pointer }, "aria-describedby": errId });
      for (const o of spec.options ?? []) sel.append(h("option", { value: o }, o === "control_points" ? "warm start (control points)" : o));
      control = sel;
    } else {
      control = h("input", { id, type: "text", inputmode: "decimal", autocomplete: "off", placeholder: spec.placeholder, dataset: { pointer: spec.pointer }, "aria-describedby": errId, spellcheck: false });
    }
    control.addEventListener(spec.kind === "select" ? "change" : "input", () => {
      this.state.values[spec.pointer] = control.value;
      this.clearError(spec.pointer);
      if (spec.pointer === "/probe/shape") this.syncSides();
      this.host.changed(this.state, spec.pointer);
    });
    this.inputs.set(spec.pointer, control);
    const err = h("div", { class: "field-error", id: errId, dataset: { errorFor: spec.pointer }, "aria-live": "polite" });
    this.errors.set(spec.pointer, err);
    const lab = visible === null ? h("label", { for: id }, label) : h("label", { for: id }, h("span", { class: "sr-only" }, `${label.replace(/ [xyz]$/, "")} `), visible);
    return h("div", { class: "f" }, lab, control, err);
  }

  private vecGrid(label: string, base: string, extra?: HTMLElement): HTMLElement {
    const grid = h("div", { class: "vec" });
    ["x", "y", "z"].forEach((axis, i) => {
      const spec = this.spec.get(`${base}/${i}`)!;
      grid.append(this.input(spec, spec.label, `${label.startsWith("Box") ? label.slice(4) + " " : ""}${axis}`));
    });
    grid.append(extra ?? h("span"));
    return grid;
  }

  private vecFieldset(label: string, base: string, extra: HTMLElement): HTMLElement {
    return h("fieldset", {}, h("legend", {}, label), this.vecGrid(label, base, extra));
  }

  private group(label: string, pointers: string[]): HTMLElement {
    const grid = h("div", { class: "grid2" });
    for (const p of pointers) grid.append(this.input(this.spec.get(p)!, this.spec.get(p)!.label, null));
    return h("fieldset", {}, h("legend", {}, label), grid);
  }

  private syncSides(): void {
    const shape = this.state.values["/probe/shape"];
    const sides = this.inputs.get("/probe/sides") as HTMLInputElement;
    sides.disabled = shape !== "" && shape !== "prism";
  }

  get value(): FormState {
    return this.state;
  }

  setState(state: FormState): void {
    this.state = state;
    for (const [p, el] of this.inputs) {
      const v = state.values[p] ?? "";
      if (el instanceof HTMLSelectElement && v !== "" && ![...el.options].some((o) => o.value === v)) el.append(h("option", { value: v }, v));
      el.value = v;
      if (el instanceof HTMLSelectElement && v === "") el.value = this.spec.get(p)?.options?.[0] ?? "";
      if (el instanceof HTMLSelectElement) state.values[p] = el.value;
    }
    this.syncSides();
    this.clearErrors();
  }

  /** Updates one point's fields (a pick or a drag). */
  setValues(values: Record<string, string>): void {
    for (const [p, v] of Object.entries(values)) {
      this.state.values[p] = v;
      const el = this.inputs.get(p);
      if (el) el.value = v;
      this.clearError(p);
    }
  }

  setPicking(name: PointName | null): void {
    for (const [n, b] of this.pickButtons) {
      b.classList.toggle("active", n === name);
      b.setAttribute("aria-pressed", String(n === name));
      b.textContent = n === name ? "Click a surface…" : "Pick";
    }
  }

  clearErrors(): void {
    for (const p of this.errors.keys()) this.clearError(p);
    clear(this.formErrors);
  }

  private clearError(pointer: string): void {
    const e = this.errors.get(pointer);
    if (e) e.textContent = "";
    this.inputs.get(pointer)?.removeAttribute("aria-invalid");
  }

  /** Shows a 422's errors beside their fields (or in the form's list); focuses the first. */
  showErrors(errors: FieldError[]): void {
    this.clearErrors();
    const groups = groupErrors(errors, FIELD_POINTERS);
    let first: HTMLElement | null = null;
    for (const [p, msgs] of groups) {
      if (p === "") {
        for (const m of msgs) this.formErrors.append(h("li", {}, m));
        continue;
      }
      this.errors.get(p)!.textContent = msgs.join("; ");
      const input = this.inputs.get(p)!;
      input.setAttribute("aria-invalid", "true");
      if (!first) first = input;
    }
    first?.focus();
  }
}

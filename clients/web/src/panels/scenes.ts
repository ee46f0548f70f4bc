// Scenes: the list (open, two-step delete), upload of a scene JSON (file
// input or drag and drop) and the import of meshes with their manifest.

import { api } from "../lib/api";
import { clear, fmt, h } from "../lib/dom";
import { importForm } from "../lib/import-form";
import type { SceneSummary } from "../lib/types";

export interface ScenesHost {
  open(id: string): void;
  error(e: unknown): void;
  info(text: string): void;
  /** A scene was deleted (the host leaves it if it is open). */
  deleted(id: string): void;
}

export class ScenesPanel {
  readonly el: HTMLElement;
  private list: HTMLUListElement;
  private currentId: string | null = null;
  private scenes: SceneSummary[] = [];

  constructor(private host: ScenesHost) {
    this.list = h("ul", { class: "list", dataset: { testid: "scene-list" }, "aria-label": "Scenes" });
    const upload = h("input", { id: "scene-upload", type: "file", accept: ".json,application/json", dataset: { testid: "scene-upload" } });
    upload.addEventListener("change", () => {
      if (upload.files?.length) void this.handleFiles([...upload.files]);
      upload.value = "";
    });
    const imp = h("input", { id: "scene-import-files", type: "file", multiple: true, dataset: { testid: "scene-import-files" } });
    imp.addEventListener("change", () => {
      if (imp.files?.length) void this.importFiles([...imp.files]);
      imp.value = "";
    });
    const drop = h(
      "div",
      { class: "drop", dataset: { testid: "scene-drop" } },
      h("div", { class: "muted" }, "Drop a scene JSON here (or a manifest with its mesh files), or choose:"),
      h("label", { for: "scene-upload" }, "Scene document (.json)"),
      upload,
      h("label", { for: "scene-import-files" }, "Import meshes: a manifest .json and the files it names"),
      imp,
    );
    drop.addEventListener("dragover", (e) => {
      e.preventDefault();
      drop.classList.add("over");
    });
    drop.addEventListener("dragleave", () => drop.classList.remove("over"));
    drop.addEventListener("drop", (e) => {
      e.preventDefault();
      drop.classList.remove("over");
      const files = [...(e.dataTransfer?.files ?? [])];
      if (files.length) void this.handleFiles(files);
    });
    this.el = h(
      "section",
      { class: "block", "aria-labelledby": "scenes-h" },
      h("h2", { id: "scenes-h" }, "Scenes"),
      drop,
      this.list,
    );
  }

  setCurrent(id: string | null): void {
    this.currentId = id;
    for (const li of this.list.querySelectorAll<HTMLElement>("li")) li.classList.toggle("current", li.dataset.sceneId === id);
  }

  async refresh(): Promise<void> {
    try {
      const items: SceneSummary[] = [];
      let token: string | undefined;
      do {
        const page = await api.listScenes(token);
        items.push(...page.items);
        token = page.next_page_token ?? undefined;
      } while (token && items.length < 1000);
      this.scenes = items;
      this.render();
    } catch (e) {
      this.host.error(e);
    }
  }

  sceneName(id: string): string | undefined {
    return this.scenes.find((s) => s.id === id)?.name;
  }

  private render(): void {
    clear(this.list);
    if (this.scenes.length === 0) this.list.append(h("li", { class: "empty-note" }, "No scenes yet: upload one above."));
    for (const s of this.scenes) {
      const del = h("button", { type: "button", class: "danger", dataset: { testid: "scene-delete" }, "aria-label": `Delete scene ${s.name || s.id}` }, "Delete");
      let armed = false;
      del.addEventListener("click", async (e) => {
        e.stopPropagation();
        if (!armed) {
          armed = true;
          del.textContent = "Confirm delete";
          del.classList.add("confirm");
          setTimeout(() => {
            if (armed && del.isConnected) {
              armed = false;
              del.textContent = "Delete";
              del.classList.remove("confirm");
            }
          }, 6000);
          return;
        }
        armed = false;
        del.disabled = true;
        try {
          await api.deleteScene(s.id);
          this.host.info(`Scene ${s.name || s.id} deleted.`);
          this.host.deleted(s.id);
        } catch (err) {
          this.host.error(err);
        }
        await this.refresh();
      });
      // Two lines, nothing cut: scenes often share a long prefix (hubmap-vh-male-abdomen, ...-imported).
      const created = new Date(s.created_at);
      const open = h(
        "button",
        { type: "button", class: "open two-line", title: s.id },
        h("span", { class: "item-name" }, s.name || "(unnamed)"),
        h(
          "span",
          { class: "item-meta muted" },
          `${s.objects.length} organs · ${s.parts} parts · ${Number.isNaN(created.getTime()) ? "" : created.toLocaleString("en-GB", { day: "numeric", month: "short", hour: "2-digit", minute: "2-digit" })}`,
        ),
      );
      const li = h("li", { dataset: { testid: "scene-item", sceneId: s.id }, class: s.id === this.currentId ? "current" : "" }, open, del);
      li.addEventListener("click", (e) => {
        if ((e.target as HTMLElement).closest('[data-testid="scene-delete"]')) return;
        this.host.open(s.id);
      });
      this.list.append(li);
    }
  }

  /** A single .json: a scene document, or a manifest (then the other files are its meshes). */
  private async handleFiles(files: File[]): Promise<void> {
    const jsons = files.filter((f) => f.name.toLowerCase().endsWith(".json"));
    if (files.length > 1 || (jsons.length === 1 && (await isManifest(jsons[0])))) return this.importFiles(files);
    const f = files[0];
    try {
      const text = await f.text();
      const s = await api.uploadScene(text);
      this.host.info(`Scene ${s.name || s.id} uploaded: ${s.objects.length} organs, ${s.parts} parts, ${s.points} points.`);
      await this.refresh();
      this.host.open(s.id);
    } catch (e) {
      this.host.error(e);
    }
  }

  private async importFiles(files: File[]): Promise<void> {
    const jsons = files.filter((f) => f.name.toLowerCase().endsWith(".json"));
    let manifest: File | undefined;
    for (const j of jsons) if (await isManifest(j)) manifest = j;
    if (!manifest) {
      this.host.error(new Error("Import needs a manifest (.json naming each organ's mesh or labelmap) among the files."));
      return;
    }
    try {
      const text = await manifest.text();
      const others = files.filter((f) => f !== manifest);
      this.host.info(`Importing ${others.length} files…`);
      const t0 = performance.now();
      const s = await api.importScene(importForm(text, others));
      this.host.info(`Imported ${s.name || s.id}: ${s.objects.length} organs, ${s.parts} parts in ${fmt((performance.now() - t0) / 1000, 1)} s.`);
      await this.refresh();
      this.host.open(s.id);
    } catch (e) {
      this.host.error(e);
    }
  }
}

async function isManifest(f: File): Promise<boolean> {
  try {
    const doc = JSON.parse(await f.text()) as { objects?: { mesh?: unknown; labelmap?: unknown }[] };
    return Array.isArray(doc.objects) && doc.objects.some((o) => o && (o.mesh !== undefined || o.labelmap !== undefined));
  } catch {
    return false;
  }
}

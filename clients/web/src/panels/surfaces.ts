// The view's "True surfaces" toggle (aria-pressed): every organ's true surface (the
// mesh the scene was imported from), fetched once per scene from
// GET /v1/scenes/{id}/sources and drawn as a wireframe over its hulls; the
// legend's checkbox hides an organ's surface with its hulls. A scene
// uploaded as hulls has none (409): the toggle is then disabled, and the note
// beside it says why.

import { api, ApiError } from "../lib/api";
import { h, newId } from "../lib/dom";
import type { SceneSources } from "../lib/types";
import type { Viewer } from "../view/viewer";

export type SourcesState = "unknown" | "available" | "none";

export interface SurfacesHost {
  error(e: unknown): void;
  info(text: string): void;
  /** The surfaces were drawn (true) or removed (false). */
  shown(on: boolean): void;
}

export const NO_SOURCES_NOTE = "No true surfaces: this scene was uploaded as hulls, not imported from meshes.";

export class SurfacesToggle {
  readonly button: HTMLButtonElement;
  readonly note: HTMLElement;
  private sceneId: string | null = null;
  private data: SceneSources | null = null; // the current scene's, once fetched
  private none = new Set<string>(); // scenes the server said have no sources
  private viewReady = false;
  private busy = false;

  constructor(private host: SurfacesHost, private viewer: Viewer) {
    const noteId = newId("sources-note");
    this.note = h("span", { id: noteId, class: "tool-note", dataset: { testid: "sources-note" }, role: "status" });
    this.button = h(
      "button",
      { type: "button", dataset: { testid: "toggle-sources" }, "aria-pressed": "false", "aria-describedby": noteId, title: "Each organ's true surface (the mesh it was imported from) as a wireframe over its convex hulls" },
      "True surfaces",
    );
    this.button.addEventListener("click", () => void this.toggle());
    this.update();
  }

  get on(): boolean {
    return this.button.getAttribute("aria-pressed") === "true";
  }

  /** What is known of a scene's sources: fetched, refused (409), or not asked yet. */
  state(sceneId: string): SourcesState {
    if (this.none.has(sceneId)) return "none";
    return this.sceneId === sceneId && this.data ? "available" : "unknown";
  }

  /** The scene in the view changed (null: none); its surfaces start hidden. */
  setScene(id: string | null): void {
    if (id !== this.sceneId) this.data = null;
    this.sceneId = id;
    this.setPressed(false);
    this.update();
  }

  /** The view shows a scene (its buttons work) or not. */
  setViewReady(ready: boolean): void {
    this.viewReady = ready;
    this.update();
  }

  /** The server said this scene has no sources (a 409 from another route). */
  markNone(sceneId: string): void {
    this.none.add(sceneId);
    if (sceneId === this.sceneId) {
      this.viewer.setSources(null);
      this.setPressed(false);
    }
    this.update();
  }

  private async toggle(): Promise<void> {
    const id = this.sceneId;
    if (!id || this.busy) return;
    if (this.on) {
      this.viewer.setSources(null);
      this.setPressed(false);
      this.host.shown(false);
      return;
    }
    if (!this.data) {
      this.busy = true;
      this.update();
      this.note.textContent = "Loading the true surfaces…";
      try {
        const data = await api.sources(id);
        if (this.sceneId !== id) return;
        this.data = data;
        this.note.textContent = "";
      } catch (e) {
        this.note.textContent = "";
        if (e instanceof ApiError && e.status === 409) this.markNone(id);
        else if (this.sceneId === id) this.host.error(e);
        return;
      } finally {
        this.busy = false;
        this.update();
      }
    }
    try {
      this.viewer.setSources(this.data);
    } catch (e) {
      this.host.error(e);
      return;
    }
    this.setPressed(true);
    this.host.shown(true);
    if (this.data.objects.length === 0) this.host.info("This scene's organs have no true surface to draw.");
  }

  private setPressed(on: boolean): void {
    this.button.setAttribute("aria-pressed", String(on));
    this.button.classList.toggle("active", on);
  }

  private update(): void {
    const none = this.sceneId !== null && this.none.has(this.sceneId);
    this.button.disabled = !this.viewReady || !this.sceneId || none || this.busy;
    if (none) this.note.textContent = NO_SOURCES_NOTE;
    else if (!this.busy) this.note.textContent = "";
    this.button.dataset.state = none ? "none" : this.data ? "available" : "unknown";
  }
}

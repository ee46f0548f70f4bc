// The 3D view: the organs' hulls, raw points, their true surfaces (wireframe),
// the patient axes, the box, the set-up's markers (pickable on a surface,
// draggable), the plans' tip curves with their control points (poses the
// surface check flags thicker, in the flag's colour), and the probe. Renders
// on demand.

import {
  AmbientLight,
  BufferAttribute,
  BufferGeometry,
  CapsuleGeometry,
  Color,
  CylinderGeometry,
  DirectionalLight,
  DoubleSide,
  Group,
  InstancedMesh,
  Line,
  Matrix4,
  LineDashedMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshPhongMaterial,
  Object3D,
  PerspectiveCamera,
  Plane,
  Points,
  PointsMaterial,
  Quaternion,
  Raycaster,
  Scene,
  SphereGeometry,
  Vector2,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { organColor, pdColor, rgbHex, type Rgb } from "../lib/colors";
import { boxCenter, boxSize, decodeParts, decodePoints, toBufferGeometry } from "../lib/geometry";
import { FLAG_COLORS, type PoseFlag } from "../lib/fidelity";
import { decodeSurface, surfaceTint } from "../lib/surfaces";
import { tubeArrays } from "../lib/tube";
import type { HeatMap } from "../lib/ports";
import type { Box, PlanResult, SceneGeometry, SceneSources, Vec3 } from "../lib/types";
import { makeAxes } from "./axes";
import { composePng, type SnapshotInfo } from "./snapshot";

export type MarkerName = "entry_point" | "start" | "goal";

export const MARKER_COLORS: Record<MarkerName, number> = { entry_point: 0xffb000, start: 0x3ddc84, goal: 0xff5a5f };

export interface CurveSpec {
  id: string;
  result: PlanResult;
  /** "pd": coloured by the pose's PD on the scale 0..pdMax; else one colour. */
  color: "pd" | Rgb;
  pdMax: number;
  /** Per pose of the trace: the surface check's flag (drawn thicker, in its colour), or null. */
  flags?: (PoseFlag | null)[];
}

export interface ProbeSpec {
  entry: Vec3;
  tip: Vec3;
  shape: string;
  radius: number;
  sides: number;
}

interface OrganEntry {
  mesh: Mesh;
  points: Points | null;
  surface: Mesh | null;
  color: Rgb;
  visible: boolean;
}

const v3 = (p: Vec3) => new Vector3(p[0], p[1], p[2]);

export class Viewer {
  readonly canvas: HTMLCanvasElement;
  private renderer: WebGLRenderer;
  private scene = new Scene();
  private camera = new PerspectiveCamera(40, 1, 0.1, 100000);
  private controls: OrbitControls;
  private organs = new Map<string, OrganEntry>();
  private organGroup = new Group();
  private decor = new Group(); // axes and box
  private markerGroup = new Group();
  private curveGroup = new Group();
  private portGroup = new Group(); // a port search's candidates on the wall
  private surfaceGroup = new Group(); // the organs' true surfaces
  private probeMesh: Mesh | null = null;
  private markers = new Map<MarkerName, Mesh>();
  private bounds: Box | null = null;
  private sceneId: string | null = null;
  private needsRender = false;
  private drawnOnce = false;
  private raycaster = new Raycaster();
  private pickName: MarkerName | null = null;
  private drag: { name: MarkerName; plane: Plane } | null = null;
  private downAt: Vector2 | null = null;
  private boxLines: LineSegments | null = null;
  /** The camera was moved by the user since the last reset (else a resize refits the scene). */
  private userMoved = false;

  /** Called when a marker was set by a pick or moved by a drag (live while dragging). */
  onMarker: (name: MarkerName, p: Vec3, final: boolean) => void = () => {};
  /** Called when pick mode ends (with or without a hit). */
  onPickEnd: (name: MarkerName, hit: boolean) => void = () => {};

  constructor(private container: HTMLElement) {
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: false, alpha: false });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    this.renderer.setClearColor(new Color(0x10151b), 1);
    this.canvas = this.renderer.domElement;
    this.canvas.setAttribute("aria-label", "3D view of the scene: drag to orbit, right-drag or arrow keys to pan, wheel to zoom");
    this.canvas.setAttribute("role", "img");
    container.prepend(this.canvas);
    this.camera.up.set(0, 0, 1); // superior is up
    this.scene.add(new AmbientLight(0xffffff, 1.1));
    const key = new DirectionalLight(0xffffff, 1.6);
    key.position.set(0.3, -1, 0.6);
    this.camera.add(key);
    this.scene.add(this.camera, this.organGroup, this.surfaceGroup, this.decor, this.markerGroup, this.curveGroup, this.portGroup);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.listenToKeyEvents(container);
    this.controls.addEventListener("change", () => this.requestRender());
    this.controls.addEventListener("start", () => (this.userMoved = true));
    new ResizeObserver(() => this.resize()).observe(container);
    // Capture: before OrbitControls' own listener, so a drag on a marker never orbits.
    this.canvas.addEventListener("pointerdown", (e) => this.pointerDown(e), { capture: true });
    this.canvas.addEventListener("pointermove", (e) => this.pointerMove(e));
    this.canvas.addEventListener("pointerup", (e) => this.pointerUp(e));
    this.resize();
  }

  // ---------------------------------------------------------------- rendering

  requestRender(): void {
    if (this.needsRender) return;
    this.needsRender = true;
    requestAnimationFrame(() => {
      this.needsRender = false;
      this.renderer.render(this.scene, this.camera);
      if (this.sceneId && !this.drawnOnce && this.organs.size > 0) {
        this.drawnOnce = true;
        this.container.dataset.drawn = this.sceneId;
      }
    });
  }

  private resize(): void {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, true);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    if (!this.userMoved && this.bounds) this.reset();
    this.requestRender();
  }

  /** The view as a PNG data URL with its legend and scale (rendered first, so it is current). */
  toPng(caption: string, pdMax: number | null, key: Pick<SnapshotInfo, "surfaces" | "flags"> = { surfaces: false, flags: null }): string {
    this.renderer.render(this.scene, this.camera);
    const organs = [...this.organs].map(([name, o]) => ({ name, color: o.color, visible: o.visible }));
    return composePng(this.canvas, { caption, organs, pdMax, ...key });
  }

  // ---------------------------------------------------------------- the scene

  setScene(geometry: SceneGeometry): void {
    this.setSources(null);
    this.clearGroup(this.organGroup);
    this.organs.clear();
    this.drawnOnce = false;
    delete this.container.dataset.drawn;
    this.sceneId = geometry.scene_id;
    this.bounds = geometry.bounds;
    geometry.objects.forEach((obj, i) => {
      const color = organColor(i);
      const mat = new MeshPhongMaterial({
        color: rgbHex(color),
        transparent: true,
        opacity: 0.38,
        depthWrite: false,
        flatShading: true,
        shininess: 30,
        side: DoubleSide,
      });
      const mesh = new Mesh(toBufferGeometry(decodeParts(obj.parts)), mat);
      mesh.name = obj.name;
      mesh.renderOrder = 1;
      this.organGroup.add(mesh);
      this.organs.set(obj.name, { mesh, points: null, surface: null, color, visible: true });
    });
    this.clearGroup(this.decor);
    this.decor.add(makeAxes(geometry.bounds));
    if (this.boxLines) this.decor.add(this.boxLines);
    this.reset();
  }

  clearScene(): void {
    this.setSources(null);
    this.clearGroup(this.organGroup);
    this.organs.clear();
    this.clearGroup(this.decor);
    this.boxLines = null;
    this.sceneId = null;
    this.drawnOnce = false;
    delete this.container.dataset.drawn;
    this.setCurves([]);
    this.setProbe(null);
    this.setMarkers({});
    this.setPorts(null);
    this.requestRender();
  }

  get currentSceneId(): string | null {
    return this.sceneId;
  }

  organColor(name: string): Rgb | undefined {
    return this.organs.get(name)?.color;
  }

  setOrganVisible(name: string, visible: boolean): void {
    const o = this.organs.get(name);
    if (!o) return;
    o.visible = visible;
    o.mesh.visible = visible;
    if (o.points) o.points.visible = visible;
    if (o.surface) o.surface.visible = visible;
    this.requestRender();
  }

  /** Shows the raw points (from a ?points=true geometry), or hides them with null. */
  setPoints(geometry: SceneGeometry | null): void {
    for (const o of this.organs.values()) {
      if (o.points) {
        this.organGroup.remove(o.points);
        o.points.geometry.dispose();
        (o.points.material as PointsMaterial).dispose();
        o.points = null;
      }
    }
    if (geometry) {
      const size = this.bounds ? Math.max(...boxSize(this.bounds)) : 100;
      for (const obj of geometry.objects) {
        const o = this.organs.get(obj.name);
        if (!o) continue;
        const g = new BufferGeometry();
        g.setAttribute("position", new BufferAttribute(decodePoints(obj.parts), 3));
        const pts = new Points(g, new PointsMaterial({ color: rgbHex(o.color), size: size / 400, sizeAttenuation: true }));
        pts.visible = o.visible;
        pts.raycast = () => {}; // points are not a surface to pick
        o.points = pts;
        this.organGroup.add(pts);
      }
    }
    this.requestRender();
  }

  /**
   * Draws each organ's true surface as a wireframe in a paler tint of its
   * colour over its hulls, or removes them with null. The container's
   * data-sources and data-source-triangles count what is drawn.
   */
  setSources(sources: SceneSources | null): void {
    this.clearGroup(this.surfaceGroup);
    for (const o of this.organs.values()) o.surface = null;
    delete this.container.dataset.sources;
    delete this.container.dataset.sourceTriangles;
    if (sources) {
      let triangles = 0;
      for (const obj of sources.objects) {
        const s = decodeSurface(obj);
        const o = this.organs.get(obj.name);
        const g = new BufferGeometry();
        g.setAttribute("position", new BufferAttribute(s.positions, 3));
        g.setIndex(new BufferAttribute(s.indices, 1));
        const color = surfaceTint(o?.color ?? [200, 200, 200]);
        const mesh = new Mesh(g, new MeshBasicMaterial({ color: rgbHex(color), wireframe: true, transparent: true, opacity: 0.7, depthWrite: false }));
        mesh.name = `${obj.name} (true surface)`;
        mesh.renderOrder = 1.5;
        mesh.raycast = () => {}; // picks land on the hulls, the model the planner uses
        mesh.visible = o?.visible ?? true;
        if (o) o.surface = mesh;
        this.surfaceGroup.add(mesh);
        triangles += s.triangles;
      }
      this.container.dataset.sources = String(sources.objects.length);
      this.container.dataset.sourceTriangles = String(triangles);
    }
    this.requestRender();
  }

  /** Back to the anterior view (camera in front, -y, superior up) of the whole scene. */
  reset(): void {
    const b = this.bounds ?? { min: [-100, -100, -100], max: [100, 100, 100] };
    const c = v3(boxCenter(b));
    const size = boxSize(b);
    // The scene's sphere, a little more for the axes at its lower corner.
    const radius = Math.max(1, (Math.hypot(size[0], size[1], size[2]) / 2) * 1.15);
    // Fit the sphere in the narrower of the vertical and horizontal fields of view.
    const vhalf = ((this.camera.fov / 2) * Math.PI) / 180;
    const hhalf = Math.atan(Math.tan(vhalf) * this.camera.aspect);
    const dist = radius / Math.sin(Math.min(vhalf, hhalf));
    this.camera.near = Math.max(0.1, dist / 100);
    this.camera.far = dist * 10;
    this.camera.position.copy(c).add(new Vector3(0.25, -1, 0.35).normalize().multiplyScalar(dist));
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(c);
    this.controls.update();
    this.userMoved = false;
    this.requestRender();
  }

  /** Moves the camera towards (factor < 1) or away from (> 1) the target. */
  zoom(factor: number): void {
    this.userMoved = true;
    const t = this.controls.target;
    this.camera.position.sub(t).multiplyScalar(factor).add(t);
    this.controls.update();
    this.requestRender();
  }

  private get markerRadius(): number {
    const s = this.bounds ? boxSize(this.bounds) : [200, 200, 200];
    return Math.max(1, Math.hypot(s[0], s[1], s[2]) / 110);
  }

  // ---------------------------------------------------------------- set-up

  setMarkers(points: Partial<Record<MarkerName, Vec3 | null>>): void {
    for (const name of ["entry_point", "start", "goal"] as MarkerName[]) {
      const p = points[name];
      let m = this.markers.get(name);
      if (!p) {
        if (m) m.visible = false;
        continue;
      }
      if (!m) {
        m = new Mesh(new SphereGeometry(1, 20, 14), new MeshPhongMaterial({ color: MARKER_COLORS[name], emissive: MARKER_COLORS[name], emissiveIntensity: 0.35 }));
        m.name = name;
        m.renderOrder = 3;
        this.markers.set(name, m);
        this.markerGroup.add(m);
      }
      m.scale.setScalar(this.markerRadius);
      m.position.copy(v3(p));
      m.visible = true;
    }
    this.requestRender();
  }

  setBox(box: Box | null): void {
    if (this.boxLines) {
      this.decor.remove(this.boxLines);
      this.boxLines.geometry.dispose();
      this.boxLines = null;
    }
    if (box) {
      const [a, b] = [box.min, box.max];
      const c: Vec3[] = [
        [a[0], a[1], a[2]], [b[0], a[1], a[2]], [b[0], b[1], a[2]], [a[0], b[1], a[2]],
        [a[0], a[1], b[2]], [b[0], a[1], b[2]], [b[0], b[1], b[2]], [a[0], b[1], b[2]],
      ];
      const edges = [0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7];
      const g = new BufferGeometry();
      g.setAttribute("position", new BufferAttribute(new Float32Array(edges.flatMap((i) => c[i])), 3));
      const lines = new LineSegments(g, new LineDashedMaterial({ color: 0x9fb3c8, dashSize: 6, gapSize: 4 }));
      lines.computeLineDistances();
      lines.raycast = () => {};
      this.boxLines = lines;
      this.decor.add(lines);
    }
    this.requestRender();
  }

  /** The next click on a surface sets `name` (null leaves pick mode). */
  setPickMode(name: MarkerName | null): void {
    this.pickName = name;
    this.canvas.style.cursor = name ? "crosshair" : "";
  }

  get pickMode(): MarkerName | null {
    return this.pickName;
  }

  private ndc(e: PointerEvent): Vector2 {
    const r = this.canvas.getBoundingClientRect();
    return new Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
  }

  private pointerDown(e: PointerEvent): void {
    if (e.button !== 0) return;
    this.downAt = new Vector2(e.clientX, e.clientY);
    if (this.pickName) return;
    this.raycaster.setFromCamera(this.ndc(e), this.camera);
    const visible = [...this.markers.values()].filter((m) => m.visible);
    const hit = this.raycaster.intersectObjects(visible, false)[0];
    if (!hit) return;
    const name = hit.object.name as MarkerName;
    const normal = new Vector3();
    this.camera.getWorldDirection(normal);
    this.drag = { name, plane: new Plane().setFromNormalAndCoplanarPoint(normal, hit.object.position) };
    this.controls.enabled = false;
    this.canvas.setPointerCapture(e.pointerId);
  }

  private pointerMove(e: PointerEvent): void {
    if (!this.drag) return;
    this.raycaster.setFromCamera(this.ndc(e), this.camera);
    const p = new Vector3();
    if (!this.raycaster.ray.intersectPlane(this.drag.plane, p)) return;
    this.markers.get(this.drag.name)!.position.copy(p);
    this.requestRender();
    this.onMarker(this.drag.name, [p.x, p.y, p.z], false);
  }

  private pointerUp(e: PointerEvent): void {
    if (this.drag) {
      const m = this.markers.get(this.drag.name)!;
      const name = this.drag.name;
      this.drag = null;
      this.controls.enabled = true;
      if (this.canvas.hasPointerCapture(e.pointerId)) this.canvas.releasePointerCapture(e.pointerId);
      this.onMarker(name, [m.position.x, m.position.y, m.position.z], true);
      return;
    }
    const moved = this.downAt ? this.downAt.distanceTo(new Vector2(e.clientX, e.clientY)) : 0;
    this.downAt = null;
    if (!this.pickName || moved > 5) return;
    const hit = this.pickSurface(this.ndc(e));
    const name = this.pickName;
    this.setPickMode(null);
    if (hit) this.onMarker(name, hit, true);
    this.onPickEnd(name, hit !== null);
  }

  /** The nearest visible organ surface under a point in normalised device coordinates. */
  pickSurface(ndc: Vector2): Vec3 | null {
    this.raycaster.setFromCamera(ndc, this.camera);
    const meshes = [...this.organs.values()].filter((o) => o.visible).map((o) => o.mesh);
    const hit = this.raycaster.intersectObjects(meshes, false)[0];
    return hit ? [hit.point.x, hit.point.y, hit.point.z] : null;
  }

  // ---------------------------------------------------------------- results

  setCurves(curves: CurveSpec[]): void {
    this.clearGroup(this.curveGroup);
    delete this.container.dataset.flagged;
    const r = this.markerRadius;
    let flagged = 0;
    for (const c of curves) {
      const tips = c.result.trace.map((s) => s.tip);
      const t = tubeArrays(tips, r * 0.45, 10);
      const flags = c.flags && c.flags.length === tips.length ? c.flags : null;
      // A flagged pose's ring twice as wide: the flag shows in its shape, not only its colour.
      flags?.forEach((f, i) => {
        if (!f) return;
        flagged++;
        for (let k = 0; k < t.sides; k++) {
          const o = (i * t.sides + k) * 3;
          for (let d = 0; d < 3; d++) t.positions[o + d] = tips[i][d] + (t.positions[o + d] - tips[i][d]) * 2;
        }
      });
      const g = new BufferGeometry();
      g.setAttribute("position", new BufferAttribute(t.positions, 3));
      g.setAttribute("normal", new BufferAttribute(t.normals, 3));
      g.setIndex(new BufferAttribute(t.indices, 1));
      const colors = new Float32Array(t.positions.length);
      c.result.trace.forEach((s, i) => {
        const flag = flags?.[i];
        const rgb = flag ? FLAG_COLORS[flag] : c.color === "pd" ? pdColor(s.pd, c.pdMax) : c.color;
        for (let k = 0; k < t.sides; k++) colors.set([rgb[0] / 255, rgb[1] / 255, rgb[2] / 255], (i * t.sides + k) * 3);
      });
      g.setAttribute("color", new BufferAttribute(colors, 3));
      const tube = new Mesh(g, new MeshPhongMaterial({ vertexColors: true, shininess: 40 }));
      tube.renderOrder = 2;
      tube.raycast = () => {};
      this.curveGroup.add(tube);

      // The control polygon, dashed, and a small cube per control point.
      const cps = c.result.control_points;
      const pg = new BufferGeometry();
      pg.setAttribute("position", new BufferAttribute(new Float32Array(cps.flat()), 3));
      const polyColor = c.color === "pd" ? 0xdfe7ef : rgbHex(c.color);
      const poly = new Line(pg, new LineDashedMaterial({ color: polyColor, dashSize: r * 1.5, gapSize: r, transparent: true, opacity: 0.85 }));
      poly.computeLineDistances();
      poly.raycast = () => {};
      this.curveGroup.add(poly);
      const cpMat = new MeshBasicMaterial({ color: polyColor });
      const cpGeo = new SphereGeometry(r * 0.55, 10, 8);
      for (const p of cps) {
        const m = new Mesh(cpGeo, cpMat);
        m.position.copy(v3(p));
        m.raycast = () => {};
        this.curveGroup.add(m);
      }
    }
    if (curves.some((c) => c.flags)) this.container.dataset.flagged = String(flagged);
    this.requestRender();
  }

  /**
   * A port search's heat map: a disc-like sphere per candidate in its colour
   * and size, and a white ring around each ranked port. null clears it.
   */
  setPorts(map: HeatMap | null): void {
    this.clearGroup(this.portGroup);
    delete this.container.dataset.ports;
    if (map && map.points.length) {
      const r = this.markerRadius * 1.3;
      const dots = new InstancedMesh(new SphereGeometry(r, 12, 8), new MeshPhongMaterial({ shininess: 20 }), map.points.length);
      const m = new Matrix4();
      map.points.forEach((p, i) => {
        m.makeScale(map.sizes[i], map.sizes[i], map.sizes[i]).setPosition(p[0], p[1], p[2]);
        dots.setMatrixAt(i, m);
        dots.setColorAt(i, new Color(map.colors[i][0] / 255, map.colors[i][1] / 255, map.colors[i][2] / 255));
      });
      dots.raycast = () => {};
      dots.renderOrder = 3;
      this.portGroup.add(dots);
      const ringGeo = new SphereGeometry(r * 1.7, 14, 8);
      const ringMat = new MeshBasicMaterial({ color: 0xffffff, wireframe: true, transparent: true, opacity: 0.55 });
      for (const p of map.top) {
        const ring = new Mesh(ringGeo, ringMat);
        ring.position.copy(v3(p));
        ring.raycast = () => {};
        this.portGroup.add(ring);
      }
      this.container.dataset.ports = String(map.points.length);
    }
    this.requestRender();
  }

  setProbe(spec: ProbeSpec | null): void {
    if (this.probeMesh) {
      this.scene.remove(this.probeMesh);
      this.probeMesh.geometry.dispose();
      this.probeMesh = null;
    }
    if (spec) {
      const a = v3(spec.entry);
      const b = v3(spec.tip);
      const len = Math.max(1e-6, a.distanceTo(b));
      const geo =
        spec.shape === "capsule"
          ? new CapsuleGeometry(spec.radius, len, 6, 24)
          : new CylinderGeometry(spec.radius, spec.radius, len, spec.shape === "prism" ? Math.max(3, spec.sides) : 32, 1);
      const mesh = new Mesh(geo, new MeshPhongMaterial({ color: 0xe8edf2, emissive: 0x303840, shininess: 80, transparent: true, opacity: 0.92 }));
      mesh.position.copy(a).add(b).multiplyScalar(0.5);
      mesh.quaternion.copy(new Quaternion().setFromUnitVectors(new Vector3(0, 1, 0), b.clone().sub(a).normalize()));
      mesh.renderOrder = 4;
      mesh.raycast = () => {};
      this.probeMesh = mesh;
      this.scene.add(mesh);
    }
    this.requestRender();
  }

  private clearGroup(g: Group): void {
    for (const child of [...g.children]) {
      g.remove(child);
      child.traverse((o: Object3D) => {
        const m = o as Mesh;
        if (m.geometry) m.geometry.dispose();
        const mat = m.material as { dispose?: () => void } | undefined;
        if (mat && mat.dispose) mat.dispose();
      });
    }
  }
}


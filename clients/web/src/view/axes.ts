// The patient axes (LPS millimetres): a triad at the scene's lower corner,
// each axis drawn both ways with its two letters, +x Left / -x Right,
// +y Posterior / -y Anterior, +z Superior / -z Inferior.

import { BufferAttribute, BufferGeometry, CanvasTexture, Group, LineSegments, LineBasicMaterial, Sprite, SpriteMaterial, Vector3 } from "three";
import { boxSize } from "../lib/geometry";
import type { Box } from "../lib/types";

export const AXIS_LABELS: { axis: 0 | 1 | 2; plus: string; minus: string; color: number }[] = [
  { axis: 0, plus: "L", minus: "R", color: 0xff7b7b },
  { axis: 1, plus: "P", minus: "A", color: 0x7bff9b },
  { axis: 2, plus: "S", minus: "I", color: 0x7bb8ff },
];

function label(text: string, color: number, size: number): Sprite {
  const c = document.createElement("canvas");
  c.width = c.height = 64;
  const g = c.getContext("2d")!;
  g.fillStyle = "rgba(16, 21, 27, 0.75)";
  g.beginPath();
  g.arc(32, 32, 28, 0, 2 * Math.PI);
  g.fill();
  g.fillStyle = `#${color.toString(16).padStart(6, "0")}`;
  g.font = "bold 40px system-ui, sans-serif";
  g.textAlign = "center";
  g.textBaseline = "middle";
  g.fillText(text, 32, 34);
  const tex = new CanvasTexture(c);
  const s = new Sprite(new SpriteMaterial({ map: tex, depthTest: false, transparent: true }));
  s.scale.setScalar(size);
  s.renderOrder = 10;
  s.raycast = () => {};
  return s;
}

export function makeAxes(bounds: Box): Group {
  const g = new Group();
  g.name = "axes";
  const size = boxSize(bounds);
  const len = Math.max(10, Math.max(...size) * 0.12);
  const origin = new Vector3(bounds.min[0], bounds.min[1], bounds.min[2]).addScalar(-len * 0.6);
  for (const a of AXIS_LABELS) {
    const dir = new Vector3();
    dir.setComponent(a.axis, 1);
    const p = origin.clone().addScaledVector(dir, len);
    const m = origin.clone().addScaledVector(dir, -len * 0.5);
    const geo = new BufferGeometry();
    geo.setAttribute("position", new BufferAttribute(new Float32Array([m.x, m.y, m.z, p.x, p.y, p.z]), 3));
    const line = new LineSegments(geo, new LineBasicMaterial({ color: a.color }));
    line.raycast = () => {};
    g.add(line);
    const plus = label(a.plus, a.color, len * 0.4);
    plus.position.copy(origin.clone().addScaledVector(dir, len * 1.25));
    const minus = label(a.minus, a.color, len * 0.3);
    minus.position.copy(origin.clone().addScaledVector(dir, -len * 0.72));
    g.add(plus, minus);
  }
  return g;
}

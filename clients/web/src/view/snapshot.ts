// The PNG of the view: the rendered 3D canvas with the organ legend, the PD
// colour scale (when a curve is coloured by it), the key of the true surfaces
// and of the surface check's flags (when shown) and a caption drawn on top,
// so the picture explains itself outside the page.

import { rgbCss, scaleColor, type Rgb } from "../lib/colors";
import { FLAG_COLORS, type PoseFlag } from "../lib/fidelity";

export interface SnapshotInfo {
  caption: string;
  organs: { name: string; color: Rgb; visible: boolean }[];
  /** The top of the PD scale, or null when no curve is coloured by PD. */
  pdMax: number | null;
  /** The organs' true surfaces are drawn (as wireframes). */
  surfaces?: boolean;
  /** The surface check's flagged poses on the curve, or null. */
  flags?: Record<PoseFlag, number> | null;
}

export function composePng(gl: HTMLCanvasElement, info: SnapshotInfo): string {
  const c = document.createElement("canvas");
  c.width = gl.width;
  c.height = gl.height;
  const g = c.getContext("2d");
  if (!g) return gl.toDataURL("image/png");
  g.drawImage(gl, 0, 0);
  const s = Math.max(1, gl.width / Math.max(1, gl.clientWidth || gl.width)); // device pixels per CSS pixel
  g.scale(s, s);
  g.font = "12px system-ui, sans-serif";
  g.textBaseline = "middle";
  const cssW = c.width / s;

  const shown = info.organs.filter((o) => o.visible);
  let legendW = 0;
  if (shown.length) {
    const w = 12 + Math.max(...shown.map((o) => g.measureText(o.name).width)) + 30;
    legendW = w;
    const h = 10 + 18 * shown.length;
    g.fillStyle = "rgba(15, 20, 25, 0.85)";
    g.fillRect(8, 8, w, h);
    shown.forEach((o, i) => {
      const y = 8 + 5 + 18 * i + 9;
      g.fillStyle = rgbCss(o.color);
      g.fillRect(16, y - 6, 12, 12);
      g.fillStyle = "#e6edf3";
      g.fillText(o.name, 34, y);
    });
  }

  const cssH = c.height / s;
  // The key's lines, above the PD scale's box at the bottom left.
  const lines: { color: Rgb | null; text: string }[] = [];
  if (info.surfaces) lines.push({ color: null, text: "wireframe: true surface · filled: convex hulls" });
  if (info.flags) {
    lines.push({ color: FLAG_COLORS.phantom, text: `phantom pose (hulls say contact, truly clear): ${info.flags.phantom}` });
    lines.push({ color: FLAG_COLORS.missed, text: `missed pose (truly inside, hulls say clear): ${info.flags.missed}` });
  }
  if (lines.length) {
    const w = 34 + Math.max(...lines.map((l) => g.measureText(l.text).width)) + 10;
    const h = 10 + 18 * lines.length;
    const y0 = cssH - (info.pdMax !== null ? 64 : 10) - h;
    g.fillStyle = "rgba(15, 20, 25, 0.85)";
    g.fillRect(10, y0, w, h);
    lines.forEach((l, i) => {
      const y = y0 + 5 + 18 * i + 9;
      if (l.color) {
        g.fillStyle = rgbCss(l.color);
        g.fillRect(18, y - 4, 12, 8);
      } else {
        g.strokeStyle = "#e6edf3";
        g.lineWidth = 1;
        g.strokeRect(18.5, y - 5.5, 11, 11);
        g.beginPath();
        g.moveTo(18.5, y + 5.5);
        g.lineTo(29.5, y - 5.5);
        g.stroke();
      }
      g.fillStyle = "#e6edf3";
      g.fillText(l.text, 36, y);
    });
  }
  if (info.pdMax !== null) {
    const x = 10, y = cssH - 56, w = 220;
    g.fillStyle = "rgba(15, 20, 25, 0.85)";
    g.fillRect(x, y, w, 46);
    g.fillStyle = "#e6edf3";
    g.fillText("pose PD (stiffness-weighted depth)", x + 8, y + 11);
    for (let i = 0; i < w - 16; i++) {
      g.fillStyle = rgbCss(scaleColor(i / (w - 17)));
      g.fillRect(x + 8 + i, y + 20, 1, 10);
    }
    g.fillStyle = "#b3c0cc";
    g.textAlign = "left";
    g.fillText("0", x + 8, y + 38);
    g.textAlign = "right";
    g.fillText(String(info.pdMax), x + w - 8, y + 38);
    g.textAlign = "left";
  }
  // The caption at the top right, a line per " · " part, each cut to the room beside the legend.
  const room = Math.max(60, cssW - legendW - 28);
  g.fillStyle = "#b3c0cc";
  g.textAlign = "right";
  info.caption.split(" · ").forEach((line, i) => {
    let t = line;
    while (t.length > 4 && g.measureText(t).width > room) t = t.slice(0, -2);
    g.fillText(t === line ? t : t + "…", cssW - 10, 16 + 16 * i);
  });
  return c.toDataURL("image/png");
}

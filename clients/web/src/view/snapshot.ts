// The PNG of the view: the rendered 3D canvas with the organ legend, the PD
// colour scale (when a curve is coloured by it) and a caption drawn on top,
// so the picture explains itself outside the page.

import { rgbCss, scaleColor, type Rgb } from "../lib/colors";

export interface SnapshotInfo {
  caption: string;
  organs: { name: string; color: Rgb; visible: boolean }[];
  /** The top of the PD scale, or null when no curve is coloured by PD. */
  pdMax: number | null;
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

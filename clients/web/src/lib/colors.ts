// Colour scales: the PD scale of the tip curve and its legend, and one
// distinct colour per organ.

export type Rgb = [number, number, number];

/** The PD scale's stops (blue, pale green, pale yellow, orange, red), evenly spaced over 0..1. */
export const PD_STOPS: Rgb[] = [
  [43, 131, 186],
  [171, 221, 164],
  [255, 255, 191],
  [253, 174, 97],
  [215, 25, 28],
];

/** The colour at t in 0..1 (clamped), linear in RGB between stops, rounded to integers. */
export function scaleColor(t: number, stops: Rgb[] = PD_STOPS): Rgb {
  const x = Number.isFinite(t) ? Math.min(1, Math.max(0, t)) : 0;
  const f = x * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(f));
  const w = f - i;
  const a = stops[i], b = stops[i + 1];
  return [0, 1, 2].map((k) => Math.round(a[k] + (b[k] - a[k]) * w)) as Rgb;
}

/** The colour of value v on a scale from 0 to max (max <= 0 maps everything to the first stop). */
export function pdColor(v: number, max: number): Rgb {
  return scaleColor(max > 0 ? v / max : 0);
}

export function rgbCss([r, g, b]: Rgb): string {
  return `rgb(${r}, ${g}, ${b})`;
}

export function rgbHex([r, g, b]: Rgb): number {
  return (r << 16) | (g << 8) | b;
}

/** A CSS linear-gradient of the scale, left to right. */
export function gradientCss(stops: Rgb[] = PD_STOPS): string {
  return `linear-gradient(to right, ${stops.map((s, i) => `${rgbCss(s)} ${(100 * i) / (stops.length - 1)}%`).join(", ")})`;
}

/** Organ colours, distinct and readable on the dark view (Tableau-like 12). */
export const ORGAN_PALETTE: Rgb[] = [
  [230, 120, 100],
  [240, 200, 80],
  [120, 190, 230],
  [150, 210, 120],
  [200, 140, 220],
  [250, 160, 60],
  [100, 210, 190],
  [240, 130, 180],
  [180, 180, 110],
  [140, 160, 250],
  [210, 110, 110],
  [170, 220, 230],
];

export function organColor(index: number): Rgb {
  return ORGAN_PALETTE[((index % ORGAN_PALETTE.length) + ORGAN_PALETTE.length) % ORGAN_PALETTE.length];
}

/** "Nice" upper end for a scale's legend: 1, 2, 2.5 or 5 times a power of ten, at least v. */
export function niceMax(v: number): number {
  if (!(v > 0)) return 1;
  const p = Math.pow(10, Math.floor(Math.log10(v)));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * p >= v * (1 - 1e-12)) return m * p;
  return 10 * p;
}

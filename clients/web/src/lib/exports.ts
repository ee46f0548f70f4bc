// The files a finished plan exports as (GET /v1/plans/{id}/export): what the
// download menu offers, and the file name the server gives each.

export type ExportFormat = "slicer" | "stl" | "csv";

export interface ExportChoice {
  format: ExportFormat;
  label: string;
  suffix: string;
  /** What the file holds, for the button's title. */
  hint: string;
}

export const EXPORT_CHOICES: readonly ExportChoice[] = [
  {
    format: "slicer",
    label: "3D Slicer markups (.mrk.json)",
    suffix: ".mrk.json",
    hint: "The tip path as a curve and the entry point as a point; drop the file on 3D Slicer's window",
  },
  {
    format: "stl",
    label: "Probe's swept volume (.stl)",
    suffix: ".stl",
    hint: "A closed mesh of everything the probe's body covers along the path",
  },
  {
    format: "csv",
    label: "Trace (.csv)",
    suffix: ".csv",
    hint: "One row a pose: u, the tip and each organ's penetration depth",
  },
];

/** The file name of a Content-Disposition header, without any folder in it; `fallback` without one. */
export function attachmentName(disposition: string | null, fallback: string): string {
  const match = /filename="([^"]+)"/.exec(disposition ?? "");
  const name = match ? match[1].split(/[\\/]/).pop() ?? "" : "";
  return name && name !== "." && name !== ".." ? name : fallback;
}

/** "12.3 MB", "48 kB", "512 B". */
export function byteSize(bytes: number): string {
  if (bytes >= 1e6) return `${(bytes / 1e6).toFixed(1)} MB`;
  if (bytes >= 1e3) return `${Math.round(bytes / 1e3)} kB`;
  return `${bytes} B`;
}

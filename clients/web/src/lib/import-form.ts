// The multipart body of POST /v1/scenes:import: a part `manifest` and one
// part per file the manifest names, whose filename is the path it names
// (the browser gives a chosen file's bare name, so it is matched by that).

export function importForm(manifestText: string, files: File[]): FormData {
  const manifest = JSON.parse(manifestText) as { objects?: { mesh?: string; labelmap?: string }[] };
  const paths = new Set<string>();
  for (const o of manifest.objects ?? []) {
    if (o.mesh) paths.add(o.mesh);
    if (o.labelmap) paths.add(o.labelmap);
  }
  const form = new FormData();
  form.append("manifest", new Blob([manifestText], { type: "application/json" }), "manifest.json");
  const byName = new Map<string, File>();
  for (const f of files) {
    byName.set((f as File & { webkitRelativePath?: string }).webkitRelativePath || f.name, f);
    byName.set(f.name, f);
  }
  for (const p of paths) {
    const base = p.split("/").pop()!;
    const f = byName.get(p) ?? byName.get(base);
    // A file the upload lacks is left for the server to name (a 422 at its pointer).
    if (f) form.append("file", f, p);
  }
  return form;
}

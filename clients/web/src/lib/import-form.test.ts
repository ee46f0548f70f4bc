import { describe, expect, it } from "vitest";
import { importForm } from "./import-form";

const manifest = JSON.stringify({
  name: "patient-042",
  objects: [
    { name: "liver", mesh: "meshes/liver.stl", stiffness: 2 },
    { name: "colon", labelmap: "seg.nii.gz", label: 20 },
    { name: "kidney_left", labelmap: "seg.nii.gz", label: "kidney_left" },
  ],
});

describe("importForm", () => {
  it("sends the manifest and each named file once, under the manifest's path", async () => {
    const liver = new File(["solid liver"], "liver.stl");
    const seg = new File([new Uint8Array([1, 2, 3])], "seg.nii.gz");
    const extra = new File(["x"], "notes.txt");
    const form = importForm(manifest, [liver, seg, extra]);
    const parts = [...form.entries()];
    expect(parts.map(([name, v]) => [name, (v as File).name])).toEqual([
      ["manifest", "manifest.json"],
      ["file", "meshes/liver.stl"],
      ["file", "seg.nii.gz"],
    ]);
    expect(await (parts[0][1] as File).text()).toBe(manifest);
    expect(await (parts[1][1] as File).text()).toBe("solid liver");
    expect(new Uint8Array(await (parts[2][1] as File).arrayBuffer())).toEqual(new Uint8Array([1, 2, 3]));
  });
  it("leaves out a file the upload lacks (the server's 422 names it)", () => {
    const form = importForm(manifest, [new File(["s"], "liver.stl")]);
    expect([...form.keys()]).toEqual(["manifest", "file"]);
  });
});

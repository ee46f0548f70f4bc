import { describe, expect, it } from "vitest";
import { attachmentName, byteSize, EXPORT_CHOICES } from "./exports";

describe("exports", () => {
  it("offers the server's three formats, each with its suffix", () => {
    expect(EXPORT_CHOICES.map((c) => [c.format, c.suffix])).toEqual([
      ["slicer", ".mrk.json"],
      ["stl", ".stl"],
      ["csv", ".csv"],
    ]);
  });

  it("takes the file name from Content-Disposition, never a folder", () => {
    const id = "pl_0123456789abcdef0123456789abcdef";
    expect(attachmentName(`attachment; filename="${id}.mrk.json"`, "x")).toBe(`${id}.mrk.json`);
    expect(attachmentName('attachment; filename="../../etc/passwd"', "x")).toBe("passwd");
    expect(attachmentName('attachment; filename=".."', "x")).toBe("x");
    expect(attachmentName(null, "fallback.csv")).toBe("fallback.csv");
  });

  it("writes sizes for people", () => {
    expect(byteSize(512)).toBe("512 B");
    expect(byteSize(48_400)).toBe("48 kB");
    expect(byteSize(11_901_884)).toBe("11.9 MB");
  });
});

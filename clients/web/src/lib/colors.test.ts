import { describe, expect, it } from "vitest";
import { gradientCss, niceMax, organColor, ORGAN_PALETTE, pdColor, rgbHex, scaleColor } from "./colors";

describe("scaleColor", () => {
  it("gives the stops at their positions", () => {
    expect(scaleColor(0)).toEqual([43, 131, 186]);
    expect(scaleColor(0.25)).toEqual([171, 221, 164]);
    expect(scaleColor(0.5)).toEqual([255, 255, 191]);
    expect(scaleColor(0.75)).toEqual([253, 174, 97]);
    expect(scaleColor(1)).toEqual([215, 25, 28]);
  });
  it("interpolates linearly between stops", () => {
    // halfway between stop 0 and 1: (43+171)/2, (131+221)/2, (186+164)/2
    expect(scaleColor(0.125)).toEqual([107, 176, 175]);
    // 0.9 is 60 % from stop 3 to stop 4: 253-0.6*38, 174-0.6*149, 97-0.6*69
    expect(scaleColor(0.9)).toEqual([230, 85, 56]);
  });
  it("clamps outside 0..1 and maps NaN to the start", () => {
    expect(scaleColor(-3)).toEqual([43, 131, 186]);
    expect(scaleColor(7)).toEqual([215, 25, 28]);
    expect(scaleColor(NaN)).toEqual([43, 131, 186]);
  });
});

describe("pdColor", () => {
  it("scales a PD by the maximum", () => {
    expect(pdColor(5, 10)).toEqual([255, 255, 191]);
    expect(pdColor(20, 10)).toEqual([215, 25, 28]);
    expect(pdColor(3, 0)).toEqual([43, 131, 186]);
  });
});

describe("helpers", () => {
  it("packs hex and writes the gradient", () => {
    expect(rgbHex([255, 16, 1])).toBe(0xff1001);
    expect(gradientCss([[0, 0, 0], [255, 255, 255]])).toBe("linear-gradient(to right, rgb(0, 0, 0) 0%, rgb(255, 255, 255) 100%)");
  });
  it("cycles organ colours", () => {
    expect(organColor(ORGAN_PALETTE.length + 1)).toEqual(ORGAN_PALETTE[1]);
  });
  it("rounds a legend's end up to 1, 2, 2.5 or 5 times a power of ten", () => {
    expect(niceMax(0)).toBe(1);
    expect(niceMax(1)).toBe(1);
    expect(niceMax(1.3)).toBe(2);
    expect(niceMax(2.2)).toBe(2.5);
    expect(niceMax(37)).toBe(50);
    expect(niceMax(0.07)).toBeCloseTo(0.1, 12);
  });
});

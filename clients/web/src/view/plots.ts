// The two plots (uPlot): best cost against evaluations, and PD along u
// stacked by organ with a marker at the probe's u.

import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import { rgbCss, type Rgb } from "../lib/colors";
import type { StackedPd } from "../lib/plotdata";

const AXIS = { stroke: "#b3c0cc", grid: { stroke: "#2a3441", width: 1 }, ticks: { stroke: "#34414f", width: 1 } };

function widthOf(el: HTMLElement): number {
  return Math.max(200, Math.floor(el.clientWidth || el.parentElement?.clientWidth || 340));
}

abstract class Plot {
  protected plot: uPlot | null = null;
  private ro: ResizeObserver;
  constructor(protected el: HTMLElement, protected height: number) {
    this.ro = new ResizeObserver(() => {
      if (this.plot) this.plot.setSize({ width: widthOf(this.el), height: this.height });
    });
    this.ro.observe(el);
  }
  destroy(): void {
    this.plot?.destroy();
    this.plot = null;
  }
}

export class ConvergencePlot extends Plot {
  private budget = 0;
  private positive = false;

  constructor(el: HTMLElement) {
    super(el, 150);
  }

  /** Redraws with these points; the x axis spans 0..budget (or the data). */
  set(evaluations: number[], costs: number[], budget: number): void {
    const data: uPlot.AlignedData = [evaluations, costs];
    const positive = costs.length > 0 && costs.every((c) => c > 0);
    if (this.plot && budget === this.budget && positive === this.positive) {
      this.plot.setData(data);
      return;
    }
    this.budget = budget;
    this.positive = positive;
    this.destroy();
    const opts: uPlot.Options = {
      width: widthOf(this.el),
      height: this.height,
      legend: { show: false },
      cursor: { drag: { x: false, y: false } },
      scales: {
        x: { time: false, range: (_u, min, max) => [0, Math.max(budget, max || 1, min)] },
        // A log scale once every cost is above 0: the first cost is often far above the rest.
        y: positive ? { distr: 3 } : {},
      },
      axes: [
        { ...AXIS, label: "evaluations", labelSize: 18, size: 34 },
        { ...AXIS, label: "best cost", labelSize: 18, size: 54 },
      ],
      series: [{}, { label: "best cost", stroke: "#5cb8ff", width: 2, paths: uPlot.paths.stepped!({ align: 1 }), points: { show: false } }],
    };
    this.plot = new uPlot(opts, data, this.el);
  }
}

export class PdPlot extends Plot {
  private markerU: number | null = null;

  constructor(el: HTMLElement) {
    super(el, 190);
  }

  set(data: StackedPd, colors: Rgb[]): void {
    this.destroy();
    // Bands drawn top first, each filled down to 0, so the lower ones cover
    // the rest: the visible part of each is its organ's share.
    const order = data.names.map((_, k) => k).reverse();
    const series: uPlot.Series[] = [{ label: "u" }];
    const columns: number[][] = [data.u];
    for (const k of order) {
      series.push({ label: data.names[k], stroke: rgbCss(colors[k]), fill: rgbCss(colors[k]), width: 1, points: { show: false } });
      columns.push(data.stacked[k]);
    }
    series.push({ label: "pose PD", stroke: "#e6edf3", width: 1.5, dash: [4, 3], points: { show: false } });
    columns.push(data.pd);
    const opts: uPlot.Options = {
      width: widthOf(this.el),
      height: this.height,
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: false, range: [0, 1] }, y: { range: (_u, _min, max) => [0, max > 0 ? max * 1.05 : 1] } },
      axes: [
        { ...AXIS, label: "u (along the path)", labelSize: 18, size: 34 },
        { ...AXIS, label: "stiffness × depth", labelSize: 18, size: 50 },
      ],
      series,
      hooks: { draw: [(u) => this.drawMarker(u)] },
    };
    this.plot = new uPlot(opts, columns as uPlot.AlignedData, this.el);
  }

  setMarker(u: number | null): void {
    this.markerU = u;
    this.plot?.redraw(false, false);
  }

  private drawMarker(u: uPlot): void {
    if (this.markerU === null) return;
    const x = u.valToPos(this.markerU, "x", true);
    const ctx = u.ctx;
    ctx.save();
    ctx.strokeStyle = "#ffb000";
    ctx.lineWidth = 2 * devicePixelRatio;
    ctx.beginPath();
    ctx.moveTo(x, u.bbox.top);
    ctx.lineTo(x, u.bbox.top + u.bbox.height);
    ctx.stroke();
    ctx.restore();
  }
}

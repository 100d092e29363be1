import type uPlot from 'uplot';
import type { PlotMark, PlotSnapshot } from '../../app/hookSnapshots';
import { element, followPointer } from '../dom';
import { lineSwatch } from './lineSwatch';
import { plotLibrary } from './plotLibrary';

export type { PlotMark };

/** One plotted line: its name (for the hook), colour, dash pattern (CSS px) and values. */
export interface PlotSeries {
  readonly label: string;
  readonly css: string;
  readonly dash: readonly number[];
  readonly width: number;
  readonly values: Float64Array;
}

/** The axes' look on the dark panels (shared with the basis plot). */
export const PLOT_AXIS = { stroke: '#a5b0c2', grid: { stroke: 'rgba(255,255,255,0.07)', width: 1 }, ticks: { stroke: 'rgba(255,255,255,0.18)', width: 1, size: 4 }, font: '11px system-ui, sans-serif' };
const MARK_COLORS: Readonly<Record<PlotMark['kind'], string>> = { C0: '#ff6b6b', G1: '#ffb547', C1: '#f0e442', step: '#ff6b6b' };
const HEIGHT = 88;
/** Room above a numbered plot for the key numbers (k1, k2, …). */
const TOP_AXIS = 16;
/** Space kept between two badges (CSS pixels). */
const BADGE_GAP = 4;

/**
 * A small uPlot of one quantity against time: several series (with a legend when asked), the keys as thin vertical
 * lines (numbered k1, k2, … above the top plot), badges at the keys saying what jumps, and the playhead as a line on
 * top (moved without redrawing). Pressing or dragging on it seeks the playhead.
 */
export class MotionPlot {
  readonly root = element('section', 'motion-plot');
  private readonly title = element('span', 'plot-title');
  private readonly readout = element('span', 'plot-value');
  private readonly legend = element('span', 'plot-series-legend');
  private numbered = false;
  private readonly canvas = element('div', 'plot-canvas');
  private readonly playhead = element('div', 'plot-playhead');
  private plot: uPlot | null = null;
  /** What setData asked for last (drawn once uPlot is there). */
  private data: uPlot.AlignedData | null = null;
  private signature = '';
  private series: readonly PlotSeries[] = [];
  private keyTimes: readonly number[] = [];
  private marks: readonly PlotMark[] = [];
  /** What the last drawing wrote: the badges' texts and the key numbers (for the test hook). */
  private readonly badgeTexts: string[] = [];
  private readonly keyNumbers: string[] = [];
  /** Where each of the two badge rows ends (device pixels), while the badges are drawn. */
  private readonly rowEnds = [-Infinity, -Infinity];
  private width = 320;
  private time = NaN;

  constructor(parent: HTMLElement, private readonly options: { zeroBased: boolean; numbered?: boolean; seek: (time: number) => void }) {
    this.numbered = options.numbered ?? false;
    const header = element('header', 'plot-header');
    this.legend.hidden = true;
    header.append(this.title, this.legend, this.readout);
    this.root.append(header, this.canvas);
    parent.append(this.root);
  }

  setTitle(title: string): void {
    this.title.textContent = title;
  }

  /** Shows or hides the plot (an example shows only the plots it is about). */
  setShown(shown: boolean): void {
    this.root.hidden = !shown;
  }

  get shown(): boolean {
    return !this.root.hidden;
  }

  /** Numbers the keys above the plot (the top plot shown); takes effect with the next setData. */
  setNumbered(numbered: boolean): void {
    this.numbered = numbered;
  }

  /** A legend of the series by name (x, y, z), each with its line. */
  setLegend(items: readonly { label: string; css: string; dash: readonly number[] }[]): void {
    this.legend.replaceChildren(...items.map((item) => {
      const entry = element('span', 'plot-series-entry');
      entry.append(lineSwatch(item.css, item.dash, 'swatch-line short'), item.label);
      return entry;
    }));
    this.legend.hidden = items.length === 0;
  }

  /** The current value next to the title. */
  setReadout(text: string): void {
    if (this.readout.textContent !== text) this.readout.textContent = text;
  }

  /** Plots `series` over the first `count` times of `x`; key lines at `keyTimes`, badges `marks`. */
  setData(x: Float64Array, count: number, series: readonly PlotSeries[], keyTimes: readonly number[], marks: readonly PlotMark[]): void {
    this.series = series;
    this.keyTimes = keyTimes;
    this.marks = marks;
    this.data = [x.subarray(0, count), ...series.map((s) => s.values.subarray(0, count))];
    this.draw();
  }

  /** Draws the latest data, once uPlot's code has come (fetched on the first drawing). */
  private draw(): void {
    const library = plotLibrary.loaded;
    const data = this.data;
    if (!data) return;
    if (!library) {
      void plotLibrary.load().then((loaded) => loaded && this.draw());
      return;
    }
    const signature = `${this.numbered};` + this.series.map((s) => `${s.label}|${s.css}|${s.dash.join(',')}|${s.width}`).join(';');
    if (this.plot && signature === this.signature) {
      this.plot.setData(data);
    } else {
      this.plot?.destroy();
      this.signature = signature;
      this.plot = this.create(library, data);
    }
    // uPlot rescales in a microtask: place the playhead on the new scale once it is there.
    queueMicrotask(() => this.placePlayhead());
  }

  /** Moves the playhead line (no canvas redraw). */
  setTime(time: number): void {
    this.time = time;
    this.placePlayhead();
  }

  setWidth(width: number): void {
    this.width = width;
    this.plot?.setSize({ width, height: HEIGHT });
    this.placePlayhead();
  }

  /** What is drawn: series names with their value ranges, and the badges (for the test hook). */
  describe(): PlotSnapshot {
    const count = this.plot ? this.plot.data[0].length : 0;
    return {
      series: this.series.map((s) => {
        const v = s.values.subarray(0, count);
        let min = Infinity, max = -Infinity, sum = 0;
        for (const y of v) {
          min = Math.min(min, y);
          max = Math.max(max, y);
          sum += y;
        }
        return { label: s.label, count, min, max, sum };
      }),
      marks: [...this.marks],
      badges: [...this.badgeTexts],
      keyNumbers: [...this.keyNumbers],
      shown: this.shown,
      numbered: this.numbered,
    };
  }

  private create(library: typeof uPlot, data: uPlot.AlignedData): uPlot {
    const zero = this.options.zeroBased;
    const plot = new library({
      width: this.width,
      height: HEIGHT,
      legend: { show: false },
      padding: [this.numbered ? TOP_AXIS : 8, 8, 0, 0],
      cursor: { x: true, y: false, points: { show: false }, drag: { x: false, y: false } },
      scales: {
        x: { time: false },
        y: zero ? { range: (_u, _min, max) => [0, max > 1e-9 ? max * 1.12 : 1] } : {},
      },
      axes: [
        { ...PLOT_AXIS, size: 22, space: 40 },
        { ...PLOT_AXIS, size: 46, space: 22 },
      ],
      series: [{}, ...this.series.map((s) => ({ label: s.label, stroke: s.css, width: s.width, dash: [...s.dash], points: { show: false } }))],
      hooks: { draw: [(u: uPlot) => this.drawKeys(u)] },
    }, data, this.canvas);
    plot.over.append(this.playhead);
    plot.over.addEventListener('pointerdown', (e) => this.scrub(plot, e));
    return plot;
  }

  /** Seeks to the pointer's time, and keeps seeking while it is dragged. */
  private scrub(plot: uPlot, down: PointerEvent): void {
    const seek = (e: PointerEvent) => this.options.seek(plot.posToVal(e.clientX - plot.over.getBoundingClientRect().left, 'x'));
    seek(down);
    followPointer(plot.over, down, seek, () => {});
  }

  private placePlayhead(): void {
    const plot = this.plot;
    if (!plot || !Number.isFinite(this.time)) return;
    const x = plot.valToPos(this.time, 'x');
    this.playhead.style.transform = `translateX(${x.toFixed(1)}px)`;
  }

  /** Thin lines at the keys (numbered k1, k2, … above the top plot) and a badge where the motion jumps. */
  private drawKeys(u: uPlot): void {
    const { ctx, bbox } = u;
    const ratio = devicePixelRatio;
    ctx.save();
    ctx.lineWidth = ratio;
    ctx.font = `${11 * ratio}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    this.keyNumbers.length = 0;
    let numberedTo = -Infinity;
    this.keyTimes.forEach((time, i) => {
      const x = Math.round(u.valToPos(time, 'x', true)) + 0.5;
      ctx.strokeStyle = 'rgba(220,230,245,0.28)';
      ctx.setLineDash([3 * ratio, 3 * ratio]);
      ctx.beginPath();
      ctx.moveTo(x, bbox.top);
      ctx.lineTo(x, bbox.top + bbox.height);
      ctx.stroke();
      if (!this.numbered) return;
      // Numbers that would touch the one before are left out (a thousand keys): the lines stay.
      const text = `k${i + 1}`;
      const half = ctx.measureText(text).width / 2;
      if (Math.min(x, ctx.canvas.width - half - ratio) - half < numberedTo + 4 * ratio) return;
      // The last number stays inside the canvas.
      const at = Math.min(x, ctx.canvas.width - half - ratio);
      numberedTo = at + half;
      ctx.fillStyle = 'rgba(220,230,245,0.8)';
      ctx.fillText(text, at, bbox.top - 2 * ratio);
      this.keyNumbers.push(text);
    });
    ctx.setLineDash([]);
    this.badgeTexts.length = 0;
    this.rowEnds.fill(-Infinity);
    for (const mark of this.marks) this.drawBadge(u, mark);
    ctx.restore();
  }

  /**
   * Draws the badge in words; where they would run into the badge before, its class alone; where that would too,
   * the class a row lower; where both rows are taken, the line alone.
   */
  private drawBadge(u: uPlot, mark: PlotMark): void {
    const { ctx, bbox } = u;
    const ratio = devicePixelRatio;
    const x = u.valToPos(mark.time, 'x', true);
    const color = MARK_COLORS[mark.kind];
    ctx.strokeStyle = color;
    ctx.lineWidth = 2 * ratio;
    ctx.beginPath();
    ctx.moveTo(x, bbox.top);
    ctx.lineTo(x, bbox.top + bbox.height);
    ctx.stroke();
    ctx.font = `700 ${11 * ratio}px system-ui, sans-serif`;
    const place = (text: string) => {
      const w = ctx.measureText(text).width + 8 * ratio;
      return { text, w, left: Math.min(Math.max(x - w / 2, bbox.left), bbox.left + bbox.width - w) };
    };
    const h = 15 * ratio;
    const gap = BADGE_GAP * ratio;
    let badge = place(mark.text);
    let row = 0;
    if (badge.left < this.rowEnds[0] + gap) badge = place(mark.short);
    if (badge.left < this.rowEnds[0] + gap) row = 1;
    if (row === 1 && badge.left < this.rowEnds[1] + gap) return;
    this.rowEnds[row] = badge.left + badge.w;
    const top = bbox.top + (2 * ratio) + row * (h + 2 * ratio);
    ctx.fillStyle = color;
    ctx.beginPath();
    ctx.roundRect(badge.left, top, badge.w, h, 4 * ratio);
    ctx.fill();
    ctx.fillStyle = '#10141b';
    ctx.textBaseline = 'middle';
    ctx.fillText(badge.text, badge.left + badge.w / 2, top + h / 2 + 0.5 * ratio);
    this.badgeTexts.push(badge.text);
  }
}

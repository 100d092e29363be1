import type uPlot from 'uplot';
import type { BasisSnapshot } from '../../app/hookSnapshots';
import { bernsteinBasis, bsplineBasis, hermiteBasis } from '../../core/basis';
import type { PositionMethod } from '../../core/types';
import type { ConstructionState } from '../../scene/ConstructionOverlay';
import { element } from '../dom';
import { plotLibrary } from './plotLibrary';
import { PLOT_AXIS } from './MotionPlot';
import { BASIS_STYLES as WEIGHT_STYLES } from '../../scene/methodStyles';
import { weightText } from '../../scene/weightText';
import type { Localizer } from '../strings';

const SAMPLES = 101;
const WIDTH = 330;
const HEIGHT = 112;

/** Which basis a method draws: its functions of the parameter, and how many. */
function basisOf(method: PositionMethod, degree: number): { count: number; at: (out: Float64Array, u: number) => void } {
  switch (method) {
    case 'hermite': return { count: 4, at: (out, u) => hermiteBasis(out, u) };
    case 'bspline':
    case 'bspline-interpolating': return { count: 4, at: (out, u) => bsplineBasis(out, u) };
    case 'linear': return { count: 2, at: (out, u) => bernsteinBasis(out, 1, u) };
    case 'bezier': return { count: degree + 1, at: (out, u) => bernsteinBasis(out, degree, u) };
  }
}

/**
 * The basis functions of the current method over its parameter (s, or u over a Bézier group), with the current
 * parameter as a line, a dot on each function, and the weight each key (or control point, or tangent) gets now.
 */
export class BasisPlot {
  readonly root = element('section', 'basis-plot');
  private readonly caption = element('p', 'basis-caption');
  private readonly canvas = element('div', 'plot-canvas');
  private readonly chips = element('div', 'weight-chips');
  private readonly cursor = element('div', 'plot-playhead');
  private readonly dots: HTMLElement[] = WEIGHT_STYLES.map((s) => {
    const dot = element('div', 'basis-dot');
    dot.style.background = s.css;
    return dot;
  });
  private plot: uPlot | null = null;
  /** What the plot shows: the method, the Bézier group's degree, and its basis. */
  private method: PositionMethod | null = null;
  private degree = 0;
  private basis: ReturnType<typeof basisOf> | null = null;
  private readonly values = new Float64Array(4);
  private u = 0;

  constructor(parent: HTMLElement, private readonly localizer: Localizer) {
    this.root.append(this.caption, this.canvas, this.chips);
    parent.append(this.root);
  }

  /** Shows `method`'s basis and marks the construction's parameter and weights. */
  update(method: PositionMethod, state: ConstructionState, keyCount: number): void {
    const library = plotLibrary.loaded;
    if (!library) {
      // uPlot's code comes with the first plot drawn; this view is brought up to date when it is here.
      void plotLibrary.load().then((loaded) => loaded && this.update(method, state, keyCount));
      return;
    }
    if (method !== this.method || state.degree !== this.degree || !this.plot) this.rebuild(library, method, state.degree);
    const basis = this.basis!;
    this.u = state.u;
    basis.at(this.values, state.u);
    this.place();
    this.caption.textContent = this.localizer.t(method === 'bezier' ? 'basis.captionU' : 'basis.captionS', { value: state.u.toFixed(2) });
    this.writeChips(method, state, keyCount, basis.count);
  }

  /** Puts the parameter's line and the dots on the functions at u. */
  private place(): void {
    const plot = this.plot!;
    const x = plot.valToPos(this.u, 'x');
    this.cursor.style.transform = `translateX(${x.toFixed(1)}px)`;
    for (let k = 0; k < this.dots.length; k++) {
      const dot = this.dots[k];
      dot.hidden = k >= this.basis!.count;
      if (!dot.hidden) dot.style.transform = `translate(${x.toFixed(1)}px, ${plot.valToPos(this.values[k], 'y').toFixed(1)}px)`;
    }
  }

  /** The functions drawn and the weights shown (for the test hook). */
  describe(): BasisSnapshot {
    return { functions: this.plot ? this.plot.series.length - 1 : 0, weights: [...this.chips.children].map((c) => c.textContent ?? '') };
  }

  private rebuild(library: typeof uPlot, method: PositionMethod, degree: number): void {
    const basis = basisOf(method, degree);
    this.method = method;
    this.degree = degree;
    this.basis = basis;
    const u = new Float64Array(SAMPLES);
    const columns = Array.from({ length: basis.count }, () => new Float64Array(SAMPLES));
    const w = new Float64Array(4);
    for (let i = 0; i < SAMPLES; i++) {
      u[i] = i / (SAMPLES - 1);
      basis.at(w, u[i]);
      for (let k = 0; k < basis.count; k++) columns[k][i] = w[k];
    }
    this.plot?.destroy();
    const hermite = method === 'hermite';
    this.plot = new library({
      width: WIDTH,
      height: HEIGHT,
      legend: { show: false },
      cursor: { show: false },
      scales: { x: { time: false, range: [0, 1] }, y: { range: hermite ? [-0.2, 1.05] : [0, 1.05] } },
      axes: [{ ...PLOT_AXIS, size: 22 }, { ...PLOT_AXIS, size: 36 }],
      series: [{}, ...columns.map((_, k) => ({ stroke: WEIGHT_STYLES[k].css, width: 2.5, dash: [...WEIGHT_STYLES[k].dash], points: { show: false } }))],
    }, [u, ...columns], this.canvas);
    this.plot.over.append(this.cursor, ...this.dots);
    // uPlot sets its scales in a microtask: until then it cannot place a value.
    queueMicrotask(() => this.place());
  }

  /** One chip per weight: what it weighs (key n, control point Cn, tangent n, a phantom) and its value now. */
  private writeChips(method: PositionMethod, state: ConstructionState, keyCount: number, count: number): void {
    const t = this.localizer.t.bind(this.localizer);
    while (this.chips.children.length < count) this.chips.append(element('span', 'weight-chip'));
    for (let k = 0; k < this.chips.children.length; k++) {
      const el = this.chips.children[k] as HTMLElement;
      el.hidden = k >= count;
      if (el.hidden) continue;
      const index = method === 'hermite' ? state.firstKey + (k % 2) : state.firstKey + k;
      const name = method === 'hermite' && k >= 2 ? t('basis.tangent', { n: index + 1 })
        : index < 0 || index >= keyCount ? t('basis.phantom')
          : method === 'bspline-interpolating' ? t('basis.control', { n: index + 1 })
            : t('basis.key', { n: index + 1 });
      el.style.setProperty('--weight-color', WEIGHT_STYLES[k].css);
      const text = `${name}  ${weightText(this.values[k])}`;
      if (el.textContent !== text) el.textContent = text;
    }
  }
}

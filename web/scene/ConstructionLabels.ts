import { Vector3, type Camera } from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { LABEL_GAP } from './LabelDeclutter';
import type { FixedBoxes } from './TagPlacement';

/** Measured text runs a little narrower than the page draws it (tabular digits, hinting): keep a margin. */
const WIDTH_MARGIN = 1.04;
/** Texts measured in one font before the cache starts over (the values change as the playhead moves). */
const MAX_MEASURED = 512;

/** The construction's points as ConstructionOverlay draws them. */
export interface LabelledPoints {
  readonly shownPoints: readonly CSS2DObject[];
  readonly shownPointCount: number;
}

/** Where a kind of point's text box sits from the point (its marker's half size, the text's offset) and its font. */
interface TextPlace {
  readonly left: number;
  readonly top: number;
  readonly padding: number;
  readonly height: number;
  readonly font: string;
}

/**
 * The construction's values (a point's text, drawn beside its marker by the stylesheet's ::after) as fixed boxes on
 * screen for TagPlacement: the key labels give way to them and compare mode's tags rise over them. Projected
 * every frame (the playhead moves the points); each text is measured with a canvas in the font the stylesheet gives
 * it, read per kind of point when presentation mode may have changed it, so that playing forces no page layout.
 * A value that would meet one before it (a tangent's tip near its key, where both show a weight) rises over it
 * (`--value-lift` on its point, written only when it changes).
 */
export class ConstructionLabels implements FixedBoxes {
  x = new Float64Array(0);
  y = new Float64Array(0);
  width = new Float64Array(0);
  height = new Float64Array(0);
  count = 0;
  /** Each kind of point's text place, by the marker's class list. */
  private readonly places = new Map<string, TextPlace>();
  /** Text widths, by font, then by text (no key built per lookup: this runs for every point every frame). */
  private readonly widths = new Map<string, Map<string, number>>();
  private fontSize = '';
  /** Whether every shown text had its place at the last projection (one the label renderer has not drawn yet has none). */
  private placedAll = true;
  /** How far each point's text is raised now (CSS pixels), as last written to its element. */
  private lifts = new Float64Array(0);
  private context: CanvasRenderingContext2D | null = null;
  private readonly point = new Vector3();

  constructor(private readonly construction: LabelledPoints) {}

  /** Puts each shown point's text box where `camera` shows it in a view of width × height; returns whether any moved. */
  project(camera: Camera, width: number, height: number): boolean {
    const points = this.construction.shownPoints;
    const count = this.construction.shownPointCount;
    this.reserve(count);
    let moved = count !== this.count;
    this.count = count;
    this.placedAll = true;
    for (let i = 0; i < count; i++) {
      const p = points[i];
      const text = p.element.dataset.label ?? '';
      const place = text === '' ? null : this.placeOf(p.element);
      if (text !== '' && !place) this.placedAll = false;
      let x = NaN;
      let y = NaN;
      let w = 0;
      let h = 0;
      const v = place && p.getWorldPosition(this.point).project(camera);
      // As the label renderer draws it: only between the near and far planes.
      let lift = 0;
      if (place && v && v.z >= -1 && v.z <= 1) {
        w = this.textWidth(place.font, text) + place.padding;
        h = place.height;
        x = ((v.x + 1) / 2) * width + place.left + w / 2;
        const hanging = ((1 - v.y) / 2) * height + place.top + h;
        y = this.clearOfEarlier(i, x, hanging, w / 2, h);
        lift = hanging - y;
      }
      this.lift(p.element, i, lift);
      if (!Object.is(x, this.x[i]) || !Object.is(y, this.y[i]) || w !== this.width[i]) moved = true;
      this.x[i] = x;
      this.y[i] = y;
      this.width[i] = w;
      this.height[i] = h;
    }
    return moved;
  }

  /** The bottom, from `bottom` up, at which text `i` (centred at x) meets none of the texts before it. */
  private clearOfEarlier(i: number, x: number, bottom: number, half: number, height: number): number {
    // Each step puts it above the text met, so that one is never met again: at most one step per earlier text.
    for (let j = this.earlierMet(i, x, bottom, half, height); j >= 0; j = this.earlierMet(i, x, bottom, half, height)) {
      bottom = this.y[j] - this.height[j] - LABEL_GAP;
    }
    return bottom;
  }

  /** An earlier text that a box centred at x (half width `half`), bottom at `bottom`, meets; -1 if none. */
  private earlierMet(i: number, x: number, bottom: number, half: number, height: number): number {
    for (let j = 0; j < i; j++) {
      if (Number.isNaN(this.x[j])) continue;
      if (bottom - height < this.y[j] && this.y[j] - this.height[j] < bottom && Math.abs(x - this.x[j]) < half + this.width[j] / 2 + LABEL_GAP) return j;
    }
    return -1;
  }

  /** Raises point `i`'s text by `lift` CSS pixels (its style is written only when that changes). */
  private lift(element: HTMLElement, i: number, lift: number): void {
    if (lift === this.lifts[i]) return;
    this.lifts[i] = lift;
    if (lift === 0) element.style.removeProperty('--value-lift');
    else element.style.setProperty('--value-lift', `${lift}px`);
  }

  /** False while a shown text could not be placed (its point not drawn yet): the next frame projects it again. */
  get measured(): boolean {
    return this.placedAll;
  }

  /** Reads the texts' size anew (after a view change: presentation mode may change it); a new one has every kind read again. */
  readFont(): void {
    const element = this.construction.shownPoints.find((p) => p.element.isConnected)?.element;
    if (!element) return;
    const size = getComputedStyle(element, '::after').fontSize;
    if (size === this.fontSize) return;
    this.fontSize = size;
    this.places.clear();
  }

  /** The text place of points of `element`'s kind, read from the stylesheet the first time; null while not styled. */
  private placeOf(element: HTMLElement): TextPlace | null {
    const known = this.places.get(element.className);
    if (known) return known;
    if (!element.isConnected) return null;
    const marker = getComputedStyle(element);
    const text = getComputedStyle(element, '::after');
    const size = parseFloat(text.fontSize);
    if (!(size > 0)) return null;
    const px = (value: string) => parseFloat(value) || 0;
    const place: TextPlace = {
      // The marker is centred on the point (the label renderer's centre, 0.5 0.5); the text is placed from its corner.
      left: px(text.left) - px(marker.width) / 2,
      top: px(text.top) - px(marker.height) / 2,
      padding: px(text.paddingLeft) + px(text.paddingRight) + 1,
      height: (text.lineHeight === 'normal' ? size * 1.25 : px(text.lineHeight)) + px(text.paddingTop) + px(text.paddingBottom),
      font: `${text.fontStyle} ${text.fontWeight} ${text.fontSize} ${text.fontFamily}`,
    };
    this.places.set(element.className, place);
    return place;
  }

  private textWidth(font: string, text: string): number {
    let inFont = this.widths.get(font);
    const known = inFont?.get(text);
    if (known !== undefined) return known;
    this.context ??= document.createElement('canvas').getContext('2d');
    if (!this.context) return 0;
    this.context.font = font;
    const width = this.context.measureText(text).width * WIDTH_MARGIN;
    if (!inFont) this.widths.set(font, (inFont = new Map()));
    if (inFont.size >= MAX_MEASURED) inFont.clear();
    inFont.set(text, width);
    return width;
  }

  private reserve(count: number): void {
    if (this.x.length >= count) return;
    const size = Math.max(count, 2 * this.x.length);
    this.x = new Float64Array(size);
    this.y = new Float64Array(size);
    this.width = new Float64Array(size);
    this.height = new Float64Array(size);
    const lifts = new Float64Array(size);
    lifts.set(this.lifts);
    this.lifts = lifts;
  }
}

import { Vector3, type Camera } from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { LABEL_FULL, LABEL_HIDDEN, LabelDeclutter } from './LabelDeclutter';

/** Measured text runs a little narrower than the page draws it (tabular digits, hinting): keep a margin. */
const WIDTH_MARGIN = 1.04;

/**
 * Keeps the key labels from overlapping: projects each label's anchor, measures its text (with a canvas, so no page
 * layout is forced), and lets LabelDeclutter pick full text, the key number alone, or nothing. It works only when
 * the camera, the view's size, the keys or the texts changed, never on a still frame.
 */
export class KeyLabelLayout {
  private readonly declutter = new LabelDeclutter();
  private readonly point = new Vector3();
  private readonly view = new Float64Array(32);
  private width = 0;
  private height = 0;
  private dirty = true;
  private x = new Float64Array(0);
  private y = new Float64Array(0);
  private full = new Float64Array(0);
  private short = new Float64Array(0);
  /** The text each width was measured for, and the font it was measured in. */
  private measured: string[] = [];
  private font = '';
  private boxHeight = 0;
  private sidePadding = 0;
  private context: CanvasRenderingContext2D | null = null;

  /** The keys, the texts or the shown labels changed. */
  invalidate(): void {
    this.dirty = true;
  }

  /** Shows each label whole, as its number alone, or not at all; `texts` are the full texts, `selected` wins. */
  apply(labels: readonly CSS2DObject[], texts: readonly string[], camera: Camera, width: number, height: number, selected: number | null): void {
    const count = labels.length;
    camera.updateMatrixWorld();
    if (!this.dirty && !this.viewChanged(camera, width, height)) return;
    if (count === 0 || !this.readFont(labels[0].element)) return; // not in the page yet: try on the next frame
    this.dirty = false;
    this.reserve(count);
    for (let i = 0; i < count; i++) {
      const p = this.point.copy(labels[i].position).project(camera);
      const inside = p.z >= -1 && p.z <= 1;
      this.x[i] = inside ? ((p.x + 1) / 2) * width : NaN;
      this.y[i] = ((1 - p.y) / 2) * height;
      if (this.measured[i] !== texts[i]) {
        this.full[i] = this.textWidth(texts[i]);
        this.short[i] = this.textWidth(shortText(i));
        this.measured[i] = texts[i];
      }
    }
    const state = this.declutter.run(this.x, this.y, this.full, this.short, count, this.boxHeight, selected ?? -1);
    for (let i = 0; i < count; i++) {
      const label = labels[i];
      label.visible = state[i] !== LABEL_HIDDEN;
      const text = state[i] === LABEL_FULL ? texts[i] : shortText(i);
      if (label.visible && label.element.textContent !== text) label.element.textContent = text;
    }
  }

  /** Whether the camera or the view's size moved since the last layout (and remembers them). */
  private viewChanged(camera: Camera, width: number, height: number): boolean {
    const world = camera.matrixWorld.elements;
    const projection = camera.projectionMatrix.elements;
    let changed = width !== this.width || height !== this.height;
    for (let k = 0; k < 16; k++) {
      if (this.view[k] !== world[k] || this.view[16 + k] !== projection[k]) changed = true;
      this.view[k] = world[k];
      this.view[16 + k] = projection[k];
    }
    this.width = width;
    this.height = height;
    return changed;
  }

  /** Reads the labels' font and box (presentation mode may change them); false while the label is not styled. */
  private readFont(element: HTMLElement): boolean {
    const style = getComputedStyle(element);
    const font = `${style.fontStyle} ${style.fontWeight} ${style.fontSize} ${style.fontFamily}`;
    const size = parseFloat(style.fontSize);
    if (!(size > 0)) return false;
    const px = (value: string) => parseFloat(value) || 0;
    const vertical = px(style.paddingTop) + px(style.paddingBottom) + px(style.borderTopWidth) + px(style.borderBottomWidth);
    const lineHeight = style.lineHeight === 'normal' ? size * 1.25 : px(style.lineHeight);
    this.boxHeight = lineHeight + vertical;
    this.sidePadding = px(style.paddingLeft) + px(style.paddingRight) + px(style.borderLeftWidth) + px(style.borderRightWidth);
    if (font !== this.font) {
      this.font = font;
      this.measured = [];
    }
    this.context ??= document.createElement('canvas').getContext('2d');
    return this.context !== null;
  }

  private textWidth(text: string): number {
    const context = this.context!;
    context.font = this.font;
    return context.measureText(text).width * WIDTH_MARGIN + this.sidePadding + 1;
  }

  private reserve(count: number): void {
    if (this.x.length >= count) return;
    const size = Math.max(count, 2 * this.x.length);
    const grow = (old: Float64Array) => {
      const next = new Float64Array(size);
      next.set(old);
      return next;
    };
    this.x = grow(this.x);
    this.y = grow(this.y);
    this.full = grow(this.full);
    this.short = grow(this.short);
  }
}

/** A shortened label: the key's number alone. */
function shortText(index: number): string {
  return String(index + 1);
}

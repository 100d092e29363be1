import { Vector3, type Camera } from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { LABEL_FULL, LABEL_HIDDEN, LabelDeclutter, type LabelNeighbours } from './LabelDeclutter';
import type { ScreenArea } from './Stage';

/** Measured text runs a little narrower than the page draws it (tabular digits, hinting): keep a margin. */
const WIDTH_MARGIN = 1.04;

/** Boxes drawn among the key labels and kept on screen every frame (the teaching views': web/scene/TeachingLabelBoxes.ts). */
export interface LabelCompanions extends LabelNeighbours {
  /** Reads their fonts anew (the view changed: presentation mode may have changed them). */
  readFont(): void;
  /** Puts each where `camera` shows it in a view of width × height whose part `free` nothing covers; returns whether any moved. */
  project(camera: Camera, width: number, height: number, free: ScreenArea): boolean;
  /** Measures those not measured yet; false while one cannot be yet (the next frame tries again). */
  measure(): boolean;
  /** Moves them where the last placing put them. */
  afterPlace(): void;
}

/**
 * Keeps the key labels from overlapping, and from running into the boxes drawn among them (LabelCompanions):
 * projects each label's anchor, measures its text (with a canvas, so no page layout is forced), and lets
 * LabelDeclutter pick full text, the key number alone, or nothing, around the companions' boxes. The labels are laid
 * out again only when the camera, the view's size, the keys or the texts changed; when only a companion moved (the
 * playhead), the same labels are placed again around them. A still frame only projects the companions.
 */
export class KeyLabelLayout {
  private readonly declutter = new LabelDeclutter();
  private companions: LabelCompanions | null = null;
  private readonly point = new Vector3();
  private readonly view = new Float64Array(32);
  private width = 0;
  private height = 0;
  private dirty = true;
  /** How many labels the last layout took (0 while they were not styled). */
  private laidOut = 0;
  private x = new Float64Array(0);
  private y = new Float64Array(0);
  private full = new Float64Array(0);
  private short = new Float64Array(0);
  /** The state each label was last given. */
  private shown = new Uint8Array(0);
  /** The text each width was measured for, and the font it was measured in. */
  private measured: string[] = [];
  private font = '';
  private boxHeight = 0;
  private sidePadding = 0;
  /** How far below its anchor a label's box ends (its margin lifts it: negative). */
  private bottomOffset = 0;
  private context: CanvasRenderingContext2D | null = null;

  /** The keys, the texts or the shown labels changed. */
  invalidate(): void {
    this.dirty = true;
  }

  /** Lays the labels out around these boxes from now on (again after their words changed); null: none. */
  useCompanions(companions: LabelCompanions | null): void {
    this.companions = companions;
    this.dirty = true;
  }

  /**
   * Shows each label whole, as its number alone, or not at all, around the companions' boxes (kept in the part
   * `free` that nothing covers); `texts` are the full texts, `selected` wins. Returns false while a label or box is not
   * drawn yet and so cannot be measured: the caller draws another frame.
   */
  apply(labels: readonly CSS2DObject[], texts: readonly string[], camera: Camera, width: number, height: number, free: ScreenArea, selected: number | null): boolean {
    camera.updateMatrixWorld();
    const viewChanged = this.viewChanged(camera, width, height);
    const companions = this.companions;
    if (companions && (this.dirty || viewChanged)) companions.readFont();
    const moved = companions !== null && companions.project(camera, width, height, free);
    const relayout = this.dirty || viewChanged || labels.length !== this.laidOut;
    if (!relayout && !moved) return true;
    const again = relayout && this.measureLabels(labels, texts, camera, width, height, selected);
    const measured = companions?.measure() ?? true;
    const state = this.declutter.place(this.x, this.y, this.full, this.short, this.boxHeight, companions);
    companions?.afterPlace();
    // After a companion's move, only the labels whose state it changed are touched (no DOM reads while playing).
    for (let i = 0; i < this.laidOut; i++) {
      if (!relayout && state[i] === this.shown[i]) continue;
      this.shown[i] = state[i];
      const label = labels[i];
      label.visible = state[i] !== LABEL_HIDDEN;
      const text = state[i] === LABEL_FULL ? texts[i] : shortText(i);
      if (label.visible && label.element.textContent !== text) label.element.textContent = text;
    }
    return measured && !again;
  }

  /**
   * Projects and measures the labels and sorts them for the declutter. While none is in the page yet (styled), none
   * is taken and the layout stays dirty (the companions are placed alone): returns true when one will be drawn this frame,
   * so that the next frame lays them out.
   */
  private measureLabels(labels: readonly CSS2DObject[], texts: readonly string[], camera: Camera, width: number, height: number, selected: number | null): boolean {
    const count = labels.length;
    this.reserve(count);
    let inView = false;
    for (let i = 0; i < count; i++) {
      const p = this.point.copy(labels[i].position).project(camera);
      const inside = p.z >= -1 && p.z <= 1;
      this.x[i] = inside ? ((p.x + 1) / 2) * width : NaN;
      this.y[i] = ((1 - p.y) / 2) * height;
      inView ||= inside;
    }
    const styled = labels.find((l) => l.element.isConnected);
    this.dirty = count > 0 && !(styled && this.readFont(styled.element));
    this.laidOut = this.dirty ? 0 : count;
    if (this.dirty) {
      this.declutter.sort(this.x, this.y, 0, -1);
      return inView;
    }
    for (let i = 0; i < count; i++) {
      this.y[i] += this.bottomOffset;
      if (this.measured[i] !== texts[i]) {
        this.full[i] = this.textWidth(texts[i]);
        this.short[i] = this.textWidth(shortText(i));
        this.measured[i] = texts[i];
      }
    }
    this.declutter.sort(this.x, this.y, count, selected ?? -1);
    return false;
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
    this.bottomOffset = px(style.marginTop);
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
    this.shown = new Uint8Array(size);
  }
}

/** A shortened label: the key's number alone. */
function shortText(index: number): string {
  return String(index + 1);
}

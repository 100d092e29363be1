import { Vector3, type Camera, type Object3D } from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import type { ScreenArea } from './Stage';
import type { TagBoxes } from './TagPlacement';

/**
 * Labels of another kind drawn among the key labels, which always stay whole (compare mode's method tags), as boxes
 * on screen for TagPlacement: each hangs with its bottom centre at its anchor (`center` (0.5, 1)). They are
 * projected every frame (the playhead moves them), measured as drawn only when their words or font changed (a few
 * elements, so the page's layout is asked for rarely), and moved as TagPlacement says (`center`, fractions of the
 * tag's own size: the label renderer keeps writing the transform).
 */
export class ScreenTags implements TagBoxes {
  x = new Float64Array(0);
  y = new Float64Array(0);
  width = new Float64Array(0);
  height = new Float64Array(0);
  count = 0;
  /** The part of the view that nothing covers, at the last projection (a tag is kept in it where it can be). */
  top = 0;
  left = 0;
  right = 0;
  private tags: readonly CSS2DObject[] = [];
  /** Whether each tag's size is measured in the current font. */
  private sized = new Uint8Array(0);
  private font = '';
  private readonly point = new Vector3();

  /** Takes these tags (again after their words changed: each is measured anew). */
  use(tags: readonly CSS2DObject[]): void {
    this.tags = tags;
    this.count = tags.length;
    if (this.x.length < tags.length) {
      this.x = new Float64Array(tags.length);
      this.y = new Float64Array(tags.length);
      this.width = new Float64Array(tags.length);
      this.height = new Float64Array(tags.length);
      this.sized = new Uint8Array(tags.length);
    }
    this.x.fill(NaN);
    this.sized.fill(0);
  }

  /**
   * Puts each tag where `camera` shows it in a view of width × height (x NaN: hidden or behind), whose part `free`
   * nothing covers; returns whether any moved (or the free part did).
   */
  project(camera: Camera, width: number, height: number, free: ScreenArea): boolean {
    let moved = free.y !== this.top || free.x !== this.left || free.x + free.width !== this.right;
    this.top = free.y;
    this.left = free.x;
    this.right = free.x + free.width;
    for (let i = 0; i < this.count; i++) {
      const tag = this.tags[i];
      let x = NaN;
      let y = NaN;
      if (shown(tag)) {
        const p = tag.getWorldPosition(this.point).project(camera);
        // As the label renderer draws it: only between the near and far planes.
        if (p.z >= -1 && p.z <= 1) {
          x = ((p.x + 1) / 2) * width;
          y = ((1 - p.y) / 2) * height;
        }
      }
      if (!same(x, this.x[i]) || !same(y, this.y[i])) moved = true;
      this.x[i] = x;
      this.y[i] = y;
    }
    return moved;
  }

  /** Reads the tags' font (after a view change: presentation mode may change it); a new font has every tag measured anew. */
  readFont(): void {
    const element = this.tags.find((t) => t.element.isConnected)?.element;
    if (!element) return;
    const style = getComputedStyle(element);
    const font = `${style.fontStyle} ${style.fontWeight} ${style.fontSize} ${style.fontFamily}`;
    if (font === this.font) return;
    this.font = font;
    this.sized.fill(0);
  }

  /**
   * Measures each tag on screen not measured yet, as the page draws it. One the label renderer has not shown yet
   * cannot be: it is left out (x NaN) and false returned, so that the next frame (which finds it shown) measures it.
   */
  measure(): boolean {
    let all = true;
    for (let i = 0; i < this.count; i++) {
      if (this.sized[i] || Number.isNaN(this.x[i])) continue;
      const element = this.tags[i].element;
      if (!element.isConnected || element.style.display === 'none') {
        this.x[i] = NaN;
        all = false;
        continue;
      }
      const box = element.getBoundingClientRect();
      // Shown but not laid out (the page hidden): measured at a later frame, none asked for meanwhile.
      if (box.width === 0) this.x[i] = NaN;
      else {
        this.width[i] = box.width;
        this.height[i] = box.height;
        this.sized[i] = 1;
      }
    }
    return all;
  }

  /** Moves each tag up by `lift` and right by `shift` CSS pixels (0: at its anchor; negative: down, left). */
  raise(lift: ArrayLike<number>, shift: ArrayLike<number>): void {
    for (let i = 0; i < this.count; i++) {
      const placed = !Number.isNaN(this.x[i]) && this.sized[i] === 1;
      this.tags[i].center.set(0.5 - (placed ? shift[i] : 0) / (this.width[i] || 1), 1 + (placed ? lift[i] : 0) / (this.height[i] || 1));
    }
  }
}

/** Whether `object` and every parent of it are visible (the label renderer hides the labels of a hidden group). */
function shown(object: Object3D): boolean {
  for (let o: Object3D | null = object; o; o = o.parent) if (!o.visible) return false;
  return true;
}

function same(a: number, b: number): boolean {
  return a === b || (Number.isNaN(a) && Number.isNaN(b));
}

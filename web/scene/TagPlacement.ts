import { LABEL_GAP, type LabelNeighbours, type PlacedBoxes } from './LabelDeclutter';

/**
 * Boxes the labels and tags keep clear of and that never move (the construction's values, each beside its point),
 * each centred at x with its bottom at y (x NaN: not on screen).
 */
export interface FixedBoxes {
  readonly x: ArrayLike<number>;
  readonly y: ArrayLike<number>;
  readonly width: ArrayLike<number>;
  readonly height: ArrayLike<number>;
  readonly count: number;
}

/**
 * Boxes that are always shown among the labels (compare mode's method tags), laid out as fixed boxes are. A tag
 * never hides or shortens; it is kept in the part of the view that nothing covers (`left` to `right`, from `top`
 * down): moved sideways into it, and down under `top` where it would hang above it; one that would meet the
 * selected label, a fixed box or another tag moves up, or down where rising would take it above `top`.
 */
export interface TagBoxes extends FixedBoxes {
  readonly top: number;
  readonly left: number;
  readonly right: number;
}

/**
 * Places the teaching views' boxes among the key labels (LabelDeclutter's neighbours): the fixed boxes where they
 * are, then the tags, each where it hangs unless it meets a box placed, else moved clear of them (`lift`).
 */
export class TagPlacement implements LabelNeighbours {
  /** The result per tag: how far up it moves (CSS pixels; 0 where it meets nothing, negative: down). */
  lift = new Float64Array(0);
  /** The result per tag: how far right it moves to be wholly in the free view (CSS pixels; negative: left). */
  shift = new Float64Array(0);
  private tagOrder = new Uint32Array(0);

  constructor(public tags: TagBoxes | null = null, public fixed: FixedBoxes | null = null) {}

  placeAmong(boxes: PlacedBoxes): void {
    const fixed = this.fixed;
    if (fixed) for (let k = 0; k < fixed.count; k++) if (!Number.isNaN(fixed.x[k])) boxes.push(fixed.x[k], fixed.y[k], fixed.width[k] / 2, fixed.height[k]);
    if (this.tags) this.placeTags(this.tags, boxes);
  }

  /**
   * Places every tag on screen, each in the free view sideways: the lowest first, each where it hangs if it meets
   * nothing placed (the selected label, the fixed boxes, the tags below it) and hangs under `top`, so a line-up seen
   * close stays put while the playhead moves it; then the others (one that met something, also where the line-up
   * is seen from far and its tags are wider than its spacing), the lowest first, each raised until it meets nothing
   * placed, or, where that would take it above `top`, lowered from under `top` until it meets nothing.
   */
  private placeTags(tags: TagBoxes, boxes: PlacedBoxes): void {
    if (this.lift.length < tags.count) {
      this.lift = new Float64Array(tags.count);
      this.shift = new Float64Array(tags.count);
      this.tagOrder = new Uint32Array(tags.count);
    }
    const { tagOrder, lift, shift } = this;
    let n = 0;
    for (let t = 0; t < tags.count; t++) {
      lift[t] = 0;
      shift[t] = 0;
      if (Number.isNaN(tags.x[t])) continue;
      // Into the free view sideways (one wider than it is centred in it).
      const half = tags.width[t] / 2;
      const x = 2 * half > tags.right - tags.left ? (tags.left + tags.right) / 2 : Math.min(Math.max(tags.x[t], tags.left + half), tags.right - half);
      shift[t] = x - tags.x[t];
      // Insertion by descending y (a handful of tags).
      let k = n++;
      for (; k > 0 && tags.y[tagOrder[k - 1]] < tags.y[t]; k--) tagOrder[k] = tagOrder[k - 1];
      tagOrder[k] = t;
    }
    let moving = 0;
    for (let k = 0; k < n; k++) {
      const t = tagOrder[k];
      const x = tags.x[t] + shift[t];
      if (tags.y[t] - tags.height[t] < tags.top || boxes.hit(x, tags.y[t], tags.width[t] / 2, tags.height[t]) >= 0) tagOrder[moving++] = t;
      else boxes.push(x, tags.y[t], tags.width[t] / 2, tags.height[t]);
    }
    for (let k = 0; k < moving; k++) {
      const t = tagOrder[k];
      const x = tags.x[t] + shift[t];
      const half = tags.width[t] / 2;
      const height = tags.height[t];
      let bottom = tags.y[t];
      // Each step puts the box above (below) the box met, so that one is never met again: at most one step per placed box.
      for (let hit = boxes.hit(x, bottom, half, height); hit >= 0; hit = boxes.hit(x, bottom, half, height)) {
        bottom = boxes.bottomOf(hit) - boxes.heightOf(hit) - LABEL_GAP;
      }
      if (bottom - height < tags.top) {
        bottom = Math.max(tags.y[t], tags.top + height);
        for (let hit = boxes.hit(x, bottom, half, height); hit >= 0; hit = boxes.hit(x, bottom, half, height)) bottom = boxes.bottomOf(hit) + LABEL_GAP + height;
      }
      lift[t] = tags.y[t] - bottom;
      boxes.push(x, bottom, half, height);
    }
  }
}

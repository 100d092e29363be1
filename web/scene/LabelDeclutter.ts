import type { Camera } from 'three';

/** What a label shows after decluttering. */
export const LABEL_FULL = 0;
export const LABEL_SHORT = 1;
export const LABEL_HIDDEN = 2;

/** Space kept between two labels side by side, and under a tag raised over another box (CSS pixels). */
const GAP = 2;

/**
 * Boxes that are always shown among the labels (compare mode's method tags), each centred at x with its bottom at y
 * (x NaN: not on screen). A tag never hides or shortens; one that would meet the selected label or another tag
 * moves: up, or down where rising would take it above `top` (the top of the view that nothing covers).
 */
export interface TagBoxes {
  readonly x: ArrayLike<number>;
  readonly y: ArrayLike<number>;
  readonly width: ArrayLike<number>;
  readonly height: ArrayLike<number>;
  readonly count: number;
  readonly top: number;
}

/**
 * Tags as KeyLabelLayout keeps them on screen every frame (compare mode's, web/scene/ScreenTags.ts, which the teaching
 * views make: a page without them does not carry that code).
 */
export interface LabelTags extends TagBoxes {
  top: number;
  /** Puts each tag where `camera` shows it in a view of width × height; returns whether any moved. */
  project(camera: Camera, width: number, height: number): boolean;
  /** Reads the tags' font; a new font has every tag measured anew. */
  readFont(): void;
  /** Measures the tags not measured yet; false while one cannot be yet (the next frame tries again). */
  measure(): boolean;
  /** Moves each tag up by `lift` CSS pixels. */
  raise(lift: ArrayLike<number>): void;
}

/**
 * Keeps labels from overlapping on screen: every label is a box of one height whose bottom centre is at (x, y),
 * `full` wide, or `short` wide when shortened. The `first` label (the selected key's) is placed before all, with its
 * full text; then the tags, those that would meet it or each other moved clear of everything placed (`lift`); then
 * the labels from the top of the screen down: each keeps its full text if that fits beside the boxes already placed,
 * else its short text, else it is hidden — so of two labels that would overlap, the lower gives way, and a label
 * gives way to a tag.
 * A label whose x is NaN (behind the camera) is hidden.
 *
 * Sorted by y, a label can only meet sorted labels less than one height above it, and those do not overlap each
 * other, so each check scans at most a screen's width of them, besides the selected one and the tags (a few):
 * O(n log n) for the sort, O(n) after. Scratch buffers grow to the largest count seen and are reused; when only the
 * tags moved, `place` alone runs again, without sorting (no allocation while the playhead moves them).
 */
export class LabelDeclutter {
  /** The result per label: LABEL_FULL, LABEL_SHORT or LABEL_HIDDEN. */
  state = new Uint8Array(0);
  /** The result per tag: how far up it moves (CSS pixels; 0 where it meets nothing, negative: down). */
  lift = new Float64Array(0);
  private order = new Uint32Array(0);
  private tagOrder = new Uint32Array(0);
  private placedX = new Float64Array(0);
  private placedY = new Float64Array(0);
  private placedHalf = new Float64Array(0);
  private placedHeight = new Float64Array(0);
  private placed = 0;
  /** The labels last sorted: how many, how many of them are in `order` (on screen, not the first), the first (-1: none). */
  private count = 0;
  private sorted = 0;
  private first = -1;
  /** Placed boxes from this index on are labels in y order (before it: the selected one's and the tags). */
  private sortedFrom = 0;

  /** Orders the labels and places them with the tags: `sort` then `place`. */
  run(x: ArrayLike<number>, y: ArrayLike<number>, full: ArrayLike<number>, short: ArrayLike<number>, count: number, height: number, first: number, tags: TagBoxes | null = null): Uint8Array {
    this.sort(x, y, count, first);
    return this.place(x, y, full, short, height, tags);
  }

  /** Takes `count` labels at these points, `first` before all: call when a point moved (`place` alone may follow a tag's move). */
  sort(x: ArrayLike<number>, y: ArrayLike<number>, count: number, first: number): void {
    this.reserveLabels(count);
    const { order } = this;
    let n = 0;
    for (let i = 0; i < count; i++) if (i !== first && !Number.isNaN(x[i])) order[n++] = i;
    order.subarray(0, n).sort((a, b) => y[a] - y[b] || a - b);
    this.count = count;
    this.sorted = n;
    this.first = first >= 0 && first < count && !Number.isNaN(x[first]) ? first : -1;
  }

  /** Places the labels last sorted (at the same points) and the tags; the labels' results are in `state`, the tags' in `lift`. */
  place(x: ArrayLike<number>, y: ArrayLike<number>, full: ArrayLike<number>, short: ArrayLike<number>, height: number, tags: TagBoxes | null = null): Uint8Array {
    const tagCount = tags?.count ?? 0;
    this.reserveBoxes(this.count + tagCount, tagCount);
    const { order, state } = this;
    state.fill(LABEL_HIDDEN, 0, this.count);
    this.placed = 0;
    if (this.first >= 0) this.placeLabel(this.first, x, y, full, short, height);
    this.sortedFrom = Infinity; // every box is checked while the tags are placed (they come in no y order)
    if (tags) this.placeTags(tags);
    this.sortedFrom = this.placed;
    for (let k = 0; k < this.sorted; k++) this.placeLabel(order[k], x, y, full, short, height);
    return state;
  }

  private placeLabel(i: number, x: ArrayLike<number>, y: ArrayLike<number>, full: ArrayLike<number>, short: ArrayLike<number>, height: number): void {
    const s = this.hit(x[i], y[i], full[i] / 2, height) < 0 ? LABEL_FULL : this.hit(x[i], y[i], short[i] / 2, height) < 0 ? LABEL_SHORT : LABEL_HIDDEN;
    this.state[i] = s;
    if (s !== LABEL_HIDDEN) this.push(x[i], y[i], (s === LABEL_FULL ? full[i] : short[i]) / 2, height);
  }

  /**
   * Places every tag on screen: the lowest first, each where it hangs if it meets nothing placed (the selected label,
   * the tags below it), so a line-up seen close stays put while the playhead moves it; then the ones that met
   * something (the selected label, or a neighbour where the line-up is seen from far and its tags are wider than its
   * spacing), the lowest first, each raised until it meets nothing placed, or, where that would take it above `top`,
   * lowered until it meets nothing.
   */
  private placeTags(tags: TagBoxes): void {
    const { tagOrder, lift } = this;
    let n = 0;
    for (let t = 0; t < tags.count; t++) {
      lift[t] = 0;
      if (Number.isNaN(tags.x[t])) continue;
      // Insertion by descending y (a handful of tags).
      let k = n++;
      for (; k > 0 && tags.y[tagOrder[k - 1]] < tags.y[t]; k--) tagOrder[k] = tagOrder[k - 1];
      tagOrder[k] = t;
    }
    let moving = 0;
    for (let k = 0; k < n; k++) {
      const t = tagOrder[k];
      if (this.hit(tags.x[t], tags.y[t], tags.width[t] / 2, tags.height[t]) >= 0) tagOrder[moving++] = t;
      else this.push(tags.x[t], tags.y[t], tags.width[t] / 2, tags.height[t]);
    }
    for (let k = 0; k < moving; k++) {
      const t = tagOrder[k];
      const x = tags.x[t];
      const half = tags.width[t] / 2;
      const height = tags.height[t];
      let bottom = tags.y[t];
      // Each step puts the box above (below) the box met, so that one is never met again: at most one step per placed box.
      for (let hit = this.hit(x, bottom, half, height); hit >= 0; hit = this.hit(x, bottom, half, height)) {
        bottom = this.placedY[hit] - this.placedHeight[hit] - GAP;
      }
      if (bottom - height < tags.top) {
        bottom = tags.y[t];
        for (let hit = this.hit(x, bottom, half, height); hit >= 0; hit = this.hit(x, bottom, half, height)) bottom = this.placedY[hit] + GAP + height;
      }
      lift[t] = tags.y[t] - bottom;
      this.push(x, bottom, half, height);
    }
  }

  private push(x: number, y: number, half: number, height: number): void {
    const k = this.placed++;
    this.placedX[k] = x;
    this.placedY[k] = y;
    this.placedHalf[k] = half;
    this.placedHeight[k] = height;
  }

  /** The index of a placed box that a box centred at x (half width `half`), bottom at y, meets; -1 if none. */
  private hit(x: number, y: number, half: number, height: number): number {
    for (let k = this.placed - 1; k >= 0; k--) {
      // Sorted labels at least a height above cannot meet it, nor any before them; the selected one and the tags are checked still.
      if (k >= this.sortedFrom && y - this.placedY[k] >= height) k = this.sortedFrom;
      else if (this.meets(k, x, y, half, height)) return k;
    }
    return -1;
  }

  /** Whether placed box `k` meets a box centred at x (half width `half`), bottom at y. */
  private meets(k: number, x: number, y: number, half: number, height: number): boolean {
    return y - height < this.placedY[k] && this.placedY[k] - this.placedHeight[k] < y && Math.abs(x - this.placedX[k]) < half + this.placedHalf[k] + GAP;
  }

  private reserveLabels(count: number): void {
    if (this.state.length >= count) return;
    const size = Math.max(count, 2 * this.state.length);
    this.state = new Uint8Array(size);
    this.order = new Uint32Array(size);
  }

  private reserveBoxes(boxes: number, tagCount: number): void {
    if (this.lift.length < tagCount) {
      this.lift = new Float64Array(tagCount);
      this.tagOrder = new Uint32Array(tagCount);
    }
    if (this.placedX.length >= boxes) return;
    const size = Math.max(boxes, 2 * this.placedX.length);
    this.placedX = new Float64Array(size);
    this.placedY = new Float64Array(size);
    this.placedHalf = new Float64Array(size);
    this.placedHeight = new Float64Array(size);
  }
}

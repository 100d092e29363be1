/** What a label shows after decluttering. */
export const LABEL_FULL = 0;
export const LABEL_SHORT = 1;
export const LABEL_HIDDEN = 2;

/** Space kept between two boxes side by side, and under a box raised over another (CSS pixels). */
export const LABEL_GAP = 2;

/** The boxes placed so far, as a neighbour placing its own among them sees them (bottom centre, half width, height). */
export interface PlacedBoxes {
  /** Places a box centred at x, its bottom at y. */
  push(x: number, y: number, half: number, height: number): void;
  /** The index of a placed box that a box centred at x (half width `half`), bottom at y, meets; -1 if none. */
  hit(x: number, y: number, half: number, height: number): number;
  /** The bottom of placed box `k`. */
  bottomOf(k: number): number;
  /** The height of placed box `k`. */
  heightOf(k: number): number;
}

/**
 * Boxes drawn among the labels and placed before them, which the labels give way to (the teaching views' tags and
 * values: web/scene/TagPlacement.ts, so a page without them does not carry that code).
 */
export interface LabelNeighbours {
  /** Places its boxes among `boxes` (the selected label is there already; the other labels come after). */
  placeAmong(boxes: PlacedBoxes): void;
}

/**
 * Keeps labels from overlapping on screen: every label is a box of one height whose bottom centre is at (x, y),
 * `full` wide, or `short` wide when shortened. The `first` label (the selected key's) is placed before all, with its
 * full text; then the neighbours' boxes (LabelNeighbours); then the labels from the top of the screen down: each
 * keeps its full text if that fits beside the boxes already placed, else its short text, else it is hidden — so of
 * two labels that would overlap, the lower gives way, and a label gives way to a neighbour's box. A label whose x is
 * NaN (behind the camera) is hidden.
 *
 * Sorted by y, a label can only meet sorted labels less than one height above it, and those do not overlap each
 * other, so each check scans at most a screen's width of them, besides the selected one and the neighbours' boxes
 * (a few dozen at most): O(n log n) for the sort, O(n) after. Scratch buffers grow to the largest count seen and are
 * reused; when only the neighbours' boxes moved, `place` alone runs again, without sorting (no allocation while the
 * playhead moves them).
 */
export class LabelDeclutter implements PlacedBoxes {
  /** The result per label: LABEL_FULL, LABEL_SHORT or LABEL_HIDDEN. */
  state = new Uint8Array(0);
  private order = new Uint32Array(0);
  private placedX = new Float64Array(0);
  private placedY = new Float64Array(0);
  private placedHalf = new Float64Array(0);
  private placedHeight = new Float64Array(0);
  private placed = 0;
  /** The labels last sorted: how many, how many of them are in `order` (on screen, not the first), the first (-1: none). */
  private count = 0;
  private sorted = 0;
  private first = -1;
  /** Placed boxes from this index on are labels in y order (before it: the selected one's and the neighbours'). */
  private sortedFrom = 0;

  /** Orders the labels and places them with the neighbours' boxes: `sort` then `place`. */
  run(x: ArrayLike<number>, y: ArrayLike<number>, full: ArrayLike<number>, short: ArrayLike<number>, count: number, height: number, first: number, neighbours: LabelNeighbours | null = null): Uint8Array {
    this.sort(x, y, count, first);
    return this.place(x, y, full, short, height, neighbours);
  }

  /** Takes `count` labels at these points, `first` before all: call when a point moved (`place` alone may follow a neighbour's move). */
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

  /** Places the labels last sorted (at the same points) around the neighbours' boxes; the results are in `state`. */
  place(x: ArrayLike<number>, y: ArrayLike<number>, full: ArrayLike<number>, short: ArrayLike<number>, height: number, neighbours: LabelNeighbours | null = null): Uint8Array {
    this.reserveBoxes(this.count + 1);
    const { order, state } = this;
    state.fill(LABEL_HIDDEN, 0, this.count);
    this.placed = 0;
    if (this.first >= 0) this.placeLabel(this.first, x, y, full, short, height);
    this.sortedFrom = Infinity; // every box is checked while the neighbours place theirs (they come in no y order)
    neighbours?.placeAmong(this);
    this.sortedFrom = this.placed;
    this.reserveBoxes(this.placed + this.sorted);
    for (let k = 0; k < this.sorted; k++) this.placeLabel(order[k], x, y, full, short, height);
    return state;
  }

  private placeLabel(i: number, x: ArrayLike<number>, y: ArrayLike<number>, full: ArrayLike<number>, short: ArrayLike<number>, height: number): void {
    const s = this.hit(x[i], y[i], full[i] / 2, height) < 0 ? LABEL_FULL : this.hit(x[i], y[i], short[i] / 2, height) < 0 ? LABEL_SHORT : LABEL_HIDDEN;
    this.state[i] = s;
    if (s !== LABEL_HIDDEN) this.push(x[i], y[i], (s === LABEL_FULL ? full[i] : short[i]) / 2, height);
  }

  push(x: number, y: number, half: number, height: number): void {
    if (this.placed === this.placedX.length) this.reserveBoxes(this.placed + 1);
    const k = this.placed++;
    this.placedX[k] = x;
    this.placedY[k] = y;
    this.placedHalf[k] = half;
    this.placedHeight[k] = height;
  }

  hit(x: number, y: number, half: number, height: number): number {
    for (let k = this.placed - 1; k >= 0; k--) {
      // Sorted labels at least a height above cannot meet it, nor any before them; the selected one and the neighbours' are checked still.
      if (k >= this.sortedFrom && y - this.placedY[k] >= height) k = this.sortedFrom;
      else if (this.meets(k, x, y, half, height)) return k;
    }
    return -1;
  }

  bottomOf(k: number): number {
    return this.placedY[k];
  }

  heightOf(k: number): number {
    return this.placedHeight[k];
  }

  /** Whether placed box `k` meets a box centred at x (half width `half`), bottom at y. */
  private meets(k: number, x: number, y: number, half: number, height: number): boolean {
    return y - height < this.placedY[k] && this.placedY[k] - this.placedHeight[k] < y && Math.abs(x - this.placedX[k]) < half + this.placedHalf[k] + LABEL_GAP;
  }

  private reserveLabels(count: number): void {
    if (this.state.length >= count) return;
    const size = Math.max(count, 2 * this.state.length);
    this.state = new Uint8Array(size);
    this.order = new Uint32Array(size);
  }

  /** Room for `boxes` placed boxes, the ones placed so far kept. */
  private reserveBoxes(boxes: number): void {
    if (this.placedX.length >= boxes) return;
    const size = Math.max(boxes, 2 * this.placedX.length);
    const grow = (old: Float64Array<ArrayBuffer>): Float64Array<ArrayBuffer> => {
      const next = new Float64Array(size);
      next.set(old.subarray(0, this.placed));
      return next;
    };
    this.placedX = grow(this.placedX);
    this.placedY = grow(this.placedY);
    this.placedHalf = grow(this.placedHalf);
    this.placedHeight = grow(this.placedHeight);
  }
}

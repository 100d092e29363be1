/** What a label shows after decluttering. */
export const LABEL_FULL = 0;
export const LABEL_SHORT = 1;
export const LABEL_HIDDEN = 2;

/** Space kept between two labels side by side (CSS pixels). */
const GAP = 2;

/**
 * Keeps labels from overlapping on screen: every label is a box of one height whose bottom centre is at (x, y),
 * `full` wide, or `short` wide when shortened. The labels are taken from the top of the screen down (the
 * `first` one, the selected key's, before all); each keeps its full text if that fits beside the ones already
 * placed, else its short text, else it is hidden — so of two labels that would overlap, the lower gives way.
 * A label whose x is NaN (behind the camera) is hidden.
 *
 * Sorted by y, a label can only meet placed labels less than one height above it, and those do not overlap each
 * other, so each check scans at most a screen's width of them: O(n log n) for the sort, O(n) after. Scratch
 * buffers grow to the largest count seen and are reused (no allocation while the camera moves).
 */
export class LabelDeclutter {
  /** The result per label: LABEL_FULL, LABEL_SHORT or LABEL_HIDDEN. */
  state = new Uint8Array(0);
  private order = new Uint32Array(0);
  private placedX = new Float64Array(0);
  private placedY = new Float64Array(0);
  private placedHalf = new Float64Array(0);
  private placed = 0;
  /** Placed boxes from this index on are in y order (before it: the selected one's). */
  private sortedFrom = 0;

  run(x: ArrayLike<number>, y: ArrayLike<number>, full: ArrayLike<number>, short: ArrayLike<number>, count: number, height: number, first: number): Uint8Array {
    this.reserve(count);
    const { order, state } = this;
    let n = 0;
    for (let i = 0; i < count; i++) {
      state[i] = LABEL_HIDDEN;
      if (i !== first && !Number.isNaN(x[i])) order[n++] = i;
    }
    order.subarray(0, n).sort((a, b) => y[a] - y[b] || a - b);
    this.placed = 0;
    this.sortedFrom = 0;
    if (first >= 0 && first < count && !Number.isNaN(x[first])) {
      this.place(first, x, y, full, short, height);
      this.sortedFrom = this.placed;
    }
    for (let k = 0; k < n; k++) this.place(order[k], x, y, full, short, height);
    return state;
  }

  private place(i: number, x: ArrayLike<number>, y: ArrayLike<number>, full: ArrayLike<number>, short: ArrayLike<number>, height: number): void {
    const s = !this.hits(x[i], y[i], full[i] / 2, height) ? LABEL_FULL : !this.hits(x[i], y[i], short[i] / 2, height) ? LABEL_SHORT : LABEL_HIDDEN;
    this.state[i] = s;
    if (s === LABEL_HIDDEN) return;
    const k = this.placed++;
    this.placedX[k] = x[i];
    this.placedY[k] = y[i];
    this.placedHalf[k] = (s === LABEL_FULL ? full[i] : short[i]) / 2;
  }

  /** Whether a box centred at x (half width `half`), bottom at y, meets a placed box. */
  private hits(x: number, y: number, half: number, height: number): boolean {
    for (let k = this.placed - 1; k >= 0; k--) {
      // Sorted boxes at least a height above cannot meet it, nor any before them; the selected one is checked still.
      if (k >= this.sortedFrom && y - this.placedY[k] >= height) k = this.sortedFrom;
      else if (Math.abs(y - this.placedY[k]) < height && Math.abs(x - this.placedX[k]) < half + this.placedHalf[k] + GAP) return true;
    }
    return false;
  }

  private reserve(count: number): void {
    if (this.state.length >= count) return;
    const size = Math.max(count, 2 * this.state.length);
    this.state = new Uint8Array(size);
    this.order = new Uint32Array(size);
    this.placedX = new Float64Array(size);
    this.placedY = new Float64Array(size);
    this.placedHalf = new Float64Array(size);
  }
}

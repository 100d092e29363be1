import type { Candidate } from './candidate';
import { MATRIX_LAYOUTS } from './matrixLayouts';

/** One quantity of the pose (position or orientation) as the fit compares it. */
export interface Quantity {
  readonly candidates: readonly Candidate[];
  /** Numbers in a value: 3 (a position) or 9 (a rotation matrix). */
  readonly valueSize: number;
  /** The largest error that still fits, in the distance's unit. */
  readonly tolerance: number;
  /** The distance between two values. */
  distance(a: ArrayLike<number>, b: ArrayLike<number>): number;
  /** The loaded sample's value under layout `layout` (an index into MATRIX_LAYOUTS). */
  reading(layout: number): ArrayLike<number>;
  /** How far the rest of the loaded sample's matrix is off under the layout, in the distance's unit (it adds to every error). */
  readingError(layout: number): number;
}

/** How much a sample's time may be off the time the program used: the printed digits of a float time. */
const TIME_SLACK = 1e-6;

/**
 * Follows, sample by sample, how far the output is from each candidate under each matrix layout. A pair
 * (layout, candidate) that has left the tolerance is not followed further (it explains nothing), except the
 * document's own methods in the right layout, whose error is kept for every line. A sample's error is the
 * smallest over its time and its time ± TIME_SLACK, so a program whose float time falls on the other side of
 * a key than its printed time is judged by the segment it used.
 */
export class CandidateFit {
  /** [layout][candidate]: the largest error so far (a lower bound once the pair has failed). */
  readonly maxError: Float64Array[];
  readonly failed: Uint8Array[];
  /** [candidate]: the largest distance from the document's own methods at the samples' times. */
  readonly deviation: Float64Array;
  /** The document's own methods' error per line, in the right layout. */
  readonly lineError: Float64Array;

  private readonly value: Float64Array;
  private readonly earlier: Float64Array;
  private readonly later: Float64Array;
  private readonly current: Float64Array;

  constructor(private readonly quantity: Quantity, lines: number) {
    const count = quantity.candidates.length;
    this.maxError = MATRIX_LAYOUTS.map(() => new Float64Array(count));
    this.failed = MATRIX_LAYOUTS.map(() => new Uint8Array(count));
    this.deviation = new Float64Array(count);
    this.lineError = new Float64Array(lines);
    this.value = new Float64Array(quantity.valueSize);
    this.earlier = new Float64Array(quantity.valueSize);
    this.later = new Float64Array(quantity.valueSize);
    this.current = new Float64Array(quantity.valueSize);
  }

  /** Compares sample `line` (loaded in the quantity's readings) at `time` with every candidate still followed. */
  step(line: number, time: number): void {
    const { candidates } = this.quantity;
    const slack = TIME_SLACK * Math.max(1, Math.abs(time));
    for (let c = 0; c < candidates.length; c++) {
      if (c > 0 && this.failed.every((f) => f[c] === 1)) continue;
      candidates[c].write(this.value, time);
      if (c === 0) this.current.set(this.value);
      else this.deviation[c] = Math.max(this.deviation[c], this.quantity.distance(this.value, this.current));
      let shifted = false;
      for (let layout = 0; layout < MATRIX_LAYOUTS.length; layout++) {
        const kept = c === 0 && layout === 0;
        if (this.failed[layout][c] === 1 && !kept) continue;
        const reading = this.quantity.reading(layout);
        let error = this.quantity.distance(reading, this.value);
        if (error > this.quantity.tolerance) {
          if (!shifted) {
            candidates[c].write(this.earlier, time - slack);
            candidates[c].write(this.later, time + slack);
            shifted = true;
          }
          error = Math.min(error, this.quantity.distance(reading, this.earlier), this.quantity.distance(reading, this.later));
        }
        error = Math.max(error, this.quantity.readingError(layout));
        this.maxError[layout][c] = Math.max(this.maxError[layout][c], error);
        if (error > this.quantity.tolerance) this.failed[layout][c] = 1;
        if (kept) this.lineError[line] = error;
      }
    }
  }

  /** Whether candidate c, in layout `layout`, fits every sample so far. */
  fits(layout: number, c: number): boolean {
    return this.failed[layout][c] === 0;
  }

  /** Whether candidate c differs from the document's own methods somewhere (else it names no visible mistake). */
  distinguishable(c: number): boolean {
    return c === 0 || this.deviation[c] > this.quantity.tolerance;
  }
}

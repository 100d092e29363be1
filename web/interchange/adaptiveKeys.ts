/** A motion channel as glTF LINEAR keys would carry it: what the document shows, what the file gives between two keys. */
export interface LinearChannel {
  /** The document's value at `time`. */
  valueAt(time: number): number[];
  /** What glTF's LINEAR gives at fraction s between the key values a and b. */
  between(out: number[], a: readonly number[], b: readonly number[], s: number): number[];
  /** How far the file's value is from the document's (the unit of the tolerance). */
  distance(a: readonly number[], b: readonly number[]): number;
}

/** The resampled keys, and the largest error found at the checked points. */
export interface AdaptiveKeys {
  readonly times: number[];
  readonly values: number[][];
  readonly maxError: number;
}

export interface AdaptiveLimits {
  readonly tolerance: number;
  /** More keys than this: null (the caller refuses). */
  readonly maxKeys: number;
  /** The shortest step the file's times can show at `time`: a jump at a break is written over it. */
  readonly gap: (time: number) => number;
}

/** Points checked inside each interval. */
const CHECKS = 16;
/** Intervals are split until their error is under this share of the tolerance (the checks fall between the worst points). */
const SAFETY = 0.9;

/**
 * LINEAR keys at each of the increasing `breaks` and, within each interval between them, halving it until the
 * file's value at CHECKS points inside is within the tolerance of the document's. Where the value jumps at a break
 * (a segment passed in no time), the interval before it ends `gap` earlier, at the value the jump leaves, and the
 * key at the break takes the value after the jump. Halving stops at intervals the file's times cannot tell apart.
 * Null when that takes more than `maxKeys` keys.
 */
export function adaptiveKeys(channel: LinearChannel, breaks: readonly number[], limits: AdaptiveLimits): AdaptiveKeys | null {
  const times = [breaks[0]];
  const values = [channel.valueAt(breaks[0])];
  let maxError = 0;
  let refused = false;
  const subdivide = (ta: number, a: number[], tb: number, b: number[]): void => {
    if (refused) return;
    const error = intervalError(channel, ta, a, tb, b);
    const tm = (ta + tb) / 2;
    // An interval the file's float times cannot halve is a jump to the file (a turn at a cusp under constant speed): kept as it is.
    const splittable = tm - ta >= limits.gap(tm);
    if (error > limits.tolerance * SAFETY && splittable) {
      const m = channel.valueAt(tm);
      subdivide(ta, a, tm, m);
      subdivide(tm, m, tb, b);
      return;
    }
    if (splittable) maxError = Math.max(maxError, error);
    times.push(tb);
    values.push(b);
    refused = times.length > limits.maxKeys;
  };
  for (let k = 1; k < breaks.length && !refused; k++) {
    const tb = breaks[k];
    const gap = limits.gap(tb);
    const before = tb - gap;
    const left = before > times[times.length - 1] ? channel.valueAt(before) : null;
    // Which side of a jump tb itself falls on is rounding: the key at tb takes the value after it.
    const right = left && channel.valueAt(k + 1 < breaks.length ? tb + gap : tb);
    if (left && right && channel.distance(left, right) > limits.tolerance) {
      subdivide(times[times.length - 1], values[values.length - 1], before, left);
      times.push(tb); // the jump itself, over one gap: nothing to check inside
      values.push(right);
      refused ||= times.length > limits.maxKeys;
    } else {
      subdivide(times[times.length - 1], values[values.length - 1], tb, channel.valueAt(tb));
    }
  }
  return refused ? null : { times, values, maxError };
}

/** The largest distance between the document and the file's LINEAR from a to b, at CHECKS points inside [ta, tb]. */
function intervalError(channel: LinearChannel, ta: number, a: number[], tb: number, b: number[]): number {
  const written: number[] = [];
  let worst = 0;
  for (let j = 1; j < CHECKS; j++) {
    const s = j / CHECKS;
    worst = Math.max(worst, channel.distance(channel.valueAt(ta + s * (tb - ta)), channel.between(written, a, b, s)));
  }
  return worst;
}

/** Two float32 steps at `time + shift` (glTF's times are floats): keys this far apart keep their order in the file. */
export function floatGap(shift: number): (time: number) => number {
  return (time) => {
    const x = Math.max(Math.abs(time + shift), 2 ** -126);
    return 2 * 2 ** (Math.floor(Math.log2(x)) - 23);
  };
}

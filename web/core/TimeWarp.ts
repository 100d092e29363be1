import type { vec3 } from 'gl-matrix';
import type { Ease, Timing } from './types';

/**
 * The time warp of a timing other than the keys' own, as the core's runtime/time_warp.cpp computes it: the sample
 * time's fraction u of the key span is eased (over the whole span, or between the breakpoints where the motion
 * passes each key), then mapped to the curve's own time: linearly (timing 'keys'), or through the inverse of the
 * path's arc length (constant speed), by Newton on a 5-point Gauss–Legendre quadrature inside an 8-step table.
 */
export class TimeWarp {
  /** Where the motion passes key i, as a fraction of the key span (0 … 1). */
  readonly breaks: number[];
  /** Whether the curve time follows the arc length (constant speed over a path of nonzero length). */
  readonly arcLength: boolean;
  /** The path's arc length (every segment's). */
  readonly total: number;
  private readonly lengths: number[][];

  /**
   * `speed(i, s)`: |dp/ds| on segment i at its local s; `scale`: 1 + the largest |coordinate| of the curve at the
   * key times (a path shorter than NEGLIGIBLE_LENGTH of it is still). Null when the timing is the keys' own (no warp).
   */
  static of(times: readonly number[], timing: Timing | undefined, speed: (i: number, s: number) => number, scale: number): TimeWarp | null {
    if (timing === undefined || times.length < 2 || (timing.mode === 'keys' && timing.ease === 'none')) return null;
    return new TimeWarp(times, timing, speed, scale);
  }

  private constructor(private readonly times: readonly number[], private readonly timing: Timing, private readonly speed: (i: number, s: number) => number, scale: number) {
    this.lengths = times.slice(1).map((_, i) => arcTable(speed, i));
    const total = this.lengths.reduce((sum, table) => sum + table[ARC_STEPS], 0);
    this.total = total;
    this.arcLength = timing.mode === 'constant-speed' && total > NEGLIGIBLE_LENGTH * scale && Number.isFinite(total);
    const start = times[0];
    const span = times[times.length - 1] - start;
    let covered = 0;
    this.breaks = times.map((t, i) => {
      if (i === times.length - 1) return 1;
      const b = this.arcLength ? Math.min(1, covered / total) : (t - start) / span;
      covered += this.lengths[i][ARC_STEPS];
      return b;
    });
  }

  get start(): number {
    return this.times[0];
  }

  get span(): number {
    return this.times[this.times.length - 1] - this.times[0];
  }

  /** The curve time at sample time t, and the eased fraction's first two derivatives in t (0 outside the keys). */
  warp(t: number): WarpedTime {
    const last = this.times[this.times.length - 1];
    if (!(t >= this.start && t <= last)) return { curveTime: t, rate: 0, rate2: 0 };
    const span = this.span;
    const u = Math.min(1, (t - this.start) / span);
    let v: number, dv: number, ddv: number;
    if (this.timing.easeScope === 'whole') {
      [v, dv, ddv] = easeAt(this.timing.ease, u);
    } else {
      const i = this.breakIndex(Math.min(u, BELOW_ONE));
      const from = this.breaks[i];
      const width = this.breaks[i + 1] - from;
      const [e, e1, e2] = easeAt(this.timing.ease, Math.min(1, (u - from) / width));
      [v, dv, ddv] = [from + width * e, e1, e2 / width];
    }
    const rate = dv / span;
    const rate2 = ddv / (span * span);
    if (!this.arcLength) return { curveTime: this.start + span * v, rate, rate2 };
    if (!(v < 1)) return { curveTime: last, rate, rate2 };
    const j = this.breakIndex(Math.max(0, v));
    const s = this.arcInverse(j, (v - this.breaks[j]) * this.total);
    return { curveTime: this.times[j] + s * (this.times[j + 1] - this.times[j]), rate, rate2 };
  }

  /** dt'/dt and d²t'/dt² at `warped`, given the curve's velocity and acceleration there (per curve time). */
  rates(warped: WarpedTime, velocity: vec3, acceleration: vec3): [number, number] {
    let g1 = this.span; // t' = start + span v
    let g2 = 0;
    if (this.arcLength) {
      const speed = Math.hypot(velocity[0], velocity[1], velocity[2]);
      const dot = velocity[0] * acceleration[0] + velocity[1] * acceleration[1] + velocity[2] * acceleration[2];
      g1 = speed > TINY_SPEED * (this.total / this.span) ? this.total / speed : 0;
      g2 = g1 === 0 ? 0 : (-g1 * g1 * dot) / (speed * speed);
    }
    return [g1 * warped.rate, g2 * warped.rate * warped.rate + g1 * warped.rate2];
  }

  /** The times at which the motion passes each key (the first and last key: their own). */
  keyPassingTimes(): number[] {
    return this.breaks.map((b, i) => {
      if (i === 0 || i === this.breaks.length - 1) return this.times[i];
      const x = this.timing.easeScope === 'segment' ? b : easeInverse(this.timing.ease, b);
      return this.start + this.span * x;
    });
  }

  /** The last i with breaks[i] <= v < breaks[i + 1], for v in [0, 1). */
  private breakIndex(v: number): number {
    let lo = 0;
    let hi = this.breaks.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (this.breaks[mid] <= v) lo = mid;
      else hi = mid;
    }
    return lo;
  }

  /** The s where segment i has covered `target` of its length: Newton inside the table step, else bisection. */
  private arcInverse(i: number, target: number): number {
    const table = this.lengths[i];
    let k = 0;
    while (k < ARC_STEPS - 1 && table[k + 1] <= target) k++;
    const from = k / ARC_STEPS;
    let lo = from;
    let hi = (k + 1) / ARC_STEPS;
    const stepLength = table[k + 1] - table[k];
    if (!(stepLength > 0)) return from;
    const need = target - table[k];
    let s = from + (hi - lo) * Math.min(1, Math.max(0, need / stepLength));
    for (let iteration = 0; iteration < 60; iteration++) {
      const f = gaussLegendre(this.speed, i, from, s) - need;
      if (f === 0) return s;
      if (f > 0) hi = s;
      else lo = s;
      const speed = this.speed(i, s);
      const newton = speed > 0 ? s - f / speed : lo - 1;
      const next = newton > lo && newton < hi ? newton : (lo + hi) / 2;
      if (Math.abs(next - s) <= 1e-15) return next;
      s = next;
    }
    return s;
  }
}

/** Where a sample time goes: the curve time, and dv/dt, d²v/dt² of the eased fraction v. */
export interface WarpedTime {
  curveTime: number;
  rate: number;
  rate2: number;
}

/** Table steps per segment, each integrated by 5-point Gauss–Legendre. */
export const ARC_STEPS = 8;
/** constant-acceleration: speeds up over this fraction of the time, cruises, slows down over the same fraction. */
export const ACCEL_FRACTION = 0.25;
const BELOW_ONE = 1 - 2 ** -53;
/** Rounding, not motion: a path this short relative to its scale (see TimeWarp.of) is still. */
const NEGLIGIBLE_LENGTH = 1e-12;
const TINY_SPEED = 1e-9;
const NODES = [-0.906179845938664, -0.5384693101056831, 0, 0.5384693101056831, 0.906179845938664];
const WEIGHTS = [0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891];

/** ∫ speed(i, s) ds from s0 to s1, 5-point Gauss–Legendre (exact for polynomials up to degree 9). */
function gaussLegendre(speed: (i: number, s: number) => number, i: number, s0: number, s1: number): number {
  const half = (s1 - s0) / 2;
  const middle = (s0 + s1) / 2;
  let sum = 0;
  for (let k = 0; k < 5; k++) sum += WEIGHTS[k] * speed(i, middle + half * NODES[k]);
  return half * sum;
}

/** Segment i's arc length from its start to s = k / ARC_STEPS, k = 0 … ARC_STEPS. */
function arcTable(speed: (i: number, s: number) => number, i: number): number[] {
  const table = [0];
  for (let k = 0; k < ARC_STEPS; k++) table.push(table[k] + gaussLegendre(speed, i, k / ARC_STEPS, (k + 1) / ARC_STEPS));
  return table;
}

/** The ease at x in [0, 1] and its first two derivatives. */
export function easeAt(ease: Ease, x: number): [number, number, number] {
  switch (ease) {
    case 'sine':
      return [(1 - Math.cos(Math.PI * x)) / 2, (Math.PI / 2) * Math.sin(Math.PI * x), ((Math.PI * Math.PI) / 2) * Math.cos(Math.PI * x)];
    case 'constant-acceleration': {
      const a = ACCEL_FRACTION;
      const top = 1 / (1 - a);
      if (x < a) return [(top * x * x) / (2 * a), (top * x) / a, top / a];
      if (x > 1 - a) return [1 - (top * (1 - x) * (1 - x)) / (2 * a), (top * (1 - x)) / a, -top / a];
      return [top * (x - a / 2), top, 0];
    }
    case 'none':
      return [x, 1, 0];
  }
}

/** The x in [0, 1] where the ease reaches y (it increases strictly): bisection. */
export function easeInverse(ease: Ease, y: number): number {
  let lo = 0;
  let hi = 1;
  for (let k = 0; k < 60; k++) {
    const mid = (lo + hi) / 2;
    if (easeAt(ease, mid)[0] < y) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

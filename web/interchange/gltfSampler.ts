import { v4 } from '../core/float64';
import { slerpShortest } from '../core/ReferenceTrack';
import type { GltfInterpolation } from './positionSampler';

/** One glTF animation sampler as read from a file: float times and values, evaluated as the spec says. */
export class GltfSampler {
  constructor(
    readonly times: Float32Array,
    readonly values: Float32Array,
    readonly interpolation: GltfInterpolation,
    /** 3 for translation, 4 for rotation. */
    readonly size: number,
  ) {}

  /** Key k's value (CUBICSPLINE: the middle of its three). */
  value(out: number[], k: number): number[] {
    return this.element(out, k, 1);
  }

  /** Key k's in-tangent (0) or out-tangent (2), per second; CUBICSPLINE only. */
  tangent(out: number[], k: number, which: 0 | 2): number[] {
    return this.element(out, k, which);
  }

  /** The value at `time` (clamped to the keys); rotations normalized, LINEAR rotations by shortest-arc slerp. */
  at(out: number[], time: number): number[] {
    const t = this.times;
    const last = t.length - 1;
    if (time <= t[0] || last === 0) return this.value(out, 0);
    if (time >= t[last]) return this.value(out, last);
    let k = 0;
    while (t[k + 1] <= time) k++;
    const d = t[k + 1] - t[k];
    const s = (time - t[k]) / d;
    if (this.interpolation === 'STEP') return this.value(out, k);
    const a = this.value([], k);
    const b = this.value([], k + 1);
    if (this.interpolation === 'LINEAR') {
      if (this.size === 4) {
        const q = slerpShortest(v4(), Float64Array.from(a), Float64Array.from(b), s);
        for (let c = 0; c < 4; c++) out[c] = q[c];
        out.length = 4;
        return out;
      }
      for (let c = 0; c < this.size; c++) out[c] = a[c] + s * (b[c] - a[c]);
      return out;
    }
    const m0 = this.tangent([], k, 2);
    const m1 = this.tangent([], k + 1, 0);
    const s2 = s * s, s3 = s2 * s;
    for (let c = 0; c < this.size; c++) {
      out[c] = (2 * s3 - 3 * s2 + 1) * a[c] + d * (s3 - 2 * s2 + s) * m0[c] + (-2 * s3 + 3 * s2) * b[c] + d * (s3 - s2) * m1[c];
    }
    if (this.size === 4) {
      const n = Math.hypot(out[0], out[1], out[2], out[3]);
      for (let c = 0; c < 4; c++) out[c] /= n;
    }
    return out;
  }

  private element(out: number[], k: number, part: 0 | 1 | 2): number[] {
    const at = this.interpolation === 'CUBICSPLINE' ? (3 * k + part) * this.size : k * this.size;
    for (let c = 0; c < this.size; c++) out[c] = this.values[at + c];
    out.length = this.size;
    return out;
  }
}

import type { CompiledTrack } from '../core/Core';
import type { FatPolyline } from './FatPolyline';

/** Curve samples per second of animation, and the bound on their number. */
const SAMPLES_PER_SECOND = 90;
const MAX_SAMPLES = 4000;

/** A track's path drawn into a polyline: sampled densely by the core into one buffer, grown (doubling) as needed and reused. */
export class CurveSamples {
  private samples = new Float32Array(0);

  /** Samples `compiled` over its keys' span into `line` (nothing shown for a single key). */
  draw(line: FatPolyline, compiled: CompiledTrack): void {
    const span = compiled.endTime - compiled.startTime;
    const count = Math.min(MAX_SAMPLES, Math.max(2, Math.ceil(span * SAMPLES_PER_SECOND) + 1));
    if (this.samples.length < count * 3) this.samples = new Float32Array(count * 3 * 2);
    compiled.sampleCurve(compiled.startTime, compiled.endTime, count, this.samples);
    line.setPoints(this.samples, span > 0 ? count : 0);
  }
}

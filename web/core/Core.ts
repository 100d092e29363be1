import type { Pose, Track } from './types';

/** A track compiled into WASM memory: validated once, then sampled every frame without allocation. */
export interface CompiledTrack {
  /** Time of the first and the last key. */
  readonly startTime: number;
  readonly endTime: number;
  /** Writes the pose at `time` (a column-major 4x4) into `out` at `offset`; returns `out`. Throws TrackError for a non-finite time. */
  sample<T extends Pose>(time: number, out: T, offset?: number): T;
  /** Writes `count` positions (x, y, z) sampled at even times over [t0, t1] into `out`; returns `out`. */
  sampleCurve<T extends Float32Array | Float64Array>(t0: number, t1: number, count: number, out: T): T;
  /** Frees the WASM memory; the handle is unusable afterwards. */
  dispose(): void;
}

/** The WASM interpolation core. */
export interface Core {
  /** Validates and compiles a track; throws TrackError (which says which key) when it is refused. */
  compile(track: Track): CompiledTrack;
  /** One-off pose at `time` as 16 numbers (column-major 4x4, as three.js `Matrix4.elements`). */
  sample(track: Track, time: number): Float64Array;
  /** Which build was loaded: 'simd' or 'scalar'. */
  readonly variant: 'simd' | 'scalar';
}

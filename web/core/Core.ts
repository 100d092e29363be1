import type { Pose, Track } from './types';

/** Which segment a derivative at a key's own time is taken on: the one after the key or the one before. */
export type MotionSide = 'left' | 'right';

/** A track compiled into WASM memory: validated once, then sampled every frame without allocation. */
export interface CompiledTrack {
  /** Time of the first and the last key. */
  readonly startTime: number;
  readonly endTime: number;
  /** Writes the pose at `time` (a column-major 4x4) into `out` at `offset`; returns `out`. Throws TrackError for a non-finite time. */
  sample<T extends Pose>(time: number, out: T, offset?: number): T;
  /** Writes `count` positions (x, y, z) sampled at even times over [t0, t1] into `out`; returns `out`. */
  sampleCurve<T extends Float32Array | Float64Array>(t0: number, t1: number, count: number, out: T): T;
  /**
   * Writes the analytic motion at `time` into `out` at `offset` (9 numbers): velocity (0–2), acceleration (3–5) and
   * world-frame angular velocity (6–8, rad per unit time). At a key's own time `side` takes the segment after it
   * ('right') or before it ('left'); 0 where the pose is held. Returns `out`. Throws TrackError for a non-finite time.
   */
  sampleMotion<T extends Pose>(time: number, side: MotionSide, out: T, offset?: number): T;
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

// The motion part of the C ABI (wasm/README.md, kf_track_sample_motion), typed apart from the loader's CoreExports.
import type { MotionSide } from './Core';
import type { CoreExports } from './wasmLoader';

/** The motion export of keyframe-core.wasm; the status is 0, a TrackErrorCode, or MOTION_UNKNOWN_SIDE. */
export interface MotionExports {
  kf_track_sample_motion(track: number, time: number, side: number, out9: number): number;
}

/** Doubles the core writes per motion sample: velocity, acceleration, angular velocity. */
export const MOTION_DOUBLES = 9;
/** The wire code of each side is its index (kf::Side). */
export const MOTION_SIDES: readonly MotionSide[] = ['right', 'left'];
/** kf::MotionError::UnknownSide. */
export const MOTION_UNKNOWN_SIDE = 201;

/** The core's exports as MotionExports (both .wasm builds have it; the loader checked the ABI version). */
export function motionExports(exports: CoreExports): MotionExports {
  return exports as unknown as MotionExports;
}

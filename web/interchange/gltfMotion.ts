import { ReferenceTrack } from '../core/ReferenceTrack';
import { resolvedMethods, type ResolvedMethods, type Track } from '../core/types';
import { GltfExportError } from './GltfExportError';
import { positionSampler, type GltfInterpolation, type MotionSampler } from './positionSampler';
import { rotationSampler } from './rotationSampler';

/** The largest angle error an Euler-angle or squad orientation may have once resampled, in degrees. */
export const EULER_TOLERANCE_DEGREES = 0.05;

/** One glTF sampler as it is written: float times and values. */
export interface SamplerArrays {
  readonly input: Float32Array;
  readonly output: Float32Array;
  readonly interpolation: GltfInterpolation;
}

/** What the export kept exactly and what it resampled, with the figures (for the dialog and the tests). */
export interface MotionReport {
  readonly methods: ResolvedMethods;
  readonly position: { readonly interpolation: GltfInterpolation; readonly keys: number };
  readonly orientation: {
    readonly interpolation: GltfInterpolation;
    readonly keys: number;
    readonly exact: boolean;
    readonly insertedKeys: number;
    readonly maxErrorDegrees: number;
  };
  /** Seconds added to every time (glTF times start at 0 or later). */
  readonly timeShift: number;
}

/** A track as the translation and rotation samplers of one glTF node. */
export interface GltfMotion {
  readonly translation: SamplerArrays;
  readonly rotation: SamplerArrays;
  readonly report: MotionReport;
}

/** The document's motion as glTF samplers: the position exactly, the orientation exactly or resampled (see rotationSampler). */
export function gltfMotion(track: Track, eulerToleranceDegrees = EULER_TOLERANCE_DEGREES): GltfMotion {
  // The samplers' keys are the document's keys at their own times, so they carry the keys' own timing (a timing's
  // warped motion would need resampling, which this exporter does not do yet).
  const { timing: _, ...keysTimed } = track;
  const ref = new ReferenceTrack(keysTimed);
  const timeShift = Math.max(0, -ref.times[0]);
  const position = positionSampler(ref);
  const rotation = rotationSampler(ref, (eulerToleranceDegrees * Math.PI) / 180);
  return {
    translation: toArrays(position, timeShift),
    rotation: toArrays(rotation, timeShift),
    report: {
      methods: resolvedMethods(track),
      position: { interpolation: position.interpolation, keys: position.times.length },
      orientation: {
        interpolation: rotation.interpolation,
        keys: rotation.times.length,
        exact: rotation.exact,
        insertedKeys: rotation.insertedKeys,
        maxErrorDegrees: (rotation.maxError * 180) / Math.PI,
      },
      timeShift,
    },
  };
}

/** Float arrays for the file; refused when two times round to one float (glTF times must increase). */
function toArrays(sampler: MotionSampler, timeShift: number): SamplerArrays {
  const input = Float32Array.from(sampler.times, (t) => t + timeShift);
  for (let k = 1; k < input.length; k++) {
    if (!(input[k] > input[k - 1])) throw new GltfExportError('timesCollide', { key: String(k + 1), time: String(sampler.times[k]) });
  }
  return { input, output: Float32Array.from(sampler.values), interpolation: sampler.interpolation };
}

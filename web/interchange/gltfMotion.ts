import { ReferenceTrack } from '../core/ReferenceTrack';
import { KEYS_TIMING, resolvedMethods, type ResolvedMethods, type Timing, type Track } from '../core/types';
import { floatGap } from './adaptiveKeys';
import { GltfExportError } from './GltfExportError';
import { positionSampler, type CheckedSampler, type GltfInterpolation, type MotionSampler } from './positionSampler';
import { rotationSampler } from './rotationSampler';
import { passingBreaks, pathDiagonal, shownMotion, timedPosition, timedRotation, type PoseSource } from './timedSamplers';

/** The largest angle error a resampled orientation may have (Euler angles, squad, a timing), in degrees. */
export const EULER_TOLERANCE_DEGREES = 0.05;
/** The largest distance a resampled (timed) position may have, as a share of the diagonal of the path's box. */
export const POSITION_TOLERANCE = 1e-4;
/** The most keys a resampled channel may take; a motion that needs more is refused. */
export const MAX_RESAMPLED_KEYS = 50_000;
/** Rounding, not motion: a still path's positions still differ by this share of the scene. */
const STILL_PATH = 1e-12;

/** One glTF sampler as it is written: float times and values. */
export interface SamplerArrays {
  readonly input: Float32Array;
  readonly output: Float32Array;
  readonly interpolation: GltfInterpolation;
}

/** One channel as written: exact (the method's own keys) or resampled as LINEAR keys, with the figures. */
export interface ChannelReport {
  readonly interpolation: GltfInterpolation;
  readonly keys: number;
  readonly kind: 'exact' | 'resampled';
  /** Keys beyond the document's own (exact: the halfway keys of turns of nearly 180°). */
  readonly insertedKeys: number;
  /** The largest error found at the checked points, and the tolerance it was held to (0 when exact): scene units for the position, degrees for the orientation. */
  readonly maxError: number;
  readonly tolerance: number;
}

/** What the export kept exactly and what it resampled, with the figures (for the dialog and the tests). */
export interface MotionReport {
  readonly methods: ResolvedMethods;
  /** The timing the channels were resampled for; null for the keys' own. */
  readonly timing: Timing | null;
  readonly position: ChannelReport;
  readonly orientation: ChannelReport;
  /** Seconds added to every time (glTF times start at 0 or later). */
  readonly timeShift: number;
}

/** A track as the translation and rotation samplers of one glTF node. */
export interface GltfMotion {
  readonly translation: SamplerArrays;
  readonly rotation: SamplerArrays;
  readonly report: MotionReport;
}

export interface GltfMotionOptions {
  readonly eulerToleranceDegrees?: number;
  readonly maxKeys?: number;
  /** The poses a timing is resampled from: the core's compiled track (else the slower TS reference). */
  readonly pose?: PoseSource;
}

/**
 * The document's motion as glTF samplers, as the app shows it. With the keys' own timing: the position exactly,
 * the orientation exactly or resampled (see rotationSampler). With another timing both are resampled through the
 * warped time (see timedSamplers). Refused (GltfExportError) when a channel needs more than `maxKeys` keys.
 */
export function gltfMotion(track: Track, options: GltfMotionOptions = {}): GltfMotion {
  const ref = new ReferenceTrack(track);
  const timeShift = Math.max(0, -ref.times[0]);
  const degrees = options.eulerToleranceDegrees ?? EULER_TOLERANCE_DEGREES;
  const maxKeys = options.maxKeys ?? MAX_RESAMPLED_KEYS;
  const gap = floatGap(timeShift);
  const angle = { tolerance: (degrees * Math.PI) / 180, maxKeys, gap };
  let position: CheckedSampler | null;
  let rotation: CheckedSampler | null;
  let positionTolerance = 0;
  if (ref.warp === null) {
    position = { ...positionSampler(ref), exact: true, insertedKeys: 0, maxError: 0 };
    rotation = rotationSampler(ref, angle);
  } else {
    const breaks = passingBreaks(ref, gap);
    const scale = ref.positions.reduce((m, p) => Math.max(m, 1 + Math.abs(p[0]), 1 + Math.abs(p[1]), 1 + Math.abs(p[2])), 1);
    const shown = shownMotion(ref, options.pose);
    positionTolerance = POSITION_TOLERANCE * pathDiagonal(shown, breaks) + STILL_PATH * scale;
    position = timedPosition(shown, breaks, { tolerance: positionTolerance, maxKeys, gap });
    rotation = timedRotation(ref, shown, breaks, angle);
  }
  if (!position) throw new GltfExportError('tooManyPositionKeys', { keys: maxKeys.toLocaleString('en') });
  if (!rotation) throw new GltfExportError('tooManyOrientationKeys', { keys: maxKeys.toLocaleString('en') });
  return {
    translation: toArrays(position, timeShift),
    rotation: toArrays(rotation, timeShift),
    report: {
      methods: resolvedMethods(track),
      timing: ref.warp && track.timing ? { ...KEYS_TIMING, ...track.timing } : null,
      position: channelReport(position, positionTolerance, 1),
      orientation: channelReport(rotation, degrees, 180 / Math.PI),
      timeShift,
    },
  };
}

function channelReport(sampler: CheckedSampler, tolerance: number, unit: number): ChannelReport {
  return {
    interpolation: sampler.interpolation, keys: sampler.times.length, kind: sampler.exact ? 'exact' : 'resampled',
    insertedKeys: sampler.insertedKeys, maxError: sampler.maxError * unit, tolerance: sampler.exact ? 0 : tolerance,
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

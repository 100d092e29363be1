import { bezierPassesThrough } from '../core/bezierGroups';
import { v3 } from '../core/float64';
import type { ReferenceTrack } from '../core/ReferenceTrack';

export type GltfInterpolation = 'LINEAR' | 'STEP' | 'CUBICSPLINE';

/** A glTF animation sampler in double: key times, and per key its value (CUBICSPLINE: in-tangent, value, out-tangent). */
export interface MotionSampler {
  readonly times: number[];
  readonly values: number[];
  readonly interpolation: GltfInterpolation;
}

/** A sampler with what writing it cost: exact, or resampled with the keys it added and its largest error. */
export interface CheckedSampler extends MotionSampler {
  /** True when the keys give the document's motion exactly (up to float precision). */
  readonly exact: boolean;
  /** Keys added beyond the document's own (a timed one's: the times it passes them). */
  readonly insertedKeys: number;
  /** The largest error found at the checked points (0 when exact): scene units, or radians for a rotation. */
  readonly maxError: number;
}

/**
 * The position as glTF keys that give exactly the method's curve. Linear: LINEAR on the keys. Every
 * other method is one cubic in time between its knots (each key; a Bézier track's group ends), and a
 * cubic is fixed by its end values and end velocities: CUBICSPLINE with the velocity (per second, as
 * glTF's Appendix C wants) arriving at the knot as in-tangent and leaving it as out-tangent. So a
 * Bézier joint keeps its corner, and uneven keys keep their different speeds on the two sides.
 */
export function positionSampler(ref: ReferenceTrack): MotionSampler {
  const n = ref.keyCount;
  if (ref.track.position === 'linear' || n === 1) {
    return { times: [...ref.times], values: ref.positions.flatMap((p) => [...p]), interpolation: 'LINEAR' };
  }
  const bezier = ref.track.position === 'bezier';
  const times = ref.times.filter((_, i) => !bezier || bezierPassesThrough(i, n));
  const values: number[] = [];
  const p = v3();
  for (const t of times) {
    values.push(...ref.positionDerivativeAt(p, t, 1, 'left'));
    values.push(...ref.positionAt(p, t));
    values.push(...ref.positionDerivativeAt(p, t, 1, 'right'));
  }
  return { times, values, interpolation: 'CUBICSPLINE' };
}

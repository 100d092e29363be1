// Uniform cubic B-spline position as a student may have computed it: the slides' printed X₀, keys shifted by one,
// or the end points repeated instead of the phantoms; on the keys or, for the interpolating one, the solved points.
import { vec3 } from 'gl-matrix';
import { bsplineBasis } from '../../core/basis';
import { v3 } from '../../core/float64';
import { weightedSum, type ReferenceTrack } from '../../core/ReferenceTrack';

export interface BSplineVariant {
  /** 'slides': X₀ = s³/6 + s²/2 + s/2 + 1/6 as printed (meant: (1−s)³/6); X₁ … X₃ as they should be. */
  readonly basis: 'uniform' | 'slides';
  /** 'clamped': P₋₁ = P₀ and Pₙ = Pₙ₋₁ instead of 2P₀ − P₁ and 2Pₙ₋₁ − Pₙ₋₂. */
  readonly ends: 'phantom' | 'clamped';
  /** 1: segment i from points i … i+3 instead of i−1 … i+2 (past the end, each point extends the last two). */
  readonly shift: 0 | 1;
}

const slidesX0 = (s: number): number => s * s * s / 6 + s * s / 2 + s / 2 + 1 / 6;

/** The position of `ref`'s B-spline (its control points with phantom ends; 2 keys or more) in the variant. */
export function bsplineVariant(ref: ReferenceTrack, variant: BSplineVariant): (out: vec3, time: number) => vec3 {
  const points = [...ref.controlPoints]; // P₋₁ … Pₙ
  const last = points.length - 1;
  if (variant.ends === 'clamped') {
    points[0] = points[1];
    points[last] = points[last - 1];
  }
  if (variant.shift === 1) points.push(vec3.sub(v3(), vec3.scale(v3(), points[last], 2), points[last - 1]));
  const w = new Float64Array(4);
  return (out, time) => {
    const { index, s } = ref.segmentAt(time);
    bsplineBasis(w, s);
    if (variant.basis === 'slides') w[0] = slidesX0(s);
    return weightedSum(out, points, index + variant.shift, w, 4);
  };
}

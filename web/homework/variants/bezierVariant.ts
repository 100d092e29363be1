// Bézier position as a student may have computed it: the slides' printed basis, or s over one key interval.
import type { vec3 } from 'gl-matrix';
import { bernsteinBasis } from '../../core/basis';
import { bezierGroup, bezierGroupParameter, type BezierGroup } from '../../core/bezierGroups';
import { weightedSum, type ReferenceTrack } from '../../core/ReferenceTrack';

export interface BezierVariant {
  /** 'slides': (u−1) where (1−u) is meant, so the terms of odd power in it change sign: (u−1)³, 3(u−1)²u, 3(u−1)u², u³. */
  readonly basis: 'bernstein' | 'slides';
  /** 'segment': the curve parameter is the key interval's own s instead of u over the group of three. */
  readonly parameter: 'group' | 'segment';
}

/** The position of `ref`'s keys as Bézier groups (the core's grouping, a short last group of lower degree) in the variant. */
export function bezierVariant(ref: ReferenceTrack, variant: BezierVariant): (out: vec3, time: number) => vec3 {
  const group: BezierGroup = { first: 0, last: 0 };
  const w = new Float64Array(4);
  return (out, time) => {
    const { index, s } = ref.segmentAt(time);
    bezierGroup(group, index, ref.keyCount);
    const u = variant.parameter === 'group' ? bezierGroupParameter(group, ref.times, time) : s;
    const degree = group.last - group.first;
    bernsteinBasis(w, degree, u);
    if (variant.basis === 'slides') for (let k = 0; k <= degree; k++) if ((degree - k) % 2 === 1) w[k] = -w[k];
    return weightedSum(out, ref.positions, group.first, w, degree + 1);
  };
}

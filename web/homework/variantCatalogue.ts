// The candidates a student's output is compared with: the document's own methods first, then each mistake and
// other method of the catalogue that applies to them, in the order ties are named.
import { mat3, type quat, type vec3 } from 'gl-matrix';
import { v4 } from '../core/float64';
import { ReferenceTrack } from '../core/ReferenceTrack';
import {
  EULER_ORDERS, LECTURE_ORIENTATION_METHODS, LECTURE_TANGENT_MODES, POSITION_METHODS, resolvedMethods, type Track,
} from '../core/types';
import type { Candidate } from './candidate';
import type { DiagnosisCode } from './homeworkTypes';
import { bezierVariant } from './variants/bezierVariant';
import { bsplineVariant } from './variants/bsplineVariant';
import { longArcSlerp, nlerp } from './variants/quatVariants';

type PositionAt = (out: vec3, time: number) => vec3;
type RotationAt = (out: quat, time: number) => quat;

const positionCandidate = (code: DiagnosisCode | null, at: PositionAt): Candidate => ({ code, write: (out, time) => { at(out, time); } });

function rotationCandidate(code: DiagnosisCode | null, at: RotationAt): Candidate {
  const q = v4();
  return { code, write: (out, time) => { mat3.fromQuat(out, at(q, time)); } };
}

const referencePosition = (track: Track): PositionAt => {
  const ref = new ReferenceTrack(track);
  return (out, time) => ref.positionAt(out, time);
};
const referenceRotation = (track: Track): RotationAt => {
  const ref = new ReferenceTrack(track);
  return (out, time) => ref.rotationAt(out, time);
};

/** The position candidates of `track`: its own method, its method's mistakes, the other methods (Hermite with its tangents). */
export function positionCandidates(track: Track): Candidate[] {
  const { position, tangents } = resolvedMethods(track);
  const ref = new ReferenceTrack(track);
  const list = [positionCandidate(null, referencePosition(track))];
  const moving = ref.keyCount > 1;
  if (position === 'hermite') {
    for (const mode of LECTURE_TANGENT_MODES) {
      if (mode !== tangents) list.push(positionCandidate(`hermite-tangents:${mode}`, referencePosition({ ...track, tangents: mode })));
    }
  }
  if (position === 'bezier' && moving) {
    list.push(positionCandidate('bezier-slides-basis', bezierVariant(ref, { basis: 'slides', parameter: 'group' })));
    list.push(positionCandidate('bezier-segment-time', bezierVariant(ref, { basis: 'bernstein', parameter: 'segment' })));
  }
  if ((position === 'bspline' || position === 'bspline-interpolating') && moving) {
    list.push(positionCandidate('bspline-slides-basis', bsplineVariant(ref, { basis: 'slides', ends: 'phantom', shift: 0 })));
    list.push(positionCandidate('bspline-index-shift', bsplineVariant(ref, { basis: 'uniform', ends: 'phantom', shift: 1 })));
    list.push(positionCandidate('bspline-clamped-ends', bsplineVariant(ref, { basis: 'uniform', ends: 'clamped', shift: 0 })));
  }
  for (const method of POSITION_METHODS) {
    if (method !== position) list.push(positionCandidate(`position-method:${method}`, referencePosition({ ...track, position: method })));
  }
  return list;
}

/** The orientation candidates of `track`: its own method, its method's mistakes, the other methods (Euler in its order). */
export function orientationCandidates(track: Track): Candidate[] {
  const { orientation, eulerOrder } = resolvedMethods(track);
  const ref = new ReferenceTrack(track);
  const list = [rotationCandidate(null, referenceRotation(track))];
  if (orientation === 'slerp' && ref.keyCount > 1) {
    list.push(rotationCandidate('slerp-long-arc', longArcSlerp(ref)));
    list.push(rotationCandidate('slerp-nlerp', nlerp(ref)));
  }
  if (orientation === 'euler') {
    for (const order of EULER_ORDERS) {
      if (order !== eulerOrder) list.push(rotationCandidate(`euler-order:${order}`, referenceRotation({ ...track, eulerOrder: order })));
    }
  }
  for (const method of LECTURE_ORIENTATION_METHODS) {
    if (method !== orientation) list.push(rotationCandidate(`orientation-method:${method}`, referenceRotation({ ...track, orientation: method })));
  }
  return list;
}

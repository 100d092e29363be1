// Quaternion interpolation as a student may have computed it: slerp without the sign check, or normalized lerp.
import { quat } from 'gl-matrix';
import { v4 } from '../../core/float64';
import { slerpArc, type ReferenceTrack } from '../../core/ReferenceTrack';

/** Slerp between the keys' quaternions as stored in the document, the long way round where their dot product is negative. */
export function longArcSlerp(ref: ReferenceTrack): (out: quat, time: number) => quat {
  return (out, time) => {
    const { index, s } = ref.segmentAt(time);
    return slerpArc(out, ref.rotations[index], ref.rotations[index + 1], s);
  };
}

/** Normalized linear interpolation on the shorter side: ((1−s)q₀ + s q₁)/|…| (not of constant angular speed). */
export function nlerp(ref: ReferenceTrack): (out: quat, time: number) => quat {
  const b = v4();
  return (out, time) => {
    const { index, s } = ref.segmentAt(time);
    const a = ref.rotations[index];
    quat.copy(b, ref.rotations[index + 1]);
    if (quat.dot(a, b) < 0) quat.scale(b, b, -1);
    return quat.normalize(out, quat.lerp(out, a, b, s));
  };
}

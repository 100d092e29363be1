import { mat4, quat, vec3, vec4 } from 'gl-matrix';
import { bernsteinBasis, bsplineBasis, hermiteBasis } from '../core/basis';
import { bezierGroup, bezierGroupParameter, type BezierGroup } from '../core/bezierGroups';
import { eulerToQuat } from '../core/eulerAngles';
import type { ReferenceTrack } from '../core/ReferenceTrack';
import type { OrientationMethod, PositionMethod } from '../core/types';

/** Below this angle between q₀ and q₁ the slerp weights are the linear ones (sin θ would be 0). */
const TINY_ANGLE = 1e-9;

/**
 * What the sample program's `UpdateModelMat(time, mat)` computes at one time, step by step and in its own names.
 * Every array is written in place by traceUpdateModelMat (no allocation per frame).
 */
export interface UpdateModelMatTrace {
  time: number;
  keyCount: number;
  /** 'before' / 'after': the time is outside the keys and is held at the first / last key's pose. */
  clamped: 'before' | 'after' | null;
  /** The segment number (0-based, keyframes[seg_no] … keyframes[seg_no + 1]) and the local s in [0, 1]. */
  segNo: number;
  s: number;
  position: PositionMethod;
  /** Bézier: the group number floor(seg_no / 3) and the group's s (−1 and NaN for the other methods). */
  bezierSegNo: number;
  bezierS: number;
  /** The points the formula weighs, x y z each (up to 4); for Hermite p₀, p₁, then the tangents v₀, v₁ as used in s. */
  points: Float64Array;
  pointCount: number;
  /** Each point's number: a key index; for the B-spline the control point's (−1 and keyCount are the phantom ends). */
  pointIndex: Int32Array;
  /** The basis weights, one per point (Hermite: H₀, H₁, h₀, h₁). */
  weights: Float64Array;
  /** Hermite: what the tangents are multiplied by in s (the segment's duration; 1 for the sample code's axis). */
  tangentScale: number;
  p: Float64Array;
  orientation: OrientationMethod;
  /** The keys' unit quaternions (x y z w) as stored; q1Used is q₁ or −q₁, whichever is nearer to q₀. */
  q0: Float64Array;
  q1: Float64Array;
  q1Used: Float64Array;
  dot: number;
  /** The angle between q₀ and q1Used (radians) and the slerp weights of q₀ and q1Used. */
  theta: number;
  w0: number;
  w1: number;
  /** Euler: the keys' angles and the interpolated ones (radians, x y z in the track's order's letters). */
  euler0: Float64Array;
  euler1: Float64Array;
  euler: Float64Array;
  /** None: the key whose orientation is held. */
  heldKey: number;
  q: Float64Array;
  /** The float mat[16] to write: column-major, as glMultMatrixf takes it (translation in mat[12], [13], [14]). */
  mat: Float64Array;
}

/** A trace to be filled by traceUpdateModelMat. */
export function createTrace(): UpdateModelMatTrace {
  return {
    time: NaN, keyCount: 0, clamped: null, segNo: 0, s: 0, position: 'linear', bezierSegNo: -1, bezierS: NaN,
    points: new Float64Array(12), pointCount: 0, pointIndex: new Int32Array(4), weights: new Float64Array(4), tangentScale: 1,
    p: new Float64Array(3), orientation: 'none', q0: new Float64Array(4), q1: new Float64Array(4), q1Used: new Float64Array(4),
    dot: NaN, theta: NaN, w0: NaN, w1: NaN, euler0: new Float64Array(3), euler1: new Float64Array(3), euler: new Float64Array(3),
    heldKey: 0, q: new Float64Array(4), mat: new Float64Array(16),
  };
}

const group: BezierGroup = { first: 0, last: 0 };

/** Fills `out` with what UpdateModelMat computes for `track` at `time`; the pose equals the core's. */
export function traceUpdateModelMat(out: UpdateModelMatTrace, track: ReferenceTrack, time: number): UpdateModelMatTrace {
  const times = track.times;
  const last = times.length - 1;
  out.time = time;
  out.keyCount = times.length;
  out.clamped = last > 0 && time < times[0] ? 'before' : last > 0 && time > times[last] ? 'after' : null;
  const segment = track.segmentAt(time);
  out.segNo = segment.index;
  out.s = segment.s;
  tracePosition(out, track, time);
  traceOrientation(out, track, time);
  return writeMatrix(out);
}

function tracePosition(out: UpdateModelMatTrace, track: ReferenceTrack, time: number): void {
  const i = out.segNo;
  out.position = track.track.position;
  out.bezierSegNo = -1;
  out.bezierS = NaN;
  out.tangentScale = 1;
  if (out.keyCount === 1) {
    usePoints(out, track.positions, 0, 0, 1);
    out.weights[0] = 1;
  } else {
    switch (out.position) {
      case 'linear':
        usePoints(out, track.positions, i, i, 2);
        bernsteinBasis(out.weights, 1, out.s);
        break;
      case 'hermite':
        usePoints(out, track.positions, i, i, 2);
        out.tangentScale = track.tangentScale(i);
        usePoint(out, 2, track.tangents[i], i, out.tangentScale);
        usePoint(out, 3, track.incomingTangents[i + 1], i + 1, out.tangentScale);
        out.pointCount = 4;
        hermiteBasis(out.weights, out.s);
        break;
      case 'bezier': {
        bezierGroup(group, i, out.keyCount);
        out.bezierSegNo = group.first / 3;
        out.bezierS = bezierGroupParameter(group, track.times, time);
        usePoints(out, track.positions, group.first, group.first, group.last - group.first + 1);
        bernsteinBasis(out.weights, group.last - group.first, out.bezierS);
        break;
      }
      case 'bspline':
      case 'bspline-interpolating':
        // controlPoints[0] is the phantom P₋₁: segment i weighs P_{i−1} … P_{i+2}.
        usePoints(out, track.controlPoints, i, i - 1, 4);
        bsplineBasis(out.weights, out.s);
        break;
    }
  }
  const p = out.p;
  p.fill(0);
  for (let k = 0; k < out.pointCount; k++) {
    const w = out.weights[k];
    for (let c = 0; c < 3; c++) p[c] += w * out.points[3 * k + c];
  }
}

/** Points points[from … from + count − 1] into out.points, numbered firstIndex, firstIndex + 1, …. */
function usePoints(out: UpdateModelMatTrace, points: readonly vec3[], from: number, firstIndex: number, count: number): void {
  for (let k = 0; k < count; k++) usePoint(out, k, points[from + k], firstIndex + k, 1);
  out.pointCount = count;
}

function usePoint(out: UpdateModelMatTrace, slot: number, point: vec3, index: number, scale: number): void {
  for (let c = 0; c < 3; c++) out.points[3 * slot + c] = point[c] * scale;
  out.pointIndex[slot] = index;
}

function traceOrientation(out: UpdateModelMatTrace, track: ReferenceTrack, time: number): void {
  const i = out.segNo;
  const r = track.rotations;
  const single = out.keyCount === 1;
  out.orientation = track.track.orientation;
  vec4.copy(out.q0, r[i]);
  vec4.copy(out.q1, r[single ? i : i + 1]);
  out.dot = vec4.dot(out.q0, out.q1);
  vec4.copy(out.q1Used, out.q1);
  out.theta = out.w0 = out.w1 = NaN;
  out.heldKey = i;
  if (single) {
    vec4.copy(out.q, out.q0);
    return;
  }
  switch (out.orientation) {
    case 'none':
      out.heldKey = time < track.times[i + 1] ? i : i + 1;
      vec4.copy(out.q, r[out.heldKey]);
      return;
    case 'euler':
      vec3.copy(out.euler0, track.eulers[i]);
      vec3.copy(out.euler1, track.eulers[i + 1]);
      vec3.lerp(out.euler, out.euler0, out.euler1, out.s);
      eulerToQuat(out.q, out.euler, track.eulerOrder);
      return;
    case 'slerp':
      slerpWeights(out);
      vec4.scale(out.q, out.q0, out.w0);
      vec4.scaleAndAdd(out.q, out.q, out.q1Used, out.w1);
      quat.normalize(out.q, out.q);
      return;
    case 'squad':
      // Not a lecture method: no step of the sample program's to show, only the app's q (the inspector says so).
      track.rotationAt(out.q, time);
      return;
  }
}

/** The shorter arc (q₁ negated when q₀·q₁ < 0), θ and the weights sin((1−s)θ)/sin θ, sin(sθ)/sin θ. */
function slerpWeights(out: UpdateModelMatTrace): void {
  if (out.dot < 0) vec4.negate(out.q1Used, out.q1);
  const s = out.s;
  // θ from the chord and the sum (as the core does), accurate for nearly equal quaternions too.
  let diff = 0;
  let sum = 0;
  for (let c = 0; c < 4; c++) {
    diff += (out.q1Used[c] - out.q0[c]) ** 2;
    sum += (out.q1Used[c] + out.q0[c]) ** 2;
  }
  out.theta = 2 * Math.atan2(Math.sqrt(diff), Math.sqrt(sum));
  if (out.theta < TINY_ANGLE) {
    out.w0 = 1 - s;
    out.w1 = s;
    return;
  }
  const sine = Math.sin(out.theta);
  out.w0 = Math.sin((1 - s) * out.theta) / sine;
  out.w1 = Math.sin(s * out.theta) / sine;
}

function writeMatrix(out: UpdateModelMatTrace): UpdateModelMatTrace {
  mat4.fromRotationTranslation(out.mat, out.q, out.p);
  return out;
}

import { mat4, quat, vec3, vec4 } from 'gl-matrix';
import { bernsteinBasis, bsplineBasis, hermiteBasis } from './basis';
import { eulerToQuat, quatToEuler } from './eulerAngles';
import { solveInterpolatingBSpline, bsplineWithPhantoms } from './bsplineControlPoints';
import { TrackError, TrackErrorCode } from './TrackError';
import type { EulerOrder, Track } from './types';
import { validateTrack } from './validateTrack';
import { v3, v4 } from './float64';

/**
 * The plain statement of the interpolation math in double precision: the oracle the WASM core is
 * tested against. Like the core it prepares a track once (normalized rotations, tangents, control
 * points, Euler angles) and then samples it; it is written for reading, not for speed.
 */
export class ReferenceTrack {
  readonly track: Track;
  readonly times: number[];
  readonly positions: vec3[];
  readonly rotations: quat[];
  /** Hermite tangents per unit time, one per key. */
  readonly tangents: vec3[];
  /** B-spline control points P_{-1}..P_n (phantoms at both ends); solved ones for the interpolating B-spline. */
  readonly controlPoints: vec3[];
  /** Each key's Euler angles in the track's order. */
  readonly eulers: vec3[];
  readonly eulerOrder: EulerOrder;

  private readonly weights = new Float64Array(4);
  private readonly position = v3();
  private readonly rotation = v4();
  private readonly euler = v3();

  constructor(track: Track) {
    validateTrack(track);
    this.track = track;
    this.eulerOrder = track.eulerOrder ?? 'XYZ';
    this.times = track.keys.map((k) => k.time);
    this.positions = track.keys.map((k) => vec3.copy(v3(), k.position));
    this.rotations = track.keys.map((k) => quat.normalize(v4(), k.rotation));
    this.tangents = (track.tangents ?? 'catmull-rom') === 'forward-axis' ? this.forwardAxisTangents() : this.catmullRomTangents();
    const solved = track.position === 'bspline-interpolating' ? solveInterpolatingBSpline(this.positions) : this.positions;
    this.controlPoints = bsplineWithPhantoms(solved);
    this.eulers = this.rotations.map((q) => quatToEuler(v3(), q, this.eulerOrder) as vec3);
  }

  get keyCount(): number {
    return this.times.length;
  }

  /** Writes the pose at `time` (column-major 4x4) into `out`. */
  sample(out: mat4, time: number): mat4 {
    if (!Number.isFinite(time)) throw new TrackError(TrackErrorCode.NonFiniteSampleTime);
    this.positionAt(this.position, time);
    this.rotationAt(this.rotation, time);
    return mat4.fromRotationTranslation(out, this.rotation, this.position);
  }

  /** The segment index i (keys i, i+1) holding `time` and the local s in [0, 1]; clamped outside the keys. */
  segmentAt(time: number): { index: number; s: number } {
    const t = this.times;
    const last = t.length - 1;
    if (last === 0) return { index: 0, s: 0 };
    if (time <= t[0]) return { index: 0, s: 0 };
    if (time >= t[last]) return { index: last - 1, s: 1 };
    let lo = 0;
    let hi = last; // invariant: t[lo] <= time < t[hi]
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] <= time) lo = mid;
      else hi = mid;
    }
    return { index: lo, s: (time - t[lo]) / (t[lo + 1] - t[lo]) };
  }

  /** Writes the interpolated position at `time` into `out`. */
  positionAt(out: vec3, time: number): vec3 {
    if (this.keyCount === 1) return vec3.copy(out, this.positions[0]);
    const { index: i, s } = this.segmentAt(time);
    const p = this.positions;
    const w = this.weights;
    switch (this.track.position) {
      case 'linear':
        return vec3.lerp(out, p[i], p[i + 1], s);
      case 'hermite': {
        const d = this.times[i + 1] - this.times[i];
        hermiteBasis(w, s);
        vec3.scale(out, p[i], w[0]);
        vec3.scaleAndAdd(out, out, p[i + 1], w[1]);
        vec3.scaleAndAdd(out, out, this.tangents[i], w[2] * d);
        return vec3.scaleAndAdd(out, out, this.tangents[i + 1], w[3] * d);
      }
      case 'bezier': {
        const a = 3 * Math.floor(i / 3);
        const b = Math.min(a + 3, this.keyCount - 1);
        const u = (Math.min(Math.max(time, this.times[a]), this.times[b]) - this.times[a]) / (this.times[b] - this.times[a]);
        bernsteinBasis(w, b - a, u);
        return weightedSum(out, p, a, w, b - a + 1);
      }
      case 'bspline':
      case 'bspline-interpolating':
        bsplineBasis(w, s);
        return weightedSum(out, this.controlPoints, i, w, 4);
    }
  }

  /** Writes the interpolated unit rotation at `time` into `out`. */
  rotationAt(out: quat, time: number): quat {
    const r = this.rotations;
    if (this.keyCount === 1) return quat.copy(out, r[0]);
    const { index: i, s } = this.segmentAt(time);
    switch (this.track.orientation) {
      case 'none':
        return quat.copy(out, s < 1 ? r[i] : r[i + 1]);
      case 'euler': {
        const e = vec3.lerp(this.euler, this.eulers[i], this.eulers[i + 1], s);
        return eulerToQuat(out, e, this.eulerOrder) as quat;
      }
      case 'slerp':
        return slerpShortest(out, r[i], r[i + 1], s);
    }
  }

  private catmullRomTangents(): vec3[] {
    const p = this.positions;
    const t = this.times;
    const last = p.length - 1;
    return p.map((_, i) => {
      if (last === 0) return v3();
      const a = Math.max(i - 1, 0);
      const b = Math.min(i + 1, last);
      return vec3.scale(v3(), vec3.sub(v3(), p[b], p[a]), 1 / (t[b] - t[a]));
    });
  }

  /** The key's forward axis (local +Z, the model's front) times the speed to the next key (the last key: from the previous). */
  private forwardAxisTangents(): vec3[] {
    const p = this.positions;
    const t = this.times;
    const last = p.length - 1;
    return p.map((_, i) => {
      if (last === 0) return v3();
      const a = i < last ? i : i - 1;
      const speed = vec3.distance(p[a + 1], p[a]) / (t[a + 1] - t[a]);
      const forward = vec3.transformQuat(v3(), [0, 0, 1], this.rotations[i]);
      return vec3.scale(forward, forward, speed);
    });
  }
}

/** out = Σ_k w[k] · points[first + k] for k < count. */
function weightedSum(out: vec3, points: readonly vec3[], first: number, w: ArrayLike<number>, count: number): vec3 {
  vec3.zero(out);
  for (let k = 0; k < count; k++) vec3.scaleAndAdd(out, out, points[first + k], w[k]);
  return out;
}

/** sin(x)/x, accurate near 0. */
function sinc(x: number): number {
  if (Math.abs(x) < 1e-3) {
    const x2 = x * x;
    return 1 - x2 / 6 + (x2 * x2) / 120;
  }
  return Math.sin(x) / x;
}

/**
 * Spherical linear interpolation along the shorter arc (b is negated when a·b < 0). The angle comes
 * from atan2 of |b-a| and |b+a| and the weights through sinc, so equal and nearly equal
 * quaternions need no special case.
 */
export function slerpShortest(out: quat, a: quat, bIn: quat, s: number): quat {
  const b = quat.dot(a, bIn) < 0 ? vec4.negate(v4(), bIn) : bIn;
  const diff = vec4.distance(b, a);
  const sum = vec4.length(vec4.add(v4(), b, a));
  const theta = 2 * Math.atan2(diff, sum);
  const denom = sinc(theta);
  const wa = ((1 - s) * sinc((1 - s) * theta)) / denom;
  const wb = (s * sinc(s * theta)) / denom;
  quat.scale(out, a, wa);
  vec4.scaleAndAdd(out, out, b, wb);
  return quat.normalize(out, out);
}

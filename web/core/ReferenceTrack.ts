import { mat4, quat, vec3, vec4 } from 'gl-matrix';
import { bezierGroup, bezierGroupParameter, type BezierGroup } from './bezierGroups';
import { bernsteinBasis, bsplineBasis, hermiteBasis, type Derivative } from './basis';
import { eulerToQuat, quatToEuler } from './eulerAngles';
import { solveInterpolatingBSpline, bsplineWithPhantoms } from './bsplineControlPoints';
import type { MotionSide } from './Core';
import { normalizeKeyRotation } from './quaternion';
import { TrackError, TrackErrorCode } from './TrackError';
import { KEYS_TIMING, resolvedMethods, type EulerOrder, type TangentMode, type Track } from './types';
import { validateTrack } from './validateTrack';
import { v3, v4 } from './float64';
import { rotationVector, slerpShortest } from './slerpMath';
import { hemisphereChain, makeSquadSpan, squad, squadInnerPoints, type SquadSpan } from './squad';

export { rotationVector, slerpArc, slerpShortest } from './slerpMath';

/** Squad's derivative step in h (wasm/src/runtime/derivatives.cpp's kSquadStep). */
const SQUAD_STEP = 1e-5;
import { TimeWarp } from './TimeWarp';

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
  /** Hermite tangents leaving each key: per unit time, or per unit s with sample-code-axis (see tangentScale). */
  readonly tangents: vec3[];
  /** Hermite tangents arriving at each key: `tangents` itself except with 'tcb'. */
  readonly incomingTangents: vec3[];
  /** B-spline control points P_{-1}..P_n (phantoms at both ends); solved ones for the interpolating B-spline. */
  readonly controlPoints: vec3[];
  /** Each key's Euler angles in the track's order. */
  readonly eulers: vec3[];
  readonly eulerOrder: EulerOrder;
  readonly tangentMode: TangentMode;
  /** Squad only (else empty): the keys' rotations in one hemisphere chain, and each one's inner quadrangle point. */
  readonly squadKeys: quat[];
  readonly squadInner: quat[];
  /** Squad only: each segment's two arcs. */
  readonly squadSpans: SquadSpan[];
  /** The track's time warp (README, "Timing"); null when it keeps the keys' own timing. */
  readonly warp: TimeWarp | null;

  private readonly weights = new Float64Array(4);
  private readonly group: BezierGroup = { first: 0, last: 0 };
  private readonly position = v3();
  private readonly rotation = v4();
  private readonly euler = v3();

  constructor(track: Track) {
    validateTrack(track);
    this.track = track;
    const methods = resolvedMethods(track);
    this.eulerOrder = methods.eulerOrder;
    this.tangentMode = methods.tangents;
    this.times = track.keys.map((k) => k.time);
    this.positions = track.keys.map((k) => vec3.copy(v3(), k.position));
    this.rotations = track.keys.map((k) => normalizeKeyRotation(v4(), k.rotation));
    this.tangents = this.hermiteTangents(methods.tangents);
    this.incomingTangents = methods.tangents === 'tcb' ? this.tcbTangents('incoming') : this.tangents;
    const solved = track.position === 'bspline-interpolating' ? solveInterpolatingBSpline(this.positions) : this.positions;
    this.controlPoints = bsplineWithPhantoms(solved);
    this.eulers = this.rotations.map((q) => quatToEuler(v3(), q, this.eulerOrder) as vec3);
    this.squadKeys = track.orientation === 'squad' ? hemisphereChain(this.rotations) : [];
    this.squadInner = track.orientation === 'squad' ? squadInnerPoints(this.squadKeys, this.times) : [];
    this.squadSpans = this.squadKeys.slice(1).map((q1, i) => makeSquadSpan(this.squadKeys[i], q1, this.squadInner[i], this.squadInner[i + 1]));
    const timing = track.timing && { ...KEYS_TIMING, ...track.timing }; // a member left out is its default, as in the core
    this.warp = TimeWarp.of(this.times, timing, (i, s) => this.speedOnSegment(i, s), this.keyCount > 1 ? this.pathScale() : 1);
  }

  /** The curve's own time the motion is at at sample `time`: `time` itself without a warp. */
  curveTime(time: number): number {
    return this.warp ? this.warp.warp(time).curveTime : time;
  }

  get keyCount(): number {
    return this.times.length;
  }

  /** Writes the pose at `time` (column-major 4x4) into `out`; the argument order of CompiledTrack.sample. */
  sample(time: number, out: mat4): mat4 {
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

  /**
   * The segment whose motion is under `time` for derivatives: `side` picks, at a key's own time, the
   * segment after it ('right') or before it ('left'). Null where the pose is held (outside the keys).
   */
  segmentForDerivative(time: number, side: MotionSide): { index: number; s: number } | null {
    const t = this.times;
    const last = t.length - 1;
    if (last === 0 || time < t[0] || time > t[last]) return null;
    if (side === 'right' && time === t[last]) return null;
    if (side === 'left' && time === t[0]) return null;
    const seg = this.segmentAt(time);
    if (side === 'left' && seg.s === 0) return { index: seg.index - 1, s: 1 };
    return seg;
  }

  /** Writes the interpolated position at `time` into `out`. */
  positionAt(out: vec3, time: number): vec3 {
    if (this.keyCount === 1) return vec3.copy(out, this.positions[0]);
    const curveTime = this.curveTime(time);
    const { index, s } = this.segmentAt(curveTime);
    return this.positionOnSegment(out, index, s, curveTime, 0);
  }

  /** Writes the velocity (derivative 1) or acceleration (2) of the position at `time`, per unit time, into `out`. */
  positionDerivativeAt(out: vec3, time: number, derivative: 1 | 2, side: MotionSide = 'right'): vec3 {
    if (this.warp === null) return this.curveDerivativeAt(out, time, derivative, side);
    // The chain rule through t' = warp(t): v = p'(t') w1, a = p''(t') w1² + p'(t') w2.
    const [w1, w2, velocity, acceleration] = this.warpedRates(time, side);
    if (derivative === 1) return vec3.scale(out, velocity, w1);
    vec3.scale(out, acceleration, w1 * w1);
    return vec3.scaleAndAdd(out, out, velocity, w2);
  }

  /** The warp's dt'/dt, d²t'/dt² at `time` and the curve's own velocity and acceleration at t' (a warp is set). */
  private warpedRates(time: number, side: MotionSide): [number, number, vec3, vec3] {
    const warp = this.warp as TimeWarp;
    const warped = warp.warp(time);
    const velocity = this.curveDerivativeAt(v3(), warped.curveTime, 1, side);
    const acceleration = this.curveDerivativeAt(v3(), warped.curveTime, 2, side);
    const [w1, w2] = warp.rates(warped, velocity, acceleration);
    return [w1, w2, velocity, acceleration];
  }

  /** The curve's own velocity or acceleration at its own time. */
  private curveDerivativeAt(out: vec3, time: number, derivative: 1 | 2, side: MotionSide): vec3 {
    const seg = this.segmentForDerivative(time, side);
    if (seg === null) return vec3.zero(out);
    return this.positionOnSegment(out, seg.index, seg.s, time, derivative);
  }

  /** 1 + the largest |coordinate| of the curve at the key times (what the warp's negligible length is relative to). */
  private pathScale(): number {
    const last = this.keyCount - 1;
    const p = v3();
    let scale = 1;
    for (let i = 0; i <= last; i++) {
      const segment = Math.min(i, last - 1);
      this.positionOnSegment(p, segment, i - segment, this.times[i], 0);
      scale = Math.max(scale, 1 + Math.abs(p[0]), 1 + Math.abs(p[1]), 1 + Math.abs(p[2]));
    }
    return scale;
  }

  /** |dp/ds| on segment i at its local s (what the arc length integrates). */
  private speedOnSegment(i: number, s: number): number {
    const d = this.times[i + 1] - this.times[i];
    return vec3.length(this.positionOnSegment(v3(), i, s, this.times[i] + s * d, 1)) * d;
  }

  /** The position (or its time derivative) on segment i at local s (`time` is the same instant, for Bézier's group parameter). */
  private positionOnSegment(out: vec3, i: number, s: number, time: number, derivative: Derivative): vec3 {
    const p = this.positions;
    const w = this.weights;
    const d = this.times[i + 1] - this.times[i];
    switch (this.track.position) {
      case 'linear':
        bernsteinBasis(w, 1, s, derivative);
        return vec3.scale(out, weightedSum(out, p, i, w, 2), d ** -derivative);
      case 'hermite':
        hermiteBasis(w, s, derivative);
        vec3.scale(out, p[i], w[0]);
        vec3.scaleAndAdd(out, out, p[i + 1], w[1]);
        vec3.scaleAndAdd(out, out, this.tangents[i], w[2] * this.tangentScale(i));
        vec3.scaleAndAdd(out, out, this.incomingTangents[i + 1], w[3] * this.tangentScale(i));
        return vec3.scale(out, out, d ** -derivative);
      case 'bezier': {
        const { first, last } = bezierGroup(this.group, i, this.keyCount);
        const u = bezierGroupParameter(this.group, this.times, time);
        bernsteinBasis(w, last - first, u, derivative);
        return vec3.scale(out, weightedSum(out, p, first, w, last - first + 1), (this.times[last] - this.times[first]) ** -derivative);
      }
      case 'bspline':
      case 'bspline-interpolating':
        bsplineBasis(w, s, derivative);
        return vec3.scale(out, weightedSum(out, this.controlPoints, i, w, 4), d ** -derivative);
    }
  }

  /** Writes the interpolated unit rotation at `time` into `out`. */
  rotationAt(out: quat, sampleTime: number): quat {
    const r = this.rotations;
    if (this.keyCount === 1) return quat.copy(out, r[0]);
    const time = this.curveTime(sampleTime);
    const { index: i, s } = this.segmentAt(time);
    switch (this.track.orientation) {
      case 'none':
        return quat.copy(out, time < this.times[i + 1] ? r[i] : r[i + 1]);
      case 'euler': {
        const e = vec3.lerp(this.euler, this.eulers[i], this.eulers[i + 1], s);
        return eulerToQuat(out, e, this.eulerOrder) as quat;
      }
      case 'slerp':
        return slerpShortest(out, r[i], r[i + 1], s);
      case 'squad':
        return this.squadOnSegment(out, i, s);
    }
  }

  /** Segment i's squad at local h (which may lie a little outside [0, 1]: its formula extends smoothly). */
  squadOnSegment(out: quat, i: number, h: number): quat {
    return squad(out, this.squadSpans[i], h);
  }

  /** Writes the angular velocity (world frame, radians per unit time) of the orientation at `time` into `out`. */
  angularVelocityAt(out: vec3, time: number, side: MotionSide = 'right'): vec3 {
    if (this.warp === null) return this.curveAngularVelocityAt(out, time, side);
    const [w1] = this.warpedRates(time, side);
    return vec3.scale(out, this.curveAngularVelocityAt(out, this.warp.warp(time).curveTime, side), w1);
  }

  /** The angular velocity at the curve's own time. */
  private curveAngularVelocityAt(out: vec3, time: number, side: MotionSide): vec3 {
    const seg = this.segmentForDerivative(time, side);
    if (seg === null || this.track.orientation === 'none') return vec3.zero(out);
    const { index: i, s } = seg;
    const d = this.times[i + 1] - this.times[i];
    if (this.track.orientation === 'slerp') {
      // slerp(a, b, s) = (b a⁻¹)^s a: a constant turn about the axis of b a⁻¹.
      const a = this.rotations[i];
      const b = quat.dot(a, this.rotations[i + 1]) < 0 ? vec4.negate(v4(), this.rotations[i + 1]) : this.rotations[i + 1];
      const relative = quat.multiply(v4(), b, quat.invert(v4(), a));
      return vec3.scale(out, rotationVector(out, relative, false), 1 / d);
    }
    if (this.track.orientation === 'squad') return this.squadAngularVelocity(out, i, s, d);
    // Euler: R = R_A(e_A) R_B(e_B) R_C(e_C) for order "ABC"; ω = ė_A·A + ė_B·R_A B + ė_C·R_A R_B C.
    const e = vec3.lerp(this.euler, this.eulers[i], this.eulers[i + 1], s);
    const rate = vec3.scale(v3(), vec3.sub(v3(), this.eulers[i + 1], this.eulers[i]), 1 / d);
    const frame = quat.identity(v4());
    vec3.zero(out);
    for (const letter of this.eulerOrder) {
      const axis = AXES[letter as 'X' | 'Y' | 'Z'];
      const k = axis.indexOf(1);
      vec3.scaleAndAdd(out, out, vec3.transformQuat(v3(), axis, frame), rate[k]);
      quat.multiply(frame, frame, quat.setAxisAngle(v4(), axis, e[k]));
    }
    return out;
  }

  /**
   * Squad's ω as the core computes it: a central difference in h of segment i's own formula, the turn from
   * q(h − δ) to q(h + δ) over 2δ·d with δ = 1e-5 (error ~1e-11 of ω; see wasm/src/runtime/derivatives.cpp).
   */
  private squadAngularVelocity(out: vec3, i: number, h: number, d: number): vec3 {
    const ahead = this.squadOnSegment(v4(), i, h + SQUAD_STEP);
    const behind = this.squadOnSegment(v4(), i, h - SQUAD_STEP);
    const turn = quat.multiply(v4(), ahead, quat.conjugate(behind, behind));
    return vec3.scale(out, rotationVector(out, turn), 1 / (2 * SQUAD_STEP * d));
  }

  /**
   * What segment i's tangents are multiplied by in its own s: its duration for tangents per unit time;
   * 1 for the lecture's sample code, whose p(s) = H₀p₀ + H₁p₁ + h₀v₀ + h₁v₁ has no duration factor.
   */
  tangentScale(i: number): number {
    return this.tangentMode === 'sample-code-axis' ? 1 : this.times[i + 1] - this.times[i];
  }

  private hermiteTangents(mode: TangentMode): vec3[] {
    switch (mode) {
      case 'forward-axis': return this.forwardAxisTangents();
      case 'next-difference': return this.nextDifferenceTangents();
      case 'sample-code-axis': return this.sampleCodeAxisTangents();
      case 'catmull-rom': return this.catmullRomTangents();
      case 'clamped': return this.clampedTangents();
      case 'tcb': return this.tcbTangents('outgoing');
    }
  }

  /**
   * Kochanek–Bartels per key (tension t, continuity c, bias b) with the paper's scaling for uneven times,
   * per unit time: with d₋ = pᵢ − pᵢ₋₁, d₊ = pᵢ₊₁ − pᵢ, k = (1 − t)/(tᵢ₊₁ − tᵢ₋₁),
   * leaving vᵢ = k[(1+c)(1+b)d₋ + (1−c)(1−b)d₊], arriving k[(1−c)(1+b)d₋ + (1+c)(1−b)d₊] (all 0: Catmull-Rom).
   * The end keys: (1 − t) times their segment's chord.
   */
  private tcbTangents(side: 'outgoing' | 'incoming'): vec3[] {
    const p = this.positions;
    const time = this.times;
    const keys = this.track.keys;
    const last = p.length - 1;
    const chords = this.nextDifferenceTangents();
    return p.map((_, i) => {
      const [t, c, b] = keys[i].tcb ?? [0, 0, 0];
      if (last === 0) return v3();
      if (i === 0 || i === last) return vec3.scale(v3(), chords[i === 0 ? 0 : last - 1], 1 - t);
      const k = (1 - t) / (time[i + 1] - time[i - 1]);
      const [before, after] = side === 'outgoing' ? [(1 + c) * (1 + b), (1 - c) * (1 - b)] : [(1 - c) * (1 + b), (1 + c) * (1 - b)];
      const out = vec3.scale(v3(), vec3.sub(v3(), p[i], p[i - 1]), k * before);
      return vec3.scaleAndAdd(out, out, vec3.sub(v3(), p[i + 1], p[i]), k * after);
    });
  }

  /**
   * Catmull-Rom limited per axis: 0 where a key is an extremum of the coordinate (its two segments'
   * slopes a, b not of one sign), else at most 3·min(|a|, |b|), so each segment's cubic is monotone
   * between its keys (Fritsch–Carlson). The end keys keep their segment's chord.
   */
  private clampedTangents(): vec3[] {
    const tangents = this.catmullRomTangents();
    const slopes = this.nextDifferenceTangents();
    for (let i = 1; i < tangents.length - 1; i++) {
      for (let axis = 0; axis < 3; axis++) {
        tangents[i][axis] = clampedSlope(tangents[i][axis], slopes[i - 1][axis], slopes[i][axis]);
      }
    }
    return tangents;
  }

  /** The lecture's first way: the difference to the next key over its duration (the last key: the last segment's). */
  private nextDifferenceTangents(): vec3[] {
    return this.chordTangents((i, last) => Math.min(i, last - 1), (i, last) => Math.min(i, last - 1) + 1);
  }

  /** The lecture's sample code: column 2 of the key's rotation matrix, negated (unit length, per unit s). */
  private sampleCodeAxisTangents(): vec3[] {
    return this.rotations.map((q) => vec3.transformQuat(v3(), [0, 0, -1], q));
  }

  private catmullRomTangents(): vec3[] {
    return this.chordTangents((i) => Math.max(i - 1, 0), (i, last) => Math.min(i + 1, last));
  }

  /** Each key's chord velocity (p_b − p_a)/(t_b − t_a) between the keys `from` and `to` pick for it (0 for one key). */
  private chordTangents(from: (i: number, last: number) => number, to: (i: number, last: number) => number): vec3[] {
    const p = this.positions;
    const t = this.times;
    const last = p.length - 1;
    return p.map((_, i) => {
      if (last === 0) return v3();
      const a = from(i, last);
      const b = to(i, last);
      return vec3.scale(v3(), vec3.sub(v3(), p[b], p[a]), 1 / (t[b] - t[a]));
    });
  }

  /** The key's forward axis (local +Z, the model's front) times the speed to the next key (the last key: from the previous). */
  private forwardAxisTangents(): vec3[] {
    return this.nextDifferenceTangents().map((chord, i) => {
      const forward = vec3.transformQuat(v3(), [0, 0, 1], this.rotations[i]);
      return vec3.scale(forward, forward, vec3.length(chord));
    });
  }
}

/** Slope m limited to keep monotone between the neighbouring slopes a and b; 0 when they differ in sign or one is 0. */
export function clampedSlope(m: number, a: number, b: number): number {
  if (!(a * b > 0)) return 0;
  const limit = 3 * Math.min(Math.abs(a), Math.abs(b));
  return Math.abs(m) > limit ? Math.sign(m) * limit : m;
}

const AXES = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] } as const;

/** out = Σ_k w[k] · points[first + k] for k < count. */
export function weightedSum(out: vec3, points: readonly vec3[], first: number, w: ArrayLike<number>, count: number): vec3 {
  vec3.zero(out);
  for (let k = 0; k < count; k++) vec3.scaleAndAdd(out, out, points[first + k], w[k]);
  return out;
}

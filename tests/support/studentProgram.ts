// A student's UpdateModelMat in TypeScript, written like the lecture's keyframe_sample.cpp (seg_no search, the
// local s, vecmath-style row-major Matrix3f, float outputs), with switches for the mistakes students make. It is
// the tests' own implementation, independent of the app's reference and of its catalogue of mistakes.
import type { EulerOrder, Key, LectureOrientationMethod, LectureTangentMode, PositionMethod } from '../../web/core/types';

const f = Math.fround;
type V3 = [number, number, number];
/** Row-major 3x3, as vecmath's Matrix3f(m00, m01, …, m22). */
type M3 = number[];

export interface Keyframe {
  time: number;
  pos: V3;
  ori: M3;
  /** The quaternion as the keys dialog writes it (x, y, z, w): the document's, sign included. */
  quat: [number, number, number, number];
}

/** What the student's program does; the mistakes are off unless named. */
export interface StudentProgram {
  position: PositionMethod;
  orientation: LectureOrientationMethod;
  tangents?: LectureTangentMode;
  eulerOrder?: EulerOrder;
  bezierBasis?: 'slides';
  bezierTime?: 'segment';
  bsplineBasis?: 'slides';
  bsplineIndex?: 'shifted';
  bsplineEnds?: 'clamped';
  slerp?: 'long-arc' | 'nlerp';
  layout?: 'row-major' | 'rotation-transposed';
  /** Any other slip: doubled Hermite tangents (for the unknown case). */
  hermiteScale?: number;
}

/** The keys as the C++ program holds them: floats, the orientation as a rotation matrix. */
export function keyframesOf(keys: readonly Key[]): Keyframe[] {
  return keys.map((k) => {
    const [x, y, z, w] = k.rotation;
    const n = Math.hypot(x, y, z, w);
    const q: [number, number, number, number] = [x / n, y / n, z / n, w / n];
    return { time: f(k.time), pos: k.position.map(f) as V3, ori: quatToMatrix(q).map(f), quat: q.map(f) as Keyframe['quat'] };
  });
}

function quatToMatrix([x, y, z, w]: readonly number[]): M3 {
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
  ];
}

const add = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (k: number, a: V3): V3 => [k * a[0], k * a[1], k * a[2]];
const length = (a: V3): number => Math.hypot(a[0], a[1], a[2]);
const column = (m: M3, c: number): V3 => [m[c], m[3 + c], m[6 + c]];
function combine(weights: readonly number[], points: readonly V3[]): V3 {
  let p: V3 = [0, 0, 0];
  weights.forEach((w, k) => { p = add(p, scale(w, points[k])); });
  return p;
}

/** Hermite velocity of key i, per unit time (per unit s for the sample code's axis). */
function velocity(keys: Keyframe[], i: number, mode: LectureTangentMode): V3 {
  const n = keys.length;
  const chord = (a: number, b: number): V3 => scale(1 / (keys[b].time - keys[a].time), sub(keys[b].pos, keys[a].pos));
  const next = i < n - 1 ? chord(i, i + 1) : chord(n - 2, n - 1);
  switch (mode) {
    case 'catmull-rom': return chord(Math.max(i - 1, 0), Math.min(i + 1, n - 1));
    case 'next-difference': return next;
    case 'forward-axis': return scale(length(next), column(keys[i].ori, 2));
    case 'sample-code-axis': return scale(-1, column(keys[i].ori, 2));
  }
}

function hermite(keys: Keyframe[], seg: number, t: number, p: StudentProgram): V3 {
  const mode = p.tangents ?? 'catmull-rom';
  const d = mode === 'sample-code-axis' ? 1 : keys[seg + 1].time - keys[seg].time;
  const k = (p.hermiteScale ?? 1) * d;
  const p0 = keys[seg].pos, p1 = keys[seg + 1].pos;
  const v0 = scale(k, velocity(keys, seg, mode)), v1 = scale(k, velocity(keys, seg + 1, mode));
  // a = 2p0 − 2p1 + v0 + v1; b = −3p0 + 3p1 − 2v0 − v1; c = v0; d = p0 (the slides' program)
  const a = add(add(scale(2, p0), scale(-2, p1)), add(v0, v1));
  const b = add(add(scale(-3, p0), scale(3, p1)), add(scale(-2, v0), scale(-1, v1)));
  return add(add(scale(t * t * t, a), scale(t * t, b)), add(scale(t, v0), p0));
}

function bezier(keys: Keyframe[], seg: number, t: number, time: number, p: StudentProgram): V3 {
  const bezierSegNo = Math.floor(seg / 3);
  const first = bezierSegNo * 3;
  const last = Math.min(first + 3, keys.length - 1);
  let s = (time - keys[first].time) / (keys[last].time - keys[first].time);
  if (p.bezierTime === 'segment') s = t;
  s = Math.min(Math.max(s, 0), 1);
  // The slides print (t−1) where (1−t) is meant.
  const r = p.bezierBasis === 'slides' ? s - 1 : 1 - s;
  const pts = keys.slice(first, last + 1).map((k) => k.pos);
  if (last - first === 3) return combine([r * r * r, 3 * r * r * s, 3 * r * s * s, s * s * s], pts);
  if (last - first === 2) return combine([r * r, 2 * r * s, s * s], pts);
  return combine([r, s], pts);
}

/** Control points through the keys, by the iteration the slides mention (C_{i-1} + 4C_i + C_{i+1} = 6P_i, C at the ends = P). */
function interpolatingControlPoints(keys: Keyframe[]): V3[] {
  const c = keys.map((k) => [...k.pos] as V3);
  for (let iter = 0; iter < 200; iter++) {
    for (let i = 1; i < c.length - 1; i++) c[i] = scale(1 / 4, sub(scale(6, keys[i].pos), add(c[i - 1], c[i + 1])));
  }
  return c;
}

function bspline(keys: Keyframe[], seg: number, t: number, p: StudentProgram): V3 {
  const pts = p.position === 'bspline-interpolating' ? interpolatingControlPoints(keys) : keys.map((k) => k.pos);
  const n = pts.length;
  const point = (k: number): V3 => {
    if (k >= 0 && k < n) return pts[k];
    if (p.bsplineEnds === 'clamped') return k < 0 ? pts[0] : pts[n - 1];
    if (k < 0) return sub(scale(2, pts[0]), pts[1]);
    // Past the end: each further point extends the last two (P_n = 2P_{n-1} − P_{n-2}, P_{n+1} = 2P_n − P_{n-1}).
    return sub(scale(2, point(k - 1)), point(k - 2));
  };
  const start = p.bsplineIndex === 'shifted' ? seg : seg - 1;
  const x0 = p.bsplineBasis === 'slides' ? t * t * t / 6 + t * t / 2 + t / 2 + 1 / 6 : (-t * t * t + 3 * t * t - 3 * t + 1) / 6;
  const x1 = t * t * t / 2 - t * t + 2 / 3;
  const x2 = -t * t * t / 2 + t * t / 2 + t / 2 + 1 / 6;
  const x3 = t * t * t / 6;
  return combine([x0, x1, x2, x3], [point(start), point(start + 1), point(start + 2), point(start + 3)]);
}

const AXIS_INDEX = { X: 0, Y: 1, Z: 2 } as const;

function axisRotation(axis: number, angle: number): M3 {
  const c = Math.cos(angle), s = Math.sin(angle);
  if (axis === 0) return [1, 0, 0, 0, c, -s, 0, s, c];
  if (axis === 1) return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

function multiply(a: M3, b: M3): M3 {
  const m: M3 = [];
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) m.push(a[r * 3] * b[c] + a[r * 3 + 1] * b[3 + c] + a[r * 3 + 2] * b[6 + c]);
  return m;
}

/** Angles [about the order's 1st, 2nd, 3rd axis] with R = R1(a1) R2(a2) R3(a3). */
function toEuler(m: M3, order: EulerOrder): V3 {
  const [i, j, k] = [...order].map((l) => AXIS_INDEX[l as 'X' | 'Y' | 'Z']);
  const sign = (j - i + 3) % 3 === 1 ? 1 : -1; // XYZ, YZX, ZXY are even
  const at = (r: number, c: number): number => m[r * 3 + c];
  const middle = Math.asin(Math.min(1, Math.max(-1, sign * at(i, k))));
  return [Math.atan2(-sign * at(j, k), at(k, k)), middle, Math.atan2(-sign * at(i, j), at(i, i))];
}

function fromEuler(e: V3, order: EulerOrder): M3 {
  const axes = [...order].map((l) => AXIS_INDEX[l as 'X' | 'Y' | 'Z']);
  return multiply(multiply(axisRotation(axes[0], e[0]), axisRotation(axes[1], e[1])), axisRotation(axes[2], e[2]));
}

function slerp(q0: readonly number[], q1In: readonly number[], t: number, p: StudentProgram): M3 {
  let q1 = [...q1In];
  let dot = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3];
  if (dot < 0 && p.slerp !== 'long-arc') { q1 = q1.map((c) => -c); dot = -dot; }
  let w0 = 1 - t, w1 = t;
  if (p.slerp !== 'nlerp') {
    const theta = Math.acos(Math.min(1, Math.max(-1, dot)));
    if (Math.sin(theta) > 1e-6) { w0 = Math.sin((1 - t) * theta) / Math.sin(theta); w1 = Math.sin(t * theta) / Math.sin(theta); }
  }
  const q = q0.map((c, k) => w0 * c + w1 * q1[k]);
  const n = Math.hypot(...q);
  return quatToMatrix(q.map((c) => c / n));
}

function orientation(keys: Keyframe[], seg: number, t: number, p: StudentProgram): M3 {
  switch (p.orientation) {
    case 'none': return t < 1 ? keys[seg].ori : keys[seg + 1].ori;
    case 'euler': {
      const order = p.eulerOrder ?? 'XYZ';
      const e0 = toEuler(keys[seg].ori, order), e1 = toEuler(keys[seg + 1].ori, order);
      return fromEuler(add(scale(1 - t, e0), scale(t, e1)), order);
    }
    case 'slerp': return slerp(keys[seg].quat, keys[seg + 1].quat, t, p);
  }
}

function position(keys: Keyframe[], seg: number, t: number, time: number, p: StudentProgram): V3 {
  switch (p.position) {
    case 'linear': return add(scale(t, sub(keys[seg + 1].pos, keys[seg].pos)), keys[seg].pos);
    case 'hermite': return hermite(keys, seg, t, p);
    case 'bezier': return bezier(keys, seg, t, time, p);
    case 'bspline':
    case 'bspline-interpolating': return bspline(keys, seg, t, p);
  }
}

/** UpdateModelMat(time, mat): the pose at `time`, the time clamped to the keys, into float mat[16]. */
export function updateModelMat(keys: Keyframe[], p: StudentProgram, timeIn: number, mat: Float32Array): Float32Array {
  const n = keys.length;
  const time = Math.min(Math.max(timeIn, keys[0].time), keys[n - 1].time);
  if (n === 1) return writeMatrix(mat, keys[0].pos, keys[0].ori, p);
  let segNo = 0;
  while (segNo < n - 2 && time >= keys[segNo + 1].time) segNo++;
  const t = Math.min(1, (time - keys[segNo].time) / (keys[segNo + 1].time - keys[segNo].time));
  return writeMatrix(mat, position(keys, segNo, t, time, p), orientation(keys, segNo, t, p), p);
}

function writeMatrix(mat: Float32Array, pos: V3, ori: M3, p: StudentProgram): Float32Array {
  mat.fill(0);
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) {
      if (p.layout === undefined) mat[c * 4 + r] = ori[r * 3 + c];
      else mat[r * 4 + c] = ori[r * 3 + c];
    }
    if (p.layout === 'row-major') mat[r * 4 + 3] = pos[r];
    else mat[12 + r] = pos[r];
  }
  mat[15] = 1;
  return mat;
}

/** The output function the keys dialog gives: for t from the first key time to the last in float steps of dt. */
export function studentOutput(keyList: readonly Key[], p: StudentProgram, dt = 0.1): string {
  const times: number[] = [];
  const first = f(keyList[0].time), end = f(keyList[keyList.length - 1].time);
  for (let t = first; t <= end + f(dt) / 2; t = f(t + f(dt))) times.push(t);
  return studentOutputAt(keyList, p, times);
}

/** The program's output at the given times, each line `t m0 … m15` printed with "%f". */
export function studentOutputAt(keyList: readonly Key[], p: StudentProgram, times: readonly number[]): string {
  const keys = keyframesOf(keyList);
  const mat = new Float32Array(16);
  const lines = times.map((time) => {
    const t = f(time);
    updateModelMat(keys, p, t, mat);
    return [t, ...mat].map((x) => x.toFixed(6)).join(' ');
  });
  return `${lines.join('\n')}\n`;
}

/** The track document shared by the WASM core, the TS reference, the app, its URL and its files. */

export type Vec3 = [number, number, number];
/** A quaternion as x, y, z, w (the order of three.js `Quaternion`). */
export type Quat = [number, number, number, number];

export interface Key {
  time: number;
  position: Vec3;
  rotation: Quat;
  /** Kochanek–Bartels tension, continuity, bias, each in [−1, 1]; read by the 'tcb' tangents only; default 0, 0, 0. */
  tcb?: Vec3;
}

export type PositionMethod = 'linear' | 'hermite' | 'bezier' | 'bspline' | 'bspline-interpolating';
/** The lecture's own methods (the homework's catalogue); the full types add what animation tools add beyond it. */
export type LectureOrientationMethod = 'none' | 'euler' | 'slerp';
export type LectureTangentMode = 'catmull-rom' | 'forward-axis' | 'next-difference' | 'sample-code-axis';
export type OrientationMethod = LectureOrientationMethod | 'squad';
export type TangentMode = LectureTangentMode | 'clamped' | 'tcb';
export type EulerOrder = 'XYZ' | 'YXZ' | 'ZXY' | 'ZYX' | 'YZX' | 'XZY';

/** How the motion is timed along its path (README, "Timing"); the index in each list is the wire code. */
export type TimingMode = 'keys' | 'constant-speed';
export type Ease = 'none' | 'sine' | 'constant-acceleration';
export type EaseScope = 'whole' | 'segment';
export interface Timing {
  mode: TimingMode;
  ease: Ease;
  easeScope: EaseScope;
}
export const TIMING_MODES: readonly TimingMode[] = ['keys', 'constant-speed'];
export const EASES: readonly Ease[] = ['none', 'sine', 'constant-acceleration'];
export const EASE_SCOPES: readonly EaseScope[] = ['whole', 'segment'];
/** The keys' own timing: what a track without `timing` has. */
export const KEYS_TIMING: Readonly<Timing> = { mode: 'keys', ease: 'none', easeScope: 'whole' };

/** True for the keys' own timing with its defaults: what a track without `timing` has (and is written as). */
export function isDefaultTiming(timing: Timing): boolean {
  return timing.mode === KEYS_TIMING.mode && timing.ease === KEYS_TIMING.ease && timing.easeScope === KEYS_TIMING.easeScope;
}

/** True when `timing` passes every key at its own time at the curve's own pace (no warp). */
export function isKeysTiming(timing: Timing | undefined): boolean {
  return timing === undefined || (timing.mode === 'keys' && timing.ease === 'none');
}

export interface Track {
  keys: Key[];
  position: PositionMethod;
  orientation: OrientationMethod;
  /** Hermite only; default 'catmull-rom'. */
  tangents?: TangentMode;
  /** Euler interpolation only; default 'XYZ', as three.js `Euler`. */
  eulerOrder?: EulerOrder;
  /** Default KEYS_TIMING. */
  timing?: Timing;
}

/** Every method, in the order of the core's enums (the index is the wire code). */
export const POSITION_METHODS: readonly PositionMethod[] = ['linear', 'hermite', 'bezier', 'bspline', 'bspline-interpolating'];
export const ORIENTATION_METHODS: readonly OrientationMethod[] = ['none', 'euler', 'slerp', 'squad'];
export const TANGENT_MODES: readonly TangentMode[] = ['catmull-rom', 'forward-axis', 'next-difference', 'sample-code-axis', 'clamped', 'tcb'];
export const LECTURE_TANGENT_MODES: readonly LectureTangentMode[] = ['catmull-rom', 'forward-axis', 'next-difference', 'sample-code-axis'];
export const LECTURE_ORIENTATION_METHODS: readonly LectureOrientationMethod[] = ['none', 'euler', 'slerp'];
export const EULER_ORDERS: readonly EulerOrder[] = ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'];

/** A pose: a column-major 4x4 matrix, the order of three.js `Matrix4.elements`. */
export type Pose = Float64Array | Float32Array | number[];

/** A track's methods with the optional ones filled in: the one place their defaults are written. */
export type ResolvedMethods = Required<Pick<Track, 'position' | 'orientation' | 'tangents' | 'eulerOrder'>>;

export function resolvedMethods(track: Track): ResolvedMethods {
  return {
    position: track.position,
    orientation: track.orientation,
    tangents: track.tangents ?? 'catmull-rom',
    eulerOrder: track.eulerOrder ?? 'XYZ',
  };
}

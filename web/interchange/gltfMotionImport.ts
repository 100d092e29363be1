import { ReferenceTrack } from '../core/ReferenceTrack';
import { solveInterpolatingBSpline } from '../core/bsplineControlPoints';
import { v3, v4 } from '../core/float64';
import { TANGENT_MODES, type Key, type OrientationMethod, type PositionMethod, type Quat, type TangentMode, type Track, type Vec3 } from '../core/types';
import { AccessorReader } from './AccessorReader';
import type { GltfAsset } from './glbContainer';
import { GltfSampler } from './gltfSampler';
import type { GltfInterpolation } from './positionSampler';
import { rotationAngleBetween } from './quatAngle';

/** What became of the file's motion: per channel the method chosen and how far it is from the file. */
export interface ImportReport {
  readonly node: string;
  readonly keys: number;
  readonly position: { readonly from: GltfInterpolation | null; readonly method: PositionMethod; readonly tangents?: TangentMode; readonly exact: boolean; readonly maxError: number };
  readonly orientation: { readonly from: GltfInterpolation | null; readonly method: OrientationMethod; readonly exact: boolean; readonly maxErrorDegrees: number };
}

export interface ImportedMotion {
  readonly track: Track;
  readonly report: ImportReport;
}

/** Why a file's motion cannot become keys; `reason` names a message in web/ui/strings.ts. */
export class GltfMotionError extends Error {
  constructor(readonly reason: 'noAnimation' | 'noMotion') {
    super(`no motion: ${reason}`);
    this.name = 'GltfMotionError';
  }
}

/** The name the export gives the animated node (the import prefers it). */
const OBJECT_NODE_NAME = 'keyframe-studio-object';
/** Points compared inside each segment when measuring how far a method is from the file. */
const CHECKS = 16;
/** Within float precision of the scene (position) and of a turn (orientation). */
const EXACT_POSITION = 1e-5;
const EXACT_DEGREES = 1e-3;

interface NodeMotion {
  readonly node: number;
  readonly translation: GltfSampler | null;
  readonly rotation: GltfSampler | null;
}

/**
 * The translation and rotation of one node of the file's first animation as a document track. Key times
 * are the translation's (else the rotation's; a linear position also takes the rotation's own keys). LINEAR
 * and STEP map to the linear method, slerp and none; a CUBICSPLINE position takes the first method that
 * reproduces it: the method the export wrote in the animation's extras, Hermite with each tangent mode, the
 * B-splines, and Bézier, which reproduces any cubic (each segment one group, its inner control points from
 * the tangents, as keys). What is not reproduced (a STEP position, a cubic rotation) gets the nearest
 * method, and the report says how far it is.
 */
export function importMotion(asset: GltfAsset): ImportedMotion {
  const motion = nodeMotion(asset);
  const json = asset.json;
  const rest = json.nodes?.[motion.node] ?? {};
  const restPosition = (rest.translation ?? [0, 0, 0]) as Vec3;
  const restRotation = (rest.rotation ?? [0, 0, 0, 1]) as Quat;
  const { translation, rotation } = motion;
  const times = [...(translation ?? rotation)!.times];
  const hint = json.animations?.[0]?.extras?.keyframeStudio as { position?: string; tangents?: string } | undefined;
  const orientation: OrientationMethod = rotation === null || rotation.interpolation === 'STEP' ? 'none' : 'slerp';
  const rotationAt = (t: number): Quat => (rotation ? (rotation.at([], t) as Quat) : [...restRotation] as Quat);
  const scale = Math.max(1, ...(translation ? [...translation.values].map(Math.abs) : restPosition.map(Math.abs)));

  let track: Track;
  let positionError = 0;
  if (translation === null || translation.interpolation !== 'CUBICSPLINE') {
    const keys = times.map((t) => key(t, translation ? (translation.at([], t) as Vec3) : [...restPosition] as Vec3, rotationAt(t)));
    track = { keys, position: 'linear', orientation };
    if (translation?.interpolation === 'STEP') positionError = positionDistance(track, translation);
  } else {
    const candidates = cubicCandidates(translation, times, rotation, rotationAt, orientation, hint);
    let best: { track: Track; error: number } | null = null;
    for (const candidate of candidates) {
      const error = positionDistance(candidate, translation);
      if (!best || error < best.error) best = { track: candidate, error };
      if (error <= EXACT_POSITION * scale) break;
    }
    track = best!.track;
    positionError = best!.error;
  }
  let orientationError = rotation ? orientationDistance(track, rotation) : 0;
  if (rotation && track.position === 'linear' && orientationError * (180 / Math.PI) > EXACT_DEGREES) {
    // The rotation has keys of its own (an Euler-angle export, another tool's): the linear position takes them too, exactly.
    const all = [...new Set([...times, ...rotation.times])].sort((a, b) => a - b);
    track = { ...track, keys: all.map((t) => key(t, translation ? (translation.at([], t) as Vec3) : [...restPosition] as Vec3, rotationAt(t))) };
    orientationError = orientationDistance(track, rotation);
  }
  return {
    track,
    report: {
      node: rest.name ?? `#${motion.node}`,
      keys: track.keys.length,
      position: {
        from: translation?.interpolation ?? null, method: track.position, ...(track.tangents && { tangents: track.tangents }),
        exact: positionError <= EXACT_POSITION * scale, maxError: positionError,
      },
      orientation: {
        from: rotation?.interpolation ?? null, method: orientation,
        exact: orientationError * (180 / Math.PI) <= EXACT_DEGREES, maxErrorDegrees: orientationError * (180 / Math.PI),
      },
    },
  };
}

function key(time: number, position: Vec3, rotation: Quat): Key {
  return { time, position: [position[0], position[1], position[2]], rotation: [rotation[0], rotation[1], rotation[2], rotation[3]] };
}

/** The node the first animation moves (the export's own node first), with its translation and rotation samplers. */
function nodeMotion(asset: GltfAsset): NodeMotion {
  const animation = asset.json.animations?.[0];
  if (!animation) throw new GltfMotionError('noAnimation');
  const reader = new AccessorReader(asset);
  const byNode = new Map<number, { translation: GltfSampler | null; rotation: GltfSampler | null }>();
  for (const channel of animation.channels) {
    const { node, path } = channel.target;
    const sampler = animation.samplers[channel.sampler];
    if (node === undefined || !sampler || (path !== 'translation' && path !== 'rotation')) continue;
    const size = path === 'translation' ? 3 : 4;
    const entry = byNode.get(node) ?? { translation: null, rotation: null };
    entry[path] = new GltfSampler(reader.floats(sampler.input).array, reader.floats(sampler.output).array, (sampler.interpolation ?? 'LINEAR') as GltfInterpolation, size);
    byNode.set(node, entry);
  }
  const named = [...byNode.keys()].find((n) => asset.json.nodes?.[n]?.name === OBJECT_NODE_NAME);
  const both = [...byNode.entries()].find(([, m]) => m.translation && m.rotation)?.[0];
  const node = named ?? both ?? [...byNode.keys()][0];
  if (node === undefined) throw new GltfMotionError('noMotion');
  return { node, ...byNode.get(node)! };
}

/** Tracks whose position may be the file's cubic: the hinted method first. */
function cubicCandidates(
  translation: GltfSampler, times: number[], rotation: GltfSampler | null, rotationAt: (t: number) => Quat,
  orientation: OrientationMethod, hint: { position?: string; tangents?: string } | undefined,
): Track[] {
  const values = times.map((_, k) => translation.value([], k) as Vec3);
  const through = (position: Vec3[]) => times.map((t, k) => key(t, position[k], rotationAt(t)));
  const tracks: Track[] = [
    ...TANGENT_MODES.map((tangents): Track => ({ keys: through(values), position: 'hermite', tangents, orientation })),
    { keys: through(values), position: 'bspline-interpolating', orientation },
    { keys: through(solveInterpolatingBSpline(values.map((v) => Float64Array.from(v))).map((c) => [...c] as Vec3)), position: 'bspline', orientation },
    { keys: bezierKeys(translation, rotation, rotationAt), position: 'bezier', orientation },
  ];
  const hinted = tracks.findIndex((t) => t.position === hint?.position && (t.position !== 'hermite' || t.tangents === hint?.tangents));
  if (hinted > 0) tracks.unshift(...tracks.splice(hinted, 1));
  return tracks;
}

/**
 * Bézier keys for a cubic: each segment is one group, its inner control points from the end tangents
 * (P₁ = P₀ + d·b₀/3, P₂ = P₃ − d·a₃/3) at the rotation's key times inside it when there are two, else at
 * thirds; a last segment that is a raised quadratic or a line gets one inner key or none.
 */
function bezierKeys(translation: GltfSampler, rotation: GltfSampler | null, rotationAt: (t: number) => Quat): Key[] {
  const t = translation.times;
  const keys: Key[] = [key(t[0], translation.value([], 0) as Vec3, rotationAt(t[0]))];
  for (let k = 0; k + 1 < t.length; k++) {
    const d = t[k + 1] - t[k];
    const p0 = translation.value([], k), p3 = translation.value([], k + 1);
    const b = translation.tangent([], k, 2), a = translation.tangent([], k + 1, 0);
    const p1 = p0.map((v, c) => v + (d * b[c]) / 3);
    const p2 = p3.map((v, c) => v - (d * a[c]) / 3);
    const last = k + 2 === t.length;
    const inner = last && isLine(p0, p1, p2, p3) ? [] : last && isQuadratic(p0, p1, p2, p3) ? [p0.map((v, c) => (3 * p1[c] - v) / 2)] : [p1, p2];
    const inside = rotation ? [...rotation.times].filter((x) => x > t[k] && x < t[k + 1]) : [];
    const innerTimes = inside.length === inner.length ? inside : inner.map((_, j) => t[k] + (d * (j + 1)) / (inner.length + 1));
    inner.forEach((p, j) => keys.push(key(innerTimes[j], p as Vec3, rotationAt(innerTimes[j]))));
    keys.push(key(t[k + 1], p3 as Vec3, rotationAt(t[k + 1])));
  }
  return keys;
}

const near = (a: number[], b: number[]) => Math.hypot(...a.map((v, c) => v - b[c])) <= 1e-6 * Math.max(1, Math.hypot(...a), Math.hypot(...b));
const isLine = (p0: number[], p1: number[], p2: number[], p3: number[]) =>
  near(p1, p0.map((v, c) => (2 * v + p3[c]) / 3)) && near(p2, p0.map((v, c) => (v + 2 * p3[c]) / 3));
/** A quadratic Q₀Q₁Q₂ raised to a cubic has P₁ = (Q₀ + 2Q₁)/3 and P₂ = (2Q₁ + Q₂)/3, so 3P₁ − P₀ = 3P₂ − P₃. */
const isQuadratic = (p0: number[], p1: number[], p2: number[], p3: number[]) =>
  near(p0.map((v, c) => 3 * p1[c] - v), p3.map((v, c) => 3 * p2[c] - v));

/** The largest distance between the track's position and the file's, at the keys and CHECKS points inside each of the file's segments. */
function positionDistance(track: Track, file: GltfSampler): number {
  let ref: ReferenceTrack;
  try {
    ref = new ReferenceTrack(track);
  } catch {
    return Infinity;
  }
  const p = v3();
  let worst = 0;
  for (const t of checkTimes(file.times)) {
    const want = file.at([], t);
    ref.positionAt(p, t);
    worst = Math.max(worst, Math.hypot(p[0] - want[0], p[1] - want[1], p[2] - want[2]));
  }
  return worst;
}

/** The largest angle between the track's orientation and the file's rotation. */
function orientationDistance(track: Track, file: GltfSampler): number {
  const ref = new ReferenceTrack(track);
  const q = v4();
  let worst = 0;
  const times = [...new Set([...checkTimes(file.times), ...checkTimes(Float32Array.from(track.keys, (k) => k.time))])];
  for (const t of times) worst = Math.max(worst, rotationAngleBetween(ref.rotationAt(q, t), file.at([], t)));
  return worst;
}

function checkTimes(times: Float32Array): number[] {
  const out: number[] = [];
  times.forEach((t, k) => {
    out.push(t);
    const next = times[k + 1];
    if (next !== undefined) for (let j = 1; j < CHECKS; j++) out.push(t + ((next - t) * j) / CHECKS);
  });
  return out;
}

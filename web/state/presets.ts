// Built-in example animations for the lecture: each opens in one click and shows one point of the slides.
import type { Key, Quat, Track, Vec3 } from '../core/types';
import { canonicalize } from './persistence/canonicalDocument';
import { DEFAULT_VIEW, freezeDocument, quatFromYawPitchRoll, type StudioDocument } from './document/StudioDocument';
import { DEFAULT_TEACH_FIELDS, type TeachFields } from './TeachState';

import type { PresetId } from './presetIds';

export type { PresetId } from './presetIds';

/**
 * An example: its document and the teaching views that show its point, no more — only the plots it is about
 * (`teach.shownPlots`), so that no badge it is not about competes with the one it is. Its title and explanation are UI strings.
 */
export interface Preset {
  readonly id: PresetId;
  readonly document: StudioDocument;
  readonly teach: TeachFields;
}

const deg = Math.PI / 180;

/** A key at `position` facing `yaw` (about +Y) after `pitch` (about +X; negative is nose up) and `roll`, in degrees. */
function key(time: number, position: Vec3, yaw: number, pitch = 0, roll = 0): Key {
  return { time, position, rotation: quatFromYawPitchRoll(yaw, pitch, roll) };
}

/** The yaw (degrees) that points the model's front (+Z) along the horizontal direction (dx, dz). */
function yawAlong(dx: number, dz: number): number {
  return Math.atan2(dx, dz) / deg;
}

/** The document in canonical form (6 significant digits), exactly as the app stores, saves and shares it. */
function documentOf(track: Track): StudioDocument {
  const { track: canonical, view } = canonicalize({ v: 1, track, view: DEFAULT_VIEW });
  return freezeDocument({ track: canonical, view });
}

/** A square flown once round and back to its start: the B-spline rounds every corner and misses the keys. */
function bsplineLoop(): Preset {
  const y = 1.6;
  const h = 3.5;
  // Headings along the first edge, then halfway between each corner's two edges, then along the last edge.
  const keys = [
    key(1, [-h, y, -h], 90), key(2, [h, y, -h], 45), key(3, [h, y, h], -45), key(4, [-h, y, h], -135), key(5, [-h, y, -h], 180),
  ];
  return {
    id: 'bspline-loop',
    document: documentOf({ keys, position: 'bspline', orientation: 'slerp', tangents: 'catmull-rom', eulerOrder: 'XYZ' }),
    teach: { ...DEFAULT_TEACH_FIELDS, compare: true, construction: true, hiddenPositions: ['hermite', 'bezier'], hiddenOrientations: ['none', 'euler', 'slerp', 'squad'] },
  };
}

/**
 * Three Bézier groups (keys 1–4, 4–7, 7–10): at key 4 the points around the joint are collinear and evenly
 * spaced (smooth: C1), at key 7 they make a corner (the velocity jumps: C0).
 */
function bezierJoints(): Preset {
  const points: Vec3[] = [
    [-8, 1.5, 2], [-7, 2.5, -2.5], [-4, 3, -3], [-2, 2.5, 0], // key 4 is the midpoint of keys 3 and 5
    [0, 2, 3], [3, 1.5, 3.5], [4, 2, 0], // key 7: the path turns sharply
    [7, 2.5, 1], [8, 3, -2.5], [5.5, 2, -4.5],
  ];
  const keys = keysAlong(points);
  return {
    id: 'bezier-joints',
    document: documentOf({ keys, position: 'bezier', orientation: 'slerp', tangents: 'catmull-rom', eulerOrder: 'XYZ' }),
    // The speed plot's one C0 badge at key 7 is the point (the angular plot would add slerp's C0 at every key).
    teach: { ...DEFAULT_TEACH_FIELDS, plots: true, shownPlots: ['position', 'speed'] },
  };
}

/** A key on a horizontal circle (centre (0, y, 0), radius r) heading `yaw` degrees along it (yaw grows with time). */
function circleKey(time: number, yaw: number, r: number, y: number): Key {
  // d/dyaw of (−r cos yaw, y, r sin yaw) is r (sin yaw, 0, cos yaw): the heading's own direction.
  return key(time, [-r * Math.cos(yaw * deg), y, r * Math.sin(yaw * deg)], yaw);
}

/** A turn whose heading crosses 180°: three.js Euler angles jump from 180° to −180°, so Euler goes the long way. */
function eulerLongWay(): Preset {
  const keys = [60, 130, 200, 270].map((yaw, i) => circleKey(i + 1, yaw, 4, 2));
  return {
    id: 'euler-long-way',
    document: documentOf({ keys, position: 'hermite', orientation: 'euler', tangents: 'catmull-rom', eulerOrder: 'YXZ' }),
    teach: { ...DEFAULT_TEACH_FIELDS, compare: true, plots: true, shownPlots: ['angular'], hiddenPositions: ['linear', 'hermite', 'bezier', 'bspline', 'bspline-interpolating'], hiddenOrientations: ['none', 'squad'] },
  };
}

/**
 * An Immelmann turn: a half loop up through the vertical (pitch 90°: gimbal lock for the YXZ order) to inverted
 * flight, then a half roll upright. Past the vertical, Euler angles can go on only by flipping yaw and roll by
 * 180°, so Euler interpolation spins the plane about its nose; slerp keeps pitching.
 */
function gimbalLock(): Preset {
  const r = 3;
  const loop = [0, 45, 90, 135, 180].map((climb, i) =>
    key(i + 1, [0, 1.2 + r * (1 - Math.cos(climb * deg)), r * Math.sin(climb * deg)], 0, -climb));
  const keys = [...loop, key(6, [0, 1.2 + 2 * r, -3], 180, 0, 0)];
  return {
    id: 'gimbal-lock',
    document: documentOf({ keys, position: 'hermite', orientation: 'euler', tangents: 'catmull-rom', eulerOrder: 'YXZ' }),
    teach: { ...DEFAULT_TEACH_FIELDS, compare: true, plots: true, shownPlots: ['angular'], hiddenPositions: ['linear', 'hermite', 'bezier', 'bspline', 'bspline-interpolating'], hiddenOrientations: ['none', 'squad'] },
  };
}

/** The quaternion's other sign: the same rotation. */
export function negated(q: Quat): Quat {
  return [-q[0], -q[1], -q[2], -q[3]];
}

/** Which key of the negated-quaternion preset stores −q. */
export const NEGATED_KEY = 2;

/**
 * A banking S-turn whose third key stores −q (w < 0): the same rotation, and slerp takes the shorter arc either way;
 * naive slerp, which does not flip q when the dot product is negative, turns the long way round into and out of key 3.
 */
function negatedQuaternion(): Preset {
  const keys = [
    key(1, [-4.5, 1.6, 1.5], 110, 0, -25),
    key(2, [-1.5, 2.4, -1.5], 150, 0, 30),
    key(3, [1.5, 2.4, 1.5], 60, -10, -35),
    key(4, [4.5, 1.6, -1.5], 120, 0, 20),
  ];
  keys[NEGATED_KEY] = { ...keys[NEGATED_KEY], rotation: negated(keys[NEGATED_KEY].rotation) };
  return {
    id: 'negated-quaternion',
    document: documentOf({ keys, position: 'hermite', orientation: 'slerp', tangents: 'catmull-rom', eulerOrder: 'XYZ' }),
    // Slerp beside naive slerp (no check of the dot product's sign), which takes the long way into key 3.
    teach: {
      ...DEFAULT_TEACH_FIELDS, compare: true, plots: true, shownPlots: ['angular'], naiveSlerp: true,
      hiddenPositions: ['linear', 'hermite', 'bezier', 'bspline', 'bspline-interpolating'], hiddenOrientations: ['none', 'euler', 'squad'],
    },
  };
}

/** Keys at t = 1, 2, … heading along the path (the chord between each key's neighbours), with `tcb` on every key when given. */
function keysAlong(points: readonly Vec3[], tcb?: Vec3): Key[] {
  return points.map((p, i) => {
    const a = points[Math.max(i - 1, 0)];
    const b = points[Math.min(i + 1, points.length - 1)];
    return { ...key(i + 1, p, yawAlong(b[0] - a[0], b[2] - a[2])), ...(tcb && { tcb }) };
  });
}

/** An up-and-down zigzag (seen side on) with tension 0.8 on every key: the tangents shrink to a fifth and the path hugs the key polygon; Catmull-Rom (tension 0) beside it. */
function tcbTension(): Preset {
  const keys = keysAlong([[-6, 1, 0], [-3, 5, 0], [0, 1, 0], [3, 5, 0], [6, 1, 0]], [0.8, 0, 0]);
  return {
    id: 'tcb-tension',
    document: documentOf({ keys, position: 'hermite', orientation: 'slerp', tangents: 'tcb', eulerOrder: 'XYZ' }),
    // The construction shows the shortened tangents as arrows and the TCB formula.
    teach: { ...DEFAULT_TEACH_FIELDS, construction: true, besideTangents: 'catmull-rom' },
  };
}

/** Which key of the continuity example has continuity −1. */
export const CORNER_KEY = 2;

/**
 * An arch whose top key has continuity −1: it arrives along the chord from the key before and leaves along the
 * chord to the key after, a corner (the velocity jumps: C0); the other keys are smooth.
 */
function tcbContinuity(): Preset {
  const keys = keysAlong([[-6, 1.5, 1], [-3, 2.5, -2], [0, 3, 1], [3, 2.5, -2], [6, 1.5, 1]]);
  keys[CORNER_KEY] = { ...keys[CORNER_KEY], tcb: [0, -1, 0] };
  return {
    id: 'tcb-continuity',
    document: documentOf({ keys, position: 'hermite', orientation: 'slerp', tangents: 'tcb', eulerOrder: 'XYZ' }),
    teach: { ...DEFAULT_TEACH_FIELDS, plots: true, shownPlots: ['position', 'speed'] },
  };
}

/**
 * A climb to a peak (key 2), a descent and level flight, evenly in x: Catmull-Rom's tangent at the peak is not
 * flat, so its path rises above the highest key and dips below the lowest; clamped tangents are flat at the peak
 * and at the end of the descent and stay within the keys' heights. Catmull-Rom beside it.
 */
function clampedOvershoot(): Preset {
  const keys = keysAlong([[-4, 1, 0], [-2, 5, 0], [0, 4.7, 0], [2, 1, 0], [4, 1, 0]]);
  return {
    id: 'clamped-overshoot',
    document: documentOf({ keys, position: 'hermite', orientation: 'slerp', tangents: 'clamped', eulerOrder: 'XYZ' }),
    // x runs evenly (the same for both tangents), z is 0: the position plot adds Catmull-Rom's y alone.
    teach: { ...DEFAULT_TEACH_FIELDS, plots: true, shownPlots: ['position'], besideTangents: 'catmull-rom' },
  };
}

/**
 * A plane weaving and banking through five keys at even times, each turn about another axis: slerp turns at a
 * constant rate within each segment and changes rate and axis at every key (its angular velocity jumps there);
 * squad rounds the turns through its inner points, so its angular velocity is continuous at the keys. Compared beside slerp.
 */
function squadSmooth(): Preset {
  const keys = [
    key(1, [-4, 1.5, 0], 60, 0, 0), key(2, [-2, 2, -1.5], 110, -15, 35), key(3, [0, 2.5, 0], 40, 10, -30),
    key(4, [2, 2, 1.5], 120, -20, 25), key(5, [4, 1.5, 0], 70, 0, 0),
  ];
  return {
    id: 'squad-smooth',
    document: documentOf({ keys, position: 'hermite', orientation: 'squad', tangents: 'catmull-rom', eulerOrder: 'XYZ' }),
    teach: {
      ...DEFAULT_TEACH_FIELDS, compare: true, plots: true, shownPlots: ['angular'],
      hiddenPositions: ['linear', 'hermite', 'bezier', 'bspline', 'bspline-interpolating'], hiddenOrientations: ['none', 'euler'],
    },
  };
}

/**
 * Keys a second apart on a long straight, a tight hairpin and the straight back: at the keys' own times the
 * object crawls round the bend (its keys are close together) and races on the straights; A (constant speed)
 * makes the speed plot flat and the timeline marks when each key is passed instead.
 */
function bendSpeed(): Preset {
  const y = 1.6;
  const points: Vec3[] = [[-6, y, -2], [0, y, -2], [2.2, y, -1.2], [2.2, y, 1.2], [0, y, 2], [-6, y, 2]];
  const keys = keysAlong(points);
  return {
    id: 'bend-speed',
    document: documentOf({ keys, position: 'hermite', orientation: 'slerp', tangents: 'catmull-rom', eulerOrder: 'XYZ' }),
    teach: { ...DEFAULT_TEACH_FIELDS, plots: true, shownPlots: ['speed'] },
  };
}

/** Every example, in menu order (PRESET_IDS's: tests/unit/presets-points.test.ts holds them equal). */
export const PRESETS: readonly Preset[] = [
  bsplineLoop(), bezierJoints(), eulerLongWay(), gimbalLock(), negatedQuaternion(), tcbTension(), tcbContinuity(), clampedOvershoot(),
  squadSmooth(), bendSpeed(),
];

/** The preset `id`. */
export function presetById(id: PresetId): Preset {
  return PRESETS.find((p) => p.id === id)!;
}

import type { Key, Quat, Track, Vec3 } from '../../core/types';

/** How the document is shown; saved with it: links, files and autosave hold the whole document. */
export interface ViewOptions {
  readonly showTrajectory: boolean;
  readonly showKeys: boolean;
  readonly showLabels: boolean;
  /** Playback rate: 1 = real time. */
  readonly playbackSpeed: number;
  readonly loop: boolean;
}

/** The whole document. Treated as immutable: every change makes a new one (see DocumentStore). */
export interface StudioDocument {
  readonly track: Track;
  readonly view: ViewOptions;
}

/** Keys start one second apart at t = 1, 2, …, n, as in the lecture's demo. */
export const TIME_STEP = 1;
/** The smallest time between two neighbouring keys (dragging clamps to it). */
export const MIN_KEY_GAP = 0.05;
export const MIN_PLAYBACK_SPEED = 0.1;
export const MAX_PLAYBACK_SPEED = 4;

export const DEFAULT_VIEW: ViewOptions = {
  showTrajectory: true,
  showKeys: true,
  showLabels: true,
  playbackSpeed: 1,
  loop: true,
};

/** A unit quaternion from yaw (about +Y), pitch (about +X) and roll (about +Z), in degrees, applied roll → pitch → yaw. */
export function quatFromYawPitchRoll(yawDeg: number, pitchDeg = 0, rollDeg = 0): Quat {
  const h = Math.PI / 360;
  const cy = Math.cos(yawDeg * h), sy = Math.sin(yawDeg * h);
  const cp = Math.cos(pitchDeg * h), sp = Math.sin(pitchDeg * h);
  const cr = Math.cos(rollDeg * h), sr = Math.sin(rollDeg * h);
  // q = qYaw(Y) * qPitch(X) * qRoll(Z), the 'YXZ' Euler order.
  return [
    cy * sp * cr + sy * cp * sr,
    sy * cp * cr - cy * sp * sr,
    cy * cp * sr - sy * sp * cr,
    cy * cp * cr + sy * sp * sr,
  ];
}

function key(time: number, position: Vec3, yaw: number, pitch = 0, roll = 0): Key {
  return { time, position, rotation: quatFromYawPitchRoll(yaw, pitch, roll) };
}

/** The first-open document: an airplane swooping through five keys, so a newcomer sees motion at once. */
export function defaultDocument(): StudioDocument {
  return freezeDocument({
    track: {
      keys: [
        key(1, [-5, 1.2, 2], 60),
        key(2, [-2, 2.4, -1.5], 100, -10, 30),
        key(3, [1.2, 3, 0.2], 20, -5, -35),
        key(4, [2.8, 2, 3.4], 120, 15, -25),
        key(5, [5.2, 1.2, 0.6], 150),
      ],
      position: 'hermite',
      orientation: 'slerp',
      tangents: 'catmull-rom',
      eulerOrder: 'XYZ',
    },
    view: DEFAULT_VIEW,
  });
}

/** A deep, mutable copy (for readers outside the store: tests, files, URLs). */
export function copyDocument(doc: StudioDocument): StudioDocument {
  return structuredClone(doc) as StudioDocument;
}

/** Freezes a document in place so that an accidental mutation fails loudly instead of skipping a recompile. */
export function freezeDocument<T extends StudioDocument>(doc: T): T {
  return deepFreeze(doc);
}

function deepFreeze<T>(value: T): T {
  if (value !== null && typeof value === 'object' && !Object.isFrozen(value)) {
    Object.freeze(value);
    for (const child of Object.values(value)) deepFreeze(child);
  }
  return value;
}

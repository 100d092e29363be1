import { quat, vec3 } from 'gl-matrix';
import type { Key, Quat, Vec3 } from '../../core/types';

/** How far ahead of a key (along its front, local +Z) a new key goes. */
const STEP_AHEAD = 2;
/** Below this ground distance a new key keeps the reference key's heading. */
const MIN_HEADING_DISTANCE = 1e-3;

export interface KeyPlacement {
  readonly position: Vec3;
  readonly rotation: Quat;
  /** Index of the key the new one follows. */
  readonly after: number;
}

// Float64 scratch vectors: gl-matrix's vec3.create() is a Float32Array, which rounded a new key's
// position to single precision (a duplicate at y 2.7 sat at 2.700000047683716).
const forward = new Float64Array(3);
const offset = new Float64Array(3);

/** The key's front (local +Z) into `out`. */
function frontOf(out: vec3, key: Key): vec3 {
  return vec3.transformQuat(out, vec3.set(out, 0, 0, 1), key.rotation as unknown as quat);
}

/** The key after which a new one goes: the selected key, else the last. */
function referenceIndex(keys: readonly Key[], selected: number | null): number {
  return selected !== null && selected >= 0 && selected < keys.length ? selected : keys.length - 1;
}

/**
 * A new key for the Add button: halfway to the next key when the selected key has one, else
 * a step ahead of the reference key along its front; same orientation as the reference.
 */
export function placeKeyNearby(keys: readonly Key[], selected: number | null): KeyPlacement {
  const after = referenceIndex(keys, selected);
  const ref = keys[after];
  const next = keys[after + 1];
  if (next && selected !== null) {
    const mid = vec3.lerp(offset, ref.position, next.position, 0.5);
    return { position: [mid[0], mid[1], mid[2]], rotation: [...ref.rotation], after };
  }
  return placeKeyAhead(keys, after);
}

/** A copy of key `index`, a step ahead along its front. */
export function placeKeyAhead(keys: readonly Key[], index: number): KeyPlacement {
  const ref = keys[index];
  frontOf(forward, ref);
  // Keep duplicates at their height: only the horizontal part of the front counts.
  forward[1] = 0;
  if (vec3.length(forward) < MIN_HEADING_DISTANCE) vec3.set(forward, 0, 0, 1);
  vec3.normalize(forward, forward);
  vec3.scaleAndAdd(offset, ref.position, forward, STEP_AHEAD);
  return { position: [offset[0], offset[1], offset[2]], rotation: [...ref.rotation], after: index };
}

/** A key at a clicked ground point (`height` above it), heading away from the key it follows. */
export function placeKeyAt(keys: readonly Key[], selected: number | null, x: number, z: number, height: number): KeyPlacement {
  const after = referenceIndex(keys, selected);
  const ref = keys[after];
  const dx = x - ref.position[0];
  const dz = z - ref.position[2];
  const rotation: Quat = Math.hypot(dx, dz) < MIN_HEADING_DISTANCE ? [...ref.rotation] : yawQuat(Math.atan2(dx, dz));
  return { position: [x, height, z], rotation, after };
}

/** A rotation about +Y by `yaw` radians (0 = facing +Z). */
function yawQuat(yaw: number): Quat {
  return [0, Math.sin(yaw / 2), 0, Math.cos(yaw / 2)];
}

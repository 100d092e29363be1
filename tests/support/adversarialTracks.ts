// Seeded random tracks that break naive interpolation (from the agreement test): uneven times, a random
// scene scale, rotations that are negated, equal, nearly equal, opposite, 180° / 90° apart or at gimbal lock;
// and the times to sample them at. Shared by the agreement and batch tests.
import { eulerToQuat } from '../../web/core/eulerAngles';
import { EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES, type EulerOrder, type Key, type Quat, type Track, type Vec3 } from '../../web/core/types';

export type Random = () => number;
export const uniform = (random: Random, lo: number, hi: number) => lo + (hi - lo) * random();
export const pick = <T>(random: Random, items: readonly T[]): T => items[Math.floor(random() * items.length)];
const S = Math.SQRT1_2;

/** Hamilton product a b (x, y, z, w). */
function multiply(a: Quat, b: Quat): Quat {
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}

/** A random quaternion, not normalized: its length spans 1e-3 .. 1e3. */
export function randomQuat(random: Random): Quat {
  for (;;) {
    const q: Quat = [uniform(random, -1, 1), uniform(random, -1, 1), uniform(random, -1, 1), uniform(random, -1, 1)];
    const length = Math.hypot(...q);
    if (length > 1e-2) return q.map((c) => (c / length) * 10 ** uniform(random, -3, 3)) as Quat;
  }
}

/** A rotation whose middle Euler angle (of a random order) is ±90° (gimbal lock for that order) or just short of it, on either side of three.js's gimbal threshold. */
function gimbalQuat(random: Random): Quat {
  const order = pick(random, EULER_ORDERS);
  const angles = [uniform(random, -Math.PI, Math.PI), uniform(random, -Math.PI, Math.PI), uniform(random, -Math.PI, Math.PI)];
  const shortOf = random() < 0.5 ? 0 : 10 ** uniform(random, -9, -2);
  angles['XYZ'.indexOf(order[1])] = pick(random, [1, -1]) * (Math.PI / 2 - shortOf);
  return eulerToQuat([0, 0, 0, 0], angles, order) as Quat;
}

/** The next key's rotation: free, or one of the relations to the previous that break naive interpolation. */
const RELATIONS: readonly ((random: Random, prev: Quat) => Quat)[] = [
  (random) => randomQuat(random),
  (random) => randomQuat(random),
  (_, p) => p.map((c) => -c) as Quat, // negated: the same rotation
  (_, p) => [...p] as Quat, // equal
  (random, p) => p.map((c) => c + 1e-7 * uniform(random, -1, 1)) as Quat, // nearly equal
  (random, p) => p.map((c) => c * (1 + 1e-13 * uniform(random, -1, 1))) as Quat, // equal up to rounding
  (_, p) => [-p[0], -p[1], -p[2], p[3]], // the opposite rotation
  (random, p) => multiply(p, pick(random, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])), // a 180° turn: 4D-orthogonal
  (random, p) => multiply(p, pick(random, [[S, 0, 0, S], [0, S, 0, S], [0, 0, S, S], [-S, 0, 0, S]])), // a 90° turn
  (random) => pick(random, [[S, 0, 0, S], [0, S, 0, S], [0, 0, S, S], [0, 0, -S, S], [0, -S, 0, S]]), // exactly 90° about an axis
  (random) => gimbalQuat(random),
  (random, p) => p.map((c) => c * 10 ** uniform(random, -3, 3)) as Quat, // the same rotation, another length
];

/** A track of 1 to 20 keys: uneven times, positions at a random scene scale, adversarial rotations, any TCB values (the ends of [−1, 1] often). */
export function randomKeys(random: Random): { keys: Key[]; scale: number } {
  const count = random() < 0.5 ? 1 + Math.floor(random() * 5) : 1 + Math.floor(random() * 20);
  const sceneScale = 10 ** uniform(random, -2, 3);
  const keys: Key[] = [];
  let time = uniform(random, -10, 10);
  for (let i = 0; i < count; i++) {
    const prev = keys[i - 1];
    const position: Vec3 = prev && random() < 0.1 ? [...prev.position] : [0, 0, 0].map(() => sceneScale * uniform(random, -1, 1)) as Vec3;
    const rotation = prev ? pick(random, RELATIONS)(random, prev.rotation) : randomQuat(random);
    const tcb = [0, 0, 0].map(() => (random() < 0.3 ? pick(random, [-1, 0, 1]) : uniform(random, -1, 1))) as Vec3;
    keys.push({ time, position, rotation, tcb });
    time += 10 ** uniform(random, -3, 1);
  }
  const scale = Math.max(...keys.flatMap((k) => k.position.map(Math.abs))) + 1;
  return { keys, scale };
}

/** A rotation by `degrees` about a coordinate axis. */
function aboutAxis(axis: number, degrees: number): Quat {
  const q: Quat = [0, 0, 0, Math.cos((degrees * Math.PI) / 360)];
  q[axis] = Math.sin((degrees * Math.PI) / 360);
  return q;
}

/**
 * Keys that stress squad: 1 to 6 keys with gaps from 1e-6 s to 1e5 s (a tiny one beside a huge one), rotations
 * that turn back and forth by exactly 180° about one axis (opposite inner points), by nearly 180°, not at all, or
 * anyhow, stored as q or −q.
 */
export function squadStressKeys(random: Random): { keys: Key[]; scale: number } {
  const count = 1 + Math.floor(random() * 6);
  const axis = Math.floor(random() * 3);
  const keys: Key[] = [];
  let time = uniform(random, -10, 10);
  let rotation = random() < 0.5 ? ([0, 0, 0, 1] as Quat) : randomQuat(random);
  for (let i = 0; i < count; i++) {
    if (i > 0) {
      const turn = pick(random, [180, 180, -180, 179.999, 180 - 1e-7, 0, 90, uniform(random, -180, 180)]);
      rotation = multiply(rotation, random() < 0.7 ? aboutAxis(axis, turn) : aboutAxis(Math.floor(random() * 3), turn));
      time += 10 ** uniform(random, -6, 5);
    }
    const sign = random() < 0.3 ? -1 : 1;
    keys.push({ time, position: [i, (i % 2) * 3, 0], rotation: rotation.map((c) => sign * c) as Quat });
  }
  return { keys, scale: count + 3 };
}

/** Before, exactly at, inside (also a hair after and before each key) and after the keys. */
export function sampleTimes(random: Random, keys: readonly Key[]): number[] {
  const first = keys[0].time;
  const last = keys[keys.length - 1].time;
  const times = [first - 1e6, first - uniform(random, 1e-3, 5), last + uniform(random, 1e-3, 5), last + 1e6];
  keys.forEach((k, i) => {
    times.push(k.time);
    const next = keys[i + 1];
    if (!next) return;
    const d = next.time - k.time;
    times.push(k.time + 1e-9 * d, next.time - 1e-9 * d, k.time + d / 2);
    for (let j = 0; j < 3; j++) times.push(k.time + random() * d);
  });
  return times;
}

/** A combination of methods: tangent modes matter for Hermite only, Euler orders for Euler only. */
export interface Combination {
  position: Track['position'];
  orientation: Track['orientation'];
  tangents: Track['tangents'];
  eulerOrder: EulerOrder;
}

/** Every combination to test. */
export const COMBINATIONS: Combination[] = POSITION_METHODS.flatMap((position) =>
  ORIENTATION_METHODS.flatMap((orientation) =>
    (position === 'hermite' ? TANGENT_MODES : [undefined]).flatMap((tangents) =>
      (orientation === 'euler' ? EULER_ORDERS : (['XYZ'] as const)).map((eulerOrder) => ({ position, orientation, tangents, eulerOrder })))));

/** The track of `keys` with a combination's methods. */
export function trackOf(keys: Key[], { position, orientation, tangents, eulerOrder }: Combination): Track {
  return { keys, position, orientation, ...(tangents ? { tangents } : {}), eulerOrder };
}

import fc from 'fast-check';
import {
  EULER_ORDERS, ORIENTATION_METHODS, POSITION_METHODS, TANGENT_MODES,
  type Key, type Quat, type Track, type Vec3,
} from '../../web/core/types';

const coord = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });
export const vec3Arb: fc.Arbitrary<Vec3> = fc.tuple(coord, coord, coord);

/** Any non-degenerate quaternion, not necessarily unit length. */
export const quatArb: fc.Arbitrary<Quat> = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([x, y, z, w]) => x * x + y * y + z * z + w * w > 1e-4);

/** How a key's rotation relates to the previous key's: the cases that break naive interpolation. */
type Relation = 'free' | 'negated' | 'equal' | 'nearlyEqual' | 'halfTurn' | 'quarterTurn' | 'gimbalX' | 'gimbalY' | 'gimbalZ';
const relationArb = fc.constantFrom<Relation>('free', 'free', 'free', 'free', 'negated', 'equal', 'nearlyEqual', 'halfTurn', 'quarterTurn', 'gimbalX', 'gimbalY', 'gimbalZ');

const S = Math.SQRT1_2;

function relate(prev: Quat, free: Quat, relation: Relation): Quat {
  const [x, y, z, w] = prev;
  switch (relation) {
    case 'free': return free;
    case 'negated': return [-x, -y, -z, -w];
    case 'equal': return [x, y, z, w];
    case 'nearlyEqual': return [x + 1e-7, y - 1e-7, z, w + 1e-7];
    case 'halfTurn': return [w, z, -y, -x]; // prev ⊗ a 180° turn about X
    case 'quarterTurn': return [S * (w + x), S * (y + z), S * (z - y), S * (w - x)]; // prev ⊗ 90° about X
    case 'gimbalX': return [S, 0, 0, S]; // exactly 90° about one axis: a middle Euler angle of ±90° for some order
    case 'gimbalY': return [0, S, 0, S];
    case 'gimbalZ': return [0, 0, -S, S];
  }
}

/** Keys with strictly increasing, uneven times and adversarial rotations; `uniform` spaces them 1 s apart from t = 1. */
export function keysArb(minKeys = 1, maxKeys = 12, uniform = false): fc.Arbitrary<Key[]> {
  const keyPart = fc.record({ gap: fc.double({ min: 0.05, max: 3, noNaN: true }), position: vec3Arb, rotation: quatArb, relation: relationArb });
  return fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.array(keyPart, { minLength: minKeys, maxLength: maxKeys })).map(([start, parts]) => {
    const keys: Key[] = [];
    let time = uniform ? 1 : start;
    for (const part of parts) {
      const rotation = keys.length === 0 ? part.rotation : relate(keys[keys.length - 1].rotation, part.rotation, part.relation);
      keys.push({ time, position: part.position, rotation });
      time += uniform ? 1 : part.gap;
    }
    return keys;
  });
}

/** A whole track with any method and options. */
export function trackArb(minKeys = 1, maxKeys = 12, uniform = false): fc.Arbitrary<Track> {
  return fc.record({
    keys: keysArb(minKeys, maxKeys, uniform),
    position: fc.constantFrom(...POSITION_METHODS),
    orientation: fc.constantFrom(...ORIENTATION_METHODS),
    tangents: fc.constantFrom(...TANGENT_MODES),
    eulerOrder: fc.constantFrom(...EULER_ORDERS),
  }).chain((track) => (track.tangents === 'tcb' ? withTcbArb(track) : fc.constant(track)));
}

const unitArb = fc.oneof(fc.constantFrom(-1, 0, 1), fc.double({ min: -1, max: 1, noNaN: true }));
export const tcbArb: fc.Arbitrary<Vec3> = fc.tuple(unitArb, unitArb, unitArb);

/** `track` with TCB values on some of its keys. */
function withTcbArb(track: Track): fc.Arbitrary<Track> {
  const perKey = track.keys.map(() => fc.option(tcbArb, { nil: undefined }));
  return fc.tuple(...perKey).map((values) => ({
    ...track, keys: track.keys.map((k, i) => (values[i] === undefined ? k : { ...k, tcb: values[i] })),
  }));
}

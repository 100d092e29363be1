// The glTF export against the Khronos validator and against three.js playing it back: for every method
// pair and tangent mode, the file is valid without a warning, and GLTFLoader + AnimationMixer give the
// core's poses (the position within 1e-5 of the scene's size, the orientation within 0.01°; Euler angles,
// which glTF cannot carry, within the resampling's stated 0.05°).
import { describe, expect, it } from 'vitest';
import { Matrix4, Quaternion } from 'three';
import { quat } from 'gl-matrix';
import { createBuiltinModel } from '../../web/scene/builtinModels';
import { exportGltf, OBJECT_NODE_NAME, type GltfFormat } from '../../web/interchange/gltfExport';
import { EULER_TOLERANCE_DEGREES } from '../../web/interchange/gltfMotion';
import { quatFromYawPitchRoll } from '../../web/state/document/StudioDocument';
import type { Key, Track, Vec3 } from '../../web/core/types';
import { COMBINATIONS, trackOf, type Combination } from '../support/adversarialTracks';
import { loadBothCores, TOLERANCE } from '../support/core';
import { loadGltf, player, validate } from '../support/gltfRoundTrip';
import { rotationAngleBetween } from '../../web/interchange/quatAngle';

const [core] = await loadBothCores();
const DEG = Math.PI / 180;
const ANGLE_TOLERANCE = 0.01 * DEG;

const key = (time: number, position: Vec3, yaw: number, pitch = 0, roll = 0): Key => ({ time, position, rotation: quatFromYawPitchRoll(yaw, pitch, roll) });

/** Key sets that matter: the lecture's even keys, uneven keys with a half turn and a q/−q flip, negative times, two keys, one key. */
const KEY_SETS: Record<string, Key[]> = {
  even: [key(1, [-5, 1.2, 2], 60), key(2, [-2, 2.4, -1.5], 100, -10, 30), key(3, [1.2, 3, 0.2], 20, -5, -35), key(4, [2.8, 2, 3.4], 120, 15, -25), key(5, [5.2, 1.2, 0.6], 150)],
  uneven: [
    key(0, [0, 1, 0], 0), key(0.4, [1, 2, -1], 180), key(1.5, [3, 1, 0.5], 170, 40, 10), key(1.9, [2, 0.5, 3], -60, -30, 80),
    { time: 3.2, position: [-1, 2, 2], rotation: quatFromYawPitchRoll(-60, -30, 80).map((c) => -c) as Key['rotation'] },
    key(3.5, [-2, 1, -2], 90, 85, 0), key(5, [0, 3, -4], 10, -20, 170), key(5.25, [1, 3, -3], 200, 10, 10),
  ],
  negative: [key(-2, [0, 0, 0], 0), key(-0.5, [2, 1, 0], 90), key(0.25, [2, 2, 2], 45, 45), key(2, [0, 1, 3], -90)],
  two: [key(1, [0, 0, 0], 0), key(2.5, [3, 1, -2], 135, 20)],
  /** TCB values (read by the tcb tangents only): a corner (continuity ≠ 0), so the in- and out-tangents differ. */
  tcb: [key(0, [0, 1, 0], 0), { ...key(0.7, [2, 2, -1], 40), tcb: [0.3, -0.8, 0.5] }, { ...key(2, [3, 0, 1], 80), tcb: [-1, 1, -1] }, key(2.4, [1, 1, 2], 20)],
  one: [key(1, [1, 2, 3], 30, 10)],
};

/** Before, at and after every key, and seven times inside every segment. */
function sampleTimes(keys: readonly Key[]): number[] {
  const times = [keys[0].time - 0.5, keys[keys.length - 1].time + 0.5];
  keys.forEach((k, i) => {
    times.push(k.time);
    const next = keys[i + 1];
    if (next) for (let j = 1; j < 8; j++) times.push(k.time + ((next.time - k.time) * j) / 8 + 1e-4 * (j % 3));
  });
  return times;
}

const sceneScale = (keys: readonly Key[]) => Math.max(1, ...keys.flatMap((k) => k.position.map(Math.abs)));
const model = createBuiltinModel('airplane')!;
const name = (c: Combination) => `${c.position}${c.tangents ? `/${c.tangents}` : ''} + ${c.orientation}${c.orientation === 'euler' ? `/${c.eulerOrder}` : ''}`;

/** The worst position (relative to the scene) and angle gaps between the core and the file played by three.js. */
async function roundTripError(track: Track, format: GltfFormat) {
  const exported = await exportGltf(model, track, format);
  const play = player(await loadGltf(exported.data), OBJECT_NODE_NAME);
  const compiled = core.compile(track);
  const want = new Float64Array(16);
  const wantRotation = new Quaternion();
  let position = 0;
  let angle = 0;
  for (const t of sampleTimes(track.keys)) {
    // The file's times are floats: a step falls at the float nearest the key's time, so the file is read there.
    const shifted = Math.fround(t + exported.report.timeShift);
    if (shifted < 0) continue;
    compiled.sample(t, want);
    const node = play(shifted);
    const p = node.position;
    position = Math.max(position, Math.hypot(want[12] - p.x, want[13] - p.y, want[14] - p.z));
    // Quaternions, not matrices: acos of a matrix trace loses the small angles float precision is about.
    wantRotation.setFromRotationMatrix(new Matrix4().fromArray(want));
    angle = Math.max(angle, rotationAngleBetween(wantRotation.toArray(), node.quaternion.toArray()));
  }
  compiled.dispose();
  return { position: position / sceneScale(track.keys), angle, report: exported.report };
}

describe('glTF export', () => {
  for (const combination of COMBINATIONS) {
    it(`${name(combination)}: valid, and three.js plays the core's motion`, async () => {
      for (const [set, keys] of Object.entries(KEY_SETS)) {
        const track = trackOf(keys, combination);
        const glb = await exportGltf(model, track, 'glb');
        const verdict = await validate(glb.data);
        expect({ set, ...verdict }).toEqual({ set, errors: 0, warnings: 0, messages: [] });
        const error = await roundTripError(track, 'glb');
        expect(error.position, set).toBeLessThan(TOLERANCE);
        const limit = error.report.orientation.kind === 'exact' ? ANGLE_TOLERANCE : EULER_TOLERANCE_DEGREES * DEG;
        expect(error.angle / DEG, set).toBeLessThan(limit / DEG);
      }
    });
  }

  it('writes .gltf with the buffer embedded, valid and played the same', async () => {
    const track = trackOf(KEY_SETS.uneven, COMBINATIONS.find((c) => c.position === 'bezier' && c.orientation === 'slerp')!);
    const gltf = await exportGltf(model, track, 'gltf');
    expect(typeof gltf.data).toBe('string');
    expect(JSON.parse(gltf.data as string).buffers[0].uri).toMatch(/^data:application\/octet-stream;base64,/);
    expect(await validate(gltf.data)).toMatchObject({ errors: 0, warnings: 0 });
    const error = await roundTripError(track, 'gltf');
    expect(error.position).toBeLessThan(TOLERANCE);
    expect(error.angle).toBeLessThan(ANGLE_TOLERANCE);
  });

  it('reports what is exact and what was resampled', async () => {
    const keys = KEY_SETS.uneven;
    const report = async (c: Partial<Combination>) => (await exportGltf(model, { keys, position: 'hermite', orientation: 'slerp', ...c } as Track, 'glb')).report;
    const exact = { kind: 'exact', insertedKeys: 0, maxError: 0, tolerance: 0 };
    expect((await report({ position: 'linear' })).position).toEqual({ interpolation: 'LINEAR', keys: 8, ...exact });
    expect((await report({ position: 'hermite' })).position).toEqual({ interpolation: 'CUBICSPLINE', keys: 8, ...exact });
    // Bézier: the group ends 0, 3, 6 and the last key.
    expect((await report({ position: 'bezier' })).position).toEqual({ interpolation: 'CUBICSPLINE', keys: 4, ...exact });
    expect((await report({ orientation: 'none' })).orientation).toMatchObject({ interpolation: 'STEP', keys: 8, ...exact });
    // The 0° → 180° turn between the first two keys gets a key halfway.
    expect((await report({ orientation: 'slerp' })).orientation).toMatchObject({ interpolation: 'LINEAR', keys: 9, kind: 'exact', insertedKeys: 1 });
    const euler = (await report({ orientation: 'euler', eulerOrder: 'ZYX' })).orientation;
    expect(euler).toMatchObject({ interpolation: 'LINEAR', kind: 'resampled', tolerance: EULER_TOLERANCE_DEGREES });
    expect(euler.insertedKeys).toBeGreaterThan(0);
    expect(euler.maxError).toBeLessThan(EULER_TOLERANCE_DEGREES);
    const squad = (await report({ orientation: 'squad' })).orientation;
    expect(squad).toMatchObject({ interpolation: 'LINEAR', kind: 'resampled' });
    expect(squad.insertedKeys).toBeGreaterThan(0);
    expect(squad.maxError).toBeLessThan(EULER_TOLERANCE_DEGREES);
    expect((await report({ keys: KEY_SETS.negative } as Partial<Combination>)).timeShift).toBe(2);
  });

  it('keeps a Bézier corner a corner: the in- and out-tangents of a shared end key differ', async () => {
    const track: Track = { keys: KEY_SETS.even.concat(key(6, [3, 0, -2], 0), key(7, [0, 1, -3], 10)), position: 'bezier', orientation: 'slerp' };
    const glb = await exportGltf(model, track, 'glb');
    const gltf = await loadGltf(glb.data);
    const values = gltf.animations[0].tracks.find((t) => t.name.endsWith('.position'))!.values;
    const times = gltf.animations[0].tracks.find((t) => t.name.endsWith('.position'))!.times;
    expect([...times]).toEqual([1, 4, 7]);
    const inTangent = [...values.slice(9, 12)];
    const outTangent = [...values.slice(15, 18)];
    // At key 4 (index 3): in from the first group 3(P3 − P2)/3 s, out from the next 3(P4 − P3)/3 s.
    const p = track.keys.map((k) => k.position);
    inTangent.forEach((v, k) => expect(v).toBeCloseTo(p[3][k] - p[2][k], 5));
    outTangent.forEach((v, k) => expect(v).toBeCloseTo(p[4][k] - p[3][k], 5));
  });

  it('gives unit quaternions for every key, each in the hemisphere of the one before', async () => {
    const glb = await exportGltf(model, trackOf(KEY_SETS.uneven, COMBINATIONS.find((c) => c.orientation === 'slerp')!), 'glb');
    const track = (await loadGltf(glb.data)).animations[0].tracks.find((t) => t.name.endsWith('.quaternion'))!;
    for (let k = 0; k < track.times.length; k++) {
      const q = quat.fromValues(track.values[4 * k], track.values[4 * k + 1], track.values[4 * k + 2], track.values[4 * k + 3]);
      expect(quat.length(q)).toBeCloseTo(1, 6);
      if (k > 0) expect(quat.dot(q, track.values.slice(4 * k - 4, 4 * k) as unknown as quat)).toBeGreaterThanOrEqual(0);
    }
  });
});

// glTF in: a file exported here opens again as the same document wherever glTF can hold the methods (every
// position method and tangent mode with orientation none or slerp); other files' motion becomes keys with
// the nearest method and the distance stated; models read by web/scene/gltfScene.ts.
import { describe, expect, it } from 'vitest';
import { AnimationClip, BoxGeometry, Mesh, MeshStandardMaterial, NumberKeyframeTrack, QuaternionKeyframeTrack, VectorKeyframeTrack } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { createBuiltinModel } from '../../web/scene/builtinModels';
import { exportGltf } from '../../web/interchange/gltfExport';
import { readGlb } from '../../web/interchange/glbContainer';
import { importMotion } from '../../web/interchange/gltfMotionImport';
import { gltfScene } from '../../web/scene/gltfScene';
import { quatFromYawPitchRoll } from '../../web/state/document/StudioDocument';
import { COMBINATIONS, trackOf } from '../support/adversarialTracks';
import type { Key, Track, Vec3 } from '../../web/core/types';
import '../support/gltfRoundTrip';

const model = createBuiltinModel('airplane')!;
const key = (time: number, position: Vec3, yaw: number, pitch = 0, roll = 0): Key => ({ time, position, rotation: quatFromYawPitchRoll(yaw, pitch, roll) });
const KEY_SETS: Record<string, Key[]> = {
  even: [key(1, [-5, 1.2, 2], 60), key(2, [-2, 2.4, -1.5], 100, -10, 30), key(3, [1.2, 3, 0.2], 20, -5, -35), key(4, [2.8, 2, 3.4], 120, 15, -25), key(5, [5.2, 1.2, 0.6], 150)],
  uneven: [
    key(0, [0, 1, 0], 0), key(0.4, [1, 2, -1], 150), key(1.5, [3, 1, 0.5], 170, 40, 10), key(1.9, [2, 0.5, 3], -60, -30, 80),
    key(3.2, [-1, 2, 2], 20), key(3.5, [-2, 1, -2], 90, 85, 0), key(5, [0, 3, -4], 10, -20, 170),
  ],
};

/** The same document up to the file's float precision (a rotation and its negation are one). */
function expectSameTrack(got: Track, want: Track): void {
  expect({ position: got.position, orientation: got.orientation, tangents: got.tangents }).toEqual({
    position: want.position, orientation: want.orientation, tangents: want.position === 'hermite' ? (want.tangents ?? 'catmull-rom') : undefined,
  });
  expect(got.keys.length).toBe(want.keys.length);
  got.keys.forEach((k, i) => {
    const w = want.keys[i];
    expect(k.time).toBeCloseTo(w.time, 5);
    k.position.forEach((v, c) => expect(v, `key ${i} position ${c}`).toBeCloseTo(w.position[c], 4));
    const sign = k.rotation.reduce((s, v, c) => s + v * w.rotation[c], 0) < 0 ? -1 : 1;
    k.rotation.forEach((v, c) => expect(sign * v, `key ${i} rotation ${c}`).toBeCloseTo(w.rotation[c], 5));
  });
}

describe('glTF motion in', () => {
  const representable = COMBINATIONS.filter((c) => c.orientation !== 'euler' && c.orientation !== 'squad');
  for (const combination of representable) {
    it(`${combination.position}${combination.tangents ? `/${combination.tangents}` : ''} + ${combination.orientation}: exported and opened again, the same document`, async () => {
      for (const keys of Object.values(KEY_SETS)) {
        const track = trackOf(keys, combination);
        const { data } = await exportGltf(model, track, 'glb');
        const imported = importMotion(readGlb(data as Uint8Array));
        expectSameTrack(imported.track, track);
        expect(imported.report.position.exact && imported.report.orientation.exact).toBe(true);
      }
    });
  }

  it.each(['euler', 'squad'] as const)('%s comes back as slerp: with a linear position through every resampled key, exactly; else the distance is said', async (orientation) => {
    const euler = (position: Track['position']) => trackOf(KEY_SETS.even, COMBINATIONS.find((c) => c.position === position && c.orientation === orientation)!);
    const linear = await exportGltf(model, euler('linear'), 'glb');
    const back = importMotion(readGlb(linear.data as Uint8Array));
    expect(back.track).toMatchObject({ position: 'linear', orientation: 'slerp' });
    expect(back.track.keys.length).toBe(linear.report.orientation.keys);
    expect(back.report.position.exact && back.report.orientation.exact).toBe(true);
    const hermite = importMotion(readGlb((await exportGltf(model, euler('hermite'), 'glb')).data as Uint8Array));
    expect(hermite.track).toMatchObject({ position: 'hermite', orientation: 'slerp' });
    expect(hermite.report.orientation.exact).toBe(false);
    expect(hermite.report.orientation.maxErrorDegrees).toBeGreaterThan(1);
  });

  it('another tool\'s animation: LINEAR tracks become keys; a cubic of its own becomes Bézier exactly; a STEP position the nearest, with its distance', async () => {
    const box = new Mesh(new BoxGeometry(1, 1, 1), new MeshStandardMaterial());
    box.name = 'box';
    const clip = new AnimationClip('move', 2, [
      new VectorKeyframeTrack('box.position', [0, 1, 2], [0, 0, 0, 1, 2, 0, 3, 0, 1]),
      new QuaternionKeyframeTrack('box.quaternion', [0, 1, 2], [0, 0, 0, 1, 0, Math.SQRT1_2, 0, Math.SQRT1_2, 0, 1, 0, 0]),
    ]);
    const glb = (await new GLTFExporter().parseAsync(box, { binary: true, animations: [clip] })) as ArrayBuffer;
    const imported = importMotion(readGlb(new Uint8Array(glb)));
    expect(imported.track.position).toBe('linear');
    expect(imported.track.orientation).toBe('slerp');
    expect(imported.track.keys.map((k) => k.position)).toEqual([[0, 0, 0], [1, 2, 0], [3, 0, 1]]);
    expect(imported.report).toMatchObject({ node: 'box', keys: 3, position: { from: 'LINEAR', exact: true }, orientation: { from: 'LINEAR', exact: true } });

    // A cubic with tangents of its own (a corner at the middle key): Bézier, each segment a group.
    const asset = readGlb(new Uint8Array(glb));
    const json = asset.json;
    const sampler = json.animations![0].samplers[json.animations![0].channels.find((c) => c.target.path === 'translation')!.sampler];
    const linearOutput = sampler.output;
    const tangents = new Float32Array([0, 0, 0, 0, 0, 0, 5, 0, 0, /**/ 0, 9, 0, 1, 2, 0, 0, -9, 0, /**/ 1, 1, 1, 3, 0, 1, 0, 0, 0]);
    const bin = new Uint8Array(asset.bin.length + tangents.byteLength);
    bin.set(asset.bin);
    bin.set(new Uint8Array(tangents.buffer), asset.bin.length);
    json.bufferViews!.push({ buffer: 0, byteOffset: asset.bin.length, byteLength: tangents.byteLength });
    json.accessors!.push({ bufferView: json.bufferViews!.length - 1, componentType: 5126, count: 9, type: 'VEC3' });
    sampler.output = json.accessors!.length - 1;
    sampler.interpolation = 'CUBICSPLINE';
    json.buffers![0].byteLength = bin.length;
    const cubic = importMotion({ json, bin });
    expect(cubic.report.position).toMatchObject({ from: 'CUBICSPLINE', method: 'bezier', exact: true });
    expect(cubic.track.keys.map((k) => k.time)).toEqual([0, 1 / 3, 2 / 3, 1, 4 / 3, 5 / 3, 2].map(Math.fround).map((t, i) => (i % 3 === 0 ? t : expect.closeTo(t, 6))));

    // Steps: the linear method through the same keys, and how far it strays.
    sampler.interpolation = 'STEP';
    sampler.output = linearOutput;
    const steps = importMotion({ json, bin });
    expect(steps.report.position).toMatchObject({ from: 'STEP', method: 'linear', exact: false });
    expect(steps.report.position.maxError).toBeGreaterThan(1);
  });
});

describe('glTF models in', () => {
  it('reads the exported airplane\'s meshes and the parts of a file made by three\'s exporter', async () => {
    const { data } = await exportGltf(model, { keys: KEY_SETS.even, position: 'linear', orientation: 'slerp' }, 'glb');
    const scene = await gltfScene(readGlb(data as Uint8Array));
    let meshes = 0;
    let triangles = 0;
    scene.traverse((o) => {
      if (o instanceof Mesh) {
        meshes++;
        triangles += (o.geometry.index?.count ?? 0) / 3;
      }
    });
    let wantMeshes = 0;
    let wantTriangles = 0;
    model.traverse((o) => {
      if (o instanceof Mesh) {
        wantMeshes++;
        wantTriangles += (o.geometry.index?.count ?? o.geometry.getAttribute('position').count) / 3;
      }
    });
    expect({ meshes, triangles }).toEqual({ meshes: wantMeshes, triangles: wantTriangles });
  });
});

// The glTF export of a timed document (constant speed, ease in / ease out): the file holds the motion the app
// shows. Its LINEAR keys, read back from the file and sampled by glTF's rules (and through the importer), stay
// within the stated tolerance of the reference's timed poses at many times between the keys, the end times kept;
// the keys' own timing is exported exactly as before; the files pass the Khronos validator; a cap on the keys
// refuses what it cannot hold.
import { describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/ReferenceTrack';
import { v3, v4 } from '../../web/core/float64';
import type { Key, Timing, Track, Vec3 } from '../../web/core/types';
import { quatFromYawPitchRoll } from '../../web/state/document/StudioDocument';
import { createBuiltinModel } from '../../web/scene/builtinModels';
import { AccessorReader } from '../../web/interchange/AccessorReader';
import { readGlb } from '../../web/interchange/glbContainer';
import { GltfExportError } from '../../web/interchange/GltfExportError';
import { exportGltf, OBJECT_NODE_NAME } from '../../web/interchange/gltfExport';
import { EULER_TOLERANCE_DEGREES, gltfMotion, POSITION_TOLERANCE } from '../../web/interchange/gltfMotion';
import { importMotion } from '../../web/interchange/gltfMotionImport';
import { GltfSampler } from '../../web/interchange/gltfSampler';
import type { GltfInterpolation } from '../../web/interchange/positionSampler';
import { rotationAngleBetween } from '../../web/interchange/quatAngle';
import { translate } from '../../web/ui/strings';
import { exportReportLines } from '../../web/ui/export/exportReportLines';
import { COMBINATIONS, pick, randomKeys, trackOf } from '../support/adversarialTracks';
import { loadBothCores } from '../support/core';
import { mulberry32 } from './random';
import { validate } from '../support/gltfRoundTrip';

const [core] = await loadBothCores();
const DEG = Math.PI / 180;
const model = createBuiltinModel('airplane')!;
const key = (time: number, position: Vec3, yaw: number, pitch = 0, roll = 0): Key => ({ time, position, rotation: quatFromYawPitchRoll(yaw, pitch, roll) });

/** Sharp bends a second apart (slow in the bends at the keys' own times), turning as they go; and a turn on the spot (a segment of no length). */
const KEY_SETS: Record<string, Key[]> = {
  bends: [key(0, [0, 0, 0], 0), key(1, [4, 0, 0], 90, 10), key(2, [4, 0.5, 4], 180, -20, 30), key(3, [0, 1, 4], 270), key(4, [0, 0, 8], 300, 40)],
  onTheSpot: [key(-1, [0, 0, 0], 0), key(0.5, [3, 0, 1], 45), key(1.5, [3, 0, 1], 160, 20), key(3, [-1, 2, 2], 200)],
};

const TIMINGS: Timing[] = [
  { mode: 'constant-speed', ease: 'none', easeScope: 'whole' },
  { mode: 'keys', ease: 'sine', easeScope: 'whole' },
  { mode: 'constant-speed', ease: 'constant-acceleration', easeScope: 'segment' },
  { mode: 'keys', ease: 'sine', easeScope: 'segment' },
];

const METHODS: Pick<Track, 'position' | 'orientation' | 'tangents' | 'eulerOrder'>[] = [
  { position: 'hermite', tangents: 'catmull-rom', orientation: 'slerp' },
  { position: 'linear', orientation: 'squad' },
  { position: 'bezier', orientation: 'euler', eulerOrder: 'ZYX' },
  { position: 'bspline', orientation: 'none' },
  { position: 'hermite', tangents: 'clamped', orientation: 'slerp' },
];

/** The timed poses from the core, as the app (and its export dialog) takes them. */
function withCore<T>(track: Track, use: (options: { pose: (time: number, out: Float64Array) => Float64Array }) => T): T {
  const compiled = core.compile(track);
  try {
    return use({ pose: (time, out) => compiled.sample(time, out) });
  } finally {
    compiled.dispose();
  }
}

/** The path's size: the diagonal of the box around it, sampled densely. */
function pathDiagonal(ref: ReferenceTrack): number {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  const p = v3();
  const [first, last] = [ref.times[0], ref.times[ref.keyCount - 1]];
  for (let j = 0; j <= 2000; j++) {
    ref.positionAt(p, first + ((last - first) * j) / 2000);
    for (let c = 0; c < 3; c++) [lo[c], hi[c]] = [Math.min(lo[c], p[c]), Math.max(hi[c], p[c])];
  }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

/** The file's translation and rotation samplers, read from its bytes. */
function fileSamplers(glb: Uint8Array): { translation: GltfSampler; rotation: GltfSampler } {
  const asset = readGlb(glb);
  const reader = new AccessorReader(asset);
  const animation = asset.json.animations![0];
  const node = asset.json.nodes!.findIndex((n) => n.name === OBJECT_NODE_NAME);
  const sampler = (path: string, size: number) => {
    const channel = animation.channels.find((c) => c.target.node === node && c.target.path === path)!;
    const s = animation.samplers[channel.sampler];
    return new GltfSampler(reader.floats(s.input).array, reader.floats(s.output).array, (s.interpolation ?? 'LINEAR') as GltfInterpolation, size);
  };
  return { translation: sampler('translation', 3), rotation: sampler('rotation', 4) };
}

/**
 * 400 times over the keys' span, the keys' times, and a hair before and after every time the motion passes a key
 * (not at that instant itself: which side of a step or a jump the app shows there is rounding).
 */
function checkTimes(ref: ReferenceTrack): number[] {
  const [first, last] = [ref.times[0], ref.times[ref.keyCount - 1]];
  const passing = ref.warp?.keyPassingTimes() ?? [];
  const times = [...ref.times.filter((t) => passing.every((p) => Math.abs(p - t) > 1e-9)), ...passing.flatMap((t) => [t - 1e-5, t + 1e-5]).filter((t) => t >= first && t <= last)];
  for (let j = 0; j < 400; j++) times.push(first + (last - first) * ((j + 0.37) / 400));
  return times;
}

/** The largest position (scene units) and angle (degrees) gaps between the reference and a sampler pair, shifted. */
function worstGaps(ref: ReferenceTrack, at: (t: number) => { position: number[]; rotation: number[] }, times: number[]) {
  const p = v3();
  const q = v4();
  let position = 0;
  let angle = 0;
  for (const t of times) {
    const file = at(t);
    ref.positionAt(p, t);
    position = Math.max(position, Math.hypot(p[0] - file.position[0], p[1] - file.position[1], p[2] - file.position[2]));
    angle = Math.max(angle, rotationAngleBetween(ref.rotationAt(q, t), file.rotation) / DEG);
  }
  return { position, angle };
}

const name = (m: (typeof METHODS)[number], timing: Timing) => `${m.position}${m.tangents ? `/${m.tangents}` : ''} + ${m.orientation}, ${timing.mode}/${timing.ease}/${timing.easeScope}`;

describe('glTF export of timed motion', () => {
  for (const methods of METHODS) {
    for (const timing of TIMINGS) {
      it(`${name(methods, timing)}: the file's LINEAR keys give the shown motion within the stated tolerance; valid`, async () => {
        for (const [set, keys] of Object.entries(KEY_SETS)) {
          const track: Track = { keys, ...methods, timing };
          const ref = new ReferenceTrack(track);
          const compiled = core.compile(track);
          const exported = await exportGltf(model, track, 'glb', { pose: (time, out) => compiled.sample(time, out) });
          compiled.dispose();
          const { report } = exported;
          const shift = report.timeShift;
          const file = fileSamplers(exported.data as Uint8Array);
          // The file's times are floats: it is read at the float nearest the shifted time.
          const gaps = worstGaps(ref, (t) => ({ position: file.translation.at([], Math.fround(t + shift)), rotation: file.rotation.at([], Math.fround(t + shift)) }), checkTimes(ref));
          const diagonal = pathDiagonal(ref);
          const scale = 1 + Math.max(...keys.flatMap((k) => k.position.map(Math.abs)));
          // The float file adds its rounding (of the values and of the times) to the resampling's error.
          expect(gaps.position, set).toBeLessThan(1e-4 * diagonal + 2e-6 * scale);
          // Orientation none: each key's rotation held from the time the motion passes it, which STEP gives exactly.
          expect(gaps.angle, set).toBeLessThan(methods.orientation === 'none' ? 1e-3 : EULER_TOLERANCE_DEGREES + 1e-3);
          expect(report.position, set).toMatchObject({ kind: 'resampled', interpolation: 'LINEAR' });
          expect(report.position.tolerance / diagonal, set).toBeCloseTo(POSITION_TOLERANCE, 6);
          expect(POSITION_TOLERANCE).toBe(1e-4);
          expect(report.position.maxError, set).toBeLessThanOrEqual(report.position.tolerance);
          if (methods.orientation === 'none') {
            expect(report.orientation, set).toMatchObject({ kind: 'exact', interpolation: 'STEP', maxError: 0 });
          } else {
            expect(report.orientation, set).toMatchObject({ kind: 'resampled', interpolation: 'LINEAR', tolerance: EULER_TOLERANCE_DEGREES });
            expect(report.orientation.maxError, set).toBeLessThanOrEqual(EULER_TOLERANCE_DEGREES);
          }
          // The end times kept: the first and the last key's times, shifted.
          for (const s of [file.translation, file.rotation]) {
            expect([s.times[0], s.times[s.times.length - 1]], set).toEqual([Math.fround(keys[0].time + shift), Math.fround(keys[keys.length - 1].time + shift)]);
          }
          expect(await validate(exported.data), set).toEqual({ errors: 0, warnings: 0, messages: [] });
        }
      });
    }
  }

  it('random adversarial timed tracks: finite keys within the stated tolerances, or a typed refusal', () => {
    const random = mulberry32(0x71e5);
    const modes = ['keys', 'constant-speed'] as const;
    const eases = ['none', 'sine', 'constant-acceleration'] as const;
    for (let n = 0; n < 60; n++) {
      const track: Track = {
        ...trackOf(randomKeys(random).keys, pick(random, COMBINATIONS)),
        timing: { mode: pick(random, modes), ease: pick(random, eases), easeScope: pick(random, ['whole', 'segment'] as const) },
      };
      try {
        const { translation, rotation, report } = withCore(track, (options) => gltfMotion(track, options));
        for (const s of [translation, rotation]) expect([...s.input, ...s.output].every(Number.isFinite), `track ${n}`).toBe(true);
        expect(report.position.maxError, `track ${n}`).toBeLessThanOrEqual(report.position.tolerance);
        expect(report.orientation.maxError, `track ${n}`).toBeLessThanOrEqual(report.orientation.kind === 'exact' ? 0 : EULER_TOLERANCE_DEGREES);
      } catch (error) {
        expect(error, `track ${n}`).toBeInstanceOf(GltfExportError);
      }
    }
  });

  it('read back through the importer, the resampled keys are the shown motion within the tolerance', async () => {
    const track: Track = { keys: KEY_SETS.bends, position: 'hermite', orientation: 'slerp', timing: TIMINGS[0] };
    // From the TS reference's poses (no core given): the same motion.
    const exported = await exportGltf(model, track, 'glb');
    const imported = importMotion(readGlb(exported.data as Uint8Array));
    expect(imported.track).toMatchObject({ position: 'linear', orientation: 'slerp' });
    const back = new ReferenceTrack(imported.track);
    const p = v3();
    const q = v4();
    const gaps = worstGaps(new ReferenceTrack(track), (t) => ({ position: [...back.positionAt(p, t)], rotation: [...back.rotationAt(q, t)] }), checkTimes(new ReferenceTrack(track)));
    expect(gaps.position).toBeLessThan(exported.report.position.tolerance + 2e-5);
    expect(gaps.angle).toBeLessThan(EULER_TOLERANCE_DEGREES + 1e-3);
  });

  it('a constant-speed path of straight lines is LINEAR at the times it passes its keys, with nothing to add', () => {
    const track: Track = { keys: KEY_SETS.bends, position: 'linear', orientation: 'none', timing: TIMINGS[0] };
    const motion = gltfMotion(track);
    const passing = new ReferenceTrack(track).warp!.keyPassingTimes();
    expect([...motion.translation.input]).toEqual(passing.map((t) => Math.fround(t)));
    expect([...motion.rotation.input]).toEqual(passing.map((t) => Math.fround(t)));
    expect(motion.report.position).toMatchObject({ kind: 'resampled', insertedKeys: 0 });
    expect(motion.report.position.maxError).toBeLessThan(1e-9);
  });

  it('the keys\' own timing (left out, or keys with no ease) is exported exactly, as before', () => {
    for (const methods of METHODS) {
      const plain: Track = { keys: KEY_SETS.bends, ...methods };
      for (const timing of [{ mode: 'keys', ease: 'none', easeScope: 'whole' }, { mode: 'keys', ease: 'none', easeScope: 'segment' }] as Timing[]) {
        expect(gltfMotion({ ...plain, timing })).toEqual(gltfMotion(plain));
      }
      const { report } = gltfMotion(plain);
      expect(report.position).toMatchObject({ kind: 'exact', interpolation: methods.position === 'linear' ? 'LINEAR' : 'CUBICSPLINE', insertedKeys: 0, maxError: 0 });
      expect(report.timing).toBeNull();
    }
  });

  it('refuses, with a message, a motion the cap on keys cannot hold within the tolerance', () => {
    const track: Track = { keys: KEY_SETS.bends, position: 'hermite', orientation: 'slerp', timing: TIMINGS[1] };
    expect(() => gltfMotion(track, { maxKeys: 12 })).toThrow(GltfExportError);
    try {
      gltfMotion(track, { maxKeys: 12 });
    } catch (error) {
      const refusal = error as GltfExportError;
      expect(refusal.reason).toBe('tooManyPositionKeys');
      for (const language of ['ja', 'en'] as const) {
        const text = translate(language, `export.${refusal.reason}`, refusal.params);
        expect(text).not.toMatch(/[{}]/);
        expect(text).toContain('12');
      }
    }
    expect(gltfMotion(track).report.position.keys).toBeGreaterThan(12);
    // The orientation's own cap: a squad needs more keys than its keys' times.
    expect(() => gltfMotion({ ...track, position: 'linear', orientation: 'squad', timing: undefined }, { maxKeys: 5 })).toThrow(expect.objectContaining({ reason: 'tooManyOrientationKeys' }));
  });

  it('the dialog says in words what was resampled and why, with the figures', () => {
    const track: Track = { keys: KEY_SETS.bends, position: 'hermite', orientation: 'slerp', timing: TIMINGS[2] };
    const { report } = withCore(track, (options) => gltfMotion(track, options));
    const localizer = { t: (id: Parameters<typeof translate>[1], params?: Parameters<typeof translate>[2]) => translate('en', id, params) };
    const lines = exportReportLines(localizer as never, report);
    expect(lines[0]).toMatch(new RegExp(`^Position \\(Hermite · Catmull-Rom\\): resampled \\(timing: Constant speed · Constant acceleration · Per segment\\) — LINEAR, ${report.position.keys} keys \\(${report.position.insertedKeys} added\\), largest distance [0-9.e-]+ \\(tolerance [0-9.e-]+, 1/10,000 of the path’s size\\)$`));
    expect(lines[1]).toMatch(/^Orientation \(Quaternion slerp\): resampled \(timing: Constant speed · Constant acceleration · Per segment\) — LINEAR, \d+ keys \(\d+ added\), largest angle error 0\.0\d\d°$/);
    const ja = exportReportLines({ t: (id: Parameters<typeof translate>[1], params?: Parameters<typeof translate>[2]) => translate('ja', id, params) } as never, report);
    expect(ja[0]).toContain('タイミング');
    expect(ja.join('')).not.toMatch(/[{}]/);
  });
});

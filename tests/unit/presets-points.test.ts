// The built-in examples: each is a valid document, and the one point it is there to show holds numerically
// (poses and derivatives from the WASM core).
import { describe, expect, it } from 'vitest';
import { loadCore, type CompiledTrack, type Track } from '../../web/core/index';
import { ContinuityScratch, positionContinuityAt } from '../../web/core/continuity';
import { parseDocument } from '../../web/state/persistence/documentSchema';
import { formatVersionOf } from '../../web/state/persistence/savedDocument';
import { PRESET_IDS } from '../../web/state/presetIds';
import { NEGATED_KEY, negated, PRESETS, presetById } from '../../web/state/presets';
import { quatToEuler } from '../../web/core/eulerAngles';

const core = await loadCore({ variant: 'scalar' });
const deg = 180 / Math.PI;

/** The track compiled with other methods. */
function compiled(track: Track, patch: Partial<Track> = {}): CompiledTrack {
  return core.compile({ ...track, ...patch });
}

/** The angle (degrees) of the turn between two poses' rotations: trace(Rᵀ_a R_b) = 1 + 2 cos angle. */
function rotationAngleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let trace = 0;
  for (let i = 0; i < 3; i++) for (let k = 0; k < 3; k++) trace += a[i * 4 + k] * b[i * 4 + k];
  return Math.acos(Math.min(1, Math.max(-1, (trace - 1) / 2))) * deg;
}

const pose = (track: CompiledTrack, time: number) => track.sample(time, new Float64Array(16));
const distance = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('the presets', () => {
  it('are built in the menus\' order, one for each id the start knows (presetIds.ts)', () => {
    expect(PRESETS.map((p) => p.id)).toEqual([...PRESET_IDS]);
  });

  it.each(PRESETS.map((p) => ({ id: p.id, preset: p })))('$id is a valid document the core accepts', ({ preset }) => {
    // As the app writes it: the oldest format version that holds it (the TCB and clamped examples need 2).
    const parsed = parseDocument({ v: formatVersionOf(preset.document.track), ...structuredClone(preset.document) });
    expect(parsed.ok).toBe(true);
    if (!parsed.ok) return;
    expect(parsed.notes).toEqual([]); // every rotation is already unit length
    expect(parsed.document.track).toEqual(preset.document.track);
    compiled(preset.document.track).dispose();
  });

  it('bspline-loop: the B-spline misses every corner key by more than 1 unit; the interpolating one hits them', () => {
    const { track } = presetById('bspline-loop').document;
    const spline = compiled(track);
    const samples = 2000;
    const path = spline.sampleCurve(spline.startTime, spline.endTime, samples, new Float64Array(3 * samples));
    for (const k of track.keys.slice(1, -1)) {
      let nearest = Infinity;
      for (let i = 0; i < samples; i++) nearest = Math.min(nearest, distance(path.subarray(3 * i), k.position));
      expect(nearest).toBeGreaterThan(1);
    }
    const interpolating = compiled(track, { position: 'bspline-interpolating' });
    for (const k of track.keys) expect(distance(pose(interpolating, k.time).subarray(12), k.position)).toBeLessThan(1e-9);
    spline.dispose();
    interpolating.dispose();
  });

  it('bezier-joints: the velocity is continuous at the collinear joint (key 4) and jumps by more than 45° at the corner joint (key 7)', () => {
    const { track } = presetById('bezier-joints').document;
    const bezier = compiled(track);
    const scratch = new ContinuityScratch();
    expect(['C1', 'C2']).toContain(positionContinuityAt(bezier, track.keys[3].time, scratch));
    expect(positionContinuityAt(bezier, track.keys[6].time, scratch)).toBe('C0');
    const { left, right } = scratch; // from the corner joint, the last one classified
    const cos = (left[0] * right[0] + left[1] * right[1] + left[2] * right[2]) / (Math.hypot(left[0], left[1], left[2]) * Math.hypot(right[0], right[1], right[2]));
    expect(Math.acos(cos) * deg).toBeGreaterThan(45);
    bezier.dispose();
  });

  it('euler-long-way: halfway through the turn past 180° (t = 2.5 s) Euler faces more than 90° away from slerp, after turning 290° against slerp\'s 70°', () => {
    const { track } = presetById('euler-long-way').document;
    const euler = compiled(track);
    const slerp = compiled(track, { orientation: 'slerp' });
    expect(rotationAngleBetween(pose(euler, 2.5), pose(slerp, 2.5))).toBeGreaterThan(90);
    // The angle turned over the segment: ∫|ω| dt from the core's angular velocity.
    const turned = (t: CompiledTrack) => {
      const out = new Float64Array(9);
      let sum = 0;
      for (let i = 0; i < 1000; i++) sum += Math.hypot(...t.sampleMotion(2 + (i + 0.5) / 1000, 'right', out).subarray(6)) / 1000;
      return sum * deg;
    };
    expect(turned(euler)).toBeCloseTo(290, 2); // the keys are stored to 6 digits: a few 1e-4 degrees off
    expect(turned(slerp)).toBeCloseTo(70, 2);
    euler.dispose();
    slerp.dispose();
  });

  it('gimbal-lock: key 3 is at pitch 90° (the YXZ middle angle), and at t = 3.5 s Euler faces more than 150° away from slerp', () => {
    const { track } = presetById('gimbal-lock').document;
    expect(quatToEuler([0, 0, 0], track.keys[2].rotation, 'YXZ')[0] * deg).toBeCloseTo(-90, 6);
    const euler = compiled(track);
    const slerp = compiled(track, { orientation: 'slerp' });
    expect(rotationAngleBetween(pose(euler, 3.5), pose(slerp, 3.5))).toBeGreaterThan(150);
    // Before the vertical both agree: the lock bites only past it.
    expect(rotationAngleBetween(pose(euler, 2.5), pose(slerp, 2.5))).toBeLessThan(1e-6);
    euler.dispose();
    slerp.dispose();
  });

  it('negated-quaternion: key 3 stores −q, and slerp (and Euler) move exactly as with +q', () => {
    const { track } = presetById('negated-quaternion').document;
    expect(track.keys[NEGATED_KEY].rotation[3]).toBeLessThan(0);
    const flipped: Track = { ...track, keys: track.keys.map((k, i) => (i === NEGATED_KEY ? { ...k, rotation: negated(k.rotation) } : k)) };
    for (const orientation of ['slerp', 'euler'] as const) {
      const stored = compiled(track, { orientation });
      const positive = compiled(flipped, { orientation });
      for (let t = 0.5; t <= 4.5; t += 0.01) {
        const a = pose(stored, t);
        const b = pose(positive, t);
        for (let k = 0; k < 16; k++) expect(Math.abs(a[k] - b[k])).toBeLessThan(1e-12);
      }
      stored.dispose();
      positive.dispose();
    }
  });
});

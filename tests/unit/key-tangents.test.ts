// The numbers the explainer shows beside the TCB and clamped formulas (web/ui/teaching/keyTangents.ts): put into
// the formula as shown, they give the core's tangents (its velocity leaving and arriving at each key).
import { describe, expect, it } from 'vitest';
import { loadCore } from '../../web/core/index';
import { ReferenceTrack } from '../../web/core/ReferenceTrack';
import type { Key, Track, Vec3 } from '../../web/core/types';
import { presetById } from '../../web/state/presets';
import { keyTangents } from '../../web/ui/teaching/keyTangents';

const core = await loadCore({ variant: 'scalar' });

/** The core's velocity at key `i`: arriving (the left limit) or leaving (the right one). */
function coreVelocity(track: Track, i: number, side: 'left' | 'right'): number[] {
  const compiled = core.compile(track);
  const motion = compiled.sampleMotion(track.keys[i].time, side, new Float64Array(9));
  compiled.dispose();
  return Array.from(motion.subarray(0, 3));
}

const minus = (a: Vec3, b: Vec3) => [0, 1, 2].map((c) => a[c] - b[c]);
const closeTo = (actual: readonly number[], expected: readonly number[]) => actual.forEach((v, c) => expect(v).toBeCloseTo(expected[c], 10));

/** Uneven times and a different T, C, B on each key. */
function unevenTcb(): Track {
  const keys: Key[] = [
    { time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1], tcb: [0.3, 0, 0] },
    { time: 0.7, position: [1, 2, -1], rotation: [0, 0, 0, 1], tcb: [0.5, -0.4, 0.2] },
    { time: 2, position: [3, 1, 0.5], rotation: [0, 0, 0, 1], tcb: [-0.6, 0.7, -0.3] },
    { time: 2.4, position: [4, -1, 2], rotation: [0, 0, 0, 1], tcb: [0, 0, 0.9] },
    { time: 4, position: [6, 0, 1], rotation: [0, 0, 0, 1] },
  ];
  return { keys, position: 'hermite', orientation: 'slerp', tangents: 'tcb', eulerOrder: 'XYZ' };
}

describe('the TCB numbers', () => {
  it.each([{ name: 'the tension example', track: presetById('tcb-tension').document.track }, { name: 'uneven times', track: unevenTcb() }])('$name: k in the formula gives the core\'s tangents at every inner key', ({ track }) => {
    const reference = new ReferenceTrack(track);
    for (let i = 1; i < track.keys.length - 1; i++) {
      const n = keyTangents(reference, i);
      const [T, C, B] = n.tcb;
      expect(n.k).toBeCloseTo((1 - T) / (track.keys[i + 1].time - track.keys[i - 1].time), 14);
      const before = minus(track.keys[i].position, track.keys[i - 1].position);
      const after = minus(track.keys[i + 1].position, track.keys[i].position);
      const k = n.k!;
      const leaving = [0, 1, 2].map((c) => k * ((1 + C) * (1 + B) * before[c] + (1 - C) * (1 - B) * after[c]));
      const arriving = [0, 1, 2].map((c) => k * ((1 - C) * (1 + B) * before[c] + (1 + C) * (1 - B) * after[c]));
      closeTo(leaving, coreVelocity(track, i, 'right'));
      closeTo(arriving, coreVelocity(track, i, 'left'));
      closeTo(n.leaving, leaving);
      closeTo(n.arriving, arriving);
    }
  });

  it('the end keys: (1 − T) times their segment\'s slope, and no k', () => {
    const track = unevenTcb();
    const reference = new ReferenceTrack(track);
    const first = keyTangents(reference, 0);
    expect(first.k).toBeNull();
    const slope = minus(track.keys[1].position, track.keys[0].position).map((v) => ((1 - first.tcb[0]) * v) / 0.7);
    closeTo(first.leaving, slope);
    closeTo(coreVelocity(track, 0, 'right'), slope);
    const last = keyTangents(reference, 4);
    expect(last.tcb).toEqual([0, 0, 0]);
    closeTo(coreVelocity(track, 4, 'left'), minus(track.keys[4].position, track.keys[3].position).map((v) => v / 1.6));
  });
});

describe('the clamped numbers', () => {
  it('the overshoot example: per coordinate, 0 at a peak or dip, else Catmull-Rom within 3 × the smaller slope; the core\'s tangents', () => {
    const { track } = presetById('clamped-overshoot').document;
    const reference = new ReferenceTrack(track);
    const keys = track.keys;
    let flat = 0;
    for (let i = 1; i < keys.length - 1; i++) {
      const n = keyTangents(reference, i);
      const slope = (a: number, b: number, c: number) => (keys[b].position[c] - keys[a].position[c]) / (keys[b].time - keys[a].time);
      const expected = [0, 1, 2].map((c) => {
        const [d0, d1] = [slope(i - 1, i, c), slope(i, i + 1, c)];
        if (!(d0 * d1 > 0)) return 0;
        const limit = 3 * Math.min(Math.abs(d0), Math.abs(d1));
        return Math.sign(n.catmullRom[c]) * Math.min(Math.abs(n.catmullRom[c]), limit);
      });
      closeTo(n.leaving, expected);
      closeTo(coreVelocity(track, i, 'right'), expected);
      if (expected[1] === 0 && n.catmullRom[1] !== 0) flat++;
    }
    // Key 2 (the peak) and key 4 (the end of the descent) are flat in y, where Catmull-Rom is not.
    expect(flat).toBe(2);
  });
});

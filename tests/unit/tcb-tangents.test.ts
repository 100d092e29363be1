// Kochanek–Bartels ('tcb') tangents: all zero is Catmull-Rom, the paper's formulas with its scaling for
// uneven key times, different tangents arriving and leaving, and the values' refusals.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { vec3 } from 'gl-matrix';
import { v3 } from '../../web/core/float64';
import { ReferenceTrack } from '../../web/core/ReferenceTrack';
import { TrackError, TrackErrorCode } from '../../web/core/TrackError';
import type { Key, Track, Vec3 } from '../../web/core/types';
import { keysArb, tcbArb } from '../support/arbitraries';
import { maxDiff } from '../support/poseMath';
import { allSamplers } from '../support/allSamplers';
import { loadBothCores } from '../support/core';

const samplers = await allSamplers();
const cores = await loadBothCores();
const hermite = (keys: Key[], tangents: Track['tangents']): Track => ({ keys, position: 'hermite', orientation: 'slerp', tangents });
const withTcb = (keys: Key[], values: Vec3[]): Key[] => keys.map((k, i) => ({ ...k, tcb: values[i % values.length] }));

describe.each(samplers)('$name', (sampler) => {
  it('with tension, continuity and bias all 0 (or absent) is Catmull-Rom', () => {
    fc.assert(fc.property(keysArb(1, 12), fc.boolean(), (keys, explicit) => {
      const tcbKeys = explicit ? withTcb(keys, [[0, 0, 0]]) : keys;
      const a = sampler.prepare(hermite(tcbKeys, 'tcb'));
      const b = sampler.prepare(hermite(keys, 'catmull-rom'));
      const t0 = keys[0].time;
      const span = keys[keys.length - 1].time - t0;
      for (let j = 0; j <= 50; j++) {
        const time = t0 + (span * j) / 50;
        expect(maxDiff(a(time, new Float64Array(16)), b(time, new Float64Array(16)))).toBeLessThan(1e-12 * 20);
      }
    }), { numRuns: 150 });
  });
});

describe('tcb tangents (reference)', () => {
  it('are the paper\'s: per unit s (1−t)(1±c)(1±b)/2 blends of the chords, scaled by 2Δt/(Δt₋ + Δt₊) for uneven times', () => {
    fc.assert(fc.property(keysArb(3, 10), fc.array(tcbArb, { minLength: 1, maxLength: 10 }), (plain, values) => {
      const keys = withTcb(plain, values);
      const ref = new ReferenceTrack(hermite(keys, 'tcb'));
      for (let i = 1; i + 1 < keys.length; i++) {
        const [t, c, b] = keys[i].tcb!;
        const before = vec3.sub(v3(), keys[i].position, keys[i - 1].position);
        const after = vec3.sub(v3(), keys[i + 1].position, keys[i].position);
        const hPrev = keys[i].time - keys[i - 1].time;
        const hNext = keys[i + 1].time - keys[i].time;
        const source = vec3.scaleAndAdd(v3(), vec3.scale(v3(), before, ((1 - t) * (1 + c) * (1 + b)) / 2), after, ((1 - t) * (1 - c) * (1 - b)) / 2);
        const destination = vec3.scaleAndAdd(v3(), vec3.scale(v3(), before, ((1 - t) * (1 - c) * (1 + b)) / 2), after, ((1 - t) * (1 + c) * (1 - b)) / 2);
        // The paper's adjusted tangents are per unit s of the segment they belong to.
        const outgoing = vec3.scale(v3(), source, (2 * hNext) / (hPrev + hNext) / hNext);
        const incoming = vec3.scale(v3(), destination, (2 * hPrev) / (hPrev + hNext) / hPrev);
        const scale = 1 + vec3.length(outgoing) + vec3.length(incoming);
        expect(maxDiff(ref.tangents[i], outgoing)).toBeLessThan(1e-11 * scale);
        expect(maxDiff(ref.incomingTangents[i], incoming)).toBeLessThan(1e-11 * scale);
      }
    }), { numRuns: 200 });
  });

  it('continuity ≠ 0 gives a corner: the velocity arriving at the key and leaving it differ, and are the two tangents', () => {
    const keys: Key[] = [
      { time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
      { time: 1, position: [1, 1, 0], rotation: [0, 0, 0, 1], tcb: [0, -0.8, 0] },
      { time: 3, position: [3, 0, 1], rotation: [0, 0, 0, 1] },
    ];
    const ref = new ReferenceTrack(hermite(keys, 'tcb'));
    const left = ref.positionDerivativeAt(v3(), 1, 1, 'left');
    const right = ref.positionDerivativeAt(v3(), 1, 1, 'right');
    expect(maxDiff(left, ref.incomingTangents[1])).toBeLessThan(1e-12);
    expect(maxDiff(right, ref.tangents[1])).toBeLessThan(1e-12);
    expect(maxDiff(left, right)).toBeGreaterThan(0.1);
    // Bias and tension alone keep the motion C1.
    const smooth = new ReferenceTrack(hermite(withTcb(keys, [[0.5, 0, -0.7]]), 'tcb'));
    expect(maxDiff(smooth.positionDerivativeAt(v3(), 1, 1, 'left'), smooth.positionDerivativeAt(v3(), 1, 1, 'right'))).toBeLessThan(1e-12);
  });

  it('tension 1 stops at the key; tension −1 doubles Catmull-Rom\'s speed there', () => {
    const keys: Key[] = [
      { time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
      { time: 1, position: [1, 2, 0], rotation: [0, 0, 0, 1] },
      { time: 2.5, position: [4, 0, 0], rotation: [0, 0, 0, 1] },
    ];
    const tight = new ReferenceTrack(hermite(withTcb(keys, [[1, 0, 0]]), 'tcb'));
    expect(vec3.length(tight.tangents[1])).toBe(0);
    const loose = new ReferenceTrack(hermite(withTcb(keys, [[-1, 0, 0]]), 'tcb'));
    const catmullRom = new ReferenceTrack(hermite(keys, 'catmull-rom'));
    expect(maxDiff(loose.tangents[1], vec3.scale(v3(), catmullRom.tangents[1], 2))).toBeLessThan(1e-12);
  });
});

describe('tcb values outside [−1, 1] or not finite are refused, with the key', () => {
  const base: Key[] = [
    { time: 0, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
    { time: 1, position: [1, 0, 0], rotation: [0, 0, 0, 1] },
  ];
  const cases: [string, unknown, TrackErrorCode][] = [
    ['1.5', [0, 1.5, 0], TrackErrorCode.TcbOutOfRange],
    ['-1.0001', [-1.0001, 0, 0], TrackErrorCode.TcbOutOfRange],
    ['NaN', [0, 0, NaN], TrackErrorCode.NonFiniteTcb],
    ['Infinity', [Infinity, 0, 0], TrackErrorCode.NonFiniteTcb],
    ['two numbers', [0, 0], TrackErrorCode.NonFiniteTcb],
  ];
  it.each(cases)('%s: by the reference and both cores', (_, tcb, code) => {
    const track = hermite([base[0], { ...base[1], tcb: tcb as Vec3 }], 'tcb');
    const expected = expect.objectContaining({ code, key: 1 });
    expect(() => new ReferenceTrack(track)).toThrow(TrackError);
    try { new ReferenceTrack(track); } catch (e) { expect(e).toEqual(expected); }
    for (const core of cores) {
      try {
        core.compile(track);
        throw new Error('accepted');
      } catch (e) {
        expect(e).toEqual(expected);
      }
    }
  });
});

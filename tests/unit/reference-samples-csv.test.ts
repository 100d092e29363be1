// The inspector's CSV of reference samples: t = t₀, t₀ + Δ, … to the last key, mat as the core's pose, p and q.
import { describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/ReferenceTrack';
import { loadCore, type Track } from '../../web/core/index';
import { MAX_SAMPLE_ROWS, referenceSamplesCsv, SAMPLE_COLUMNS, sampleStepProblem } from '../../web/homework/referenceSamplesCsv';

const core = await loadCore({ variant: 'scalar' });
const track: Track = {
  keys: [
    { time: 1, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
    { time: 2, position: [2, 1, 0], rotation: [0, Math.SQRT1_2, 0, Math.SQRT1_2] },
    { time: 3, position: [4, 0, -1], rotation: [0, 1, 0, 0] },
    { time: 4.05, position: [5, 2, 1], rotation: [Math.SQRT1_2, 0, 0, Math.SQRT1_2] },
  ],
  position: 'hermite', orientation: 'slerp', tangents: 'sample-code-axis',
};

describe('referenceSamplesCsv', () => {
  it('has the header t, m0 … m15, px, py, pz, qx, qy, qz, qw and a row every Δ from the first to the last key', () => {
    const lines = referenceSamplesCsv(new ReferenceTrack(track), 0.1).trimEnd().split('\n');
    expect(lines[0]).toBe(['t', ...Array.from({ length: 16 }, (_, k) => `m${k}`), 'px', 'py', 'pz', 'qx', 'qy', 'qz', 'qw'].join(','));
    expect(lines.length - 1).toBe(31); // 1.0, 1.1, …, 4.0 (4.05 is not a step)
    const times = lines.slice(1).map((l) => Number(l.split(',')[0]));
    expect(times[0]).toBe(1);
    expect(times[10]).toBe(2);
    expect(times.at(-1)).toBe(4);
  });

  it('writes what the core computes: mat column-major, p = mat[12..14], q the pose\'s rotation', () => {
    const compiled = core.compile(track);
    const pose = new Float64Array(16);
    const rows = referenceSamplesCsv(new ReferenceTrack(track), 0.25).trimEnd().split('\n').slice(1);
    expect(rows).toHaveLength(13);
    for (const row of rows) {
      const v = row.split(',').map(Number);
      expect(v).toHaveLength(SAMPLE_COLUMNS.length);
      compiled.sample(v[0], pose);
      for (let k = 0; k < 16; k++) expect(Math.abs(v[1 + k] - pose[k])).toBeLessThan(1e-7);
      expect(v.slice(17, 20)).toEqual(v.slice(13, 16));
      const [x, y, z, w] = v.slice(20);
      expect(Math.hypot(x, y, z, w)).toBeCloseTo(1, 7);
      expect(Math.abs(1 - 2 * (y * y + z * z) - pose[0])).toBeLessThan(1e-7);
    }
    compiled.dispose();
  });

  it('ends exactly at the last key when Δ divides the span, and one key gives one row', () => {
    const even: Track = { ...track, keys: track.keys.slice(0, 3) };
    const rows = referenceSamplesCsv(new ReferenceTrack(even), 0.1).trimEnd().split('\n');
    expect(rows.at(-1)!.split(',')[0]).toBe('3');
    expect(rows).toHaveLength(22);
    const one: Track = { ...track, keys: track.keys.slice(0, 1) };
    expect(referenceSamplesCsv(new ReferenceTrack(one), 0.1).trimEnd().split('\n')).toHaveLength(2);
  });

  it('refuses a step that is not a positive number or gives too many rows', () => {
    for (const step of [0, -0.1, Number.NaN, Infinity]) expect(sampleStepProblem(1, 4, step)).toBe('notPositive');
    expect(sampleStepProblem(1, 4, 3 / MAX_SAMPLE_ROWS / 2)).toBe('tooManyRows');
    expect(sampleStepProblem(1, 4, 0.1)).toBeNull();
    expect(() => referenceSamplesCsv(new ReferenceTrack(track), 0)).toThrow(RangeError);
  });
});

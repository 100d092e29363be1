// The inspector's step-by-step UpdateModelMat against the core: its p, q and mat are the core's pose at many times
// for every method pair, and its intermediate values are the lecture's (seg_no, bezier_seg_no, s, the weights).
import { describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/ReferenceTrack';
import { loadCore } from '../../web/core/index';
import { createTrace, traceUpdateModelMat } from '../../web/homework/updateModelMatTrace';
import { COMBINATIONS, randomKeys, sampleTimes, trackOf } from '../support/adversarialTracks';
import { TOLERANCE } from '../support/core';
import { mulberry32 } from './random';

const core = await loadCore({ variant: 'scalar' });
const TRACKS = 40;

describe('traceUpdateModelMat', () => {
  it.each(COMBINATIONS.map((c, index) => ({ ...c, index, label: `${c.position}/${c.tangents ?? '-'} × ${c.orientation}/${c.eulerOrder}` })))(
    'p, q and mat are the core pose: $label',
    (combination) => {
      const random = mulberry32(0x7ace + 104729 * combination.index);
      const trace = createTrace();
      const pose = new Float64Array(16);
      const fromQ = new Float64Array(16);
      for (let n = 0; n < TRACKS; n++) {
        const { keys, scale } = randomKeys(random);
        const track = trackOf(keys, combination);
        const reference = new ReferenceTrack(track);
        const compiled = core.compile(track);
        const q = new Float64Array(4);
        // Misfits are collected and checked once a track: an expect per number would cost most of the run.
        const misfits: string[] = [];
        const misfit = (ok: boolean, what: () => string) => { if (!ok && misfits.length < 8) misfits.push(what()); };
        for (const time of sampleTimes(random, keys)) {
          traceUpdateModelMat(trace, reference, time);
          compiled.sample(time, pose);
          const where = () => `track ${n} (${keys.length} keys) at t=${time}`;
          for (let k = 0; k < 16; k++) misfit(Math.abs(trace.mat[k] - pose[k]) / scale <= TOLERANCE, () => `${where()} mat[${k}] ${trace.mat[k]} vs ${pose[k]}`);
          for (let c = 0; c < 3; c++) misfit(trace.p[c] === trace.mat[12 + c], () => `${where()} p[${c}] is not mat[${12 + c}]`);
          // q is the reference's own quaternion (same sign), and mat is q's rotation.
          reference.rotationAt(q, time);
          for (let c = 0; c < 4; c++) misfit(Math.abs(trace.q[c] - q[c]) <= 1e-12, () => `${where()} q[${c}] ${trace.q[c]} vs ${q[c]}`);
          quatMatrix(fromQ, trace.q);
          for (let k = 0; k < 12; k++) misfit(Math.abs(trace.mat[k] - fromQ[k]) <= 1e-12, () => `${where()} mat[${k}] is not q's rotation`);
        }
        expect(misfits).toEqual([]);
        compiled.dispose();
      }
    },
  );

  it('finds seg_no as the sample program does: keyframes[seg_no].time <= time < keyframes[seg_no + 1].time', () => {
    const reference = new ReferenceTrack(track(7, 'linear', 'slerp'));
    const trace = createTrace();
    for (let time = 1; time < 7; time += 0.25) {
      traceUpdateModelMat(trace, reference, time);
      expect(trace.segNo).toBe(Math.floor(time) - 1);
      expect(trace.s).toBeCloseTo(time - Math.floor(time), 12);
      expect([...trace.pointIndex.subarray(0, 2)]).toEqual([trace.segNo, trace.segNo + 1]);
      expect(trace.clamped).toBeNull();
    }
    expect(traceUpdateModelMat(trace, reference, 0).clamped).toBe('before');
    expect(trace.segNo).toBe(0);
    expect(traceUpdateModelMat(trace, reference, 9).clamped).toBe('after');
    expect([trace.segNo, trace.s]).toEqual([5, 1]);
  });

  it('Bézier: bezier_seg_no = floor(seg_no / 3), s over the group of three keys, the four control points', () => {
    const reference = new ReferenceTrack(track(8, 'bezier', 'slerp'));
    const trace = createTrace();
    traceUpdateModelMat(trace, reference, 5.5); // seg_no 4: group 1, keys 3–6
    expect([trace.segNo, trace.bezierSegNo, trace.pointCount]).toEqual([4, 1, 4]);
    expect([...trace.pointIndex]).toEqual([3, 4, 5, 6]);
    expect(trace.bezierS).toBeCloseTo((5.5 - 4) / (7 - 4), 12);
    const u = trace.bezierS;
    expect([...trace.weights]).toEqual([(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u * u * (1 - u), u ** 3].map((w) => expect.closeTo(w, 12)));
    traceUpdateModelMat(trace, reference, 7.5); // the short last group: keys 6–7, a line
    expect([trace.bezierSegNo, trace.pointCount]).toEqual([2, 2]);
  });

  it('B-spline: segment i weighs the control points i−1 … i+2 (the phantom ends numbered −1 and n)', () => {
    const reference = new ReferenceTrack(track(4, 'bspline', 'none'));
    const trace = createTrace();
    expect([...traceUpdateModelMat(trace, reference, 1.5).pointIndex]).toEqual([-1, 0, 1, 2]);
    expect([...traceUpdateModelMat(trace, reference, 3.5).pointIndex]).toEqual([1, 2, 3, 4]);
    const sum = trace.weights.reduce((a, b) => a + b, 0);
    expect(sum).toBeCloseTo(1, 12);
  });

  it('Hermite: p₀, p₁ and the tangents as the formula uses them, with H₀, H₁, h₀, h₁', () => {
    const reference = new ReferenceTrack({ ...track(4, 'hermite', 'slerp'), tangents: 'sample-code-axis' });
    const trace = traceUpdateModelMat(createTrace(), reference, 2.5);
    expect(trace.pointCount).toBe(4);
    expect(trace.tangentScale).toBe(1);
    // The sample code's v₀ = −(column 2 of key 1's rotation): unit length.
    expect(Math.hypot(...trace.points.subarray(6, 9))).toBeCloseTo(1, 12);
    expect([...trace.weights]).toEqual([0.5, 0.5, 0.125, -0.125]);
  });

  it('slerp: q₀·q₁, the shorter arc, θ and the weights sin((1−s)θ)/sin θ, sin(sθ)/sin θ', () => {
    const keys = track(2, 'linear', 'slerp').keys;
    keys[1].rotation = [0, -Math.SQRT1_2, 0, -Math.SQRT1_2]; // 90° about y, stored with w < 0
    const trace = traceUpdateModelMat(createTrace(), new ReferenceTrack({ keys, position: 'linear', orientation: 'slerp' }), 1.25);
    expect(trace.dot).toBeCloseTo(-Math.SQRT1_2, 12);
    expect([...trace.q1Used]).toEqual([0, Math.SQRT1_2, 0, Math.SQRT1_2].map((c) => expect.closeTo(c, 12)));
    expect(trace.theta).toBeCloseTo(Math.PI / 4, 12);
    expect(trace.w0).toBeCloseTo(Math.sin(0.75 * Math.PI / 4) / Math.sin(Math.PI / 4), 12);
    expect(trace.w1).toBeCloseTo(Math.sin(0.25 * Math.PI / 4) / Math.sin(Math.PI / 4), 12);
    expect(2 * Math.acos(trace.q[3]) * 180 / Math.PI).toBeCloseTo(22.5, 9);
  });
});

/** `count` keys at t = 1, 2, …, a zig-zag in x and z, all facing +Z. */
function track(count: number, position: 'linear' | 'hermite' | 'bezier' | 'bspline', orientation: 'none' | 'slerp') {
  const keys = Array.from({ length: count }, (_, i) => ({ time: i + 1, position: [i, 0, i % 2] as [number, number, number], rotation: [0, 0, 0, 1] as [number, number, number, number] }));
  return { keys, position, orientation };
}

function quatMatrix(out: Float64Array, q: Float64Array): Float64Array {
  const [x, y, z, w] = q;
  out.set([1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0, 2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0, 2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0]);
  return out;
}

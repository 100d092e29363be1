// The diagnosis of a student's output: the outputs of a deliberately wrong UpdateModelMat (tests/support/studentProgram.ts,
// written apart from the app's reference and catalogue) are named by their mistake's code, correct float outputs are
// 'match' for every method, and a wrong matrix layout with one method mistake is found as the pair.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  EULER_ORDERS, LECTURE_ORIENTATION_METHODS as ORIENTATION_METHODS, LECTURE_TANGENT_MODES as TANGENT_MODES, POSITION_METHODS,
  type EulerOrder, type Key, type LectureOrientationMethod as OrientationMethod, type PositionMethod, type Quat, type LectureTangentMode as TangentMode, type Track, type Vec3,
} from '../../web/core/types';
import { diagnoseHomework } from '../../web/homework/diagnoseHomework';
import type { DiagnosisCode, HomeworkReport } from '../../web/homework/homeworkTypes';
import { MAX_OUTPUT_LINES } from '../../web/homework/homeworkTypes';
import { parseHomeworkOutput } from '../../web/homework/outputParser';
import { isStringId, translate } from '../../web/ui/strings';
import { quatArb, vec3Arb } from '../support/arbitraries';
import { studentOutput, studentOutputAt, type StudentProgram } from '../support/studentProgram';

const DEG = Math.PI / 180;
function axisAngle(axis: Vec3, degrees: number): Quat {
  const n = Math.hypot(...axis);
  const s = Math.sin((degrees * DEG) / 2) / n;
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos((degrees * DEG) / 2)];
}
const negated = (q: Quat): Quat => [-q[0], -q[1], -q[2], -q[3]];

const POSITIONS: Vec3[] = [[0, 0, 0], [2, 1, 0.5], [4, 0.2, -1], [5, 2, 1.5], [3, 3.5, 2], [1, 2, -0.5], [-1, 0.5, 0.5], [-2, -1, 1]];
/** Turns about tilted axes (every Euler order differs), the fourth stored as −q (the same orientation, a dot product < 0). */
const ROTATIONS: Quat[] = [
  axisAngle([0, 1, 0], 0),
  axisAngle([0.3, 1, 0.2], 50),
  axisAngle([1, 0.5, -0.3], 70),
  negated(axisAngle([0.2, -0.4, 1], 60)),
  axisAngle([-0.5, 1, 0.4], 100),
  axisAngle([0.7, 0.2, 1], -40),
  axisAngle([1, 1, 0], 30),
  axisAngle([0, 0.3, 1], 80),
];

function keysAt(times: readonly number[]): Key[] {
  return times.map((time, i) => ({ time, position: POSITIONS[i], rotation: ROTATIONS[i] }));
}

/** The lecture's setup: six keys at t = 1 … 6 (two Bézier groups, the second of degree 2). */
const LECTURE = keysAt([1, 2, 3, 4, 5, 6]);
/** Eight keys at uneven times (the last Bézier group of degree 1). */
const UNEVEN = keysAt([0.5, 1.2, 2.0, 3.5, 4.1, 5.0, 6.2, 6.9]);
const KEY_SETS: [string, Key[]][] = [['lecture keys', LECTURE], ['uneven keys', UNEVEN]];

interface Methods { position: PositionMethod; orientation: OrientationMethod; tangents?: TangentMode; eulerOrder?: EulerOrder }

function diagnose(keys: Key[], doc: Methods, program: StudentProgram): HomeworkReport {
  const track: Track = { keys, ...doc };
  return diagnoseHomework(track, parseHomeworkOutput(studentOutput(keys, program)));
}

/** The student's program: the document's methods with the given changes. */
const asDoc = (doc: Methods, changes: Partial<StudentProgram> = {}): StudentProgram => ({ ...doc, ...changes });

const unit = (q: Quat): Quat => { const n = Math.hypot(...q); return [q[0] / n, q[1] / n, q[2] / n, q[3] / n]; };
const dot = (a: Quat, b: Quat): number => unit(a).reduce((sum, c, k) => sum + c * unit(b)[k], 0);
/** Not half a turn apart (no arc is the shorter) nor q and −q (whose long arc is a full turn in no one plane). */
const clearTurns = (keys: Key[]): boolean => keys.every((k, i) => i === 0 || (Math.abs(dot(k.rotation, keys[i - 1].rotation)) > 0.05 && dot(k.rotation, keys[i - 1].rotation) > -0.999));
/** Whether a rotation is near gimbal lock in some Euler order (an off-diagonal entry, some order's middle sine, near ±1). */
function nearGimbal(rotation: Quat): boolean {
  const [x, y, z, w] = unit(rotation);
  return [x * y - w * z, x * y + w * z, x * z + w * y, x * z - w * y, y * z - w * x, y * z + w * x].some((h) => Math.abs(2 * h) > 0.99);
}

/**
 * Random keys at uneven times with clear turns between them, and no key near gimbal lock (where three.js's Euler
 * angles take a branch of their own that a student's formula does not).
 */
const randomKeysArb = fc.array(fc.record({ gap: fc.double({ min: 0.2, max: 3, noNaN: true }), position: vec3Arb, rotation: quatArb }), { minLength: 2, maxLength: 9 })
  .map((parts) => { let time = 0.5; return parts.map(({ gap, position, rotation }) => ({ time: (time += gap), position, rotation })); })
  .filter((keys) => clearTurns(keys) && !keys.some((k) => nearGimbal(k.rotation)));

describe('a correct float32 output is match', () => {
  const docs: Methods[] = [];
  for (const position of POSITION_METHODS) {
    for (const orientation of ORIENTATION_METHODS) {
      const modes = position === 'hermite' ? TANGENT_MODES : [undefined];
      for (const tangents of modes) docs.push({ position, orientation, ...(tangents ? { tangents } : {}) });
    }
  }
  for (const eulerOrder of EULER_ORDERS) docs.push({ position: 'linear', orientation: 'euler', eulerOrder });
  for (const [name, keys] of KEY_SETS) {
    it(`for every method pair and tangent mode, ${name}`, () => {
      for (const doc of docs) {
        const report = diagnose(keys, doc, asDoc(doc));
        expect(report.diagnosis, JSON.stringify(doc)).toEqual(['match']);
        expect(report.firstDeviationTime).toBeNull();
        expect(report.wrongSegments).toEqual([]);
        expect(report.maxPositionError).toBeLessThan(1e-5);
        expect(report.maxAngleErrorDeg).toBeLessThan(1e-3);
      }
    });
  }

  it('on random keys at uneven times, for every position method with slerp or none', () => {
    const docArb = fc.record({
      position: fc.constantFrom(...POSITION_METHODS),
      orientation: fc.constantFrom<OrientationMethod>('none', 'slerp'),
      tangents: fc.constantFrom(...TANGENT_MODES),
    });
    fc.assert(fc.property(randomKeysArb, docArb, (keys, doc) => {
      expect(diagnose(keys, doc, asDoc(doc)).diagnosis).toEqual(['match']);
    }), { numRuns: 40 });
  });

  it('a single key, and two keys', () => {
    for (const keys of [LECTURE.slice(0, 1), LECTURE.slice(0, 2)]) {
      const doc: Methods = { position: 'bspline', orientation: 'slerp' };
      expect(diagnose(keys, doc, asDoc(doc)).diagnosis).toEqual(['match']);
    }
  });
});

/** One mistake: the document's methods, what the student's program does instead, the expected code. */
interface Case { doc: Methods; student: Partial<StudentProgram>; code: DiagnosisCode }

const HERMITE: Methods = { position: 'hermite', orientation: 'slerp', tangents: 'catmull-rom' };
const BEZIER: Methods = { position: 'bezier', orientation: 'slerp' };
const BSPLINE: Methods = { position: 'bspline', orientation: 'slerp' };
const INTERPOLATING: Methods = { position: 'bspline-interpolating', orientation: 'slerp' };
const EULER: Methods = { position: 'hermite', orientation: 'euler', eulerOrder: 'XYZ' };

const CASES: Case[] = [
  { doc: HERMITE, student: { layout: 'row-major' }, code: 'matrix-transposed' },
  { doc: BEZIER, student: { layout: 'rotation-transposed' }, code: 'rotation-inverted' },
  { doc: BEZIER, student: { bezierBasis: 'slides' }, code: 'bezier-slides-basis' },
  { doc: BEZIER, student: { bezierTime: 'segment' }, code: 'bezier-segment-time' },
  ...[BSPLINE, INTERPOLATING].flatMap((doc): Case[] => [
    { doc, student: { bsplineBasis: 'slides' }, code: 'bspline-slides-basis' },
    { doc, student: { bsplineIndex: 'shifted' }, code: 'bspline-index-shift' },
    { doc, student: { bsplineEnds: 'clamped' }, code: 'bspline-clamped-ends' },
  ]),
  ...TANGENT_MODES.filter((m) => m !== 'catmull-rom').map((tangents): Case => ({ doc: HERMITE, student: { tangents }, code: `hermite-tangents:${tangents}` })),
  { doc: { ...HERMITE, tangents: 'sample-code-axis' }, student: { tangents: 'catmull-rom' }, code: 'hermite-tangents:catmull-rom' },
  { doc: HERMITE, student: { slerp: 'long-arc' }, code: 'slerp-long-arc' },
  { doc: HERMITE, student: { slerp: 'nlerp' }, code: 'slerp-nlerp' },
  ...EULER_ORDERS.filter((o) => o !== 'XYZ').map((eulerOrder): Case => ({ doc: EULER, student: { eulerOrder }, code: `euler-order:${eulerOrder}` })),
  { doc: { ...EULER, eulerOrder: 'ZYX' }, student: { eulerOrder: 'XYZ' }, code: 'euler-order:XYZ' },
  ...POSITION_METHODS.map((position): Case => ({
    doc: position === 'hermite' ? { ...BEZIER, tangents: 'next-difference' } : { ...HERMITE, tangents: 'next-difference' },
    student: { position, tangents: 'next-difference' },
    code: `position-method:${position}`,
  })),
  ...ORIENTATION_METHODS.map((orientation): Case => ({
    doc: orientation === 'slerp' ? EULER : HERMITE,
    student: { orientation },
    code: `orientation-method:${orientation}`,
  })),
];

describe('each mistake is named by its code, first, and not as match', () => {
  for (const { doc, student, code } of CASES) {
    for (const [name, keys] of KEY_SETS) {
      it(`${code} (${name})`, () => {
        const report = diagnose(keys, doc, asDoc(doc, student));
        expect(report.diagnosis[0]).toBe(code);
        expect(report.explanations[0].codes).toEqual([code]);
        // The keys make every code's output differ: nothing else fits.
        expect(report.explanations.map((e) => e.codes)).toEqual([[code]]);
        expect(report.diagnosis).not.toContain('match');
        expect(report.firstDeviationTime).not.toBeNull();
        expect(report.wrongSegments.length).toBeGreaterThan(0);
      });
    }
  }

  it('on random keys, each mistake is among the explanations, or the keys cannot show it (match)', () => {
    fc.assert(fc.property(randomKeysArb, fc.constantFrom(...CASES), (keys, { doc, student, code }) => {
      const report = diagnose(keys, doc, asDoc(doc, student));
      if (report.diagnosis[0] !== 'match') expect(report.explanations.map((e) => e.codes)).toContainEqual([code]);
    }), { numRuns: 60 });
  });

  it('unknown, with the first deviation and the wrong segments, when nothing fits', () => {
    const report = diagnose(LECTURE, HERMITE, asDoc(HERMITE, { hermiteScale: 2 }));
    expect(report.diagnosis).toEqual(['unknown']);
    expect(report.firstDeviationTime).toBeGreaterThan(1);
    expect(report.firstDeviationTime).toBeLessThan(1.2);
    expect(report.wrongSegments).toEqual([0, 1, 2, 3, 4]);
    expect(report.maxPositionError).toBeGreaterThan(1e-3);
  });
});

it('every code has its words in Japanese and English', () => {
  for (const code of ['match', 'unknown', ...CASES.map((c) => c.code)]) {
    const id = `homework.diagnosis.${code.split(':')[0]}`;
    expect(isStringId(id), id).toBe(true);
    if (!isStringId(id)) continue;
    expect(translate('ja', id, { name: 'X' })).toMatch(/[ぁ-ん]/);
    expect(translate('en', id, { name: 'X' })).toMatch(/^[A-Z]/);
  }
});

describe('a matrix layout mistake with one method mistake is found as the pair, the layout first', () => {
  const pairs: [Methods, Partial<StudentProgram>, DiagnosisCode][] = [
    [BEZIER, { bezierBasis: 'slides' }, 'bezier-slides-basis'],
    [HERMITE, { tangents: 'sample-code-axis' }, 'hermite-tangents:sample-code-axis'],
    [BSPLINE, { bsplineEnds: 'clamped' }, 'bspline-clamped-ends'],
    [HERMITE, { slerp: 'nlerp' }, 'slerp-nlerp'],
    [EULER, { eulerOrder: 'YXZ' }, 'euler-order:YXZ'],
    [HERMITE, { orientation: 'euler' }, 'orientation-method:euler'],
  ];
  for (const [doc, mistake, code] of pairs) {
    for (const [layout, layoutCode] of [['row-major', 'matrix-transposed'], ['rotation-transposed', 'rotation-inverted']] as const) {
      it(`${layoutCode} + ${code}`, () => {
        const report = diagnose(UNEVEN, doc, asDoc(doc, { ...mistake, layout }));
        expect(report.diagnosis.slice(0, 2)).toEqual([layoutCode, code]);
        expect(report.explanations.map((e) => e.codes)).toEqual([[layoutCode, code]]);
      });
    }
  }
});

describe('codes that give the same output for the keys are not told apart', () => {
  it('keys at the origin: a transposed matrix is also a transposed rotation; both are named', () => {
    const keys = LECTURE.map((k) => ({ ...k, position: [0, 0, 0] as Vec3 }));
    const report = diagnose(keys, HERMITE, asDoc(HERMITE, { layout: 'row-major' }));
    expect(new Set(report.diagnosis)).toEqual(new Set(['matrix-transposed', 'rotation-inverted']));
    expect(report.explanations[0].maxAngleErrorDeg).toBe(report.explanations[1].maxAngleErrorDeg);
  });

  it('a mistake the keys cannot show is no mistake: evenly spaced keys on a line make next-difference catmull-rom', () => {
    const keys = LECTURE.map((k, i) => ({ ...k, position: [i, 2 * i, 0] as Vec3 }));
    expect(diagnose(keys, HERMITE, asDoc(HERMITE, { tangents: 'next-difference' })).diagnosis).toEqual(['match']);
  });
});

describe('the report', () => {
  it('figures against the current methods: scene size, errors per line, first deviation, wrong segments', () => {
    const report = diagnose(LECTURE, BEZIER, asDoc(BEZIER, { bezierTime: 'segment' }));
    const corner = POSITIONS.slice(0, 6);
    const size = Math.hypot(...[0, 1, 2].map((c) => Math.max(...corner.map((p) => p[c])) - Math.min(...corner.map((p) => p[c]))));
    expect(report.sceneSize).toBeCloseTo(size, 12);
    expect(report.lines).toBe(51);
    expect(report.positionError.length).toBe(51);
    expect(report.angleErrorDeg.length).toBe(51);
    expect(report.maxPositionError).toBe(Math.max(...report.positionError));
    // Segment 0 is right (s over the group and over the segment differ at once after t = 1); the group's
    // second and third segments restart the curve, as does the second group's.
    expect(report.firstDeviationTime).toBeCloseTo(1.1, 5);
    expect(report.wrongSegments).toEqual([0, 1, 2, 3, 4]);
    expect(report.maxAngleErrorDeg).toBeLessThan(1e-3);
  });

  it('a float time printed on the other side of a key (1.9999999 as "2.000000") is judged by the segment the program used', () => {
    const doc: Methods = { position: 'linear', orientation: 'none' };
    const times = [1, 1.5, 1.9999999, 2.5, 2.9999999, 3.5, 4, 5, 6];
    const text = studentOutputAt(LECTURE, asDoc(doc), times);
    expect(text).toContain('\n2.000000 ');
    const report = diagnoseHomework({ keys: LECTURE, ...doc }, parseHomeworkOutput(text));
    expect(report.diagnosis).toEqual(['match']);
  });

  // Not timed (the machine may be loaded): the figures are printed.
  it(`${MAX_OUTPUT_LINES.toLocaleString('en')} lines parse and are diagnosed`, () => {
    const keys = keysAt([1, 2, 3, 4, 5, 6, 7, 8]);
    const times = Array.from({ length: MAX_OUTPUT_LINES }, (_, k) => 1 + (7 * k) / (MAX_OUTPUT_LINES - 1));
    const text = studentOutputAt(keys, asDoc(HERMITE, { slerp: 'long-arc' }), times);
    const start = performance.now();
    const output = parseHomeworkOutput(text);
    const parsed = performance.now();
    const report = diagnoseHomework({ keys, ...HERMITE }, output);
    const done = performance.now();
    expect(output.lines).toBe(MAX_OUTPUT_LINES);
    expect(report.diagnosis[0]).toBe('slerp-long-arc');
    console.log(`${output.lines} lines: parse ${(parsed - start).toFixed(0)} ms, diagnosis ${(done - parsed).toFixed(0)} ms`);
  });
});

import { normalizeKeyRotation } from '../core/quaternion';
import { resolvedMethods, type Key, type Track } from '../core/types';
import { MAX_OUTPUT_LINES } from './homeworkTypes';

/**
 * The current keys for the lecture's sample program (keyframe_sample.cpp): C++ that fills its
 * `vector<Keyframe> keyframes` (vecmath's Point3f and row-major Matrix3f), the same keys as plain text, and
 * a function that writes what the student's UpdateModelMat computes, one line `t m0 … m15` per sample, for the
 * app to check. Every number is printed so that a float reads it back exactly.
 */

/** The smallest sampling step the output function takes (seconds). */
export const MIN_OUTPUT_STEP = 0.001;
export const DEFAULT_OUTPUT_STEP = 0.1;

/** A C++ float literal that reads back as float(x) exactly. */
export function floatLiteral(x: number): string {
  return `${floatDecimal(x)}f`;
}

/** float(x) in decimal, the shortest of at most 9 significant digits that reads back as the same float; always with a point or an exponent. */
export function floatDecimal(x: number): string {
  const f = Math.fround(x);
  if (f === 0) return Object.is(f, -0) ? '-0.0' : '0.0';
  let text = f.toPrecision(9);
  for (let digits = 1; digits <= 9; digits++) {
    const candidate = f.toPrecision(digits);
    if (Math.fround(Number(candidate)) === f) {
      text = candidate;
      break;
    }
  }
  // toPrecision writes "1e+21" or "120": C++ needs a point or an exponent before the suffix.
  return /[.e]/.test(text) ? text : `${text}.0`;
}

/** Key i's rotation as a row-major 3 × 3 matrix (m00, m01, …, m22) from its normalized quaternion. */
export function rotationRows(out: number[], q: Key['rotation']): number[] {
  const [x, y, z, w] = normalizeKeyRotation([0, 0, 0, 0], q);
  out.length = 9;
  out[0] = 1 - 2 * (y * y + z * z); out[1] = 2 * (x * y - w * z); out[2] = 2 * (x * z + w * y);
  out[3] = 2 * (x * y + w * z); out[4] = 1 - 2 * (x * x + z * z); out[5] = 2 * (y * z - w * x);
  out[6] = 2 * (x * z - w * y); out[7] = 2 * (y * z + w * x); out[8] = 1 - 2 * (x * x + y * y);
  return out;
}

/** What the app interpolates with, for a comment (the ids, the same in every language). */
function methodsLine(track: Track): string {
  const m = resolvedMethods(track);
  const position = m.position === 'hermite' ? `hermite (tangents: ${m.tangents})` : m.position;
  const orientation = m.orientation === 'euler' ? `euler (${m.eulerOrder})` : m.orientation;
  return `position: ${position}, orientation: ${orientation}`;
}

const list = (values: readonly number[]): string => values.map(floatLiteral).join(', ');

/** C++ that fills `keyframes` with the track's keys, each `{ time, Point3f pos, Matrix3f ori }`, its quaternion in a comment. */
export function cppKeyframes(track: Track): string {
  const rows: number[] = [];
  const lines = [
    `// ${track.keys.length} keys from Keyframe Studio (${methodsLine(track)}).`,
    '// Call SetKeyframesFromStudio() after the program has set its own keys, e.g. at the end of the initialization.',
    'void SetKeyframesFromStudio()',
    '{',
    '    keyframes.clear();',
    '    Keyframe key;',
  ];
  track.keys.forEach((k, i) => {
    const q = normalizeKeyRotation([0, 0, 0, 0], k.rotation);
    rotationRows(rows, k.rotation);
    lines.push(
      `    // key ${i + 1}: quaternion (x, y, z, w) = (${q.map(floatDecimal).join(', ')})`,
      `    key.time = ${floatLiteral(k.time)};`,
      `    key.pos = Point3f( ${list(k.position)} );`,
      `    key.ori = Matrix3f( ${list(rows.slice(0, 3))},`,
      `                        ${list(rows.slice(3, 6))},`,
      `                        ${list(rows.slice(6, 9))} );`,
      '    keyframes.push_back( key );',
    );
  });
  lines.push('}', '');
  return lines.join('\n');
}

/** The keys as plain text: a comment line, then one line `time x y z qx qy qz qw` per key (quaternion normalized). */
export function plainKeys(track: Track): string {
  const lines = [`# ${track.keys.length} keys from Keyframe Studio (${methodsLine(track)})`, '# time x y z qx qy qz qw'];
  for (const k of track.keys) {
    const q = normalizeKeyRotation([0, 0, 0, 0], k.rotation);
    lines.push([k.time, ...k.position, ...q].map(floatDecimal).join(' '));
  }
  lines.push('');
  return lines.join('\n');
}

/** How many lines the output function writes with step `step`: first, first + step, …, and the last key time itself. */
export function outputSampleCount(track: Track, step: number): number {
  const keys = track.keys;
  const span = keys[keys.length - 1].time - keys[0].time;
  return span > 0 ? Math.ceil(span / step - 1e-9) + 1 : 1;
}

/** Null when `step` can sample `track`, else why not (the words are the caller's). */
export function outputStepProblem(track: Track, step: number): 'notANumber' | 'tooSmall' | 'tooManySamples' | null {
  if (!Number.isFinite(step)) return 'notANumber';
  if (step < MIN_OUTPUT_STEP) return 'tooSmall';
  return outputSampleCount(track, step) > MAX_OUTPUT_LINES ? 'tooManySamples' : null;
}

/**
 * A C++ function for the sample program that writes `UpdateModelMat(t, mat)` from the first to the last key time
 * in steps of `step`, one line `t m0 … m15` (printf's %.9g: a float's exact value), for the app to open.
 * Throws RangeError for a step outputStepProblem refuses.
 */
export function cppOutputFunction(track: Track, step: number): string {
  const problem = outputStepProblem(track, step);
  if (problem) throw new RangeError(`output step ${step}: ${problem}`);
  const keys = track.keys;
  const first = keys[0].time;
  const last = keys[keys.length - 1].time;
  return [
    '// Writes the animation for Keyframe Studio: one line "t m0 ... m15" per sample, mat as UpdateModelMat writes it.',
    `// t from the first to the last key time in steps of ${step} s (${outputSampleCount(track, step)} lines).`,
    '// Needs #include <cstdio>; call it once, e.g. WriteAnimationForStudio( "animation.txt" ); after the keys are set.',
    'void WriteAnimationForStudio( const char * filename )',
    '{',
    '    FILE * fp = fopen( filename, "w" );',
    '    if ( fp == NULL ) { printf( "cannot write %s\\n", filename ); return; }',
    `    const double first = ${first}, last = ${last}, step = ${step};`,
    `    const int count = ${outputSampleCount(track, step)};`,
    '    float mat[ 16 ];',
    '    fprintf( fp, "# t m0 ... m15 (UpdateModelMat, column-major)\\n" );',
    '    for ( int i = 0; i < count; i++ )',
    '    {',
    '        double t = first + i * step;',
    '        if ( t > last ) t = last;',
    '        const float time = (float) t;',
    '        UpdateModelMat( time, mat );',
    '        fprintf( fp, "%.9g", time );',
    '        for ( int j = 0; j < 16; j++ )',
    '            fprintf( fp, " %.9g", mat[ j ] );',
    '        fprintf( fp, "\\n" );',
    '    }',
    '    fclose( fp );',
    '}',
    '',
  ].join('\n');
}

import type { ReferenceTrack } from '../core/ReferenceTrack';
import { createTrace, traceUpdateModelMat } from './updateModelMatTrace';

/** The most rows a table holds (as many lines as a program's output may have). */
export const MAX_SAMPLE_ROWS = 200_000;
/** The columns: the time, mat[0] … mat[15] as UpdateModelMat writes them, then p and q (x y z w). */
export const SAMPLE_COLUMNS: readonly string[] = [
  't', ...Array.from({ length: 16 }, (_, k) => `m${k}`), 'px', 'py', 'pz', 'qx', 'qy', 'qz', 'qw',
];

/** Why no table was made: the step is not a positive number, or it gives more than MAX_SAMPLE_ROWS rows. */
export type SampleStepProblem = 'notPositive' | 'tooManyRows';

/** The times t₀, t₀ + Δ, … up to the last key's time (the last one too when Δ divides the span, up to rounding). */
export function sampleCount(start: number, end: number, step: number): number {
  return Math.floor((end - start) / step + 1e-9) + 1;
}

/** What is wrong with step Δ for a table over [start, end], or null. */
export function sampleStepProblem(start: number, end: number, step: number): SampleStepProblem | null {
  if (!(step > 0) || !Number.isFinite(step)) return 'notPositive';
  return sampleCount(start, end, step) > MAX_SAMPLE_ROWS ? 'tooManyRows' : null;
}

/** A number as a float program prints it: 9 significant digits, without trailing zeros or a negative zero. */
export function formatSample(x: number): string {
  const n = Number(x.toPrecision(9));
  return n === 0 ? '0' : String(n);
}

/**
 * The reference samples as CSV, for checking a program by hand: a header, then one row per time t = t₀ + kΔ
 * from the first to the last key, with what UpdateModelMat must compute there. Throws RangeError for a bad Δ
 * (check it with sampleStepProblem first).
 */
export function referenceSamplesCsv(track: ReferenceTrack, step: number): string {
  const start = track.times[0];
  const end = track.times[track.times.length - 1];
  const problem = sampleStepProblem(start, end, step);
  if (problem) throw new RangeError(`reference samples: step ${step} (${problem})`);
  const count = sampleCount(start, end, step);
  const trace = createTrace();
  const rows: string[] = [SAMPLE_COLUMNS.join(',')];
  const row: string[] = new Array<string>(SAMPLE_COLUMNS.length);
  for (let k = 0; k < count; k++) {
    const t = Math.min(start + k * step, end);
    traceUpdateModelMat(trace, track, t);
    row[0] = formatSample(t);
    for (let m = 0; m < 16; m++) row[1 + m] = formatSample(trace.mat[m]);
    for (let c = 0; c < 3; c++) row[17 + c] = formatSample(trace.p[c]);
    for (let c = 0; c < 4; c++) row[20 + c] = formatSample(trace.q[c]);
    rows.push(row.join(','));
  }
  return `${rows.join('\n')}\n`;
}

// The diagnosis of a student's output: its errors against the document's methods, and which catalogued
// mistakes or other methods (in which matrix layout) explain it within tolerance.
import type { Track } from '../core/types';
import { ReferenceTrack } from '../core/ReferenceTrack';
import { CandidateFit, type Quantity } from './CandidateFit';
import { rankExplanations } from './explanations';
import { ANGLE_TOLERANCE_DEG, POSITION_TOLERANCE, type HomeworkOutput, type HomeworkReport } from './homeworkTypes';
import { OutputReadings } from './OutputReadings';
import { distance3, rotationAngleDeg } from './poseDistance';
import { orientationCandidates, positionCandidates } from './variantCatalogue';

/** The diagonal of the keys' bounding box, at least 1. */
export function sceneSize(track: Track): number {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const { position } of track.keys) {
    for (let c = 0; c < 3; c++) {
      lo[c] = Math.min(lo[c], position[c]);
      hi[c] = Math.max(hi[c], position[c]);
    }
  }
  return Math.max(1, Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
}

/** Compares `output` with `track`'s methods and the catalogue; `track` must be valid (a TrackError otherwise). */
export function diagnoseHomework(track: Track, output: HomeworkOutput): HomeworkReport {
  const size = sceneSize(track);
  const readings = new OutputReadings(output);
  const position: Quantity = {
    candidates: positionCandidates(track),
    valueSize: 3,
    tolerance: POSITION_TOLERANCE,
    distance: (a, b) => distance3(a, b) / size,
    reading: (layout) => readings.translation[layout],
    readingError: (layout) => readings.rowError[layout],
  };
  const orientation: Quantity = {
    candidates: orientationCandidates(track),
    valueSize: 9,
    tolerance: ANGLE_TOLERANCE_DEG,
    distance: rotationAngleDeg,
    reading: (layout) => readings.rotation[layout],
    readingError: (layout) => readings.rigidityDeg[layout],
  };
  const positionFit = new CandidateFit(position, output.lines);
  const orientationFit = new CandidateFit(orientation, output.lines);
  for (let line = 0; line < output.lines; line++) {
    readings.load(line);
    positionFit.step(line, output.times[line]);
    orientationFit.step(line, output.times[line]);
  }
  const explanations = rankExplanations(position, positionFit, orientation, orientationFit);
  const found = explanations.length > 0 ? explanations : [{ codes: ['unknown' as const], maxPositionError: positionFit.maxError[0][0], maxAngleErrorDeg: orientationFit.maxError[0][0] }];
  return {
    lines: output.lines,
    sceneSize: size,
    maxPositionError: positionFit.maxError[0][0],
    maxAngleErrorDeg: orientationFit.maxError[0][0],
    ...deviations(new ReferenceTrack(track), output, positionFit.lineError, orientationFit.lineError),
    diagnosis: found.flatMap((e) => e.codes),
    explanations: found,
    positionError: positionFit.lineError,
    angleErrorDeg: orientationFit.lineError,
  };
}

/** The first time beyond tolerance and the segments (seg_no, as the sample program finds it) with a sample beyond it. */
function deviations(ref: ReferenceTrack, output: HomeworkOutput, positionError: Float64Array, angleErrorDeg: Float64Array): Pick<HomeworkReport, 'firstDeviationTime' | 'wrongSegments'> {
  let firstDeviationTime: number | null = null;
  const wrong = new Set<number>();
  for (let line = 0; line < output.lines; line++) {
    if (positionError[line] <= POSITION_TOLERANCE && angleErrorDeg[line] <= ANGLE_TOLERANCE_DEG) continue;
    firstDeviationTime ??= output.times[line];
    wrong.add(ref.segmentAt(output.times[line]).index);
  }
  return { firstDeviationTime, wrongSegments: [...wrong].sort((a, b) => a - b) };
}

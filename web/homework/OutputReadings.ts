import type { HomeworkOutput } from './homeworkTypes';
import { MATRIX_LAYOUTS, projectiveRowError, readRotation, readTranslation } from './matrixLayouts';
import { rigidityErrorDeg } from './poseDistance';

/** One sample of an output read under every matrix layout: translation, rotation and how far the rest is off. */
export class OutputReadings {
  readonly translation = MATRIX_LAYOUTS.map(() => new Float64Array(3));
  /** Column-major 3x3. */
  readonly rotation = MATRIX_LAYOUTS.map(() => new Float64Array(9));
  /** The projective row's largest difference from 0, 0, 0, 1. */
  readonly rowError = new Float64Array(MATRIX_LAYOUTS.length);
  /** How far the rotation is from one, in degrees (poseDistance.rigidityErrorDeg). */
  readonly rigidityDeg = new Float64Array(MATRIX_LAYOUTS.length);

  constructor(private readonly output: HomeworkOutput) {}

  load(line: number): void {
    const m = this.output.matrices;
    MATRIX_LAYOUTS.forEach((layout, k) => {
      readTranslation(this.translation[k], m, line, layout);
      readRotation(this.rotation[k], m, line, layout);
      this.rowError[k] = projectiveRowError(m, line, layout);
      this.rigidityDeg[k] = rigidityErrorDeg(this.rotation[k]);
    });
  }
}

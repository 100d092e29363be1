// A student's pose read back from their output, for drawing their path and their object.
import { quat } from 'gl-matrix';
import type { HomeworkOutput } from './homeworkTypes';
import { readRotation, readTranslation, type MatrixLayout } from './matrixLayouts';

const rotation = new Float64Array(9);
const q = new Float64Array(4);

/** Writes sample `line`'s translation (x, y, z) into `out`; `layout` as the program wrote the matrix (default: right). */
export function studentPosition<T extends Float64Array | number[]>(out: T, output: HomeworkOutput, line: number, layout: MatrixLayout = 'column-major'): T {
  return readTranslation(out, output.matrices, line, layout);
}

/**
 * Writes sample `line`'s orientation as a unit quaternion (x, y, z, w) into `out`: that of its 3x3 rotation
 * (for a matrix that is not quite a rotation, the nearest the trace method gives; identity when it has none).
 */
export function studentQuaternion<T extends Float64Array | number[]>(out: T, output: HomeworkOutput, line: number, layout: MatrixLayout = 'column-major'): T {
  readRotation(rotation, output.matrices, line, layout);
  quat.fromMat3(q, rotation);
  const length = Math.hypot(q[0], q[1], q[2], q[3]);
  const ok = Number.isFinite(length) && length > 1e-12;
  for (let k = 0; k < 4; k++) out[k] = ok ? q[k] / length : k === 3 ? 1 : 0;
  return out;
}

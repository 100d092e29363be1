// How a program may have laid its pose into float mat[16], and reading the pose back under each.
import type { DiagnosisCode } from './homeworkTypes';

/**
 * 'column-major': as glMultMatrixf takes it (rotation column by column, translation in m12, m13, m14);
 * 'row-major': the whole 4x4 written row by row (translation in m3, m7, m11);
 * 'rotation-transposed': the rotation written row by row, the translation in its right place.
 */
export type MatrixLayout = 'column-major' | 'row-major' | 'rotation-transposed';
export const MATRIX_LAYOUTS: readonly MatrixLayout[] = ['column-major', 'row-major', 'rotation-transposed'];

/** The diagnosis code of each layout mistake (none for the right one). */
export const LAYOUT_CODES: Readonly<Record<MatrixLayout, DiagnosisCode | null>> = {
  'column-major': null,
  'row-major': 'matrix-transposed',
  'rotation-transposed': 'rotation-inverted',
};

const rotationRowMajor = (layout: MatrixLayout): boolean => layout !== 'column-major';
const translationInRows = (layout: MatrixLayout): boolean => layout === 'row-major';

/** Writes the translation sample `line` of `matrices` holds under `layout` into out (x, y, z). */
export function readTranslation<T extends { [i: number]: number }>(out: T, matrices: ArrayLike<number>, line: number, layout: MatrixLayout): T {
  const o = line * 16;
  for (let r = 0; r < 3; r++) out[r] = translationInRows(layout) ? matrices[o + r * 4 + 3] : matrices[o + 12 + r];
  return out;
}

/** Writes the 3x3 rotation sample `line` holds under `layout` into out, column-major (gl-matrix's mat3). */
export function readRotation<T extends { [i: number]: number }>(out: T, matrices: ArrayLike<number>, line: number, layout: MatrixLayout): T {
  const o = line * 16;
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) out[c * 3 + r] = rotationRowMajor(layout) ? matrices[o + r * 4 + c] : matrices[o + c * 4 + r];
  }
  return out;
}

/** How far the entries that must be 0, 0, 0, 1 under `layout` (the projective row) are from it: the largest difference. */
export function projectiveRowError(matrices: ArrayLike<number>, line: number, layout: MatrixLayout): number {
  const o = line * 16;
  const at = (r: number, c: number): number => (translationInRows(layout) ? matrices[o + r * 4 + c] : matrices[o + c * 4 + r]);
  return Math.max(Math.abs(at(3, 0)), Math.abs(at(3, 1)), Math.abs(at(3, 2)), Math.abs(at(3, 3) - 1));
}

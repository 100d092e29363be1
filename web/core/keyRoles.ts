import { bezierPassesThrough } from './bezierGroups';
import type { PositionMethod } from './types';

/** Whether the curve passes through a key ('through') or the key only pulls it ('control'). */
export type KeyRole = 'through' | 'control';

/**
 * Each key's role for `method` with `count` keys, as the core builds the curves: Bézier groups
 * keys 0–3, 3–6, … (the last group may be shorter), so keys 0, 3, 6, … and the last are passed
 * through; the approximating B-spline (with mirrored phantom ends) passes through its first and
 * last key only; the other methods pass through every key.
 */
export function keyRole(method: PositionMethod, index: number, count: number): KeyRole {
  const end = index === 0 || index === count - 1;
  switch (method) {
    case 'bezier':
      return bezierPassesThrough(index, count) ? 'through' : 'control';
    case 'bspline':
      return end ? 'through' : 'control';
    default:
      return 'through';
  }
}

/** Whether the method has control points worth joining by a control polygon. */
export function hasControlPolygon(method: PositionMethod): boolean {
  return method === 'bezier' || method === 'bspline';
}

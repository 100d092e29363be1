import type { Vec3 } from '../core/types';
import type { Stage } from './Stage';
import type { CameraView } from '../state/persistence/savedDocument';
import { MAX_MAGNITUDE } from '../state/persistence/documentSchema';

/** Whether `view` can be saved: within the format's range, and not looking from its target at itself. */
function isSavable(view: CameraView): boolean {
  const all = [...view.position, ...view.target];
  return all.every((x) => Math.abs(x) <= MAX_MAGNITUDE) && view.position.some((x, i) => x !== view.target[i]);
}

/** Where the stage's camera is and what it looks at; undefined when that cannot be saved (panned absurdly far). */
export function readCamera(stage: Stage): CameraView | undefined {
  const view = { position: stage.camera.position.toArray() as Vec3, target: stage.orbit.target.toArray() as Vec3 };
  return isSavable(view) ? view : undefined;
}

/** Puts the stage's camera at `view` (the orbit controls keep it within their limits). */
export function writeCamera(stage: Stage, view: CameraView): void {
  stage.camera.position.fromArray(view.position);
  stage.orbit.target.fromArray(view.target);
  stage.framing = false; // the document's own view: kept as it is when panels open or close
  stage.orbit.update();
  stage.invalidate();
}

/** A camera's axes in world space: right, up, and back (from what it looks at towards itself); unit, orthogonal. */
export interface ViewBasis {
  readonly right: ArrayLike<number>;
  readonly up: ArrayLike<number>;
  readonly back: ArrayLike<number>;
}

function dot(v: ArrayLike<number>, points: ArrayLike<number>, i: number): number {
  return v[0] * points[i] + v[1] * points[i + 1] + v[2] * points[i + 2];
}

/**
 * Where a camera looking along `basis` must stand so that every point of `points` (x, y, z, x, y, z, …; at least
 * one) and a ball of `radius` around it is in view, as close as it can: the view is `tanHalfHeight` high and
 * `tanHalfHeight · aspect` wide at unit depth, so the narrower of the two fields of view decides. For each side
 * of the view the camera must stand behind the plane through the outermost point parallel to that side; the
 * two sides of an axis give its position across and its depth, the deeper axis wins. Writes the camera's
 * position to `outPosition` and what it looks at (the points' middle depth, straight ahead) to `outTarget`.
 */
export function fitView(
  points: ArrayLike<number>, basis: ViewBasis, tanHalfHeight: number, aspect: number, radius: number,
  outPosition: number[], outTarget: number[],
): void {
  const { right, up, back } = basis;
  const tx = tanHalfHeight * aspect;
  const ty = tanHalfHeight;
  const rx = radius * Math.sqrt(1 + tx * tx);
  const ry = radius * Math.sqrt(1 + ty * ty);
  let right1 = -Infinity, left1 = -Infinity, top1 = -Infinity, bottom1 = -Infinity;
  let nearest = -Infinity, farthest = Infinity;
  for (let i = 0; i + 2 < points.length; i += 3) {
    const x = dot(right, points, i);
    const y = dot(up, points, i);
    const z = dot(back, points, i);
    right1 = Math.max(right1, x + z * tx);
    left1 = Math.max(left1, -x + z * tx);
    top1 = Math.max(top1, y + z * ty);
    bottom1 = Math.max(bottom1, -y + z * ty);
    nearest = Math.max(nearest, z);
    farthest = Math.min(farthest, z);
  }
  const [a, b, c, d] = [right1 + rx, left1 + rx, top1 + ry, bottom1 + ry];
  const cx = (a - b) / 2;
  const cy = (c - d) / 2;
  // Never closer than the radius in front of the nearest point (the near plane stays clear).
  const cz = Math.max((a + b) / (2 * tx), (c + d) / (2 * ty), nearest + Math.max(radius, 1e-3));
  const middle = (nearest + farthest) / 2;
  for (let k = 0; k < 3; k++) {
    outPosition[k] = cx * right[k] + cy * up[k] + cz * back[k];
    outTarget[k] = outPosition[k] - (cz - middle) * back[k];
  }
}

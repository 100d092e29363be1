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
  stage.orbit.update();
  stage.invalidate();
}

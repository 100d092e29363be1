import { Box3, Group, Mesh, Vector3, type Object3D } from 'three';

/** The standard size of a model: the longest side of its bounding box, in world units. */
export const MODEL_SIZE = 1.6;

const box = new Box3();
const size = new Vector3();
const center = new Vector3();

/**
 * Wraps `object` so that its bounding box is centred on the origin and its longest side is
 * `maxSize` (as the lecture's ScaleObj). Returns null for an object with nothing measurable.
 */
export function fitModel(object: Object3D, maxSize = MODEL_SIZE): Group | null {
  object.updateMatrixWorld(true);
  box.setFromObject(object, true);
  if (box.isEmpty()) return null;
  box.getSize(size);
  box.getCenter(center);
  const longest = Math.max(size.x, size.y, size.z);
  if (!(longest > 0) || !Number.isFinite(longest)) return null;
  const scale = maxSize / longest;
  object.position.sub(center).multiplyScalar(scale);
  object.scale.multiplyScalar(scale);
  const wrapper = new Group();
  wrapper.name = 'model';
  wrapper.add(object);
  wrapper.traverse((o) => {
    if (o instanceof Mesh) o.castShadow = true;
  });
  return wrapper;
}

/** True when `root` holds a mesh with at least one triangle's worth of vertices. */
export function hasFaces(root: Object3D): boolean {
  let faces = false;
  root.traverse((o) => {
    if (o instanceof Mesh && (o.geometry.getAttribute('position')?.count ?? 0) >= 3) faces = true;
  });
  return faces;
}

/** How high a fitted model's origin sits when it rests on the floor (measure it before adding it to the scene). */
export function restingHeight(model: Object3D): number {
  model.updateMatrixWorld(true);
  box.setFromObject(model, true);
  return box.isEmpty() ? MODEL_SIZE / 2 : -box.min.y;
}

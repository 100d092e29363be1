import { Group, InstancedMesh, Matrix4, Mesh, Quaternion, Vector3, type Intersection, type Object3D, type Raycaster } from 'three';
import type { Key } from '../core/types';
import type { GhostMaterials } from './GhostMaterials';

interface Part {
  readonly mesh: InstancedMesh;
  /** The part's transform within the model. */
  readonly local: Matrix4;
}

const keyMatrix = new Matrix4();
const partMatrix = new Matrix4();
const position = new Vector3();
const rotation = new Quaternion();
const UNIT = new Vector3(1, 1, 1);
const hits: Intersection[] = [];

/**
 * See-through copies of a model at keys' poses, drawn as one instanced mesh per part of the model: a
 * thousand keys cost a draw call per part, not a thousand. The copies are kept in back-to-front order
 * from the eye (`sortFrom`), since transparent surfaces blend correctly only in that order. The model's
 * lines and points are not copied (instancing draws meshes only).
 */
export class GhostInstances {
  readonly root = new Group();
  private parts: Part[] = [];
  private capacity = 0;
  private keys: readonly Key[] = [];
  /** Key index of each instance, in drawing order. */
  private order: number[] = [];
  private readonly previous: number[] = [];
  private readonly depths: number[] = [];
  /** Where the copies were last sorted from (none yet: NaN). */
  private readonly eye = new Vector3(NaN, NaN, NaN);

  constructor(private readonly model: Object3D, private readonly materials: GhostMaterials) {}

  /** Shows a copy at each key for which `shown(index)` holds. */
  setPoses(keys: readonly Key[], shown: (index: number) => boolean): void {
    this.keys = keys;
    this.order.length = 0;
    for (let i = 0; i < keys.length; i++) if (shown(i)) this.order.push(i);
    if (this.order.length > this.capacity) this.build(Math.max(this.order.length, 2 * this.capacity, 8));
    this.sortByDepth();
    this.write();
    for (const part of this.parts) {
      part.mesh.count = this.order.length;
      part.mesh.visible = this.order.length > 0;
      part.mesh.boundingSphere = null; // recomputed from the new poses when next culled or picked
      part.mesh.boundingBox = null;
    }
  }

  /** Puts the copies farthest from `eye` first (nothing is rewritten while the order stays). */
  sortFrom(eye: Vector3): void {
    if (eye.equals(this.eye)) return;
    this.eye.copy(eye);
    if (this.sortByDepth()) this.write();
  }

  /** The key of the nearest copy under the ray and its distance, or null. */
  pick(raycaster: Raycaster): { index: number; distance: number } | null {
    if (this.order.length === 0 || !this.root.visible) return null;
    hits.length = 0;
    raycaster.intersectObjects(this.parts.map((p) => p.mesh), false, hits);
    const hit = hits.find((h) => h.instanceId !== undefined && h.instanceId < this.order.length);
    return hit ? { index: this.order[hit.instanceId!], distance: hit.distance } : null;
  }

  dispose(): void {
    for (const part of this.parts) part.mesh.dispose(); // the geometry stays: it is the model's
    this.root.clear();
    this.parts = [];
    this.capacity = 0;
  }

  /** Orders the copies farthest from the eye first; returns whether the order changed. */
  private sortByDepth(): boolean {
    if (Number.isNaN(this.eye.x)) return false;
    const { order, previous, depths, eye } = this;
    previous.length = 0;
    for (const k of order) {
      previous.push(k);
      depths[k] = eye.distanceToSquared(position.fromArray(this.keys[k].position));
    }
    order.sort((a, b) => depths[b] - depths[a]);
    return order.some((k, slot) => k !== previous[slot]);
  }

  /** Makes the instanced parts anew with room for `capacity` copies. */
  private build(capacity: number): void {
    this.dispose();
    this.capacity = capacity;
    this.model.traverse((o) => {
      if (!(o instanceof Mesh)) return;
      const material = Array.isArray(o.material) ? o.material.map((m) => this.materials.of(m)) : this.materials.of(o.material);
      const mesh = new InstancedMesh(o.geometry, material, capacity);
      mesh.castShadow = false;
      mesh.receiveShadow = o.receiveShadow;
      mesh.name = o.name;
      this.parts.push({ mesh, local: matrixWithin(o, this.model) });
      this.root.add(mesh);
    });
  }

  /** Writes every instance's matrix: the key's pose times the part's place in the model. */
  private write(): void {
    this.order.forEach((k, slot) => {
      const key = this.keys[k];
      keyMatrix.compose(position.fromArray(key.position), rotation.fromArray(key.rotation).normalize(), UNIT);
      for (const part of this.parts) part.mesh.setMatrixAt(slot, partMatrix.multiplyMatrices(keyMatrix, part.local));
    });
    for (const part of this.parts) part.mesh.instanceMatrix.needsUpdate = true;
  }
}

/** The transform of `object` relative to the parent of `ancestor` (so `ancestor`'s own transform counts). */
function matrixWithin(object: Object3D, ancestor: Object3D): Matrix4 {
  const out = new Matrix4();
  for (let o: Object3D | null = object; o; o = o.parent) {
    if (o.matrixAutoUpdate) o.updateMatrix();
    out.premultiply(o.matrix);
    if (o === ancestor) break;
  }
  return out;
}

// The key copies drawn instanced (web/scene/GhostInstances.ts): each instance is its key's pose times the part's
// place in the model, the copies are ordered back to front from the eye, and a ray picks the key whose copy it hits.
import { BoxGeometry, Group, InstancedMesh, Matrix4, Mesh, MeshStandardMaterial, Quaternion, Raycaster, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import type { Key } from '../../web/core/types';
import { GhostInstances } from '../../web/scene/GhostInstances';
import { GhostMaterials } from '../../web/scene/GhostMaterials';

/** A model of two parts: a box at the origin, and a smaller one ahead (+Z) in a rotated, scaled group. */
function model(): Group {
  const root = new Group();
  root.add(new Mesh(new BoxGeometry(1, 1, 1), new MeshStandardMaterial({ color: 0xff0000 })));
  const front = new Group();
  front.position.set(0, 0, 1);
  front.rotation.y = Math.PI / 2;
  front.scale.setScalar(0.5);
  front.add(new Mesh(new BoxGeometry(1, 1, 1), new MeshStandardMaterial({ color: 0x00ff00 })));
  root.add(front);
  return root;
}

const quarterTurn = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 2);
const KEYS: Key[] = [
  { time: 1, position: [0, 0, 0], rotation: [0, 0, 0, 1] },
  { time: 2, position: [5, 0, 0], rotation: [quarterTurn.x, quarterTurn.y, quarterTurn.z, quarterTurn.w] },
  { time: 3, position: [10, 0, 0], rotation: [0, 0, 0, 2] }, // not unit: shown normalized
];

function parts(ghosts: GhostInstances): InstancedMesh[] {
  return ghosts.root.children as InstancedMesh[];
}

/** Instance `slot`'s matrix of every part. */
function matricesAt(ghosts: GhostInstances, slot: number): Matrix4[] {
  return parts(ghosts).map((mesh) => {
    const m = new Matrix4();
    mesh.getMatrixAt(slot, m);
    return m;
  });
}

/** Where each part of a copy of `source` posed at `key` is, as a clone in the scene graph puts it. */
function clonedMatrices(source: Group, key: Key): Matrix4[] {
  const pose = new Group();
  pose.position.fromArray(key.position);
  pose.quaternion.fromArray(key.rotation).normalize();
  pose.add(source.clone(true));
  pose.updateMatrixWorld(true);
  const out: Matrix4[] = [];
  pose.traverse((o) => o instanceof Mesh && out.push(o.matrixWorld.clone()));
  return out;
}

function expectSameMatrices(actual: Matrix4[], expected: Matrix4[]): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((m, i) => m.elements.forEach((x, j) => expect(x).toBeCloseTo(expected[i].elements[j], 6)));
}

describe('GhostInstances', () => {
  it('poses a copy of every part per shown key, where a clone of the model at the key would be', () => {
    const source = model();
    const ghosts = new GhostInstances(source, new GhostMaterials({ opacity: 0.4, emissive: null }));
    ghosts.setPoses(KEYS, (i) => i !== 1);
    expect(parts(ghosts).length, 'one instanced mesh per part').toBe(2);
    expect(parts(ghosts).map((p) => p.count), 'the keys but the skipped one').toEqual([2, 2]);
    for (const mesh of parts(ghosts)) expect((mesh.material as MeshStandardMaterial).opacity).toBe(0.4);
    expectSameMatrices(matricesAt(ghosts, 0), clonedMatrices(source, KEYS[0]));
    expectSameMatrices(matricesAt(ghosts, 1), clonedMatrices(source, KEYS[2]));

    ghosts.setPoses(KEYS, () => true);
    expectSameMatrices(matricesAt(ghosts, 1), clonedMatrices(source, KEYS[1]));
  });

  it('grows past its first room, and shows nothing for no key', () => {
    const ghosts = new GhostInstances(model(), new GhostMaterials({ opacity: 0.4, emissive: null }));
    const many: Key[] = Array.from({ length: 50 }, (_, i) => ({ time: i + 1, position: [i, 0, 0], rotation: [0, 0, 0, 1] }));
    ghosts.setPoses(many.slice(0, 3), () => true);
    ghosts.setPoses(many, () => true);
    expect(parts(ghosts).map((p) => p.count)).toEqual([50, 50]);
    expect(matricesAt(ghosts, 49)[0].elements[12]).toBe(49);
    ghosts.setPoses(many, () => false);
    expect(parts(ghosts).every((p) => p.count === 0 && !p.visible)).toBe(true);
  });

  it('orders the copies farthest from the eye first, and picks the key whose copy a ray hits first', () => {
    const ghosts = new GhostInstances(model(), new GhostMaterials({ opacity: 0.4, emissive: null }));
    ghosts.setPoses(KEYS, () => true);
    ghosts.sortFrom(new Vector3(20, 0, 0)); // on the side of the last key
    expect(matricesAt(ghosts, 0)[0].elements[12], 'the first key, farthest, first').toBe(0);
    expect(matricesAt(ghosts, 2)[0].elements[12], 'the last key, nearest, last').toBe(10);
    ghosts.sortFrom(new Vector3(-20, 0, 0));
    expect(matricesAt(ghosts, 0)[0].elements[12]).toBe(10);
    ghosts.root.updateMatrixWorld(true);

    const ray = (from: Vector3, to: Vector3) => new Raycaster(from, to.clone().sub(from).normalize());
    expect(ghosts.pick(ray(new Vector3(5, 10, 0), new Vector3(5, 0, 0)))?.index, 'from above key 2').toBe(1);
    expect(ghosts.pick(ray(new Vector3(-20, 0, 0), new Vector3(0, 0, 0)))?.index, 'along the row from the first key\'s side').toBe(0);
    expect(ghosts.pick(ray(new Vector3(20, 0, 0), new Vector3(10, 0, 0)))?.index, 'along the row from the last key\'s side').toBe(2);
    expect(ghosts.pick(ray(new Vector3(5, 10, 5), new Vector3(5, 0, 5))), 'beside every copy').toBeNull();
  });
});

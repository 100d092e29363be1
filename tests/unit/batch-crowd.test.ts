// The crowd scene in Node: one InstancedMesh fed by the batch, every instance on its own track and offset.
import { BoxGeometry, MeshStandardMaterial, Scene } from 'three';
import { describe, expect, it } from 'vitest';
import { CrowdScene } from '../../web/scene/CrowdScene';
import { loadCore } from '../../web/core/index';
import { maxDiff, rotationHealth } from '../support/poseMath';

const core = await loadCore();

describe('CrowdScene', () => {
  it('animates its instances through one InstancedMesh whose matrices are the batch\'s', () => {
    const scene = new Scene();
    const crowd = new CrowdScene(core, scene, new BoxGeometry(), new MeshStandardMaterial(), { count: 1001, seed: 3 });
    expect(scene.children).toContain(crowd.mesh);
    expect([crowd.count, crowd.mesh.count, crowd.path]).toEqual([1001, 1001, 'SIMD']);
    crowd.update(2.25);
    const a = Float32Array.from(crowd.mesh.instanceMatrix.array);
    expect(a).toHaveLength(16 * 1001);
    expect(a.every(Number.isFinite)).toBe(true);
    expect(crowd.mesh.instanceColor?.count).toBe(1001);
    crowd.update(2.5);
    const b = Float32Array.from(crowd.mesh.instanceMatrix.array);
    let moved = 0;
    for (let i = 0; i < 1001; i++) if (a[16 * i + 12] !== b[16 * i + 12]) moved++;
    expect(moved).toBeGreaterThan(900);
    crowd.update(2.5 + 7); // the tracks loop every 7 s
    expect(maxDiff(crowd.mesh.instanceMatrix.array, b)).toBeLessThan(1e-4);
    // Every instance's matrix is a pose: a rotation (orthonormal, det 1) and a translation, bottom row 0 0 0 1.
    const m = crowd.mesh.instanceMatrix.array;
    let worst = 0;
    for (let i = 0; i < 1001; i++) {
      const pose = m.subarray(16 * i, 16 * i + 16);
      const { orthoError, det } = rotationHealth(pose);
      worst = Math.max(worst, orthoError, Math.abs(det - 1), Math.abs(pose[3]), Math.abs(pose[7]), Math.abs(pose[11]), Math.abs(pose[15] - 1));
    }
    expect(worst).toBeLessThan(1e-5);
    expect(crowd.readout()).toMatch(/^1,001 instances · sampling \d+\.\d\d ms\/frame \(SIMD\)$/);
    crowd.dispose();
    expect(scene.children).not.toContain(crowd.mesh);
  });
});

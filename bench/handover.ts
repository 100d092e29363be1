// Handing the batch's matrices to an InstancedMesh: copying into instanceMatrix.array with .set(), or pointing
// instanceMatrix.array at the WASM memory view itself. The GPU upload (bufferSubData of the whole array) is the
// same either way; this measures what the CPU does before it.
import { BoxGeometry, InstancedMesh, MeshBasicMaterial } from 'three';
import type { BatchSampler } from '../web/core/index';
import { measureFrames, type Frame } from './measure';

/** CPU ms per frame (median; the best of `rounds` rounds taking turns) of sampling alone and with each handover. */
export function measureHandover(batch: BatchSampler, rounds: number): { sampleOnly: number; copy: number; view: number } {
  const mesh = new InstancedMesh(new BoxGeometry(), new MeshBasicMaterial(), batch.size);
  const own = mesh.instanceMatrix.array as Float32Array;
  const frames: Record<'sampleOnly' | 'copy' | 'view', Frame> = {
    sampleOnly: (t) => void batch.sample(t),
    copy: (t) => {
      own.set(batch.sample(t));
      mesh.instanceMatrix.needsUpdate = true;
    },
    view: (t) => {
      mesh.instanceMatrix.array = batch.sample(t); // the same view object unless memory grew
      mesh.instanceMatrix.needsUpdate = true;
    },
  };
  const best = { sampleOnly: Infinity, copy: Infinity, view: Infinity };
  for (let round = 0; round < rounds; round++) {
    for (const name of ['sampleOnly', 'copy', 'view'] as const) best[name] = Math.min(best[name], measureFrames(frames[name]).cpuMs);
  }
  mesh.dispose();
  return best;
}

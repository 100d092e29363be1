// The batch sampler on a loaded core, in a module of its own: only the page that samples many tracks (the crowd)
// fetches its code; the editor and the player sample one track at a time.
import { batchExports } from './batchExports';
import { BatchSampler, type BatchOptions } from './BatchSampler';
import type { Core } from './Core';
import { coreBatchParts } from './index';

/** Many tracks sampled together into float 4x4 matrices (for a three.js InstancedMesh), on `core`'s SIMD path unless told otherwise or the build lacks it. */
export function createBatch(core: Core, options: BatchOptions = {}): BatchSampler {
  const { exports, wire } = coreBatchParts(core);
  return new BatchSampler(batchExports(exports), wire, options);
}

// The batch sampler's paths as the tests see them.
import type { BatchOptions, BatchSampler, Track, WasmCore } from '../../web/core/index';
import type { ReferenceTrack } from '../../web/core/reference';
import { createBatch } from '../../web/core/batches';
import { loadBothCores } from './core';

/** One way to run a batch: a core build and the path on it. */
export interface BatchPath {
  name: string;
  core: WasmCore;
  simd: boolean;
}

/** The scalar build's scalar path, and the SIMD build's scalar and SIMD paths. */
export async function batchPaths(): Promise<BatchPath[]> {
  const [scalar, simd] = await loadBothCores();
  return [
    { name: 'scalar build, scalar path', core: scalar, simd: false },
    { name: 'SIMD build, scalar path', core: simd, simd: false },
    { name: 'SIMD build, SIMD path', core: simd, simd: true },
  ];
}

/** A batch on `path`. */
export const batchOn = (path: BatchPath, options: BatchOptions = {}): BatchSampler => createBatch(path.core, { ...options, simd: path.simd });

/**
 * Worst |actual - expected| of a float matrix at `offset` against a double one, relative to the scene's scale:
 * the keys' max |position| + 1, or the sampled position's own max |coordinate| + 1 where that is larger — a
 * float matrix cannot hold a position more exactly than 2^-24 of its size (forward-axis Hermite tangents can
 * overshoot the keys a thousandfold).
 */
export function relativeError(actual: ArrayLike<number>, offset: number, expected: ArrayLike<number>, keyScale: number): number {
  const scale = Math.max(keyScale, Math.abs(expected[12]) + 1, Math.abs(expected[13]) + 1, Math.abs(expected[14]) + 1);
  let worst = 0;
  for (let k = 0; k < 16; k++) worst = Math.max(worst, Math.abs(actual[offset + k] - expected[k]));
  return worst / scale;
}

/** A track with its reference, the times to sample it at, and its scene scale. */
export interface BatchCase {
  track: Track;
  reference: ReferenceTrack;
  times: readonly number[];
  scale: number;
}

/**
 * The worst relativeError over `rounds` batch samplings of `cases` on `path` against their references; each round
 * gives track i time `times[(round * 5 + i) % times.length]`.
 */
export function worstBatchError(path: BatchPath, cases: readonly BatchCase[], rounds: number): number {
  const batch = batchOn(path, { capacity: cases.length });
  cases.forEach(({ track }) => batch.add(track));
  const expected = new Float64Array(16);
  let worst = 0;
  for (let round = 0; round < rounds; round++) {
    const offsets = batch.offsets;
    cases.forEach(({ times }, i) => (offsets[i] = times[(round * 5 + i) % times.length]));
    const matrices = batch.sample(0);
    cases.forEach(({ reference, scale }, i) => {
      reference.sample(offsets[i], expected);
      worst = Math.max(worst, relativeError(matrices, 16 * i, expected, scale));
    });
  }
  batch.dispose();
  return worst;
}

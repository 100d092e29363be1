// The contenders: each prepares the same tracks and offsets once, then runs frames. All loop their tracks
// (three.js's AnimationAction repeats by default), so every frame does interpolation work for every track.
import type { Frame } from './measure';
import type { WasmCore } from '../web/core/index';
import { createBatch } from '../web/core/batches';
import type { Track } from '../web/core/types';

/** A prepared contender: a frame function, a way to read back track i's last pose, and cleanup. */
export interface Prepared {
  frame: Frame;
  /** Writes track i's pose at the last frame into out (16 numbers, column-major). */
  pose(i: number, out: Float64Array): void;
  dispose(): void;
}

/** Something the benchmark times. */
export interface Contender {
  name: string;
  /** False when it has no equivalent of the method pair. */
  supports(track: Track): boolean;
  prepare(tracks: readonly Track[], offsets: Float64Array): Prepared;
}

/** The WASM batch sampler on one path. */
export function wasmContender(core: WasmCore, simd: boolean): Contender {
  return {
    name: `WASM batch, ${simd ? 'SIMD' : 'scalar'}`,
    supports: () => true,
    prepare(tracks, offsets) {
      const batch = createBatch(core, { simd, loop: true, capacity: tracks.length });
      for (const track of tracks) batch.add(track);
      batch.offsets.set(offsets);
      return {
        frame: (time) => void batch.sample(time),
        pose: (i, out) => out.set(batch.matrices.subarray(16 * i, 16 * i + 16)),
        dispose: () => batch.dispose(),
      };
    },
  };
}

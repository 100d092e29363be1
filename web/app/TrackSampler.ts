import type { CompiledTrack, Core } from '../core/Core';
import type { Pose, Track } from '../core/types';

/**
 * The current track compiled in the WASM core. `use(track)` compiles a new track (disposing the
 * old one only once the new one is accepted), so a refused track leaves the last good one in place.
 */
export class TrackSampler {
  private track: Track | null = null;
  private compiled: CompiledTrack | null = null;

  constructor(private readonly core: Core) {}

  /** Makes `track` current; throws TrackError (keeping the previous track) when the core refuses it. */
  use(track: Track): void {
    if (track === this.track) return;
    const next = this.core.compile(track);
    this.compiled?.dispose();
    this.compiled = next;
    this.track = track;
  }

  /** The compiled current track (use() must have succeeded once). */
  get current(): CompiledTrack {
    if (!this.compiled) throw new Error('TrackSampler: no track yet');
    return this.compiled;
  }

  get startTime(): number {
    return this.current.startTime;
  }

  get endTime(): number {
    return this.current.endTime;
  }

  sample<T extends Pose>(time: number, out: T, offset = 0): T {
    return this.current.sample(time, out, offset);
  }
}

import type { CompiledTrack, Core } from '../core/Core';
import type { OrientationMethod, PositionMethod, TangentMode, Track } from '../core/types';

/**
 * The current keys compiled in the WASM core once per method, for comparing them: `position(m)` is the track
 * with position method m (the current orientation method), `orientation(m)` the track with orientation
 * method m (the current position method), `hermite(mode)` the track as Hermite with tangents `mode`. Compiled
 * on first use after each change of the track.
 */
export class MethodTracks {
  private track: Track | null = null;
  private readonly positions = new Map<PositionMethod, CompiledTrack>();
  private readonly orientations = new Map<OrientationMethod, CompiledTrack>();
  private readonly hermites = new Map<TangentMode, CompiledTrack>();

  constructor(private readonly core: Core) {}

  /** Makes `track` current (the old compilations go once it differs). */
  use(track: Track): void {
    if (track === this.track) return;
    this.track = track;
    this.clear();
  }

  /** The keys of the current track. */
  get current(): Track {
    if (!this.track) throw new Error('MethodTracks: no track yet');
    return this.track;
  }

  position(method: PositionMethod): CompiledTrack {
    let compiled = this.positions.get(method);
    if (!compiled) {
      compiled = this.core.compile({ ...this.current, position: method });
      this.positions.set(method, compiled);
    }
    return compiled;
  }

  orientation(method: OrientationMethod): CompiledTrack {
    let compiled = this.orientations.get(method);
    if (!compiled) {
      compiled = this.core.compile({ ...this.current, orientation: method });
      this.orientations.set(method, compiled);
    }
    return compiled;
  }

  hermite(tangents: TangentMode): CompiledTrack {
    let compiled = this.hermites.get(tangents);
    if (!compiled) {
      compiled = this.core.compile({ ...this.current, position: 'hermite', tangents });
      this.hermites.set(tangents, compiled);
    }
    return compiled;
  }

  /** The track with the current methods (shared with the per-method tracks: one compilation). */
  get currentCompiled(): CompiledTrack {
    return this.position(this.current.position);
  }

  dispose(): void {
    this.clear();
    this.track = null;
  }

  private clear(): void {
    for (const c of this.positions.values()) c.dispose();
    for (const c of this.orientations.values()) c.dispose();
    for (const c of this.hermites.values()) c.dispose();
    this.positions.clear();
    this.orientations.clear();
    this.hermites.clear();
  }
}

/** The methods in `all` not in `hidden`, in `all`'s order. */
export function shownMethods<T extends string>(all: readonly T[], hidden: readonly T[]): T[] {
  return all.filter((m) => !hidden.includes(m));
}

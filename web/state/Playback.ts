import { Emitter } from './Emitter';

/** The playhead: the current time and whether it runs. */
export class Playback {
  private currentTime: number;
  private running = false;
  private readonly playingChanges = new Emitter<boolean>();
  private readonly seeks = new Emitter<number>();

  constructor(startTime: number) {
    this.currentTime = startTime;
  }

  get time(): number {
    return this.currentTime;
  }

  get playing(): boolean {
    return this.running;
  }

  /** Puts the playhead at `time` (the user scrubbed or jumped). */
  seek(time: number): void {
    if (!Number.isFinite(time)) return;
    this.currentTime = time;
    this.seeks.emit(time);
  }

  play(start: number, end: number): void {
    // Playing from the end starts over, as a media player does.
    if (this.currentTime >= end || this.currentTime < start) this.seek(start);
    this.setRunning(true);
  }

  pause(): void {
    this.setRunning(false);
  }

  /** Advances by `dt` real seconds over [start, end]; wraps when looping, else stops at the end. */
  advance(dt: number, start: number, end: number, speed: number, loop: boolean): void {
    if (!this.running) return;
    const span = end - start;
    let t = this.currentTime + dt * speed;
    if (t >= end) {
      if (loop && span > 0) t = start + ((t - start) % span);
      else {
        t = end;
        this.setRunning(false);
      }
    }
    this.currentTime = t;
  }

  onPlayingChanged(listener: (playing: boolean) => void): () => void {
    return this.playingChanges.on(listener);
  }

  /** Listens to seeks (not to the steady advance while playing). */
  onSeeked(listener: (time: number) => void): () => void {
    return this.seeks.on(listener);
  }

  private setRunning(running: boolean): void {
    if (running === this.running) return;
    this.running = running;
    this.playingChanges.emit(running);
  }
}

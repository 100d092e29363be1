import { followPointer } from './dom';

/** A finger that moves less than this (CSS pixels) taps; more, it swipes. */
const SWIPE_THRESHOLD = 8;
/** After the finger lifts the track glides on, slowing by this factor each 1/60 s, until it is this slow (px/ms). */
const GLIDE_DECAY = 0.94;
const FRAME_MS = 1000 / 60;
const GLIDE_STOP = 0.02;
/** Only the last moves before the lift give the glide's speed. */
const SPEED_WINDOW_MS = 80;

/**
 * A finger on a timeline track longer than its box (a touch screen's, so that key markers keep a fingertip
 * apart): a sideways swipe scrolls the track and glides on after the lift, a tap without a swipe seeks there.
 * The playhead and the keys stay where they are.
 */
export class TrackSwipe {
  private glide = 0;
  private active = false;

  constructor(private readonly track: HTMLElement, private readonly tap: (clientX: number) => void) {}

  /** Whether a swipe or its glide is moving the track now (the timeline then does not scroll to the playhead). */
  get moving(): boolean {
    return this.active || this.glide !== 0;
  }

  /** Follows the finger that went down with `down`. */
  begin(down: PointerEvent): void {
    this.stopGlide();
    const startX = down.clientX;
    const startScroll = this.track.scrollLeft;
    let swiping = false;
    let last = { x: startX, t: down.timeStamp };
    let speed = 0;
    this.active = true;
    followPointer(this.track, down, (e) => {
      const dx = e.clientX - startX;
      if (!swiping && Math.abs(dx) < SWIPE_THRESHOLD) return;
      swiping = true;
      this.track.scrollLeft = startScroll - dx;
      const dt = e.timeStamp - last.t;
      if (dt > 0) speed = dt > SPEED_WINDOW_MS ? 0 : (e.clientX - last.x) / dt;
      last = { x: e.clientX, t: e.timeStamp };
    }, (e) => {
      this.active = false;
      if (!swiping) {
        if (e.type === 'pointerup') this.tap(startX);
        return;
      }
      if (e.timeStamp - last.t < SPEED_WINDOW_MS) this.startGlide(-speed);
    });
  }

  /** Scrolls on at `speed` (px/ms, + to the right) and slows down. */
  private startGlide(speed: number): void {
    let v = speed;
    let then = performance.now();
    const step = (now: number): void => {
      const before = this.track.scrollLeft;
      const dt = now - then;
      this.track.scrollLeft += v * dt;
      then = now;
      v *= GLIDE_DECAY ** (dt / FRAME_MS); // by the time gone, so a slow frame does not make the glide longer
      // Stops when slow, or at an end of the track.
      this.glide = Math.abs(v) < GLIDE_STOP || this.track.scrollLeft === before ? 0 : requestAnimationFrame(step);
    };
    if (Math.abs(v) >= GLIDE_STOP) this.glide = requestAnimationFrame(step);
  }

  private stopGlide(): void {
    if (this.glide !== 0) cancelAnimationFrame(this.glide);
    this.glide = 0;
  }
}

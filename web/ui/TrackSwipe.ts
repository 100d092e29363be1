import { followPointer } from './dom';

/** A finger that moves less than this (CSS pixels) taps; more, it swipes. */
const SWIPE_THRESHOLD = 8;

/**
 * A finger on a timeline track longer than its box (a touch screen's, so that key markers keep a fingertip
 * apart): a sideways swipe scrolls the track, a tap without a swipe seeks there. The playhead and the keys stay
 * where they are.
 */
export class TrackSwipe {
  /** Whether a finger is on the track now (the timeline then does not scroll to the playhead). */
  moving = false;

  constructor(private readonly track: HTMLElement, private readonly tap: (clientX: number) => void) {}

  /** Follows the finger that went down with `down`. */
  begin(down: PointerEvent): void {
    const startX = down.clientX;
    const startScroll = this.track.scrollLeft;
    let swiping = false;
    this.moving = true;
    followPointer(this.track, down, (e) => {
      const dx = e.clientX - startX;
      if (!swiping && Math.abs(dx) < SWIPE_THRESHOLD) return;
      swiping = true;
      this.track.scrollLeft = startScroll - dx;
    }, (e) => {
      this.moving = false;
      if (!swiping && e.type === 'pointerup') this.tap(startX);
    });
  }
}

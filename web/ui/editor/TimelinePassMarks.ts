import { LazyChunk } from '../../core/LazyChunk';
import type { ReferenceTrack } from '../../core/ReferenceTrack';
import { isKeysTiming, type Track } from '../../core/types';
import { element } from '../dom';
import type { Timeline } from '../Timeline';

/** A key passed closer than this to its own time (s) gets no mark. */
const EPSILON = 1e-6;

/**
 * Small marks on the timeline where the motion passes each key its timing moves off the key's own time (README,
 * "Timing"). The times come from the TS reference's time warp, fetched with the first timed track.
 */
export class TimelinePassMarks {
  private readonly reference = new LazyChunk(() => import('../../core/reference').then((m) => m.ReferenceTrack), () => {});
  private marks: HTMLElement[] = [];
  private times: number[] = [];
  private track: Track | null = null;
  private readonly lane: HTMLElement;

  constructor(private readonly timeline: Timeline) {
    this.lane = timeline.root.querySelector<HTMLElement>('.tl-track') ?? timeline.root;
    new ResizeObserver(() => this.place()).observe(this.lane);
  }

  /** The track the timeline shows (call after its setKeys): its marks, once the reference has come. */
  set(track: Track): void {
    if (track !== this.track) {
      this.track = track;
      this.times = [];
      if (!isKeysTiming(track.timing)) void this.reference.load().then((Reference) => this.measure(Reference, track));
    }
    this.place();
  }

  private measure(Reference: typeof ReferenceTrack | null, track: Track): void {
    if (Reference === null || this.track !== track) return;
    const passing = new Reference(track).warp?.keyPassingTimes() ?? [];
    this.times = passing.filter((t, i) => Math.abs(t - track.keys[i].time) > EPSILON);
    this.place();
  }

  /** At the timeline's x of each time, within its track (which may be scrolled). */
  private place(): void {
    while (this.marks.length < this.times.length) this.marks.push(this.lane.appendChild(element('div', 'tl-pass')));
    while (this.marks.length > this.times.length) this.marks.pop()?.remove();
    if (this.times.length === 0) return;
    const origin = this.lane.getBoundingClientRect().left - this.lane.scrollLeft;
    this.times.forEach((t, k) => (this.marks[k].style.left = `${this.timeline.timeToScreenX(t) - origin}px`));
  }
}

import { element } from '../dom';
import type { Timeline } from '../Timeline';

/** A key passed closer than this to its own time (s) gets no mark. */
const EPSILON = 1e-6;

/** Small marks on the timeline where the motion passes each key its timing moves off the key's own time (README, "Timing"). */
export class TimelinePassMarks {
  private marks: HTMLElement[] = [];
  private times: number[] = [];

  constructor(timeline: Timeline) {
    timeline.onLayout = (timeToX, track) => this.place(timeToX, track);
  }

  /** `passTimes[i]`: when the motion passes key i; `keyTimes[i]`: its own time. Drawn at the timeline's next layout. */
  set(passTimes: readonly number[], keyTimes: readonly number[]): void {
    this.times = passTimes.filter((t, i) => Math.abs(t - keyTimes[i]) > EPSILON);
  }

  private place(timeToX: (time: number) => number, track: HTMLElement): void {
    while (this.marks.length < this.times.length) this.marks.push(track.appendChild(element('div', 'tl-pass')));
    while (this.marks.length > this.times.length) this.marks.pop()?.remove();
    this.times.forEach((t, k) => (this.marks[k].style.left = `${timeToX(t)}px`));
  }
}

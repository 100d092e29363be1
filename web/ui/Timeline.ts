import type { Key } from '../core/types';
import { button, element, followPointer, timeText } from './dom';
import { icon } from './icons';
import type { Localizer } from './strings';
import { TrackSwipe } from './TrackSwipe';

export interface TimelineHandlers {
  /** The playhead was put at `time` by the user. */
  seek(time: number): void;
  selectKey(index: number): void;
  /** A key marker is being dragged to `time` (one step of a continuous edit). */
  dragKeyTime(index: number, time: number): void;
  /** The marker drag ended. */
  releaseKeyTime(): void;
  playPause(): void;
  toStart(): void;
  toEnd(): void;
}

/** Space at the ends of the track, in CSS pixels (so the first and last markers are easy to grab). */
const PADDING = 18;
/** On a touch screen, key markers at least this far apart (CSS pixels; a fingertip), at most this long a track. */
const MIN_TOUCH_MARKER_GAP = 28;
const MAX_SCROLLED_WIDTH = 40_000;
/** A marker press that moves less than this is a click (select), more a drag (retime). */
const DRAG_THRESHOLD = 3;
/** A finger this close to the playhead (CSS pixels) drags it, even on a track that scrolls. */
const PLAYHEAD_GRAB = 20;
const TIME_SNAP = 0.1;
/** The slider's keyboard steps in seconds: an arrow key, Page Up / Page Down. */
const ARROW_STEP = 0.1;
const PAGE_STEP = 1;
/** Ruler spacing in CSS pixels: labelled ticks at least this far apart, small ticks at least that far. */
const MIN_LABEL_SPACING = 44;
const MIN_TICK_SPACING = 9;
/** Small ticks as a fraction of the labelled step, finest first. */
const MINOR_FRACTIONS = [0.1, 0.2, 0.5, 1];

/** `t` rounded to a millionth of a second: slider steps add up without drift (1.1 + 1 is 2.1). */
function roundTime(t: number): number {
  return Math.round(t * 1e6) / 1e6;
}

/** The smallest of 1, 2, 5 × 10^k (seconds) that is at least `min` (and at least 1 s). */
function niceStep(min: number): number {
  if (min <= 1) return 1;
  const power = 10 ** Math.floor(Math.log10(min));
  return [1, 2, 5, 10].map((m) => m * power).find((step) => step >= min)!;
}

/**
 * The timeline at the bottom: transport buttons, the current time, a ruler to scrub, the keys
 * as markers at their times (drag to retime; the editor adds a field to type the selected key's time: KeyTimeField).
 */
export class Timeline {
  readonly root = element('div', 'timeline');
  private readonly startButton = button('tl-button', () => this.handlers.toStart());
  private readonly playButton = button('tl-button play', () => this.handlers.playPause());
  private readonly endButton = button('tl-button', () => this.handlers.toEnd());
  private readonly readout = element('div', 'tl-readout');
  private readonly track = element('div', 'tl-track');
  private readonly ruler = element('div', 'tl-ruler');
  private readonly lane = element('div', 'tl-lane');
  private readonly span = element('div', 'tl-span');
  private readonly playhead = element('div', 'tl-playhead');
  private markers: HTMLElement[] = [];
  /** The shortest time between two keys (Infinity for one key). */
  private closestGap = Infinity;
  private readonly touch = window.matchMedia('(pointer: coarse)').matches;
  private readonly swipe = new TrackSwipe(this.track, (x) => this.handlers.seek(this.xToTime(x)));

  private keys: readonly Key[] = [];
  private selected: number | null = null;
  private time = 0;
  private playing = false;
  /** The shown time span: from 0 (or an earlier first key, which an opened document may have) to past the last key. */
  private viewStart = 0;
  private viewEnd = 6;
  private snap = false;
  /** The view end is kept while a marker is dragged, so the scale does not move under the pointer. */
  private dragging = false;
  private shownTime = NaN;
  /** The track's width the markers were last placed for. */
  private drawnWidth = 0;
  /** Whether the track has been laid out (its observer called once): until then nothing is placed. */
  private laidOut = false;
  /** The scale the ruler was last drawn for ("end|width"), so a drag does not rebuild it every step. */
  private rulerScale = '';

  constructor(parent: HTMLElement, private readonly localizer: Localizer, private readonly handlers: TimelineHandlers) {
    this.startButton.append(icon('toStart'));
    this.endButton.append(icon('toEnd'));
    // The playhead's line runs under the key markers, so it never hides a key's number.
    this.track.append(this.ruler, this.span, this.playhead, this.lane);
    // The ruler is the slider (the markers beside it are buttons of their own: no control inside another).
    this.ruler.tabIndex = 0;
    this.ruler.setAttribute('role', 'slider');
    this.playhead.append(element('div', 'tl-playhead-handle'));
    const transport = element('div', 'tl-transport');
    transport.append(this.startButton, this.playButton, this.endButton, this.readout);
    this.root.append(transport, this.track);
    this.root.setAttribute('role', 'group');
    parent.append(this.root);

    this.listenScrub();
    this.listenSliderKeys();
    // Placing the markers reads the track's width: the first placing waits for its first layout (the observer's
    // first call, before that frame is painted), not a forced layout of a page still being built.
    new ResizeObserver(() => {
      this.laidOut = true;
      this.layout();
    }).observe(this.track);
    localizer.bind(() => this.relabel());
  }

  /** Shows the document's keys and the selection. */
  setKeys(keys: readonly Key[], selected: number | null): void {
    this.keys = keys;
    this.selected = selected;
    // The scale stays while a marker is dragged, so that it stays under the pointer.
    if (!this.dragging) {
      this.closestGap = Infinity;
      for (let i = 1; i < keys.length; i++) this.closestGap = Math.min(this.closestGap, keys[i].time - keys[i - 1].time);
      this.viewStart = Math.min(0, Math.floor(keys[0].time));
      this.viewEnd = Math.max(this.viewStart + 2, Math.ceil(keys[keys.length - 1].time + 1));
    }
    while (this.markers.length < keys.length) this.markers.push(this.addMarker(this.markers.length));
    while (this.markers.length > keys.length) this.markers.pop()?.remove();
    this.layout();
  }

  setSnap(on: boolean): void {
    this.snap = on;
  }

  /** Called every frame: moves the playhead (touching the DOM only when the time changed). */
  setTime(time: number, playing: boolean): void {
    if (playing !== this.playing) {
      this.playing = playing;
      this.relabelPlay();
    }
    this.time = time;
    if (time === this.shownTime || !this.laidOut) return;
    this.showTime(time, this.touch && !this.swipe.moving);
  }

  /** Moves the playhead to `time`; with `follow`, a track longer than its box scrolls to it. */
  private showTime(time: number, follow: boolean): void {
    this.shownTime = time;
    const x = this.timeToX(time);
    this.playhead.style.transform = `translateX(${x}px)`;
    if (follow) this.keepInView(x);
    const text = timeText(this.localizer, time);
    this.readout.textContent = text;
    this.ruler.setAttribute('aria-valuenow', String(roundTime(time)));
    this.ruler.setAttribute('aria-valuetext', text);
  }

  /** Viewport x (CSS pixels) of `time` on the track. */
  timeToScreenX(time: number): number {
    return this.track.getBoundingClientRect().left - this.track.scrollLeft + this.timeToX(time);
  }

  /** Viewport centre of the playhead's handle. */
  playheadScreenPosition(): { x: number; y: number } {
    const r = this.playhead.firstElementChild!.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
  }

  /** Viewport centre of key `index`'s marker, or null. */
  keyScreenPosition(index: number): { x: number; y: number } | null {
    const m = this.markers[index];
    if (!m) return null;
    const r = m.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
  }

  /** On a touch screen key markers keep a fingertip apart: the track is made longer than its box and scrolls. */
  private get trackWidth(): number {
    const fit = Math.max(1, this.track.clientWidth - 2 * PADDING);
    return this.touch ? Math.max(fit, Math.min(MAX_SCROLLED_WIDTH, (this.viewSpan * MIN_TOUCH_MARKER_GAP) / this.closestGap)) : fit;
  }

  /** Scrolls a track longer than its box so that `x` (on the track) is in view. */
  private keepInView(x: number): void {
    const { scrollLeft, clientWidth } = this.track;
    if (x < scrollLeft + PADDING || x > scrollLeft + clientWidth - PADDING) this.track.scrollLeft = x - clientWidth / 2;
  }

  private get viewSpan(): number {
    return this.viewEnd - this.viewStart;
  }

  /** `width`: the track's, when the caller has read it already (each read of it may force a layout). */
  private timeToX(time: number, width = this.trackWidth): number {
    return PADDING + ((Math.min(Math.max(time, this.viewStart), this.viewEnd) - this.viewStart) / this.viewSpan) * width;
  }

  private xToTime(clientX: number): number {
    const x = clientX - this.track.getBoundingClientRect().left + this.track.scrollLeft - PADDING;
    return Math.min(Math.max(this.viewStart + (x / this.trackWidth) * this.viewSpan, this.viewStart), this.viewEnd);
  }

  /** Places the ruler, the markers and the span; the track's width is read once, before any write. */
  private layout(): void {
    if (!this.laidOut) return;
    const width = this.trackWidth;
    // A track that scrolls keeps the selected key's marker where it was when the scale changes (a retime changes
    // the closest gap).
    const marker = this.touch && width !== this.drawnWidth && this.selected !== null ? this.markers[this.selected] : undefined;
    const anchor = marker?.style.left ? parseFloat(marker.style.left) - this.track.scrollLeft : null;
    this.drawnWidth = width;
    if (this.touch) for (const part of [this.ruler, this.lane]) part.style.width = `${width + 2 * PADDING}px`;
    this.drawRuler(width);
    this.markers.forEach((m, i) => {
      const key = this.keys[i];
      if (!key) return;
      m.style.left = `${this.timeToX(key.time, width)}px`;
      m.classList.toggle('selected', i === this.selected);
      const name = this.localizer.t('timeline.keyName', { n: i + 1, time: timeText(this.localizer, key.time) });
      if (m.getAttribute('aria-label') !== name) m.setAttribute('aria-label', name);
      m.setAttribute('aria-pressed', String(i === this.selected));
    });
    this.ruler.setAttribute('aria-valuemin', String(roundTime(this.firstTime)));
    this.ruler.setAttribute('aria-valuemax', String(roundTime(this.lastTime)));
    const first = this.timeToX(this.keys[0]?.time ?? 0, width);
    const last = this.timeToX(this.keys[this.keys.length - 1]?.time ?? 0, width);
    this.span.style.left = `${first}px`;
    this.span.style.width = `${last - first}px`;
    if (anchor !== null) this.track.scrollLeft = this.timeToX(this.keys[this.selected!].time, width) - anchor;
    this.showTime(this.time, this.touch && anchor === null);
  }

  private drawRuler(width: number): void {
    const scale = `${this.viewStart}|${this.viewEnd}|${width}`;
    if (scale === this.rulerScale) return;
    this.rulerScale = scale;
    const pxPerSecond = width / this.viewSpan;
    const major = niceStep(MIN_LABEL_SPACING / pxPerSecond);
    const minor = major * MINOR_FRACTIONS.find((f) => f * major * pxPerSecond >= MIN_TICK_SPACING)!;
    const ticks: HTMLElement[] = [];
    for (let i = Math.ceil(this.viewStart / minor); i * minor <= this.viewEnd + 1e-9; i++) {
      const t = i * minor;
      const isMajor = Math.abs(t / major - Math.round(t / major)) < 1e-6;
      const tick = element('div', isMajor ? 'tl-tick major' : 'tl-tick');
      tick.style.left = `${this.timeToX(t, width)}px`;
      if (isMajor) tick.append(element('span', 'tl-tick-label', String(Math.round(t))));
      ticks.push(tick);
    }
    this.ruler.replaceChildren(...ticks);
  }

  private get firstTime(): number {
    return this.keys[0]?.time ?? 0;
  }

  private get lastTime(): number {
    return this.keys[this.keys.length - 1]?.time ?? 0;
  }

  /** A marker is a button: Enter or Space (or a screen reader's click) selects its key and puts the playhead there. */
  private addMarker(index: number): HTMLElement {
    const m = element('button', 'tl-key');
    m.type = 'button';
    m.append(element('span', 'tl-key-number', String(index + 1)));
    m.addEventListener('pointerdown', (e) => this.onMarkerDown(e, index));
    m.addEventListener('click', (e) => e.detail === 0 && this.activateMarker(index));
    m.addEventListener('keydown', (e) => {
      if (e.key !== ' ') return;
      e.preventDefault(); // Space selects here; it does not play
      this.activateMarker(index);
    });
    this.lane.append(m);
    return m;
  }

  private activateMarker(index: number): void {
    const key = this.keys[index];
    if (!key) return;
    this.handlers.selectKey(index);
    this.handlers.seek(key.time);
  }

  private onMarkerDown(e: PointerEvent, index: number): void {
    if (e.button !== 0) return;
    e.stopPropagation();
    e.preventDefault();
    const marker = e.currentTarget as HTMLElement;
    const startX = e.clientX;
    const startTime = this.keys[index].time;
    const pxPerSecond = this.trackWidth / this.viewSpan;
    let moved = false;
    this.handlers.selectKey(index);
    followPointer(marker, e, (ev) => {
      if (!moved && Math.abs(ev.clientX - startX) < DRAG_THRESHOLD) return;
      if (!moved) {
        moved = true;
        this.dragging = true;
        marker.classList.add('dragging');
      }
      let time = startTime + (ev.clientX - startX) / pxPerSecond;
      if (this.snap || ev.shiftKey) time = Math.round(time / TIME_SNAP) * TIME_SNAP;
      this.handlers.dragKeyTime(index, Math.max(this.viewStart, time));
    }, () => {
      marker.classList.remove('dragging');
      if (!moved) return this.handlers.seek(this.keys[index].time);
      this.dragging = false;
      this.handlers.releaseKeyTime();
    });
  }

  /**
   * Press and drag anywhere on the track (not on a marker) to move the playhead. A finger on a track that scrolls
   * swipes it instead (a tap seeks), unless it takes the playhead itself.
   */
  private listenScrub(): void {
    this.track.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      e.preventDefault();
      const scrolls = this.track.scrollWidth > this.track.clientWidth + 1;
      if (e.pointerType === 'touch' && scrolls && Math.abs(e.clientX - this.timeToScreenX(this.time)) > PLAYHEAD_GRAB) return this.swipe.begin(e);
      this.track.classList.add('scrubbing');
      this.handlers.seek(this.xToTime(e.clientX));
      followPointer(this.track, e, (ev) => this.handlers.seek(this.xToTime(ev.clientX)), () => this.track.classList.remove('scrubbing'));
    });
  }

  /** The ruler as a slider: arrows step 0.1 s, Page Up / Page Down 1 s, Home and End go to the first and last key. */
  private listenSliderKeys(): void {
    this.ruler.addEventListener('keydown', (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      const steps: Record<string, number> = { ArrowRight: ARROW_STEP, ArrowUp: ARROW_STEP, ArrowLeft: -ARROW_STEP, ArrowDown: -ARROW_STEP, PageUp: PAGE_STEP, PageDown: -PAGE_STEP };
      let time: number;
      if (e.key === 'Home') time = this.firstTime;
      else if (e.key === 'End') time = this.lastTime;
      else if (e.key in steps) time = Math.min(this.lastTime, Math.max(this.firstTime, roundTime(this.time + steps[e.key])));
      else return;
      e.preventDefault(); // the slider's key, not the editor's shortcut
      this.handlers.seek(time);
    });
  }

  private relabel(): void {
    this.startButton.title = this.localizer.t('timeline.start') + ' (Home)';
    this.endButton.title = this.localizer.t('timeline.end') + ' (End)';
    this.root.setAttribute('aria-label', this.localizer.t('timeline.label'));
    this.ruler.setAttribute('aria-label', this.localizer.t('timeline.playhead'));
    this.relabelPlay();
    this.layout(); // the markers' names and the readout
  }

  private relabelPlay(): void {
    this.playButton.replaceChildren(icon(this.playing ? 'pause' : 'play'));
    this.playButton.title = this.localizer.t(this.playing ? 'timeline.pause' : 'timeline.play') + ' (Space)';
    this.playButton.classList.toggle('playing', this.playing);
  }
}

import type { CompiledTrack } from '../../core/Core';
import { ContinuityScratch, orientationContinuityAt, positionContinuityAt, type Continuity } from '../../core/continuity';
import { ORIENTATION_METHODS, POSITION_METHODS, type OrientationMethod, type PositionMethod, type TangentMode } from '../../core/types';
import { shownMethods, type MethodTracks } from '../../scene/MethodTracks';
import { BESIDE_TANGENTS_STYLE, NAIVE_SLERP_STYLE, ORIENTATION_STYLES, POSITION_STYLES, type MethodStyle } from '../../scene/methodStyles';
import { weightText } from '../../scene/weightText';
import type { PlotId, TeachFields } from '../../state/TeachState';
import { button, element } from '../dom';
import { PanelHeader } from '../PanelHeader';
import { MotionPlot, type PlotMark, type PlotSeries } from './MotionPlot';
import { ACCELERATION, ANGULAR_VELOCITY, fillMagnitude, fillPosition, magnitudeAt, MotionTimeline, VELOCITY } from './motionSeries';
import type { Localizer, StringId } from '../strings';
import type { NaiveSlerp } from './NaiveSlerp';

export type { PlotId };
const PLOT_IDS: readonly PlotId[] = ['position', 'speed', 'acceleration', 'angular'];
const TITLES: Readonly<Record<PlotId, StringId>> = {
  position: 'plots.position', speed: 'plots.speed', acceleration: 'plots.acceleration', angular: 'plots.angular',
};
/** About this many samples over the whole track: cheap enough to redo on every step of a drag. */
const SAMPLES = 320;
const DEGREES = 180 / Math.PI;
/** x, y, z in the triads' red, green, blue, told apart by dash too. */
const AXES = [
  { label: 'x', css: '#ff6b6b', dash: [] },
  { label: 'y', css: '#5cd966', dash: [8, 4] },
  { label: 'z', css: '#5b9bff', dash: [2, 3] },
] as const;
/** Which continuities each plot marks: the jumps of its own quantity. */
const MARKED: Readonly<Record<PlotId, readonly Continuity[]>> = {
  position: ['C0', 'G1'], speed: ['C0', 'G1'], acceleration: ['C0', 'G1', 'C1'], angular: ['step', 'C0'],
};
/** A badge's words: what jumps there (on the angular plot, C0 is the angular velocity's jump). */
const MARK_WORDS: Readonly<Record<PlotMark['kind'], StringId>> = { C0: 'mark.velocity', G1: 'mark.speed', C1: 'mark.acceleration', step: 'mark.orientation' };
const PANEL_WIDTH = 360;
/** A coordinate of the path beside is plotted only where it differs from the track's by more than this. */
const BESIDE_TOLERANCE = 1e-6;

/**
 * The motion plots (uPlot): x, y, z; speed |p′|; acceleration |p″|; angular speed |ω| against time, from the
 * core's analytic derivatives. The playhead is a line on each; the keys are numbered k1, k2… over the top plot, with
 * a badge saying what jumps where the motion is only C0 (velocity), G1 (speed), C1 (acceleration) or steps. In
 * compare mode each shown method is its own series, in its colour and dash. An example may show only some plots;
 * the q and −q example adds naive slerp to the angular plot, with the dot product of the segment's keys.
 */
export class MotionPlots {
  readonly root = element('aside', 'teach-panel motion-plots');
  private readonly header: PanelHeader;
  private readonly legend = element('p', 'plot-legend');
  private readonly showAllButton: HTMLButtonElement;
  /** Under the angular plot in the q and −q example: the segment's dot product and what each slerp makes of it. */
  private readonly naiveNote = element('p', 'plot-note naive-note');
  private naive: NaiveSlerp | null = null;
  private naiveSegment = -1;
  private readonly plots: Readonly<Record<PlotId, MotionPlot>>;
  private readonly timeline = new MotionTimeline();
  private readonly buffers = new Map<string, Float64Array>();
  private readonly scratch = new ContinuityScratch();
  private current: CompiledTrack | null = null;
  private readonly pose = new Float64Array(16);
  /** The position plot's legend as last set (it changes only with the path beside). */
  private positionLegend = '';

  constructor(parent: HTMLElement, private readonly localizer: Localizer, handlers: { seek(time: number): void; close(): void; showAll(): void }) {
    this.header = new PanelHeader('teach-panel', handlers.close);
    this.root.append(this.header.root);
    const body = element('div', 'motion-plot-list');
    this.showAllButton = button('plots-show-all', handlers.showAll);
    this.showAllButton.hidden = true;
    this.root.append(body, this.legend, this.showAllButton);
    const plot = (zeroBased: boolean) => new MotionPlot(body, { zeroBased, seek: handlers.seek });
    this.plots = { position: plot(false), speed: plot(true), acceleration: plot(true), angular: plot(true) };
    this.naiveNote.hidden = true;
    this.plots.angular.root.append(this.naiveNote);
    this.root.hidden = true;
    parent.append(this.root);
    for (const id of PLOT_IDS) this.plots[id].setWidth(PANEL_WIDTH - 24);
    localizer.bind(() => this.relabel());
  }

  get visible(): boolean {
    return !this.root.hidden;
  }

  setVisible(visible: boolean): void {
    this.root.hidden = !visible;
  }

  /** Recomputes every shown plot for the current keys and the shown methods (after an edit or a switch); `naive` adds naive slerp. */
  update(tracks: MethodTracks, fields: TeachFields, naive: NaiveSlerp | null): void {
    const shown = fields.shownPlots ?? PLOT_IDS;
    const top = PLOT_IDS.find((id) => shown.includes(id));
    for (const id of PLOT_IDS) {
      this.plots[id].setShown(shown.includes(id));
      this.plots[id].setNumbered(id === top);
    }
    this.showAllButton.hidden = fields.shownPlots === null;
    this.naive = naive;
    this.naiveSegment = -1;
    this.naiveNote.hidden = naive === null;
    const track = tracks.current;
    const times = track.keys.map((k) => k.time);
    this.timeline.build(times, SAMPLES);
    const { x, count } = this.timeline;
    const current = tracks.currentCompiled;
    this.current = current;

    const axes = AXES.map((a) => this.buffer(`axis:${a.label}`));
    fillPosition(current, this.timeline, axes);
    const coordinates: PlotSeries[] = AXES.map((a, i) => ({ label: a.label, css: a.css, dash: a.dash, width: 2, values: axes[i] }));
    if (fields.besideTangents !== null) coordinates.push(...this.besideCoordinates(tracks, fields.besideTangents, axes));
    this.setPositionLegend(coordinates);
    this.plots.position.setData(x, count, coordinates, times, this.marks('position', current, times));

    const positions = fields.compare ? shownOrNot(POSITION_METHODS, fields.hiddenPositions, track.position) : [track.position];
    const orientations = fields.compare ? shownOrNot(ORIENTATION_METHODS, fields.hiddenOrientations, track.orientation) : [track.orientation];
    const perMethod = <M extends string>(id: PlotId, methods: readonly M[], styles: Readonly<Record<M, MethodStyle>>, compiled: (m: M) => CompiledTrack, part: number, scale: number, currentMethod: M): PlotSeries[] =>
      methods.map((m) => ({
        // One series alone is solid; in a comparison each method has its dash, as on its path.
        label: m, css: styles[m].css, dash: methods.length > 1 ? styles[m].plotDash : [], width: m === currentMethod ? 3 : 1.75,
        values: fillMagnitude(compiled(m), this.timeline, part, scale, this.buffer(`${id}:${m}`)),
      }));
    const byPosition = (m: PositionMethod) => tracks.position(m);
    const byOrientation = (m: OrientationMethod) => tracks.orientation(m);
    this.plots.speed.setData(x, count, perMethod('speed', positions, POSITION_STYLES, byPosition, VELOCITY, 1, track.position), times, this.marks('speed', current, times));
    this.plots.acceleration.setData(x, count, perMethod('acceleration', positions, POSITION_STYLES, byPosition, ACCELERATION, 1, track.position), times, this.marks('acceleration', current, times));
    const angular = perMethod('angular', orientations, ORIENTATION_STYLES, byOrientation, ANGULAR_VELOCITY, DEGREES, track.orientation);
    if (naive) {
      const values = this.buffer('angular:slerp-naive');
      for (let k = 0; k < count; k++) values[k] = DEGREES * naive.angularSpeed(x[k], this.timeline.left[k] === 1);
      angular.push({ label: 'slerp-naive', css: NAIVE_SLERP_STYLE.css, dash: NAIVE_SLERP_STYLE.plotDash, width: 2.5, values });
    }
    this.plots.angular.setData(x, count, angular, times, this.marks('angular', current, times));
  }

  /** The coordinates of the Hermite path with `tangents` that differ from the track's `axes` (the others would hide under them). */
  private besideCoordinates(tracks: MethodTracks, tangents: TangentMode, axes: readonly Float64Array[]): PlotSeries[] {
    const other = AXES.map((a) => this.buffer(`beside:${a.label}`));
    fillPosition(tracks.hermite(tangents), this.timeline, other);
    const name = this.localizer.t(`tangents.${tangents}`);
    return AXES.flatMap((a, i) => (differs(axes[i], other[i], this.timeline.count)
      ? [{ label: this.localizer.t('plots.besideAxis', { axis: a.label, tangents: name }), css: BESIDE_TANGENTS_STYLE.css, dash: BESIDE_TANGENTS_STYLE.plotDash, width: 2, values: other[i] }]
      : []));
  }

  private setPositionLegend(series: readonly PlotSeries[]): void {
    const key = series.map((s) => s.label).join('|');
    if (key === this.positionLegend) return;
    this.positionLegend = key;
    this.plots.position.setLegend(series);
  }

  /** Moves the playheads and shows the current method's values at `time`. */
  setTime(time: number): void {
    this.noteNaive(time);
    for (const id of PLOT_IDS) this.plots[id].setTime(time);
    const c = this.current;
    if (!c) return;
    const pose = c.sample(time, this.pose);
    this.plots.position.setReadout(`${pose[12].toFixed(2)}, ${pose[13].toFixed(2)}, ${pose[14].toFixed(2)}`);
    this.plots.speed.setReadout(magnitudeAt(c, time, VELOCITY, 1).toFixed(2));
    this.plots.acceleration.setReadout(magnitudeAt(c, time, ACCELERATION, 1).toFixed(2));
    this.plots.angular.setReadout(`${magnitudeAt(c, time, ANGULAR_VELOCITY, DEGREES).toFixed(0)}°/s`);
  }

  /** Each plot's series and badges, and the naive slerp note (for the test hook). */
  describe(): Record<PlotId, ReturnType<MotionPlot['describe']>> & { naiveNote: string | null } {
    const plots = Object.fromEntries(PLOT_IDS.map((id) => [id, this.plots[id].describe()])) as Record<PlotId, ReturnType<MotionPlot['describe']>>;
    return { ...plots, naiveNote: this.naiveNote.hidden ? null : this.naiveNote.textContent };
  }

  /** Writes the dot product of the keys of the segment under `time`, and what each slerp turns (only when the segment changes). */
  private noteNaive(time: number): void {
    const naive = this.naive;
    if (!naive || naive.segmentCount === 0) return;
    const i = naive.segmentAt(time);
    if (i === this.naiveSegment) return;
    this.naiveSegment = i;
    const t = this.localizer.t.bind(this.localizer);
    const dot = naive.dot(i);
    const degrees = (radians: number) => (radians * DEGREES).toFixed(0);
    const keys = { a: i + 1, b: i + 2 };
    const head = t('naive.dot', { ...keys, dot: weightText(dot) });
    const tail = dot < 0 ? t('naive.long', { ...keys, naive: degrees(naive.turn(i)), short: degrees(naive.shortestTurn(i)) }) : t('naive.short', { short: degrees(naive.shortestTurn(i)) });
    this.naiveNote.textContent = `${head} — ${tail}`;
    this.naiveNote.classList.toggle('negative', dot < 0);
  }

  /** The badges of plot `id`: the current track's continuity at each inner key, where it is one this plot shows. */
  private marks(id: PlotId, track: CompiledTrack, times: readonly number[]): PlotMark[] {
    const marks: PlotMark[] = [];
    for (let i = 1; i < times.length - 1; i++) {
      const kind = id === 'angular' ? orientationContinuityAt(track, times[i], this.scratch) : positionContinuityAt(track, times[i], this.scratch);
      if (kind === 'C2' || !MARKED[id].includes(kind)) continue;
      const words = id === 'angular' && kind === 'C0' ? 'mark.angular' : MARK_WORDS[kind];
      marks.push({ time: times[i], kind, text: this.localizer.t(words), short: kind === 'step' ? this.localizer.t('mark.step') : kind });
    }
    return marks;
  }

  /** A reused array of at least the timeline's length for series `key`. */
  private buffer(key: string): Float64Array {
    let b = this.buffers.get(key);
    if (!b || b.length < this.timeline.count) {
      b = new Float64Array(Math.max(this.timeline.count, 2 * (b?.length ?? 0)));
      this.buffers.set(key, b);
    }
    return b;
  }

  private relabel(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.header.relabel(t('plots.title'), t('plots.close'));
    this.legend.textContent = t('plots.legend');
    this.showAllButton.textContent = t('plots.showAll');
    this.naiveSegment = -1; // rewrite the note in the new language
    this.positionLegend = ''; // and the legend's names, at the next update
    for (const id of PLOT_IDS) this.plots[id].setTitle(t(TITLES[id]));
  }
}

function differs(a: Float64Array, b: Float64Array, count: number): boolean {
  for (let k = 0; k < count; k++) if (Math.abs(a[k] - b[k]) > BESIDE_TOLERANCE) return true;
  return false;
}

/** The shown methods of a comparison; the current one alone when every method is hidden. */
function shownOrNot<M extends string>(all: readonly M[], hidden: readonly M[], current: M): M[] {
  const shown = shownMethods(all, hidden);
  return shown.length > 0 ? shown : [current];
}

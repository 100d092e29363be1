import type { CompiledTrack } from '../../core/Core';
import { ContinuityScratch, orientationContinuityAt, positionContinuityAt, type Continuity } from '../../core/continuity';
import { ORIENTATION_METHODS, POSITION_METHODS, type OrientationMethod, type PositionMethod } from '../../core/types';
import { shownMethods, type MethodTracks } from '../../scene/MethodTracks';
import { ORIENTATION_STYLES, POSITION_STYLES, type MethodStyle } from '../../scene/methodStyles';
import type { TeachFields } from '../../state/TeachState';
import { button, element } from '../dom';
import { MotionPlot, type PlotMark, type PlotSeries } from './MotionPlot';
import { ACCELERATION, ANGULAR_VELOCITY, fillMagnitude, fillPosition, magnitudeAt, MotionTimeline, VELOCITY } from './motionSeries';
import type { Localizer, StringId } from '../strings';

export type PlotId = 'position' | 'speed' | 'acceleration' | 'angular';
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
const PANEL_WIDTH = 360;

/**
 * The motion plots (uPlot): x, y, z; speed |p′|; acceleration |p″|; angular speed |ω| against time, from the
 * core's analytic derivatives. The playhead is a line on each; the keys are marked, with a badge where the
 * motion is only C0 (velocity jumps), G1 (speed jumps), C1 (acceleration jumps) or steps. In compare mode each
 * shown method is its own series, in its colour and dash.
 */
export class MotionPlots {
  readonly root = element('aside', 'teach-panel motion-plots');
  private readonly heading = element('h2', 'teach-panel-title');
  private readonly closeButton: HTMLButtonElement;
  private readonly legend = element('p', 'plot-legend');
  private readonly plots: Readonly<Record<PlotId, MotionPlot>>;
  private readonly timeline = new MotionTimeline();
  private readonly buffers = new Map<string, Float64Array>();
  private readonly scratch = new ContinuityScratch();
  private current: CompiledTrack | null = null;
  private readonly pose = new Float64Array(16);

  constructor(parent: HTMLElement, private readonly localizer: Localizer, handlers: { seek(time: number): void; close(): void }) {
    this.closeButton = button('teach-panel-close', handlers.close);
    this.closeButton.textContent = '×';
    const header = element('header', 'teach-panel-header');
    header.append(this.heading, this.closeButton);
    this.root.append(header);
    const body = element('div', 'motion-plot-list');
    this.root.append(body, this.legend);
    const plot = (zeroBased: boolean, numbered: boolean) => new MotionPlot(body, { zeroBased, numbered, seek: handlers.seek });
    this.plots = { position: plot(false, true), speed: plot(true, false), acceleration: plot(true, false), angular: plot(true, false) };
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

  /** Recomputes every plot for the current keys and the shown methods (after an edit or a switch). */
  update(tracks: MethodTracks, fields: TeachFields): void {
    const track = tracks.current;
    const times = track.keys.map((k) => k.time);
    this.timeline.build(times, SAMPLES);
    const { x, count } = this.timeline;
    const current = tracks.currentCompiled;
    this.current = current;

    const axes = AXES.map((a) => this.buffer(`axis:${a.label}`));
    fillPosition(current, this.timeline, axes);
    this.plots.position.setData(x, count, AXES.map((a, i) => ({ label: a.label, css: a.css, dash: a.dash, width: 2, values: axes[i] })), times, this.marks('position', current, times));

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
    this.plots.angular.setData(x, count, perMethod('angular', orientations, ORIENTATION_STYLES, byOrientation, ANGULAR_VELOCITY, DEGREES, track.orientation), times, this.marks('angular', current, times));
  }

  /** Moves the playheads and shows the current method's values at `time`. */
  setTime(time: number): void {
    for (const id of PLOT_IDS) this.plots[id].setTime(time);
    const c = this.current;
    if (!c) return;
    const pose = c.sample(time, this.pose);
    this.plots.position.setReadout(`${pose[12].toFixed(2)}, ${pose[13].toFixed(2)}, ${pose[14].toFixed(2)}`);
    this.plots.speed.setReadout(magnitudeAt(c, time, VELOCITY, 1).toFixed(2));
    this.plots.acceleration.setReadout(magnitudeAt(c, time, ACCELERATION, 1).toFixed(2));
    this.plots.angular.setReadout(`${magnitudeAt(c, time, ANGULAR_VELOCITY, DEGREES).toFixed(0)}°/s`);
  }

  /** Each plot's series and badges (for the test hook). */
  describe(): Record<PlotId, ReturnType<MotionPlot['describe']>> {
    return Object.fromEntries(PLOT_IDS.map((id) => [id, this.plots[id].describe()])) as Record<PlotId, ReturnType<MotionPlot['describe']>>;
  }

  /** The badges of plot `id`: the current track's continuity at each inner key, where it is one this plot shows. */
  private marks(id: PlotId, track: CompiledTrack, times: readonly number[]): PlotMark[] {
    const marks: PlotMark[] = [];
    for (let i = 1; i < times.length - 1; i++) {
      const kind = id === 'angular' ? orientationContinuityAt(track, times[i], this.scratch) : positionContinuityAt(track, times[i], this.scratch);
      if (kind !== 'C2' && MARKED[id].includes(kind)) marks.push({ time: times[i], kind, text: kind === 'step' ? this.localizer.t('mark.step') : kind });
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
    this.heading.textContent = t('plots.title');
    this.closeButton.title = t('plots.close');
    this.closeButton.setAttribute('aria-label', t('plots.close'));
    this.legend.textContent = t('plots.legend');
    for (const id of PLOT_IDS) this.plots[id].setTitle(t(TITLES[id]));
  }
}

/** The shown methods of a comparison; the current one alone when every method is hidden. */
function shownOrNot<M extends string>(all: readonly M[], hidden: readonly M[], current: M): M[] {
  const shown = shownMethods(all, hidden);
  return shown.length > 0 ? shown : [current];
}

import 'virtual:strings/inspector'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import type { InspectorSnapshot } from '../../app/hookSnapshots';
import { ReferenceTrack } from '../../core/ReferenceTrack';
import type { Track } from '../../core/types';
import { formatSample, referenceSamplesCsv, sampleStepProblem } from '../../homework/referenceSamplesCsv';
import { createTrace, traceUpdateModelMat, type UpdateModelMatTrace } from '../../homework/updateModelMatTrace';
import { CopyField } from '../document/CopyField';
import { downloadBlob } from '../document/DocumentFileIo';
import { button, element } from '../dom';
import { PanelHeader } from '../PanelHeader';
import type { Localizer } from '../strings';
import { fixed, formatVector, panelLines, setText, writeLine, type PanelLine } from './panelLines';
import '../teaching/teaching.css';
import './homework.css';

export interface InspectorDeps {
  readonly localizer: Localizer;
  close(): void;
  /** A message for the user (a refused step). */
  notify(text: string): void;
}

const DEGREES = 180 / Math.PI;
const CSV_NAME = 'reference-samples.csv';
const WEIGHT_NAMES: Readonly<Record<Track['position'], readonly string[]>> = {
  linear: ['1 − s', 's'],
  hermite: ['H0', 'H1', 'h0', 'h1'],
  bezier: ['X0', 'X1', 'X2', 'X3'],
  bspline: ['X0', 'X1', 'X2', 'X3'],
  'bspline-interpolating': ['X0', 'X1', 'X2', 'X3'],
};

/**
 * What UpdateModelMat computes at the playhead, in the sample program's names: seg_no and s (bezier_seg_no and the
 * group's s), the points and basis weights, p; q0, q1, their dot product, θ and the slerp weights, q; and the
 * float mat[16] it must write, with Copy. A CSV of reference samples every Δ seconds can be saved.
 */
export class InspectorPanel {
  readonly root = element('aside', 'teach-panel inspector-panel');
  private readonly header: PanelHeader;
  private readonly timeLine = element('p', 'insp-time');
  private readonly note = element('p', 'insp-note');
  private readonly timingNote = element('p', 'insp-note');
  private readonly segmentHeading = element('h3', 'insp-heading');
  private readonly positionHeading = element('h3', 'insp-heading');
  private readonly orientationHeading = element('h3', 'insp-heading');
  private readonly matHeading = element('h3', 'insp-heading');
  private readonly segment: PanelLine[];
  private readonly position: PanelLine[];
  private readonly orientation: PanelLine[];
  private readonly matCells: HTMLElement[] = [];
  private readonly copy: CopyField;
  private readonly stepLabel = element('label', 'insp-step');
  private readonly stepText = element('span');
  private readonly stepInput = element('input', 'insp-step-input');
  private readonly csvButton: HTMLButtonElement;
  private readonly trace = createTrace();
  private reference: ReferenceTrack | null = null;
  /** The track with its timing, for the curve time it maps the playhead to (null: the keys' own timing). */
  private timed: ReferenceTrack | null = null;
  private shownTrack: Track | null = null;
  private shownTime = NaN;

  constructor(parent: HTMLElement, private readonly deps: InspectorDeps) {
    this.header = new PanelHeader('teach-panel', deps.close);
    const segment = element('div', 'insp-block');
    const position = element('div', 'insp-block');
    const orientation = element('div', 'insp-block');
    this.segment = panelLines(segment, 4);
    this.position = panelLines(position, 5);
    this.orientation = panelLines(orientation, 7);
    const grid = element('div', 'insp-mat');
    // Drawn as the matrix reads (row r, column c); each cell names its place in the array, mat[4c + r].
    for (let r = 0; r < 4; r++) {
      for (let c = 0; c < 4; c++) {
        const cell = element('span', 'insp-mat-cell');
        cell.dataset.index = String(4 * c + r);
        this.matCells[4 * c + r] = cell;
        grid.append(cell);
      }
    }
    this.copy = new CopyField(deps.localizer, false, 'inspector.copyLabel');
    this.copy.root.classList.add('insp-copy');
    this.stepInput.type = 'number';
    this.stepInput.min = '0.001';
    this.stepInput.step = '0.01';
    this.stepInput.value = '0.1';
    this.stepInput.inputMode = 'decimal';
    this.stepLabel.append(this.stepText, this.stepInput);
    this.csvButton = button('hw-button insp-csv', () => this.saveCsv());
    const csv = element('div', 'insp-csv-row');
    csv.append(this.stepLabel, this.csvButton);
    this.root.append(this.header.root, this.timeLine, this.timingNote, this.note, this.segmentHeading, segment, this.positionHeading, position,
      this.orientationHeading, orientation, this.matHeading, grid, this.copy.root, csv);
    // The panel is named by its title (two asides are open at once).
    this.header.heading.id = 'inspector-title';
    this.root.setAttribute('aria-labelledby', this.header.heading.id);
    this.root.hidden = true;
    parent.append(this.root);
    deps.localizer.bind(() => this.relabel());
  }

  get visible(): boolean {
    return !this.root.hidden;
  }

  setVisible(visible: boolean): void {
    this.root.hidden = !visible;
    this.shownTime = NaN;
  }

  /** Shows the computation for `track` at `time` (only what changed is rewritten). */
  update(track: Track, time: number): void {
    if (!this.visible || (track === this.shownTrack && time === this.shownTime)) return;
    if (track !== this.shownTrack) {
      // The lecture's UpdateModelMat has no timing: it is shown at the curve time the timing maps the playhead to.
      const { timing: _, ...lecture } = track;
      this.reference = new ReferenceTrack(lecture);
      const timed = track.timing ? new ReferenceTrack(track) : null;
      this.timed = timed?.warp ? timed : null;
    }
    this.shownTrack = track;
    this.shownTime = time;
    const curveTime = this.timed ? this.timed.curveTime(time) : time;
    const trace = traceUpdateModelMat(this.trace, this.reference!, curveTime);
    setText(this.timingNote, this.timed ? this.deps.localizer.t('inspector.timing', { t: fixed(time, 3), time: fixed(curveTime, 3) }) : '');
    this.timingNote.hidden = this.timed === null;
    this.showSegment(trace);
    this.showPosition(trace);
    this.showOrientation(trace);
    this.showMatrix(trace);
  }

  snapshot(): InspectorSnapshot {
    const t = this.trace;
    return {
      visible: this.visible, time: t.time, segNo: t.segNo, s: t.s, bezierSegNo: t.bezierSegNo, bezierS: t.bezierS,
      pointIndex: Array.from(t.pointIndex.subarray(0, t.pointCount)), weights: Array.from(t.weights.subarray(0, t.pointCount)),
      p: Array.from(t.p), q: Array.from(t.q), dot: t.dot, theta: t.theta, mat: Array.from(t.mat), copyText: this.copy.value,
    };
  }

  private showSegment(t: UpdateModelMatTrace): void {
    const l = this.deps.localizer;
    const i = t.segNo;
    setText(this.timeLine, `time = ${fixed(t.time, 3)}`);
    const single = t.keyCount === 1;
    const note = single ? l.t('inspector.oneKey') : t.clamped === 'before' ? l.t('inspector.before') : t.clamped === 'after' ? l.t('inspector.after') : '';
    setText(this.note, note);
    this.note.hidden = note === '';
    if (single) {
      writeLine(this.segment[0], 'seg_no = 0');
      for (let k = 1; k < 4; k++) writeLine(this.segment[k], '');
      return;
    }
    writeLine(this.segment[0], `seg_no = ${i}`, l.t('inspector.keys', { a: i + 1, b: i + 2 }));
    writeLine(this.segment[1], `s = (time − keyframes[${i}].time) / (keyframes[${i + 1}].time − keyframes[${i}].time)`, `= ${fixed(t.s, 4)}`);
    if (t.bezierSegNo >= 0) {
      const first = t.pointIndex[0];
      const last = t.pointIndex[t.pointCount - 1];
      writeLine(this.segment[2], `bezier_seg_no = floor(seg_no / 3) = ${t.bezierSegNo}`, l.t('inspector.keys', { a: first + 1, b: last + 1 }));
      writeLine(this.segment[3], `s = (time − keyframes[${first}].time) / (keyframes[${last}].time − keyframes[${first}].time)`, `= ${fixed(t.bezierS, 4)}`);
    } else {
      writeLine(this.segment[2], '');
      writeLine(this.segment[3], '');
    }
  }

  private showPosition(t: UpdateModelMatTrace): void {
    const l = this.deps.localizer;
    setText(this.positionHeading, `${l.t('inspector.position')}: ${l.t(`position.${t.position}`)}`);
    const names = WEIGHT_NAMES[t.position];
    for (let k = 0; k < 4; k++) {
      if (k >= t.pointCount) {
        writeLine(this.position[k], '');
        continue;
      }
      writeLine(this.position[k], this.pointName(t, k), formatVector(t.points, 3, 3 * k, 3), `${t.keyCount === 1 ? '' : `${names[k]} = `}${fixed(t.weights[k], 4)}`);
    }
    writeLine(this.position[4], 'p', formatVector(t.p, 3));
  }

  /** What point k of the formula is, in the sample program's terms. */
  private pointName(t: UpdateModelMatTrace, k: number): string {
    const index = t.pointIndex[k];
    if (t.position === 'hermite' && k >= 2) return t.tangentScale === 1 ? `v${k - 2}` : `v${k - 2} · d`;
    const bspline = t.position === 'bspline' || t.position === 'bspline-interpolating';
    const point = (j: number) => (t.position === 'bspline-interpolating' ? `C[${j}]` : `keyframes[${j}].pos`);
    if (bspline && index < 0) return `p${k} = 2·${point(0)} − ${point(1)}`;
    if (bspline && index >= t.keyCount) return `p${k} = 2·${point(t.keyCount - 1)} − ${point(t.keyCount - 2)}`;
    return `p${k} = ${point(index)}`;
  }

  private showOrientation(t: UpdateModelMatTrace): void {
    const l = this.deps.localizer;
    setText(this.orientationHeading, `${l.t('inspector.orientation')}: ${l.t(`orientation.${t.orientation}`)}`);
    const lines = this.orientation;
    const i = t.segNo;
    const euler = (e: Float64Array) => `${formatVector(scaled(e, DEGREES), 2)}°`;
    let n = 0;
    const write = (name: string, value = '', weight = '') => writeLine(lines[n++], name, value, weight);
    if (t.keyCount === 1 || t.orientation === 'none') {
      write(`q = keyframes[${t.keyCount === 1 ? 0 : t.heldKey}].ori`, formatVector(t.q, 4));
    } else if (t.orientation === 'squad') {
      write(l.t('inspector.notLecture'));
      write('q', formatVector(t.q, 4));
    } else if (t.orientation === 'euler') {
      const order = this.reference?.eulerOrder ?? '';
      write(`e0 = keyframes[${i}].ori (${order})`, euler(t.euler0));
      write(`e1 = keyframes[${i + 1}].ori (${order})`, euler(t.euler1));
      write('e = (1 − s)·e0 + s·e1', euler(t.euler));
      write('q', formatVector(t.q, 4));
    } else {
      write(`q0 = keyframes[${i}].ori`, formatVector(t.q0, 4));
      write(`q1 = keyframes[${i + 1}].ori`, formatVector(t.q1, 4));
      write('q0 · q1', fixed(t.dot, 4), t.dot < 0 ? l.t('inspector.negated') : '');
      write('θ = acos(|q0 · q1|)', `${fixed(t.theta * DEGREES, 3)}°`);
      write('w0 = sin((1 − s)θ) / sin θ', fixed(t.w0, 4));
      write('w1 = sin(sθ) / sin θ', fixed(t.w1, 4));
      write(t.dot < 0 ? 'q = w0·q0 − w1·q1' : 'q = w0·q0 + w1·q1', formatVector(t.q, 4));
    }
    while (n < lines.length) write('');
  }

  private showMatrix(t: UpdateModelMatTrace): void {
    for (let k = 0; k < 16; k++) setText(this.matCells[k], fixed(t.mat[k], 4));
    let text = 'float mat[16] = { ';
    for (let k = 0; k < 16; k++) text += `${k ? ', ' : ''}${formatSample(Math.fround(t.mat[k]))}f`;
    text += ' };';
    if (this.copy.value !== text) this.copy.setValue(text);
  }

  private saveCsv(): void {
    const l = this.deps.localizer;
    const track = this.shownTrack;
    if (!track || !this.reference) return;
    const step = Number(this.stepInput.value);
    const times = this.reference.times;
    const problem = sampleStepProblem(times[0], times[times.length - 1], step);
    if (problem) {
      this.deps.notify(l.t(`inspector.step.${problem}`, { value: this.stepInput.value }));
      return;
    }
    downloadBlob(new Blob([referenceSamplesCsv(this.reference, step)], { type: 'text/csv' }), CSV_NAME);
  }

  private relabel(): void {
    const t = this.deps.localizer.t.bind(this.deps.localizer);
    this.header.relabel(t('inspector.title'), t('inspector.close'));
    this.segmentHeading.textContent = t('inspector.segment');
    this.matHeading.textContent = t('inspector.mat');
    this.stepText.textContent = t('inspector.step');
    this.csvButton.textContent = t('inspector.csv');
    this.shownTime = NaN; // the words in the lines
    if (this.shownTrack) this.update(this.shownTrack, this.trace.time);
  }
}

const scratch = new Float64Array(3);

/** v × k into a shared scratch (read at once). */
function scaled(v: Float64Array, k: number): Float64Array {
  for (let c = 0; c < 3; c++) scratch[c] = v[c] * k;
  return scratch;
}

import 'virtual:strings/homework'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import type { HomeworkSnapshot } from '../../app/hookSnapshots';
import type { Track } from '../../core/types';
import { diagnoseHomework } from '../../homework/diagnoseHomework';
import {
  ANGLE_TOLERANCE_DEG, HomeworkParseError, MAX_OUTPUT_CHARS, POSITION_TOLERANCE, type DiagnosisCode, type HomeworkOutput, type HomeworkReport,
} from '../../homework/homeworkTypes';
import { parseHomeworkOutput } from '../../homework/outputParser';
import { studentPosition, studentQuaternion } from '../../homework/studentPose';
import { StudentOverlay } from '../../scene/StudentOverlay';
import { DocumentFilePicker } from '../document/DocumentFileIo';
import type { StudioScene } from '../../scene/StudioScene';
import type { DocumentStore } from '../../state/document/DocumentStore';
import { button, element, formatSeconds } from '../dom';
import { PanelHeader } from '../PanelHeader';
import { isStringId, type Localizer, type StringId } from '../strings';
import { MotionPlot } from '../teaching/MotionPlot';
import { panelLines, setText, writeLine, type PanelLine } from './panelLines';
import '../teaching/teaching.css';
import './homework.css';
import { errorDetail } from '../../core/errorDetail';

export interface HomeworkPanelDeps {
  readonly store: DocumentStore;
  readonly scene: StudioScene;
  readonly localizer: Localizer;
  notify(text: string, kind: 'error' | 'info'): void;
  seek(time: number): void;
  /** Opens the keys for the C++ program. */
  exportKeys(): void;
  close(): void;
}

/** The student's colour on the plots (as their path in the 3D view). */
const STUDENT_CSS = '#ff4fd8';
const TOLERANCE_CSS = '#a5b0c2';
const PLOT_WIDTH = 330;
/** After an edit, the output is diagnosed again once the document has been still this long (a drag is many edits). */
const REDIAGNOSE_MS = 250;
/** How many wrong segments are listed by number. */
const LISTED_SEGMENTS = 12;
/** Words for a parametrised code's parameter: the method's name. */
const PARAMETER_WORDS: Readonly<Record<string, (value: string) => StringId>> = {
  'hermite-tangents': (v) => `tangents.${v}` as StringId,
  'position-method': (v) => `position.${v}` as StringId,
  'orientation-method': (v) => `orientation.${v}` as StringId,
};

/**
 * The check of a program's output (「レポートの確認」): open or drop the file that UpdateModelMat's lines went to; it is
 * compared with the current keys and methods and with a catalogue of mistakes. Shows the figures, the diagnosis in
 * words, the errors over time and, in the 3D view, the student's path and object beside the right ones. A file
 * that is not an output is refused with the line that is wrong, and nothing else changes.
 */
export class HomeworkPanel {
  readonly root = element('aside', 'teach-panel homework-panel');
  private readonly header: PanelHeader;
  private readonly intro = element('p', 'hw-intro');
  private readonly openButton: HTMLButtonElement;
  private readonly exportButton: HTMLButtonElement;
  private readonly picker: DocumentFilePicker;
  private readonly fileLine = element('p', 'hw-file');
  /** What a long read or diagnosis is doing (200,000 lines take seconds). */
  private readonly status = element('p', 'hw-status');
  private readonly results = element('div', 'hw-results');
  private readonly figures: PanelLine[];
  private readonly tolerance = element('p', 'hw-tolerance');
  private readonly diagnosisHeading = element('h3', 'insp-heading');
  private readonly diagnosis = element('ol', 'hw-diagnosis');
  private readonly positionPlot: MotionPlot;
  private readonly anglePlot: MotionPlot;
  private readonly overlay = new StudentOverlay();
  private output: HomeworkOutput | null = null;
  private fileName = '';
  private report: HomeworkReport | null = null;
  private reportTrack: Track | null = null;
  private timer = 0;
  private model: unknown = null;
  private shownTime = NaN;
  private readonly p = new Float64Array(3);
  private readonly q = new Float64Array(4);

  constructor(parent: HTMLElement, private readonly deps: HomeworkPanelDeps) {
    this.header = new PanelHeader('teach-panel', deps.close);
    this.picker = new DocumentFilePicker(this.root, (file) => void this.openFile(file), '.txt,.csv,.dat,.out,text/plain,text/csv');
    this.openButton = button('hw-button homework-open', () => this.picker.open());
    this.exportButton = button('hw-button homework-export', () => deps.exportKeys());
    const figures = element('div', 'insp-block');
    this.figures = panelLines(figures, 5);
    const plots = element('div', 'hw-plots');
    const plot = () => new MotionPlot(plots, { zeroBased: true, numbered: true, seek: deps.seek });
    this.positionPlot = plot();
    this.anglePlot = plot();
    for (const p of [this.positionPlot, this.anglePlot]) p.setWidth(PLOT_WIDTH);
    this.results.append(this.fileLine, figures, this.tolerance, this.diagnosisHeading, this.diagnosis, plots);
    this.results.hidden = true;
    this.root.append(this.header.root, this.intro, this.exportButton, this.openButton, this.status, this.results);
    this.root.hidden = true;
    this.status.setAttribute('role', 'status');
    this.status.hidden = true;
    this.header.heading.id = 'homework-title';
    this.root.setAttribute('aria-labelledby', this.header.heading.id);
    parent.append(this.root);

    const stage = deps.scene.stage;
    stage.scene.add(this.overlay.root);
    stage.onResize((w, h) => this.overlay.setResolution(w, h));
    const { width, height } = stage.renderer.domElement.getBoundingClientRect();
    this.overlay.setResolution(width, height);
    deps.store.subscribe(() => this.documentChanged());
    deps.localizer.bind(() => this.relabel());
  }

  get visible(): boolean {
    return !this.root.hidden;
  }

  setVisible(visible: boolean): void {
    this.root.hidden = !visible;
    this.overlay.setVisible(visible && this.output !== null);
    this.shownTime = NaN;
    this.deps.scene.stage.invalidate();
  }

  /**
   * Reads `file` as a program's output, checks it and shows the panel; a file that is not one is refused with a
   * message and nothing changes (false).
   */
  async openFile(file: File): Promise<boolean> {
    const l = this.deps.localizer;
    let output: HomeworkOutput;
    try {
      if (file.size > MAX_OUTPUT_CHARS) throw new HomeworkParseError('tooLarge', 0);
      const text = await file.text();
      await this.busy('homework.reading');
      output = parseHomeworkOutput(text);
    } catch (error) {
      this.deps.notify(l.t('homework.readFailed', { name: file.name, reason: parseErrorText(l, error) }), 'error');
      return false;
    } finally {
      this.status.hidden = true;
    }
    this.output = output;
    this.fileName = file.name;
    this.overlay.setPath(output.lines, (out, offset, i) => {
      studentPosition(this.p, output, i);
      out[offset] = this.p[0];
      out[offset + 1] = this.p[1];
      out[offset + 2] = this.p[2];
    });
    await this.diagnose();
    this.overlay.setVisible(this.visible);
    this.shownTime = NaN;
    this.deps.scene.stage.invalidate();
    return true;
  }

  /** The ghost at the playhead, the plots' playhead; once per frame. */
  frame(_track: Track, time: number): void {
    this.followModel();
    const output = this.output;
    if (!output || !this.visible || time === this.shownTime) return;
    this.shownTime = time;
    const line = nearestLine(output.times, time);
    this.overlay.setPose(studentPosition(this.p, output, line), studentQuaternion(this.q, output, line));
    this.positionPlot.setTime(time);
    this.anglePlot.setTime(time);
    this.deps.scene.stage.invalidate();
  }

  snapshot(): HomeworkSnapshot | null {
    const r = this.report;
    if (!r) return null;
    return {
      lines: r.lines, maxPositionError: r.maxPositionError, maxAngleErrorDeg: r.maxAngleErrorDeg,
      firstDeviationTime: r.firstDeviationTime, diagnosis: [...r.diagnosis], wrongSegments: [...r.wrongSegments],
      student: this.overlay.describe(),
    };
  }

  /** An edit: diagnose again once the document is still (a committed edit, not every step of a drag). */
  private documentChanged(): void {
    if (!this.output || this.deps.store.document.track === this.reportTrack) return;
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => void this.diagnose(), REDIAGNOSE_MS);
  }

  private async diagnose(): Promise<void> {
    const output = this.output;
    if (!output) return;
    const track = this.deps.store.document.track;
    this.reportTrack = track;
    try {
      await this.busy('homework.diagnosing');
      this.report = diagnoseHomework(track, output);
    } catch (error) {
      this.deps.notify(this.deps.localizer.t('homework.diagnoseFailed', { detail: errorDetail(error) }), 'error');
      return;
    } finally {
      this.status.hidden = true;
    }
    this.showReport();
  }

  /** Says what is being done, and waits until the page has shown it (the work then blocks the page for a while). */
  private busy(id: 'homework.reading' | 'homework.diagnosing'): Promise<void> {
    setText(this.status, this.deps.localizer.t(id));
    this.status.hidden = false;
    return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
  }

  private showReport(): void {
    const r = this.report;
    const output = this.output;
    this.results.hidden = r === null;
    if (!r || !output) return;
    const l = this.deps.localizer;
    const t = l.t.bind(l);
    setText(this.fileLine, t('homework.file', { name: this.fileName, lines: r.lines }));
    writeLine(this.figures[0], t('homework.figure.lines'), String(r.lines));
    writeLine(this.figures[1], t('homework.figure.position'), percent(r.maxPositionError));
    writeLine(this.figures[2], t('homework.figure.angle'), `${significant(r.maxAngleErrorDeg)}°`);
    writeLine(this.figures[3], t('homework.figure.first'), r.firstDeviationTime === null ? t('homework.figure.none') : t('timeline.time', { t: formatSeconds(r.firstDeviationTime) }));
    const listed = r.wrongSegments.slice(0, LISTED_SEGMENTS).join(', ');
    const more = r.wrongSegments.length > LISTED_SEGMENTS ? ` … (${r.wrongSegments.length})` : '';
    writeLine(this.figures[4], t('homework.figure.segments'), r.wrongSegments.length === 0 ? t('homework.figure.none') : listed + more);
    setText(this.tolerance, t('homework.tolerance', { position: percent(POSITION_TOLERANCE), angle: `${ANGLE_TOLERANCE_DEG}°` }));
    this.diagnosis.replaceChildren(...r.explanations.map((e) => {
      const item = element('li', `hw-explanation${e.codes[0] === 'match' ? ' match' : ''}`);
      item.dataset.codes = e.codes.join(' ');
      for (const code of e.codes) item.append(element('p', 'hw-explanation-text', diagnosisWords(l, code)));
      return item;
    }));
    const keyTimes = this.deps.store.document.track.keys.map((k) => k.time);
    // In percent of the scene size and in degrees, each with its tolerance as a dashed line (so a match reads as
    // a line under it, and the axis has a scale).
    const n = output.lines;
    const series = (label: string, values: Float64Array, tolerance: number) => [
      { label, css: STUDENT_CSS, dash: [], width: 2, values },
      { label: 'tolerance', css: TOLERANCE_CSS, dash: [6, 4], width: 1.5, values: new Float64Array(n).fill(tolerance) },
    ];
    const percentError = r.positionError.map((e) => 100 * e);
    this.positionPlot.setData(output.times, n, series('position', percentError, 100 * POSITION_TOLERANCE), keyTimes, []);
    this.anglePlot.setData(output.times, n, series('angle', r.angleErrorDeg, ANGLE_TOLERANCE_DEG), keyTimes, []);
    this.shownTime = NaN;
  }

  /** Gives the ghost the shown model (a file was loaded, or the airplane came back). */
  private followModel(): void {
    const model = this.deps.scene.animated.root.children[0] ?? null;
    if (!model || model === this.model) return;
    this.model = model;
    this.overlay.setModel(model);
  }

  private relabel(): void {
    const t = this.deps.localizer.t.bind(this.deps.localizer);
    this.header.relabel(t('homework.title'), t('homework.close'));
    this.intro.textContent = t('homework.intro');
    this.openButton.textContent = t('homework.open');
    this.exportButton.textContent = t('menu.exportCpp');
    this.diagnosisHeading.textContent = t('homework.diagnosisTitle');
    this.positionPlot.setTitle(t('homework.plot.position'));
    this.anglePlot.setTitle(t('homework.plot.angle'));
    this.showReport();
  }
}

/** The words of diagnosis `code` (a parametrised one with its method, mode or order named). */
export function diagnosisWords(l: Localizer, code: DiagnosisCode): string {
  const [base, value = ''] = code.split(':');
  const id = `homework.diagnosis.${base}`;
  if (!isStringId(id)) return code;
  const word = PARAMETER_WORDS[base]?.(value);
  return l.t(id, { value, name: word && isStringId(word) ? l.t(word) : value });
}

/** Why a file is not an output, in words (the line it is about, where there is one). */
function parseErrorText(l: Localizer, error: unknown): string {
  if (error instanceof HomeworkParseError) {
    const id = `homework.parse.${error.code}`;
    if (isStringId(id)) return l.t(id, { line: error.line, detail: error.detail ?? '' });
    return error.message;
  }
  return errorDetail(error);
}

/** The sample whose time is nearest to `time` (times increase). */
function nearestLine(times: Float64Array, time: number): number {
  let lo = 0;
  let hi = times.length - 1;
  if (time <= times[0]) return 0;
  if (time >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= time) lo = mid;
    else hi = mid;
  }
  return time - times[lo] <= times[hi] - time ? lo : hi;
}

/** A fraction as a percentage with two significant digits. */
function percent(x: number): string {
  return `${significant(100 * x)} %`;
}

function significant(x: number): string {
  return x === 0 ? '0' : Number(x.toPrecision(2)).toString();
}

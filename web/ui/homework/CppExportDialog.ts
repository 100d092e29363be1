import 'virtual:strings/cppExport'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import type { Track } from '../../core/types';
import {
  cppKeyframes, cppOutputFunction, DEFAULT_OUTPUT_STEP, MIN_OUTPUT_STEP, outputSampleCount, outputStepProblem, plainKeys,
} from '../../homework/cppExport';
import { MAX_OUTPUT_LINES } from '../../homework/homeworkTypes';
import { CopyField } from '../document/CopyField';
import { Dialog } from '../document/Dialog';
import { element } from '../dom';
import type { Localizer, StringId } from '../strings';
import './cppExport.css';

/** A heading over a copyable text. */
function section(heading: HTMLElement, field: CopyField): HTMLElement {
  const box = element('section', 'cpp-section');
  box.append(heading, field.root);
  return box;
}

/**
 * The current keys for the lecture's sample program: the C++ that fills `keyframes`, the same keys as text, and
 * the function that writes UpdateModelMat's output every Δ seconds for the app to check; each with a Copy button.
 */
export class CppExportDialog {
  private readonly dialog: Dialog;
  private readonly intro = element('p', 'kf-dialog-text');
  private readonly keysHeading = element('h3', 'cpp-heading');
  private readonly plainHeading = element('h3', 'cpp-heading');
  private readonly outputHeading = element('h3', 'cpp-heading');
  private readonly stepText = element('span');
  private readonly step = element('input', 'kf-size cpp-step');
  private readonly stepNote = element('p', 'cpp-step-note');
  private readonly keys: CopyField;
  private readonly plain: CopyField;
  private readonly output: CopyField;
  private track: Track | null = null;

  constructor(parent: HTMLElement, private readonly localizer: Localizer) {
    this.dialog = new Dialog(parent, localizer, 'cpp.title', 'cpp-dialog');
    this.keys = new CopyField(localizer, true);
    this.plain = new CopyField(localizer, true);
    this.output = new CopyField(localizer, true);
    this.keys.field.classList.add('cpp-code');
    this.output.field.classList.add('cpp-code');
    this.step.type = 'number';
    this.step.min = String(MIN_OUTPUT_STEP);
    this.step.step = '0.01';
    this.step.value = String(DEFAULT_OUTPUT_STEP);
    this.step.addEventListener('input', () => this.updateOutput());
    this.stepNote.setAttribute('aria-live', 'polite');
    const stepLabel = element('label', 'kf-field');
    stepLabel.append(this.stepText, this.step);
    const outputBox = section(this.outputHeading, this.output);
    outputBox.insertBefore(stepLabel, this.output.root);
    outputBox.insertBefore(this.stepNote, this.output.root);
    const labelled: [CopyField, HTMLElement][] = [[this.keys, this.keysHeading], [this.plain, this.plainHeading], [this.output, this.outputHeading]];
    labelled.forEach(([field, heading], i) => {
      heading.id = `cpp-heading-${i}`;
      field.field.setAttribute('aria-labelledby', heading.id);
    });
    this.dialog.body.append(this.intro, section(this.keysHeading, this.keys), section(this.plainHeading, this.plain), outputBox);
    localizer.bind(() => this.relabel());
  }

  get isOpen(): boolean {
    return this.dialog.isOpen;
  }

  /** Opens with `track`'s keys. */
  open(track: Track): void {
    this.track = track;
    this.keys.setValue(cppKeyframes(track));
    this.plain.setValue(plainKeys(track));
    this.updateOutput();
    this.dialog.open();
  }

  /** The output function for the typed Δ; a Δ it cannot take is said under the field, and the last good function stays. */
  private updateOutput(): void {
    const track = this.track;
    if (!track) return;
    const step = this.step.value.trim() === '' ? NaN : Number(this.step.value);
    const problem = outputStepProblem(track, step);
    this.stepNote.classList.toggle('error', problem !== null);
    this.step.setAttribute('aria-invalid', String(problem !== null));
    const t = this.localizer.t.bind(this.localizer);
    if (problem) {
      this.stepNote.textContent = t(`cpp.step.${problem}` satisfies StringId, { min: MIN_OUTPUT_STEP, max: MAX_OUTPUT_LINES.toLocaleString('en') });
      return;
    }
    const keys = track.keys;
    this.stepNote.textContent = t('cpp.lines', { n: outputSampleCount(track, step), first: keys[0].time, last: keys[keys.length - 1].time });
    this.output.setValue(cppOutputFunction(track, step));
  }

  private relabel(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.intro.textContent = t('cpp.intro');
    this.keysHeading.textContent = t('cpp.keys');
    this.plainHeading.textContent = t('cpp.plain');
    this.outputHeading.textContent = t('cpp.output');
    this.stepText.textContent = t('cpp.step');
    this.updateOutput();
  }
}

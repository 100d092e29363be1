import 'virtual:strings/tcbFields'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import type { Track, Vec3 } from '../../core/types';
import type { Edit } from '../../state/document/Edit';
import type { DocumentStore } from '../../state/document/DocumentStore';
import { element } from '../dom';
import type { Localizer, StringId } from '../strings';
import { fieldText, typedNumber } from './KeyFields';

const VALUES: readonly { name: StringId; axis: number }[] = [
  { name: 'tcbFields.tension', axis: 0 },
  { name: 'tcbFields.continuity', axis: 1 },
  { name: 'tcbFields.bias', axis: 2 },
];

/** One value's controls; `axis` is its index in the key's tcb. */
type Row = { readonly slider: HTMLInputElement; readonly field: HTMLInputElement; readonly label: HTMLElement } & (typeof VALUES)[number];

/**
 * The selected key's Kochanek–Bartels tension, continuity and bias: a slider and a number field each, shown only
 * while the track's tangents are 'tcb'. A slider's drag previews every step and commits once (one undo step); a
 * typed value is one edit. Lives in the key fields' panel, after its rows.
 */
export class TcbFields {
  readonly root = element('section', 'tcb-fields');
  private readonly heading = element('h3', 'tcb-fields-title');
  private readonly rows: Row[] = [];
  private track: Track | null = null;
  private selected: number | null = null;

  /** `store`: a slider's drag is its previews and one commit, a typed value one edit. */
  constructor(private readonly localizer: Localizer, private readonly store: Pick<DocumentStore, 'apply' | 'preview' | 'commit'>) {
    this.root.append(this.heading);
    for (const { name, axis } of VALUES) {
      const label = element('label', 'tcb-fields-row');
      const text = element('span', 'key-fields-label');
      const slider = element('input', 'tcb-slider');
      slider.type = 'range';
      slider.min = '-1';
      slider.max = '1';
      slider.step = '0.01';
      const field = element('input', 'key-field tcb-field');
      field.type = 'text';
      field.inputMode = 'decimal';
      field.autocomplete = 'off';
      field.spellcheck = false;
      label.append(text, slider, field);
      const row: Row = { slider, field, label: text, name, axis };
      this.listen(row);
      this.rows.push(row);
      this.root.append(label);
    }
    localizer.bind(() => this.relabel());
  }

  /** Shows key `selected` of `track`; hidden unless the track is Hermite with TCB tangents and a key is selected. */
  show(track: Track, selected: number | null): void {
    this.track = track;
    this.selected = selected !== null && selected < track.keys.length ? selected : null;
    this.root.hidden = !(track.position === 'hermite' && track.tangents === 'tcb' && this.selected !== null);
    if (!this.root.hidden) this.render();
  }

  private values(): Vec3 {
    const key = this.selected === null ? undefined : this.track?.keys[this.selected];
    return [...(key?.tcb ?? [0, 0, 0])] as Vec3;
  }

  private render(): void {
    const values = this.values();
    for (const row of this.rows) {
      row.slider.value = String(values[row.axis]);
      if (document.activeElement !== row.field) row.field.value = fieldText(values[row.axis], 3);
    }
  }

  private edit(row: Row, value: number): Extract<Edit, { type: 'setKeyTcb' }> | null {
    if (this.selected === null) return null;
    const tcb = this.values();
    tcb[row.axis] = value;
    return { type: 'setKeyTcb', index: this.selected, tcb };
  }

  private listen(row: Row): void {
    row.slider.addEventListener('input', () => {
      const edit = this.edit(row, Number(row.slider.value));
      if (edit) this.store.preview(edit);
    });
    row.slider.addEventListener('change', () => this.store.commit());
    const submit = (): void => {
      const edit = this.edit(row, typedNumber(row.field.value));
      if (edit && edit.tcb[row.axis] !== this.values()[row.axis]) this.store.apply(edit);
      row.field.value = fieldText(this.values()[row.axis], 3);
    };
    row.field.addEventListener('blur', submit);
    row.field.addEventListener('keydown', (e) => {
      if (e.key !== 'Enter') return;
      e.preventDefault();
      submit();
      row.field.select();
    });
  }

  private relabel(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.heading.textContent = t('tcbFields.title');
    for (const row of this.rows) {
      row.label.textContent = t(row.name);
      row.slider.setAttribute('aria-label', t(row.name));
      row.field.setAttribute('aria-label', t('tcbFields.fieldName', { value: t(row.name) }));
    }
  }
}

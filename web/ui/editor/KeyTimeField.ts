import type { Key } from '../../core/types';
import { MIN_KEY_GAP } from '../../state/document/StudioDocument';
import { element, formatSeconds } from '../dom';
import type { Localizer } from '../strings';

/** The editor's field at the timeline's end to type the selected key's time (the player's timeline has none). */
export class KeyTimeField {
  readonly root = element('div', 'tl-key-field');
  private readonly label = element('label', 'tl-field-label');
  private readonly field = element('input', 'tl-field');
  private readonly unit = element('span', 'tl-field-unit');
  private keys: readonly Key[] = [];
  private selected: number | null = null;

  /** `typed` gets a time typed for key `index` (NaN for an empty field: the store refuses it with a message). */
  constructor(private readonly localizer: Localizer, private readonly typed: (index: number, time: number) => void) {
    this.field.type = 'number';
    this.field.step = '0.05';
    this.field.min = '0';
    this.field.id = 'key-time-field';
    this.label.htmlFor = this.field.id;
    this.root.append(this.label, this.field, this.unit);
    this.listen();
    localizer.bind(() => {
      this.unit.textContent = localizer.t('timeline.seconds');
      this.relabel();
    });
  }

  /** Shows the selected key's time (the document or the selection changed). */
  show(keys: readonly Key[], selected: number | null): void {
    this.keys = keys;
    this.selected = selected;
    this.update();
  }

  private listen(): void {
    const submit = (): void => {
      if (this.selected === null) return;
      const value = this.field.value.trim() === '' ? NaN : Number(this.field.value);
      if (value !== this.keys[this.selected]?.time) this.typed(this.selected, value);
      this.update(true); // shows the time actually in force (unchanged when refused), so no second 'change'
    };
    this.field.addEventListener('change', submit);
    this.field.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        e.preventDefault();
        submit();
        this.field.blur();
      } else if (e.key === 'Escape') {
        this.update(true);
        this.field.blur();
      }
    });
  }

  /** Shows the selected key's time; `force` overwrites what is being typed. */
  private update(force = false): void {
    const key = this.selected !== null ? this.keys[this.selected] : undefined;
    this.field.disabled = !key;
    if (force || document.activeElement !== this.field || !key) this.field.value = key ? formatSeconds(key.time) : '';
    if (key) {
      const prev = this.keys[this.selected! - 1];
      this.field.min = String(prev ? prev.time + MIN_KEY_GAP : 0);
    }
    this.relabel();
  }

  private relabel(): void {
    this.label.textContent = this.selected !== null ? this.localizer.t('timeline.keyTime', { n: this.selected + 1 }) : this.localizer.t('timeline.noKey');
  }
}

import 'virtual:strings/keyFields'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import { eulerToQuat, quatToEuler } from '../../core/eulerAngles';
import { normalizeKeyRotation, normalizeQuat } from '../../core/quaternion';
import { resolvedMethods, type Quat, type Track, type Vec3 } from '../../core/types';
import type { Edit } from '../../state/document/Edit';
import { element } from '../dom';
import { PanelHeader } from '../PanelHeader';
import type { Localizer, StringId } from '../strings';
import './keyFields.css';

type Group = 'time' | 'position' | 'euler' | 'quaternion';

/** Each row: its heading, the fields' accessible name, its axes, and the decimals shown (about a float's precision; the document keeps more). */
const GROUPS: readonly { group: Group; label: StringId; name: StringId; axes: readonly string[]; decimals: number }[] = [
  { group: 'time', label: 'keyFields.time', name: 'keyFields.name.time', axes: ['t'], decimals: 6 },
  { group: 'position', label: 'keyFields.position', name: 'keyFields.name.position', axes: ['x', 'y', 'z'], decimals: 6 },
  { group: 'euler', label: 'keyFields.euler', name: 'keyFields.name.euler', axes: ['x', 'y', 'z'], decimals: 4 },
  { group: 'quaternion', label: 'keyFields.quaternion', name: 'keyFields.name.quaternion', axes: ['x', 'y', 'z', 'w'], decimals: 6 },
];

const DEG = 180 / Math.PI;

/** One number field: which value it is, and whether the user has typed into it since it was last shown. */
interface Field {
  readonly input: HTMLInputElement;
  readonly name: StringId;
  readonly group: Group;
  readonly axis: number;
  readonly decimals: number;
  dirty: boolean;
}

/** `value` as the field shows it: at most `decimals` decimals, no trailing zeros, no "-0". */
export function fieldText(value: number, decimals: number): string {
  const rounded = Number(value.toFixed(decimals));
  return String(rounded === 0 ? 0 : rounded);
}

/**
 * `q` (unit) with component `axis` set to `value`, still unit: the typed component stays as typed and the other
 * three scale to fill the rest of the length; where they cannot (|value| > 1, or they are all zero) the whole is
 * normalized. A zero or non-finite result is left for the store to refuse.
 */
export function withQuaternionComponent(q: Quat, axis: number, value: number): Quat {
  const out: Quat = [...q];
  out[axis] = value;
  if (!out.every(Number.isFinite)) return out;
  const rest = Math.hypot(...out.filter((_, i) => i !== axis));
  if (Math.abs(value) > 1 || rest === 0) return out.every((c) => c === 0) ? out : normalizeQuat(out);
  const scale = Math.sqrt(1 - value * value) / rest;
  return out.map((c, i) => (i === axis ? c : c * scale)) as Quat;
}

/** What a typed text means: a number, or NaN (the store then refuses it as not a number). */
export function typedNumber(text: string): number {
  return text.trim() === '' ? NaN : Number(text.trim());
}

/**
 * The selected key's numbers, each a field: time, position x y z, rotation as Euler angles in degrees in the
 * document's order, and as a quaternion. A typed value (Enter, or leaving the field) is one edit through the
 * store; a refused one brings the message of every refusal, and the field shows the value in force again.
 * Fields follow the selection and every change (a drag too), except the one being typed in.
 */
export class KeyFields {
  private readonly header: PanelHeader;
  private readonly none = element('p', 'key-fields-none');
  private readonly hint = element('p', 'key-fields-hint');
  private readonly labels = new Map<Group, HTMLElement>();
  private readonly fields: Field[] = [];
  private track: Track | null = null;
  private selected: number | null = null;
  /** The selected key's Euler angles in degrees, unrounded, so that typing one angle keeps the other two exactly. */
  private euler: Vec3 = [0, 0, 0];
  private quaternion: Quat = [0, 0, 0, 1];
  /** The key number and Euler order the words were last written for (a drag step then writes none). */
  private labelled = '';

  /** `root`: the panel's element, made (and placed) before this code arrived; it is filled here. */
  constructor(readonly root: HTMLElement, private readonly localizer: Localizer, private readonly handlers: { edit(edit: Edit): boolean; close(): void }) {
    this.header = new PanelHeader('key-fields', () => handlers.close());
    this.root.append(this.header.root, this.none);
    for (const { group, label, name: fieldName, axes, decimals } of GROUPS) {
      const row = element('div', `key-fields-row key-fields-${group}`);
      const name = element('span', 'key-fields-label');
      this.labels.set(group, name);
      name.dataset.label = label;
      const inputs = element('div', 'key-fields-inputs');
      axes.forEach((axisName, axis) => {
        const input = element('input', 'key-field');
        input.type = 'text';
        input.inputMode = 'decimal';
        input.spellcheck = false;
        input.autocomplete = 'off';
        input.dataset.axis = axisName;
        const field: Field = { input, name: fieldName, group, axis, decimals, dirty: false };
        this.listen(field);
        this.fields.push(field);
        const cell = element('label', 'key-field-cell');
        cell.append(element('span', 'key-field-axis', axisName), input);
        inputs.append(cell);
      });
      row.append(name, inputs);
      this.root.append(row);
    }
    this.root.append(this.hint);
    localizer.bind(() => this.relabel());
  }

  get isOpen(): boolean {
    return !this.root.hidden;
  }

  setOpen(open: boolean): void {
    this.root.hidden = !open;
    if (open) this.render(true);
  }

  /** Puts the keyboard in the first field (after the panel was opened from the keyboard). */
  focusFirst(): void {
    const first = this.fields[0].input;
    if (!first.disabled) first.focus();
  }

  /** Shows `track`'s key `selected` (null: none); a field being typed in keeps what was typed. */
  show(track: Track, selected: number | null): void {
    const keyChanged = selected !== this.selected;
    this.track = track;
    this.selected = selected !== null && selected < track.keys.length ? selected : null;
    if (this.isOpen) this.render(keyChanged); // opening renders anew
  }

  private get key() {
    return this.selected === null ? undefined : this.track?.keys[this.selected];
  }

  private render(force: boolean): void {
    const key = this.key;
    const order = this.track ? resolvedMethods(this.track).eulerOrder : 'XYZ';
    if (key) {
      this.quaternion = normalizeKeyRotation([0, 0, 0, 0], key.rotation);
      const e = quatToEuler([0, 0, 0], this.quaternion, order);
      this.euler = [e[0] * DEG, e[1] * DEG, e[2] * DEG];
    }
    this.none.hidden = key !== undefined;
    for (const field of this.fields) {
      field.input.disabled = !key;
      if (force) field.dirty = false;
      if (!field.dirty) field.input.value = key ? fieldText(this.value(field), field.decimals) : '';
    }
    if (`${this.selected}|${order}` !== this.labelled) this.relabel();
  }

  private value(field: Field): number {
    const key = this.key!;
    switch (field.group) {
      case 'time': return key.time;
      case 'position': return key.position[field.axis];
      case 'euler': return this.euler[field.axis];
      case 'quaternion': return this.quaternion[field.axis];
    }
  }

  private listen(field: Field): void {
    const { input } = field;
    input.addEventListener('input', () => (field.dirty = true));
    input.addEventListener('blur', () => this.submit(field));
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        e.preventDefault();
        this.submit(field);
        input.select();
      } else if (e.key === 'Escape') {
        e.preventDefault();
        field.dirty = false;
        this.render(false);
        input.blur();
      }
    });
  }

  /** Applies what was typed into `field` as one edit; afterwards the field shows the value in force. */
  private submit(field: Field): void {
    if (!field.dirty) return;
    field.dirty = false;
    const edit = this.editFor(field, typedNumber(field.input.value));
    if (edit) this.handlers.edit(edit);
    this.render(false); // a refused edit changed nothing: show the old value again
  }

  private editFor(field: Field, value: number): Edit | null {
    const key = this.key;
    if (!key || this.selected === null || !this.track) return null;
    const index = this.selected;
    switch (field.group) {
      case 'time':
        return { type: 'retimeKey', index, time: value, clamp: false };
      case 'position': {
        const position: Vec3 = [...key.position];
        position[field.axis] = value;
        return { type: 'moveKey', index, position };
      }
      case 'euler': {
        const degrees: Vec3 = [...this.euler];
        degrees[field.axis] = value;
        const rotation = eulerToQuat([0, 0, 0, 0], degrees.map((d) => d / DEG), resolvedMethods(this.track).eulerOrder) as Quat;
        return { type: 'rotateKey', index, rotation };
      }
      case 'quaternion':
        return { type: 'rotateKey', index, rotation: withQuaternionComponent(this.quaternion, field.axis, value) };
    }
  }

  private relabel(): void {
    const t = this.localizer.t.bind(this.localizer);
    const n = this.selected === null ? 0 : this.selected + 1;
    const order = this.track ? resolvedMethods(this.track).eulerOrder : 'XYZ';
    this.labelled = `${this.selected}|${order}`;
    const title = n ? t('keyFields.title', { n }) : t('keyFields.titleNone');
    this.header.relabel(title, t('dialog.close'));
    this.root.setAttribute('aria-label', title);
    this.none.textContent = t('keyFields.none');
    this.hint.textContent = t('keyFields.hint');
    for (const label of this.labels.values()) label.textContent = t(label.dataset.label as StringId, { order });
    for (const field of this.fields) field.input.setAttribute('aria-label', t(field.name, { axis: field.input.dataset.axis ?? '' }));
  }
}

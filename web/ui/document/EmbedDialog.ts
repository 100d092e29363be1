import { CopyField } from './CopyField';
import { Dialog } from './Dialog';
import { element } from '../dom';
import { embedQuery } from '../embed/embedOptions';
import type { Localizer, StringId } from '../strings';

export const DEFAULT_EMBED_SIZE = { width: 640, height: 360 } as const;
const MIN_SIZE = 160;
const MAX_SIZE = 3840;

/** Escapes text for a double-quoted HTML attribute. */
function attribute(text: string): string {
  return text.replaceAll('&', '&amp;').replaceAll('"', '&quot;').replaceAll('<', '&lt;').replaceAll('>', '&gt;');
}

/** `value` as a whole number of pixels within MIN_SIZE … MAX_SIZE (`fallback` when it is not a number). */
function pixels(value: string, fallback: number): number {
  const n = Math.round(Number(value));
  return Number.isFinite(n) && value.trim() !== '' ? Math.min(MAX_SIZE, Math.max(MIN_SIZE, n)) : fallback;
}

function gcd(a: number, b: number): number {
  return b === 0 ? a : gcd(b, a % b);
}

/**
 * The HTML that embeds the player at `src`: `width` × `height` CSS pixels at most, and narrower at the same
 * aspect ratio in a narrower column (a phone), never cut to a fixed height.
 */
export function iframeSnippet(src: string, width: number, height: number, title: string): string {
  const d = gcd(width, height);
  const style = `border:0;width:100%;max-width:${width}px;height:auto;aspect-ratio:${width / d}/${height / d}`;
  return `<iframe src="${attribute(src)}" width="${width}" height="${height}" title="${attribute(title)}" style="${style}" loading="lazy" allowfullscreen></iframe>`;
}

/** Each of the dialog's fields and its words. */
const FIELD_WORDS = { width: 'embed.width', height: 'embed.height', menu: 'embed.menu', times: 'embed.times', badge: 'embed.badge' } as const;

/** A labelled field: the label holds its words and the control (before the words for a check box). */
function field<T extends HTMLInputElement>(control: T, check = false): { control: T; label: HTMLLabelElement; text: HTMLSpanElement } {
  const label = element('label', check ? 'kf-field kf-field-check' : 'kf-field');
  const text = element('span');
  if (check) label.append(control, text);
  else label.append(text, control);
  return { control, label, text };
}

/** The ready <iframe> snippet for the course website: size, whether viewers may switch the methods, the key labels and the badge. */
export class EmbedDialog {
  private readonly dialog: Dialog;
  private readonly intro = element('p', 'kf-dialog-text');
  private readonly width = field(element('input', 'kf-size'));
  private readonly height = field(element('input', 'kf-size'));
  private readonly menu = field(element('input', 'kf-check'), true);
  private readonly times = field(element('input', 'kf-check'), true);
  private readonly badge = field(element('input', 'kf-check'), true);
  private readonly snippet: CopyField;
  private source: ((query: string) => string) | null = null;

  constructor(parent: HTMLElement, private readonly localizer: Localizer) {
    this.dialog = new Dialog(parent, localizer, 'embed.title', 'embed-dialog');
    this.snippet = new CopyField(localizer, true, 'embed.snippetLabel');
    for (const [input, size] of [[this.width.control, DEFAULT_EMBED_SIZE.width], [this.height.control, DEFAULT_EMBED_SIZE.height]] as const) {
      input.type = 'number';
      input.min = String(MIN_SIZE);
      input.max = String(MAX_SIZE);
      input.step = '10';
      input.value = String(size);
      input.addEventListener('input', () => this.update());
    }
    for (const { control } of [this.menu, this.times, this.badge]) {
      control.type = 'checkbox';
      control.addEventListener('change', () => this.update());
    }
    this.badge.control.checked = true;
    const options = element('div', 'kf-embed-options');
    options.append(...[this.width, this.height, this.menu, this.times, this.badge].map((f) => f.label));
    this.dialog.body.append(this.intro, options, this.snippet.root);
    localizer.bind(() => this.relabel());
  }

  get isOpen(): boolean {
    return this.dialog.isOpen;
  }

  /** Opens with the player address that `source` makes for a player query ('?embed…'). */
  open(source: (query: string) => string): void {
    this.source = source;
    this.update();
    this.dialog.open();
  }

  private update(): void {
    if (!this.source) return;
    const w = pixels(this.width.control.value, DEFAULT_EMBED_SIZE.width);
    const h = pixels(this.height.control.value, DEFAULT_EMBED_SIZE.height);
    const checked = (f: { control: HTMLInputElement }) => f.control.checked;
    const query = embedQuery({ menu: checked(this.menu), times: checked(this.times), badge: checked(this.badge), language: null });
    this.snippet.setValue(iframeSnippet(this.source(query), w, h, this.localizer.t('embed.frameTitle')));
  }

  private relabel(): void {
    this.intro.textContent = this.localizer.t('embed.intro');
    for (const [name, id] of Object.entries(FIELD_WORDS) as [keyof typeof FIELD_WORDS, StringId][]) this[name].text.textContent = this.localizer.t(id);
    this.update();
  }
}

import { CopyField } from './CopyField';
import { Dialog } from './Dialog';
import { element } from '../dom';
import { embedQuery } from '../embed/embedOptions';
import type { Localizer } from '../strings';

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

/** The ready <iframe> snippet for the course website: size, whether viewers may switch the methods, the key labels and the badge. */
export class EmbedDialog {
  private readonly dialog: Dialog;
  private readonly intro = element('p', 'kf-dialog-text');
  private readonly width = element('input', 'kf-size');
  private readonly height = element('input', 'kf-size');
  private readonly menu = element('input', 'kf-check');
  private readonly times = element('input', 'kf-check');
  private readonly badge = element('input', 'kf-check');
  private readonly timesLabel = element('label', 'kf-field kf-field-check');
  private readonly badgeLabel = element('label', 'kf-field kf-field-check');
  private readonly timesText = element('span');
  private readonly badgeText = element('span');
  private readonly widthLabel = element('label', 'kf-field');
  private readonly heightLabel = element('label', 'kf-field');
  private readonly menuLabel = element('label', 'kf-field kf-field-check');
  private readonly widthText = element('span');
  private readonly heightText = element('span');
  private readonly menuText = element('span');
  private readonly snippet: CopyField;
  private source: ((query: string) => string) | null = null;

  constructor(parent: HTMLElement, private readonly localizer: Localizer) {
    this.dialog = new Dialog(parent, localizer, 'embed.title', 'embed-dialog');
    this.snippet = new CopyField(localizer, true, 'embed.snippetLabel');
    for (const [input, size] of [[this.width, DEFAULT_EMBED_SIZE.width], [this.height, DEFAULT_EMBED_SIZE.height]] as const) {
      input.type = 'number';
      input.min = String(MIN_SIZE);
      input.max = String(MAX_SIZE);
      input.step = '10';
      input.value = String(size);
      input.addEventListener('input', () => this.update());
    }
    for (const check of [this.menu, this.times, this.badge]) {
      check.type = 'checkbox';
      check.addEventListener('change', () => this.update());
    }
    this.badge.checked = true;
    this.widthLabel.append(this.widthText, this.width);
    this.heightLabel.append(this.heightText, this.height);
    this.menuLabel.append(this.menu, this.menuText);
    this.timesLabel.append(this.times, this.timesText);
    this.badgeLabel.append(this.badge, this.badgeText);
    const options = element('div', 'kf-embed-options');
    options.append(this.widthLabel, this.heightLabel, this.menuLabel, this.timesLabel, this.badgeLabel);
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
    const w = pixels(this.width.value, DEFAULT_EMBED_SIZE.width);
    const h = pixels(this.height.value, DEFAULT_EMBED_SIZE.height);
    const query = embedQuery({ menu: this.menu.checked, times: this.times.checked, badge: this.badge.checked, language: null });
    this.snippet.setValue(iframeSnippet(this.source(query), w, h, this.localizer.t('embed.frameTitle')));
  }

  private relabel(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.intro.textContent = t('embed.intro');
    this.widthText.textContent = t('embed.width');
    this.heightText.textContent = t('embed.height');
    this.menuText.textContent = t('embed.menu');
    this.timesText.textContent = t('embed.times');
    this.badgeText.textContent = t('embed.badge');
    this.update();
  }
}

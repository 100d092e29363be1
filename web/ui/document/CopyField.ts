import { button, element } from '../dom';
import type { Localizer, StringId } from '../strings';

export type CopyOutcome = 'copied' | 'selected';

/**
 * A read-only text (a link, a snippet) with a Copy button. Copies through the Clipboard API; where
 * that is missing or refused (an insecure page, a denied permission) it selects the text instead and
 * says to press Ctrl+C, so copying always works.
 */
export class CopyField {
  readonly root = element('div', 'kf-copy');
  readonly field: HTMLInputElement | HTMLTextAreaElement;
  private readonly copyButton = button('kf-copy-button', () => void this.copy());
  private readonly status = element('p', 'kf-copy-status');
  private statusId: StringId | null = null;

  /** `label`: the field's name for a screen reader (what the text is), unless a visible label names it. */
  constructor(private readonly localizer: Localizer, multiline: boolean, private readonly label?: StringId) {
    this.field = multiline ? element('textarea', 'kf-copy-field') : element('input', 'kf-copy-field');
    this.field.readOnly = true;
    this.field.spellcheck = false;
    this.field.addEventListener('focus', () => this.field.select());
    this.status.setAttribute('aria-live', 'polite');
    const row = element('div', 'kf-copy-row');
    row.append(this.field, this.copyButton);
    this.root.append(row, this.status);
    localizer.bind(() => this.relabel());
  }

  get value(): string {
    return this.field.value;
  }

  setValue(text: string): void {
    this.field.value = text;
    this.setStatus(null);
  }

  /** Copies the text to the clipboard, or selects it for Ctrl+C when the clipboard cannot be written. */
  async copy(): Promise<CopyOutcome> {
    try {
      if (!navigator.clipboard) throw new Error('no Clipboard API (an insecure page)');
      await navigator.clipboard.writeText(this.field.value);
      this.setStatus('copy.copied');
      return 'copied';
    } catch {
      this.field.focus();
      this.field.select();
      this.setStatus('copy.manual');
      return 'selected';
    }
  }

  private setStatus(id: StringId | null): void {
    this.statusId = id;
    this.status.textContent = id ? this.localizer.t(id) : '';
    this.status.classList.toggle('manual', id === 'copy.manual');
  }

  private relabel(): void {
    this.copyButton.textContent = this.localizer.t('copy.button');
    if (this.label) this.field.setAttribute('aria-label', this.localizer.t(this.label));
    this.setStatus(this.statusId);
  }
}

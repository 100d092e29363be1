import { CopyField } from './CopyField';
import { Dialog } from './Dialog';
import { element } from '../dom';
import type { Localizer } from '../strings';

/** Above this many characters some mail and chat programs cut a link. */
export const LONG_LINK = 8000;

/** What the share dialog shows about the link besides it. */
export interface ShareInfo {
  readonly url: string;
  /** True when the shown model came from the user's files (it cannot travel in a link). */
  readonly modelLeftOut: boolean;
}

/** Shows the link to the current document and copies it to the clipboard at once. */
export class ShareDialog {
  private readonly dialog: Dialog;
  private readonly intro = element('p', 'kf-dialog-text');
  private readonly link: CopyField;
  private readonly details = element('ul', 'kf-dialog-notes');
  private info: ShareInfo | null = null;

  constructor(parent: HTMLElement, private readonly localizer: Localizer) {
    this.dialog = new Dialog(parent, localizer, 'share.title', 'share-dialog');
    this.link = new CopyField(localizer, false, 'share.linkLabel');
    this.link.field.setAttribute('aria-label', localizer.t('share.title'));
    this.dialog.body.append(this.intro, this.link.root, this.details);
    localizer.bind(() => this.render());
  }

  get isOpen(): boolean {
    return this.dialog.isOpen;
  }

  /** Opens on `info` and copies its link (a click on Share is the user's go-ahead for the clipboard). */
  async open(info: ShareInfo): Promise<void> {
    this.info = info;
    this.link.setValue(info.url);
    this.render();
    this.dialog.open();
    await this.link.copy();
  }

  private render(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.intro.textContent = t('share.intro');
    const info = this.info;
    if (!info) return;
    const lines = [t('share.length', { n: info.url.length })];
    if (info.url.length > LONG_LINK) lines.push(t('share.long'));
    if (info.modelLeftOut) lines.push(t('share.modelLeftOut'));
    this.details.replaceChildren(...lines.map((line) => element('li', '', line)));
  }
}

import type { ActionRegistry } from './ActionRegistry';
import { LazyChunk } from '../../core/LazyChunk';
import { element } from '../dom';
import type { Localizer } from '../strings';

/**
 * The overlay that shows how to work. Its contents and their words are a chunk of their own, fetched at the first
 * opening (the registry is complete by then): a "loading" line shows meanwhile, and a failed fetch closes it and
 * says so (the next opening tries again).
 */
export class HelpOverlay {
  private readonly root = element('div', 'help-overlay');
  private readonly panel = element('div', 'help-panel');
  private readonly content: LazyChunk<typeof import('./HelpContent')>;
  /** Whether the panel holds the contents in the current language. */
  private rendered = false;

  constructor(parent: HTMLElement, private readonly localizer: Localizer, private readonly registry: ActionRegistry, loadFailed: (error: unknown) => void) {
    this.content = new LazyChunk(() => import('./HelpContent'), (error) => {
      this.close();
      loadFailed(error);
    });
    this.root.hidden = true;
    this.root.setAttribute('role', 'dialog');
    this.root.setAttribute('aria-modal', 'true');
    this.root.addEventListener('click', (e) => e.target === this.root && this.close());
    this.root.append(this.panel);
    parent.append(this.root);
    localizer.bind(() => {
      this.root.setAttribute('aria-label', localizer.t('help.title'));
      this.rendered = false;
      if (this.isOpen) this.render();
    });
  }

  get isOpen(): boolean {
    return !this.root.hidden;
  }

  toggle(): void {
    if (this.isOpen) this.close();
    else this.open();
  }

  open(): void {
    this.root.hidden = false;
    if (!this.rendered) this.render();
  }

  close(): void {
    this.root.hidden = true;
  }

  private render(): void {
    const content = this.content.loaded;
    if (content) {
      content.renderHelp(this.panel, this.localizer, this.registry, () => this.close());
      this.rendered = true;
      return;
    }
    this.panel.replaceChildren(element('p', 'help-loading', this.localizer.t('help.loading')));
    void this.content.load().then((loaded) => loaded && this.isOpen && !this.rendered && this.render());
  }
}

import { element } from '../dom';

/**
 * A list of buttons that drops down under the button that opens it (the toolbar's ⋯ and Examples). It closes on
 * a choice, on Escape and on a press outside; it lies over the page (fixed), so no toolbar clips it.
 */
export class PopupMenu {
  readonly root = element('div', 'popup-menu');
  private anchor: HTMLElement | null = null;

  constructor(parent: HTMLElement, className: string) {
    this.root.classList.add(className);
    this.root.setAttribute('role', 'menu');
    this.root.hidden = true;
    parent.append(this.root);
    this.root.addEventListener('click', (e) => {
      if ((e.target as Element).closest('button')) this.close();
    });
    this.root.addEventListener('keydown', (e) => {
      if (e.key !== 'Escape') return;
      e.preventDefault();
      e.stopPropagation();
      this.close();
    });
    document.addEventListener('pointerdown', (e) => {
      if (this.isOpen && !this.root.contains(e.target as Node) && !this.anchor?.contains(e.target as Node)) this.close();
    }, true);
  }

  get isOpen(): boolean {
    return !this.root.hidden;
  }

  /** Replaces the entries (each a button; they keep their own click handlers). */
  setItems(items: readonly HTMLElement[]): void {
    for (const item of items) item.setAttribute('role', 'menuitem');
    this.root.replaceChildren(...items);
  }

  toggle(anchor: HTMLElement): void {
    if (this.isOpen) this.close();
    else this.open(anchor);
  }

  /** Opens under `anchor` (kept inside the window), with the keyboard on its first entry. */
  open(anchor: HTMLElement): void {
    this.anchor = anchor;
    anchor.setAttribute('aria-expanded', 'true');
    this.root.hidden = false;
    const a = anchor.getBoundingClientRect();
    const zoom = this.root.currentCSSZoom || 1;
    const width = this.root.getBoundingClientRect().width;
    const left = Math.max(4, Math.min(a.left, innerWidth - width - 4));
    this.root.style.left = `${left / zoom}px`;
    this.root.style.top = `${(a.bottom + 4) / zoom}px`;
    this.root.querySelector<HTMLElement>('button:not(:disabled)')?.focus({ preventScroll: true });
  }

  close(): void {
    if (!this.isOpen) return;
    this.root.hidden = true;
    this.anchor?.setAttribute('aria-expanded', 'false');
    if (this.root.contains(document.activeElement)) (document.activeElement as HTMLElement).blur();
  }
}

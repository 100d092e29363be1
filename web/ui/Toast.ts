import { element } from './dom';

export type ToastKind = 'error' | 'info';

const DURATION_MS = { error: 6000, info: 2500 } as const;
const MAX_VISIBLE = 4;

/** Short messages at the top of the screen (text only; errors stay longer and can be closed). */
export class Toast {
  private readonly container = element('div', 'toasts');

  constructor(parent: HTMLElement, private readonly closeLabel: () => string) {
    this.container.setAttribute('role', 'status');
    this.container.setAttribute('aria-live', 'polite');
    parent.append(this.container);
  }

  show(message: string, kind: ToastKind = 'info'): void {
    const toast = element('div', `toast ${kind}`);
    toast.setAttribute('role', kind === 'error' ? 'alert' : 'status');
    const text = element('span', 'toast-text', message);
    const close = element('button', 'toast-close', '×');
    close.type = 'button';
    close.title = this.closeLabel();
    close.addEventListener('click', () => toast.remove());
    toast.append(text, close);
    this.container.append(toast);
    while (this.container.children.length > MAX_VISIBLE) this.container.firstElementChild?.remove();
    setTimeout(() => {
      toast.classList.add('leaving');
      setTimeout(() => toast.remove(), 300);
    }, DURATION_MS[kind]);
  }
}

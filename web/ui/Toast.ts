import { button, element } from './dom';
import type { Localizer } from './strings';

export type ToastKind = 'error' | 'info';

/** An info message stays this long on screen, and longer for a long text; counted from the app's first drawn frame. */
const INFO_MS = 5000;
const INFO_MS_PER_CHARACTER = 60;
/** After the pointer or the focus leaves a message that was due, it stays this much longer. */
const GRACE_MS = 1500;
const FADE_MS = 300;
/**
 * At most this many messages are shown, in at most this part of the window's height, leaving at least KEEP_PX to
 * the rest (on a 640 × 480 screen: the toolbars' rows, the badge, the banner, the timeline); the older ones wait behind a count.
 */
const MAX_SHOWN = 3;
const MAX_HEIGHT = 0.3;
const KEEP_PX = 360;

interface Message {
  readonly root: HTMLElement;
  readonly close: HTMLButtonElement;
  readonly kind: ToastKind;
  readonly text: string;
  /** When an info message goes (performance.now()); set once it is on screen after the first frame. */
  until: number | null;
  /** The pointer or the focus is in it: it does not go meanwhile. */
  held: boolean;
  leaving: boolean;
}

/**
 * The app's messages, text only, in a region of their own: a row of the page's layout between the 3D view's
 * panels and the timeline, so no toolbar, panel, badge or banner can cover them. Newest at the bottom; when more
 * come than fit, the newest are shown with a count of the others, which come back as those are closed. Errors
 * stay until their × closes them; info messages go after a few seconds, which start with the first drawn frame.
 */
export class Toast {
  private readonly region = element('div', 'toasts');
  /** The live region: a message added is read out (errors are alerts, so at once). */
  private readonly list = element('div', 'toast-list');
  private readonly more = element('p', 'toast-more');
  private readonly messages: Message[] = [];
  private started = false;
  private timer = 0;

  constructor(parent: HTMLElement, private readonly localizer: Localizer) {
    this.list.setAttribute('role', 'status');
    this.list.setAttribute('aria-live', 'polite');
    this.more.hidden = true;
    this.region.append(this.more, this.list);
    parent.append(this.region);
    window.addEventListener('resize', () => this.layout());
    localizer.bind(() => this.relabel());
  }

  show(text: string, kind: ToastKind = 'info'): void {
    const same = this.messages.find((m) => m.kind === kind && m.text === text);
    if (same) this.drop(same); // told again: one message, the newest
    const root = element('div', `toast ${kind}`);
    if (kind === 'error') root.setAttribute('role', 'alert');
    const close = button('toast-close', () => this.close(message));
    close.textContent = '×';
    root.append(element('span', 'toast-text', text), close);
    const message: Message = { root, close, kind, text, until: null, held: false, leaving: false };
    const hold = (held: boolean) => () => this.hold(message, held);
    root.addEventListener('pointerenter', hold(true));
    root.addEventListener('pointerleave', hold(false));
    root.addEventListener('focusin', hold(true));
    root.addEventListener('focusout', hold(false));
    this.messages.push(message);
    this.relabel();
  }

  /** The app's first frame is drawn: info messages already shown start their time now. */
  firstFrameDrawn(): void {
    this.started = true;
    this.layout();
  }

  private close(message: Message): void {
    const hadFocus = message.root.contains(document.activeElement);
    this.drop(message);
    this.layout();
    if (hadFocus) [...this.messages].reverse().find((m) => m.root.isConnected)?.close.focus();
  }

  private drop(message: Message): void {
    const i = this.messages.indexOf(message);
    if (i >= 0) this.messages.splice(i, 1);
    message.root.remove();
  }

  private hold(message: Message, held: boolean): void {
    message.held = held;
    if (!held && message.until !== null) message.until = Math.max(message.until, performance.now() + GRACE_MS);
    this.schedule();
  }

  /**
   * Shows the newest messages that fit (in order, newest last) and counts the others. Each message's height is
   * its own (its width does not depend on the others), so messages already shown stay where they are in the
   * page (a focused × keeps the focus).
   */
  private layout(): void {
    if (this.messages.length === 0 && this.list.childElementCount === 0) {
      this.more.hidden = true; // nothing to measure: no forced layout while the page is built
      this.schedule();
      return;
    }
    const limit = Math.min(window.innerHeight * MAX_HEIGHT, window.innerHeight - KEEP_PX);
    const gap = parseFloat(getComputedStyle(this.list).rowGap) || 0;
    let next: HTMLElement | null = null;
    let total = 0;
    let shown = 0;
    let full = false;
    for (let i = this.messages.length - 1; i >= 0; i--) {
      const m = this.messages[i];
      if (!full && shown < MAX_SHOWN) {
        if (!m.root.isConnected) this.list.insertBefore(m.root, next);
        const height = m.root.offsetHeight + gap;
        if (shown === 0 || total + height <= limit) {
          total += height;
          shown++;
          next = m.root;
          if (this.started && m.kind === 'info' && m.until === null) m.until = performance.now() + infoDuration(m.text);
          continue;
        }
        full = true;
      }
      m.root.remove();
    }
    const hidden = this.messages.length - shown;
    this.more.hidden = hidden === 0;
    this.more.textContent = this.localizer.t('toast.more', { n: hidden });
    this.schedule();
  }

  /** Wakes up when the next info message is due. */
  private schedule(): void {
    clearTimeout(this.timer);
    const due = this.messages.filter((m) => m.until !== null && !m.held && !m.leaving).map((m) => m.until!);
    if (due.length) this.timer = window.setTimeout(() => this.expire(), Math.max(0, Math.min(...due) - performance.now()));
  }

  /** Fades out the info messages whose time is up (not one the pointer or the focus is in). */
  private expire(): void {
    const now = performance.now();
    for (const m of this.messages) {
      if (m.until === null || m.held || m.leaving || m.until > now) continue;
      m.leaving = true;
      m.root.classList.add('leaving');
      setTimeout(() => {
        this.drop(m);
        this.layout();
      }, FADE_MS);
    }
    this.schedule();
  }

  private relabel(): void {
    const label = this.localizer.t('toast.close');
    for (const { close } of this.messages) {
      close.title = label;
      close.setAttribute('aria-label', label);
    }
    this.layout();
  }
}

/** How long an info message of `text` stays: long enough to read it. */
function infoDuration(text: string): number {
  return Math.max(INFO_MS, text.length * INFO_MS_PER_CHARACTER);
}

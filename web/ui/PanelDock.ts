import './layout.css';
import type { ScreenArea } from '../scene/Stage';
import { button, element } from './dom';

/** A docked panel: its element is open while it is not `hidden` (or while `isOpen` says so). */
export interface DockEntry {
  readonly element: HTMLElement;
  /** For a panel that folds instead of hiding (the settings): whether it is unfolded. */
  readonly isOpen?: () => boolean;
  /** Folds it out of the way (a narrow screen shows one panel at a time; presentation mode folds the settings). */
  readonly fold?: () => void;
  /** Its name on the tab that brings it to the front (default: its heading). */
  readonly name?: () => string;
}

/** Below this width (CSS pixels of the overlay, after presentation mode's zoom) the dock is a bottom sheet. */
const SHEET_WIDTH = 760;

/** Marks the part of a note that unfolds on request (a caption's words): the notes' row does not grow for it. */
export const NOTE_MORE_CLASS = 'dock-note-more';

/**
 * Where the editor's panels go, so that none floats over the 3D view: a column at the right on wide screens, a
 * bottom sheet on narrow ones. Either shows one open panel at a time, the others waiting behind a tab (an example
 * may open two views); the settings, which fold, stay under it in the column and fold on a sheet. Any
 * panel element can be added. The overlay becomes a grid: the toolbar row, a row for notes under it (`info`:
 * badge, example caption, hints, banners), the free area and the dock; the free area is measured and reported
 * (`onFreeArea`), so the camera frames the scene in what is left.
 */
export class PanelDock {
  /** The panels, in a column (or sheet) that scrolls. */
  readonly root = element('div', 'dock');
  /** The dock's place in the layout: the notes pinned to the panels at the top of a column, then the panels (nothing scrolls under the notes). */
  private readonly column = element('div', 'dock-column');
  /** Notes under the toolbar: the method badge, the example's caption, hints, banners. */
  readonly info = element('div', 'dock-info');
  private readonly tabs = element('div', 'dock-tabs');
  private readonly free = element('div', 'scene-free');
  private readonly entries: DockEntry[] = [];
  /** Notes that go with the panels (the compare legend): no panel, never behind a tab. */
  private readonly pinned: HTMLElement[] = [];
  /** The panel opened last: the one a sheet shows (the settings too). */
  private front: DockEntry | null = null;
  /** The panel that does not fold opened last: the one the column shows. */
  private frontPanel: DockEntry | null = null;
  private readonly openNow = new Set<DockEntry>();
  private sheet = false;
  /** While the editor docks its panels at start, the free area is measured once at the end (`layout`), not per panel: each measure is a forced layout. */
  private starting = true;
  /** The panel to scroll into view at that measure. */
  private revealPending: HTMLElement | null = null;
  private readonly observer = new MutationObserver(() => this.update());
  /** Each note's size, for the notes' row on a sheet (a note shown, hidden or rewrapped). */
  private readonly notesSize = new ResizeObserver(() => this.fitNotes());

  constructor(
    private readonly overlay: HTMLElement,
    /** Called with the free area in viewport CSS pixels whenever it may have changed. */
    private readonly onFreeArea: (area: ScreenArea) => void,
    /** A row under the overlay whose height the free area ignores (messages come and go; the view should not jump). */
    private readonly ignoredBelow: () => HTMLElement | null = () => null,
  ) {
    overlay.classList.add('docked-layout');
    this.tabs.hidden = true;
    this.root.append(this.tabs);
    this.column.append(this.root);
    overlay.append(this.info, this.free, this.column);
    new ResizeObserver(() => this.measure()).observe(this.free);
    // The overlay's own width decides (a zoomed overlay is narrower in its own pixels than the window).
    new ResizeObserver(() => this.checkSheet()).observe(overlay);
    window.addEventListener('resize', () => this.measure());
    new MutationObserver(() => this.observeNotes()).observe(this.info, { childList: true });
    this.checkSheet();
  }

  /** Docks `entry` (its element moves into the dock, after the ones added before). */
  add(entry: DockEntry): void {
    this.entries.push(entry);
    this.root.append(entry.element);
    // On a sheet the scene comes first: the settings start folded.
    if (this.sheet && entry.fold) entry.fold();
    // A folding panel (lil-gui) marks its state on an element inside.
    this.observer.observe(entry.element, { attributes: true, attributeFilter: ['hidden', 'class'], subtree: entry.isOpen !== undefined });
    this.update();
  }

  /**
   * Keeps `note` in view with the panels, whichever is in front: at the top of the column, or under the badge on a
   * sheet (whose panel may have room for its title only). It shows while it is not `hidden`.
   */
  pin(note: HTMLElement): void {
    this.pinned.push(note);
    note.classList.add('dock-pinned');
    this.observer.observe(note, { attributes: true, attributeFilter: ['hidden'] });
    this.placePinned();
    this.update();
  }

  private placePinned(): void {
    for (const note of this.pinned) {
      if (this.sheet) this.info.append(note);
      else this.column.insertBefore(note, this.root);
    }
  }

  /** Whether the dock is a bottom sheet now. */
  get isSheet(): boolean {
    return this.sheet;
  }

  private checkSheet(): void {
    const sheet = this.overlay.clientWidth < SHEET_WIDTH;
    if (sheet === this.sheet) return;
    this.sheet = sheet;
    this.overlay.classList.toggle('dock-sheet', sheet);
    this.placePinned();
    if (sheet) this.foldAll();
    this.fitNotes();
    this.update();
  }

  private observeNotes(): void {
    this.notesSize.disconnect();
    for (const note of this.info.children) this.notesSize.observe(note);
  }

  /**
   * On a sheet the notes' row is kept at least as tall as its notes with their words folded (the stylesheet caps it
   * to what the scene and the sheet's title leave): the badge, the caption and the legend before the sheet's panel,
   * which scrolls. A grid alone would share the height out evenly between the notes and the sheet.
   */
  private fitNotes(): void {
    if (this.sheet) this.overlay.style.setProperty('--notes-floor', `${this.foldedNotesHeight()}px`);
    else this.overlay.style.removeProperty('--notes-floor');
    // A note that changed may move the free area without resizing it (the scene at its least): its observer would not tell.
    if (!this.starting) this.measure();
  }

  /** The notes' height with their words folded, in the overlay's pixels, down to the layout's unit (1/64 px: a hair more would move the scene). */
  private foldedNotesHeight(): number {
    let height = 0;
    let shown = 0;
    for (const note of this.info.children) {
      const box = note.getBoundingClientRect().height;
      if (box === 0) continue;
      const more = note.querySelector(`.${NOTE_MORE_CLASS}`)?.getBoundingClientRect().height ?? 0;
      height += (box - more) / ((note as HTMLElement).currentCSSZoom || 1);
      shown++;
    }
    const style = getComputedStyle(this.info);
    height += parseFloat(style.paddingTop) + parseFloat(style.paddingBottom) + Math.max(0, shown - 1) * (parseFloat(style.rowGap) || 0);
    return Math.floor(height * 64) / 64;
  }

  /** Folds every panel that folds (the settings). */
  foldAll(): void {
    for (const e of this.entries) if (e.fold && this.isOpen(e)) e.fold();
  }

  private isOpen(e: DockEntry): boolean {
    return e.isOpen ? e.isOpen() : !e.element.hidden;
  }

  /** After a panel opened or closed: the newest is in front, the others wait behind tabs; on a sheet the settings fold. */
  private update(): void {
    const open = this.entries.filter((e) => this.isOpen(e));
    const opened = open.filter((e) => !this.openNow.has(e));
    for (const e of opened) this.bringToFront(e);
    this.openNow.clear();
    for (const e of open) this.openNow.add(e);
    if (this.frontPanel && !this.openNow.has(this.frontPanel)) this.frontPanel = open.filter((e) => !e.fold).pop() ?? null;
    if (this.front && !this.openNow.has(this.front)) this.front = this.frontPanel ?? open[0] ?? null;
    const sheet = this.isSheet;
    if (sheet && this.front) for (const e of open) if (e !== this.front && e.fold) e.fold();
    const shown = sheet ? this.front : this.frontPanel;
    const waiting = open.filter((e) => e !== shown && !e.fold);
    for (const e of this.entries) e.element.classList.toggle('dock-waiting', waiting.includes(e));
    this.showTabs(waiting);
    // Nothing open but folded panels: the dock shrinks to its title bars beside the toolbar.
    this.column.classList.toggle('dock-idle', open.length === 0 && (sheet || this.pinned.every((n) => n.hidden)));
    // A panel just opened further down the column scrolls into view.
    if (this.front && opened.includes(this.front)) this.revealPending = this.front.element;
    if (!this.starting) this.layout();
  }

  /** Measures the free area and scrolls to a panel just opened; the first call ends the start (from then on every change does). */
  layout(): void {
    this.starting = false;
    this.measure();
    const panel = this.revealPending;
    this.revealPending = null;
    if (panel) this.reveal(panel);
  }

  private bringToFront(e: DockEntry): void {
    this.front = e;
    if (!e.fold) this.frontPanel = e;
  }

  /** Scrolls the dock (only the dock: the page never scrolls) so that the top of `panel` is in view. */
  private reveal(panel: HTMLElement): void {
    const r = panel.getBoundingClientRect();
    const d = this.root.getBoundingClientRect();
    if (r.top < d.top || r.top > d.bottom - 40) this.root.scrollTop += (r.top - d.top) / (this.root.currentCSSZoom || 1);
  }

  /** One button per panel waiting behind the one in front (a sheet), named by the panel's heading. */
  private showTabs(waiting: readonly DockEntry[]): void {
    this.tabs.hidden = waiting.length === 0;
    this.tabs.replaceChildren(...waiting.map((e) => {
      const b = button('dock-tab', () => {
        this.bringToFront(e);
        this.update();
      });
      b.textContent = e.name?.() ?? e.element.querySelector('h2, .lil-title')?.textContent ?? '…';
      return b;
    }));
  }

  private measure(): void {
    const r = this.free.getBoundingClientRect();
    const below = this.ignoredBelow();
    const bottom = r.bottom + (below ? below.getBoundingClientRect().height : 0);
    const o = this.overlay.getBoundingClientRect();
    if (o.width === 0) return;
    this.onFreeArea({ x: r.left, y: r.top, width: r.width, height: Math.max(1, bottom - r.top) });
  }
}

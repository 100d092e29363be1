import { ORIENTATION_METHODS, POSITION_METHODS, type OrientationMethod, type PositionMethod } from '../../core/types';
import { NAIVE_SLERP_STYLE, ORIENTATION_STYLES, POSITION_STYLES, type MethodStyle } from '../../scene/methodStyles';
import type { TeachFields } from '../../state/TeachState';
import { button, element } from '../dom';
import type { Localizer } from '../strings';
import { lineSwatch } from './lineSwatch';

export interface ComparePanelHandlers {
  togglePosition(method: PositionMethod): void;
  toggleOrientation(method: OrientationMethod): void;
  close(): void;
}

/**
 * The compare legend, a strip pinned to the dock (no panel: it stays in view beside whichever panel is open):
 * one toggle per method shown — its line (colour and dash), its ghost's marker shape, its name — grouped by
 * position and orientation; click one to hide it. "All methods" unfolds the hidden ones too, to show them again.
 */
export class ComparePanel {
  readonly root = element('div', 'compare-panel');
  private readonly hint = element('span', 'compare-hint');
  private readonly positionLabel = element('span', 'compare-row-label');
  private readonly orientationLabel = element('span', 'compare-row-label');
  private readonly closeButton: HTMLButtonElement;
  private readonly moreButton: HTMLButtonElement;
  private readonly rows = { position: element('div', 'compare-row'), orientation: element('div', 'compare-row') };
  private expanded = false;
  /** Naive slerp's entry (the q and −q example): named, not a toggle (the example shows it). */
  private readonly naive = element('span', 'compare-chip orientation compare-extra');
  private readonly naiveName = element('span', 'compare-chip-name');
  private readonly chips: { kind: 'position' | 'orientation'; method: string; button: HTMLButtonElement; name: HTMLElement }[] = [];

  constructor(parent: HTMLElement, private readonly localizer: Localizer, handlers: ComparePanelHandlers) {
    this.closeButton = button('teach-panel-close', handlers.close);
    this.closeButton.textContent = '×';
    this.moreButton = button('compare-more', () => this.expand(!this.expanded));
    this.moreButton.setAttribute('aria-expanded', 'false');
    const { position: positions, orientation: orientations } = this.rows;
    positions.append(this.positionLabel);
    for (const method of POSITION_METHODS) positions.append(this.chip('position', method, POSITION_STYLES[method], () => handlers.togglePosition(method)));
    orientations.append(this.orientationLabel);
    for (const method of ORIENTATION_METHODS) orientations.append(this.chip('orientation', method, ORIENTATION_STYLES[method], () => handlers.toggleOrientation(method)));
    this.naive.style.setProperty('--method-color', NAIVE_SLERP_STYLE.css);
    this.naive.append(lineSwatch(NAIVE_SLERP_STYLE.css, NAIVE_SLERP_STYLE.plotDash), element('span', `method-shape shape-${NAIVE_SLERP_STYLE.shape}`), this.naiveName);
    this.naive.hidden = true;
    orientations.append(this.naive);
    const footer = element('div', 'compare-footer');
    footer.append(this.hint, this.moreButton, this.closeButton);
    this.root.append(positions, orientations, footer);
    this.root.hidden = true;
    parent.append(this.root);
    localizer.bind(() => this.relabel());
  }

  /** Shows the legend in compare mode, each toggle pressed when its method is shown; marks the current methods. */
  setState(fields: TeachFields, current: { position: PositionMethod; orientation: OrientationMethod }): void {
    this.root.hidden = !fields.compare;
    if (!fields.compare) this.expand(false);
    this.naive.hidden = !fields.naiveSlerp;
    for (const c of this.chips) {
      const hidden = c.kind === 'position' ? fields.hiddenPositions.includes(c.method as PositionMethod) : fields.hiddenOrientations.includes(c.method as OrientationMethod);
      c.button.setAttribute('aria-pressed', String(!hidden));
      c.button.classList.toggle('current', c.method === current[c.kind]);
    }
    this.fold();
  }

  /** Unfolds the legend to every method (hidden ones too) with the hint, or folds it back to the shown ones. */
  private expand(on: boolean): void {
    this.expanded = on;
    this.root.classList.toggle('expanded', on);
    this.moreButton.setAttribute('aria-expanded', String(on));
    this.fold();
  }

  /** Folded, a row with no method shown leaves the strip (an example may compare orientations alone). */
  private fold(): void {
    for (const kind of ['position', 'orientation'] as const) {
      const shown = this.chips.some((c) => c.kind === kind && c.button.getAttribute('aria-pressed') === 'true') || (kind === 'orientation' && !this.naive.hidden);
      this.rows[kind].hidden = !this.expanded && !shown;
    }
  }

  private chip(kind: 'position' | 'orientation', method: string, style: MethodStyle, onClick: () => void): HTMLButtonElement {
    const b = button(`compare-chip ${kind}`, onClick);
    b.dataset.method = method;
    b.style.setProperty('--method-color', style.css);
    const shape = element('span', `method-shape shape-${style.shape}`);
    const name = element('span', 'compare-chip-name');
    b.append(lineSwatch(style.css, style.plotDash), shape, name);
    this.chips.push({ kind, method, button: b, name });
    return b;
  }

  private relabel(): void {
    const t = this.localizer.t.bind(this.localizer);
    this.hint.textContent = t('compare.hint');
    this.positionLabel.textContent = t('compare.position');
    this.orientationLabel.textContent = t('compare.orientation');
    this.naiveName.textContent = t('orientation.slerp-naive');
    this.moreButton.textContent = t('compare.more');
    this.moreButton.title = t('compare.hint');
    this.closeButton.title = t('compare.close');
    this.closeButton.setAttribute('aria-label', t('compare.close'));
    for (const c of this.chips) {
      const name = c.kind === 'position' ? t(`position.${c.method as PositionMethod}`) : t(`orientation.${c.method as OrientationMethod}`);
      c.name.textContent = name;
      c.button.title = t('compare.toggle', { method: name });
    }
  }
}

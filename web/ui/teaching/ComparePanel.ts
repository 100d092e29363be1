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
 * The compare legend across the top: one toggle per method — its line (colour and dash), its ghost's marker
 * shape, its name — in a row for position and one for orientation. A pressed toggle is shown; click to hide.
 */
export class ComparePanel {
  readonly root = element('div', 'compare-panel');
  private readonly hint = element('span', 'compare-hint');
  private readonly positionLabel = element('span', 'compare-row-label');
  private readonly orientationLabel = element('span', 'compare-row-label');
  private readonly closeButton: HTMLButtonElement;
  /** Naive slerp's entry (the q and −q example): named, not a toggle (the example shows it). */
  private readonly naive = element('span', 'compare-chip orientation compare-extra');
  private readonly naiveName = element('span', 'compare-chip-name');
  private readonly chips: { kind: 'position' | 'orientation'; method: string; button: HTMLButtonElement; name: HTMLElement }[] = [];

  constructor(parent: HTMLElement, private readonly localizer: Localizer, handlers: ComparePanelHandlers) {
    this.closeButton = button('teach-panel-close', handlers.close);
    this.closeButton.textContent = '×';
    const positions = element('div', 'compare-row');
    positions.append(this.positionLabel);
    for (const method of POSITION_METHODS) positions.append(this.chip('position', method, POSITION_STYLES[method], () => handlers.togglePosition(method)));
    const orientations = element('div', 'compare-row');
    orientations.append(this.orientationLabel);
    for (const method of ORIENTATION_METHODS) orientations.append(this.chip('orientation', method, ORIENTATION_STYLES[method], () => handlers.toggleOrientation(method)));
    this.naive.style.setProperty('--method-color', NAIVE_SLERP_STYLE.css);
    this.naive.append(lineSwatch(NAIVE_SLERP_STYLE.css, NAIVE_SLERP_STYLE.plotDash), element('span', `method-shape shape-${NAIVE_SLERP_STYLE.shape}`), this.naiveName);
    this.naive.hidden = true;
    orientations.append(this.naive);
    const footer = element('div', 'compare-footer');
    footer.append(this.hint, this.closeButton);
    this.root.append(positions, orientations, footer);
    this.root.hidden = true;
    parent.append(this.root);
    localizer.bind(() => this.relabel());
  }

  /** Shows the panel in compare mode, each toggle pressed when its method is shown; marks the current methods. */
  setState(fields: TeachFields, current: { position: PositionMethod; orientation: OrientationMethod }): void {
    this.root.hidden = !fields.compare;
    this.naive.hidden = !fields.naiveSlerp;
    for (const c of this.chips) {
      const hidden = c.kind === 'position' ? fields.hiddenPositions.includes(c.method as PositionMethod) : fields.hiddenOrientations.includes(c.method as OrientationMethod);
      c.button.setAttribute('aria-pressed', String(!hidden));
      c.button.classList.toggle('current', c.method === current[c.kind]);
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
    this.closeButton.title = t('compare.close');
    this.closeButton.setAttribute('aria-label', t('compare.close'));
    for (const c of this.chips) {
      const name = c.kind === 'position' ? t(`position.${c.method as PositionMethod}`) : t(`orientation.${c.method as OrientationMethod}`);
      c.name.textContent = name;
      c.button.title = t('compare.toggle', { method: name });
    }
  }
}

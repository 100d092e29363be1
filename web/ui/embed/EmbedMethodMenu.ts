import { ORIENTATION_METHODS, POSITION_METHODS, type OrientationMethod, type PositionMethod, type Track } from '../../core/types';
import { element } from '../dom';
import type { Localizer } from '../strings';

/** Two small drop-downs for the embedded player (`?embed=menu`): the position and the orientation method. */
export class EmbedMethodMenu {
  private readonly root = element('div', 'embed-methods');
  private readonly position = element('select', 'embed-method');
  private readonly orientation = element('select', 'embed-method');

  constructor(
    parent: HTMLElement,
    private readonly localizer: Localizer,
    onChange: (choice: { position?: PositionMethod; orientation?: OrientationMethod }) => void,
  ) {
    this.position.addEventListener('change', () => onChange({ position: this.position.value as PositionMethod }));
    this.orientation.addEventListener('change', () => onChange({ orientation: this.orientation.value as OrientationMethod }));
    this.root.append(this.position, this.orientation);
    parent.append(this.root);
    localizer.bind(() => this.relabel());
  }

  /** Shows the track's methods. */
  setTrack(track: Track): void {
    this.position.value = track.position;
    this.orientation.value = track.orientation;
  }

  private relabel(): void {
    const t = this.localizer.t.bind(this.localizer);
    fill(this.position, POSITION_METHODS, (m) => t(`position.${m}`), t('menu.positionMethod'));
    fill(this.orientation, ORIENTATION_METHODS, (m) => t(`orientation.${m}`), t('menu.orientationMethod'));
  }
}

/** Replaces the options of `select` (keeping its value), labelled by `label`. */
function fill<T extends string>(select: HTMLSelectElement, values: readonly T[], label: (value: T) => string, name: string): void {
  const value = select.value;
  select.replaceChildren(...values.map((v) => new Option(label(v), v)));
  if (value) select.value = value;
  select.title = name;
  select.setAttribute('aria-label', name);
}


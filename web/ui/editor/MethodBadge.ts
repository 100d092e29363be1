import type { Track } from '../../core/types';
import { element } from '../dom';
import { methodWords } from '../methodWords';
import type { Localizer } from '../strings';

/** The current methods in large type at the top centre (readable from the back of a lecture hall); flashes on change. */
export class MethodBadge {
  readonly root = element('div', 'method-badge');
  private readonly position = element('span', 'badge-value');
  private readonly orientation = element('span', 'badge-value');
  private readonly positionName = element('span', 'badge-name');
  private readonly orientationName = element('span', 'badge-name');
  private track: Track | null = null;
  private shown = '';

  constructor(parent: HTMLElement, private readonly localizer: Localizer) {
    const a = element('span', 'badge-part');
    a.append(this.positionName, this.position);
    const b = element('span', 'badge-part');
    b.append(this.orientationName, this.orientation);
    this.root.append(a, b);
    this.root.setAttribute('aria-live', 'polite');
    parent.append(this.root);
    localizer.bind(() => this.render());
  }

  setTrack(track: Track): void {
    this.track = track;
    this.render();
  }

  private render(): void {
    const track = this.track;
    if (!track) return;
    const t = this.localizer.t.bind(this.localizer);
    this.positionName.textContent = t('badge.position');
    this.orientationName.textContent = t('badge.orientation');
    const { position, orientation } = methodWords(this.localizer, track);
    this.position.textContent = position;
    this.orientation.textContent = orientation;
    const key = `${track.position}|${track.tangents}|${track.orientation}|${track.eulerOrder}`;
    if (this.shown && key !== this.shown) this.flash();
    this.shown = key;
  }

  private flash(): void {
    this.root.classList.remove('flash');
    void this.root.offsetWidth; // restart the CSS animation
    this.root.classList.add('flash');
  }
}

import { isKeysTiming, type Track } from '../../core/types';
import { element } from '../dom';
import type { Localizer } from '../strings';

/** The track's timing in words ("Constant speed · Sine · Whole"), or null for the keys' own timing. */
export function timingWords(l: Localizer, track: Pick<Track, 'timing'>): string | null {
  const timing = track.timing;
  if (timing === undefined || isKeysTiming(timing)) return null;
  const words = [l.t(`timing.${timing.mode}`)];
  if (timing.ease !== 'none') words.push(l.t(`ease.${timing.ease}`), l.t(`easeScope.${timing.easeScope}`));
  return words.join(' · ');
}

/** The editor's method badge names a timing other than the keys' own in a part of its own (hidden otherwise). */
export class TimingBadge {
  private readonly part = element('span', 'badge-part');
  private readonly name = element('span', 'badge-name');
  private readonly value = element('span', 'badge-value');
  private track: Track | null = null;

  constructor(badge: HTMLElement, private readonly localizer: Localizer) {
    this.part.append(this.name, this.value);
    badge.append(this.part);
    localizer.bind(() => this.render());
  }

  setTrack(track: Track): void {
    this.track = track;
    this.render();
  }

  private render(): void {
    const words = this.track && timingWords(this.localizer, this.track);
    this.part.hidden = !words;
    this.name.textContent = this.localizer.t('badge.timing');
    this.value.textContent = words ?? '';
  }
}

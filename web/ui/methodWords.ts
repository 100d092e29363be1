import { isKeysTiming, resolvedMethods, type Track } from '../core/types';
import type { Localizer } from './strings';

/** The track's methods in words, as the badge shows them: "Hermite · Catmull-Rom", "Euler angles · XYZ". */
export function methodWords(l: Localizer, track: Track): { position: string; orientation: string } {
  const m = resolvedMethods(track);
  let position = l.t(`position.${m.position}`);
  if (m.position === 'hermite') position += ` · ${l.t(`tangents.${m.tangents}`)}`;
  let orientation = l.t(`orientation.${m.orientation}`);
  if (m.orientation === 'euler') orientation += ` · ${m.eulerOrder}`;
  return { position, orientation };
}

/** The track's timing in words ("Constant speed · Sine"), or null for the keys' own timing (the badge then says nothing). */
export function timingWords(l: Localizer, track: Track): string | null {
  const timing = track.timing;
  if (timing === undefined || isKeysTiming(timing)) return null;
  const words = [l.t(`timing.${timing.mode}`)];
  if (timing.ease !== 'none') words.push(l.t(`ease.${timing.ease}`), l.t(`easeScope.${timing.easeScope}`));
  return words.join(' · ');
}

/** Gives the 3D view's canvas its text alternative: what it shows of `track`. */
export function describeStage(canvas: HTMLCanvasElement, l: Localizer, track: Track): void {
  canvas.setAttribute('role', 'img');
  const label = l.t('stage.label', { n: track.keys.length, ...methodWords(l, track) });
  if (canvas.getAttribute('aria-label') !== label) canvas.setAttribute('aria-label', label);
}

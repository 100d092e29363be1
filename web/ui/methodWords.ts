import { resolvedMethods, type Track } from '../core/types';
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

/** Gives the 3D view's canvas its text alternative: what it shows of `track`. */
export function describeStage(canvas: HTMLCanvasElement, l: Localizer, track: Track): void {
  canvas.setAttribute('role', 'img');
  const label = l.t('stage.label', { n: track.keys.length, ...methodWords(l, track) });
  if (canvas.getAttribute('aria-label') !== label) canvas.setAttribute('aria-label', label);
}

import type { Key, Vec3 } from '../../web/core/types';
import type { SavedDocument } from '../../web/state/persistence/savedDocument';
import { toSavedDocument } from '../../web/state/persistence/documentIo';
import { defaultDocument, quatFromYawPitchRoll } from '../../web/state/document/StudioDocument';

/**
 * The default document with `count` keys one second apart (t = 1, 2, …): a wandering loop over the
 * stage, each key facing along it, as a link would carry it. For the largest documents a link may hold
 * (the load benchmark and the tests of big links).
 */
export function manyKeysDocument(count: number): SavedDocument {
  const base = defaultDocument();
  const keys: Key[] = Array.from({ length: count }, (_, i) => {
    const a = i * 0.37;
    const position: Vec3 = [6 * Math.cos(a), 1.5 + Math.sin(i * 0.11), 6 * Math.sin(a * 0.9)];
    return { time: i + 1, position, rotation: quatFromYawPitchRoll((i * 37) % 360, 10 * Math.sin(i * 0.2)) };
  });
  return toSavedDocument({ track: { ...base.track, keys }, view: base.view }, { model: { kind: 'builtin', name: 'airplane' } });
}

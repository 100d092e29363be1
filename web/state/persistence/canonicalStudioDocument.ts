import type { Key } from '../../core/types';
import { canonicalize } from './canonicalDocument';
import { freezeDocument, type StudioDocument } from '../document/StudioDocument';

/**
 * The store keeps its document canonical (as a link or a file stores it), so that sharing, saving
 * and autosaving change nothing the user sees: a link opens with exactly the sender's numbers.
 */

/**
 * `doc` in canonical form, frozen. Parts identical to `before`'s (which is canonical) are kept as
 * they are, so a view edit keeps the same track (nothing is recompiled) and a drag rounds one key.
 */
export function canonicalStudioDocument(doc: StudioDocument, before?: StudioDocument): StudioDocument {
  const sameTrack = doc.track === before?.track;
  const sameView = doc.view === before?.view;
  if (sameTrack && sameView) return doc;
  const known = new Set<Key>(before?.track.keys ?? []);
  const changed = sameTrack ? [] : doc.track.keys.filter((k) => !known.has(k));
  const canonical = canonicalize({ v: 1, track: { ...doc.track, keys: changed }, view: doc.view });
  const rounded = canonical.track.keys[Symbol.iterator]();
  const track = sameTrack ? doc.track : { ...canonical.track, keys: doc.track.keys.map((k) => (known.has(k) ? k : rounded.next().value!)) };
  return freezeDocument({ track, view: sameView ? doc.view : canonical.view });
}

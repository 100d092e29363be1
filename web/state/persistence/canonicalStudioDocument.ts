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
  const known = knownKeys(doc.track.keys, before?.track.keys ?? []);
  const changed = sameTrack ? [] : doc.track.keys.filter((k, i) => !known(k, i));
  const canonical = canonicalize({ v: 1, track: { ...doc.track, keys: changed }, view: doc.view });
  const rounded = canonical.track.keys[Symbol.iterator]();
  const track = sameTrack ? doc.track : { ...canonical.track, keys: doc.track.keys.map((k, i) => (known(k, i) ? k : rounded.next().value!)) };
  return freezeDocument({ track, view: sameView ? doc.view : canonical.view });
}

/**
 * Whether key `k` at `i` is one of `before` (so canonical already). Keys in place when the count is the same
 * (a drag step: compared by index, no set of a thousand keys per step), else looked up.
 */
function knownKeys(keys: readonly Key[], before: readonly Key[]): (k: Key, i: number) => boolean {
  if (keys.length === before.length) return (k, i) => k === before[i];
  const known = new Set<Key>(before);
  return (k) => known.has(k);
}

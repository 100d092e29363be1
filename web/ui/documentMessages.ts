import 'virtual:strings/documentWords'; // in a build, the words this chunk shows (scripts/chunkStrings.ts)
import type { DocumentError, Note } from '../state/persistence/documentReasons';
import { UnsavableDocument } from '../state/persistence/savableDocument';
import { refusalMessage } from './messages';
import { isStringId, type Localizer, type StringId } from './strings';

/**
 * The words for the validator's reason codes (web/state/persistence/documentReasons.ts): every document that
 * is refused or changed on the way in is explained in the user's language, never in the codec's English.
 */

/** The reason alone, e.g. "key 3's time must be after key 2's". */
export function reasonText(localizer: Localizer, reason: DocumentError | Note): string {
  const p = reason.params;
  switch (reason.reason) {
    case 'badField':
      return localizer.t('reason.badField', { expected: localizer.t(translatable(`expected.${p.expected}`, 'expected.object')) });
    case 'badLink':
      return localizer.t(translatable(`reason.badLink.${p.stage}`, 'reason.badLink.json'));
    case 'tooLong':
      return localizer.t(translatable(`reason.tooLong.${p.limit}`, 'reason.tooLong.hashLength'), p);
    default:
      return localizer.t(`reason.${reason.reason}`, p);
  }
}

/** Reasons about the whole document (its version is at path 'v', but "v: made by a newer version" helps nobody). */
const WHOLE_DOCUMENT: ReadonlySet<string> = new Set(['notADocument', 'newerVersion', 'badLink', 'tooLong', 'badFile']);

/** The reason with where it is in the document, e.g. "track.keys[2].time: not a finite number". */
export function documentErrorText(localizer: Localizer, error: DocumentError): string {
  const reason = reasonText(localizer, error);
  return error.path && !WHOLE_DOCUMENT.has(error.reason) ? localizer.t('reason.at', { path: error.path, reason }) : reason;
}

/** One sentence per kind of note (a hundred normalized rotations make one message, not a hundred). */
export function notesText(localizer: Localizer, notes: readonly Note[]): string[] {
  const keys = notes.filter((n) => n.reason === 'rotationNormalized').map((n) => n.params.key);
  if (keys.length === 0) return [];
  const shown = keys.length > 8 ? `${keys.slice(0, 8).join(', ')}, …` : keys.join(', ');
  return [localizer.t('note.rotationNormalized', { keys: shown, count: keys.length })];
}

/** The words for a refused edit, including one that would make a document the format cannot hold. */
export function editRefusalMessage(localizer: Localizer, error: unknown): string {
  if (error instanceof UnsavableDocument) return localizer.t('refusal.unsavable', { reason: documentErrorText(localizer, error.error) });
  return refusalMessage(localizer, error);
}

/** `id` when it names a string, else `fallback` (a reason parameter from a newer codec, say). */
function translatable(id: string, fallback: StringId): StringId {
  return isStringId(id) ? id : fallback;
}

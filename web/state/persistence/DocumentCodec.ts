import { zlibSync } from 'fflate';
import { encodeBase64url } from './base64url';
import { inflateBounded } from './boundedInflate';
import { canonicalize } from './canonicalDocument';
import { parseDocument, refusal, type ParseResult } from './documentSchema';
import { HASH_PARAMETER, isLinkFrame, linkDocument, linkFrame, MAX_DOCUMENT_BYTES, NOT_JSON, parseJson, type LinkResult } from './linkPayload';
import { type SavedDocument } from './savedDocument';
import { prettyJson } from './prettyJson';

/**
 * A document in a link and in a file.
 *
 * Link: `#d=<payload>`, payload = base64url, unpadded, of zlib (DEFLATE level 9 with an Adler-32 checksum) of the compact JSON of
 * the canonical document. The format version is inside the JSON (`v`), so `d` never changes meaning;
 * another encoding would take another letter. The hash may hold other `&`-separated parameters
 * (`#d=…&embed=1`): decodeHash reads only `d`.
 * File: the canonical document as indented JSON (a `.json` file).
 * Both hold canonicalize(doc), so decoding gives back exactly canonicalize(doc).
 */

export { HASH_PARAMETER, MAX_DOCUMENT_BYTES, MAX_HASH_LENGTH, type LinkResult, type NoDocumentInLink } from './linkPayload';
/** The most characters of a file's text. */
export const MAX_FILE_LENGTH = 5 * 1024 * 1024;

/** The location hash (with its '#') that holds `doc`. */
export function encodeToHash(doc: SavedDocument): string {
  const json = new TextEncoder().encode(JSON.stringify(canonicalize(doc)));
  return `#${HASH_PARAMETER}=${encodeBase64url(zlibSync(json, { level: 9 }))}`;
}

/** The document in a location hash (with or without its '#'); never throws. */
export function decodeHash(hash: string): LinkResult {
  const frame = linkFrame(hash);
  return isLinkFrame(frame) ? linkDocument(frame, inflateBounded(frame.body, MAX_DOCUMENT_BYTES)) : frame;
}

/** The text of a `.json` file holding `doc`. */
export function serializeDocument(doc: SavedDocument): string {
  return `${prettyJson(canonicalize(doc))}\n`;
}

/** The document in a file's text; never throws. */
export function parseDocumentText(text: string): ParseResult {
  if (text.length > MAX_FILE_LENGTH) return refusal('tooLong', '', { limit: 'fileLength', max: MAX_FILE_LENGTH });
  // Some editors start a UTF-8 file with a byte-order mark, which JSON.parse refuses.
  const json = parseJson(text.replace(/^\uFEFF/, ''));
  return json === NOT_JSON ? refusal('badFile') : parseDocument(json);
}

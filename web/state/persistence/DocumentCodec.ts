import { zlibSync } from 'fflate';
import { decodeBase64url, encodeBase64url } from './base64url';
import { inflateBounded } from './boundedInflate';
import { canonicalize } from './canonicalDocument';
import { parseDocument, refusal, type ParseResult } from './documentSchema';
import { type SavedDocument } from './savedDocument';
import { prettyJson } from './prettyJson';
import { adler32, unwrapZlib } from './zlibFrame';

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

export const HASH_PARAMETER = 'd';
/** Checked before anything is decoded. */
export const MAX_HASH_LENGTH = 200_000;
/** The most JSON a link may expand to: a deflate bomb stops here. */
export const MAX_DOCUMENT_BYTES = 2 * 1024 * 1024;
/** The most characters of a file's text. */
export const MAX_FILE_LENGTH = 5 * 1024 * 1024;

/** A link with no document in it (no `d` parameter): nothing to load, nothing wrong. */
export interface NoDocumentInLink {
  readonly ok: false;
  readonly empty: true;
}

export type LinkResult = ParseResult | NoDocumentInLink;

const NO_DOCUMENT: NoDocumentInLink = Object.freeze({ ok: false, empty: true });

/** The location hash (with its '#') that holds `doc`. */
export function encodeToHash(doc: SavedDocument): string {
  const json = new TextEncoder().encode(JSON.stringify(canonicalize(doc)));
  return `#${HASH_PARAMETER}=${encodeBase64url(zlibSync(json, { level: 9 }))}`;
}

/** The document in a location hash (with or without its '#'); never throws. */
export function decodeHash(hash: string): LinkResult {
  if (hash.length > MAX_HASH_LENGTH) return refusal('tooLong', '', { limit: 'hashLength', max: MAX_HASH_LENGTH });
  const payload = hashParameter(hash, HASH_PARAMETER);
  if (payload === undefined) return NO_DOCUMENT;
  const compressed = decodeBase64url(payload);
  if (!compressed) return badLink('base64');
  const frame = unwrapZlib(compressed);
  if (!frame) return badLink('deflate');
  const inflated = inflateBounded(frame.body, MAX_DOCUMENT_BYTES);
  if (!inflated.ok) {
    return inflated.reason === 'tooLarge' ? refusal('tooLong', '', { limit: 'documentBytes', max: MAX_DOCUMENT_BYTES }) : badLink('deflate');
  }
  if (adler32(inflated.bytes) !== frame.checksum) return badLink('checksum');
  const text = decodeUtf8(inflated.bytes);
  if (text === undefined) return badLink('text');
  const json = parseJson(text);
  return json === NOT_JSON ? badLink('json') : parseDocument(json);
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

/** The value of `name` in a hash such as '#d=…&embed=1'; undefined when absent. */
function hashParameter(hash: string, name: string): string | undefined {
  const prefix = `${name}=`;
  return hash.replace(/^#/, '').split('&').find((part) => part.startsWith(prefix))?.slice(prefix.length);
}

function badLink(stage: 'base64' | 'deflate' | 'checksum' | 'text' | 'json'): ParseResult {
  return refusal('badLink', '', { stage });
}

/** Strict UTF-8: a damaged byte is an error, not a replacement character. */
function decodeUtf8(bytes: Uint8Array): string | undefined {
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return undefined;
  }
}

const NOT_JSON = Symbol('not JSON');

function parseJson(text: string): unknown {
  try {
    return JSON.parse(text) as unknown;
  } catch {
    return NOT_JSON;
  }
}

import { decodeBase64url } from './base64url';
import { parseDocument, refusal, type ParseResult } from './documentSchema';
import type { InflateResult } from './inflateResult';
import { adler32, unwrapZlib } from './zlibFrame';

// Reading a link's document (the format: DocumentCodec.ts), all but expanding its DEFLATE stream: shared by the
// editor's reader (decodeHash, with fflate) and the embedded player's (readLink, with the browser's inflater).

export const HASH_PARAMETER = 'd';
/** Checked before anything is decoded. */
export const MAX_HASH_LENGTH = 200_000;
/** The most JSON a link may expand to: a deflate bomb stops here. */
export const MAX_DOCUMENT_BYTES = 2 * 1024 * 1024;

/** A link with no document in it (no `d` parameter): nothing to load, nothing wrong. */
export interface NoDocumentInLink {
  readonly ok: false;
  readonly empty: true;
}

export type LinkResult = ParseResult | NoDocumentInLink;

/** The DEFLATE stream a link holds and the checksum of what it expands to. */
export interface LinkFrame {
  readonly body: Uint8Array;
  readonly checksum: number;
}

const NO_DOCUMENT: NoDocumentInLink = Object.freeze({ ok: false, empty: true });

/** The stream in a location hash (with or without its '#'), or the answer already: no document, or why not. */
export function linkFrame(hash: string): LinkFrame | LinkResult {
  if (hash.length > MAX_HASH_LENGTH) return refusal('tooLong', '', { limit: 'hashLength', max: MAX_HASH_LENGTH });
  const payload = hashParameter(hash, HASH_PARAMETER);
  if (payload === undefined) return NO_DOCUMENT;
  const compressed = decodeBase64url(payload);
  if (!compressed) return badLink('base64');
  return unwrapZlib(compressed) ?? badLink('deflate');
}

/** The document of a link whose stream `frame` expanded to `inflated` (within MAX_DOCUMENT_BYTES), or why not. */
export function linkDocument(frame: LinkFrame, inflated: InflateResult): ParseResult {
  if (!inflated.ok) {
    return inflated.reason === 'tooLarge' ? refusal('tooLong', '', { limit: 'documentBytes', max: MAX_DOCUMENT_BYTES }) : badLink('deflate');
  }
  if (adler32(inflated.bytes) !== frame.checksum) return badLink('checksum');
  const text = decodeUtf8(inflated.bytes);
  if (text === undefined) return badLink('text');
  const json = parseJson(text);
  return json === NOT_JSON ? badLink('json') : parseDocument(json);
}

export const isLinkFrame = (read: LinkFrame | LinkResult): read is LinkFrame => 'body' in read;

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

export const NOT_JSON = Symbol('not JSON');

export function parseJson(text: string): unknown {
  try {
    return JSON.parse(text) as unknown;
  } catch {
    return NOT_JSON;
  }
}

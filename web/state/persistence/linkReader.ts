import { isLinkFrame, linkDocument, linkFrame, MAX_DOCUMENT_BYTES, type LinkResult } from './linkPayload';
import { inflateStreamBounded } from './streamInflate';

/** decodeHash (DocumentCodec.ts) without fflate: the same answer for every hash, a moment later. Never rejects. */
export async function readLink(hash: string): Promise<LinkResult> {
  const frame = linkFrame(hash);
  return isLinkFrame(frame) ? linkDocument(frame, await inflateStreamBounded(frame.body, MAX_DOCUMENT_BYTES)) : frame;
}

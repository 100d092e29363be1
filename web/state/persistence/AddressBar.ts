import { encodeToHash, HASH_PARAMETER } from './DocumentCodec';
import { Debounced } from './Debounced';
import type { SavedDocument } from './savedDocument';

/** How long the address bar waits after the last change before it follows (a drag is one write). */
export const ADDRESS_DELAY_MS = 300;

/** `hash` with its document parameter replaced by the one of `documentHash` ('#d=…'); other parameters stay. */
export function withDocumentHash(hash: string, documentHash: string): string {
  const others = hash.replace(/^#/, '').split('&').filter((part) => part !== '' && !part.startsWith(`${HASH_PARAMETER}=`));
  return [documentHash.replace(/^#/, ''), ...others].join('&');
}

/** The address `href` with `doc` in its hash (and the query `search` instead of its own, when given). */
export function documentUrl(href: string, doc: SavedDocument, search?: string): string {
  const url = new URL(href);
  url.hash = withDocumentHash(url.hash, encodeToHash(doc));
  if (search !== undefined) url.search = search;
  return url.href;
}

/**
 * Keeps the address bar on the current document (history.replaceState, so no history entry per
 * edit), a little after the last change: a copied address is always the current document.
 */
export class AddressBar {
  private readonly writer = new Debounced(() => this.write(), ADDRESS_DELAY_MS);
  /** The hash this wrote last, to tell it from one the user typed or followed. */
  private written = '';

  constructor(private readonly current: () => SavedDocument) {}

  /** Follows the document a little later. */
  schedule(): void {
    this.writer.schedule();
  }

  /** Follows it now. */
  writeNow(): void {
    this.writer.cancel();
    this.write();
  }

  /** Writes a pending change now (before the page goes away). */
  flush(): void {
    this.writer.flush();
  }

  /** True when `hash` is the one this wrote last. */
  wrote(hash: string): boolean {
    return hash.replace(/^#/, '') === this.written;
  }

  private write(): void {
    const href = documentUrl(location.href, this.current());
    const hash = new URL(href).hash.replace(/^#/, '');
    if (hash === this.written && location.hash.replace(/^#/, '') === hash) return;
    this.written = hash;
    history.replaceState(history.state, '', href);
  }
}

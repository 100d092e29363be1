import type { Language } from '../strings';

/** How the page was asked to run as an embedded player (`index.html?embed`, `?embed=menu`, `&lang=ja`). */
export interface EmbedOptions {
  /** Show the method menu, so viewers can switch the interpolation methods. */
  readonly menu: boolean;
  /** The player's language, when the host fixed it (else the viewer's browser decides). */
  readonly language: Language | null;
}

/** The embed options of a query string, or null when the page is the editor. */
export function embedOptions(search: string): EmbedOptions | null {
  const params = new URLSearchParams(search);
  if (!params.has('embed')) return null;
  const lang = params.get('lang');
  return { menu: params.get('embed') === 'menu', language: lang === 'ja' || lang === 'en' ? lang : null };
}

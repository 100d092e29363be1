import type { Language } from '../strings';

/** How the page was asked to run as an embedded player (`index.html?embed`, `?embed=menu`, `&times`, `&badge=0`, `&lang=ja`). */
export interface EmbedOptions {
  /** Show the method menu, so viewers can switch the interpolation methods. */
  readonly menu: boolean;
  /** Label each key with its time as well as its number. */
  readonly times: boolean;
  /** Show the method badge (the default; `badge=0` hides it). */
  readonly badge: boolean;
  /** The player's language, when the host fixed it (else the viewer's browser decides). */
  readonly language: Language | null;
}

/** The embed options of a query string, or null when the page is the editor. */
export function embedOptions(search: string): EmbedOptions | null {
  const params = new URLSearchParams(search);
  if (!params.has('embed')) return null;
  const lang = params.get('lang');
  return {
    menu: params.get('embed') === 'menu', times: params.has('times'), badge: params.get('badge') !== '0',
    language: lang === 'ja' || lang === 'en' ? lang : null,
  };
}

/** The query string that asks for `options` (embedOptions reads it back). */
export function embedQuery(options: EmbedOptions): string {
  let query = options.menu ? '?embed=menu' : '?embed';
  if (options.times) query += '&times';
  if (!options.badge) query += '&badge=0';
  if (options.language) query += `&lang=${options.language}`;
  return query;
}

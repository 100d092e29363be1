import { crowdSize } from './ui/crowd/crowdOptions';
import { embedOptions, type EmbedOptions } from './ui/embed/embedOptions';

/**
 * Which page the address asks for: `?embed…` the player for an iframe on a course page, `?crowd=N` the batch
 * sampler's showcase, else the editor (which says so when `?crowd=` held a count it cannot show).
 */
export type PageMode =
  | { readonly kind: 'embed'; readonly options: EmbedOptions }
  | { readonly kind: 'crowd'; readonly count: number }
  | { readonly kind: 'editor'; readonly crowdInvalid: boolean };

export function pageMode(search: string): PageMode {
  const embed = embedOptions(search);
  if (embed) return { kind: 'embed', options: embed };
  const crowd = crowdSize(search);
  if (typeof crowd === 'number') return { kind: 'crowd', count: crowd };
  return { kind: 'editor', crowdInvalid: crowd === 'invalid' };
}

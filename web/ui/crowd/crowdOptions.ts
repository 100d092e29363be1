/** The most instances a `?crowd=N` page animates: beyond it a student's laptop runs out of memory first. */
export const MAX_CROWD = 100_000;
export const DEFAULT_CROWD = 10_000;

/**
 * The crowd size asked for by the query (`?crowd` or `?crowd=N`), null when the page is not a crowd,
 * or 'invalid' for a value that is not a whole number from 1 to MAX_CROWD.
 */
export function crowdSize(search: string): number | null | 'invalid' {
  const params = new URLSearchParams(search);
  if (!params.has('crowd')) return null;
  const text = params.get('crowd') ?? '';
  if (text === '') return DEFAULT_CROWD;
  if (!/^\d{1,6}$/.test(text)) return 'invalid';
  const n = Number(text);
  return n >= 1 && n <= MAX_CROWD ? n : 'invalid';
}

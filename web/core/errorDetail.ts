/** A caught value's text for a message: an Error's message, anything else as a string. */
export function errorDetail(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

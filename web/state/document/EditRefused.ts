/** Why an edit was refused, as an id of web/ui/strings.ts plus its parameters (the UI words it). */
export type RefusalReason = 'timeCollision' | 'notANumber' | 'noSuchKey' | 'lastKey';

/** Thrown by applyEdit for an edit that makes no sense for the current document. */
export class EditRefused extends Error {
  readonly reason: RefusalReason;
  readonly params: Readonly<Record<string, string | number>>;

  constructor(reason: RefusalReason, params: Record<string, string | number> = {}) {
    super(`edit refused: ${reason} ${JSON.stringify(params)}`);
    this.name = 'EditRefused';
    this.reason = reason;
    this.params = params;
  }
}

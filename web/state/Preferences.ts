import { Emitter } from './Emitter';
import { browserStorage } from './persistence/SlotStorage';

export type Theme = 'dark' | 'light';

/** The UI scales presentation mode offers. */
export const PRESENT_SCALES = [1.25, 1.5, 1.75, 2] as const;

/** How this browser's user likes the editor: kept in localStorage, never in a document or a link. */
export interface PreferenceFields {
  readonly theme: Theme;
  /** The UI's scale while presenting. */
  readonly presentScale: number;
  /** The first-use hint was seen through (a key added or the hint closed). */
  readonly hintDone: boolean;
}

const DEFAULTS: PreferenceFields = { theme: 'dark', presentScale: 1.5, hintDone: false };
const STORAGE_KEY = 'keyframe-studio:preferences';

/** Only known fields of the right kind count; anything else in storage is the default. */
function parse(text: string | null): PreferenceFields {
  let raw: unknown = null;
  try {
    raw = text === null ? null : JSON.parse(text);
  } catch {
    raw = null;
  }
  const r = (typeof raw === 'object' && raw !== null ? raw : {}) as Record<string, unknown>;
  return {
    theme: r.theme === 'light' ? 'light' : 'dark',
    presentScale: PRESENT_SCALES.find((s) => s === r.presentScale) ?? DEFAULTS.presentScale,
    hintDone: r.hintDone === true,
  };
}

/** The user's preferences, read at start and saved on each change (a refused storage keeps them for the session). */
export class Preferences {
  private fields: PreferenceFields;
  private readonly changes = new Emitter<PreferenceFields>();

  constructor(private readonly storage: () => Storage | null = browserStorage) {
    let text: string | null = null;
    try {
      text = storage()?.getItem(STORAGE_KEY) ?? null;
    } catch {
      text = null;
    }
    this.fields = parse(text);
  }

  get value(): PreferenceFields {
    return this.fields;
  }

  set(patch: Partial<PreferenceFields>): void {
    const next = { ...this.fields, ...patch };
    if ((Object.keys(next) as (keyof PreferenceFields)[]).every((k) => next[k] === this.fields[k])) return;
    this.fields = next;
    try {
      this.storage()?.setItem(STORAGE_KEY, JSON.stringify(next));
    } catch {
      // full or blocked storage: the preference holds until the page closes
    }
    this.changes.emit(next);
  }

  subscribe(listener: (fields: PreferenceFields) => void): () => void {
    return this.changes.on(listener);
  }
}

/**
 * Code fetched on first use (a dynamic import and what is built from it). Loads made while it is on its way share
 * one fetch; once it came its value is kept. A failed fetch (offline before the chunk was cached, a new version on
 * the server) goes to `onError` once and is forgotten, so the next load fetches again.
 */
export class LazyChunk<T> {
  private pending: Promise<T | null> | null = null;
  private value: T | null = null;

  constructor(
    private readonly make: () => Promise<T>,
    /** Says why the chunk could not be fetched; a load from here is a new try. */
    private readonly onError: (error: unknown) => void,
  ) {}

  /** What the chunk built, or null before it came. */
  get loaded(): T | null {
    return this.value;
  }

  /** True while the chunk is on its way. */
  get loading(): boolean {
    return this.pending !== null && this.value === null;
  }

  /** The chunk's value, fetched the first time; null when the fetch failed. */
  load(): Promise<T | null> {
    this.pending ??= this.make().then(
      (value) => (this.value = value),
      (error: unknown) => {
        this.pending = null;
        this.onError(error);
        return null;
      },
    );
    return this.pending;
  }
}

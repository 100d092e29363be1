// Code fetched on first use (web/core/LazyChunk.ts): one fetch for callers at once, a failure told once and
// forgotten so that the next use fetches again, the value kept once it came.
import { describe, expect, it } from 'vitest';
import { LazyChunk } from '../../web/core/LazyChunk';

/** A stand-in for `import()`: each call is counted and settled by hand. */
function fetcher() {
  const calls: { resolve(value: string): void; reject(error: unknown): void }[] = [];
  const make = () => new Promise<string>((resolve, reject) => calls.push({ resolve, reject }));
  return { calls, make };
}

describe('LazyChunk', () => {
  it('shares one fetch between loads made while it is under way, and keeps its value', async () => {
    const { calls, make } = fetcher();
    const chunk = new LazyChunk(make, () => {});
    expect(chunk.loading).toBe(false);
    expect(chunk.loaded).toBeNull();
    const a = chunk.load();
    const b = chunk.load();
    expect(b).toBe(a);
    expect(calls).toHaveLength(1);
    expect(chunk.loading).toBe(true);
    calls[0].resolve('views');
    expect(await a).toBe('views');
    expect(await b).toBe('views');
    expect(chunk.loading).toBe(false);
    expect(chunk.loaded).toBe('views');
    expect(await chunk.load()).toBe('views');
    expect(calls).toHaveLength(1);
  });

  it('tells a failed fetch once to every waiting caller as null, then fetches again on the next load', async () => {
    const { calls, make } = fetcher();
    const errors: unknown[] = [];
    const chunk = new LazyChunk(make, (error) => errors.push(error));
    const a = chunk.load();
    const b = chunk.load();
    const offline = new TypeError('Failed to fetch dynamically imported module');
    calls[0].reject(offline);
    expect(await a).toBeNull();
    expect(await b).toBeNull();
    expect(errors).toEqual([offline]);
    expect(chunk.loading).toBe(false);
    expect(chunk.loaded).toBeNull();

    const retry = chunk.load();
    expect(calls).toHaveLength(2);
    expect(chunk.loading).toBe(true);
    calls[1].resolve('views');
    expect(await retry).toBe('views');
    expect(chunk.loaded).toBe('views');
    expect(errors).toHaveLength(1);
  });

  it('lets the failure handler start the next try at once', async () => {
    const { calls, make } = fetcher();
    let retried: Promise<string | null> | null = null;
    const chunk = new LazyChunk(make, () => (retried ??= chunk.load()));
    const first = chunk.load();
    calls[0].reject(new Error('offline'));
    expect(await first).toBeNull();
    expect(calls).toHaveLength(2);
    calls[1].resolve('views');
    expect(await retried).toBe('views');
  });
});

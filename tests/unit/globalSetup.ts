// Vitest global setup of the unit tests: (re)builds the WASM core from wasm/src, so a change to the C++
// shows up in the very next test run. A no-op when neither sources nor flags changed.

/** What scripts/build-wasm.mjs exports (it is plain JS, so typed here). */
export interface BuildScript {
  /** Builds every variant whose sources or flags changed; returns the names built. */
  buildWasm(options?: { force?: boolean; log?: (message: string) => void }): string[];
}

/** Imports scripts/build-wasm.mjs (through a URL, so TypeScript needs no declaration file for it). */
export async function importBuildScript(): Promise<BuildScript> {
  return (await import(/* @vite-ignore */ new URL('../../scripts/build-wasm.mjs', import.meta.url).href)) as BuildScript;
}

export default async function setup(): Promise<void> {
  (await importBuildScript()).buildWasm();
}

// Download sizes: the two .wasm builds and the built app's JavaScript, raw and gzipped (node:zlib).
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { WASM_FILES } from '../web/core/index';

/** One file's size. */
export interface FileSize {
  name: string;
  bytes: number;
  gzipBytes: number;
}

function sizeOf(path: string, name: string): FileSize {
  const data = readFileSync(path);
  return { name, bytes: data.length, gzipBytes: gzipSync(data, { level: 9 }).length };
}

/** The .wasm files in `wasmDir`. */
export function wasmSizes(wasmDir: string): FileSize[] {
  return Object.values(WASM_FILES).map((file) => sizeOf(join(wasmDir, file), file));
}

/** The app's JS chunks in `distDir`/assets and when the newest was built, or null if the app is not built. */
export function appJsSizes(distDir: string): { files: FileSize[]; built: Date } | null {
  const assets = join(distDir, 'assets');
  if (!existsSync(assets)) return null;
  const names = readdirSync(assets).filter((f) => f.endsWith('.js')).sort();
  const built = new Date(Math.max(0, ...names.map((f) => statSync(join(assets, f)).mtimeMs)));
  return { files: names.map((f) => sizeOf(join(assets, f), `assets/${f}`)), built };
}

#!/usr/bin/env node
// `npm run bench`: bundles bench/main.ts (TypeScript) with vite's build API in SSR mode into .cache/bench/
// (Node 20 cannot strip types), builds the app into dist/ if it is missing (for its JS size), then runs the
// bundle in a fresh Node with --expose-gc. Env: BENCH_SIZES=1000,10000 picks the track counts.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const outDir = join(root, '.cache', 'bench');

await build({
  configFile: false,
  root,
  logLevel: 'warn',
  build: {
    ssr: join(root, 'bench', 'main.ts'),
    outDir,
    emptyOutDir: true,
    target: 'node20',
    minify: false,
    rollupOptions: { output: { entryFileNames: 'main.mjs' } },
  },
  ssr: { noExternal: true }, // one self-contained file: three and gl-matrix bundled in
});

if (!existsSync(join(root, 'dist', 'assets'))) {
  console.log('[bench] dist/ is missing: building the app (npx vite build) for its JS size');
  const built = spawnSync('npx', ['vite', 'build', '--logLevel', 'warn'], { cwd: root, stdio: 'inherit' });
  if (built.status !== 0) console.log('[bench] the app build failed; the size table will say so');
}

const result = spawnSync(process.execPath, ['--expose-gc', join(outDir, 'main.mjs')], {
  cwd: root,
  stdio: 'inherit',
  env: { ...process.env, BENCH_ROOT: root },
});
process.exit(result.status ?? 1);

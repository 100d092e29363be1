#!/usr/bin/env node
// `npm run bench`: bundles bench/main.ts (TypeScript) into .cache/bench/main/ (bench/bundle.mjs), builds the app
// into dist/ if it is missing (for its JS size), then runs the bundle in a fresh Node with --expose-gc.
// Env: BENCH_SIZES=1000,10000 picks the track counts. (`npm run bench` then runs bench/load.mjs, the load times.)
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { bundleBench } from './bundle.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const bundle = await bundleBench(root, 'main.ts', 'main');

if (!existsSync(join(root, 'dist', 'assets'))) {
  console.log('[bench] dist/ is missing: building the app (npx vite build) for its JS size');
  const built = spawnSync('npx', ['vite', 'build', '--logLevel', 'warn'], { cwd: root, stdio: 'inherit' });
  if (built.status !== 0) console.log('[bench] the app build failed; the size table will say so');
}

const result = spawnSync(process.execPath, ['--expose-gc', bundle], {
  cwd: root,
  stdio: 'inherit',
  env: { ...process.env, BENCH_ROOT: root },
});
process.exit(result.status ?? 1);

#!/usr/bin/env node
// `npm run bench:load` (and the end of `npm run bench`): the time from navigation start to the first drawn
// frame in headless Chromium, for the default editor and a 1,000-key link. Builds the app into
// .cache/bench/app/ (so the figures are the current code's), bundles bench/loadMain.ts and runs it.
// Env: BENCH_DIST=folder times that build as it is instead (e.g. an older one, for a before/after);
// BENCH_COMPARE=folder times that build too, load by load beside this one (a fair before/after on a busy machine);
// BENCH_LOADS=n timed loads per case (default 5); BENCH_CASES='editor, throttled' only the cases whose names hold one of the `|`-separated parts; BENCH_TRACE=1 (or =throttled) traces three cold loads of the
// editor instead (bench/loadTrace.ts: where the time goes, piece by piece); BENCH_GRAPHICS=swiftshader-gpu runs
// the browser with SwiftShader taken for a GPU, as the figures before 2026-12-15 (bench/benchBrowser.ts).
import { spawnSync } from 'node:child_process';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { bundleBench } from './bundle.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
let dist = process.env.BENCH_DIST ? resolve(process.env.BENCH_DIST) : undefined;
if (!dist) {
  dist = join(root, '.cache', 'bench', 'app');
  await build({ root, logLevel: 'warn', build: { outDir: dist, emptyOutDir: true } });
}
const bundle = process.env.BENCH_TRACE ? await bundleBench(root, 'loadTrace.ts', 'load-trace') : await bundleBench(root, 'loadMain.ts', 'load');
const compare = process.env.BENCH_COMPARE ? { BENCH_COMPARE: resolve(process.env.BENCH_COMPARE) } : {};
const result = spawnSync(process.execPath, [bundle], { cwd: root, stdio: 'inherit', env: { ...process.env, BENCH_DIST: dist, ...compare } });
process.exit(result.status ?? 1);

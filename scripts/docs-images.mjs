#!/usr/bin/env node
// Remakes the layout images committed in docs/ (layout-panels-1280x800.png, layout-phone-390x844.png,
// layout-presenting-1920x1080.png) from a fresh build. The browser tests write their screenshots into
// test-results/ (ignored by git) and into docs/ only when this script asks them to (KF_DOCS_IMAGES=1).
//   node scripts/docs-images.mjs
import { execFileSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const dist = join(root, '.cache', 'dist-docs-images');
/** The layout test's screens whose pictures docs/ keeps. */
const SCREENS = 'laptop 1280×800|phone 390×844|projector 1920×1080';

function run(cmd, args, extraEnv = {}) {
  execFileSync(cmd, args, { stdio: 'inherit', cwd: root, env: { ...process.env, ...extraEnv } });
}

run('node', ['scripts/setup.mjs', '--browser']);
run('npx', ['vite', 'build', '--outDir', dist, '--emptyOutDir']);
run('npx', ['vitest', 'run', '--project', 'browser', 'tests/e2e/layout-geometry.test.ts', '-t', SCREENS], { KF_DIST: dist, KF_DOCS_IMAGES: '1' });

#!/usr/bin/env node
// Makes a fresh clone runnable: installs what is missing, then builds the WASM core.
//   node scripts/setup.mjs            npm packages, emscripten, the .wasm files (for `npm start`)
//   node scripts/setup.mjs --browser  also Chromium and g++ (for the browser and C++ export tests in `npm test`)
// Only Node's own modules are used here: this runs before node_modules exists.
import { execFileSync, spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, lstatSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const wantBrowser = process.argv.includes('--browser');
export const CHROMIUM = '/usr/bin/chromium';

function say(msg) {
  console.log(`[setup] ${msg}`);
}

function fail(msg) {
  console.error(`[setup] ${msg}`);
  process.exit(1);
}

function has(cmd) {
  return spawnSync('sh', ['-c', `command -v ${cmd}`], { stdio: 'ignore' }).status === 0;
}

function run(cmd, args, extraEnv = {}) {
  execFileSync(cmd, args, { stdio: 'inherit', cwd: root, env: { ...process.env, ...extraEnv } });
}

/**
 * npm packages from the lock file, when node_modules is missing or was installed from another lock. The lock's hash
 * is stamped into node_modules after `npm ci` (a checkout's file times say nothing about the lock's content).
 */
function ensureNodeModules() {
  const modules = join(root, 'node_modules');
  const stamp = join(modules, '.keyframe-studio-lock');
  const hash = createHash('sha256').update(readFileSync(join(root, 'package-lock.json'))).digest('hex');
  if (existsSync(stamp) && readFileSync(stamp, 'utf8').trim() === hash) return;
  // A link to another checkout's install is that checkout's to update: `npm ci` here would empty it for both.
  if (existsSync(modules) && lstatSync(modules).isSymbolicLink()) {
    say('node_modules is a link to another install: not reinstalling it (run npm ci there if the locks differ)');
    return;
  }
  // An install made before the stamp existed, from this lock or a newer one.
  const installed = join(modules, '.package-lock.json');
  if (!existsSync(stamp) && existsSync(installed) && statSync(installed).mtimeMs >= statSync(join(root, 'package-lock.json')).mtimeMs) {
    writeFileSync(stamp, `${hash}\n`);
    return;
  }
  say('installing npm packages from package-lock.json (npm ci)');
  run('npm', ['ci', '--no-audit', '--no-fund']);
  writeFileSync(stamp, `${hash}\n`);
}

let aptUpdated = false;
/** Debian packages through apt-get, when this is a Debian-like machine and we are root. */
function aptInstall(pkg, why) {
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (!has('apt-get') || !isRoot) {
    fail(`${why} is missing. Install it by hand (Debian/Ubuntu: sudo apt-get install ${pkg}); see README.md.`);
  }
  const env = { DEBIAN_FRONTEND: 'noninteractive' };
  if (!aptUpdated) {
    say('apt-get update');
    run('apt-get', ['update'], env);
    aptUpdated = true;
  }
  say(`apt-get install ${pkg} (${why})`);
  run('apt-get', ['install', '-y', pkg], env);
}

function ensureEmscripten() {
  if (has('emcc')) return;
  aptInstall('emscripten', 'emscripten (emcc), which compiles the C++ core');
  if (!has('emcc')) fail('emcc is still missing after installing emscripten');
}

function ensureChromium() {
  if (existsSync(CHROMIUM)) return;
  aptInstall('chromium', 'Chromium, which runs the browser tests');
  if (!existsSync(CHROMIUM)) fail(`${CHROMIUM} is still missing after installing chromium`);
}

/** g++, which compiles the C++ the app exports for the lecture's sample program (tests/unit/cpp-export.test.ts). */
function ensureCompiler() {
  if (has('g++')) return;
  aptInstall('g++', 'g++, which compiles the exported C++ in the tests');
  if (!has('g++')) fail('g++ is still missing after installing g++');
}

/** A Japanese font, so the browser tests' screenshots show the Japanese UI as a person sees it. */
function ensureJapaneseFont() {
  const fonts = spawnSync('fc-list', [':lang=ja'], { encoding: 'utf8' });
  if (fonts.status === 0 && fonts.stdout.trim() !== '') return;
  aptInstall('fonts-ipafont-gothic', 'a Japanese font for the browser');
}

ensureNodeModules();
ensureEmscripten();
if (wantBrowser) {
  ensureChromium();
  ensureJapaneseFont();
  ensureCompiler();
}
const { buildWasm } = await import('./build-wasm.mjs');
buildWasm({ log: say });

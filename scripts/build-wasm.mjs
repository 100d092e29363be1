#!/usr/bin/env node
// Builds the C++ core (wasm/src) into standalone .wasm files in public/wasm/, one per variant.
// Skips a variant whose sources and flags have not changed since its last build (a hash file beside it).
import { createHash } from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readdirSync, readFileSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const srcDir = join(root, 'wasm', 'src');
const outDir = join(root, 'public', 'wasm');

const COMMON = [
  '-std=c++17', '-O3', '-fno-exceptions', '-fno-rtti', '-Wall', '-Wextra', '-Werror',
  '-sSTANDALONE_WASM', '--no-entry', '-sALLOW_MEMORY_GROWTH=1', '-sINITIAL_MEMORY=1MB',
  '-sTOTAL_STACK=64KB', '-sFILESYSTEM=0',
];
/** The variants the loader chooses from at load time. */
export const VARIANTS = [
  { name: 'keyframe-core', flags: [] },
  { name: 'keyframe-core-simd', flags: ['-msimd128', '-DKF_SIMD=1'] },
];

/** Emscripten's Debian package needs its own node modules on NODE_PATH with a newer Node. */
function emccEnv() {
  const extra = '/usr/share/nodejs';
  const path = process.env.NODE_PATH ? `${process.env.NODE_PATH}:${extra}` : extra;
  return { ...process.env, NODE_PATH: path };
}

/** Every .cpp and .h below wasm/src, as '/'-separated paths from it (the hash names them, so a move rebuilds). */
function sources() {
  return readdirSync(srcDir, { recursive: true }).map((f) => f.split(sep).join('/')).filter((f) => /\.(cpp|h)$/.test(f)).sort();
}

function hashOf(variant) {
  const h = createHash('sha256');
  h.update(JSON.stringify([COMMON, variant.flags]));
  for (const f of sources()) h.update(f).update(readFileSync(join(srcDir, f)));
  return h.digest('hex');
}

/** Builds every variant whose hash changed; returns the names built. */
export function buildWasm({ force = false, log = console.log } = {}) {
  mkdirSync(outDir, { recursive: true });
  const built = [];
  const units = sources().filter((f) => f.endsWith('.cpp')).map((f) => join(srcDir, f));
  for (const v of VARIANTS) {
    const out = join(outDir, `${v.name}.wasm`);
    const stamp = `${out}.hash`;
    const hash = hashOf(v);
    if (!force && existsSync(out) && existsSync(stamp) && readFileSync(stamp, 'utf8') === hash) continue;
    log(`building ${v.name}.wasm`);
    // Build beside the target, then rename: a test run reading the .wasm meanwhile never sees half a file.
    const partial = join(outDir, `.${v.name}.${process.pid}.wasm`);
    try {
      execFileSync('emcc', [...COMMON, ...v.flags, `-I${srcDir}`, ...units, '-o', partial], { stdio: 'inherit', env: emccEnv() });
      renameSync(partial, out);
    } finally {
      rmSync(partial, { force: true });
    }
    writeFileSync(stamp, hash);
    built.push(v.name);
  }
  return built;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  buildWasm({ force: process.argv.includes('--force') });
}

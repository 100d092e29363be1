import { fileURLToPath } from 'node:url';
import { VitePWA } from 'vite-plugin-pwa';
import { defineConfig } from 'vitest/config';
import { chunkStrings } from './scripts/chunkStrings';
import { startChunks } from './scripts/startChunks';
import { startPreloads } from './scripts/startPreloads';
import { WASM_FILES } from './web/core/wasmFiles';


export default defineConfig({
  // Relative base: the built site works from any sub-folder of a web server.
  base: './',
  publicDir: 'public',
  // The manifest lists each page's chunks: tests/e2e/bundle-budget.test.ts sums what a first load fetches. No
  // modulepreload polyfill in every first load: the browsers without modulepreload (Safari 16, Firefox 114) still
  // load each page's chunks, only not all at once.
  build: {
    outDir: 'dist', target: 'es2022', chunkSizeWarningLimit: 1500, manifest: true, modulePreload: { polyfill: false },
    // Three start files: three.js with the stage (every page's, preloaded by index.html), the player's code (the
    // editor's too) and each page's own; not a dozen of a few hundred bytes (scripts/startChunks.ts).
    rolldownOptions: { output: { codeSplitting: { groups: [{ name: startChunks(fileURLToPath(new URL('.', import.meta.url))), includeDependenciesRecursively: false }] } } },
  },
  plugins: [
    // Words only the editor shows come with the chunk that shows them, not in every page's first load.
    chunkStrings(fileURLToPath(new URL('./web/ui/strings.ts', import.meta.url))),
    // index.html preloads three.js (every page's chunk) and the SIMD core (what every engine with
    // WebGL 2 runs) beside the entry script.
    startPreloads(fileURLToPath(new URL('./node_modules/three/build/three.module.js', import.meta.url)), WASM_FILES.simd),
    // The offline worker (web/sw/sw.ts → sw.js): precaches the built site; web/ui/offline/ registers it after the
    // first frame. KaTeX's fonts as woff2 only: every browser with service workers reads woff2 (and asks for it first).
    VitePWA({
      strategies: 'injectManifest',
      srcDir: 'web/sw',
      filename: 'sw.ts',
      injectRegister: false,
      manifest: false,
      injectManifest: { globPatterns: ['**/*.{html,js,css,wasm,woff2}'], rollupFormat: 'iife' },
    }),
  ],
  test: {
    // Two workers on this 2-core machine: the browser files wait on frames and pages more than they compute.
    maxWorkers: 2,
    projects: [
      {
        extends: true,
        // The property tests run thousands of cases: a loaded 2-core machine can take longer than vitest's 5 s.
        test: { name: 'unit', include: ['tests/unit/**/*.test.ts'], environment: 'node', testTimeout: 30_000, globalSetup: ['tests/unit/globalSetup.ts'], setupFiles: ['tests/support/fastCheckSeed.ts'] },
      },
      {
        extends: true,
        test: {
          name: 'browser',
          include: ['tests/e2e/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/e2e/globalSetup.ts'],
          testTimeout: 60_000,
          hookTimeout: 60_000,
        },
      },
    ],
  },
});

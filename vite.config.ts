import { defineConfig } from 'vitest/config';

export default defineConfig({
  // Relative base: the built site works from any sub-folder of a web server.
  base: './',
  publicDir: 'public',
  // The manifest lists each page's chunks: tests/e2e/bundle-budget.test.ts sums what a first load fetches.
  build: { outDir: 'dist', target: 'es2022', chunkSizeWarningLimit: 1500, manifest: true },
  test: {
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
          fileParallelism: false,
        },
      },
    ],
  },
});

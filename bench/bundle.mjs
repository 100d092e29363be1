// Bundles a benchmark entry (TypeScript) for Node with vite's build API in SSR mode (Node 20 cannot strip
// types): one self-contained file, three and gl-matrix bundled in; playwright-core stays a package import.
import { join } from 'node:path';
import { build } from 'vite';

/** `bench/<entry>` bundled into `.cache/bench/<name>/main.mjs`; returns that file's path. */
export async function bundleBench(root, entry, name) {
  const outDir = join(root, '.cache', 'bench', name);
  await build({
    configFile: false,
    root,
    logLevel: 'warn',
    build: {
      ssr: join(root, 'bench', entry),
      outDir,
      emptyOutDir: true,
      target: 'node20',
      minify: false,
      rollupOptions: { output: { entryFileNames: 'main.mjs' } },
    },
    ssr: { noExternal: true, external: ['playwright-core'] },
  });
  return join(outDir, 'main.mjs');
}

// Serves the built app (dist/, from `vite build`, which `npm test` runs first) for the browser tests:
// at the root and under a sub-folder, as a course website would host it.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import type { TestProject } from 'vitest/node';
import { startStaticServer } from './staticServer';

export const SUB_PATH = '/course/cg2/keyframes/';

declare module 'vitest' {
  export interface ProvidedContext {
    appUrl: string;
    subPathUrl: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  // KF_DIST lets a developer test another build folder while dist/ is in use.
  const dist = process.env.KF_DIST ?? join(process.cwd(), 'dist');
  if (!existsSync(join(dist, 'index.html'))) throw new Error('dist/ is missing: run `vite build` before the browser tests (npm test does)');
  const { url, server } = await startStaticServer(dist, ['/', SUB_PATH]);
  project.provide('appUrl', `${url}/`);
  project.provide('subPathUrl', `${url}${SUB_PATH}`);
  return () => new Promise<void>((resolve) => server.close(() => resolve()));
}

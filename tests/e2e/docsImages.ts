// Tests write their screenshots into test-results/ or /tmp, never into the source tree: docs/ keeps images that
// scripts/docs-images.mjs remakes (it sets KF_DOCS_IMAGES=1, the only time a test may write there).
import { readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';

const DOCS = join(process.cwd(), 'docs');
export const DOCS_IMAGES_ASKED = process.env.KF_DOCS_IMAGES === '1';

/** When each of docs/'s images was last written. */
export function docsImageTimes(): Map<string, number> {
  return new Map(readdirSync(DOCS).filter((name) => name.endsWith('.png')).map((name) => [name, statSync(join(DOCS, name)).mtimeMs]));
}

/** Throws when an image in docs/ was written (or added) since `before`, unless scripts/docs-images.mjs asked for it. */
export function expectDocsImagesKept(before: ReadonlyMap<string, number>): void {
  if (DOCS_IMAGES_ASKED) return;
  const written = [...docsImageTimes()].filter(([name, time]) => before.get(name) !== time).map(([name]) => name);
  if (written.length > 0) throw new Error(`docs/ was written while these tests ran (${written.join(', ')}): screenshots go to test-results/ or /tmp; docs' images are remade by scripts/docs-images.mjs`);
}

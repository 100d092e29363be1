// The layer rule of docs/architecture.md: a file of web/ imports (types too, and on first use) only from its own
// folder or a layer before its own: core ← homework, interchange ← state ← scene ← app, export ← ui ← main.ts.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';
import { describe, expect, it } from 'vitest';

const WEB = join(process.cwd(), 'web');

/** Each top folder of web/ (or file beside them) and its place in the order; web/sw is a program of its own. */
const RANK: Readonly<Record<string, number>> = {
  core: 0, homework: 1, interchange: 1, state: 2, scene: 3, app: 4, export: 4, ui: 5,
  'main.ts': 6, 'pageMode.ts': 6, 'styles.css': 6, sw: -1,
};

const IMPORT = /\bfrom\s+'([^']+)'|\bimport\(\s*'([^']+)'\s*\)|^import\s+'([^']+)'/gm;

function sourceFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? sourceFiles(join(dir, e.name)) : e.name.endsWith('.ts') ? [join(dir, e.name)] : []);
}

function topOf(path: string): string {
  return relative(WEB, path).split(sep)[0].replace(/^(main|pageMode)$/, '$1.ts');
}

describe('import layers', () => {
  it('no file of web/ imports from a later layer', () => {
    const upward: string[] = [];
    for (const file of sourceFiles(WEB)) {
      const from = topOf(file);
      for (const m of readFileSync(file, 'utf8').matchAll(IMPORT)) {
        const spec = m[1] ?? m[2] ?? m[3];
        if (!spec.startsWith('.')) continue;
        const to = topOf(join(dirname(file), spec));
        if (to === from) continue;
        const [a, b] = [RANK[from], RANK[to]];
        if (a === undefined || b === undefined || a < 0 || b < 0 || b > a) upward.push(`${relative(WEB, file)} → ${spec}`);
      }
    }
    expect(upward).toEqual([]);
  });
});

// A build step for web/ui/strings.ts: the one table stays where everyone writes it, but in a build the words only
// the editor shows leave every page's first load and come with the chunk that shows them, through a virtual module
// `virtual:strings/<chunk>` that chunk's root module imports first. In `npm start` and the tests the table is whole
// and those modules are empty. A group listed here must never be shown before its chunk has loaded: a word a page
// asks for that is not in its table throws at once (tests/e2e/bundle-budget.test.ts checks where each group goes).
import { readFileSync } from 'node:fs';
import type { Plugin } from 'vite';

/**
 * Which chunk brings which words, and the module at its root that imports `virtual:strings/<chunk>`: id groups (an
 * id's part before its first dot), or single ids, which go where they are listed whatever their group's chunk. Every
 * other group is in the first load of every page.
 */
export const WORD_CHUNKS: Readonly<Record<string, { readonly root: string; readonly words: readonly string[] }>> = {
  editor: {
    root: 'web/ui/editor/EditorApp.ts',
    words: [
      'action', 'app', 'back', 'banner', 'copy', 'dialog', 'export.loadFailed', 'file', 'help.title', 'help.loading', 'help.loadFailed', 'hint',
      'homework.loadFailed', 'keyTools', 'video.loadFailed', 'link', 'menu', 'notice', 'preset', 'slot', 'storage', 'teach',
      'theme', 'tool', 'model', 'refusal', 'trackError', 'state', 'toast', 'crowd.invalid',
      // The timing's words: the editor's settings and badge (the player's badge names the methods only).
      'timing', 'ease', 'easeScope', 'badge.timing',
    ],
  },
  // What the validator says of a refused or mended document: the editor's first load, the player's first refusal.
  documentWords: { root: 'web/ui/documentMessages.ts', words: ['reason', 'expected', 'note'] },
  // Each of these loads on first use.
  shareEmbed: {
    root: 'web/ui/document/shareEmbedDialogs.ts',
    words: ['share', 'embed.badge', 'embed.frameTitle', 'embed.height', 'embed.intro', 'embed.menu', 'embed.snippetLabel', 'embed.times', 'embed.title', 'embed.width'],
  },
  teaching: {
    root: 'web/ui/teaching/TeachingViews.ts',
    words: [
      'basis', 'compare', 'construction', 'explain', 'mark', 'naive', 'plots',
      // An example's point is shown only in its caption, by the teaching views (the menu shows its title).
      'preset.bspline-loop.point', 'preset.bezier-joints.point', 'preset.euler-long-way.point', 'preset.gimbal-lock.point',
      'preset.negated-quaternion.point', 'preset.tcb-tension.point', 'preset.tcb-continuity.point', 'preset.clamped-overshoot.point',
      'preset.squad-smooth.point', 'preset.bend-speed.point',
    ],
  },
  crowd: { root: 'web/ui/crowd/CrowdPage.ts', words: ['crowd'] },
  help: { root: 'web/ui/editor/HelpContent.ts', words: ['help', 'gesture', 'legend'] },
  offline: { root: 'web/ui/offline/offlineWorker.ts', words: ['update'] },
  exportDialog: { root: 'web/ui/export/ExportDialog.ts', words: ['export'] },
  motionFile: { root: 'web/ui/export/motionFile.ts', words: ['motion'] },
  videoExport: { root: 'web/ui/export/VideoExportDialog.ts', words: ['video'] },
  homework: { root: 'web/ui/homework/HomeworkPanel.ts', words: ['homework'] },
  inspector: { root: 'web/ui/homework/InspectorPanel.ts', words: ['inspector'] },
  cppExport: { root: 'web/ui/homework/CppExportDialog.ts', words: ['cpp'] },
  keyFields: { root: 'web/ui/editor/KeyFields.ts', words: ['keyFields'] },
  tcbFields: { root: 'web/ui/editor/TcbFields.ts', words: ['tcbFields'] },
};

/** Words of a group above that the player or the crowd page shows too: they stay in the first load. */
export const FIRST_LOAD_WORDS: readonly string[] = ['menu.orientationMethod', 'menu.positionMethod'];

const PREFIX = 'virtual:strings/';
const RESOLVED = '\0virtual:strings/';
const TABLE_START = 'const STRINGS = {\n';
const TABLE_END = '\n} as const satisfies';

interface Part {
  readonly id: string | null;
  text: string;
}

/** The table's text split into its entries (each from its `  'id':` line to its end) and the lines between them. */
export function tableParts(source: string): { before: string; parts: Part[]; after: string } {
  const start = source.indexOf(TABLE_START) + TABLE_START.length;
  const end = source.indexOf(TABLE_END, start);
  if (start < TABLE_START.length || end < 0) throw new Error('chunkStrings: web/ui/strings.ts has no `const STRINGS = { … } as const satisfies` table');
  const parts: Part[] = [];
  for (const line of source.slice(start, end).split('\n')) {
    const id = /^ {2}'([^']+)':/.exec(line)?.[1] ?? null;
    const last = parts[parts.length - 1];
    if (id === null && last?.id && /^ {3,}|^ {2}\},?$/.test(line)) last.text += `\n${line}`;
    else parts.push({ id, text: line });
  }
  return { before: source.slice(0, start), parts, after: source.slice(end) };
}

/** The chunk whose words `id` is, or null for the first load. */
export function wordChunk(id: string | null): string | null {
  if (id === null || FIRST_LOAD_WORDS.includes(id)) return null;
  const chunks = Object.keys(WORD_CHUNKS);
  const group = id.slice(0, id.indexOf('.'));
  return chunks.find((chunk) => WORD_CHUNKS[chunk].words.includes(id)) ?? chunks.find((chunk) => WORD_CHUNKS[chunk].words.includes(group)) ?? null;
}

/** The plugin: in a build, strings.ts with the first load's words only, and a virtual module per chunk adding its own. */
export function chunkStrings(stringsFile: string): Plugin {
  let building = false;
  return {
    name: 'keyframe-studio:chunk-strings',
    enforce: 'pre',
    configResolved(config) {
      building = config.command === 'build';
    },
    resolveId: (id) => (id.startsWith(PREFIX) && Object.hasOwn(WORD_CHUNKS, id.slice(PREFIX.length)) ? `${RESOLVED}${id.slice(PREFIX.length)}` : null),
    load(id) {
      if (!id.startsWith(RESOLVED)) return null;
      if (!building) return 'export {};';
      const chunk = id.slice(RESOLVED.length);
      const own = tableParts(readFileSync(stringsFile, 'utf8')).parts.filter((p) => wordChunk(p.id) === chunk);
      return `import { addStrings } from ${JSON.stringify(stringsFile)};\naddStrings({\n${own.map((p) => p.text).join('\n')}\n});\n`;
    },
    transform(code, id) {
      if (!building || id !== stringsFile) return null;
      const { before, parts, after } = tableParts(code);
      return { code: before + parts.filter((p) => wordChunk(p.id) === null).map((p) => p.text).join('\n') + after, map: null };
    },
  };
}

// What each page fetches at start, on the built site: the gzipped JavaScript of its first load (from Vite's
// manifest: the entry, the page's own chunk and their static imports), and in a real browser the requests of an
// editor load: the teaching views' code (KaTeX, uPlot) comes with the first C, a KaTeX font with the first formula.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { tableParts, WORD_CHUNKS, wordChunk } from '../../scripts/chunkStrings';
import { FIRST_FRAME_MARK } from '../../web/app/TestHook';
import { openApp, readHook, useBrowser } from './browser';

const browser = useBrowser();
const dist = process.env.KF_DIST ?? join(process.cwd(), 'dist');

interface Chunk {
  readonly file: string;
  readonly imports?: readonly string[];
  readonly dynamicImports?: readonly string[];
}
const manifest = JSON.parse(readFileSync(join(dist, '.vite', 'manifest.json'), 'utf8')) as Record<string, Chunk>;

/** The files of `keys` and of everything they import statically. */
function staticClosure(keys: readonly string[], seen = new Set<string>()): Set<string> {
  for (const key of keys) {
    if (seen.has(key)) continue;
    seen.add(key);
    staticClosure(manifest[key].imports ?? [], seen);
  }
  return seen;
}

/** The JS a first load of the page whose modules are `page` fetches, file by file. */
function firstLoad(page: readonly string[]): string[] {
  return [...staticClosure(['index.html', ...page])].map((key) => manifest[key].file);
}

/** What the page's modules fetch on first use. */
const dynamicImports = (page: readonly string[]) => page.flatMap((key) => manifest[key].dynamicImports ?? []);

const gzippedKb = (files: readonly string[]) => files.reduce((sum, f) => sum + gzipSync(readFileSync(join(dist, f)), { level: 9 }).length, 0) / 1024;

/** Each page's modules, which web/main.ts fetches at start: the editor's panels and, beside them, its 3D side. */
const PAGES: Record<'editor' | 'embed' | 'crowd', readonly string[]> = {
  editor: ['web/ui/editor/EditorApp.ts', 'web/ui/editor/EditorScene.ts'],
  embed: ['web/ui/embed/EmbedPlayer.ts'],
  crowd: ['web/ui/crowd/CrowdPage.ts'],
};

// The goals: 225, 180 and 170 KB (three.js's renderer and core, one chunk every page shares, are ~140 of them). These
// are ceilings: a change that makes a first load heavier fails here.
const CEILING_KB = { editor: 225, embed: 180, crowd: 170 };

const TEACHING = 'web/ui/teaching/TeachingViews.ts';

/** Counts the WebGL 2 contexts the page makes (each a round trip to the GPU process), in `webglContexts`. */
const COUNT_WEBGL_CONTEXTS = `(() => {
  const getContext = HTMLCanvasElement.prototype.getContext;
  const made = new WeakSet();
  window.webglContexts = 0;
  HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
    const context = getContext.call(this, type, ...rest);
    if (type === 'webgl2' && context && !made.has(context)) {
      made.add(context);
      window.webglContexts++;
    }
    return context;
  };
})();`;

/**
 * Counts the shader programs linked before the first frame's mark, in `firstFrameShaderPrograms`: under SwiftShader
 * each costs the GPU process a pipeline compile at its first draw, the better part of the first frame's time.
 */
const COUNT_FIRST_FRAME_PROGRAMS = `(() => {
  const link = WebGL2RenderingContext.prototype.linkProgram;
  window.firstFrameShaderPrograms = 0;
  WebGL2RenderingContext.prototype.linkProgram = function (program) {
    if (performance.getEntriesByName('${FIRST_FRAME_MARK}').length === 0) window.firstFrameShaderPrograms++;
    return link.call(this, program);
  };
})();`;
/** The default editor's first frame: the ground and the model's parts (lit, flat), the keys' see-through copies, the grid and the triads (unlit), the path (fat line), the shadow's depth. */
const FIRST_FRAME_PROGRAMS = 5;

describe('bundle budget', () => {
  it('each page\'s first load stays under its ceiling, and none carries the teaching views, the OBJ loader, the offline worker\'s registration, the player\'s host API or another page', () => {
    for (const [name, page] of Object.entries(PAGES) as [keyof typeof PAGES, readonly string[]][]) {
      const files = firstLoad(page);
      const kb = gzippedKb(files);
      console.log(`${name}: ${kb.toFixed(1)} KB gzipped JS at start (${files.join(', ')})`);
      expect(kb, `${name}'s first load (KB gzipped)`).toBeLessThanOrEqual(CEILING_KB[name]);
      const later = [TEACHING, 'web/scene/ObjModelLoader.ts', 'web/ui/offline/offlineWorker.ts', 'web/ui/editor/HelpContent.ts', 'web/ui/embed/EmbedApi.ts'];
      for (const lazy of [...later, ...Object.values(PAGES).filter((p) => p !== page).flat()]) {
        expect(files, `${name} does not load ${lazy} at start`).not.toContain(manifest[lazy].file);
      }
    }
  });

  it('the words only some pages or chunks show come with the chunk that shows them, none in the code every page shares', () => {
    const ids = tableParts(readFileSync(join(process.cwd(), 'web/ui/strings.ts'), 'utf8')).parts.flatMap((p) => (p.id ? [p.id] : []));
    const text = (files: readonly string[]) => files.map((f) => readFileSync(join(dist, f), 'utf8')).join('\n');
    const holds = (code: string, id: string) => code.includes(`"${id}"`) || code.includes(`'${id}'`);
    // A page's first load may hold a chunk of words (the editor's, the document reasons on the editor's), never their copies.
    const wordFiles = new Set(Object.values(WORD_CHUNKS).map((chunk) => manifest[chunk.root].file));
    expect(firstLoad(PAGES.embed).filter((f) => wordFiles.has(f)), 'the player\'s first load holds no chunk of words').toEqual([]);
    const firstLoads = Object.values(PAGES).map((page) => text(firstLoad(page).filter((f) => !wordFiles.has(f))));
    const moved = ids.filter((id) => wordChunk(id) !== null);
    expect(moved.length).toBeGreaterThan(100);
    for (const id of moved) {
      expect(holds(text([manifest[WORD_CHUNKS[wordChunk(id)!].root].file]), id), `${id} is in its chunk`).toBe(true);
      for (const code of firstLoads) expect(holds(code, id), `${id} is not in a first load`).toBe(false);
    }
    const common = ids.filter((id) => wordChunk(id) === null);
    for (const id of common) expect(holds(firstLoads[0], id), `${id} is in every first load`).toBe(true);
  });

  it('the editor\'s panels wait for no three.js: their files hold none (the 3D side\'s do), so they are built while it loads', () => {
    const hasThree = (files: readonly string[]) => files.some((f) => readFileSync(join(dist, f), 'utf8').includes('WebGLRenderer'));
    const [panels, scene] = PAGES.editor;
    expect(hasThree(firstLoad([panels])), 'the panels and what they import').toBe(false);
    expect(hasThree(firstLoad([scene])), 'the 3D side').toBe(true);
    // A file for each part (scripts/startChunks.ts), not one for each set of pages sharing a module (22 files then).
    expect(firstLoad(PAGES.editor).length, 'the editor\'s start files, each a request').toBeLessThanOrEqual(12);
  });

  it('the key gizmo (three\'s TransformControls) is in no first load: the editor fetches it after its first frame, the player and the crowd page never', () => {
    const hasGizmo = (files: readonly string[]) => files.some((f) => readFileSync(join(dist, f), 'utf8').includes('isTransformControlsGizmo'));
    for (const page of Object.values(PAGES)) expect(hasGizmo(firstLoad(page)), page.join(', ')).toBe(false);
    expect(dynamicImports(PAGES.editor), 'the editor\'s lazy chunks').toContain('web/scene/KeyGizmo.ts');
    expect(hasGizmo([manifest['web/scene/KeyGizmo.ts'].file])).toBe(true);
  });

  it('the batch sampler (many tracks at once) is in the crowd page\'s first load only: the editor and the player sample one track', () => {
    const hasBatch = (files: readonly string[]) => files.some((f) => readFileSync(join(dist, f), 'utf8').includes('kf_batch_create'));
    expect(hasBatch(firstLoad(PAGES.editor)), 'the editor').toBe(false);
    expect(hasBatch(firstLoad(PAGES.embed)), 'the player').toBe(false);
    expect(hasBatch(firstLoad(PAGES.crowd)), 'the crowd page').toBe(true);
  });

  it('index.html fetches the code every page starts with and the SIMD core beside its script, not after it has run', () => {
    const html = readFileSync(join(dist, 'index.html'), 'utf8');
    const entry = manifest['index.html'].file;
    const [editor, ...others] = Object.values(PAGES).map((page) => new Set(firstLoad(page)));
    const everyPage = [...editor].filter((f) => f !== entry && others.every((files) => files.has(f)));
    expect(everyPage.length, 'the three.js chunk every page shares').toBeGreaterThan(0);
    for (const file of everyPage) expect(html, file).toMatch(new RegExp(`<link rel="modulepreload"[^>]* href="\\./${file}"`));
    expect(html).toMatch(/<link rel="preload" as="fetch"[^>]* crossorigin href="\.\/wasm\/keyframe-core-simd\.wasm"/);
  });

  it('the player reads its link without fflate (the browser inflates it) and has no link encoder at start: fflate is in no first load but the editor\'s', () => {
    const hasFflate = (files: readonly string[]) => files.some((f) => readFileSync(join(dist, f), 'utf8').includes('invalid block type'));
    expect(hasFflate(firstLoad(PAGES.embed)), 'the player').toBe(false);
    expect(hasFflate(firstLoad(PAGES.crowd)), 'the crowd page').toBe(false);
    expect(hasFflate(firstLoad(PAGES.editor)), 'the editor').toBe(true);
    const later = dynamicImports(PAGES.embed).flatMap((key) => [...staticClosure([key])].map((k) => manifest[k].file));
    expect(hasFflate(later), 'the player\'s editor link encodes after the first frame').toBe(true);
    expect(dynamicImports(PAGES.embed), 'a refused link\'s words come on first use').toContain('web/ui/documentMessages.ts');
  });

  it('the teaching views, uPlot, KaTeX and its fonts are fetched only when asked for: the views\' code with the first C, uPlot with the first plot (P), KaTeX and a font with the first formula (B)', async () => {
    const requests: string[] = [];
    const record = async (page: Page) => {
      page.on('request', (r) => requests.push(new URL(r.url()).pathname));
      await page.addInitScript(COUNT_WEBGL_CONTEXTS);
      await page.addInitScript(COUNT_FIRST_FRAME_PROGRAMS);
    };
    const { page, errors } = await openApp(browser(), '', { reducedMotion: 'reduce', beforeLoad: record });
    const teachingJs = manifest[TEACHING].file;
    const katexJs = manifest['web/ui/teaching/katexTypeset.ts'].file;
    const uplotJs = manifest['web/ui/teaching/uplotModule.ts'].file;
    const katexFont = (path: string) => /KaTeX_[^/]*\.(woff2?|ttf)$/.test(path);
    const fetched = (file: string) => requests.some((r) => r.endsWith(`/${file}`));
    const settled = () => page.waitForFunction(() => !window.__keyframeStudio!.teachingLoading());

    // Every page's JS at start is the manifest's figure: nothing more is fetched on the way to the first frame
    // (the offline worker's registration and the key gizmo come after it, each in a chunk of its own).
    const afterFirstFrame = [manifest['web/ui/offline/offlineWorker.ts'].file, manifest['web/scene/KeyGizmo.ts'].file];
    const startJs = requests.filter((r) => r.endsWith('.js') && !afterFirstFrame.some((f) => r.endsWith(f))).map((r) => r.slice(r.indexOf('assets/')));
    expect(new Set(startJs)).toEqual(new Set(firstLoad(PAGES.editor)));
    // Once each: the preloads of index.html are what the page then uses (the core's fetch too), not a second download.
    expect(startJs.length, 'each start chunk fetched once').toBe(new Set(startJs).size);
    expect(requests.filter((r) => r.endsWith('.wasm')), 'the core fetched once').toEqual([expect.stringMatching(/\/wasm\/keyframe-core-simd\.wasm$/)]);
    expect(await page.evaluate(() => (window as unknown as { webglContexts: number }).webglContexts), 'the start check\'s WebGL context is the one the 3D view draws with').toBe(1);
    const programs = await page.evaluate(() => (window as unknown as { firstFrameShaderPrograms: number }).firstFrameShaderPrograms);
    expect(programs, 'shader programs in the first frame (materials alike share one)').toBeLessThanOrEqual(FIRST_FRAME_PROGRAMS);
    expect(programs, 'the first frame drew').toBeGreaterThan(0);
    expect(fetched(teachingJs)).toBe(false);
    expect(requests.filter(katexFont)).toEqual([]);
    expect(await readHook(page, (h) => h.teaching())).toBeNull();

    await page.keyboard.press('c');
    await settled();
    expect(fetched(teachingJs), 'C fetches the teaching views').toBe(true);
    expect((await readHook(page, (h) => h.teaching()))?.fields.compare).toBe(true);
    await page.locator('.compare-panel').waitFor({ state: 'visible' });
    expect(requests.filter(katexFont), 'compare mode shows no formula: no font yet').toEqual([]);
    expect(fetched(uplotJs), 'compare mode shows no plot: no uPlot').toBe(false);
    await page.keyboard.press('p');
    await page.locator('.motion-plots').waitFor({ state: 'visible' });
    await settled();
    expect(fetched(uplotJs), 'the plots fetch uPlot').toBe(true);
    expect((await readHook(page, (h) => h.teaching()))?.plots.speed.series[0]?.count, 'the speed plot is drawn').toBeGreaterThan(0);
    expect(fetched(katexJs), 'neither compare mode nor the plots fetch KaTeX').toBe(false);

    await page.keyboard.press('b');
    await page.locator('.explain-panel .katex').first().waitFor({ state: 'visible' });
    await page.waitForFunction(() => document.fonts.status === 'loaded');
    expect(requests.filter(katexFont).length, 'the formula fetches its fonts').toBeGreaterThan(0);
    expect(fetched(katexJs), 'the first formula fetches KaTeX').toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000); // four fetches on first use, each waited for: a loaded machine takes its time

  it('a failed fetch of the teaching views says so, switches them off, and the next C tries again', async () => {
    let block = true;
    const route = async (page: Page) => void await page.route(/TeachingViews-[^/]*\.js$/, (r) => (block ? r.abort('internetdisconnected') : r.continue()));
    const { page } = await openApp(browser(), '', { reducedMotion: 'reduce', beforeLoad: route });
    await page.keyboard.press('c');
    await page.locator('.toast.error').getByText(/The teaching views could not be loaded/).waitFor({ state: 'visible' });
    expect(await page.locator('.teach-loading').isVisible()).toBe(false);
    expect(await readHook(page, (h) => h.teaching())).toBeNull();
    block = false;
    await page.keyboard.press('c');
    await page.waitForFunction(() => window.__keyframeStudio!.teaching()?.fields.compare === true);
    await page.context().close();
  });

  it('the help\'s contents come at its first opening; a failed fetch says so, closes it, and the next opening tries again', async () => {
    let block = true;
    const requests: string[] = [];
    const route = async (page: Page) => {
      page.on('request', (r) => requests.push(new URL(r.url()).pathname));
      await page.route(/HelpContent-[^/]*\.js$/, (r) => (block ? r.abort('internetdisconnected') : r.continue()));
    };
    const { page } = await openApp(browser(), '', { reducedMotion: 'reduce', beforeLoad: route });
    const helpJs = manifest['web/ui/editor/HelpContent.ts'].file;
    expect(requests.some((r) => r.endsWith(`/${helpJs}`)), 'not fetched before the help is opened').toBe(false);
    await page.keyboard.press('?');
    await page.locator('.toast.error').getByText(/The help could not be loaded/).waitFor({ state: 'visible' });
    expect(await page.locator('.help-overlay').isVisible(), 'closed after the failure').toBe(false);
    block = false;
    await page.keyboard.press('?');
    await page.locator('.help-overlay .help-section h3').first().waitFor({ state: 'visible' });
    expect(await page.locator('.help-loading').count(), 'the loading line is gone').toBe(0);
    await page.context().close();
  });

  it('a failed fetch of uPlot says the plots could not be drawn (not the views), and opening them again draws them', async () => {
    let block = true;
    const route = async (page: Page) => void await page.route(/uplotModule-[^/]*\.js$/, (r) => (block ? r.abort('internetdisconnected') : r.continue()));
    const { page } = await openApp(browser(), '', { reducedMotion: 'reduce', beforeLoad: route });
    await page.keyboard.press('p');
    const error = page.locator('.toast.error');
    await error.getByText(/The plots' drawing code could not be loaded/).waitFor({ state: 'visible' });
    expect(await error.getByText(/teaching views/).count(), 'the views themselves loaded').toBe(0);
    expect(await page.locator('.uplot').count()).toBe(0);
    block = false;
    await page.keyboard.press('p');
    await page.waitForFunction(() => window.__keyframeStudio!.teaching()?.fields.plots === false);
    await page.keyboard.press('p');
    await page.locator('.uplot').first().waitFor({ state: 'visible' });
    await page.context().close();
  });
});

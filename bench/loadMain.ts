// The load benchmark (bench/load.mjs runs it): how long the app takes from navigation start to its first drawn
// frame (the app's mark in the page's performance timeline; the test hook's `ready` for builds without one) and
// to the first contentful paint (when the browser has put the page's first frame with content on screen: with
// SwiftShader the GPU process draws that frame well after the app submitted it), in headless Chromium with
// SwiftShader as the browser tests use it. Every load is cold: a fresh browser context, so no cache and no
// storage. One untimed warm-up load first starts the browser's GPU process. The throttled cases slow the page
// through the DevTools protocol as a lecture hall's Wi-Fi and a student's laptop would: CPU 4× slower, 1.6 Mb/s
// down, 150 ms round trip, the files served gzip-compressed. Output is Markdown.
import { cpus } from 'node:os';
import { chromium, type Browser } from 'playwright-core';
import { CHROMIUM_PATH } from '../tests/e2e/chromium';
import { startStaticServer } from '../tests/e2e/staticServer';
import { manyKeysDocument } from '../tests/support/manyKeysDocument';
import { defaultDocument } from '../web/state/document/StudioDocument';
import { encodeToHash } from '../web/state/persistence/DocumentCodec';
import { toSavedDocument } from '../web/state/persistence/documentIo';
import { MAX_KEYS } from '../web/state/persistence/documentSchema';
import { FIRST_FRAME_MARK } from '../web/app/TestHook';
import { formatMs, markdownTable } from './report';
import { BENCH_BROWSER_ARGS, BENCH_GRAPHICS_TEXT } from './benchBrowser';
import { THROTTLE, throttle } from './throttle';

const dist = process.env.BENCH_DIST!;
const LOADS = Math.max(1, Number(process.env.BENCH_LOADS ?? 5));
const VIEWPORT = { width: 1280, height: 800 };
/** One load may take this long before the benchmark gives up on it. */
const LOAD_TIMEOUT_MS = 60_000;
/** The whole benchmark stops after this, whatever happens. */
const DEADLINE_MS = 20 * 60_000;
const HOOK_READY_MARK = 'bench:hook-ready';

/** Run in the page before the app: marks when the hook's `whenReady` settles (the moment of the app's own mark, for builds from before it set one). */
const MARK_READY = `(() => {
  const define = Object.defineProperty;
  Object.defineProperty = function (target, key, descriptor) {
    if (target === window && key === '__keyframeStudio') {
      Object.defineProperty = define;
      descriptor.value.whenReady.then(() => performance.mark('${HOOK_READY_MARK}'));
    }
    return define.call(Object, target, key, descriptor);
  };
})();`;

const DEFAULT_LINK = encodeToHash(toSavedDocument(defaultDocument(), { model: { kind: 'builtin', name: 'airplane' } }));

interface LoadCase {
  readonly name: string;
  readonly suffix: string;
  readonly throttled: boolean;
}
const ALL_CASES: readonly LoadCase[] = [
  { name: 'default editor', suffix: '', throttled: false },
  { name: 'embedded player (the default document)', suffix: `?embed${DEFAULT_LINK}`, throttled: false },
  { name: `${MAX_KEYS.toLocaleString('en-US')}-key link`, suffix: encodeToHash(manyKeysDocument(MAX_KEYS)), throttled: false },
  { name: 'default editor, throttled', suffix: '', throttled: true },
  { name: 'embedded player, throttled', suffix: `?embed${DEFAULT_LINK}`, throttled: true },
];
/** `BENCH_CASES='editor, throttled|player, throttled'` (parts of the names, `|` between): only those cases, for a quicker before/after. */
const chosen = process.env.BENCH_CASES?.split('|').map((s) => s.trim()).filter(Boolean);
const CASES = chosen ? ALL_CASES.filter((c) => chosen.some((part) => c.name.includes(part))) : ALL_CASES;

const median = (xs: readonly number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** What one load measured, in ms since navigation start. */
interface LoadTimes {
  /** The app's first drawn frame (submitted to the GPU). */
  readonly frame: number;
  /** The first contentful paint: that frame (or an earlier one with text) on screen. */
  readonly paint: number;
}

/** One cold load of `url`: navigation start → first drawn frame and first contentful paint. */
async function load(browser: Browser, url: string, throttled = false): Promise<LoadTimes> {
  const context = await browser.newContext({ viewport: VIEWPORT, locale: 'en-US' });
  try {
    await context.addInitScript(MARK_READY);
    const page = await context.newPage();
    if (throttled) await throttle(page);
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    await page.goto(url);
    const handle = await page.waitForFunction((names) => {
      const [own, hook, paint] = names.map((n) => performance.getEntriesByName(n)[0]?.startTime);
      const frame = own ?? hook;
      return frame !== undefined && paint !== undefined && { frame, paint };
    }, [FIRST_FRAME_MARK, HOOK_READY_MARK, 'first-contentful-paint'], { timeout: LOAD_TIMEOUT_MS, polling: 50 });
    if (errors.length > 0) throw new Error(`the page reported errors: ${errors.join('; ')}`);
    return (await handle.jsonValue()) as LoadTimes;
  } finally {
    await context.close();
  }
}

const deadline = setTimeout(() => {
  console.error(`[bench:load] still running after ${DEADLINE_MS / 60_000} minutes: stopped`);
  process.exit(1);
}, DEADLINE_MS);

/** The builds timed: this one and, with BENCH_COMPARE=folder, another one load by load beside it (both meet the same machine). */
const builds = [{ label: 'this build', dist }, ...(process.env.BENCH_COMPARE ? [{ label: 'BENCH_COMPARE', dist: process.env.BENCH_COMPARE }] : [])];
const served = await Promise.all(builds.map(async (b) => ({
  ...b,
  plain: await startStaticServer(b.dist, ['/']),
  gzipped: await startStaticServer(b.dist, ['/'], {}, { gzip: true }),
})));
const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: BENCH_BROWSER_ARGS });
try {
  for (const s of served) await load(browser, `${s.plain.url}/`); // warm-up, untimed
  const rows: string[][] = [];
  const lines: string[] = [];
  for (const c of CASES) {
    const times: LoadTimes[][] = served.map(() => []);
    for (let i = 0; i < LOADS; i++) {
      for (const [k, s] of served.entries()) times[k].push(await load(browser, `${(c.throttled ? s.gzipped : s.plain).url}/${c.suffix}`, c.throttled));
    }
    const ms = (x: number) => `${formatMs(x)} ms`;
    const summary = (xs: readonly number[]) => [ms(median(xs)), `${ms(Math.min(...xs))} – ${ms(Math.max(...xs))}`];
    for (const [k, s] of served.entries()) {
      const name = served.length > 1 ? `${c.name} (${s.label})` : c.name;
      const frames = times[k].map((t) => t.frame);
      const paints = times[k].map((t) => t.paint);
      rows.push([name, ...summary(frames), ...summary(paints)]);
      lines.push(`${name}: first frame ${ms(median(frames))}, on screen ${ms(median(paints))}`);
    }
  }
  console.log(`\n## Load to first frame\n`);
  console.log(`Headless Chromium ${browser.version()}, ${BENCH_GRAPHICS_TEXT}, ${VIEWPORT.width}×${VIEWPORT.height}, ${cpus().length} cores (${cpus()[0]?.model ?? '?'}), ${new Date().toISOString().slice(0, 10)}; median of ${LOADS} cold loads (a fresh context each), navigation start → the app's first drawn frame, and → the first contentful paint (on screen); throttled: CPU ${THROTTLE.cpuRate}× slower, ${THROTTLE.downloadBitsPerSecond / 1e6} Mb/s down, ${THROTTLE.latencyMs} ms round trip, gzip:\n`);
  console.log(markdownTable(['load', 'first frame', 'fastest – slowest', 'on screen', 'fastest – slowest'], rows));
  console.log(`\n${lines.join('\n')}`);
} finally {
  await browser.close();
  for (const s of served) {
    s.plain.server.close();
    s.gzipped.server.close();
  }
  clearTimeout(deadline);
}

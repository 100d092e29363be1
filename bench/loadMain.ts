// The load benchmark (bench/load.mjs runs it): how long the app takes from navigation start to its first drawn
// frame (the test hook's `ready`, marked in the page's performance timeline), in headless Chromium with
// SwiftShader as the browser tests use it. Every load is cold: a fresh browser context, so no cache and no
// storage. One untimed warm-up load first starts the browser's GPU process. The throttled cases slow the page
// through the DevTools protocol as a lecture hall's Wi-Fi and a student's laptop would: CPU 4× slower, 1.6 Mb/s
// down, 150 ms round trip, the files served gzip-compressed. Output is Markdown.
import { cpus } from 'node:os';
import { chromium, type Browser, type Page } from 'playwright-core';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../tests/e2e/chromium';
import { startStaticServer } from '../tests/e2e/staticServer';
import { manyKeysDocument } from '../tests/support/manyKeysDocument';
import { defaultDocument } from '../web/state/document/StudioDocument';
import { encodeToHash } from '../web/state/persistence/DocumentCodec';
import { toSavedDocument } from '../web/state/persistence/documentIo';
import { MAX_KEYS } from '../web/state/persistence/documentSchema';
import { FIRST_FRAME_MARK } from '../web/app/TestHook';
import { formatMs, markdownTable } from './report';

const dist = process.env.BENCH_DIST!;
const LOADS = Math.max(1, Number(process.env.BENCH_LOADS ?? 5));
const VIEWPORT = { width: 1280, height: 800 };
/** One load may take this long before the benchmark gives up on it. */
const LOAD_TIMEOUT_MS = 60_000;
/** The whole benchmark stops after this, whatever happens. */
const DEADLINE_MS = 10 * 60_000;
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

/** The slow case, through the DevTools protocol. */
const THROTTLE = { cpuRate: 4, latencyMs: 150, downloadBitsPerSecond: 1.6e6, uploadBitsPerSecond: 0.75e6 };
const DEFAULT_LINK = encodeToHash(toSavedDocument(defaultDocument(), { model: { kind: 'builtin', name: 'airplane' } }));

interface LoadCase {
  readonly name: string;
  readonly suffix: string;
  readonly throttled: boolean;
}
const CASES: readonly LoadCase[] = [
  { name: 'default editor', suffix: '', throttled: false },
  { name: 'embedded player (the default document)', suffix: `?embed${DEFAULT_LINK}`, throttled: false },
  { name: `${MAX_KEYS.toLocaleString('en-US')}-key link`, suffix: encodeToHash(manyKeysDocument(MAX_KEYS)), throttled: false },
  { name: 'default editor, throttled', suffix: '', throttled: true },
  { name: 'embedded player, throttled', suffix: `?embed${DEFAULT_LINK}`, throttled: true },
];

/** Slows `page` before it loads: its renderer's CPU and its network. */
async function throttle(page: Page): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: THROTTLE.cpuRate });
  await cdp.send('Network.enable');
  await cdp.send('Network.emulateNetworkConditions', {
    offline: false,
    latency: THROTTLE.latencyMs,
    downloadThroughput: THROTTLE.downloadBitsPerSecond / 8,
    uploadThroughput: THROTTLE.uploadBitsPerSecond / 8,
  });
}

const median = (xs: readonly number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** One cold load of `url`: navigation start → first drawn frame, in ms. */
async function load(browser: Browser, url: string, throttled = false): Promise<number> {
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
      const [own, hook] = names.map((n) => performance.getEntriesByName(n)[0]?.startTime);
      return own ?? hook;
    }, [FIRST_FRAME_MARK, HOOK_READY_MARK], { timeout: LOAD_TIMEOUT_MS, polling: 50 });
    if (errors.length > 0) throw new Error(`the page reported errors: ${errors.join('; ')}`);
    return (await handle.jsonValue()) as number;
  } finally {
    await context.close();
  }
}

const deadline = setTimeout(() => {
  console.error(`[bench:load] still running after ${DEADLINE_MS / 60_000} minutes: stopped`);
  process.exit(1);
}, DEADLINE_MS);

const { url, server } = await startStaticServer(dist, ['/']);
const gzipped = await startStaticServer(dist, ['/'], {}, { gzip: true });
const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
try {
  await load(browser, `${url}/`); // warm-up, untimed
  const rows: string[][] = [];
  const lines: string[] = [];
  for (const c of CASES) {
    const first: number[] = [];
    for (let i = 0; i < LOADS; i++) first.push(await load(browser, `${c.throttled ? gzipped.url : url}/${c.suffix}`, c.throttled));
    const ms = (x: number) => `${formatMs(x)} ms`;
    rows.push([`first frame, ${c.name}`, ms(median(first)), `${ms(Math.min(...first))} – ${ms(Math.max(...first))}`]);
    lines.push(`first frame, ${c.name}: ${ms(median(first))}`);
  }
  console.log(`\n## Load to first frame\n`);
  console.log(`Headless Chromium ${browser.version()} (SwiftShader), ${VIEWPORT.width}×${VIEWPORT.height}, ${cpus().length} cores (${cpus()[0]?.model ?? '?'}), ${new Date().toISOString().slice(0, 10)}; median of ${LOADS} cold loads (a fresh context each), navigation start → first drawn frame; throttled: CPU ${THROTTLE.cpuRate}× slower, ${THROTTLE.downloadBitsPerSecond / 1e6} Mb/s down, ${THROTTLE.latencyMs} ms round trip, gzip:\n`);
  console.log(markdownTable(['load', 'median', 'fastest – slowest'], rows));
  console.log(`\n${lines.join('\n')}`);
} finally {
  await browser.close();
  server.close();
  gzipped.server.close();
  clearTimeout(deadline);
}

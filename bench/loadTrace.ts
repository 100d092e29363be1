// `BENCH_TRACE=1 npm run bench:load`: where a cold load of the editor goes, piece by piece (`BENCH_TRACE=throttled`:
// under the benchmark's throttling, the files served gzip-compressed). Three traced loads
// (DevTools tracing: the timeline, GPU and V8 categories, and a sampling CPU profile) in the benchmark's Chromium;
// of the median one it prints when each file came, the page's long main-thread tasks, the GPU process's long
// frames, the first-frame mark and the first contentful paint, and the functions that took the most time before
// the mark. Its trace is written to .cache/bench/trace.json (DevTools' Performance panel opens it), its JavaScript
// profile beside it (trace.cpuprofile).
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser } from 'playwright-core';
import { CHROMIUM_PATH } from '../tests/e2e/chromium';
import { startStaticServer } from '../tests/e2e/staticServer';
import { FIRST_FRAME_MARK } from '../web/app/TestHook';
import { BENCH_BROWSER_ARGS } from './benchBrowser';
import { throttle } from './throttle';

interface TraceEvent {
  readonly name: string;
  readonly ph: string;
  readonly pid: number;
  readonly tid: number;
  readonly ts: number;
  readonly dur?: number;
  readonly args?: { name?: string; data?: { url?: string } };
}
interface ProfileNode {
  readonly id: number;
  readonly callFrame: { functionName: string; url: string; lineNumber: number };
  readonly children?: number[];
}
interface CpuProfile {
  readonly nodes: ProfileNode[];
  readonly startTime: number;
  readonly samples: number[];
  readonly timeDeltas: number[];
}
interface TracedLoad {
  readonly firstFrame: number;
  readonly paint: number;
  readonly resources: { name: string; start: number; end: number }[];
  readonly events: TraceEvent[];
  readonly profile: CpuProfile;
}

const CATEGORIES = ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'blink.user_timing', 'v8', 'v8.execute', 'loading', 'gpu', 'toplevel', 'viz', 'cc'];
const LOADS = 3;
/** Tasks and GPU frames shorter than this are left out of the listing. */
const LONG_MS = 15;
const file = (url: string) => url.replace(/^.*\//, '');

async function tracedLoad(browser: Browser, url: string): Promise<TracedLoad> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, locale: 'en-US' });
  try {
    const page = await context.newPage();
    if (THROTTLED) await throttle(page);
    const cdp = await context.newCDPSession(page);
    const events: TraceEvent[] = [];
    cdp.on('Tracing.dataCollected', (d) => events.push(...(d.value as unknown as TraceEvent[])));
    await cdp.send('Tracing.start', { transferMode: 'ReportEvents', traceConfig: { includedCategories: CATEGORIES } });
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
    await cdp.send('Profiler.start');
    await page.goto(url);
    const handle = await page.waitForFunction((mark) => {
      const [frame, paint] = [mark, 'first-contentful-paint'].map((n) => performance.getEntriesByName(n)[0]?.startTime);
      return frame !== undefined && paint !== undefined && { frame, paint };
    }, FIRST_FRAME_MARK, { timeout: 60_000, polling: 50 });
    const { frame, paint } = (await handle.jsonValue()) as { frame: number; paint: number };
    const resources = await page.evaluate(() => performance.getEntriesByType('resource').map((r) => ({ name: r.name, start: r.startTime, end: (r as PerformanceResourceTiming).responseEnd })));
    const { profile } = await cdp.send('Profiler.stop');
    const done = new Promise((resolve) => cdp.once('Tracing.tracingComplete', resolve));
    await cdp.send('Tracing.end');
    await done;
    return { firstFrame: frame, paint, resources, events, profile: profile as unknown as CpuProfile };
  } finally {
    await context.close();
  }
}

/** The first thread named `name` (the page's main thread, the GPU process's). */
function thread(events: readonly TraceEvent[], name: string): { pid: number; tid: number } | undefined {
  const e = events.find((x) => x.name === 'thread_name' && x.args?.name === name);
  return e && { pid: e.pid, tid: e.tid };
}

/** Milliseconds of CPU profile samples under each function (inclusive), from `from` to `to` (trace microseconds). */
function inclusiveTimes(profile: CpuProfile, from: number, to: number): Map<string, number> {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map<number, number>();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const times = new Map<string, number>();
  let clock = profile.startTime;
  for (let i = 0; i < profile.samples.length; i++) {
    clock += profile.timeDeltas[i];
    if (clock < from || clock > to) continue;
    const ms = (profile.timeDeltas[i + 1] ?? 0) / 1000;
    const seen = new Set<string>();
    for (let id: number | undefined = profile.samples[i]; id !== undefined; id = parent.get(id)) {
      const { functionName, url, lineNumber } = byId.get(id)!.callFrame;
      const key = `${functionName || '(anonymous)'} ${file(url)}:${lineNumber}`;
      if (!seen.has(key)) times.set(key, (times.get(key) ?? 0) + ms);
      seen.add(key);
    }
  }
  return times;
}

function report(load: TracedLoad, tracePath: string): void {
  const { events } = load;
  const start = events.find((e) => e.name === 'navigationStart')!.ts;
  const end = start + Math.max(load.firstFrame, load.paint) * 1000;
  const at = (ts: number) => ((ts - start) / 1000).toFixed(0).padStart(5);
  const long = (where: { pid: number; tid: number } | undefined, names: readonly string[]) =>
    events.filter((e) => where && e.pid === where.pid && e.tid === where.tid && e.ph === 'X' && names.includes(e.name) && e.ts >= start && e.ts <= end && (e.dur ?? 0) > LONG_MS * 1000);
  console.log(`first frame (the app's mark) ${load.firstFrame.toFixed(0)} ms, on screen (first contentful paint) ${load.paint.toFixed(0)} ms; the trace: ${tracePath}\n`);
  console.log('files (ms since navigation start):');
  for (const r of load.resources) console.log(`  ${r.start.toFixed(0).padStart(5)} → ${r.end.toFixed(0).padStart(5)}  ${file(r.name)}`);
  console.log('\nthe page\'s long main-thread tasks (what ran in them):');
  const main = thread(events, 'CrRendererMain');
  for (const task of long(main, ['ThreadControllerImpl::RunTask'])) {
    const inside = events.filter((e) => e.pid === main!.pid && e.tid === main!.tid && e.ph === 'X' && e.ts >= task.ts && e.ts + (e.dur ?? 0) <= task.ts + task.dur!
      && ['v8.evaluateModule', 'v8.compileModule', 'EvaluateScript', 'RunMicrotasks', 'FireAnimationFrame', 'Layout', 'ParseHTML', 'LayerTreeHost::~LayerTreeHost'].includes(e.name) && (e.dur ?? 0) > 2000);
    console.log(`  @${at(task.ts)} ${(task.dur! / 1000).toFixed(0).padStart(4)} ms: ${inside.map((e) => `${e.name}${e.args?.data?.url ? ` ${file(e.args.data.url)}` : ''} ${((e.dur ?? 0) / 1000).toFixed(0)}`).join(', ')}`);
  }
  console.log('\nthe GPU process\'s long work (frames drawn, WebGL commands):');
  for (const e of long(thread(events, 'CrGpuMain'), ['SkiaOutputSurfaceImplOnGpu::SwapBuffers', 'GPUTask'])) console.log(`  @${at(e.ts)} ${(e.dur! / 1000).toFixed(0).padStart(4)} ms: ${e.name}`);
  console.log('\nthe functions that took the most time before the first frame was on screen (ms, inclusive):');
  const top = [...inclusiveTimes(load.profile, start, end)].sort((a, b) => b[1] - a[1]).slice(0, 40);
  for (const [name, ms] of top) console.log(`  ${ms.toFixed(1).padStart(7)} ${name}`);
}

const dist = process.env.BENCH_DIST!;
const THROTTLED = process.env.BENCH_TRACE === 'throttled';
const { url, server } = await startStaticServer(dist, ['/'], {}, { gzip: THROTTLED });
const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: BENCH_BROWSER_ARGS });
try {
  await tracedLoad(browser, `${url}/`); // warm-up: starts the GPU process
  const loads: TracedLoad[] = [];
  for (let i = 0; i < LOADS; i++) loads.push(await tracedLoad(browser, `${url}/`));
  const median = [...loads].sort((a, b) => a.paint - b.paint)[Math.floor(LOADS / 2)];
  const tracePath = join(process.cwd(), '.cache', 'bench', 'trace.json');
  writeFileSync(tracePath, JSON.stringify({ traceEvents: median.events }));
  writeFileSync(tracePath.replace(/json$/, 'cpuprofile'), JSON.stringify(median.profile));
  console.log(`\n## A cold load of the editor${THROTTLED ? ', throttled,' : ''} traced (the median of ${LOADS} by first contentful paint)\n`);
  report(median, tracePath);
} finally {
  await browser.close();
  server.close();
}

import { chromium, type Browser, type Frame, type Page } from 'playwright-core';
import { afterAll, beforeAll, inject } from 'vitest';
import type { KeyframeStudioHook } from '../../web/app/TestHook';
import { CHROMIUM_ARGS, CHROMIUM_PATH, TEST_CHROMIUM_ARGS } from './chromium';
import { docsImageTimes, expectDocsImagesKept } from './docsImages';

export { CHROMIUM_ARGS };

export function launchBrowser(): Promise<Browser> {
  return chromium.launch({ executablePath: CHROMIUM_PATH, args: TEST_CHROMIUM_ARGS });
}

/** One Chromium for the calling test file: launched before its tests, closed after them; call the result for it. */
export function useBrowser(): () => Browser {
  let browser: Browser | undefined;
  let docsImages = new Map<string, number>();
  beforeAll(async () => {
    docsImages = docsImageTimes();
    browser = await launchBrowser();
  });
  afterAll(async () => {
    await browser?.close();
    expectDocsImagesKept(docsImages);
  });
  return () => {
    if (!browser) throw new Error('useBrowser: the browser runs only inside the tests of the file');
    return browser;
  };
}

/**
 * Calls `fn` on the app's hook in `target` (a page or the player's frame). Its source is sent as text, so it
 * may use only its arguments: pass what it needs as `arg` (JSON).
 */
export function readHook<R, A = null>(target: Page | Frame, fn: (hook: KeyframeStudioHook, arg: A) => R, arg: A = null as A): Promise<R> {
  return target.evaluate(`(${fn.toString()})(window.__keyframeStudio, ${JSON.stringify(arg)})`) as Promise<R>;
}

export interface AppPage {
  page: Page;
  /** Console errors and uncaught exceptions seen so far. */
  errors: string[];
}

export interface OpenOptions {
  width?: number;
  height?: number;
  locale?: string;
  /** The app's URL (default: the root one, inject('appUrl')). */
  base?: string;
  /** 'reduce' asks for reduced motion: the app then starts still instead of playing. */
  reducedMotion?: 'reduce' | 'no-preference';
  /** A script run in the page before the app's own (e.g. to take a browser feature away). */
  initScript?: string;
  /** Wait for `__keyframeStudio.ready` (default true; false for a page that cannot start). */
  waitForReady?: boolean;
  /** Called with the new page before it loads the app (e.g. to start a DevTools session). */
  beforeLoad?: (page: Page) => Promise<void>;
  serviceWorkers?: 'allow' | 'block';
}

/** How openPage makes the page's context. */
export interface PageOptions {
  width?: number;
  height?: number;
  locale?: string;
  reducedMotion?: 'reduce' | 'no-preference';
  /** 'block' unless told: the app's offline worker only where a test is about it (tests/e2e/offline-*.test.ts). */
  serviceWorkers?: 'allow' | 'block';
}

/** A new page in its own context (1280 × 800, en-US unless told), collecting console errors and uncaught exceptions. */
export async function openPage(browser: Browser, options: PageOptions = {}): Promise<AppPage> {
  const context = await browser.newContext({
    viewport: { width: options.width ?? 1280, height: options.height ?? 800 },
    locale: options.locale ?? 'en-US',
    reducedMotion: options.reducedMotion ?? 'no-preference',
    serviceWorkers: options.serviceWorkers ?? 'block',
  });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  return { page, errors };
}

/** Opens the built app at `suffix` (query and hash) in a new page (in its own context) and waits until it is ready. */
export async function openApp(browser: Browser, suffix = '', options: OpenOptions = {}): Promise<AppPage> {
  const { page, errors } = await openPage(browser, options);
  if (options.initScript) await page.addInitScript(options.initScript);
  await options.beforeLoad?.(page);
  await page.goto(`${options.base ?? inject('appUrl')}${suffix}`);
  if (options.waitForReady ?? true) {
    await page.waitForFunction(() => (window as unknown as { __keyframeStudio?: { ready?: unknown } }).__keyframeStudio?.ready === true, null, { timeout: 30_000 });
  }
  return { page, errors };
}

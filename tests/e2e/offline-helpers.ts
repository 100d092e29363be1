// The offline worker's tests: the built site copied into a folder of its own, served from a course's
// sub-folder beside other pages of the same site, and pages that let the worker in.
import { cpSync, mkdtempSync, rmSync } from 'node:fs';
import type { Server } from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { startStaticServer } from './staticServer';

export const DIST = process.env.KF_DIST ?? join(process.cwd(), 'dist');
/** The app's folder on the course site, and two pages of the site that are not the app: beside it and inside it. */
export const APP_PATH = '/course/cg2/keyframes/';
export const SIBLING_PATH = '/course/cg2/handouts/';
export const INSIDE_PATH = '/course/cg2/keyframes/slides/';

const page = (title: string) => `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>${title}</title></head><body><h1>${title}</h1></body></html>`;
export const SIBLING_TITLE = 'Handouts of the course';
export const INSIDE_TITLE = 'Slides beside the app';

export interface CourseSite {
  readonly url: string;
  /** The folder served at APP_PATH (a copy of the build: a test may put another build there). */
  readonly folder: string;
  /** Puts the build in `dist` where the site serves the app. */
  publish(dist: string): void;
  /** The network goes: the server stops and drops every connection. */
  stop(): Promise<void>;
}

export async function startCourseSite(): Promise<CourseSite> {
  const folder = mkdtempSync(join(tmpdir(), 'kf-offline-'));
  const publish = (dist: string) => {
    rmSync(folder, { recursive: true, force: true });
    cpSync(dist, folder, { recursive: true });
  };
  publish(DIST);
  const { url, server } = await startStaticServer(folder, [APP_PATH], { [SIBLING_PATH]: page(SIBLING_TITLE), [INSIDE_PATH]: page(INSIDE_TITLE) });
  let stopped = false;
  return {
    url,
    folder,
    publish,
    stop: async () => {
      if (stopped) return;
      stopped = true;
      await closeServer(server);
      rmSync(folder, { recursive: true, force: true });
    },
  };
}

function closeServer(server: Server): Promise<void> {
  return new Promise((resolve) => {
    server.close(() => resolve());
    server.closeAllConnections();
  });
}

/** A context that lets the app's worker register (the other tests block it). */
export async function workerContext(browser: Browser): Promise<{ context: BrowserContext; errors: string[] }> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, locale: 'en-US', reducedMotion: 'reduce', serviceWorkers: 'allow' });
  const errors: string[] = [];
  context.on('page', (p) => {
    p.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    p.on('pageerror', (e) => errors.push(String(e)));
  });
  return { context, errors };
}

/** Opens `url` in a new page of `context` and waits for the app's first frame. */
export async function openReady(context: BrowserContext, url: string): Promise<Page> {
  const p = await context.newPage();

  await p.goto(url);
  await waitReady(p);
  return p;
}

export const waitReady = (p: Page) => p.waitForFunction(() => window.__keyframeStudio?.ready === true, null, { timeout: 60_000 });

/** Waits until the worker is active and controls `p`: every precached file is in the cache by then. */
export async function waitControlled(p: Page): Promise<string> {
  await p.waitForFunction(() => navigator.serviceWorker.controller?.state === 'activated', null, { timeout: 60_000, polling: 100 });
  return p.evaluate(async () => (await navigator.serviceWorker.ready).scope);
}

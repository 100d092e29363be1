// Helpers of the teaching-view browser tests: open the app still, wait for drawn frames, read the hook, and
// compare screenshots (decoded in the page itself, by its canvas, so no PNG decoder is needed here).
import type { Browser, Page } from 'playwright-core';
import type { KeyframeStudioHook } from '../../web/app/TestHook';
import type { TeachingSnapshot } from '../../web/app/hookSnapshots';
import { openApp, readHook, type AppPage } from './browser';

type Hook = KeyframeStudioHook;

/** The app at rest (reduced motion: it does not start playing), 1280 × 800. */
export function openStill(browser: Browser): Promise<AppPage> {
  return openApp(browser, '', { reducedMotion: 'reduce' });
}

/** Resolves after two more animation frames: the render loop has brought every view up to date and drawn it. */
export function frames(page: Page): Promise<void> {
  return page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
}

/** Calls `read` on the hook in the page (its source is sent, so it may use only its arguments). */
export function read<T, A = undefined>(page: Page, read: (hook: Hook, arg: A) => T, arg?: A): Promise<T> {
  return readHook(page, read, (arg ?? null) as A);
}

/** What the teaching views show, once their code (fetched on first use) is in and drawn. */
export async function teaching(page: Page): Promise<TeachingSnapshot> {
  await page.waitForFunction(() => !window.__keyframeStudio!.teachingLoading());
  await frames(page);
  const snapshot = await read(page, (h) => h.teaching());
  if (!snapshot) throw new Error('the teaching views do not run on this page');
  return snapshot;
}

/** A region in CSS pixels. */
export interface Region {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** The 3D view between the left column, the settings and the timeline (where compare mode draws). */
export const SCENE: Region = { x: 380, y: 230, width: 590, height: 330 };

/** The fraction of pixels of `region` that differ (by more than a little, in any channel) between two screenshots. */
export async function changedFraction(page: Page, before: Buffer, after: Buffer, region: Region): Promise<number> {
  return page.evaluate(async ({ a, b, region }) => {
    // An <img> of a data: URL (the app's CSP allows data: images, not data: fetches).
    const pixels = async (base64: string) => {
      const bitmap = new Image();
      bitmap.src = `data:image/png;base64,${base64}`;
      await bitmap.decode();
      const canvas = new OffscreenCanvas(region.width, region.height);
      const context = canvas.getContext('2d')!;
      context.drawImage(bitmap, -region.x, -region.y);
      return context.getImageData(0, 0, region.width, region.height).data;
    };
    const [pa, pb] = [await pixels(a), await pixels(b)];
    let changed = 0;
    for (let i = 0; i < pa.length; i += 4) {
      if (Math.abs(pa[i] - pb[i]) + Math.abs(pa[i + 1] - pb[i + 1]) + Math.abs(pa[i + 2] - pb[i + 2]) > 24) changed++;
    }
    return changed / (pa.length / 4);
  }, { a: before.toString('base64'), b: after.toString('base64'), region });
}

/** How many pixels of each plot's canvas are drawn (not transparent), in page order. */
export function plotInk(page: Page, selector = '.motion-plot canvas'): Promise<number[]> {
  return page.evaluate((selector) => [...document.querySelectorAll<HTMLCanvasElement>(selector)].map((canvas) => {
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    let ink = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i] > 0) ink++;
    return ink;
  }), selector);
}

/** Puts the playhead at `time` by a real click on the timeline ruler. */
export async function clickTime(page: Page, time: number): Promise<void> {
  const x = await read(page, (h, t) => h.timelineTimeToScreenX(t), time);
  const { y } = await read(page, (h) => h.playheadScreenPosition());
  await page.mouse.click(x, y + 4);
  await frames(page);
}

/** The angle (degrees) between the rotations of two column-major poses. */
export function angleBetween(a: readonly number[], b: readonly number[]): number {
  let trace = 0;
  for (let i = 0; i < 3; i++) for (let k = 0; k < 3; k++) trace += a[i * 4 + k] * b[i * 4 + k];
  return (Math.acos(Math.min(1, Math.max(-1, (trace - 1) / 2))) * 180) / Math.PI;
}

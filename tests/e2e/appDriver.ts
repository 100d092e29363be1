// Drives the app as a person would (page.mouse, page.keyboard, the menu's own <select>s) and reads
// its state through the read-only hook `window.__keyframeStudio` (web/app/TestHook.ts).
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser, Locator, Page } from 'playwright-core';
import { expect } from 'vitest';
import type { Key } from '../../web/core/types';
import type { StudioDocument } from '../../web/state/document/StudioDocument';
import type { KeyframeStudioHook, ScreenPoint } from '../../web/app/TestHook';
import { openApp, readHook, type OpenOptions } from './browser';
import { decodePng, type Image } from './pixels';

/** Screenshots of key states go here (gitignored). */
export const SCREENSHOT_DIR = join(process.cwd(), 'test-results', 'e2e');

/**
 * A function run in the page on the hook. It is sent as source text, so it must not use anything
 * from the test's scope: pass what it needs as `arg` (JSON).
 */
export type InPage<A, R> = (hook: KeyframeStudioHook, arg: A) => R;

/** One opened app page (in its own browser context). */
export class App {
  private constructor(readonly page: Page, readonly errors: string[]) {}

  /** Opens the app; by default with reduced motion, so it starts still at the first key. */
  static async open(browser: Browser, options: OpenOptions & { suffix?: string } = {}): Promise<App> {
    const { page, errors } = await openApp(browser, options.suffix ?? '', { reducedMotion: 'reduce', ...options });
    return new App(page, errors);
  }

  /** Checks that the page logged no console error and threw nothing, then closes it. */
  async finish(): Promise<void> {
    expect(this.errors, 'console errors or page errors').toEqual([]);
    await this.page.context().close();
  }

  // ---- Reading the state ----

  read<R, A = null>(fn: InPage<A, R>, arg: A = null as A): Promise<R> {
    return readHook(this.page, fn, arg);
  }

  /**
   * Waits until `fn` returns something truthy, checked every animation frame; a timeout names what was
   * awaited. (The check runs inside one evaluation: the app's Content Security Policy forbids the
   * eval that page.waitForFunction would need for a function given as text.)
   */
  async waitFor<A = null>(fn: InPage<A, unknown>, arg: A = null as A, timeout = 15_000): Promise<void> {
    const met = await this.page.evaluate(`new Promise((resolve) => {
      const until = performance.now() + ${timeout};
      const check = () => {
        if ((${fn.toString()})(window.__keyframeStudio, ${JSON.stringify(arg)})) resolve(true);
        else if (performance.now() > until) resolve(false);
        else requestAnimationFrame(check);
      };
      check();
    })`);
    if (!met) throw new Error(`waited ${timeout} ms in vain for ${fn.toString()} with ${JSON.stringify(arg)}`);
  }

  document(): Promise<StudioDocument> {
    return this.read((h) => h.document());
  }

  async keys(): Promise<Key[]> {
    return (await this.document()).track.keys;
  }

  time(): Promise<number> {
    return this.read((h) => h.time());
  }

  playing(): Promise<boolean> {
    return this.read((h) => h.playing());
  }

  selectedKey(): Promise<number | null> {
    return this.read((h) => h.selectedKey());
  }

  /** The shown object's matrix and the core's pose at the current time, read in one go (so both are of the same moment). */
  shownAndCorePose(): Promise<{ time: number; shown: number[]; core: number[] }> {
    return this.read((h) => ({ time: h.time(), shown: h.animatedMatrix(), core: h.sampleCore(h.time()) }));
  }

  /** Asserts that the object is shown exactly as the core poses it at the current time; returns that pose. */
  async expectShownPoseFromCore(): Promise<{ time: number; pose: number[] }> {
    const { time, shown, core } = await this.shownAndCorePose();
    expect(maxDifference(shown, core), `shown pose vs core pose at t = ${time}`).toBeLessThanOrEqual(1e-6);
    return { time, pose: shown };
  }

  keyOnScreen(index: number): Promise<ScreenPoint> {
    return this.read((h, i) => h.keyScreenPosition(i), index).then((p) => nonNull(p, `key ${index} on screen`));
  }

  worldOnScreen(point: readonly [number, number, number]): Promise<ScreenPoint> {
    return this.read((h, p) => h.worldToScreen(p), point);
  }

  /** Many world points on screen at once. */
  worldsOnScreen(points: readonly (readonly [number, number, number])[]): Promise<ScreenPoint[]> {
    return this.read((h, ps) => ps.map((p) => h.worldToScreen(p)), points);
  }

  /** Where the animated object's origin is on screen. */
  async objectOnScreen(): Promise<ScreenPoint> {
    const m = await this.read((h) => h.animatedMatrix());
    return this.worldOnScreen([m[12], m[13], m[14]]);
  }

  timelineKey(index: number): Promise<ScreenPoint> {
    return this.read((h, i) => h.timelineKeyScreenPosition(i), index).then((p) => nonNull(p, `timeline marker ${index}`));
  }

  /** The point on the timeline's track at time `t` (at the playhead handle's height). */
  timelinePoint(t: number): Promise<ScreenPoint> {
    return this.read((h, time) => ({ x: h.timelineTimeToScreenX(time), y: h.playheadScreenPosition().y }), t);
  }

  // ---- Input ----

  async click(p: ScreenPoint): Promise<void> {
    await this.page.mouse.click(p.x, p.y);
  }

  /** Press at `from`, move in `steps` to `to`, release. */
  async drag(from: ScreenPoint, to: ScreenPoint, steps = 5): Promise<void> {
    const mouse = this.page.mouse;
    await mouse.move(from.x, from.y);
    await mouse.down();
    await mouse.move(to.x, to.y, { steps });
    await mouse.up();
  }

  async press(key: string): Promise<void> {
    await this.page.keyboard.press(key);
  }

  /** Clicks the floor at world (x, 0, z), checking first that the 3D view is what is there (no panel over it). */
  async clickGround(x: number, z: number): Promise<void> {
    const p = await this.read((h, [gx, gz]) => h.groundToScreen(gx, gz), [x, z] as const);
    await this.expectViewAt(p, `the floor at (${x}, ${z})`);
    await this.click(p);
  }

  /** Asserts that the 3D view's canvas is the topmost element at `p`. */
  async expectViewAt(p: ScreenPoint, what: string): Promise<void> {
    const top = await this.page.evaluate(({ x, y }) => document.elementFromPoint(x, y)?.outerHTML.slice(0, 80) ?? 'nothing', p);
    expect(top, `${what} at (${Math.round(p.x)}, ${Math.round(p.y)}) is in the 3D view`).toMatch(/^<canvas/);
  }

  /** Clicks key `index`'s copy in the 3D view and waits until it is selected. */
  async selectKeyInScene(index: number): Promise<void> {
    await this.click(await this.keyOnScreen(index));
    await this.waitFor((h, i) => h.selectedKey() === i, index);
  }

  /** Clicks key `index`'s marker on the timeline and waits until it is selected. */
  async selectKeyOnTimeline(index: number): Promise<void> {
    await this.click(await this.timelineKey(index));
    await this.waitFor((h, i) => h.selectedKey() === i, index);
  }

  /** Chooses `option` (its shown text) in the menu's drop-down labelled `label`. */
  async chooseInMenu(label: string, option: string): Promise<void> {
    await this.menuSelect(label).selectOption({ label: option });
  }

  menuSelect(label: string): Locator {
    return this.page.getByLabel(label, { exact: true });
  }

  toolButton(action: string): Locator {
    return this.page.locator(`.tool-${action}`);
  }

  /** Clicks the toolbar's button of `action`, through the toolbar's "more" menu when the button has moved into it. */
  async useTool(action: string): Promise<void> {
    const tool = this.toolButton(action);
    if (!(await tool.isVisible())) await this.toolButton('more').click();
    await tool.click();
  }

  /** Opens the help with `?` (or its toolbar button) and waits for its contents, which come at its first opening. */
  async openHelp(via: 'key' | 'button' = 'key'): Promise<void> {
    if (via === 'key') await this.press('?');
    else await this.useTool('help');
    await this.page.locator('.help-panel .help-section').first().waitFor({ state: 'visible', timeout: 30_000 });
  }

  /** Opens the dialog of toolbar action `action` (its code may come on first use) and waits until `shown` is visible. */
  async openDialog(action: string, shown: string): Promise<Locator> {
    await this.useTool(action);
    const dialog = this.page.locator(shown).first();
    await dialog.waitFor({ state: 'visible', timeout: 30_000 });
    return dialog;
  }

  /** Closes `dialog` with Esc and waits until it is gone, so the next key or click reaches the editor. */
  async escape(dialog: Locator): Promise<void> {
    await this.press('Escape');
    await dialog.waitFor({ state: 'hidden', timeout: 30_000 });
  }

  /** Waits for a message (toast) of `kind` with exactly `text`; a timeout lists the messages there were. */
  async expectToast(kind: 'error' | 'info', text: string, timeout = 10_000): Promise<void> {
    try {
      await this.page.locator(`.toast.${kind}`).getByText(text, { exact: true }).waitFor({ state: 'visible', timeout });
    } catch (error) {
      const shown = await this.page.locator('.toast').allTextContents();
      throw new Error(`no ${kind} message "${text}"; the messages: ${JSON.stringify(shown)}`, { cause: error });
    }
  }

  // ---- The screen ----

  /** Resolves after two more animation frames, so a change made before is drawn. */
  async frame(): Promise<void> {
    await this.page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
  }

  /** A screenshot of the page after the latest change was drawn; saved under `name` when given. */
  async screenshot(name?: string): Promise<Image> {
    await this.frame();
    const png = await this.page.screenshot();
    if (name) {
      mkdirSync(SCREENSHOT_DIR, { recursive: true });
      writeFileSync(join(SCREENSHOT_DIR, `${name}.png`), png);
    }
    return decodePng(png);
  }
}

/** The largest absolute difference between two equally long lists of numbers. */
export function maxDifference(a: readonly number[], b: readonly number[]): number {
  expect(a.length).toBe(b.length);
  return Math.max(...a.map((v, i) => Math.abs(v - b[i])));
}

export function distance(a: ScreenPoint, b: ScreenPoint): number {
  return Math.hypot(a.x - b.x, a.y - b.y);
}

function nonNull<T>(value: T | null, what: string): T {
  if (value === null) throw new Error(`${what}: the hook returned null`);
  return value;
}

// The editor's start in two steps: its panels are built while three.js (the last file of a start to arrive) is on
// its way, and shown (a line says the 3D view is loading if that lasts); they take input once the 3D view is
// there. If the 3D side's code cannot be fetched, the page says so instead of a half-built editor.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { FIRST_FRAME_MARK } from '../../web/app/TestHook';
import { defaultDocument } from '../../web/state/document/StudioDocument';
import { openApp, readHook, useBrowser } from './browser';

const browser = useBrowser();
const THREE_FILE = /\/assets\/three-[^/]*\.js$/;
const SCREENSHOT_DIR = join(process.cwd(), 'test-results', 'e2e');
const KEYS = defaultDocument().track.keys.length;
const PANELS = ['.toolbar .tool-addKey', '.dock-settings', '.timeline'];

/** Whether the page's point near the top middle of `selector`'s box (the settings scroll past the window) is that element or inside it. */
const hitsItself = (page: Page, selector: string) => page.evaluate((s) => {
  const target = document.querySelector(s)!;
  const box = target.getBoundingClientRect();
  const hit = document.elementFromPoint(box.x + box.width / 2, box.y + Math.min(box.height / 2, 10));
  return hit !== null && target.contains(hit);
}, selector);

describe('the editor\'s start', () => {
  it('shows its toolbar, settings and timeline while three.js is on its way, inert until the 3D view is there; then it works', async () => {
    let release!: () => void;
    const held = new Promise<void>((resolve) => (release = resolve));
    const { page, errors } = await openApp(browser(), '', {
      reducedMotion: 'reduce', waitForReady: false,
      beforeLoad: async (p) => void await p.route(THREE_FILE, async (route) => {
        await held;
        await route.continue();
      }),
    });
    try {
      for (const part of PANELS) {
        await page.waitForSelector(part, { state: 'visible', timeout: 20_000 });
        const box = (await page.locator(part).boundingBox())!;
        expect(box.width * box.height, `${part} has a size`).toBeGreaterThan(0);
      }
      // A wait that lasts is said where the 3D view will be (not at once: most starts are over before it shows).
      const loading = page.locator('.stage-loading');
      expect(await loading.innerText()).toBe('Loading the 3D view…');
      await page.waitForFunction(() => getComputedStyle(document.querySelector('.stage-loading')!).opacity === '1');
      mkdirSync(SCREENSHOT_DIR, { recursive: true });
      writeFileSync(join(SCREENSHOT_DIR, 'editor-start-waiting.png'), await page.screenshot());
      expect(await page.locator('canvas').count(), 'no 3D view yet').toBe(0);
      expect(await page.evaluate(() => [document.getElementById('overlay')!.inert, document.querySelector<HTMLElement>('.timeline')!.inert])).toEqual([true, true]);
      // A click on a button and the keys do nothing meanwhile, and break nothing.
      const box = (await page.locator('.toolbar .tool-addKey').boundingBox())!;
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      await page.keyboard.press('Tab');
      expect(await page.evaluate(() => document.activeElement === document.body || document.activeElement === null), 'nothing inert takes the focus').toBe(true);
      await page.keyboard.press('i'); // adds a key, once the editor takes keys
      expect(await page.evaluate((mark) => performance.getEntriesByName(mark).length, FIRST_FRAME_MARK), 'no frame drawn yet').toBe(0);

      release();
      await page.waitForFunction(() => window.__keyframeStudio?.ready === true, null, { timeout: 30_000 });
      expect(await page.locator('canvas.stage-canvas').count()).toBe(1);
      expect(await loading.count(), 'the loading line is gone').toBe(0);
      // Inert parts are left out of hit testing: only now can the point say what is on top.
      for (const part of PANELS) expect(await hitsItself(page, part), `${part} is on top where it is drawn`).toBe(true);
      expect(await page.evaluate(() => [document.getElementById('overlay')!.inert, document.querySelector<HTMLElement>('.timeline')!.inert])).toEqual([false, false]);
      expect(await readHook(page, (h) => h.document().track.keys.length), 'the click and the key pressed while waiting added no key').toBe(KEYS);
      // Now the same click adds a key.
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      await page.waitForFunction((n) => window.__keyframeStudio!.document().track.keys.length === n, KEYS + 1);
      expect(errors).toEqual([]);
    } finally {
      release();
      await page.context().close();
    }
  });

  it.each([
    { name: '390×844 with touch', width: 390, height: 844, touch: true },
    { name: '1024×768', width: 1024, height: 768, touch: false },
    { name: '1920×1080', width: 1920, height: 1080, touch: false },
  ])('at $name the loading line stands in the free part of the view, clear of every panel', async ({ name, width, height, touch }) => {
    const context = await browser().newContext({ viewport: { width, height }, hasTouch: touch, isMobile: touch, locale: 'en-US', reducedMotion: 'reduce', serviceWorkers: 'block' });
    let release!: () => void;
    const held = new Promise<void>((resolve) => (release = resolve));
    try {
      const page = await context.newPage();
      await page.route(THREE_FILE, async (route) => {
        await held;
        await route.continue();
      });
      await page.goto(inject('appUrl'));
      await page.waitForFunction(() => getComputedStyle(document.querySelector('.stage-loading') ?? document.body).opacity === '1' && document.querySelector('.stage-loading') !== null, null, { timeout: 20_000 });
      const { line, panels } = await page.evaluate(() => {
        const box = (e: Element) => e.getBoundingClientRect().toJSON() as DOMRect;
        const shown = (e: Element) => e.getClientRects().length > 0;
        return {
          line: box(document.querySelector('.stage-loading')!),
          panels: [...document.querySelectorAll('.toolbar, .method-badge, .dock-column, .timeline, .toasts > *')].filter(shown).map((e) => ({ name: e.className, ...box(e) })),
        };
      });
      expect(line.left, 'inside the window').toBeGreaterThanOrEqual(0);
      expect(line.right).toBeLessThanOrEqual(width);
      for (const panel of panels) {
        const apart = line.right <= panel.left || panel.right <= line.left || line.bottom <= panel.top || panel.bottom <= line.top;
        expect(apart, `the loading line is clear of ${panel.name}`).toBe(true);
      }
      mkdirSync(SCREENSHOT_DIR, { recursive: true });
      writeFileSync(join(SCREENSHOT_DIR, `editor-start-waiting-${width}x${height}.png`), await page.screenshot());
      release();
      await page.waitForFunction(() => window.__keyframeStudio?.ready === true, null, { timeout: 30_000 });
      expect(await page.locator('.stage-loading').count(), name).toBe(0);
    } finally {
      release();
      await context.close();
    }
  });

  it('says the app could not start when the 3D side\'s code cannot be fetched (offline before a first visit), with no half-built editor', async () => {
    const { page } = await openApp(browser(), '', {
      reducedMotion: 'reduce', waitForReady: false, locale: 'en-US',
      beforeLoad: async (p) => void await p.route(THREE_FILE, (route) => route.abort('internetdisconnected')),
    });
    try {
      await page.waitForSelector('.unsupported', { timeout: 20_000 });
      const text = await page.locator('.unsupported').innerText();
      expect(text).toContain('Keyframe Studio could not start');
      expect(text).toContain('キーフレームスタジオを起動できませんでした');
      expect(await page.locator('.toolbar, .timeline, .dock-settings').count(), 'the panels are gone with the rest').toBe(0);
      await expect(page.evaluate(() => window.__keyframeStudio!.whenReady)).rejects.toThrow();
    } finally {
      await page.context().close();
    }
  });
});

// Using the layout as a person: the first-use hint, the examples from the toolbar and a presenter's clicker,
// frame-all from its button, `?present` in a link, and on a phone: markers of close keys a finger apart and a
// tap on the sky that deselects instead of adding a key far away.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { defaultDocument } from '../../web/state/document/StudioDocument';
import { toSavedDocument } from '../../web/state/persistence/documentIo';
import { useBrowser } from './browser';
import { layoutProblems, openAt, settle } from './layout-helpers';
import { linkTo } from './share-helpers';

const browser = useBrowser();

const keyCount = (page: Page) => page.evaluate(() => window.__keyframeStudio!.document().track.keys.length);
const caption = (page: Page) => page.evaluate(() => window.__keyframeStudio!.teaching()?.caption ?? null);

describe('layout in use', () => {
  it('laptop: the hint goes with the first key for good; examples from the toolbar and Page Down / Page Up; frame-all', async () => {
    const { page, errors } = await openAt(browser(), { name: 'laptop', width: 1280, height: 800 });
    const hint = page.locator('.first-hint');
    await expect.poll(() => hint.textContent()).toContain('Click the ground to add a key');
    expect(await hint.isVisible()).toBe(true);
    const before = await keyCount(page);
    // An empty stretch of floor in front of the keys, inside the free area.
    const ground = await page.evaluate(() => window.__keyframeStudio!.groundToScreen(0, 4));
    await page.mouse.click(ground.x, ground.y);
    await expect.poll(() => keyCount(page)).toBe(before + 1);
    expect(await hint.isVisible()).toBe(false);
    await page.reload();
    await page.waitForFunction(() => window.__keyframeStudio?.ready === true, null, { timeout: 30_000 });
    expect(await hint.isVisible()).toBe(false);

    // X opens the examples' list under its button; a click opens one.
    await page.keyboard.press('x');
    const list = page.locator('.examples-menu');
    expect(await list.isVisible()).toBe(true);
    await list.getByRole('menuitem', { name: 'Bézier joints' }).click();
    await expect.poll(() => caption(page), { timeout: 30_000 }).toBe('bezier-joints');
    expect(await list.isVisible()).toBe(false);
    await page.keyboard.press('PageDown');
    await expect.poll(() => caption(page)).toBe('euler-long-way');
    await page.keyboard.press('PageUp');
    await page.keyboard.press('PageUp');
    await expect.poll(() => caption(page)).toBe('bspline-loop');
    await settle(page);
    expect(await layoutProblems(page, false)).toEqual([]);

    // The camera comes close and turns away; the toolbar's Frame all stands back until every key is in the free area.
    const frame = page.locator('.toolbar .tool-frameAll');
    expect(await frame.isVisible()).toBe(true);
    const distance = () => page.evaluate(() => {
      const c = window.__keyframeStudio!.camera()!;
      return Math.hypot(...c.position.map((x, i) => x - c.target[i]));
    });
    const framed = await distance();
    await page.mouse.move(640, 420);
    for (let i = 0; i < 8; i++) await page.mouse.wheel(0, -300);
    await expect.poll(distance).toBeLessThan(framed * 0.8);
    await frame.click();
    await expect.poll(distance).toBeGreaterThan(framed * 0.8);
    await settle(page);
    expect(await layoutProblems(page, false)).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('the start frames the keys as Frame all (F) does: the free area is measured once the page, its toolbar fitted, is built', async () => {
    const screens = [
      { name: 'laptop', width: 1280, height: 800 }, { name: 'laptop', width: 1024, height: 768 },
      { name: 'projector', width: 1920, height: 1080 }, { name: 'phone', width: 390, height: 844, touch: true, phone: true },
    ];
    const camera = (page: Page) => page.evaluate(() => window.__keyframeStudio!.camera()!);
    for (const screen of screens) {
      const { page, errors } = await openAt(browser(), screen);
      const start = await camera(page);
      await page.keyboard.press('f');
      await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
      const framed = await camera(page);
      const name = `${screen.width}×${screen.height}`;
      for (const part of ['position', 'target'] as const) {
        start[part].forEach((x, i) => expect(Math.abs(x - framed[part][i]), `${name}: the camera's ${part}[${i}] at the start against after F`).toBeLessThan(1e-6));
      }
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('phone: close keys stay a finger apart on the timeline; a tap on the sky deselects', async () => {
    const doc = defaultDocument();
    const keys = doc.track.keys.map((k, i) => ({ ...k, time: 1 + i * 0.1 }));
    const link = linkTo('', toSavedDocument({ ...doc, track: { ...doc.track, keys } }, {}));
    const { page, errors } = await openAt(browser(), { name: 'phone', width: 390, height: 844, touch: true, phone: true }, link);
    await settle(page);
    expect(await layoutProblems(page, true)).toEqual([]);

    const key = await page.evaluate(() => window.__keyframeStudio!.keyScreenPosition(2)!);
    await page.touchscreen.tap(key.x, key.y);
    await expect.poll(() => page.evaluate(() => window.__keyframeStudio!.selectedKey())).toBe(2);
    const free = (await page.locator('.scene-free').boundingBox())!;
    await page.touchscreen.tap(free.x + free.width / 2, free.y + 6);
    await expect.poll(() => page.evaluate(() => window.__keyframeStudio!.selectedKey())).toBe(null);
    expect(await keyCount(page)).toBe(keys.length);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('phone: a finger swipes a long timeline sideways (the playhead and the keys stay), a tap seeks, a marker drag retimes', async () => {
    const doc = defaultDocument();
    // 30 keys a quarter second apart: the track is longer than the window, its markers a fingertip apart.
    const keys = Array.from({ length: 30 }, (_, i) => ({ ...doc.track.keys[0], time: 1 + i / 4, position: [i * 0.3 - 4.5, 1.5, 0] as [number, number, number] }));
    const link = linkTo('', toSavedDocument({ ...doc, track: { ...doc.track, keys } }, {}));
    const { page, errors } = await openAt(browser(), { name: 'phone', width: 390, height: 844, touch: true, phone: true }, link);
    await settle(page);
    const cdp = await page.context().newCDPSession(page);
    /** One finger from `from` to `to` in steps of about 16 ms (a tap when they are the same), as the touch screen sends it. */
    const finger = async (from: { x: number; y: number }, to: { x: number; y: number }, steps = 8): Promise<void> => {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [from] });
      for (let i = 1; i <= steps && (to.x !== from.x || to.y !== from.y); i++) {
        await page.waitForTimeout(16);
        await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + ((to.x - from.x) * i) / steps, y: from.y + ((to.y - from.y) * i) / steps }] });
      }
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    };
    const track = page.locator('.tl-track');
    const scroll = () => track.evaluate((t) => t.scrollLeft);
    /** Waits until the track stands still, and says where. */
    const still = async (): Promise<number> => {
      let before = NaN;
      await expect.poll(async () => {
        const now = await scroll();
        const stopped = now === before;
        before = now;
        return stopped;
      }, { interval: 100, timeout: 10_000 }).toBe(true);
      return before;
    };
    const time = () => page.evaluate(() => window.__keyframeStudio!.time());
    const keyTimes = () => page.evaluate(() => window.__keyframeStudio!.document().track.keys.map((k) => k.time));
    const box = (await track.boundingBox())!;
    const scrollWidth = await track.evaluate((t) => t.scrollWidth);
    expect(scrollWidth).toBeGreaterThan(2 * box.width);
    expect(await layoutProblems(page, true)).toEqual([]); // markers ≥ 24 px apart
    const onRuler = box.y + 12; // above the markers' lane
    const startTime = await time();
    const startScroll = await scroll();
    const timesBefore = await keyTimes();

    // A swipe to the left scrolls the track on to later times by at least the swipe; nothing else moves.
    await finger({ x: box.x + box.width - 60, y: onRuler }, { x: box.x + 80, y: onRuler });
    const swiped = await still();
    expect(swiped - startScroll).toBeGreaterThanOrEqual(box.width - 140 - 8);
    expect(await time()).toBe(startTime);
    expect(await keyTimes()).toEqual(timesBefore);
    expect(await page.evaluate(() => window.__keyframeStudio!.selectedKey())).toBe(null);
    // And back to the right, again without moving the playhead.
    await finger({ x: box.x + 100, y: onRuler }, { x: box.x + 220, y: onRuler });
    const back = await still();
    expect(back).toBeLessThan(swiped - 100);
    expect(await time()).toBe(startTime);

    // A tap seeks to the time under the finger.
    const seen = async (t: number) => page.evaluate((t) => window.__keyframeStudio!.timelineTimeToScreenX(t), t);
    const xs = await Promise.all(timesBefore.map(seen));
    const middle = xs.findIndex((x) => x > box.x + box.width / 2);
    const target = timesBefore[middle] + 0.1;
    const x = await seen(target);
    expect(x).toBeGreaterThan(box.x + 30);
    expect(x).toBeLessThan(box.x + box.width - 30);
    await finger({ x, y: onRuler }, { x, y: onRuler });
    await expect.poll(time).toBeCloseTo(target, 1);
    expect(Math.abs((await time()) - target)).toBeLessThan(0.02);
    expect(await scroll()).toBe(back);

    // Dragging a marker retimes its key (by the drag over the track's scale), and the marker stays under the
    // finger, also when the closer keys lengthen the track.
    const index = timesBefore.findIndex((t) => t > target + 0.3);
    const marker = (await page.evaluate((i) => window.__keyframeStudio!.timelineKeyScreenPosition(i), index))!;
    const pxPerSecond = (await seen(1)) - (await seen(0));
    await finger(marker, { x: marker.x + 12, y: marker.y }, 4);
    await expect.poll(async () => (await keyTimes())[index]).not.toBe(timesBefore[index]);
    expect((await keyTimes())[index] - timesBefore[index]).toBeCloseTo(12 / pxPerSecond, 2);
    expect(await track.evaluate((t) => t.scrollWidth)).toBeGreaterThan(scrollWidth);
    const dropped = (await page.evaluate((i) => window.__keyframeStudio!.timelineKeyScreenPosition(i), index))!;
    expect(Math.abs(dropped.x - (marker.x + 12))).toBeLessThan(2);
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);

  it('a link with ?present opens in presentation mode; the light theme is a preference that stays, not a document field', async () => {
    const { page, errors } = await openAt(browser(), { name: 'projector', width: 1920, height: 1080 }, '?present');
    expect(await page.evaluate(() => document.documentElement.classList.contains('presenting'))).toBe(true);
    expect(await page.locator('.tool-present').getAttribute('aria-pressed')).toBe('true');
    expect(await page.locator('.lil-gui.menu').getAttribute('class')).toContain('lil-closed'); // out of the way
    const saved = await page.evaluate(() => JSON.stringify(window.__keyframeStudio!.document()));
    await page.locator('.lil-gui.menu > .lil-title').click();
    await page.getByLabel('Theme', { exact: true }).selectOption({ label: 'Lit room (light)' });
    await expect.poll(() => page.evaluate(() => document.documentElement.dataset.theme)).toBe('light');
    expect(await page.evaluate(() => JSON.stringify(window.__keyframeStudio!.document()))).toBe(saved); // keys, methods, view options
    await page.reload();
    await page.waitForFunction(() => window.__keyframeStudio?.ready === true, null, { timeout: 60_000 });
    expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('light');
    await page.screenshot({ path: 'test-results/e2e/layout-light-1920x1080.png' });
    expect(errors).toEqual([]);
    await page.context().close();
  }, 120_000);
});

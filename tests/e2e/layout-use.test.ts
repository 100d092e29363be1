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

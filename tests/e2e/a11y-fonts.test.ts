// Every text of the normal UI is at least 13 px as the browser computes it: the editor with every teaching view
// and every Settings folder open, the help, the dialogs, the embedded player, at laptop and projector sizes.
import { describe, expect, it } from 'vitest';
import type { Frame, Page } from 'playwright-core';
import { App } from './appDriver';
import { useBrowser } from './browser';

const browser = useBrowser();
const MIN_PX = 13;

/**
 * Each visible text smaller than MIN_PX: "text (size px, the element)". A formula counts by its own size
 * (KaTeX sets sub- and superscripts smaller, as printed mathematics does).
 */
function smallTexts(target: Page | Frame, min = MIN_PX): Promise<string[]> {
  return target.evaluate((min) => {
    const small: string[] = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const text = node.textContent!.trim();
      const parent = node.parentElement;
      if (!text || !parent || !parent.checkVisibility({ opacityProperty: true, visibilityProperty: true })) continue;
      const range = document.createRange();
      range.selectNodeContents(node);
      const r = range.getBoundingClientRect();
      if (r.width === 0 || r.height === 0 || r.right < 0 || r.bottom < 0 || r.left > innerWidth || r.top > innerHeight) continue;
      const sized = parent.closest('.katex') ?? parent;
      const size = parseFloat(getComputedStyle(sized).fontSize);
      if (size < min - 0.01) small.push(`${text.slice(0, 30)} (${size} px, ${sized.tagName.toLowerCase()}.${[...sized.classList].join('.')})`);
    }
    return small;
  }, min);
}

/** Opens every closed folder of the Settings panel (lil-gui), as a person clicks their titles. */
async function openAllFolders(page: Page): Promise<void> {
  for (let round = 0; round < 5; round++) {
    const closed = page.locator('.lil-gui.lil-closed > .lil-title');
    if ((await closed.count()) === 0) return;
    await closed.first().click();
  }
}

describe.each([{ width: 1280, height: 800 }, { width: 1920, height: 1080 }])('at $width × $height', ({ width, height }) => {
  it('no text of the editor, its teaching views, Settings, help or dialogs is under 13 px', async () => {
    const app = await App.open(browser(), { width, height });
    const page = app.page;
    await app.selectKeyOnTimeline(2);
    for (const key of ['c', 'p', 'b']) await app.press(key);
    await page.waitForFunction(() => !window.__keyframeStudio!.teachingLoading());
    await page.locator('.explain-panel .katex').first().waitFor({ state: 'visible' }); // KaTeX comes with the first formula
    await openAllFolders(page);
    await app.frame();
    await app.screenshot(`fonts-${width}-panels`);
    expect(await smallTexts(page), 'editor with panels').toEqual([]);

    await app.openHelp();
    await app.frame();
    expect(await smallTexts(page), 'help').toEqual([]);
    await app.press('Escape');
    for (const tool of ['share', 'embed']) {
      const dialog = await app.openDialog(tool, `dialog.${tool}-dialog`);
      await app.frame();
      expect(await smallTexts(page), `${tool} dialog`).toEqual([]);
      await app.escape(dialog);
    }
    await app.finish();
  });
});

describe('the embedded player', () => {
  it('shows no text under 13 px at 358 × 360, with the method menu', async () => {
    const app = await App.open(browser(), { width: 358, height: 360, suffix: '?embed=menu' });
    await app.frame();
    expect(await smallTexts(app.page)).toEqual([]);
    await app.finish();
  });
});

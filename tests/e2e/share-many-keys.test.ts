// The largest link a document may be (1,000 keys) in a real browser: it opens with every key shown — a copy of
// the model, a label and a timeline marker each — and edits as usual, while the work of showing it does not grow
// with the keys: a frame takes about as many draw calls as one of five keys, and opening it about as many
// layouts (not one per key). Its load time is the load benchmark's (npm run bench:load), not a test's.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { MAX_KEYS } from '../../web/state/persistence/documentSchema';
import { manyKeysDocument } from '../support/manyKeysDocument';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { linkTo } from './share-helpers';

const browser = useBrowser();

/** Counts WebGL draw calls in `window.__drawCalls` (an init script, before the app runs). */
const COUNT_DRAW_CALLS = `(() => {
  window.__drawCalls = 0;
  const proto = WebGL2RenderingContext.prototype;
  for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
    const draw = proto[name];
    proto[name] = function (...args) {
      window.__drawCalls++;
      return draw.apply(this, args);
    };
  }
})();`;

interface Opened {
  app: App;
  /** Layouts the page made from its start until it was ready. */
  layouts: number;
}

/** Opens `suffix` playing (so every frame is drawn), counting layouts from the start and draw calls. */
async function open(suffix: string): Promise<Opened> {
  let metrics: (() => Promise<Record<string, number>>) | null = null;
  const beforeLoad = async (page: Page): Promise<void> => {
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Performance.enable');
    metrics = async () => Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
  };
  const app = await App.open(browser(), { suffix, reducedMotion: 'no-preference', initScript: COUNT_DRAW_CALLS, beforeLoad });
  return { app, layouts: (await metrics!()).LayoutCount };
}

/** The most draw calls in one of the next `frames` animation frames. */
function drawCallsPerFrame(app: App, frames = 4): Promise<number> {
  return app.page.evaluate((count) => new Promise<number>((resolve) => {
    const calls = () => (window as unknown as { __drawCalls: number }).__drawCalls;
    let most = 0;
    let last = calls();
    let left = count;
    const tick = (): void => {
      most = Math.max(most, calls() - last);
      last = calls();
      if (--left > 0) requestAnimationFrame(tick);
      else resolve(most);
    };
    requestAnimationFrame(tick);
  }), frames);
}

describe(`a link with ${MAX_KEYS} keys`, () => {
  it('shows every key, drawn in about as many draw calls and layouts as five keys', async () => {
    const few = await open('');
    const fewCalls = await drawCallsPerFrame(few.app);
    await few.app.finish();

    const many = await open(linkTo('', manyKeysDocument(MAX_KEYS)));
    const { app } = many;
    expect((await app.keys()).length).toBe(MAX_KEYS);
    expect(await app.playing(), 'it plays, so every frame is drawn').toBe(true);
    const page = app.page;
    expect(await page.locator('.tl-key').count(), 'timeline markers').toBe(MAX_KEYS);
    expect(await page.locator('.key-label').count(), 'key labels').toBe(MAX_KEYS);
    expect(await page.locator('.key-label').last().textContent()).toBe(`${MAX_KEYS} · ${MAX_KEYS}.00 s`);
    await app.screenshot('many-keys-1-opened');

    const manyCalls = await drawCallsPerFrame(app);
    expect(fewCalls, 'a frame of five keys draws something').toBeGreaterThan(0);
    expect.soft(manyCalls, `draw calls in a frame: ${MAX_KEYS} keys vs 5 (${fewCalls})`).toBeLessThanOrEqual(fewCalls + 4);
    expect.soft(many.layouts, `layouts until ready: ${MAX_KEYS} keys vs 5 (${few.layouts})`).toBeLessThanOrEqual(few.layouts + 10);
    await app.finish();
  }, 120_000); // two loads, one of 1000 keys drawn in software: ~40 s alone, more beside the other test files

  it('edits as usual: the last key is selected on the timeline, its copy picked in the view, and deleted', async () => {
    const app = await App.open(browser(), { suffix: linkTo('', manyKeysDocument(MAX_KEYS)) });
    const last = MAX_KEYS - 1;
    await app.selectKeyOnTimeline(last);
    await app.press('Escape');
    await app.waitFor((h) => h.selectedKey() === null);
    // In the crowd a click picks the nearest copy under the pointer: some key whose copy is there.
    const picked = await app.read((h, i) => h.keyScreenPosition(i), last);
    await app.click(picked!);
    await app.waitFor((h) => h.selectedKey() !== null);
    const selected = (await app.selectedKey())!;
    const keys = await app.keys();
    const screen = await app.keyOnScreen(selected);
    expect(Math.hypot(screen.x - picked!.x, screen.y - picked!.y), `key ${selected + 1}, picked there, is near the click`).toBeLessThan(60);
    await app.press('Delete');
    await app.waitFor((h, n) => h.document().track.keys.length === n, MAX_KEYS - 1);
    expect(await app.keys()).toEqual(keys.filter((_, i) => i !== selected));
    await app.expectShownPoseFromCore();
    await app.finish();
  });
});

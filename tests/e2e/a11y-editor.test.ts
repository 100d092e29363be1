// The editor by keyboard and for a screen reader: the timeline's slider and key buttons, a visible focus on
// every stop, the 3D view's text alternative, the messages' live region, the labelled snippet, the space
// button's words, the playhead clear of key 1's number, and examples that start still under reduced motion.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { decodePng } from './pixels';

const browser = useBrowser();

/** Presses Tab until `selector` has the focus (at most `limit` times); fails naming the stops passed. */
async function tabTo(page: Page, selector: string, limit = 80): Promise<void> {
  const seen: string[] = [];
  for (let i = 0; i < limit; i++) {
    await page.keyboard.press('Tab');
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return;
    seen.push(await page.evaluate(() => document.activeElement?.outerHTML.slice(0, 60) ?? 'none'));
  }
  throw new Error(`Tab never reached ${selector}; passed ${JSON.stringify(seen)}`);
}

/** The focused element's slider state. */
function sliderState(page: Page): Promise<Record<string, string | null>> {
  return page.evaluate(() => {
    const e = document.activeElement!;
    return Object.fromEntries(['role', 'aria-valuemin', 'aria-valuemax', 'aria-valuenow', 'aria-valuetext', 'aria-label'].map((a) => [a, e.getAttribute(a)]));
  });
}

describe('the editor by keyboard and screen reader', () => {
  it('the timeline scrubber is a slider: arrows, Page Up/Down, Home and End move the playhead, and it says where', async () => {
    const app = await App.open(browser());
    const page = app.page;
    await tabTo(page, '[role="slider"]');
    expect(await sliderState(page)).toEqual({
      role: 'slider', 'aria-valuemin': '1', 'aria-valuemax': '5', 'aria-valuenow': '1', 'aria-valuetext': '1.00 s', 'aria-label': 'Playhead',
    });
    await app.press('ArrowRight');
    await app.waitFor((h) => Math.abs(h.time() - 1.1) < 1e-9);
    await app.press('PageUp');
    await app.waitFor((h) => Math.abs(h.time() - 2.1) < 1e-9);
    expect((await sliderState(page))['aria-valuetext']).toBe('2.10 s');
    await app.press('ArrowLeft');
    await app.press('ArrowDown');
    await app.waitFor((h) => Math.abs(h.time() - 1.9) < 1e-9);
    await app.press('End');
    await app.waitFor((h) => h.time() === 5);
    expect((await sliderState(page))['aria-valuenow']).toBe('5');
    await app.press('PageDown');
    await app.waitFor((h) => h.time() === 4);
    await app.press('Home');
    await app.waitFor((h) => h.time() === 1);
    expect(await app.playing(), 'moving the slider never starts playback').toBe(false);
    await app.finish();
  });

  it('each key marker is a button named by its number and time; Enter selects the key and puts the playhead there', async () => {
    const app = await App.open(browser(), { locale: 'ja-JP' });
    const page = app.page;
    const marker = page.getByRole('button', { name: 'キー 3, 3.00 秒', exact: true });
    expect(await marker.count()).toBe(1);
    await tabTo(page, '.tl-key:nth-child(3)');
    await app.press('Enter');
    await app.waitFor((h) => h.selectedKey() === 2 && h.time() === 3);
    await app.press('Tab');
    await app.press('Space');
    await app.waitFor((h) => h.selectedKey() === 3 && h.time() === 4);
    expect(await app.playing(), 'Space on a key marker selects it, it does not play').toBe(false);
    expect(await page.getByRole('button', { name: 'キー 1, 1.00 秒', exact: true }).count()).toBe(1);
    await app.finish();
  });

  it('every focus stop shows a ring at least 2 px wide, the Settings panel included', async () => {
    const app = await App.open(browser());
    const page = app.page;
    const weak: string[] = [];
    let settings = 0;
    for (let i = 0; i < 70; i++) {
      await page.keyboard.press('Tab');
      const stop = await page.evaluate(() => {
        let e = document.activeElement as HTMLElement | null;
        if (!e || e === document.body) return null;
        // lil-gui's drop-down is a see-through <select> over its display, which is what shows the focus.
        if (getComputedStyle(e).opacity === '0') e = e.parentElement!.querySelector<HTMLElement>('.lil-display') ?? e;
        const s = getComputedStyle(e);
        const ring = s.outlineStyle !== 'none' ? parseFloat(s.outlineWidth) : 0;
        return { what: e.outerHTML.slice(0, 70), ring, lil: !!e.closest('.lil-gui') };
      });
      if (!stop) continue;
      if (stop.lil) settings++;
      if (stop.lil && settings === 3) await app.screenshot('a11y-focus-settings');
      if (stop.ring < 2) weak.push(`${stop.what} (${stop.ring} px)`);
    }
    expect(settings, 'Tab reaches the Settings panel').toBeGreaterThan(3);
    expect(weak, 'focus stops without a 2 px ring').toEqual([]);
    await app.finish();
  });

  it('the 3D view has a text alternative, messages are announced, the space button says what it is', async () => {
    const app = await App.open(browser());
    const page = app.page;
    const canvas = page.locator('canvas.stage-canvas');
    expect(await canvas.getAttribute('role')).toBe('img');
    expect(await canvas.getAttribute('aria-label')).toBe('3D view: the animated object and its 5 keys; position Hermite · Catmull-Rom, orientation Quaternion slerp');
    expect(await page.locator('.toast-list').getAttribute('aria-live')).toBe('polite');
    await expect.poll(() => app.toolButton('toggleSpace').textContent()).toBe('World space');
    await app.press('q');
    await expect.poll(() => app.toolButton('toggleSpace').textContent()).toBe('Local space');
    await app.press('s'); // snapping: an info message, in the live region
    expect(await page.locator('.toast-list .toast.info').count()).toBe(1);
    await app.finish();
  });

  it('the Embed dialog names its snippet for a screen reader', async () => {
    const app = await App.open(browser());
    await app.useTool('embed');
    const snippet = app.page.getByRole('textbox', { name: 'HTML to paste into the course page', exact: true });
    expect(await snippet.inputValue()).toMatch(/^<iframe /);
    await app.finish();
  });

  it('at t = 1 the playhead does not cross key 1’s number', async () => {
    const app = await App.open(browser());
    expect(await app.time()).toBe(1);
    await app.frame();
    const box = (await app.page.locator('.tl-key').first().locator('.tl-key-number').boundingBox())!;
    const image = decodePng(await app.page.screenshot({ clip: box }));
    let warm = 0;
    for (let i = 0; i < image.data.length; i += 4) {
      const [r, g, b] = image.data.subarray(i, i + 3);
      if (r > 200 && g > 130 && g < 200 && b < 110) warm++; // the playhead's orange
    }
    expect(warm, 'orange playhead pixels over the number').toBe(0);
    await app.finish();
  });

  it('with reduced motion an example opens still', async () => {
    const app = await App.open(browser());
    await app.page.locator('[data-preset="bspline-loop"] button').click();
    await app.waitFor((h) => h.document().track.keys.length > 0 && h.time() === h.document().track.keys[0].time);
    await app.frame();
    await app.frame();
    expect(await app.playing()).toBe(false);
    await app.finish();
  });
});

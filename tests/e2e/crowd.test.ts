// `?crowd=N`: thousands of instances posed by one WASM batch call a frame, with a frame-time readout.
import { describe, expect, it } from 'vitest';
import { useBrowser, openApp } from './browser';
import { changedFraction, decodePng } from './pixels';

const browser = useBrowser();

describe('the crowd page', () => {
  it('animates the asked number of instances and says what sampling costs', async () => {
    const { page, errors } = await openApp(browser(), '?crowd=3000');
    const readout = page.locator('.crowd-readout');
    await expect.poll(() => readout.textContent(), { timeout: 20_000 }).toMatch(/^3,000 instances · sampling \d+\.\d\d ms\/frame \((SIMD|scalar)\) · frame \d+\.\d ms$/);
    const whole = { x: 0, y: 0, width: 1280, height: 800 };
    const first = decodePng(await page.screenshot());
    // The instances move: the picture changes from one moment to the next.
    await expect.poll(async () => changedFraction(first, decodePng(await page.screenshot()), whole), { timeout: 20_000 }).toBeGreaterThan(0.01);
    expect(await page.locator('.toolbar, .menu').count()).toBe(0); // a showcase, not the editor
    expect(errors).toEqual([]);
    await page.close();
  });

  it('opens the editor with a message for a size it cannot take', async () => {
    const { page, errors } = await openApp(browser(), '?crowd=12abc');
    await expect.poll(() => page.locator('.toast-text').allTextContents(), { timeout: 10_000 }).toContainEqual(expect.stringContaining('?crowd= takes a whole number from 1 to 100000.'));
    expect(await page.evaluate(() => window.__keyframeStudio!.document().track.keys.length)).toBeGreaterThan(0);
    expect(errors).toEqual([]);
    await page.close();
  });
});

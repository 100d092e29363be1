// The crowd page says what it shows (a caption, and the canvas's text alternative) and leads back to the editor.
import { describe, expect, inject, it } from 'vitest';
import { openApp, useBrowser } from './browser';

const browser = useBrowser();

describe('the crowd page', () => {
  it('has a caption and a link back to the editor, which opens it', async () => {
    const { page, errors } = await openApp(browser(), '?crowd=500');
    const caption = page.getByRole('heading', { level: 1 });
    expect(await caption.textContent()).toBe('500 arrows, each on its own track, posed by one WASM batch call a frame');
    expect(await page.locator('canvas').getAttribute('aria-label')).toBe(await caption.textContent());
    const back = page.getByRole('link', { name: '← Back to the editor' });
    const box = (await back.boundingBox())!;
    expect(box.x >= 0 && box.y >= 0 && box.x + box.width <= 1280 && box.y + box.height <= 800, 'the link is on screen').toBe(true);
    await back.click();
    await page.waitForFunction(() => window.__keyframeStudio?.ready === true && document.querySelector('.toolbar') !== null, null, { timeout: 30_000 });
    const url = new URL(page.url());
    expect(url.origin + url.pathname, 'the editor, without the crowd query').toBe(inject('appUrl'));
    expect(url.search).toBe('');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

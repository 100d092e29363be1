// The built site from a sub-folder of a course web server, in a real browser: the editor and the player
// load their scripts, styles and .wasm from there, and the Embed button's snippet, pasted into a course
// page, shows the player of the current document.
import { describe, expect, inject, it } from 'vitest';
import { App } from './appDriver';
import { openPage, useBrowser } from './browser';
import { playerFrame, received, useCourseHost } from './embed-helpers';

const browser = useBrowser();
const hostUrl = useCourseHost();

describe('a sub-folder of a web server', () => {
  it('serves the editor with its .wasm from the sub-folder, and the Embed snippet works pasted into a page', async () => {
    const base = inject('subPathUrl');
    const requests: string[] = [];
    const app = await App.open(browser(), { base, initScript: '' });
    app.page.on('request', (r) => requests.push(r.url()));
    await app.page.reload();
    await app.page.waitForFunction(() => window.__keyframeStudio?.ready === true);
    const wasm = requests.filter((u) => u.endsWith('.wasm'));
    expect(wasm.length, 'the core was fetched').toBeGreaterThan(0);
    for (const url of requests.filter((u) => /\.(wasm|js|css)$/.test(u))) expect(url.startsWith(base), url).toBe(true);

    await app.press('1'); // linear, to see it arrive in the player
    await app.useTool('embed');
    const dialog = app.page.locator('dialog.embed-dialog');
    await dialog.waitFor({ state: 'visible' });
    const snippet = dialog.locator('textarea.kf-copy-field');
    expect(await snippet.inputValue()).toMatch(new RegExp(`^<iframe src="${base.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}\\?embed#d=[\\w-]+" width="640" height="360" title="Keyframe animation \\(Keyframe Studio\\)" style="border:0;width:100%;max-width:640px;height:auto;aspect-ratio:16/9" loading="lazy" allowfullscreen></iframe>$`));
    const [width, height] = await dialog.locator('input.kf-size').all();
    await width.fill('480');
    await height.fill('270');
    await dialog.getByLabel('Let viewers switch the interpolation methods').check();
    const html = await snippet.inputValue();
    expect(html).toContain('?embed=menu#d=');
    expect(html).toContain('width="480" height="270"');
    await app.screenshot('embed-3-embed-dialog');
    await app.press('Escape');
    await app.finish();

    // Pasted into a course page (another site), the snippet plays the document from the sub-folder.
    const { page, errors } = await openPage(browser(), { width: 800, height: 500, reducedMotion: 'reduce' });
    await page.goto(`${hostUrl()}?html=${encodeURIComponent(html)}`);
    const frame = await playerFrame(page);
    expect(frame.url().startsWith(`${base}?embed=menu#d=`)).toBe(true);
    await expect.poll(async () => (await received(page))[0]?.data).toMatchObject({ event: 'ready', position: 'linear' });
    expect(await frame.locator('.embed-method').count()).toBe(2);
    const box = (await (await page.$('iframe'))!.boundingBox())!;
    expect([box.width, box.height]).toEqual([480, 270]);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

// Offline after one visit, on a course site: the app in a sub-folder, its worker's scope that folder, the
// site's other pages its own (online and offline); with the network cut, the editor reloads and draws, a
// shared link opens, the teaching views come, and the embedded player plays.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { manyKeysDocument } from '../support/manyKeysDocument';
import { encodeToHash } from '../../web/state/persistence/DocumentCodec';
import { readHook, useBrowser } from './browser';
import { APP_PATH, INSIDE_PATH, INSIDE_TITLE, SIBLING_PATH, SIBLING_TITLE, openReady, startCourseSite, waitControlled, waitReady, workerContext, type CourseSite } from './offline-helpers';

const browser = useBrowser();
let site: CourseSite;
beforeAll(async () => {
  site = await startCourseSite();
});
afterAll(async () => {
  await site.stop();
});

describe('the offline worker on a course site', () => {
  it('takes the app\'s folder as its scope and leaves the site\'s other pages to the site', async () => {
    const { context, errors } = await workerContext(browser());
    const app = await openReady(context, `${site.url}${APP_PATH}`);
    expect(await waitControlled(app)).toBe(`${site.url}${APP_PATH}`);
    expect(await app.evaluate(() => navigator.serviceWorker.controller?.scriptURL)).toBe(`${site.url}${APP_PATH}sw.js`);

    // A page beside the app: out of the worker's reach, the site's own.
    const sibling = await context.newPage();
    await sibling.goto(`${site.url}${SIBLING_PATH}`);
    expect(await sibling.locator('h1').textContent()).toBe(SIBLING_TITLE);
    expect(await sibling.evaluate(() => navigator.serviceWorker.controller)).toBeNull();
    // A page inside the app's folder that is not the app: the worker lets the site answer it.
    const inside = await context.newPage();
    await inside.goto(`${site.url}${INSIDE_PATH}`);
    expect(await inside.locator('h1').textContent()).toBe(INSIDE_TITLE);
    expect(await inside.locator('#app').count()).toBe(0);
    expect(errors).toEqual([]);
    const missing = await inside.goto(`${site.url}${APP_PATH}no-such-page.html`);
    expect(missing?.status(), 'a missing page is the site\'s 404, not the app').toBe(404);
    await context.close();
  }, 120_000);

  it('with the network cut after one visit: the editor reloads and draws, a link opens, the teaching views and the player work', async () => {
    const { context, errors } = await workerContext(browser());
    const app = await openReady(context, `${site.url}${APP_PATH}`);
    await waitControlled(app);
    await site.stop();
    await context.setOffline(true);
    const failed: string[] = [];
    context.on('requestfailed', (r) => failed.push(r.url()));

    await app.reload();
    await waitReady(app);
    expect(await readHook(app, (h) => h.document().track.keys.length)).toBe(5);
    await app.screenshot({ path: '/tmp/offline-editor.png' });
    await app.keyboard.press('c'); // the teaching views' chunk, from the cache
    await app.waitForFunction(() => window.__keyframeStudio!.teaching()?.fields.compare === true, null, { timeout: 30_000 });

    const link = encodeToHash(manyKeysDocument(7));
    const shared = await openReady(context, `${site.url}${APP_PATH}${link}`);
    expect(await readHook(shared, (h) => h.document().track.keys.length)).toBe(7);

    const player = await openReady(context, `${site.url}${APP_PATH}?embed${link}`);
    expect(await readHook(player, (h) => h.document().track.keys.length)).toBe(7);
    await player.locator('.embed-play, button').first().waitFor({ state: 'visible' });
    await player.screenshot({ path: '/tmp/offline-player.png' });

    // Offline, the site's other pages are not the app either: the browser says it is offline.
    const sibling = await context.newPage();
    await expect(sibling.goto(`${site.url}${SIBLING_PATH}`)).rejects.toThrow(/ERR_INTERNET_DISCONNECTED/);
    expect(failed.filter((u) => !u.endsWith(SIBLING_PATH)), 'every file of the app came from the cache').toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  }, 120_000);
});

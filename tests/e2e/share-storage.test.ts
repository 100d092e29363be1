// Storage that refuses (full, or blocked as in some private modes) brings one message and never a
// crash: editing, undo and sharing go on, and a reload still has the work, through the address bar.
import { describe, expect, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { toastText, waitForAddress } from './share-helpers';

const browser = useBrowser();

/** localStorage refuses every write, as a full one does (sessionStorage still works). */
const FULL_STORAGE = `(() => {
  const setItem = Storage.prototype.setItem;
  Storage.prototype.setItem = function (key, value) {
    if (this === window.localStorage) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    return setItem.call(this, key, value);
  };
})();`;

/** Reading localStorage itself throws, as where site data is blocked. */
const BLOCKED_STORAGE = `Object.defineProperty(window, 'localStorage', { get() { throw new DOMException('The operation is insecure.', 'SecurityError'); } });`;

const FULL = 'The browser storage is full: your latest changes are not autosaved. Save them to a file (Ctrl+S).';
const BLOCKED = 'This browser does not let Keyframe Studio autosave (private mode or blocked site data). Save your work to a file (Ctrl+S).';

describe('storage that refuses', () => {
  it('full: one message at the first edit, editing goes on, and a reload keeps the work from the address', async () => {
    const app = await App.open(browser(), { initScript: FULL_STORAGE });
    expect(await app.page.locator('.toast').count()).toBe(0);
    await app.press('3');
    expect(await toastText(app, 'error', 'storage is full')).toBe(FULL);
    await app.clickGround(2, 2); // clear of the error, which stays above the timeline until it is closed
    await app.waitFor((h) => h.document().track.keys.length === 6);
    await app.press('Control+z');
    await app.waitFor((h) => h.document().track.keys.length === 5);
    await app.press('Control+y');
    await waitForAddress(app);
    await app.page.waitForTimeout(600); // past the autosave's delay: a second refusal brings no second message
    expect(await app.page.locator('.toast.error').count(), 'told once').toBe(1);
    const doc = await app.document();

    await app.page.reload();
    await app.page.waitForFunction(() => window.__keyframeStudio?.ready === true);
    expect(await app.document(), 'the work, from the address bar').toEqual(doc);
    expect(await app.page.locator('.toast.info').count(), 'not announced as a shared document').toBe(0);
    await app.finish();
  });

  it('damaged: says so, keeps the damaged text aside, and opens the other copy', async () => {
    const setup = `localStorage.setItem('keyframe-studio:mine', '{"v":1,"track":{"keys":[');`;
    const app = await App.open(browser(), { initScript: setup });
    expect(await toastText(app, 'error', 'could not be read'))
      .toBe('Your autosaved work could not be read: it is not JSON text. Its data was kept under “keyframe-studio:mine:damaged”.');
    expect(await app.page.evaluate(() => localStorage.getItem('keyframe-studio:mine:damaged'))).toBe('{"v":1,"track":{"keys":[');
    expect((await app.document()).track.keys, 'the default scene').toHaveLength(5);
    await app.finish();
  });

  it('blocked: one message at the start, and the editor works', async () => {
    const app = await App.open(browser(), { initScript: BLOCKED_STORAGE });
    expect(await toastText(app, 'error', 'autosave')).toBe(BLOCKED);
    await app.press('2');
    await app.press('4');
    await app.clickGround(2, 2); // clear of the error, which stays above the timeline until it is closed
    await app.waitFor((h) => h.document().track.keys.length === 6);
    await app.page.waitForTimeout(600);
    expect(await app.page.locator('.toast.error').count(), 'told once').toBe(1);
    expect((await waitForAddress(app)).track.keys).toHaveLength(6);
    await app.screenshot('share-6-storage-blocked');
    await app.finish();
  });
});

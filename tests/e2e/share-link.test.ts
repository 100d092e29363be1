// Share by URL and never lose work, in a real browser: edits made with clicks and keys survive a
// reload; the address bar always holds the current document, and opened anywhere else it gives the
// same poses, view and camera; the Share button copies the link; a link never overwrites the user's work.
import { describe, expect, inject, it } from 'vitest';
import type { SavedDocument } from '../../web/state/persistence/savedDocument';
import { App } from './appDriver';
import { useBrowser } from './browser';
import {
  addressDocument, closeToasts, dragGizmo, linkTo, posesAt, reopen, SAMPLE_TIMES, settleCamera, sharedDocument,
  sameCamera, storedDocument, toastText, waitForAddress,
} from './share-helpers';

const browser = useBrowser();

/** Edits of several kinds made as a person makes them: a click on the floor, a gizmo drag, keys, a new camera. */
async function makeWork(app: App): Promise<void> {
  await app.clickGround(-2, 4);
  await app.waitFor((h) => h.document().track.keys.length === 6);
  await dragGizmo(app, 5, 'X', 90);
  await app.press('3'); // Bézier
  await app.press('8'); // Euler angles
  await app.press('t'); // hide the trajectory
  await app.press('Escape');
  const camera = await app.read((h) => h.camera());
  await app.press('f'); // frame all keys: the camera moves (at once, without gliding)
  await app.waitFor((h, c) => JSON.stringify(h.camera()) !== JSON.stringify(c), camera);
  await settleCamera(app);
}

/** Expects the camera of `a` and `b` to be the same (the orbit controls recompute it, to within rounding). */
function expectSameCamera(a: SavedDocument['camera'], b: SavedDocument['camera']): void {
  expect(a).toBeDefined();
  expect(sameCamera(a, b), `${JSON.stringify(a)} / ${JSON.stringify(b)}`).toBe(true);
}

describe('share by URL', () => {
  it('keeps edits made with clicks and keys across a reload right after them (document and camera)', async () => {
    const app = await App.open(browser());
    await makeWork(app);
    const doc = await app.document();
    const saved = await app.read((h) => h.savedDocument());
    expect(doc.track.keys).toHaveLength(6);
    expect([doc.track.position, doc.track.orientation, doc.view.showTrajectory]).toEqual(['bezier', 'euler', false]);

    await app.page.reload(); // at once: the autosave and the address are written as the page goes
    await app.page.waitForFunction(() => window.__keyframeStudio?.ready === true);
    expect(await app.document(), 'the document after the reload').toEqual(doc);
    expectSameCamera((await app.read((h) => h.savedDocument())).camera, saved.camera);
    expect(await app.page.locator('.toast').count(), 'a reload is no news').toBe(0);
    expect(await app.page.locator('.slot-banner').isVisible()).toBe(false);
    await app.finish();
  });

  it('keeps a move of the view alone across a reload right after it (the address follows it a moment later)', async () => {
    const app = await App.open(browser());
    await makeWork(app);
    await waitForAddress(app);
    // Zoomed in (the view glides, then rests), then framed again at once and reloaded before the address follows.
    await app.page.mouse.move(640, 400);
    for (let i = 0; i < 4; i++) await app.page.mouse.wheel(0, -300);
    await settleCamera(app);
    await waitForAddress(app);
    const zoomed = await app.read((h) => h.camera());
    await app.press('f');
    await app.waitFor((h, c) => JSON.stringify(h.camera()) !== JSON.stringify(c), zoomed);
    const saved = await app.read((h) => h.savedDocument());
    await app.page.reload();
    await app.page.waitForFunction(() => window.__keyframeStudio?.ready === true);
    expectSameCamera((await app.read((h) => h.savedDocument())).camera, saved.camera);
    await app.finish();
  });

  it('the address bar follows edits; opened in another browser it gives the same poses at the same times', async () => {
    const app = await App.open(browser());
    await makeWork(app);
    const address = await waitForAddress(app);
    const url = await app.page.evaluate(() => location.href);
    const doc = await app.document();
    const poses = await posesAt(app, SAMPLE_TIMES);

    const other = await App.open(browser(), { suffix: new URL(url).hash }); // a fresh browser profile: nothing autosaved
    expect(await other.document(), 'the document').toEqual(doc);
    expect(await posesAt(other, SAMPLE_TIMES), 'the core\'s poses at the same times').toEqual(poses);
    const received = await other.read((h) => h.savedDocument());
    expectSameCamera(received.camera, address.camera);
    expect(received.model).toEqual({ kind: 'builtin', name: 'airplane' });
    // The shown object is the core's pose at the same time in both.
    await app.press('Home');
    await other.press('Home');
    for (const page of [app, other]) for (let i = 0; i < 3; i++) await page.press('ArrowRight');
    expect(await other.read((h) => h.animatedMatrix())).toEqual(await app.read((h) => h.animatedMatrix()));
    expect(await toastText(other, 'info', 'Opened a shared document.')).toBe('Opened a shared document.');
    await other.finish();
    await app.finish();
  });

  it('the Share button copies the link to the clipboard and shows it', async () => {
    const app = await App.open(browser());
    await app.page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
    await app.press('4'); // B-spline
    await app.toolButton('share').click();
    const dialog = app.page.locator('dialog.share-dialog');
    await dialog.waitFor({ state: 'visible' });
    const field = dialog.locator('.kf-copy-field');
    await expect.poll(() => dialog.locator('.kf-copy-status').textContent()).toBe('Copied to the clipboard.');
    const link = await field.inputValue();
    expect(await app.page.evaluate(() => navigator.clipboard.readText())).toBe(link);
    expect(link).toBe(await app.page.evaluate(() => location.href));
    expect(decodeURIComponent(link)).toContain('#d=');
    const opened = await App.open(browser(), { suffix: new URL(link).hash });
    expect((await opened.document()).track.position).toBe('bspline');
    await opened.finish();
    expect(await dialog.locator('.kf-dialog-notes').textContent()).toMatch(/Link length: \d+ characters/);
    await app.screenshot('share-0-dialog');
    // Keys typed in the dialog stay there: Delete, Space and Ctrl+Z do nothing to the document.
    const before = await app.document();
    await app.press('Delete');
    await app.press('Control+z');
    await app.press('Escape');
    await dialog.waitFor({ state: 'hidden' });
    expect(await app.document()).toEqual(before);
    await app.finish();
  });

  it('while the share or the embed dialog is open, the editor\'s keys do nothing, even with the focus tabbed out of it', async () => {
    const app = await App.open(browser());
    const before = await app.document();
    for (const tool of ['share', 'embed']) {
      await app.toolButton(tool).click();
      const dialog = app.page.locator(`dialog.${tool}-dialog`);
      await dialog.waitFor({ state: 'visible' });
      // Tab past the dialog's last control: the focus leaves it for the page (the browser's own stop).
      for (let i = 0; i < 10 && !(await app.page.evaluate(() => document.activeElement === document.body)); i++) await app.press('Tab');
      expect(await app.page.evaluate(() => document.activeElement === document.body), 'the focus is on the page').toBe(true);
      await app.press('1'); // linear
      await app.press('t'); // hide the trajectory
      await app.press('Delete');
      expect(await dialog.isVisible(), `the ${tool} dialog stays open`).toBe(true);
      expect(await app.document(), `nothing changed under the ${tool} dialog`).toEqual(before);
      await dialog.locator('.kf-dialog-close').click();
      await dialog.waitFor({ state: 'hidden' });
    }
    await app.press('1'); // the keys work again once it is closed
    await app.waitFor((h) => h.document().track.position === 'linear');
    await app.finish();
  });

  it('where the clipboard cannot be written, the link is selected to copy with Ctrl+C', async () => {
    const app = await App.open(browser(), {
      initScript: `Object.defineProperty(navigator, 'clipboard', { value: { writeText: () => Promise.reject(new DOMException('denied', 'NotAllowedError')) } });`,
    });
    await app.toolButton('share').click();
    const dialog = app.page.locator('dialog.share-dialog');
    await expect.poll(() => dialog.locator('.kf-copy-status').textContent()).toBe('Selected: press Ctrl+C (⌘C on a Mac) to copy.');
    const selection = await app.page.evaluate(() => {
      const field = document.activeElement as HTMLInputElement;
      return { readOnly: field.readOnly, selected: field.value.slice(field.selectionStart!, field.selectionEnd!), value: field.value };
    });
    expect(selection.readOnly).toBe(true);
    expect(selection.selected, 'the whole link is selected').toBe(selection.value);
    expect(selection.value).toBe(await app.page.evaluate(() => location.href));
    await app.screenshot('share-1-dialog-fallback');
    await app.finish();
  });

  it('a link opened over the user\'s work keeps that work apart: "Back to my work" returns to it', async () => {
    const app = await App.open(browser());
    await app.press('1'); // linear: the user's own work
    await app.press('l'); // labels off
    const mine = await app.document();
    await expect.poll(() => storedDocument(app, 'mine').then((d) => d?.track.position)).toBe('linear');

    const shared = sharedDocument();
    await reopen(app, linkTo(inject('appUrl'), shared));
    expect((await app.document()).track.position, 'the shared document is shown').toBe('bspline');
    expect(await toastText(app, 'info', 'Opened a shared document')).toBe('Opened a shared document. Your own work was not overwritten: “Back to my work” returns to it.');
    const banner = app.page.locator('.slot-banner');
    expect(await banner.isVisible()).toBe(true);
    expect((await storedDocument(app, 'mine'))?.track.position, 'the own work is still stored').toBe('linear');
    await app.screenshot('share-2-opened-link-banner');

    // Edits to the shared document go to its own slot, not over the user's work.
    await app.press('2');
    await expect.poll(() => storedDocument(app, 'link').then((d) => d?.track.position)).toBe('hermite');
    expect((await storedDocument(app, 'mine'))?.track.position).toBe('linear');

    await closeToasts(app);
    await banner.locator('button').click();
    expect(await app.document(), 'back to the own work').toEqual(mine);
    expect(await banner.isVisible()).toBe(false);
    await toastText(app, 'info', 'Back to your own work.');
    expect(await app.toolButton('undo').isDisabled(), 'the shared document\'s steps are not undone into the own work').toBe(true);
    const address = await waitForAddress(app);
    expect(address.track.position).toBe('linear');

    // A reload stays with the own work; the shared copy (with its edit) waits in its slot.
    await app.page.reload();
    await app.page.waitForFunction(() => window.__keyframeStudio?.ready === true);
    expect(await app.document()).toEqual(mine);
    expect((await storedDocument(app, 'link'))?.track.position).toBe('hermite');
    await app.finish();
  });

  it('a link pasted into the address of the open page opens like one loaded (hashchange)', async () => {
    const app = await App.open(browser());
    await app.press('5');
    await expect.poll(() => storedDocument(app, 'mine').then((d) => d?.track.position)).toBe('bspline-interpolating');
    const shared = sharedDocument({ track: { ...sharedDocument().track, orientation: 'none' } });
    await app.page.evaluate((hash) => (location.hash = hash), new URL(linkTo(inject('appUrl'), shared)).hash);
    await app.waitFor((h) => h.document().track.orientation === 'none');
    await settleCamera(app);
    expect(await app.page.locator('.slot-banner').isVisible()).toBe(true);
    expect((await app.read((h) => h.camera()))!.target).toEqual(shared.camera!.target);
    expect((await storedDocument(app, 'mine'))?.track.position).toBe('bspline-interpolating');
    expect((await addressDocument(app))?.track.orientation).toBe('none');
    await app.finish();
  });
});

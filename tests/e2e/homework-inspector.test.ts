// The UpdateModelMat inspector in a real browser: U opens it beside the keys; at a playhead put there by a click on
// the timeline its seg_no, s, p, q and mat[16] are the core's pose; Bézier shows bezier_seg_no; Copy puts the mat
// on the clipboard as C; the CSV of reference samples downloads, and a bad step Δ is refused with a message.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';

const browser = useBrowser();

/** Opens the inspector with its key and waits for its code and first drawing. */
async function openInspector(app: App): Promise<void> {
  await app.press('u');
  await app.waitFor((h) => !h.homeworkLoading() && h.inspector()?.visible === true);
  await app.frame();
}

/** Clicks the timeline at `time` and waits until the inspector shows that time. */
async function clickTime(app: App, time: number): Promise<number> {
  await app.click(await app.timelinePoint(time));
  await app.frame();
  const shown = await app.time();
  await app.waitFor((h, t) => h.inspector()?.time === t, shown);
  return shown;
}

const panel = (app: App) => app.page.locator('.inspector-panel');

describe('the UpdateModelMat inspector', () => {
  it('U opens it; at the playhead seg_no, s, p, q and mat[16] are the core\'s pose, in the code\'s names', async () => {
    const app = await App.open(browser());
    expect(await app.read((h) => h.inspector())).toBeNull();
    await openInspector(app);
    const time = await clickTime(app, 2.4);
    expect(time).toBeGreaterThan(2.2);
    expect(time).toBeLessThan(2.6);
    const shown = (await app.read((h) => h.inspector()))!;
    const core = await app.read((h, t) => h.sampleCore(t), time);
    expect(shown.segNo).toBe(1);
    expect(shown.s).toBeCloseTo(time - 2, 9);
    for (let k = 0; k < 16; k++) expect(Math.abs(shown.mat[k] - core[k])).toBeLessThan(1e-9);
    expect(shown.p).toEqual(core.slice(12, 15).map((v) => expect.closeTo(v, 9)));
    expect(Math.hypot(...shown.q)).toBeCloseTo(1, 9);
    const text = (await panel(app).textContent())!;
    expect(text).toContain('seg_no = 1');
    expect(text).toContain('keyframes[1].pos');
    expect(text).toContain('q0 · q1');
    expect(text).toContain('w0 = sin((1 − s)θ) / sin θ');
    // The grid shows the array: mat[12] is x of the translation.
    expect(await panel(app).locator('.insp-mat-cell[data-index="12"]').textContent()).toBe(core[12].toFixed(4));

    await app.press('3'); // Bézier: keys 0–3 are one group
    await app.waitFor((h) => h.inspector()?.bezierSegNo === 0);
    const bezier = (await app.read((h) => h.inspector()))!;
    expect(bezier.pointIndex).toEqual([0, 1, 2, 3]);
    expect(bezier.bezierS).toBeCloseTo((time - 1) / 3, 9);
    const bezierCore = await app.read((h, t) => h.sampleCore(t), time);
    for (let k = 0; k < 16; k++) expect(Math.abs(bezier.mat[k] - bezierCore[k])).toBeLessThan(1e-9);
    expect(await panel(app).textContent()).toContain('bezier_seg_no = floor(seg_no / 3) = 0');

    // It follows the playhead while playing.
    await app.press('Space');
    await app.waitFor((h, t) => Math.abs(h.inspector()!.time - t) > 0.2, time);
    await app.press('Space');
    await app.frame();
    const playing = (await app.read((h) => h.inspector()))!;
    const now = await app.time();
    expect(playing.time).toBe(now);
    const nowCore = await app.read((h, t) => h.sampleCore(t), now);
    for (let k = 0; k < 16; k++) expect(Math.abs(playing.mat[k] - nowCore[k])).toBeLessThan(1e-9);

    await app.screenshot('homework-inspector-1280');
    await app.press('u');
    await expect.poll(() => panel(app).isVisible()).toBe(false);
    await app.finish();
  });

  it('stands beside the keys, not over them (1280 × 800)', async () => {
    const app = await App.open(browser());
    await openInspector(app);
    const box = (await panel(app).boundingBox())!;
    expect(box.width).toBeGreaterThan(300);
    const keys = await app.keys();
    for (let i = 0; i < keys.length; i++) {
      const p = await app.keyOnScreen(i);
      const inside = p.x >= box.x && p.x <= box.x + box.width && p.y >= box.y && p.y <= box.y + box.height;
      expect(inside, `key ${i + 1} at ${p.x}, ${p.y} under the inspector`).toBe(false);
    }
    await app.finish();
  });

  it('Copy puts float mat[16] = { … } on the clipboard, the numbers of the pose', async () => {
    const app = await App.open(browser());
    await app.page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
    await openInspector(app);
    const time = await clickTime(app, 3.3);
    await panel(app).locator('.kf-copy-button').click();
    await expect.poll(() => panel(app).locator('.kf-copy-status').textContent()).toBe('Copied to the clipboard.');
    const copied = await app.page.evaluate(() => navigator.clipboard.readText());
    expect(copied).toBe((await app.read((h) => h.inspector()))!.copyText);
    expect(copied).toMatch(/^float mat\[16\] = \{ .* \};$/);
    const numbers = copied.slice(copied.indexOf('{') + 1, copied.lastIndexOf('}')).split(',').map((s) => Number(s.trim().replace(/f$/, '')));
    const core = await app.read((h, t) => h.sampleCore(t), time);
    expect(numbers).toHaveLength(16);
    for (let k = 0; k < 16; k++) expect(Math.abs(numbers[k] - core[k])).toBeLessThan(1e-6 * Math.max(1, Math.abs(core[k])));
    await app.finish();
  });

  it('saves the reference samples as CSV every Δ, and refuses a Δ that is not a positive number', async () => {
    const app = await App.open(browser());
    await openInspector(app);
    const [file] = await Promise.all([app.page.waitForEvent('download', { timeout: 10_000 }), panel(app).locator('.insp-csv').click()]);
    expect(file.suggestedFilename()).toBe('reference-samples.csv');
    const rows = readFileSync((await file.path())!, 'utf8').trimEnd().split('\n');
    expect(rows[0]).toBe(`t,${Array.from({ length: 16 }, (_, k) => `m${k}`).join(',')},px,py,pz,qx,qy,qz,qw`);
    expect(rows).toHaveLength(1 + 41); // t = 1.0, 1.1, …, 5.0
    const row = rows[11].split(',').map(Number);
    expect(row[0]).toBe(2);
    const core = await app.read((h) => h.sampleCore(2));
    for (let k = 0; k < 16; k++) expect(Math.abs(row[1 + k] - core[k])).toBeLessThan(1e-6);

    const step = panel(app).locator('.insp-step-input');
    await step.fill('0');
    await panel(app).locator('.insp-csv').click();
    await app.expectToast('error', 'The step Δ must be a positive number (“0”).');
    await app.finish();
  });

  it('fits a phone screen (390 × 844)', async () => {
    const app = await App.open(browser(), { width: 390, height: 844 });
    await openInspector(app);
    const box = (await panel(app).boundingBox())!;
    expect(box.x).toBeGreaterThanOrEqual(0);
    expect(box.x + box.width).toBeLessThanOrEqual(390);
    await app.screenshot('homework-inspector-390');
    await app.finish();
  });
});

// The check of a program's output in a real browser: Y opens the panel; an output picked in its chooser or dropped
// anywhere (a .txt goes to the check, not to the model loader) is read, diagnosed against the current methods and
// shown (figures, the diagnosis in words, the error plots, the student's path and ghost); an edit diagnoses it
// again; a malformed file is refused with its line number and changes nothing.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { JSHandle, Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';

const browser = useBrowser();

/** What a student's program writes for the current document: `t m0 … m15` every 0.1 s, as floats (%.9g); `layout` 'transposed' writes the matrix row by row. */
function makeOutput(app: App, layout: 'right' | 'transposed'): Promise<string> {
  return app.read((h, transposed) => {
    const keys = h.document().track.keys;
    const start = keys[0].time;
    const end = keys[keys.length - 1].time;
    const lines = ['# t m0 ... m15 from UpdateModelMat'];
    for (let k = 0; start + k * 0.1 <= end + 1e-9; k++) {
      const t = start + k * 0.1;
      const m = h.sampleCore(t);
      const written = transposed ? m.map((_, i) => m[4 * (i % 4) + Math.floor(i / 4)]) : m;
      lines.push([t, ...written].map((x) => Number(Math.fround(x).toPrecision(9))).join(' '));
    }
    return `${lines.join('\n')}\n`;
  }, layout === 'transposed');
}

const panel = (app: App) => app.page.locator('.homework-panel');

/** Waits for a report with `lines` lines (or another change of the report, when `lines` is absent). */
async function report(app: App, lines?: number) {
  await app.waitFor((h, n) => !h.homeworkLoading() && h.homework() !== null && (n === null || h.homework()!.lines === n), lines ?? null);
  await app.frame();
  return (await app.read((h) => h.homework()))!;
}

/** A DataTransfer holding one file, made in the page. */
function dataTransfer(page: Page, name: string, text: string): Promise<JSHandle<DataTransfer>> {
  return page.evaluateHandle(([fileName, content]) => {
    const data = new DataTransfer();
    data.items.add(new File([content], fileName, { type: 'text/plain' }));
    return data;
  }, [name, text] as const);
}

/** Drops a file on the 3D view: dragenter, dragover and drop with a DataTransfer made in the page. */
async function drop(app: App, name: string, text: string): Promise<void> {
  const data = await dataTransfer(app.page, name, text);
  for (const type of ['dragenter', 'dragover', 'drop']) await app.page.dispatchEvent('#viewport canvas', type, { dataTransfer: data });
}

describe('checking a program\'s output', () => {
  it('Y opens the panel; a right output picked in its chooser is a match, drawn beside the reference', async () => {
    const app = await App.open(browser());
    expect(await app.read((h) => h.homework())).toBeNull();
    await app.press('y');
    await app.waitFor(() => document.querySelector('.homework-panel:not([hidden])') !== null);
    const text = await makeOutput(app, 'right');
    const [chooser] = await Promise.all([app.page.waitForEvent('filechooser', { timeout: 10_000 }), panel(app).locator('.homework-open').click()]);
    await chooser.setFiles({ name: 'output.txt', mimeType: 'text/plain', buffer: Buffer.from(text) });
    const r = await report(app, 41);
    expect(r.diagnosis[0]).toBe('match');
    expect(r.firstDeviationTime).toBeNull();
    expect(r.maxPositionError).toBeLessThan(1e-4);
    expect(r.maxAngleErrorDeg).toBeLessThan(0.01);
    expect(r.wrongSegments).toEqual([]);
    expect(r.student.visible).toBe(true);
    expect(r.student.pathPoints).toBe(41);
    // The ghost stands where the output puts the object at the playhead (t = 1, the first line).
    const core = await app.read((h) => h.sampleCore(h.time()));
    for (const k of [12, 13, 14]) expect(r.student.ghostMatrix[k]).toBeCloseTo(core[k], 4);
    const words = (await panel(app).textContent())!;
    expect(words).toContain('output.txt (41 lines)');
    expect(words).toContain('Lines read');
    expect(await panel(app).locator('.hw-explanation').first().getAttribute('data-codes')).toBe('match');
    expect(await panel(app).locator('.motion-plot canvas').count()).toBe(2);
    await app.screenshot('homework-output-match-1280');
    await app.finish();
  });

  it('a .txt dropped on the view goes to the check (not the model loader); a transposed matrix is named as such', async () => {
    const app = await App.open(browser());
    const text = await makeOutput(app, 'transposed');
    await drop(app, 'student.txt', text);
    const r = await report(app, 41);
    expect(r.diagnosis[0]).toBe('matrix-transposed');
    expect(r.firstDeviationTime).not.toBeNull();
    expect(r.maxPositionError).toBeGreaterThan(1e-3);
    expect(await panel(app).isVisible()).toBe(true);
    expect(await panel(app).locator('.hw-explanation').first().getAttribute('data-codes')).toBe('matrix-transposed');
    expect(await app.page.locator('.toast.error').count()).toBe(0);
    await app.finish();
  });

  it('a real drop (the browser\'s own drag and drop of a file from disk) opens the output too', async () => {
    const app = await App.open(browser());
    const path = join(mkdtempSync(join(tmpdir(), 'kf-output-')), 'output.txt');
    writeFileSync(path, await makeOutput(app, 'right'));
    const cdp = await app.page.context().newCDPSession(app.page);
    const data = { items: [], files: [path], dragOperationsMask: 1 };
    for (const type of ['dragEnter', 'dragOver', 'drop'] as const) await cdp.send('Input.dispatchDragEvent', { type, x: 500, y: 400, data });
    const r = await report(app, 41);
    expect(r.diagnosis[0]).toBe('match');
    expect((await panel(app).textContent())!).toContain('output.txt (41 lines)');
    await app.finish();
  });

  it('diagnoses again after an edit, and again after undo', async () => {
    const app = await App.open(browser());
    await drop(app, 'output.csv', (await makeOutput(app, 'right')).replaceAll(' ', ','));
    expect((await report(app, 41)).diagnosis[0]).toBe('match');
    await app.press('1'); // linear position: the output (Hermite) no longer matches
    await app.waitFor((h) => h.homework()!.diagnosis[0] !== 'match');
    const edited = (await app.read((h) => h.homework()))!;
    expect(edited.firstDeviationTime).not.toBeNull();
    expect(edited.wrongSegments.length).toBeGreaterThan(0);
    await app.press('Control+z');
    await app.waitFor((h) => h.homework()!.diagnosis[0] === 'match');
    await app.finish();
  });

  it('a malformed file is refused with its line number, and nothing changes', async () => {
    const app = await App.open(browser());
    const right = await makeOutput(app, 'right');
    await drop(app, 'output.txt', right);
    const before = await report(app, 41);
    const documentBefore = await app.document();
    const lines = right.split('\n');
    lines[3] = lines[3].split(' ').slice(0, 16).join(' '); // line 4 of the file: 16 numbers
    await drop(app, 'broken.txt', lines.join('\n'));
    await app.page.locator('.toast.error').first().waitFor({ state: 'visible', timeout: 10_000 });
    const message = (await app.page.locator('.toast.error').first().textContent())!;
    expect(message).toContain('broken.txt');
    expect(message).toMatch(/\b4\b/);
    expect(await app.read((h) => h.homework())).toEqual(before);
    expect(await app.document()).toEqual(documentBefore);
    expect((await panel(app).textContent())!).toContain('output.txt (41 lines)');
    app.errors.length = 0; // the refused file is reported as a message, not a console error
    await app.finish();
  });

  it('speaks Japanese on a Japanese browser: the panel, the figures and the diagnosis', async () => {
    const app = await App.open(browser(), { locale: 'ja-JP' });
    await drop(app, 'student.txt', await makeOutput(app, 'transposed'));
    await report(app, 41);
    expect(await panel(app).locator('.teach-panel-title').textContent()).toBe('レポートの確認');
    const words = (await panel(app).textContent())!;
    expect(words).toContain('読み込んだ行数');
    expect(await panel(app).locator('.hw-explanation-text').first().textContent()).toMatch(/[\u3040-\u30ff]/);
    await app.screenshot('homework-output-ja-1280');
    await app.finish();
  });

  it('fits a phone screen (390 × 844)', async () => {
    const app = await App.open(browser(), { width: 390, height: 844 });
    await drop(app, 'output.txt', await makeOutput(app, 'right'));
    await report(app, 41);
    const box = (await panel(app).boundingBox())!;
    expect(box.x).toBeGreaterThanOrEqual(0);
    expect(box.x + box.width).toBeLessThanOrEqual(390);
    await app.screenshot('homework-output-390');
    await app.finish();
  });
});

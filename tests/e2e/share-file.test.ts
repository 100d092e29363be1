// Save to and open from a .json file in a real browser: the download holds the document, opening it
// (file picker or a drop on the window) gives the same document back as one undoable step, and a bad
// file shows a message and keeps the scene.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { serializeDocument } from '../../web/state/persistence/DocumentCodec';
import { CURRENT_VERSION } from '../../web/state/persistence/savedDocument';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { closeToasts, sameCamera, sharedDocument, toastText } from './share-helpers';

const browser = useBrowser();

/** Clicks a toolbar button (or presses keys) and returns the file the browser downloads. */
async function download(app: App, trigger: () => Promise<void>): Promise<{ name: string; text: string }> {
  const [file] = await Promise.all([app.page.waitForEvent('download', { timeout: 10_000 }), trigger()]);
  return { name: file.suggestedFilename(), text: readFileSync((await file.path())!, 'utf8') };
}

/** Clicks the toolbar's Open button and picks a file with `text` in the chooser. */
async function openWithButton(app: App, name: string, text: string): Promise<void> {
  const [chooser] = await Promise.all([app.page.waitForEvent('filechooser', { timeout: 5000 }), app.toolButton('open').click()]);
  await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
}

/** Drops a file with `text` on the 3D view, with the events a browser sends. */
async function dropFile(app: App, name: string, text: string): Promise<void> {
  await app.page.evaluate(([fileName, content]) => {
    const data = new DataTransfer();
    data.items.add(new File([content], fileName));
    const canvas = document.querySelector('canvas')!;
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true, clientX: 600, clientY: 400 }));
    }
  }, [name, text] as const);
}

describe('.json files', () => {
  it('Save downloads the document; opened in another browser it gives it back, camera included', async () => {
    const app = await App.open(browser());
    await app.press('3');
    await app.press('k');
    const saved = await app.read((h) => h.savedDocument());
    const file = await download(app, () => app.toolButton('save').click());
    expect(file.name).toBe('keyframes.json');
    expect(file.text, 'the canonical document, indented').toBe(serializeDocument(saved));
    expect(JSON.parse(file.text)).toMatchObject({ v: 1, track: { position: 'bezier' }, view: { showKeys: false }, model: { kind: 'builtin', name: 'airplane' } });
    await toastText(app, 'info', 'Downloaded as “keyframes.json”.');
    expect((await download(app, () => app.press('Control+s'))).text, 'Ctrl+S saves too').toBe(file.text);

    const other = await App.open(browser());
    await openWithButton(other, 'keyframes.json', file.text);
    expect(await toastText(other, 'info', 'Opened')).toBe('Opened “keyframes.json” (Ctrl+Z undoes it).');
    expect(await other.document()).toEqual(await app.document());
    const received = await other.read((h) => h.savedDocument());
    expect({ ...received, camera: undefined }).toEqual({ ...saved, camera: undefined });
    expect(sameCamera(received.camera, saved.camera), 'the camera, to within rounding').toBe(true);
    // Opening is one step: undo brings the document before it back.
    await other.press('Control+z');
    expect((await other.document()).track.position).toBe('hermite');
    await other.finish();
    await app.finish();
  });

  it('a .json dropped on the window opens it; a bad one shows what is wrong and keeps the scene', async () => {
    const app = await App.open(browser());
    const doc = sharedDocument();
    await dropFile(app, 'lecture-3.json', serializeDocument(doc));
    await toastText(app, 'info', 'Opened “lecture-3.json”');
    expect((await app.document()).track).toEqual(doc.track);
    const before = await app.document();
    await closeToasts(app);

    const bad: readonly { name: string; text: string; message: string }[] = [
      { name: 'cut.json', text: serializeDocument(doc).slice(0, 200), message: '“cut.json” could not be opened: it is not JSON text. The scene was not changed.' },
      { name: 'new.json', text: JSON.stringify({ ...doc, v: CURRENT_VERSION + 1 }), message: `“new.json” could not be opened: it was made by a newer version of Keyframe Studio (format ${CURRENT_VERSION + 1}; this version reads up to ${CURRENT_VERSION}). Please open it with the current version. The scene was not changed.` },
      { name: 'nokeys.json', text: JSON.stringify({ ...doc, track: { ...doc.track, keys: [] } }), message: '“nokeys.json” could not be opened: track.keys: the track has no keys. The scene was not changed.' },
      { name: '<b>x</b>.json', text: 'not json', message: '“<b>x</b>.json” could not be opened: it is not JSON text. The scene was not changed.' },
    ];
    for (const [i, { name, text, message }] of bad.entries()) {
      if (i % 2 === 0) await dropFile(app, name, text);
      else await openWithButton(app, name, text);
      expect(await toastText(app, 'error', 'could not be opened'), name).toBe(message);
      expect(await app.document(), `${name}: the scene is kept`).toEqual(before);
      await closeToasts(app);
    }
    expect(await app.page.locator('.toasts b').count(), 'a file name is text, never HTML').toBe(0);
    // A file without the .json name is told apart by its content.
    await dropFile(app, 'exported', JSON.stringify({ ...doc, track: { ...doc.track, position: 'linear' } }));
    await app.waitFor((h) => h.document().track.position === 'linear');
    await app.finish();
  });
});

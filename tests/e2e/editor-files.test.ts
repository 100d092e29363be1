// Loading OBJ models in a real browser: through the file picker and by dropping files on the page.
// A bad file shows a message and keeps the scene; a good one replaces the model.
import { describe, expect, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { around, changedFraction, saturatedFraction, type Image } from './pixels';

/** A unit cube with a pyramid nose on its front (+Z): small, valid, and clearly not the airplane. */
const CUBE_WITH_NOSE = `# cube with a nose
o cube
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
v 0 0 2.2
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 4 8 7 3
f 1 5 8 4
f 2 3 7 6
f 5 6 9
f 6 7 9
f 7 8 9
f 8 5 9
`;

interface FileSpec {
  name: string;
  bytes: number[];
}

const text = (name: string, content: string): FileSpec => ({ name, bytes: [...Buffer.from(content, 'utf8')] });

/** Files that are not a usable model, each with the message it must bring. */
const BAD_FILES: readonly { file: FileSpec; message: string }[] = [
  { file: text('notes.obj', '# only words here\nhello world\n'), message: '“notes.obj” has no vertices (“v” lines). The model was not changed.' },
  { file: { name: 'model.obj', bytes: [0x7f, 0x45, 0x4c, 0x46, 0, 0, 0, 1, 2, 3, 0, 0] }, message: '“model.obj” is not a text OBJ file. The model was not changed.' },
  // Chosen in the model's picker (even places are chosen, odd ones dropped: a dropped .txt is read as a program's output).
  { file: text('readme.txt', 'v 0 0 0\n'), message: 'No .obj file was given. The model was not changed.' },
  { file: text('flat.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\n'), message: '“flat.obj” has no faces to show. The model was not changed.' },
];

const browser = useBrowser();

/** Chooses `file` in the hidden file input, as the file picker does. */
async function chooseFileInInput(app: App, file: FileSpec): Promise<void> {
  await app.page.locator('input.model-file-input').setInputFiles({ name: file.name, mimeType: 'application/octet-stream', buffer: Buffer.from(file.bytes) });
}

/** Clicks the toolbar's Load OBJ button and picks `file` in the file chooser that opens. */
async function chooseFileWithButton(app: App, file: FileSpec): Promise<void> {
  const [chooser] = await Promise.all([app.page.waitForEvent('filechooser', { timeout: 5000 }), app.toolButton('loadModel').click()]);
  await chooser.setFiles({ name: file.name, mimeType: 'text/plain', buffer: Buffer.from(file.bytes) });
}

/** Drags `file` over the 3D view (checking the drop hint shows) and drops it there, with the events a browser sends. */
async function dropFile(app: App, file: FileSpec): Promise<void> {
  const dispatch = (types: string[]) => app.page.evaluate(([f, kinds]) => {
    const w = window as unknown as { __dropData?: DataTransfer };
    w.__dropData ??= (() => {
      const data = new DataTransfer();
      data.items.add(new File([new Uint8Array(f.bytes)], f.name));
      return data;
    })();
    const canvas = document.querySelector('canvas')!;
    for (const type of kinds) canvas.dispatchEvent(new DragEvent(type, { dataTransfer: w.__dropData, bubbles: true, cancelable: true, clientX: 600, clientY: 400 }));
    if (kinds.includes('drop')) delete w.__dropData;
  }, [file, types] as const);
  await dispatch(['dragenter', 'dragover']);
  const hint = app.page.locator('.drop-hint');
  expect(await hint.isVisible(), 'the drop hint while dragging').toBe(true);
  expect(await hint.textContent()).toBe('Drop an OBJ file (and its MTL) or a glTF file (.glb / .gltf) to replace the model');
  await dispatch(['dragover', 'drop']);
  expect(await hint.isVisible(), 'the drop hint after the drop').toBe(false);
}

/**
 * Waits for a message with exactly this text, then closes the messages (info ones also go by
 * themselves after 2.5 s), so that the next one is seen alone.
 */
async function expectMessage(app: App, kind: 'error' | 'info', message: string): Promise<void> {
  await app.expectToast(kind, message);
  await app.page.evaluate(() => document.querySelectorAll<HTMLButtonElement>('.toast-close').forEach((b) => b.click()));
  await app.page.locator('.toast').first().waitFor({ state: 'detached', timeout: 5000 });
}

/** The square around the animated object and the one around key 3's copy. */
async function modelRegions(app: App) {
  return [around(await app.objectOnScreen(), 40), around(await app.keyOnScreen(2), 40)];
}

function expectSameModel(a: Image, b: Image, regions: ReturnType<typeof around>[], what: string): void {
  for (const r of regions) expect(changedFraction(a, b, r), `${what} at ${JSON.stringify(r)}`).toBeLessThan(0.02);
}

describe('model files', () => {
  it('a bad file, chosen or dropped, shows a message and keeps the scene', async () => {
    const app = await App.open(browser());
    const doc = await app.document();
    const regions = await modelRegions(app);
    const before = await app.screenshot('files-0-airplane');
    expect(saturatedFraction(before, regions[0]), 'the airplane is drawn in colour').toBeGreaterThan(0.03);

    for (const [i, { file, message }] of BAD_FILES.entries()) {
      if (i % 2 === 0) await chooseFileInInput(app, file);
      else await dropFile(app, file);
      await expectMessage(app, 'error', message);
    }
    // A dropped .txt goes to the report check, which says why it is no program output.
    await dropFile(app, text('readme.txt', 'v 0 0 0\n'));
    await expectMessage(app, 'error', 'readme.txt cannot be read as a program’s output: Line 1: “v” is not a number.');
    await dropFile(app, BAD_FILES[0].file);
    await app.expectToast('error', BAD_FILES[0].message);
    const after = await app.screenshot('files-1-bad-file-message');
    expect(await app.document(), 'the document').toEqual(doc);
    expectSameModel(before, after, regions, 'the airplane after the bad files');
    await app.finish();
  });

  it('a good OBJ loads from the Load OBJ button and by a drop; Back to the airplane restores it', async () => {
    const app = await App.open(browser());
    const doc = await app.document();
    const regions = await modelRegions(app);
    const airplane = await app.screenshot();
    const cube = text('cube.obj', CUBE_WITH_NOSE);

    await chooseFileWithButton(app, cube);
    await expectMessage(app, 'info', 'Loaded the model “cube.obj”.');
    const picked = await app.screenshot('files-2-cube-loaded');
    for (const r of regions) expect(changedFraction(airplane, picked, r), `the cube replaces the airplane at ${JSON.stringify(r)}`).toBeGreaterThan(0.2);
    expect(saturatedFraction(picked, regions[0]), 'the cube is plain, not the coloured airplane').toBeLessThan(saturatedFraction(airplane, regions[0]) / 2);
    expect(await app.document(), 'a model changes no key').toEqual(doc);

    await app.page.getByRole('button', { name: 'Back to the airplane' }).click();
    await expectMessage(app, 'info', 'Back to the default airplane.');
    expectSameModel(airplane, await app.screenshot(), regions, 'the airplane again');

    await dropFile(app, cube);
    await expectMessage(app, 'info', 'Loaded the model “cube.obj”.');
    expectSameModel(picked, await app.screenshot(), regions, 'the dropped cube');
    await app.finish();
  });
});

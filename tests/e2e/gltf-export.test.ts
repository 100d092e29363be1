// glTF out and in, in a real browser under the app's Content Security Policy: V opens the export dialog, which
// says what is exact and what is resampled; the downloaded .glb and .gltf pass the Khronos validator; a .glb
// dropped on the page or picked becomes the model, and a file the app cannot read says why. A loaded machine is slow: long waits.
import { readFile } from 'node:fs/promises';
import { describe, expect, it } from 'vitest';
import { BoxGeometry, Mesh, MeshStandardMaterial } from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { around, changedFraction } from './pixels';
import { loadGltf, player, validate } from '../support/gltfRoundTrip';

const browser = useBrowser();

interface FileSpec {
  name: string;
  bytes: number[];
}

/** A plain grey box as .glb (made by three's exporter in Node): clearly not the airplane. */
async function boxGlb(): Promise<FileSpec> {
  const box = new Mesh(new BoxGeometry(2, 1, 1), new MeshStandardMaterial({ color: 0x808080 }));
  const glb = (await new GLTFExporter().parseAsync(box, { binary: true })) as ArrayBuffer;
  return { name: 'box.glb', bytes: [...new Uint8Array(glb)] };
}

const gltfText = (name: string, json: object): FileSpec => ({ name, bytes: [...Buffer.from(JSON.stringify(json), 'utf8')] });

/** Drops `file` on the 3D view with the events a browser sends. */
async function dropFile(app: App, file: FileSpec): Promise<void> {
  await app.page.evaluate((f) => {
    const data = new DataTransfer();
    data.items.add(new File([new Uint8Array(f.bytes)], f.name));
    const canvas = document.querySelector('canvas')!;
    for (const type of ['dragenter', 'dragover', 'drop']) canvas.dispatchEvent(new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true, clientX: 600, clientY: 400 }));
  }, file);
}

async function closeToasts(app: App): Promise<void> {
  await app.page.evaluate(() => document.querySelectorAll<HTMLButtonElement>('.toast-close').forEach((b) => b.click()));
  await app.page.locator('.toast').first().waitFor({ state: 'detached', timeout: 15_000 });
}

/** Opens the dialog with V, downloads in `format`, and returns the file's bytes. */
async function download(app: App, format: '.glb' | '.gltf'): Promise<{ name: string; bytes: Buffer }> {
  const dialog = app.page.locator('dialog.export-dialog');
  if (!(await dialog.isVisible())) await app.press('v');
  await dialog.waitFor({ state: 'visible', timeout: 60_000 });
  await dialog.getByRole('radio', { name: new RegExp(`^\\${format} `) }).check();
  const [file] = await Promise.all([app.page.waitForEvent('download', { timeout: 60_000 }), dialog.getByRole('button', { name: 'Download' }).click()]);
  const path = await file.path();
  return { name: file.suggestedFilename(), bytes: await readFile(path) };
}

describe('glTF export and models', () => {
  it('V opens the export dialog with what is exact and what is resampled; the files are valid glTF', async () => {
    const app = await App.open(browser());
    await app.press('v');
    const dialog = app.page.locator('dialog.export-dialog');
    await dialog.waitFor({ state: 'visible', timeout: 60_000 });
    const lines = () => dialog.locator('.export-report li').allTextContents();
    expect(await lines()).toEqual([
      'Position (Hermite · Catmull-Rom): exact — glTF CUBICSPLINE, 5 keys',
      'Orientation (Quaternion slerp): exact — glTF LINEAR, 5 keys',
      '“Exact” holds to the file’s 32-bit floating-point precision.',
    ]);
    await app.page.screenshot({ path: '/tmp/gltf-export-dialog.png' });

    const glb = await download(app, '.glb');
    expect(glb.name).toBe('keyframes.glb');
    expect(await validate(new Uint8Array(glb.bytes))).toEqual({ errors: 0, warnings: 0, messages: [] });
    const played = await loadGltf(new Uint8Array(glb.bytes));
    expect(played.animations[0].tracks.map((t) => [t.name, t.times.length])).toEqual([['keyframe-studio-object.position', 5], ['keyframe-studio-object.quaternion', 5]]);

    const gltf = await download(app, '.gltf');
    expect(gltf.name).toBe('keyframes.gltf');
    expect(await validate(gltf.bytes.toString('utf8'))).toEqual({ errors: 0, warnings: 0, messages: [] });

    // Euler angles are resampled, and the dialog gives the figures.
    await app.page.keyboard.press('Escape');
    await dialog.waitFor({ state: 'hidden', timeout: 60_000 });
    await app.press('8');
    await app.waitFor((h) => h.document().track.orientation === 'euler');
    await app.press('v');
    await dialog.waitFor({ state: 'visible', timeout: 60_000 });
    const euler = (await lines())[1];
    expect(euler).toMatch(/^Orientation \(Euler angles · XYZ\): resampled \(glTF has no Euler angles\) — LINEAR, (\d+) keys \((\d+) added\), largest angle error 0\.0\d\d°$/);
    const [, keys, added] = /(\d+) keys \((\d+) added\)/.exec(euler)!;
    expect(Number(keys) - Number(added)).toBe(5);
    const resampled = await download(app, '.glb');
    expect(await validate(new Uint8Array(resampled.bytes))).toMatchObject({ errors: 0, warnings: 0 });

    // A timing (A: constant speed) is resampled in both channels; the file plays the core's timed poses.
    await app.page.keyboard.press('Escape');
    await dialog.waitFor({ state: 'hidden', timeout: 60_000 });
    await app.press('a');
    await app.waitFor((h) => h.document().track.timing?.mode === 'constant-speed');
    await app.press('v');
    await dialog.waitFor({ state: 'visible', timeout: 60_000 });
    const [position, orientation] = await lines();
    expect(position).toMatch(/^Position \(Hermite · Catmull-Rom\): resampled \(timing: Constant speed\) — LINEAR, \d+ keys \(\d+ added\), largest distance [0-9.e-]+ \(tolerance [0-9.e-]+, 1\/10,000 of the path’s size\)$/);
    expect(orientation).toMatch(/^Orientation \(Euler angles · XYZ\): resampled \(timing: Constant speed\) — LINEAR, \d+ keys \(\d+ added\), largest angle error 0\.0\d\d°$/);
    await app.page.screenshot({ path: '/tmp/gltf-export-timed.png' });
    const timed = await download(app, '.glb');
    expect(await validate(new Uint8Array(timed.bytes))).toEqual({ errors: 0, warnings: 0, messages: [] });
    const play = player(await loadGltf(new Uint8Array(timed.bytes)), 'keyframe-studio-object');
    const times = [1, 1.37, 2.5, 3.81, 4.66, 5];
    const core = await app.read((h, at) => at.map((t) => h.sampleCore(t)), times);
    const tolerance = Number(/tolerance ([0-9.e-]+)/.exec(position)![1]);
    times.forEach((t, k) => {
      const p = play(t).position;
      expect(Math.hypot(p.x - core[k][12], p.y - core[k][13], p.z - core[k][14]), `t = ${t}`).toBeLessThan(tolerance * 1.05 + 1e-5);
    });
    await app.page.keyboard.press('Escape');
    await app.finish();
  }, 180_000);

  it('a .glb dropped or picked becomes the model; the exported airplane looks as before; bad glTF says why', async () => {
    const app = await App.open(browser());
    const doc = await app.document();
    const regions = [around(await app.objectOnScreen(), 40), around(await app.keyOnScreen(2), 40)];
    const airplane = await app.screenshot();

    const box = await boxGlb();
    await dropFile(app, box);
    await app.expectToast('info', 'Loaded the model “box.glb”.');
    await closeToasts(app);
    const boxShot = await app.screenshot('gltf-box-dropped');
    for (const r of regions) expect(changedFraction(airplane, boxShot, r), `the box replaces the airplane at ${JSON.stringify(r)}`).toBeGreaterThan(0.2);
    expect(await app.document(), 'a model changes no key').toEqual(doc);

    // The airplane as exported here, picked through the Load model button, looks like the airplane again.
    // The menu's entry opens the same dialog.
    await app.page.getByRole('button', { name: 'Back to the airplane' }).click();
    await app.page.getByRole('button', { name: 'Export glTF (.glb / .gltf)…' }).click();
    const exported = await download(app, '.glb');
    await app.page.keyboard.press('Escape');
    await closeToasts(app);
    const [chooser] = await Promise.all([app.page.waitForEvent('filechooser', { timeout: 15_000 }), app.toolButton('loadModel').click()]);
    await chooser.setFiles({ name: 'keyframes.glb', mimeType: 'model/gltf-binary', buffer: exported.bytes });
    await app.expectToast('info', 'Loaded the model “keyframes.glb”.');
    await app.expectToast('info', '“keyframes.glb” holds an animation too: the menu’s “Open motion from glTF…” turns it into keys.');
    await closeToasts(app);
    const again = await app.screenshot('gltf-airplane-reloaded');
    for (const r of regions) expect(changedFraction(airplane, again, r), `the exported airplane at ${JSON.stringify(r)}`).toBeLessThan(0.05);

    const bad: [FileSpec, string][] = [
      [gltfText('outside.gltf', { asset: { version: '2.0' }, buffers: [{ uri: 'mesh.bin', byteLength: 12 }] }),
        '“outside.gltf” refers to another file, “mesh.bin”: use a .glb or a .gltf with its data embedded. The model was not changed.'],
      [gltfText('draco.gltf', { asset: { version: '2.0' }, extensionsUsed: ['KHR_draco_mesh_compression'], extensionsRequired: ['KHR_draco_mesh_compression'] }),
        '“draco.gltf” uses KHR_draco_mesh_compression, which is not supported (nor is Draco, KTX2 or meshopt compression). The model was not changed.'],
      [{ name: 'broken.glb', bytes: [0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 40, 0, 0, 0, 200, 0, 0, 0] },
        '“broken.glb” could not be read as glTF (the file is cut short (16 of 40 bytes)). The model was not changed.'],
    ];
    for (const [file, message] of bad) {
      await dropFile(app, file);
      await app.expectToast('error', message);
      await closeToasts(app);
    }
    expect(changedFraction(again, await app.screenshot(), regions[0]), 'the bad files kept the model').toBeLessThan(0.05);
    await app.finish();
  }, 180_000);
  it('Open motion from glTF puts a file\'s motion in as keys, one undoable step', async () => {
    const app = await App.open(browser());
    await app.press('3'); // Bézier
    await app.waitFor((h) => h.document().track.position === 'bezier');
    const bezier = await app.document();
    const exported = await download(app, '.glb');
    await app.page.keyboard.press('Escape');
    await app.press('2'); // Hermite again
    await app.waitFor((h) => h.document().track.position === 'hermite');
    const [chooser] = await Promise.all([
      app.page.waitForEvent('filechooser', { timeout: 15_000 }),
      app.page.getByRole('button', { name: 'Open motion from glTF…' }).click(),
    ]);
    await chooser.setFiles({ name: 'keyframes.glb', mimeType: 'model/gltf-binary', buffer: exported.bytes });
    await app.expectToast('info', 'Opened the motion of “keyframes.glb”: 5 keys; position Bézier, exact; orientation Quaternion slerp, exact (Ctrl+Z undoes it).', 30_000);
    const opened = await app.document();
    expect(opened.track.position).toBe('bezier');
    opened.track.keys.forEach((k, i) => k.position.forEach((v, c) => expect(v).toBeCloseTo(bezier.track.keys[i].position[c], 5)));
    await app.toolButton('undo').click();
    await app.waitFor((h) => h.document().track.position === 'hermite');
    await app.finish();
  }, 180_000);
});

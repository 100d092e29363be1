// What a person sees in a real browser: a drawn scene (not a blank page), motion on open, the help,
// the two languages, the page without WebGL 2, and the app served from a sub-folder.
import { describe, expect, inject, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { around, countPixels, distinctColours, meanColour, saturatedFraction } from './pixels';

/** Makes WebGL 2 unavailable, as on an old browser or with the GPU turned off. */
const NO_WEBGL2 = `(() => {
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
    return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
  };
})();`;

const browser = useBrowser();

/** The add-key button's visible label. */
function addKeyLabel(app: App): Promise<string | null> {
  return app.toolButton('addKey').locator('.label').textContent();
}

describe('the look', () => {
  it('opens playing, and draws the ground, the model and the trajectory (not a blank page)', async () => {
    const app = await App.open(browser(), { reducedMotion: 'no-preference' });
    expect(await app.playing(), 'the default animation plays on open').toBe(true);
    const t0 = await app.time();
    await app.waitFor((h, t) => h.time() > t + 0.1, t0);
    await app.press('Space');
    await app.waitFor((h) => !h.playing());
    const { time } = await app.expectShownPoseFromCore();

    const shot = await app.screenshot('look-0-default-scene');
    expect(distinctColours(shot), 'distinct colours on the page').toBeGreaterThan(300);
    // The sky above the horizon is the plain background; the floor in front is lit and gridded.
    const sky = meanColour(shot, { x: 20, y: 170, width: 200, height: 40 }); // left of the notes under the toolbar
    expect(sky.map(Math.round), 'the background colour #161a21').toEqual([0x16, 0x1a, 0x21].map((v) => expect.closeTo(v, 0)));
    const floor = around(await app.read((h) => h.groundToScreen(-1, 1)), 40); // under the keys, which the view frames
    expect(distinctColours(shot, floor, 64), 'the floor with its grid lines').toBeGreaterThan(4);
    expect(Math.max(...meanColour(shot, floor).map((v, i) => Math.abs(v - sky[i]))), 'the floor is not the background').toBeGreaterThan(4);
    const model = around(await app.objectOnScreen(), 40);
    expect(saturatedFraction(shot, model), 'the coloured airplane').toBeGreaterThan(0.03);
    expect(distinctColours(shot, model), 'the airplane is shaded').toBeGreaterThan(40);
    // The trajectory (cyan, #4cc9f0) runs through the core's positions between the keys (where the object is not in front).
    const between = [1.5, 2.5, 3.5, 4.5].filter((t) => Math.abs(t - time) > 0.4);
    const curve = await app.worldsOnScreen((await app.read((h, ts) => ts.map((t) => h.sampleCore(t)), between)).map((m) => [m[12], m[13], m[14]] as const));
    const cyan = (r: number, g: number, b: number) => b > 170 && g > 140 && b - r > 50;
    // A key's label may stand over the curve (the labels are not part of the 3D view): such points are left out.
    const labels = await app.page.evaluate(() => [...document.querySelectorAll('.key-label')].map((e) => e.getBoundingClientRect().toJSON() as DOMRect));
    const underLabel = (p: { x: number; y: number }) => labels.some((r) => p.x > r.left - 4 && p.x < r.right + 4 && p.y > r.top - 4 && p.y < r.bottom + 4);
    curve.forEach((p, i) => underLabel(p) || expect(countPixels(shot, around(p, 4), cyan), `curve pixels at t = ${between[i]}`).toBeGreaterThan(3));
    expect(countPixels(shot, { x: 20, y: 170, width: 200, height: 40 }, cyan), 'no curve colour in the empty sky').toBe(0);
    await app.finish();
  });

  it('without WebGL 2 the page says so, in both languages, instead of staying blank', async () => {
    const app = await App.open(browser(), { initScript: NO_WEBGL2, waitForReady: false });
    const alert = app.page.getByRole('alert');
    await alert.waitFor({ state: 'visible', timeout: 15_000 });
    const shown = await alert.innerText();
    expect(shown).toContain('This browser cannot run Keyframe Studio');
    expect(shown).toContain('WebGL 2 is not available (needed for the 3D view).');
    expect(shown).toContain('WebGL 2 が使えません');
    expect(await app.page.locator('canvas').count(), 'no 3D view').toBe(0);
    expect(await app.read((h) => h.ready)).toBe(false);
    await app.screenshot('look-1-no-webgl2');
    await app.finish();
  });

  it('works from a sub-folder of a web server', async () => {
    const app = await App.open(browser(), { base: inject('subPathUrl') });
    expect(app.page.url()).toContain('/course/cg2/keyframes/');
    await app.expectShownPoseFromCore();
    await app.finish();
  });
});

describe('help and language', () => {
  it('? opens the help listing the mouse and key actions; Esc closes it', async () => {
    const app = await App.open(browser());
    const help = app.page.getByRole('dialog', { name: 'How to use' });
    expect(await help.isVisible()).toBe(false);
    await app.openHelp();
    await help.waitFor({ state: 'visible', timeout: 5000 });
    const shown = await help.innerText();
    for (const line of [
      'Click or tap the ground\nadds a key there', 'Drag the gizmo’s arrows or rings\nmoves or rotates the selected key', 'Drag along the timeline\nmoves the time',
      'Drag a key on the timeline\nchanges its time', 'Drop an OBJ (+MTL) or glTF file\nreplaces the model', 'Wheel or pinch\nzooms',
      'Position: Bézier', 'Orientation: Quaternion slerp', 'Play / pause', 'Delete the selected key', 'Next Euler order',
    ]) expect(shown, 'the help lists').toContain(line);
    const keys = await help.locator('kbd').allTextContents();
    for (const k of ['1', '5', '6', '7', '9', '0', 'Space', 'Home', 'End', 'I', 'D', 'Delete', 'W', 'E', 'Esc', '?']) expect(keys, 'the help shows the key').toContain(k);
    await app.screenshot('look-2-help');

    // While the help is open, the editor's keys do nothing.
    await app.press('1');
    expect((await app.document()).track.position).toBe('hermite');
    await app.press('Escape');
    await help.waitFor({ state: 'hidden', timeout: 5000 });
    // The toolbar's Help button opens it too.
    await app.toolButton('help').click();
    await help.waitFor({ state: 'visible', timeout: 5000 });
    await app.press('Escape');
    await help.waitFor({ state: 'hidden', timeout: 5000 });
    await app.finish();
  });

  it('the language menu switches the visible words between English and Japanese', async () => {
    const app = await App.open(browser());
    expect(await addKeyLabel(app)).toBe('Add key');
    await app.chooseInMenu('Language / 言語', '日本語');
    await app.waitFor((h) => h.language() === 'ja');
    expect(await addKeyLabel(app)).toBe('キー追加');
    expect(await app.page.locator('html').getAttribute('lang')).toBe('ja');
    expect(await app.page.locator('.lil-gui.menu > .lil-title').textContent()).toBe('設定');
    expect(await app.menuSelect('位置').inputValue(), 'the rebuilt menu keeps the method').toBe('Hermite曲線');
    await app.screenshot('look-3-japanese');
    await app.chooseInMenu('言語 / Language', 'English');
    await app.waitFor((h) => h.language() === 'en');
    expect(await addKeyLabel(app)).toBe('Add key');
    expect(await app.menuSelect('Position').inputValue()).toBe('Hermite');
    await app.finish();
  });

  it('a Japanese browser starts in Japanese', async () => {
    const app = await App.open(browser(), { locale: 'ja-JP' });
    expect(await app.read((h) => h.language())).toBe('ja');
    expect(await addKeyLabel(app)).toBe('キー追加');
    expect(await app.page.locator('.tl-field-label').textContent()).toBe('キー未選択');
    await app.finish();
  });
});

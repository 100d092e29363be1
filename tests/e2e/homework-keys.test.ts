// The lecture's key tools in a real browser: keys at t = 1, 2, …, n from the menu (one undo step), the selected
// key's number fields (typed values are edits, bad ones refused with a message, undo restores), and the keys
// for the C++ program in a dialog.
import { describe, expect, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';

const browser = useBrowser();

const times = async (app: App) => (await app.keys()).map((k) => k.time);

/** Types `text` into the field named `name` and presses Enter, as a person does. */
async function typeInto(app: App, name: string, text: string): Promise<void> {
  const input = field(app, name);
  await input.click();
  await input.fill(text);
  await input.press('Enter');
}

/** The key field named `name`. */
const field = (app: App, name: string) => app.page.getByLabel(name, { exact: true });

/** Opens the app, selects key 1 with ] and opens its number fields with N, from the keyboard alone. */
async function openFields(): Promise<App> {
  const app = await App.open(browser());
  await app.press(']');
  await app.waitFor((h) => h.selectedKey() === 0);
  await app.press('n');
  await app.page.locator('.key-fields').waitFor({ state: 'visible' });
  // Opened from the keyboard, the first field has the focus: the keys are editable without a mouse.
  await app.waitFor(() => document.activeElement?.getAttribute('aria-label') === 'Time');
  return app;
}

/** Waits for an error message that holds every one of `parts`. */
async function expectErrorContaining(app: App, ...parts: string[]): Promise<void> {
  let toast = app.page.locator('.toast.error');
  for (const part of parts) toast = toast.filter({ hasText: part });
  await toast.first().waitFor({ state: 'visible', timeout: 10_000 });
}

/** Clicks the settings' entry `name` (a button of the Report folder). */
async function menuEntry(app: App, name: string): Promise<void> {
  await app.page.locator('.lil-gui.menu').getByRole('button', { name, exact: true }).click();
}

describe('the lecture\'s key tools', () => {
  it('"Keys at t = 1, 2, …, n" in the menu retimes every key as one step; one undo brings all the times back', async () => {
    const app = await App.open(browser());
    // Two keys at other times first, typed into the timeline's field.
    for (const [index, time] of [[1, 2.4], [3, 4.6]] as const) {
      await app.selectKeyOnTimeline(index);
      const field = app.page.locator('#key-time-field');
      await field.fill(String(time));
      await field.press('Enter');
      await app.waitFor((h, [i, t]) => h.document().track.keys[i].time === t, [index, time]);
    }
    expect(await times(app)).toEqual([1, 2.4, 3, 4.6, 5]);
    await menuEntry(app, 'Keys at t = 1, 2, …, n');
    await app.waitFor((h) => h.document().track.keys.every((k, i) => k.time === i + 1));
    await app.expectToast('info', 'The 5 keys are now at t = 1, 2, …, 5 s (Ctrl+Z undoes it).');
    await app.press('Control+z');
    await app.waitFor((h) => h.document().track.keys[3].time === 4.6);
    expect(await times(app)).toEqual([1, 2.4, 3, 4.6, 5]);
    // From the keyboard too.
    await app.press('r');
    await app.waitFor((h) => h.document().track.keys[3].time === 4);
    await app.finish();
  }, 150_000);

  it('the number fields: N opens them beside the keys, a typed position moves the key, undo restores it', async () => {
    const app = await openFields();
    const panel = app.page.locator('.key-fields');
    expect(await panel.locator('.key-fields-title').textContent()).toBe('Key 1');
    const keys = await app.keys();
    const box = (await panel.boundingBox())!;
    for (let i = 0; i < keys.length; i++) {
      const p = await app.keyOnScreen(i);
      const inside = p.x >= box.x && p.x <= box.x + box.width && p.y >= box.y && p.y <= box.y + box.height;
      expect(inside, `key ${i + 1} at (${Math.round(p.x)}, ${Math.round(p.y)}) is clear of the panel`).toBe(false);
    }
    // Docked with the settings, over none of them: the two boxes do not overlap.
    const settings = (await app.page.locator('.lil-gui.menu').boundingBox())!;
    const apart = box.x + box.width <= settings.x || settings.x + settings.width <= box.x || box.y + box.height <= settings.y || settings.y + settings.height <= box.y;
    expect(apart, `the panel ${JSON.stringify(box)} and the settings ${JSON.stringify(settings)} do not overlap`).toBe(true);
    expect(await field(app, 'Position x').inputValue()).toBe('-5');
    expect(await field(app, 'Euler angle y').inputValue()).toBe('60');
    expect(await field(app, 'Quaternion w').inputValue()).toBe('0.866025');
    // Every value is shown whole: no field's text is wider than the field.
    const cut = await app.page.evaluate(() => [...document.querySelectorAll<HTMLInputElement>('.key-field')]
      .filter((f) => f.scrollWidth > f.clientWidth).map((f) => `${f.getAttribute('aria-label')} ${f.value}`));
    expect(cut).toEqual([]);
    await app.screenshot('homework-keys-fields');

    const before = await app.keyOnScreen(0);
    await typeInto(app, 'Position x', '-3.5');
    await app.waitFor((h) => h.document().track.keys[0].position[0] === -3.5);
    const moved = await app.keyOnScreen(0);
    expect(Math.hypot(moved.x - before.x, moved.y - before.y), 'the key moved on screen').toBeGreaterThan(20);
    expect((await app.keys())[0].position).toEqual([-3.5, 1.2, 2]);
    await app.press('Escape'); // leave the field; Ctrl+Z in a field would undo its typing
    await app.press('Control+z');
    await app.waitFor((h) => h.document().track.keys[0].position[0] === -5);
    expect(await field(app, 'Position x').inputValue()).toBe('-5');

    // The rotation in degrees of the current Euler order, and the quaternion, each one edit.
    await typeInto(app, 'Euler angle y', '45');
    await app.waitFor((h) => Math.abs(h.document().track.keys[0].rotation[1] - Math.sin(Math.PI / 8)) < 1e-6);
    expect((await app.keys())[0].rotation[3]).toBeCloseTo(Math.cos(Math.PI / 8), 6);
    expect(await field(app, 'Quaternion w').inputValue()).toBe('0.92388');
    await typeInto(app, 'Quaternion w', '0.6');
    await app.waitFor((h) => h.document().track.keys[0].rotation[3] === 0.6);
    // 106.26° about y in the order XYZ: x and z turn half round, y is 180° − 106.26°.
    expect(Math.abs(Number(await field(app, 'Euler angle x').inputValue()))).toBe(180);
    expect(await field(app, 'Euler angle y').inputValue()).toBe('73.7398');
    await app.finish();
  }, 150_000);

  it('the number fields refuse bad values with a message and follow the selection and the timeline', async () => {
    const app = await openFields();
    // Refused: beyond the format's limits, not a number, a time past the next key. Nothing changes; the field shows the value in force.
    const kept = await app.document();
    await typeInto(app, 'Position y', '2e7');
    await expectErrorContaining(app, 'cannot be saved', 'track.keys[0].position[1]');
    expect(await field(app, 'Position y').inputValue()).toBe('1.2');
    await typeInto(app, 'Position z', 'abc');
    await app.expectToast('error', 'Please enter a number.');
    expect(await field(app, 'Position z').inputValue()).toBe('2');
    await typeInto(app, 'Time', '9');
    await app.expectToast('error', 'Key 1 must stay between its neighbours (0–1.95 s). Its time was not changed.');
    expect(await field(app, 'Time').inputValue()).toBe('1');
    expect(await app.document()).toEqual(kept);

    await app.press('Escape');
    await app.press(']');
    await app.waitFor((h) => h.selectedKey() === 1);
    expect(await app.page.locator('.key-fields-title').textContent()).toBe('Key 2');
    const timelineField = app.page.locator('#key-time-field');
    await timelineField.fill('2.5');
    await timelineField.press('Enter');
    await app.waitFor((h) => h.document().track.keys[1].time === 2.5);
    expect(await field(app, 'Time').inputValue()).toBe('2.5');
    // The Euler angles are in the document's order: key 2 was made as yaw 100°, pitch −10°, roll 30° in YXZ.
    await app.press('0'); // XYZ → YXZ (the timeline's field let go of the keyboard on Enter)
    await app.waitFor((h) => h.document().track.eulerOrder === 'YXZ');
    await app.page.locator('.key-fields').getByText('Euler (YXZ, °)', { exact: true }).waitFor();
    expect(await Promise.all(['x', 'y', 'z'].map((a) => field(app, `Euler angle ${a}`).inputValue()))).toEqual(['-10', '100', '30']);
    await app.finish();
  }, 150_000);

  it('the keys for the C++ program, from the settings and from the check\'s panel: the current keys, the output function follows Δ', async () => {
    const app = await App.open(browser());
    await menuEntry(app, 'Keys for the C++ program…');
    const dialog = app.page.locator('dialog.cpp-dialog');
    await dialog.waitFor({ state: 'visible' });
    const keysText = await dialog.getByLabel('1. A function that fills vector<Keyframe> keyframes').inputValue();
    expect(keysText).toContain('void SetKeyframesFromStudio()');
    expect(keysText).toContain('key.pos = Point3f( -5.0f, 1.2f, 2.0f );');
    expect(keysText).toContain('key.pos = Point3f( 5.2f, 1.2f, 0.6f );');
    expect(keysText.match(/Matrix3f\(/g)).toHaveLength(5);
    const plain = await dialog.getByLabel('The same keys as text (one line time x y z qx qy qz qw each)').inputValue();
    const first = plain.split('\n')[2].split(' ').map(Number);
    expect(first.slice(0, 4)).toEqual([1, -5, 1.2, 2]);
    expect(Math.hypot(...first.slice(4))).toBeCloseTo(1, 6); // the quaternion, normalized
    const output = dialog.getByLabel('2. A function that writes UpdateModelMat()’s results to a file (one line t m0 … m15 each)');
    expect(await output.inputValue()).toContain('const int count = 41;');
    const step = dialog.getByLabel('Time step Δ (s)');
    await step.fill('0');
    await dialog.getByText('Δ must be at least 0.001 s.').waitFor();
    expect(await output.inputValue()).toContain('const int count = 41;');
    await step.fill('0.5');
    await dialog.getByText('9 lines (from the first key’s time, 1 s, to the last, 5 s)').waitFor();
    expect(await output.inputValue()).toContain('const int count = 9;');
    await app.screenshot('homework-keys-cpp-dialog');
    await dialog.getByRole('button', { name: 'Close', exact: true }).click();
    await dialog.waitFor({ state: 'hidden' });
    // The check of a program's output (Y) starts with the same keys.
    await app.press('y');
    await app.waitFor(() => document.querySelector('.homework-panel:not([hidden])') !== null, null, 60_000); // its code loads now
    await app.page.locator('.homework-panel').getByRole('button', { name: 'Keys for the C++ program…', exact: true }).click();
    await dialog.waitFor({ state: 'visible' });
    expect(await dialog.getByLabel('1. A function that fills vector<Keyframe> keyframes').inputValue()).toContain('void SetKeyframesFromStudio()');
    await app.finish();
  }, 150_000);
});

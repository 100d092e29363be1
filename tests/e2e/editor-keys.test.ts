// Adding keys by clicking the ground, and deleting keys (Delete key and toolbar button), in a real browser.
import { describe, expect, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { around, changedFraction, type Image } from './pixels';

/** Floor points in open view of the default camera, well apart from the default keys and from each other's gizmo. */
const GROUND_POINTS: readonly (readonly [number, number])[] = [[-2, 4], [1, 3.5], [4, 2.4], [-4.5, 3]];
/** Empty sky at the top of the view: a drawing there must not change when keys are added on the floor. */
const SKY = { x: 20, y: 170, width: 200, height: 40 }; // left of the notes under the toolbar (the first-use hint goes)

const browser = useBrowser();

/**
 * Asserts that the square around a key's point changed between two screenshots as a copy of the
 * model there (or gone from there) changes it: over 40 % of it (a curve through the point and its
 * dot alone change under 25 %).
 */
function expectModelCopyChangedAround(before: Image, after: Image, point: { x: number; y: number }, what: string): void {
  expect(changedFraction(before, after, around(point, 30)), `pixels around ${what}`).toBeGreaterThan(0.4);
}

describe('keys', () => {
  it('clicking the ground four times adds four keys at the clicked points, one time step apart after the last', async () => {
    const app = await App.open(browser());
    const original = await app.keys();
    const before = await app.screenshot('keys-0-default');

    for (const [x, z] of GROUND_POINTS) {
      const count = (await app.keys()).length;
      await app.clickGround(x, z);
      await app.waitFor((h, n) => h.document().track.keys.length === n + 1, count);
    }

    const keys = await app.keys();
    expect(keys.slice(0, original.length), 'the keys that were there').toEqual(original);
    const added = keys.slice(original.length);
    expect(added).toHaveLength(GROUND_POINTS.length);
    const lastTime = original[original.length - 1].time;
    added.forEach((key, i) => {
      const [x, z] = GROUND_POINTS[i];
      expect(Math.abs(key.position[0] - x), `key ${i + 6} x`).toBeLessThan(0.05);
      expect(Math.abs(key.position[2] - z), `key ${i + 6} z`).toBeLessThan(0.05);
      // The model rests on the floor: its origin sits at the model's resting height (~0.27 for the airplane).
      expect(key.position[1]).toBeCloseTo(added[0].position[1], 12);
      expect(key.position[1]).toBeGreaterThan(0.15);
      expect(key.position[1]).toBeLessThan(0.4);
      expect(key.time, `key ${i + 6} time`).toBe(lastTime + i + 1);
    });
    expect(await app.selectedKey(), 'the newest key is selected').toBe(keys.length - 1);

    await app.press('Escape'); // deselect: no gizmo over the last key
    await app.waitFor((h) => h.selectedKey() === null);
    const after = await app.screenshot('keys-1-four-ground-clicks');
    for (let i = original.length; i < keys.length; i++) expectModelCopyChangedAround(before, after, await app.keyOnScreen(i), `new key ${i + 1}`);
    expect(changedFraction(before, after, SKY), 'the empty sky stays as it was').toBeLessThan(0.01);
    await app.finish();
  });

  it('deletes the selected key with the Delete key and with the toolbar button', async () => {
    const app = await App.open(browser());
    const original = await app.keys();
    const deleteButton = app.toolButton('deleteKey');
    expect(await deleteButton.isDisabled(), 'Delete without a selection').toBe(true);

    const third = await app.keyOnScreen(2);
    const before = await app.screenshot();
    await app.selectKeyInScene(2);
    expect(await deleteButton.isDisabled(), 'Delete with a selection').toBe(false);
    await app.press('Delete');
    await app.waitFor((h) => h.document().track.keys.length === 4);
    expect(await app.keys()).toEqual([original[0], original[1], original[3], original[4]]);
    expect(await app.selectedKey(), 'nothing is selected after deleting').toBeNull();
    const after = await app.screenshot('keys-2-third-deleted');
    // The copy, the dot and the curve through it are gone from there.
    expect(changedFraction(before, after, around(third, 30)), 'pixels around the deleted key').toBeGreaterThan(0.25);

    await app.selectKeyOnTimeline(0);
    await deleteButton.click();
    await app.waitFor((h) => h.document().track.keys.length === 3);
    expect(await app.keys()).toEqual([original[1], original[3], original[4]]);
    expect(await app.selectedKey()).toBeNull();
    await app.expectShownPoseFromCore();
    await app.finish();
  });

  it('I adds a key after the selected one (halfway to the next), D duplicates the selected key a step ahead', async () => {
    const app = await App.open(browser());
    const original = await app.keys();
    await app.selectKeyOnTimeline(1);
    await app.press('i');
    await app.waitFor((h) => h.document().track.keys.length === 6);
    let keys = await app.keys();
    const halfway = original[1].position.map((v, i) => (v + original[2].position[i]) / 2);
    expect(keys[2].position, 'halfway between keys 2 and 3').toEqual(halfway.map((v) => expect.closeTo(v, 9)));
    expect(keys[2].rotation).toEqual(original[1].rotation);
    expect(keys.map((k) => k.time), 'one step after key 2; the later keys move on a step').toEqual([1, 2, 3, 4, 5, 6]);
    expect(await app.selectedKey()).toBe(2);

    await app.press('d');
    await app.waitFor((h) => h.document().track.keys.length === 7);
    keys = await app.keys();
    expect(keys[3].rotation).toEqual(keys[2].rotation);
    expect(keys[3].position[1], 'a duplicate keeps its height').toBe(keys[2].position[1]);
    expect(Math.hypot(keys[3].position[0] - keys[2].position[0], keys[3].position[2] - keys[2].position[2]), 'a step ahead').toBeCloseTo(2, 4); // the document keeps 6 significant digits
    expect(keys.map((k) => k.time)).toEqual([1, 2, 3, 4, 5, 6, 7]);
    expect(await app.selectedKey()).toBe(3);
    await app.expectShownPoseFromCore();
    await app.finish();
  });
});

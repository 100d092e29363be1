// Moving a key with the translate gizmo's X arrow, in a real browser.
import { describe, expect, it } from 'vitest';
import { App, distance, maxDifference } from './appDriver';
import { useBrowser } from './browser';
import { around, changedFraction } from './pixels';

const KEY = 2; // key 3, in the middle of the default track
const DRAG_PIXELS = 140;

const browser = useBrowser();

/** Times spread over the whole track, for comparing trajectories. */
const TIMES = Array.from({ length: 37 }, (_, i) => 1.2 + i * 0.1);

describe('gizmo', () => {
  it('dragging the X arrow moves the selected key along X and changes the trajectory', async () => {
    const app = await App.open(browser());
    const original = await app.keys();
    await app.selectKeyInScene(KEY);
    await app.frame(); // the gizmo is laid out for the selected key
    const handle = await app.read((h) => h.gizmoHandleScreenPosition('X'));
    expect(handle, 'the X arrow of the gizmo on the selected key').not.toBeNull();

    // Which way +X runs on screen, from the key.
    const [x, y, z] = original[KEY].position;
    const keyOnScreen = await app.worldOnScreen([x, y, z]);
    const oneUnitX = await app.worldOnScreen([x + 1, y, z]);
    const pxPerUnit = distance(keyOnScreen, oneUnitX);
    const dir = { x: (oneUnitX.x - keyOnScreen.x) / pxPerUnit, y: (oneUnitX.y - keyOnScreen.y) / pxPerUnit };

    const curveBefore = await app.read((h, times) => times.map((t) => h.sampleCore(t)), TIMES);
    const startPose = await app.read((h) => h.sampleCore(1));
    const before = await app.screenshot('gizmo-0-key3-selected');
    await app.drag(handle!, { x: handle!.x + dir.x * DRAG_PIXELS, y: handle!.y + dir.y * DRAG_PIXELS }, 6);
    await app.waitFor((h, [i, x0]) => h.document().track.keys[i].position[0] !== x0, [KEY, x] as const);

    const keys = await app.keys();
    const moved = keys[KEY];
    const dx = moved.position[0] - x;
    // The arrow head is a little nearer than the key, so its pixels per unit differ a little from the key's.
    expect(dx, 'moved along +X by about the dragged distance').toBeGreaterThan((0.6 * DRAG_PIXELS) / pxPerUnit);
    expect(dx).toBeLessThan((1.6 * DRAG_PIXELS) / pxPerUnit);
    expect(moved.position[1], 'Y unchanged').toBe(y);
    expect(moved.position[2], 'Z unchanged').toBe(z);
    expect(moved.rotation).toEqual(original[KEY].rotation);
    expect(moved.time).toBe(original[KEY].time);
    expect(keys.filter((_, i) => i !== KEY), 'the other keys').toEqual(original.filter((_, i) => i !== KEY));
    expect(await app.selectedKey()).toBe(KEY);

    // The core's trajectory follows: at the key itself by dx, near it by a good part of that; the ends stay.
    const curveAfter = await app.read((h, times) => times.map((t) => h.sampleCore(t)), TIMES);
    const at = (t: number) => TIMES.findIndex((s) => Math.abs(s - t) < 1e-9);
    const keyPose = await app.read((h, t) => h.sampleCore(t), moved.time);
    expect(keyPose[12]).toBeCloseTo(moved.position[0], 9);
    expect(Math.abs(curveAfter[at(2.7)][12] - curveBefore[at(2.7)][12]), 'trajectory near the key').toBeGreaterThan(0.3 * dx);
    expect(maxDifference(await app.read((h) => h.sampleCore(1)), startPose), 'the pose at the first key').toBe(0);

    // On screen: the old curve is gone where the curve moved, away from the key's copy and the gizmo.
    const after = await app.screenshot('gizmo-1-key3-dragged-along-x');
    const newKeyOnScreen = await app.keyOnScreen(KEY);
    const translation = (m: number[]) => [m[12], m[13], m[14]] as const;
    const oldCurve = await app.worldsOnScreen(curveBefore.map(translation));
    const newCurve = await app.worldsOnScreen(curveAfter.map(translation));
    const probes = TIMES.map((t, i) => ({ t, point: oldCurve[i], moved: distance(oldCurve[i], newCurve[i]) }))
      .filter((p) => p.moved > 8 && distance(p.point, keyOnScreen) > 75 && distance(p.point, newKeyOnScreen) > 75)
      .map((p) => ({ t: p.t, changed: changedFraction(before, after, around(p.point, 5)) }));
    expect(probes.length, 'curve points that moved on screen, away from the key').toBeGreaterThanOrEqual(4);
    const changed = probes.filter((p) => p.changed > 0.1);
    expect(changed.length / probes.length, `old curve pixels that changed: ${JSON.stringify(probes)}`).toBeGreaterThan(0.6);
    // ... and stays where the curve stays: at the neighbouring keys, which did not move.
    for (const t of [2, 4]) {
      expect(changedFraction(before, after, around(oldCurve[at(t)], 5)), `curve pixels at the unmoved key at t = ${t}`).toBeLessThan(0.05);
    }
    await app.finish();
  });
});

// Choosing the interpolation methods from the menu and by number keys, in a real browser: the shown
// pose at a fixed time is the core's, and changes with the method as the lecture says it must.
import { describe, expect, it } from 'vitest';
import type { OrientationMethod, PositionMethod } from '../../web/core/types';
import { App, maxDifference } from './appDriver';
import { useBrowser } from './browser';

/** Each position method with its menu text and number key (web/ui/strings.ts, web/ui/editor/actionTable.ts). */
const POSITIONS: readonly { method: PositionMethod; label: string; key: string }[] = [
  { method: 'linear', label: 'Linear', key: '1' },
  { method: 'hermite', label: 'Hermite', key: '2' },
  { method: 'bezier', label: 'Bézier', key: '3' },
  { method: 'bspline', label: 'B-spline', key: '4' },
  { method: 'bspline-interpolating', label: 'Interpolating B-spline', key: '5' },
];
const ORIENTATIONS: readonly { method: OrientationMethod; label: string; key: string }[] = [
  { method: 'none', label: 'None', key: '7' },
  { method: 'euler', label: 'Euler angles', key: '8' },
  { method: 'slerp', label: 'Quaternion slerp', key: '9' },
  { method: 'squad', label: 'Quaternion squad', key: 'Shift+9' },
];
/** What key 6 chooses after the key front, with its menu text: the lecture's 方法1 and 方法2. */
const TANGENTS_AFTER_FORWARD_AXIS = [
  ['next-difference', 'To the next key'],
  ['sample-code-axis', 'Key axis (−Z)'],
  ['clamped', 'No overshoot (per axis)'],
  ['tcb', 'TCB (per key)'],
] as const;
/** A time between keys 2 and 3, where every method gives its own pose. */
const FIXED_TIME = 2.4;

const translation = (m: readonly number[]) => [m[12], m[13], m[14]];
/** The 3×3 part of a column-major 4×4 matrix. */
const linear = (m: readonly number[]) => [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => m[i]);

const browser = useBrowser();

/** Opens the app and puts the playhead near FIXED_TIME by clicking the timeline; returns the time it got. */
async function openAtFixedTime(): Promise<{ app: App; time: number }> {
  const app = await App.open(browser());
  await app.click(await app.timelinePoint(FIXED_TIME));
  await app.waitFor((h, t) => Math.abs(h.time() - t) < 0.02, FIXED_TIME);
  return { app, time: await app.time() };
}

/** Waits until the document uses the two methods; then checks the shown pose against the core and returns it. */
async function poseWith(app: App, position: PositionMethod, orientation: OrientationMethod, time: number): Promise<number[]> {
  await app.waitFor((h, [p, o]) => h.document().track.position === p && h.document().track.orientation === o, [position, orientation] as const);
  const shown = await app.expectShownPoseFromCore();
  expect(shown.time, 'the playhead stays put').toBe(time);
  return shown.pose;
}

/** Asserts that every two of `values` differ by more than `min` somewhere. */
function expectAllDifferent(values: readonly number[][], names: readonly string[], min: number): void {
  for (let i = 0; i < values.length; i++) {
    for (let j = i + 1; j < values.length; j++) expect(maxDifference(values[i], values[j]), `${names[i]} vs ${names[j]}`).toBeGreaterThan(min);
  }
}

describe('interpolation methods', () => {
  it('all 5 × 4 method pairs, chosen in the menu and by number keys, pose the object as the core does', async () => {
    const { app, time } = await openAtFixedTime();
    expect(await app.menuSelect('Euler order').isDisabled(), 'the Euler order only applies to Euler angles').toBe(true);

    // The menu: a person's choice in each drop-down.
    const byMenu = new Map<string, number[]>();
    for (const p of POSITIONS) {
      await app.chooseInMenu('Position', p.label);
      for (const o of ORIENTATIONS) {
        await app.chooseInMenu('Orientation', o.label);
        byMenu.set(`${p.method}|${o.method}`, await poseWith(app, p.method, o.method, time));
        await expectBadge(app, 1, o.label);
      }
      await expectBadge(app, 0, p.label);
    }
    const pose = (p: PositionMethod, o: OrientationMethod) => byMenu.get(`${p}|${o}`)!;

    // Where the object is depends on the position method only, how it is turned on the orientation method only ...
    for (const p of POSITIONS) {
      for (const o of ORIENTATIONS) {
        expect(maxDifference(translation(pose(p.method, o.method)), translation(pose(p.method, 'slerp'))), `${p.method}|${o.method} position`).toBeLessThan(1e-12);
        expect(maxDifference(linear(pose(p.method, o.method)), linear(pose('hermite', o.method))), `${p.method}|${o.method} turn`).toBeLessThan(1e-12);
      }
    }
    // ... and between keys every method gives its own.
    expectAllDifferent(POSITIONS.map((p) => translation(pose(p.method, 'slerp'))), POSITIONS.map((p) => p.method), 1e-3);
    expectAllDifferent(ORIENTATIONS.map((o) => linear(pose('hermite', o.method))), ORIENTATIONS.map((o) => o.method), 1e-3);

    // The number keys choose the same methods, in another order.
    for (const o of [...ORIENTATIONS].reverse()) {
      await app.press(o.key);
      for (const p of [...POSITIONS].reverse()) {
        await app.press(p.key);
        const byKey = await poseWith(app, p.method, o.method, time);
        expect(maxDifference(byKey, pose(p.method, o.method)), `keys ${p.key} ${o.key} vs the menu`).toBeLessThan(1e-12);
      }
    }
    // The menu shows what the keys chose (lil-gui's options carry the shown names).
    expect(await app.menuSelect('Position').inputValue()).toBe(POSITIONS[0].label);
    expect(await app.menuSelect('Orientation').inputValue()).toBe(ORIENTATIONS[0].label);
    await app.finish();
  });

  it('A times the motion at constant speed (the badge says so, the timeline marks where each key is passed), Shift+A eases it; one undo step each', async () => {
    const { app, time } = await openAtFixedTime();
    const own = await poseWith(app, 'hermite', 'slerp', time);
    await app.press('a');
    await app.waitFor((h) => h.document().track.timing?.mode === 'constant-speed');
    const timed = (await app.expectShownPoseFromCore()).pose;
    expect(maxDifference(translation(timed), translation(own)), 'constant speed moves the object along the same path').toBeGreaterThan(1e-3);
    expect(await app.menuSelect('Path speed').inputValue()).toBe('Constant speed');
    await expectBadge(app, 2, 'Constant speed');
    const marks = app.page.locator('.tl-pass');
    await marks.first().waitFor();
    const keys = await app.keys();
    expect(await marks.count(), 'a mark for each inner key (the first and last are passed at their times)').toBe(keys.length - 2);
    const markBox = (await marks.first().boundingBox())!;
    const keyBox = (await app.page.locator('.tl-key').first().boundingBox())!;
    expect(markBox.y, 'the marks sit under the key markers').toBeGreaterThan(keyBox.y + keyBox.height / 2);
    await app.page.screenshot({ path: '/tmp/timing-constant-speed.png' });
    // The report's inspector says the timing is not the lecture's UpdateModelMat, and its mat[16] is still the shown pose.
    await app.press('u');
    await app.waitFor((h) => !h.homeworkLoading() && h.inspector()?.visible === true);
    await app.page.locator('.inspector-panel .insp-note', { hasText: 'not part of the lecture' }).waitFor();
    const mat = (await app.read((h) => h.inspector()))!.mat;
    expect(maxDifference(mat, timed), 'the inspector computes at the curve time the timing gives').toBeLessThan(1e-6);
    await app.press('u');

    await app.press('Shift+A');
    await app.waitFor((h) => h.document().track.timing?.ease === 'sine');
    await expectBadge(app, 2, 'Constant speed · Sine');
    expect(await app.menuSelect('Ease over').isDisabled()).toBe(false);
    await app.press('Control+z');
    await app.waitFor((h) => h.document().track.timing?.ease === 'none');
    await app.press('Control+z');
    await app.waitFor((h) => h.document().track.timing === undefined);
    await marks.first().waitFor({ state: 'detached' });
    expect(await app.page.locator('.method-badge .badge-part').nth(2).isHidden()).toBe(true);
    expect(maxDifference(await poseWith(app, 'hermite', 'slerp', time), own), 'undone: the keys\' own timing again').toBeLessThan(1e-12);
    await app.finish();
  });

  it('6 cycles the Hermite tangent modes and 0 the Euler order, and the pose follows', async () => {
    const { app, time } = await openAtFixedTime();
    const hermite = await poseWith(app, 'hermite', 'slerp', time);
    await app.press('6');
    await app.waitFor((h) => h.document().track.tangents === 'forward-axis');
    const forwardAxis = await poseWith(app, 'hermite', 'slerp', time);
    expect(maxDifference(translation(forwardAxis), translation(hermite)), 'key-front tangents vs Catmull-Rom').toBeGreaterThan(1e-3);
    expect(await app.menuSelect('Hermite tangents').inputValue()).toBe('Key front (+Z)');
    await expectBadge(app, 0, 'Hermite · Key front (+Z)');

    // 6 goes on through the lecture's two ways, no overshoot and TCB, and back to Catmull-Rom.
    const poses = [hermite, forwardAxis];
    for (const [mode, label] of TANGENTS_AFTER_FORWARD_AXIS) {
      await app.press('6');
      await app.waitFor((h, m) => h.document().track.tangents === m, mode);
      poses.push(await poseWith(app, 'hermite', 'slerp', time));
      expect(await app.menuSelect('Hermite tangents').inputValue()).toBe(label);
      await expectBadge(app, 0, `Hermite · ${label}`);
      await expectBadgeClearOfToolbars(app);
    }
    expectAllDifferent(poses.slice(0, 5).map(translation), ['catmull-rom', 'forward-axis', 'next-difference', 'sample-code-axis', 'clamped'], 1e-3);
    expect(maxDifference(translation(poses[5]), translation(hermite)), 'TCB with every value 0 is Catmull-Rom').toBeLessThan(1e-9);
    await app.press('6');
    await app.waitFor((h) => h.document().track.tangents === 'catmull-rom');
    expect(maxDifference(await poseWith(app, 'hermite', 'slerp', time), hermite), 'the cycle comes back to Catmull-Rom').toBeLessThan(1e-12);
    await app.chooseInMenu('Hermite tangents', TANGENTS_AFTER_FORWARD_AXIS[1][1]);
    await app.waitFor((h) => h.document().track.tangents === 'sample-code-axis');
    expect(maxDifference(await poseWith(app, 'hermite', 'slerp', time), poses[3]), 'the menu chooses the same mode as the key').toBeLessThan(1e-12);

    await app.chooseInMenu('Orientation', 'Euler angles');
    const xyz = await poseWith(app, 'hermite', 'euler', time);
    expect(await app.menuSelect('Euler order').isDisabled()).toBe(false);
    await app.press('0');
    await app.waitFor((h) => h.document().track.eulerOrder === 'YXZ');
    const yxz = await poseWith(app, 'hermite', 'euler', time);
    expect(maxDifference(linear(yxz), linear(xyz)), 'Euler YXZ vs XYZ').toBeGreaterThan(1e-3);
    expect(maxDifference(translation(yxz), translation(xyz)), 'the order does not move the object').toBeLessThan(1e-12);
    await app.chooseInMenu('Euler order', 'ZYX');
    await app.waitFor((h) => h.document().track.eulerOrder === 'ZYX');
    await poseWith(app, 'hermite', 'euler', time);
    await expectBadge(app, 1, 'Euler angles · ZYX');
    await app.finish();
  });
});

/** The method badge (once its width settles) overlaps no toolbar group: a long method name would cover their buttons. */
async function expectBadgeClearOfToolbars(app: App): Promise<void> {
  await app.page.waitForFunction(() => {
    const badge = document.querySelector('.method-badge')!.getBoundingClientRect();
    return [...document.querySelectorAll('.tool-group')].every((g) => {
      const r = g.getBoundingClientRect();
      return r.right <= badge.left || r.left >= badge.right || r.bottom <= badge.top || r.top >= badge.bottom;
    });
  }, null, { timeout: 5000 });
}

/** The method badge at the top shows `text` for the position (part 0) or the orientation (part 1), alone or followed by its detail. */
async function expectBadge(app: App, part: 0 | 1 | 2, text: string): Promise<void> {
  await app.page.waitForFunction(([i, t]) => {
    const shown = document.querySelectorAll('.method-badge .badge-value')[i]?.textContent ?? '';
    return shown === t || shown.startsWith(`${t} · `);
  }, [part, text] as const, { timeout: 5000 });
}

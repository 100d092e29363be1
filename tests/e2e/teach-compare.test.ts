// Compare mode in a real browser: the C key shows a path and a ghost per method (poses from the core), the
// legend hides a method, the orientation ghosts line up without overlapping, C again puts the editor back.
import { describe, expect, it } from 'vitest';
import { ORIENTATION_METHODS, POSITION_METHODS } from '../../web/core/types';
import { useBrowser } from './browser';
import { changedFraction, clickTime, frames, openStill, read, SCENE, teaching } from './teach-helpers';

const browser = useBrowser();

const translation = (m: readonly number[]) => [m[12], m[13], m[14]];
const distance = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('compare mode', () => {
  it('the C key shows one path and one ghost per method, each posed by the core, and changes the picture', async () => {
    const { page, errors } = await openStill(browser());
    await clickTime(page, 2.4);
    const before = await page.screenshot();
    expect(await read(page, (h) => h.teaching()), 'the views\' code is not fetched before C').toBeNull();

    await page.keyboard.press('c');
    const on = await teaching(page);
    expect(on.fields.compare).toBe(true);
    expect(on.trajectories.map((t) => t.method)).toEqual(POSITION_METHODS);
    for (const t of on.trajectories) {
      expect(t.visible, t.method).toBe(true);
      expect(t.segments, `${t.method}'s path is drawn`).toBeGreaterThan(100);
    }
    expect(new Set(on.trajectories.map((t) => t.color)).size).toBe(POSITION_METHODS.length);
    // The compared paths stand in for the trajectory; the ghosts (the current one solid) for the object.
    expect(on.mainTrajectoryVisible).toBe(false);
    expect(on.animatedObjectVisible).toBe(false);
    const ghosts = on.ghosts.filter((g) => g.visible);
    expect(ghosts.filter((g) => g.kind === 'position').map((g) => g.method)).toEqual(POSITION_METHODS);
    expect(ghosts.filter((g) => g.kind === 'orientation').map((g) => g.method)).toEqual(ORIENTATION_METHODS);

    // The current method's ghost is exactly the core's pose of the document's track.
    const doc = await read(page, (h) => h.document());
    const time = await read(page, (h) => h.time());
    const pose = await read(page, (h, t) => h.sampleCore(t), time);
    const current = ghosts.find((g) => g.kind === 'position' && g.method === doc.track.position)!;
    current.matrix.forEach((v, k) => expect(v).toBeCloseTo(pose[k], 5));
    // The methods differ in where they are now (Bézier and the B-spline do not pass through key 3, for one).
    const positions = ghosts.filter((g) => g.kind === 'position').map((g) => translation(g.matrix));
    expect(Math.max(...positions.map((p) => distance(p, positions[0])))).toBeGreaterThan(0.2);
    // The orientation ghosts stand side by side, at least a model's length apart: none overlaps another.
    const lineUp = ghosts.filter((g) => g.kind === 'orientation').map((g) => translation(g.matrix));
    for (let i = 0; i < lineUp.length; i++) for (let j = i + 1; j < lineUp.length; j++) expect(distance(lineUp[i], lineUp[j])).toBeGreaterThan(1.6);

    const after = await page.screenshot();
    expect(await changedFraction(page, before, after, SCENE)).toBeGreaterThan(0.02);
    expect(await page.locator('.compare-panel').isVisible()).toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a legend toggle hides one method from the comparison (and shows it again)', async () => {
    const { page, errors } = await openStill(browser());
    await clickTime(page, 2.4);
    await page.keyboard.press('c');
    await teaching(page);
    const shown = await page.screenshot();
    const chip = page.locator('.compare-chip[data-method="bspline"]');
    expect(await chip.getAttribute('aria-pressed')).toBe('true');
    await chip.click();
    const hidden = await teaching(page);
    expect(hidden.fields.hiddenPositions).toEqual(['bspline']);
    expect(hidden.trajectories.find((t) => t.method === 'bspline')!.visible).toBe(false);
    expect(hidden.trajectories.filter((t) => t.visible)).toHaveLength(POSITION_METHODS.length - 1);
    expect(hidden.ghosts.find((g) => g.kind === 'position' && g.method === 'bspline')!.visible).toBe(false);
    expect(await chip.getAttribute('aria-pressed')).toBe('false');
    expect(await chip.isVisible(), 'the folded legend names the methods shown').toBe(false);
    expect(await changedFraction(page, shown, await page.screenshot(), SCENE)).toBeGreaterThan(0.001);

    await page.locator('.compare-chip[data-method="euler"]').click();
    const noEuler = await teaching(page);
    expect(noEuler.ghosts.filter((g) => g.kind === 'orientation' && g.visible).map((g) => g.method)).toEqual(ORIENTATION_METHODS.filter((m) => m !== 'euler'));

    // "All methods" unfolds the legend to the hidden ones too, with the hint; a click shows one again.
    const more = page.locator('.compare-more');
    expect(await more.getAttribute('aria-expanded')).toBe('false');
    await more.click();
    expect(await more.getAttribute('aria-expanded')).toBe('true');
    expect(await page.locator('.compare-hint').isVisible()).toBe(true);
    await chip.click();
    expect((await teaching(page)).trajectories.every((t) => t.visible)).toBe(true);
    expect(await chip.getAttribute('aria-pressed')).toBe('true');
    await more.click();
    expect(await page.locator('.compare-hint').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('scrubbing moves every ghost along its own path; C again leaves compare mode and restores the editor', async () => {
    const { page, errors } = await openStill(browser());
    await page.keyboard.press('c');
    await clickTime(page, 1.5);
    const early = await teaching(page);
    await clickTime(page, 3.5);
    const late = await teaching(page);
    for (const method of POSITION_METHODS) {
      const a = early.ghosts.find((g) => g.kind === 'position' && g.method === method)!;
      const b = late.ghosts.find((g) => g.kind === 'position' && g.method === method)!;
      expect(distance(translation(a.matrix), translation(b.matrix)), method).toBeGreaterThan(0.5);
    }
    await page.keyboard.press('c');
    const off = await teaching(page);
    expect(off.fields.compare).toBe(false);
    expect(off.ghosts.every((g) => !g.visible)).toBe(true);
    expect(off.mainTrajectoryVisible).toBe(true);
    expect(off.animatedObjectVisible).toBe(true);
    expect(await page.locator('.compare-panel').isVisible()).toBe(false);
    await frames(page);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

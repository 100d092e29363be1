// The motion plots and the construction panel in a real browser: P shows four drawn plots from the core's
// derivatives, marked where the motion is only C0/C1, following a key dragged on the timeline and by the gizmo
// (during the drag too); a click on a plot seeks; B shows the construction, the formula and the basis weights.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { weightText } from '../../web/scene/weightText';
import { useBrowser } from './browser';
import { frames, openStill, plotInk, read, teaching } from './teach-helpers';

const browser = useBrowser();

/** The plotted speed of the current method: its values' sum (changes whenever the curve does). */
async function speedSum(page: Page): Promise<number> {
  return (await teaching(page)).plots.speed.series[0].sum;
}

const marksOf = async (page: Page, plot: 'position' | 'speed' | 'acceleration' | 'angular') =>
  (await teaching(page)).plots[plot].marks.map((m) => `${m.kind}@${m.time}`);

describe('motion plots', () => {
  it('P shows four drawn plots with the continuity of the current methods marked at the keys', async () => {
    const { page, errors } = await openStill(browser());
    expect(await page.locator('.motion-plots').isVisible()).toBe(false);
    await page.keyboard.press('p');
    const on = await teaching(page);
    expect(on.plots.visible).toBe(true);
    expect(Object.keys(on.plots)).toEqual(['visible', 'position', 'speed', 'acceleration', 'angular', 'naiveNote']);
    expect(on.plots.position.series.map((s) => s.label)).toEqual(['x', 'y', 'z']);
    const ink = await plotInk(page);
    expect(ink).toHaveLength(4);
    for (const drawn of ink) expect(drawn).toBeGreaterThan(1000);

    // Default: Hermite (C1: the acceleration jumps at the inner keys) and slerp (ω jumps: C0).
    expect(await marksOf(page, 'speed')).toEqual([]);
    expect(await marksOf(page, 'acceleration')).toEqual(['C1@2', 'C1@3', 'C1@4']);
    expect(await marksOf(page, 'angular')).toEqual(['C0@2', 'C0@3', 'C0@4']);
    await page.keyboard.press('1'); // linear: corners
    expect(await marksOf(page, 'speed')).toEqual(['C0@2', 'C0@3', 'C0@4']);
    await page.keyboard.press('4'); // B-spline: C2
    expect([...(await marksOf(page, 'speed')), ...(await marksOf(page, 'acceleration'))]).toEqual([]);
    await page.keyboard.press('7'); // orientation none: steps
    expect(await marksOf(page, 'angular')).toEqual(['step@2', 'step@3', 'step@4']);
    expect((await teaching(page)).plots.angular.series[0].max).toBe(0);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('follows a key dragged on the timeline, and a click on a plot moves the playhead', async () => {
    const { page, errors } = await openStill(browser());
    await page.keyboard.press('p');
    const before = await speedSum(page);
    const marker = (await read(page, (h) => h.timelineKeyScreenPosition(2)))!;
    await page.mouse.move(marker.x, marker.y);
    await page.mouse.down();
    await page.mouse.move(marker.x + 30, marker.y, { steps: 4 });
    await page.mouse.move(marker.x + 60, marker.y, { steps: 4 });
    await page.mouse.up();
    const moved = (await read(page, (h) => h.document())).track.keys[2].time;
    expect(moved).toBeGreaterThan(3.05);
    const after = await teaching(page);
    expect(Math.abs(after.plots.speed.series[0].sum - before)).toBeGreaterThan(1);
    expect(after.plots.acceleration.marks.map((m) => m.time)).toContain(moved);

    const canvas = page.locator('.motion-plot').nth(1).locator('.u-over');
    const box = (await canvas.boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.75, box.y + box.height / 2);
    await frames(page);
    const time = await read(page, (h) => h.time());
    const doc = await read(page, (h) => h.document());
    const [first, last] = [doc.track.keys[0].time, doc.track.keys[doc.track.keys.length - 1].time];
    expect(time).toBeCloseTo(first + 0.75 * (last - first), 1);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('follows a gizmo drag while it is in progress', async () => {
    const { page, errors } = await openStill(browser());
    await page.keyboard.press('p');
    const before = await speedSum(page);
    const key = (await read(page, (h) => h.keyScreenPosition(2)))!;
    await page.mouse.click(key.x, key.y);
    await frames(page);
    expect(await read(page, (h) => h.selectedKey())).toBe(2);
    const handle = (await read(page, (h) => h.gizmoHandleScreenPosition('X')))!;
    expect(handle).not.toBeNull();
    await page.mouse.move(handle.x, handle.y);
    await page.mouse.down();
    await page.mouse.move(handle.x + 40, handle.y, { steps: 5 });
    await page.mouse.move(handle.x + 90, handle.y, { steps: 5 });
    const during = await speedSum(page);
    await page.mouse.up();
    const after = await speedSum(page);
    expect(Math.abs(during - before), 'the plot changed before the mouse was released').toBeGreaterThan(0.5);
    expect(after).toBeCloseTo(during, 6);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe('how the curve is built', () => {
  it('B shows the construction of the segment under the playhead, the formula, and the basis weights now', async () => {
    const { page, errors } = await openStill(browser());
    await page.keyboard.press('b');
    await page.keyboard.press('3'); // Bézier: keys 1–4 are one cubic
    // Home, then 15 steps of 0.1 s: t = 2.5, u = 1/2 over the group (exactly enough for the weights).
    await page.keyboard.press('Home');
    for (let i = 0; i < 15; i++) await page.keyboard.press('ArrowRight');
    const bezier = (await teaching(page)).construction;
    expect(bezier.visible).toBe(true);
    expect(bezier.casteljauLevels).toBe(2);
    expect(bezier.points.filter((p) => p.role === 'control')).toHaveLength(4);
    expect(bezier.points.filter((p) => p.role === 'casteljau')).toHaveLength(3 + 2);
    expect(bezier.u).toBeCloseTo(0.5, 6);
    // Bernstein weights at u = 1/2: 1/8, 3/8, 3/8, 1/8.
    bezier.weights.forEach((w, k) => expect(w).toBeCloseTo([0.125, 0.375, 0.375, 0.125][k], 9));
    expect(bezier.basis.weights).toEqual(bezier.weights.map((w, k) => `key ${k + 1}  ${weightText(w)}`));
    // The construction's end point is the core's position now.
    const pose = await read(page, (h, t) => h.sampleCore(t), await read(page, (h) => h.time()));
    const result = bezier.points.find((p) => p.role === 'result')!;
    result.position.forEach((v, k) => expect(v).toBeCloseTo(pose[12 + k], 5));
    await expect.poll(() => page.locator('.explain-panel .katex').count()).toBeGreaterThanOrEqual(2); // KaTeX comes with the first formula
    expect(await page.locator('.explain-panel .explainer-name').first().textContent()).toBe('Bézier');

    await page.keyboard.press('2'); // Hermite: two tangent arrows
    const hermite = (await teaching(page)).construction;
    expect(hermite.arrows).toBe(2);
    expect(hermite.casteljauLevels).toBe(0);
    await page.keyboard.press('5'); // interpolating B-spline: every solved control point linked to its key
    const solved = (await teaching(page)).construction;
    expect(solved.links).toBe(5);
    expect(solved.points.filter((p) => p.role === 'solved')).toHaveLength(5);
    expect(solved.weights.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 12);
    expect(await plotInk(page, '.basis-plot canvas')).toEqual([expect.any(Number)]);
    expect((await plotInk(page, '.basis-plot canvas'))[0]).toBeGreaterThan(1500);

    await page.keyboard.press('b');
    expect((await teaching(page)).construction.visible).toBe(false);
    expect(await page.locator('.explain-panel').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

// The teaching views read at a glance (1280 × 800): key labels never overlap, however close the keys; compare
// mode marks each position method by a small shape, not a copy of the model; the plots have an x/y/z legend,
// k1, k2… over the top and badges that say what jumps; the q and −q example shows naive slerp beside
// shortest-arc slerp with the dot product.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { Key } from '../../web/core/types';
import { toSavedDocument } from '../../web/state/persistence/documentIo';
import { defaultDocument, quatFromYawPitchRoll } from '../../web/state/document/StudioDocument';
import { encodeToHash } from '../../web/state/persistence/DocumentCodec';
import { openApp, useBrowser } from './browser';
import { frames, openStill, read, teaching } from './teach-helpers';

const browser = useBrowser();

/** The address's hash of `count` keys a second apart on a small spiral, labels without key copies (quicker to draw): the labels would pile up. */
function crowdedHash(count: number): string {
  const base = defaultDocument();
  const keys: Key[] = Array.from({ length: count }, (_, i) => ({
    time: i + 1,
    position: [0.9 * Math.cos(i * 0.9), 1.2 + 0.04 * i, 0.9 * Math.sin(i * 0.9)],
    rotation: quatFromYawPitchRoll(i * 20, 0),
  }));
  const doc = toSavedDocument({ track: { ...base.track, keys }, view: { ...base.view, showKeys: false } }, { camera: { position: [3.5, 4, 6.5], target: [0, 2, 0] }, model: { kind: 'builtin', name: 'airplane' } });
  return encodeToHash(doc);
}

type Box = { x: number; y: number; width: number; height: number; text: string };

/** The key labels shown now, as boxes on screen. */
function shownLabels(page: Page): Promise<Box[]> {
  return page.evaluate(() => [...document.querySelectorAll<HTMLElement>('.key-label')].filter((e) => e.isConnected && getComputedStyle(e).display !== 'none').map((e) => {
    const r = e.getBoundingClientRect();
    return { x: r.x, y: r.y, width: r.width, height: r.height, text: e.textContent ?? '' };
  }));
}

function overlapping(boxes: readonly Box[]): string[] {
  const found: string[] = [];
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const [a, b] = [boxes[i], boxes[j]];
      if (a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height) found.push(`${a.text} / ${b.text}`);
    }
  }
  return found;
}

describe('readable teaching views', () => {
  it('key labels never overlap, however close the keys, from any view; the crowded ones give way', async () => {
    const { page, errors } = await openApp(browser(), crowdedHash(30), { reducedMotion: 'reduce' });
    await frames(page);
    const first = await shownLabels(page);
    expect(overlapping(first)).toEqual([]);
    expect(first.length).toBeGreaterThanOrEqual(4);
    expect(first.length, 'some labels gave way').toBeLessThan(30);
    // Orbit the camera: the labels are laid out again.
    await page.mouse.move(900, 640);
    await page.mouse.down();
    await page.mouse.move(760, 560, { steps: 8 });
    await page.mouse.up();
    for (let k = 0; k < 4; k++) await frames(page);
    const turned = await shownLabels(page);
    expect(overlapping(turned)).toEqual([]);
    expect(turned.map((b) => b.text)).not.toEqual(first.map((b) => b.text));
    await page.screenshot({ path: '/tmp/teach-readable-labels.png' });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('compare mode marks each position method by a small solid of its own shape; the orientation ticks hide meanwhile', async () => {
    const { page, errors } = await openStill(browser());
    expect((await read(page, (h) => h.teaching()))).toBeNull();
    await page.keyboard.press('c');
    const on = await teaching(page);
    const positions = on.ghosts.filter((g) => g.kind === 'position' && g.visible);
    expect(positions.map((g) => g.look)).toEqual(['cube', 'sphere', 'cone', 'octahedron', 'torus']);
    expect(on.ghosts.filter((g) => g.kind === 'orientation').every((g) => g.look === 'model')).toBe(true);
    expect(on.orientationTicksVisible).toBe(false);
    expect(await page.locator('.compare-tag.position').count(), 'no tag crowds the markers').toBe(0);
    await page.screenshot({ path: '/tmp/teach-readable-compare.png' });
    await page.keyboard.press('c');
    expect((await teaching(page)).orientationTicksVisible).toBe(true);
    await page.keyboard.press('b');
    expect((await teaching(page)).orientationTicksVisible).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the plots have an x, y, z legend, k1… over the top plot and badges saying what jumps; an example shows only its plots', async () => {
    const { page, errors } = await openStill(browser());
    await page.keyboard.press('p');
    const all = (await teaching(page)).plots;
    expect(await page.locator('.motion-plot').first().locator('.plot-series-legend').innerText()).toMatch(/x\s*y\s*z/);
    expect(all.position.keyNumbers).toEqual(['k1', 'k2', 'k3', 'k4', 'k5']);
    expect(all.position.numbered && !all.speed.numbered).toBe(true);
    // Hermite and slerp: the acceleration and the angular velocity jump at the inner keys, said in words where they fit.
    expect(all.acceleration.badges[0]).toBe('acceleration jumps (C1)');
    expect(all.angular.badges[0]).toBe('angular velocity jumps (C0)');
    expect(all.angular.badges.every((b) => b === 'angular velocity jumps (C0)' || b === 'C0')).toBe(true);

    await page.locator('[data-preset="bezier-joints"] button').click();
    const joints = (await teaching(page)).plots;
    expect([joints.position.shown, joints.speed.shown, joints.acceleration.shown, joints.angular.shown]).toEqual([true, true, false, false]);
    expect(joints.speed.badges).toEqual(['velocity jumps (C0)']);
    expect(await page.locator('.motion-plot:visible').count()).toBe(2);
    await page.screenshot({ path: '/tmp/teach-readable-joints.png' });
    await page.locator('.plots-show-all').click();
    expect((await teaching(page)).plots.angular.shown).toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the q and −q example shows naive slerp beside shortest-arc slerp, with the dot product of the keys', async () => {
    const { page, errors } = await openStill(browser());
    await page.locator('[data-preset="negated-quaternion"] button').click();
    // The example opens once the teaching views' code is in, and seeks to its start: step the time after that.
    await teaching(page);
    await frames(page);
    await page.keyboard.press('Home');
    for (let i = 0; i < 15; i++) await page.keyboard.press('ArrowRight'); // t = 2.5: keys 2 → 3, into −q
    await page.waitForFunction(() => Math.abs(window.__keyframeStudio!.time() - 2.5) < 1e-9, null, { timeout: 15_000 });
    await frames(page);
    const views = await teaching(page);
    const lineUp = views.ghosts.filter((g) => g.kind === 'orientation' && g.visible);
    expect(lineUp.map((g) => g.method)).toEqual(['slerp', 'slerp-naive']);
    const [slerp, naive] = lineUp.map((g) => g.matrix);
    let trace = 0;
    for (let i = 0; i < 3; i++) for (let k = 0; k < 3; k++) trace += slerp[i * 4 + k] * naive[i * 4 + k];
    expect((Math.acos(Math.min(1, (trace - 1) / 2)) * 180) / Math.PI, 'naive slerp faces elsewhere halfway').toBeGreaterThan(60);
    const series = views.plots.angular.series;
    expect(series.map((s) => s.label)).toEqual(['slerp', 'slerp-naive']);
    expect(series[1].max).toBeGreaterThan(180);
    expect(series[1].max).toBeGreaterThan(2 * series[0].max);
    expect(views.plots.naiveNote).toMatch(/^Keys 2 → 3: q2·q3 = \u2212\d\.\d\d — Negative/);
    expect(await page.locator('.naive-note').isVisible()).toBe(true);
    expect(await page.locator('.compare-tag', { hasText: 'No sign check' }).isVisible()).toBe(true);
    expect(await page.locator('.compare-extra', { hasText: 'No sign check' }).isVisible(), 'the legend names it').toBe(true);
    await page.screenshot({ path: '/tmp/teach-readable-negated.png' });
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

// Each example opens from the menu in one click, with its methods and teaching views, and its point can be
// checked numerically through the hook (poses from the core, ghosts, plot series and badges).
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/reference';
import { NEGATED_KEY, negated, PRESETS, presetById, type PresetId } from '../../web/state/presets';
import { useBrowser } from './browser';
import { angleBetween, frames, openStill, read, teaching } from './teach-helpers';

const browser = useBrowser();

/** Clicks the example's button in the settings' Teaching folder, waits until it has opened, then holds the playhead at `time` (keys: Home, then 0.1 s steps). */
async function openPreset(page: Page, id: PresetId, time: number): Promise<void> {
  await page.locator(`[data-preset="${id}"] button`).click();
  // The example opens once the teaching views' code (fetched on first use) is in.
  await page.waitForFunction((id) => window.__keyframeStudio!.teaching()?.caption === id, id);
  await frames(page);
  await page.keyboard.press('Home');
  const start = presetById(id).document.track.keys[0].time;
  for (let i = 0; i < Math.round((time - start) / 0.1); i++) await page.keyboard.press('ArrowRight');
  await frames(page);
}

const ghost = async (page: Page, kind: 'position' | 'orientation', method: string) =>
  (await teaching(page)).ghosts.find((g) => g.kind === kind && g.method === method)!;

describe.each(PRESETS.map((p) => ({ id: p.id })))('example $id', ({ id }) => {
  it('opens from the menu with its methods, its views and its caption, and shows its point', async () => {
    const { page, errors } = await openStill(browser());
    const preset = presetById(id);
    const start = preset.document.track.keys[0].time;
    await openPreset(page, id, start);
    const doc = await read(page, (h) => h.document());
    expect(doc.track).toEqual(preset.document.track);
    const views = await teaching(page);
    expect(views.fields).toEqual(preset.teach);
    expect(views.caption).toBe(id);
    expect(await page.locator('.preset-caption').isVisible()).toBe(true);
    await POINTS[id](page);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

const POINTS: Record<PresetId, (page: Page) => Promise<void>> = {
  /** Over the whole path, the B-spline comes no nearer than 1 unit to any corner key. */
  'bspline-loop': async (page) => {
    const { track } = presetById('bspline-loop').document;
    const times = Array.from({ length: 401 }, (_, i) => 1 + i / 100);
    const path = await read(page, (h, ts) => ts.map((t) => h.sampleCore(t).slice(12, 15)), times);
    for (const corner of track.keys.slice(1, -1)) {
      const nearest = Math.min(...path.map((p) => Math.hypot(p[0] - corner.position[0], p[1] - corner.position[1], p[2] - corner.position[2])));
      expect(nearest).toBeGreaterThan(1);
    }
    const views = await teaching(page);
    expect(views.trajectories.filter((t) => t.visible).map((t) => t.method)).toEqual(['linear', 'bspline', 'bspline-interpolating']);
    expect(views.construction.visible).toBe(true);
  },
  /** The speed plot marks the corner joint (key 7) as C0, not the collinear one (key 4). */
  'bezier-joints': async (page) => {
    const marks = (await teaching(page)).plots.speed.marks;
    expect(marks.map((m) => `${m.kind}@${m.time}`)).toEqual(['C0@7']);
  },
  /** Halfway through the turn past 180° Euler faces more than 90° away from slerp; it spins at 290°/s against 70°/s. */
  'euler-long-way': async (page) => {
    await page.keyboard.press('Home');
    for (let i = 0; i < 15; i++) await page.keyboard.press('ArrowRight');
    const euler = await ghost(page, 'orientation', 'euler');
    const slerp = await ghost(page, 'orientation', 'slerp');
    expect(angleBetween(euler.matrix, slerp.matrix)).toBeGreaterThan(90);
    const series = (await teaching(page)).plots.angular.series;
    expect(series.find((s) => s.label === 'euler')!.max).toBeCloseTo(290, 3);
    expect(series.find((s) => s.label === 'slerp')!.max).toBeCloseTo(70, 3);
  },
  /** Past the vertical (t = 3.5 s) Euler faces more than 150° away from slerp; before it (2.5 s) they agree. */
  'gimbal-lock': async (page) => {
    const at = async (steps: number) => {
      await page.keyboard.press('Home');
      for (let i = 0; i < steps; i++) await page.keyboard.press('ArrowRight');
      return angleBetween((await ghost(page, 'orientation', 'euler')).matrix, (await ghost(page, 'orientation', 'slerp')).matrix);
    };
    expect(await at(25)).toBeGreaterThan(150);
    expect(await at(15)).toBeLessThan(1e-3);
  },
  /** Key 3 stores −q, and the core's slerp motion is the reference's motion with +q. */
  'negated-quaternion': async (page) => {
    const { track } = presetById('negated-quaternion').document;
    expect((await read(page, (h) => h.document())).track.keys[NEGATED_KEY].rotation[3]).toBeLessThan(0);
    const positive = new ReferenceTrack({ ...track, keys: track.keys.map((k, i) => (i === NEGATED_KEY ? { ...k, rotation: negated(k.rotation) } : k)) });
    const times = Array.from({ length: 61 }, (_, i) => 0.5 + i * 0.075);
    const poses = await read(page, (h, ts) => ts.map((t) => h.sampleCore(t)), times);
    poses.forEach((pose, i) => {
      const expected = positive.sample(times[i], new Float64Array(16));
      pose.forEach((v, k) => expect(v).toBeCloseTo(expected[k], 9));
    });
    expect((await teaching(page)).plots.angular.marks.some((m) => m.kind === 'step')).toBe(false);
  },
};

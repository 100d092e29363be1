// Each example opens from the menu in one click, with its methods and teaching views, and its point can be
// checked numerically through the hook (poses from the core, ghosts, plot series and badges).
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { ReferenceTrack } from '../../web/core/reference';
import type { Track, Vec3 } from '../../web/core/types';
import { CORNER_KEY, NEGATED_KEY, negated, PRESETS, presetById, type PresetId } from '../../web/state/presets';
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

/** The core's path (positions) at `times`. */
const corePath = (page: Page, times: readonly number[]) => read(page, (h, ts) => ts.map((t) => h.sampleCore(t).slice(12, 15)), times);

/** The reference's path of `track` with other tangents at `times` (the reference is the core's to 1e-12: tests/unit). */
function referencePath(track: Track, tangents: Track['tangents'], times: readonly number[]): Vec3[] {
  const reference = new ReferenceTrack({ ...track, tangents });
  const pose = new Float64Array(16);
  return times.map((t) => {
    reference.sample(t, pose);
    return [pose[12], pose[13], pose[14]];
  });
}

/** Times every 0.01 s from the first key to the last. */
const timesOver = (track: Track) => {
  const [a, b] = [track.keys[0].time, track.keys[track.keys.length - 1].time];
  return Array.from({ length: Math.round((b - a) * 100) + 1 }, (_, i) => a + i / 100);
};

/** The distance from `p` to the polyline through the keys. */
function distanceToKeyPolygon(track: Track, p: readonly number[]): number {
  return Math.min(...track.keys.slice(1).map((k, i) => {
    const a = track.keys[i].position;
    const ab = [0, 1, 2].map((c) => k.position[c] - a[c]);
    const ap = [0, 1, 2].map((c) => p[c] - a[c]);
    const u = Math.min(1, Math.max(0, (ab[0] * ap[0] + ab[1] * ap[1] + ab[2] * ap[2]) / (ab[0] ** 2 + ab[1] ** 2 + ab[2] ** 2)));
    return Math.hypot(ap[0] - u * ab[0], ap[1] - u * ab[1], ap[2] - u * ab[2]);
  }));
}

/** The construction panel shows the current tangents' formula (typeset, no KaTeX error), their words matching `words` and the numbers at the segment's keys matching `numbers`. */
async function explainsTangents(page: Page, words: RegExp, numbers: RegExp): Promise<void> {
  const panel = page.locator('.explain-panel');
  await expect.poll(() => panel.locator('.explainer-formula.small .katex').count()).toBe(1);
  expect(await panel.locator('.katex-error').count()).toBe(0);
  expect(await panel.locator('.explainer-text.tangent').textContent()).toMatch(words);
  await expect.poll(() => panel.locator('.explainer-numbers').textContent()).toMatch(numbers);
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
  /** Tension 0.8 keeps the path within 0.1 of the key polygon; Catmull-Rom (tension 0, drawn beside it) strays over 0.3. */
  'tcb-tension': async (page) => {
    const { track } = presetById('tcb-tension').document;
    const times = timesOver(track);
    const farthest = (path: readonly (readonly number[])[]) => Math.max(...path.map((p) => distanceToKeyPolygon(track, p)));
    const tense = farthest(await corePath(page, times));
    const loose = farthest(referencePath(track, 'catmull-rom', times));
    expect(tense).toBeLessThan(0.1);
    expect(loose).toBeGreaterThan(0.3);
    expect(tense).toBeLessThan(loose / 3);
    const views = await teaching(page);
    expect(views.beside.visible).toBe(true);
    expect(views.beside.segments).toBeGreaterThan(100);
    expect(views.construction.arrows).toBe(2);
    // At t = 1 the segment of keys 1 and 2: key 2's k = (1 − 0.8)/(3 − 1).
    await explainsTangents(page, /Kochanek–Bartels/, /^(Key|キー) ?1: T = 0\.80.*k = —.*\n(Key|キー) ?2: T = 0\.80, C = 0\.00, B = 0\.00, k = 0\.10 /);
  },
  /** The speed plot marks the continuity −1 key (key 3) as C0, and no other key; the core arrives and leaves along the two chords. */
  'tcb-continuity': async (page) => {
    const { track } = presetById('tcb-continuity').document;
    const views = await teaching(page);
    const corner = track.keys[CORNER_KEY].time;
    expect(views.plots.speed.marks.map((m) => `${m.kind}@${m.time}`)).toEqual([`C0@${corner}`]);
    // Just before and after the key the path runs along the chords from key 2 and to key 4.
    const [before, at, after] = await corePath(page, [corner - 1e-4, corner, corner + 1e-4]);
    const direction = (a: readonly number[], b: readonly number[]) => { const d = [0, 1, 2].map((c) => b[c] - a[c]); const n = Math.hypot(...d); return d.map((v) => v / n); };
    const chord = (i: number, j: number) => direction(track.keys[i].position, track.keys[j].position);
    direction(before, at).forEach((v, c) => expect(v).toBeCloseTo(chord(CORNER_KEY - 1, CORNER_KEY)[c], 3));
    direction(at, after).forEach((v, c) => expect(v).toBeCloseTo(chord(CORNER_KEY, CORNER_KEY + 1)[c], 3));
    expect(views.beside.visible).toBe(false);
  },
  /** Clamped y stays within the keys' heights; Catmull-Rom's (beside it, and on the position plot) rises above the peak and dips below the lowest key. */
  'clamped-overshoot': async (page) => {
    const { track } = presetById('clamped-overshoot').document;
    const heights = track.keys.map((k) => k.position[1]);
    const [low, high] = [Math.min(...heights), Math.max(...heights)];
    const times = timesOver(track);
    const clamped = (await corePath(page, times)).map((p) => p[1]);
    expect(Math.min(...clamped)).toBeGreaterThanOrEqual(low - 1e-9);
    expect(Math.max(...clamped)).toBeLessThanOrEqual(high + 1e-9);
    const catmullRom = referencePath(track, 'catmull-rom', times).map((p) => p[1]);
    expect(Math.max(...catmullRom)).toBeGreaterThan(high + 0.2);
    expect(Math.min(...catmullRom)).toBeLessThan(low - 0.1);
    const views = await teaching(page);
    expect(views.beside.visible).toBe(true);
    // The position plot: x, y, z, and Catmull-Rom's y alone (its x is the same, its z 0 like clamped's).
    const series = views.plots.position.series;
    expect(series.map((s) => s.label)).toEqual(['x', 'y', 'z', 'y (Catmull-Rom)']);
    const [y, beside] = [series[1], series[3]];
    expect(y.min).toBeGreaterThanOrEqual(low - 1e-9);
    expect(y.max).toBeLessThanOrEqual(high + 1e-9);
    expect(beside.max).toBeCloseTo(Math.max(...catmullRom), 2);
    expect(beside.min).toBeCloseTo(Math.min(...catmullRom), 2);
    // The construction (B) explains the clamped tangents, per coordinate; at key 2 (the peak) y is flat.
    await page.keyboard.press('b');
    await explainsTangents(page, /per coordinate|座標ごと/, /(Key|キー) ?2: Catmull-Rom \(2\.00, 1\.85, 0\.00\) → .*\(2\.00, 0\.00, 0\.00\)/);
  },
  /** At each inner key the core's squad turns at the same rate just before and after (from its poses); slerp's rate jumps by over 20 %. The angular plot marks no jump. */
  'squad-smooth': async (page) => {
    const { track } = presetById('squad-smooth').document;
    const epsilon = 1e-5;
    const inner = track.keys.slice(1, -1).map((k) => k.time);
    const times = inner.flatMap((t) => [t - epsilon, t, t + epsilon]);
    const rotationOf = (m: ArrayLike<number>) => quatFromMatrix(m);
    const squad = (await read(page, (h, ts) => ts.map((t) => h.sampleCore(t)), times)).map(rotationOf);
    const slerp = new ReferenceTrack({ ...track, orientation: 'slerp' });
    const slerpAt = times.map((t) => rotationOf(slerp.sample(t, new Float64Array(16))));
    const jump = (q: number[][], k: number) => {
      const [left, right] = [turnRate(q[3 * k], q[3 * k + 1], epsilon), turnRate(q[3 * k + 1], q[3 * k + 2], epsilon)];
      return Math.hypot(left[0] - right[0], left[1] - right[1], left[2] - right[2]) / Math.hypot(...left);
    };
    inner.forEach((_, k) => {
      expect(jump(squad, k)).toBeLessThan(1e-3);
      expect(jump(slerpAt, k)).toBeGreaterThan(0.2);
    });
    const angular = (await teaching(page)).plots.angular;
    expect(angular.series.map((s) => s.label)).toEqual(['slerp', 'squad']);
    expect(angular.marks).toEqual([]);
    // The construction (B) shows the segment's two inner points as tripods at keys 1 and 2, and squad's formula.
    await page.keyboard.press('b');
    await expect.poll(async () => (await teaching(page)).construction.tripods).toBe(2);
    const innerPoints = (await teaching(page)).construction.points.filter((p) => p.role === 'inner');
    expect(innerPoints.map((p) => p.text)).toEqual(['s1', 's2']);
    innerPoints[1].position.forEach((v, c) => expect(v).toBeCloseTo(track.keys[1].position[c] + (c === 1 ? 0.6 : 0), 6));
    await expect.poll(() => page.locator('.explain-panel .katex').count()).toBeGreaterThan(0);
    expect(await page.locator('.explain-panel .katex-error').count()).toBe(0);
    expect(await page.locator('.explain-panel').textContent()).toMatch(/slerp/);
  },
  /** At the keys' times the core's speed in the bend is under half that on the straights; A makes it one speed (1e-3), the plot flat, and marks the inner keys' passing times. */
  'bend-speed': async (page) => {
    const { track } = presetById('bend-speed').document;
    const [start, end] = [track.keys[0].time, track.keys[track.keys.length - 1].time];
    const speeds = async () => {
      const dt = 1e-4;
      const times = Array.from({ length: 41 }, (_, i) => start + 0.05 + (i / 40) * (end - start - 0.1)).flatMap((t) => [t, t + dt]);
      const p = await read(page, (h, ts) => ts.map((t) => h.sampleCore(t).slice(12, 15)), times);
      return Array.from({ length: times.length / 2 }, (_, i) => Math.hypot(...[0, 1, 2].map((c) => p[2 * i + 1][c] - p[2 * i][c])) / dt);
    };
    const atKeys = await speeds();
    expect(Math.min(...atKeys) / Math.max(...atKeys)).toBeLessThan(0.5);
    await page.keyboard.press('a');
    await page.waitForFunction(() => window.__keyframeStudio!.document().track.timing?.mode === 'constant-speed');
    const even = await speeds();
    expect(Math.min(...even) / Math.max(...even)).toBeGreaterThan(1 - 1e-3);
    await expect.poll(() => page.locator('.tl-pass').count()).toBe(track.keys.length - 2);
    await expect.poll(async () => {
      const series = (await teaching(page)).plots.speed.series[0];
      return series.min / series.max;
    }).toBeGreaterThan(0.99);
  },
};

/** The unit quaternion (x, y, z, w) of a column-major pose's rotation (w ≥ 0 for these gentle turns' poses; the sign cancels in turnRate). */
function quatFromMatrix(m: ArrayLike<number>): number[] {
  const w = Math.sqrt(Math.max(0, 1 + m[0] + m[5] + m[10])) / 2;
  return [(m[6] - m[9]) / (4 * w), (m[8] - m[2]) / (4 * w), (m[1] - m[4]) / (4 * w), w];
}

/** The world angular velocity turning a into b over dt: the rotation vector of b a⁻¹ over dt. */
function turnRate(a: number[], b: number[], dt: number): number[] {
  const [ax, ay, az, aw] = [-a[0], -a[1], -a[2], a[3]];
  const [bx, by, bz, bw] = b;
  let r = [bw * ax + bx * aw + by * az - bz * ay, bw * ay - bx * az + by * aw + bz * ax, bw * az + bx * ay - by * ax + bz * aw, bw * aw - bx * ax - by * ay - bz * az];
  if (r[3] < 0) r = r.map((c) => -c);
  const sine = Math.hypot(r[0], r[1], r[2]);
  const k = sine > 0 ? (2 * Math.atan2(sine, r[3])) / sine / dt : 2 / dt;
  return [k * r[0], k * r[1], k * r[2]];
}

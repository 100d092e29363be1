// A shared document with times the format allows but the editor never makes: keys before 0 and keys
// closer than MIN_KEY_GAP (0.05 s). The timeline shows them in order, and dragging them neither reorders
// keys nor brings an error; playback runs over the whole span.
import { describe, expect, inject, it } from 'vitest';
import { App } from './appDriver';
import { useBrowser } from './browser';
import { dragMarker, linkTo, sharedDocument } from './share-helpers';

const browser = useBrowser();

const TIMES = [-2, -1.5, 0.5, 0.51, 0.52];

describe('keys before 0 and keys 10 ms apart', () => {
  it('are shown in order on the timeline, and dragging them keeps them in order without an error', async () => {
    const doc = sharedDocument();
    const keys = doc.track.keys.map((k, i) => ({ ...k, time: TIMES[i] }));
    const app = await App.open(browser(), { suffix: new URL(linkTo(inject('appUrl'), { ...doc, track: { ...doc.track, keys } })).hash });
    const times = async () => (await app.keys()).map((k) => k.time);
    expect(await times()).toEqual(TIMES);

    const xs = await Promise.all(TIMES.map((_, i) => app.timelineKey(i).then((p) => p.x)));
    for (let i = 1; i < xs.length; i++) expect(xs[i], `marker ${i + 1} right of marker ${i}`).toBeGreaterThan(xs[i - 1]);
    const zero = await app.read((h) => h.timelineTimeToScreenX(0));
    expect(xs[0], 'the ruler starts before 0').toBeLessThan(zero - 50);
    expect(await app.page.locator('.tl-tick-label', { hasText: /^-2$/ }).count()).toBe(1);

    // The last of three keys 10 ms apart (its marker is on top of theirs): dragged far back it cannot pass key 4,
    // nor come closer; dragged away and back, it stops MIN_KEY_GAP after it.
    await dragMarker(app, 4, -1);
    expect(await times()).toEqual(TIMES);
    await dragMarker(app, 4, 1.8);
    expect((await times())[4]).toBeGreaterThan(1.5);
    await dragMarker(app, 4, -1);
    expect((await times())[4]).toBeCloseTo(0.56, 9);
    expect((await times()).slice(0, 4)).toEqual(TIMES.slice(0, 4));
    // The first key, before 0: dragged later, and back before 0.
    await dragMarker(app, 0, -1.8);
    const moved = (await times())[0];
    expect(moved).toBeGreaterThan(-1.95);
    expect(moved).toBeLessThan(-1.6);
    await dragMarker(app, 0, -2.2);
    expect((await times())[0]).toBeLessThan(moved);
    expect(await app.page.locator('.toast.error').count(), 'no refusal').toBe(0);
    const after = await times();
    for (let i = 1; i < after.length; i++) expect(after[i]).toBeGreaterThan(after[i - 1]);

    // Playback covers the span from the first key.
    await app.press('Home');
    expect(await app.time()).toBe(after[0]);
    await app.press('End');
    expect(await app.time()).toBeCloseTo(0.56, 9);
    await app.screenshot('share-7-times-before-zero');
    await app.finish();
  });
});

// The timeline in a real browser: scrubbing the playhead, playing, and retiming keys (drag, typed time).
import { describe, expect, it } from 'vitest';
import { MIN_KEY_GAP } from '../../web/state/document/StudioDocument';
import { App } from './appDriver';
import { useBrowser } from './browser';

/** One pixel of the default timeline is about 0.006 s; allow a few. */
const TIME_TOLERANCE = 0.02;

const browser = useBrowser();

/** The readout next to the transport buttons shows `time` (two decimals). */
async function expectReadout(app: App, time: number): Promise<void> {
  expect(await app.page.locator('.tl-readout').textContent()).toBe(`${time.toFixed(2)} s`);
}

/** Waits until the playhead has run at least `by` seconds past `from`, playing. */
async function expectRunning(app: App, from: number, by = 0.15): Promise<void> {
  await app.waitFor((h, t) => h.playing() && h.time() > t, from + by);
  await app.expectShownPoseFromCore();
}

/** Waits until playback has stopped, and checks that the time then stays put. */
async function expectStopped(app: App): Promise<void> {
  await app.waitFor((h) => !h.playing());
  const stopped = await app.time();
  await app.frame();
  expect(await app.time(), 'time after pausing').toBe(stopped);
}

describe('timeline', () => {
  it('dragging the playhead poses the object as the core says at the time under the mouse', async () => {
    const app = await App.open(browser());
    expect(await app.playing(), 'a still start (reduced motion)').toBe(false);
    const start = await app.expectShownPoseFromCore();
    expect(start.time).toBe(1);

    const mouse = app.page.mouse;
    const handle = await app.read((h) => h.playheadScreenPosition());
    await mouse.move(handle.x, handle.y);
    await mouse.down();
    for (const target of [2.2, 3.3, 4.55]) {
      const to = await app.timelinePoint(target);
      await mouse.move(to.x, to.y, { steps: 3 });
      await app.waitFor((h, t) => Math.abs(h.time() - t) < 0.02, target);
      const { time, pose } = await app.expectShownPoseFromCore();
      expect(Math.abs(time - target), `time under the mouse at ${target} s`).toBeLessThan(TIME_TOLERANCE);
      expect(pose, 'the object moved').not.toEqual(start.pose);
      expect(await app.playing()).toBe(false);
    }
    await mouse.up();
    const time = await app.time();
    await app.frame();
    await expectReadout(app, time);
    expect(Math.abs((await app.read((h) => h.playheadScreenPosition())).x - (await app.timelinePoint(time)).x), 'the playhead is drawn at its time').toBeLessThan(1.5);
    await app.screenshot('timeline-0-scrubbed');
    await app.finish();
  });

  it('Space and the play button play and pause; Home and End jump to the ends', async () => {
    const app = await App.open(browser());
    await app.press('Space');
    await expectRunning(app, 1);
    await app.press('Space');
    await expectStopped(app);

    const play = app.page.locator('.tl-button.play');
    const paused = await app.time();
    await play.click();
    await expectRunning(app, paused);
    expect(await play.getAttribute('title')).toBe('Pause (Space)');
    await play.click();
    await expectStopped(app);
    expect(await play.getAttribute('title')).toBe('Play (Space)');

    await app.press('End');
    await app.waitFor((h) => h.time() === 5);
    await app.expectShownPoseFromCore();
    await app.press('Home');
    await app.waitFor((h) => h.time() === 1);
    await app.expectShownPoseFromCore();
    await app.finish();
  });

  it('dragging a key marker retimes the key, never onto or past its neighbours', async () => {
    const app = await App.open(browser());
    const original = await app.keys();
    const KEY = 2; // key 3 at 3 s, between 2 s and 4 s

    /** Drags key 3's marker, grabbed `grab` pixels right of its centre, to `time`. */
    const dragMarkerTo = async (time: number, grab = 0) => {
      const marker = await app.timelineKey(KEY);
      await app.drag({ x: marker.x + grab, y: marker.y }, await app.timelinePoint(time), 4);
      await app.waitFor((h, i) => h.selectedKey() === i, KEY);
      return (await app.keys())[KEY].time;
    };
    const othersUnchanged = async () => {
      expect(await app.page.locator('.toast.error').count(), 'a drag is clamped, never refused with a message').toBe(0);
      const keys = await app.keys();
      expect(keys.filter((_, i) => i !== KEY)).toEqual(original.filter((_, i) => i !== KEY));
      expect(keys[KEY].position).toEqual(original[KEY].position);
    };

    const retimed = await dragMarkerTo(3.4);
    expect(Math.abs(retimed - 3.4), 'dragged to 3.4 s').toBeLessThan(TIME_TOLERANCE);
    await othersUnchanged();
    await app.expectShownPoseFromCore();

    const pastNext = await dragMarkerTo(5.7);
    expect(pastNext, 'dragged far past key 4: stops the smallest gap before it').toBeCloseTo(original[KEY + 1].time - MIN_KEY_GAP, 9);
    await othersUnchanged();

    // Now key 4's marker covers most of key 3's (they are 0.05 s apart): a person grabs the left tip that shows.
    const pastPrevious = await dragMarkerTo(0.2, -10);
    expect(pastPrevious, 'dragged far before key 2: stops the smallest gap after it').toBeCloseTo(original[KEY - 1].time + MIN_KEY_GAP, 9);
    await othersUnchanged();
    // The core samples the retimed key's pose at its new time.
    const pose = await app.read((h, t) => h.sampleCore(t), pastPrevious);
    expect(pose.slice(12, 15)).toEqual(original[KEY].position.map((v) => expect.closeTo(v, 9)));
    await app.screenshot('timeline-1-key3-dragged-to-key2');
    await app.finish();
  });

  it('a typed time retimes the selected key; a time past a neighbour shows a message and is not applied', async () => {
    const app = await App.open(browser());
    const original = await app.keys();
    const field = app.page.locator('#key-time-field');
    expect(await field.isDisabled(), 'no key selected').toBe(true);
    await app.selectKeyOnTimeline(2);
    expect(await field.inputValue()).toBe('3.00');
    await expectFieldLabel(app, 'Key 3 time');

    await field.fill('3.25');
    await field.press('Enter');
    await app.waitFor((h) => h.document().track.keys[2].time === 3.25);
    expect(await field.inputValue()).toBe('3.25');
    const marker = await app.timelineKey(2);
    expect(Math.abs(marker.x - (await app.timelinePoint(3.25)).x), 'the marker moved to 3.25 s').toBeLessThan(1.5);

    await field.fill('4.5');
    await field.press('Enter');
    await app.expectToast('error', 'Key 3 must stay between its neighbours (2.05–3.95 s). Its time was not changed.');
    await app.screenshot('timeline-2-typed-time-refused');
    const keys = await app.keys();
    expect(keys[2].time, 'the refused time is not applied').toBe(3.25);
    expect(keys.filter((_, i) => i !== 2)).toEqual(original.filter((_, i) => i !== 2));
    expect(await field.inputValue(), 'the field shows the time in force').toBe('3.25');
    await app.finish();
  });
});

async function expectFieldLabel(app: App, text: string): Promise<void> {
  expect(await app.page.locator('.tl-field-label').textContent()).toBe(text);
}
